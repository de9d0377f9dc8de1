#include "timejerk/objective/torque_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk {
namespace {
// Intervals whose certified enclosure is this far below the gradient fraction are not sampled.
constexpr double kSkipMargin = 0.1;
// Consecutive intervals enclosed together (their boxes' union) before any is enclosed alone:
// at least this many, and at least 1/kGroupShare of the intervals (a block then spans about
// the same share of the move at any N, and so does its enclosure's width).
constexpr int kGroup = 8, kGroupShare = 32;
// A TorqueSkipCache block's decisions are reused while its intervals and their neighbours are
// within this (relative) of the lengths they were proven at.
constexpr double kReuseChange = 0.02;
// Intervals not proven low are sampled at every kCoarseStride-th sample first (compute()).
constexpr int kCoarseStride = 3;
}  // namespace

TorqueConstraint::TorqueConstraint(Dynamics dynamics, Eigen::VectorXd torque_max, int samples)
    : dynamics_(std::move(dynamics)), samples_(samples) {
  const int n = dynamics_.dof();
  if (torque_max.size() == 1) torque_max = Eigen::VectorXd::Constant(n, torque_max[0]);
  if (torque_max.size() != n)
    argument_message("torque_max", "torque_max must have 1 or ", n, " entries (one per joint), got ",
                     torque_max.size());
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::isfinite(torque_max[i]) && torque_max[i] > 0.0))
      argument_message("torque_max", "torque_max must be finite and > 0 [N m], got ", torque_max[i],
                       " at index ", i);
  if (!(samples >= 2 && samples <= 1000))
    argument_message("samples", "samples must be in [2, 1000], got ", samples);
  torque_max_ = std::move(torque_max);
}

void TorqueConstraint::compute(const TimeJerkObjective& objective,
                               const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                               LimitConstraints& out, TorquePeaks* peaks,
                               const LimitPenalty& penalty, PenalizedTorque* penalized,
                               TorqueSkipCache* reuse) const {
  const int N = objective.dimension(), n = objective.dof();
  if (n != dynamics_.dof())
    argument_message("objective", "objective has ", n, " joints, the torque limits ", dynamics_.dof());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    argument_message("fraction", "fraction must be in [0, 1], got ", fraction);
  ObjectiveWorkspace& ws = objective_workspace(objective.degree());
  const Eigen::MatrixXd& given = objective.waypoints();
  // Right after the objective's limit rows at this dt (the planners' order) its spline and
  // adjoint are shared; else solved here (which validates dt).
  RowMatrixXd increments;
  const SplineBoundary& boundary = ws.system.boundary();
  const bool shared =
      ws.prepared == &objective && ws.system.dt().size() == dt.size() && ws.system.dt() == dt &&
      ws.system.rest() == objective.rest() &&
      ws.prepared_waypoints.rows() == given.rows() &&
      ws.prepared_waypoints.cols() == given.cols() && ws.prepared_waypoints == given &&
      boundary.start_higher.rows() == objective.boundary().start_higher.rows() &&
      boundary.start_higher.cols() == objective.boundary().start_higher.cols() &&
      boundary.start_higher == objective.boundary().start_higher && boundary.start.rows() == objective.boundary().start.rows() &&
      boundary.start.cols() == objective.boundary().start.cols() &&
      boundary.start == objective.boundary().start &&
      boundary.end.rows() == objective.boundary().end.rows() &&
      boundary.end.cols() == objective.boundary().end.cols() &&
      boundary.end == objective.boundary().end;
  if (!shared) {
    objective.evaluate(dt);
    increments = *ws.increments;
    ws.adjoint.prepare(ws.system, increments, ws.derivatives);
  }
  Eigen::MatrixXd solved;
  const Eigen::MatrixXd& W =
      solved_waypoints(given, objective.boundary().free_knots(), ws, solved);

  struct Row {
    double ratio = -1.0;
    int joint = 0;
    double s = 0.0;
  };
  std::vector<Row> rows(static_cast<std::size_t>(N));
  if (peaks) {
    peaks->ratio.setConstant(n, -1.0);
    peaks->time.setZero(n);
    peaks->torque.setZero(n);
  }
  Eigen::VectorXd q(n), qd(n), qdd(n), q1(n), qd1(n), qdd1(n);  // q1...: at s = 1
  // The polynomials in s of q, q', q'' on one interval (cached: its samples are Horner passes).
  constexpr int kStride = 8;
  // Loaded once per interval and evaluation (the skip test and the samples share them): O(N).
  const std::size_t slot_size = static_cast<std::size_t>(3 * n * kStride);
  // Kept per thread: at N = 1000 a fresh 1.1 MB buffer per evaluation was mapped and
  // page-faulted anew each time.
  thread_local std::vector<double> polys;
  thread_local std::vector<unsigned char> loaded;
  polys.resize(slot_size * static_cast<std::size_t>(N));
  loaded.assign(static_cast<std::size_t>(N), 0);
  int n_coef[3] = {};
  double* poly = polys.data();
  const auto horner = [](const double* c, int count, double s) {
    double v = 0.0;
    for (int l = count - 1; l >= 0; --l) v = v * s + c[l];
    return v;
  };
  const auto load = [&](int j) {
    poly = &polys[slot_size * static_cast<std::size_t>(j)];
    if (loaded[static_cast<std::size_t>(j)]) return;
    for (int d = 0; d < 3; ++d)
      for (int k = 0; k < n; ++k)
        n_coef[d] = ws.adjoint.segment_polynomial(
            d, k, j, &poly[static_cast<std::size_t>((d * n + k) * kStride)]);
    loaded[static_cast<std::size_t>(j)] = 1;
  };
  const auto state = [&](int j, double s) {
    load(j);
    for (int k = 0; k < n; ++k) {
      q[k] = W(j, k) + horner(&poly[static_cast<std::size_t>(k * kStride)], n_coef[0], s);
      qd[k] = horner(&poly[static_cast<std::size_t>((n + k) * kStride)], n_coef[1], s);
      qdd[k] = horner(&poly[static_cast<std::size_t>((2 * n + k) * kStride)], n_coef[2], s);
    }
  };
  Eigen::VectorXd tau_at(n);
  // The knots' quadratic forms (built once per planner run and waypoints): their torques
  // without the Newton-Euler.
  const double* forms = nullptr;
  const auto form_size = static_cast<std::size_t>(dynamics_.form_size());
  if (reuse) {
    if (reuse->knots.rows() != W.rows() || reuse->knots.cols() != W.cols() || reuse->knots != W) {
      reuse->forms.resize(form_size * static_cast<std::size_t>(W.rows()));
      Eigen::VectorXd at(n);
      for (Eigen::Index i = 0; i < W.rows(); ++i) {
        at = W.row(i).transpose();
        dynamics_.quadratic_form(at.data(), &reuse->forms[form_size * static_cast<std::size_t>(i)]);
      }
      reuse->knots = W;
    }
    forms = reuse->forms.data();
  }
  const auto knot_torque = [&](int i, const double* rate, const double* acceleration,
                               double* out) {
    dynamics_.evaluate_form(forms + form_size * static_cast<std::size_t>(i), rate, acceleration,
                            out);
  };
  // The templated RNE (equal to KDL's to rounding, no lock, no allocation).
  const auto rne = [&]() -> const Eigen::VectorXd& {
    dynamics_.evaluate(q.data(), qd.data(), qdd.data(), tau_at.data());
    return tau_at;
  };
  const auto value_at = [&](int j, double s, int p) {
    state(j, s);
    return rne()[p];
  };
  // An enclosure of max_p |tau_p| / torque_max_p over all of intervals first .. last: each
  // polynomial's range over s in [0, 1] from its Bernstein coefficients (padded far beyond
  // their rounding), the union over the intervals, through the Newton-Euler in outward-rounded
  // interval arithmetic (one call).
  std::vector<Interval> box(static_cast<std::size_t>(3 * n)), tau_box(static_cast<std::size_t>(n));
  const auto enclosure = [&](int first, int last) {
    for (int j = first; j <= last; ++j) {
      load(j);
      for (int d = 0; d < 3; ++d)
        for (int k = 0; k < n; ++k) {
          const double* a = &poly[static_cast<std::size_t>((d * n + k) * kStride)];
          const int m = n_coef[d] - 1;  // degree
          double lo = a[0], hi = a[0], size = 0.0;
          for (int i = 0; i <= m; ++i) {
            // b_i = sum_{l <= i} C(i, l) / C(m, l) a_l
            double b = 0.0, ratio = 1.0;  // C(i, l) / C(m, l), l = 0
            for (int l = 0; l <= i; ++l) {
              b += ratio * a[l];
              if (l < m) ratio *= static_cast<double>(i - l) / static_cast<double>(m - l);
            }
            lo = std::min(lo, b), hi = std::max(hi, b);
            size += std::abs(a[i]);
          }
          const double pad = 1e-9 * size + 1e-300;
          const double base = d == 0 ? W(j, k) : 0.0;
          const Interval range(base + lo - pad - 1e-12 * std::abs(base),
                               base + hi + pad + 1e-12 * std::abs(base));
          Interval& b = box[static_cast<std::size_t>(d * n + k)];
          b = j == first ? range : Interval(std::min(b.lo, range.lo), std::max(b.hi, range.hi));
        }
    }
    dynamics_.enclose(&box[0], &box[static_cast<std::size_t>(n)],
                      &box[static_cast<std::size_t>(2 * n)], tau_box.data());
    double worst = 0.0;
    int joint = 0;
    for (int p = 0; p < n; ++p) {
      const double r = tau_box[static_cast<std::size_t>(p)].magnitude() / torque_max_[p];
      if (r > worst) worst = r, joint = p;
    }
    return Row{worst, joint, 0.5};
  };
  // Intervals whose enclosure stays below this, far from the rows with a gradient, are not
  // sampled densely: no peak there can reach the fraction (certified), so their row, which
  // carries no gradient, is taken from their knots.
  const double skip_below = fraction - kSkipMargin;
  // skip[j]: interval j is proven below skip_below, its enclosure's ratio (else -1). Blocks of
  // kGroup intervals are enclosed together (their boxes' union), halved where that fails.
  std::vector<double> skip(static_cast<std::size_t>(N), -1.0);
  // checked[j]: interval j's decision was carried over from an earlier evaluation (its knots
  // are then tested against skip_below before it is trusted).
  std::vector<unsigned char> checked(static_cast<std::size_t>(N), 0);
  if (!peaks && skip_below > 0.0) {
    const auto decide = [&](auto&& self, int first, int last) -> void {
      const Row bound = enclosure(first, last);
      if (bound.ratio < skip_below) {
        for (int j = first; j <= last; ++j) skip[static_cast<std::size_t>(j)] = bound.ratio;
      } else if (last > first) {
        const int mid = (first + last) / 2;
        self(self, first, mid);
        self(self, mid + 1, last);
      }
    };
    const int group = std::max(kGroup, N / kGroupShare);
    const bool carried = reuse && reuse->dt.size() == N &&
                         reuse->skip.size() == static_cast<std::size_t>(N) &&
                         reuse->fraction == fraction;
    // Per block: its decisions are carried over while its intervals and their neighbours stay
    // within kReuseChange of the lengths they were proven at (judged on the lengths before this
    // evaluation's proofs), else the block is proven again.
    std::vector<unsigned char> moved(static_cast<std::size_t>(N), 1);
    if (carried)
      for (int j = 0; j < N; ++j)
        moved[static_cast<std::size_t>(j)] =
            std::abs(dt[j] - reuse->dt[j]) > kReuseChange * reuse->dt[j];
    bool proved = false;
    for (int first = 0; first < N; first += group) {
      const int last = std::min(N - 1, first + group - 1);
      bool fresh = !carried;
      for (int j = std::max(first - 1, 0); j <= std::min(last + 1, N - 1) && !fresh; ++j)
        fresh = moved[static_cast<std::size_t>(j)] != 0;
      if (fresh) {
        decide(decide, first, last);
        proved = true;
      } else {
        for (int j = first; j <= last; ++j) {
          skip[static_cast<std::size_t>(j)] = reuse->skip[static_cast<std::size_t>(j)];
          checked[static_cast<std::size_t>(j)] = 1;
        }
      }
    }
    if (reuse) {
      if (!carried) {
        reuse->dt = dt;
        reuse->fraction = fraction;
      } else {
        for (int first = 0; first < N; first += group) {
          const int last = std::min(N - 1, first + group - 1);
          if (checked[static_cast<std::size_t>(first)]) continue;
          for (int j = first; j <= last; ++j) reuse->dt[j] = dt[j];
        }
      }
      reuse->skip = skip;
      ++(proved ? reuse->proofs : reuse->reuses);
    }
  }
  const int m_order = (objective.degree() - 1) / 2;
  const RowMatrixXd& D = ws.derivatives;  // ((N+1) m, n): q^(r+1) at knot i in row i m + r
  bool knot_sampled = false;  // knot_tau holds the previous interval's s = 1
  Eigen::VectorXd knot_tau(n);
  Eigen::MatrixXd tau(samples_, n);  // one interval's samples
  // per joint: the parabola's vertex ratio through its sampled peak, its sample and offset
  std::vector<double> vertex(static_cast<std::size_t>(n)), offset(vertex);
  std::vector<int> at(static_cast<std::size_t>(n));
  double t0 = 0.0;
  for (int j = 0; j < N; ++j) {
    Row& row = rows[static_cast<std::size_t>(j)];
    const auto consider = [&](int p, double s, double value) {
      const double r = std::abs(value) / torque_max_[p];
      if (r > row.ratio) row = Row{r, p, s};
      if (peaks && r > peaks->ratio[p]) {
        peaks->ratio[p] = r;
        peaks->time[p] = t0 + s * dt[j];
        peaks->torque[p] = value;
      }
    };
    if (skip[static_cast<std::size_t>(j)] >= 0.0) {
      // Proven below skip_below: the row (no gradient, no violation) is the larger of its two
      // knots' values, which keeps it a sampled value like the others (the enclosure itself,
      // wider, held the lagrangian engine's tightening back: 15 % longer plans at M = 1000).
      // A reused decision whose knots reach skip_below is not trusted: sampled densely.
      // The knots' states from the spline's end data (no polynomial of the interval).
      // With the knots' forms q is not needed (the waypoints).
      // Degree >= 5 (m >= 2): q' and q'' at the knots are the solved knot derivatives
      // themselves (rows knot * m and knot * m + 1 of `derivatives`), read directly.
      if (forms && m_order >= 2) {
        const double* d0 = &D(static_cast<Eigen::Index>(j) * m_order, 0);
        const double* d1 = &D(static_cast<Eigen::Index>(j + 1) * m_order, 0);
        for (int k = 0; k < n; ++k) {
          qd[k] = d0[k], qdd[k] = d0[n + k];
          qd1[k] = d1[k], qdd1[k] = d1[n + k];
        }
      } else {
        for (int k = 0; k < n; ++k) {
          if (!forms) ws.adjoint.segment_ends(0, k, j, q[k], q1[k]);
          ws.adjoint.segment_ends(1, k, j, qd[k], qd1[k]);
          ws.adjoint.segment_ends(2, k, j, qdd[k], qdd1[k]);
          if (!forms) q[k] += W(j, k), q1[k] += W(j, k);
        }
      }
      if (!knot_sampled) {
        if (forms) {
          knot_torque(j, qd.data(), qdd.data(), knot_tau.data());
        } else {
          knot_tau = rne();
        }
        knot_sampled = true;
      }
      if (forms) {
        knot_torque(j + 1, qd1.data(), qdd1.data(), tau_at.data());
      } else {
        dynamics_.evaluate(q1.data(), qd1.data(), qdd1.data(), tau_at.data());
      }
      bool low = true;
      for (int p = 0; p < n && checked[static_cast<std::size_t>(j)] && low; ++p)
        low = std::abs(knot_tau[p]) < skip_below * torque_max_[p] &&
              std::abs(tau_at[p]) < skip_below * torque_max_[p];
      if (low) {
        for (int p = 0; p < n; ++p) consider(p, 0.0, knot_tau[p]);
        for (int p = 0; p < n; ++p) consider(p, 1.0, tau_at[p]);
        knot_tau = tau_at;
        t0 += dt[j];
        continue;
      }
      ++reuse->unskipped;
    }
    const double step = 1.0 / (samples_ - 1);
    const auto sample = [&](int l) {
      state(j, l * step);
      if (forms && (l == 0 || l == samples_ - 1)) {
        knot_torque(l == 0 ? j : j + 1, qd.data(), qdd.data(), tau_at.data());
        tau.row(l) = tau_at.transpose();
      } else {
        tau.row(l) = rne().transpose();
      }
    };
    // The knot s = 0 is the previous interval's s = 1 (q, q', q'' are continuous there).
    if (knot_sampled) tau.row(0) = knot_tau.transpose();
    // Coarse first: every kCoarseStride-th sample of the grid (s = 0, 1/5, ..., 1 at 16
    // samples; the knots from their forms: four Newton-Euler calls) and, per joint, the
    // vertices of the parabolas through three consecutive of them. An interval whose samples
    // and vertices stay below skip_below (no gradient there, far from its limit) keeps its
    // largest coarse sample as its row (at most the dense row: the same samples, fewer); any
    // other is sampled on the whole grid, which the coarse samples belong to (the same values:
    // its rows are those of the dense sampling to the bit). On the UR5e plans of
    // benchmarks/bench_torque.py about half of the intervals not proven low are low all the
    // same (one interval's interval enclosure is loose there). Every third of the grid, s = 0,
    // 1/3, 2/3, 1, missed a 0.98 peak near a rest end that the screening test found.
    const int stride = kCoarseStride, K = (samples_ - 1) / stride + 1;
    if (!peaks && skip_below > 0.0 && K >= 4 && (K - 1) * stride == samples_ - 1) {
      for (int i = knot_sampled ? 1 : 0; i < K; ++i) sample(i * stride);
      Row coarse;  // the largest coarse sample
      double estimate = -1.0;  // and the parabolas' vertices
      for (int p = 0; p < n; ++p) {
        const double limit = torque_max_[p];
        for (int i = 0; i < K; ++i) {
          const double r = std::abs(tau(i * stride, p)) / limit;
          if (r > coarse.ratio) coarse = Row{r, p, static_cast<double>(i) / (K - 1)};
        }
        for (int i = 1; i + 1 < K; ++i) {
          const double a = std::abs(tau((i - 1) * stride, p)), b = std::abs(tau(i * stride, p)),
                       c = std::abs(tau((i + 1) * stride, p));
          const double curvature = a - 2.0 * b + c;
          if (!(curvature < 0.0)) continue;
          const double x = std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0);
          estimate =
              std::max(estimate, (b + 0.5 * (c - a) * x + 0.5 * curvature * x * x) / limit);
        }
      }
      if (std::max(coarse.ratio, estimate) < skip_below) {
        row = coarse;
        knot_tau = tau.row(samples_ - 1).transpose();
        knot_sampled = true;
        t0 += dt[j];
        continue;
      }
      for (int l = 1; l < samples_ - 1; ++l)
        if (l % stride != 0) sample(l);
    } else {
      for (int l = knot_sampled ? 1 : 0; l < samples_; ++l) sample(l);
    }
    for (int l = 0; l < samples_; ++l)
      for (int p = 0; p < n; ++p) consider(p, l * step, tau(l, p));
    // Each joint's sampled peak inside the interval (at or above kRefine of its limit) has a
    // parabola through it and its neighbours; the joints whose vertex value comes within
    // kContender of the interval's best are refined there (one RNE each), the others cannot
    // hold the row. The row's peak, when near the gradient `fraction`, is then polished to the
    // local maximum of |tau_p(s)| by Newton steps on central differences, where its fixed-s
    // gradient is exact (envelope theorem). The excess between samples shrinks from O(step^2)
    // to the polish tolerance; rows far below the fraction (no gradient, no violation) keep
    // their refined value, O(step^3) below the peak.
    constexpr double kRefine = 0.5, kContender = 0.01, kPolishBelow = 0.05;
    const double row_sampled = row.ratio;
    double best_vertex = -1.0;
    for (int p = 0; p < n; ++p) {
      const auto P = static_cast<std::size_t>(p);
      vertex[P] = -1.0;
      int l = 0;
      tau.col(p).cwiseAbs().maxCoeff(&l);
      if (l == 0 || l == samples_ - 1) continue;  // at a knot: the neighbour samples it too
      if (std::abs(tau(l, p)) / torque_max_[p] < kRefine) continue;
      const double a = std::abs(tau(l - 1, p)), b = std::abs(tau(l, p)),
                   c = std::abs(tau(l + 1, p));
      const double curvature = a - 2.0 * b + c;
      if (!(curvature < 0.0)) continue;
      const double x = std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0);
      at[P] = l, offset[P] = x;
      vertex[P] = (b + 0.5 * (c - a) * x + 0.5 * curvature * x * x) / torque_max_[p];
      best_vertex = std::max(best_vertex, vertex[P]);
    }
    double refined_sign = 1.0;
    for (int p = 0; p < n; ++p) {
      const auto P = static_cast<std::size_t>(p);
      if (vertex[P] < 0.0 || vertex[P] < std::max(row_sampled, best_vertex) - kContender)
        continue;
      const double s = (at[P] + offset[P]) * step;
      state(j, s);
      const Eigen::VectorXd& refined = rne();
      const Row before = row;
      for (int k = 0; k < n; ++k) consider(k, s, refined[k]);
      if (row.ratio > before.ratio) refined_sign = refined[row.joint] < 0.0 ? -1.0 : 1.0;
    }
    if (row.ratio > row_sampled && row.s > 0.0 && row.s < 1.0 &&
        row.ratio >= fraction - kPolishBelow) {
      const int p = row.joint;
      const double sign = refined_sign;
      const double lo = std::max(0.0, row.s - step), hi = std::min(1.0, row.s + step);
      constexpr double delta = 1e-4;
      double s = row.s, f0 = row.ratio * torque_max_[p];
      // From the parabola's vertex (O(step^3) off) one Newton step lands within ~1e-8; a
      // second runs only when the first moved far.
      for (int it = 0; it < 3; ++it) {
        const double fp = sign * value_at(j, s + delta, p), fm = sign * value_at(j, s - delta, p);
        const double g = (fp - fm) / (2.0 * delta), H = (fp - 2.0 * f0 + fm) / (delta * delta);
        if (!(H < 0.0)) break;
        const double next = std::clamp(s - g / H, lo, hi);
        const bool done = std::abs(next - s) < 1e-6;
        s = next;
        state(j, s);
        const Eigen::VectorXd& polished = rne();
        consider(p, s, polished[p]);
        f0 = sign * polished[p];
        if (done) break;
      }
    }
    knot_tau = tau.row(samples_ - 1).transpose();
    knot_sampled = true;
    t0 += dt[j];
  }

  out.value.resize(N);
  for (int j = 0; j < N; ++j) out.value[j] = rows[static_cast<std::size_t>(j)].ratio - 1.0;
  // Weighted: rows with a weight (and at or above the fraction) join one sum; else each row
  // at or above the fraction is its own function of dt (n columns each).
  Eigen::VectorXd weights;
  if (penalized) {
    weights.setZero(N);
    penalized->penalty = penalty(out.value, weights);
    if (weights.size() != N)
      argument_message("penalty", "the penalty must write ", N, " weights, wrote ", weights.size());
  }
  std::vector<int> active, columns;
  for (int j = 0; j < N; ++j)
    if (rows[static_cast<std::size_t>(j)].ratio >= fraction && (!penalized || weights[j] != 0.0)) {
      active.push_back(j);
      if (!penalized)
        for (int k = 0; k < n; ++k) columns.push_back(k);
    }
  if (penalized) {
    for (int k = 0; k < n; ++k) columns.push_back(k);
    penalized->gradient.setZero(N);
    penalized->with_gradient = static_cast<int>(active.size());
  } else {
    out.jacobian.setZero(N, N);
    out.with_gradient = static_cast<int>(active.size());
  }
  if (active.empty()) return;
  ws.adjoint.begin(columns);
  Eigen::VectorXd torque;
  Eigen::MatrixXd dq, dqd, mass;
  // A row whose peak is at a knot (s = 0 or s = 1 up to the grid's rounding) with the knots'
  // forms: q is the waypoint there, fixed as dt moves (no free knots), so only dtau/dq' and
  // dtau/dq'' enter, both from the knot's quadratic form (Dynamics::form_partials) instead of
  // the dual-number Newton-Euler. On the UR5e plans most rows with a gradient peak at a knot.
  const bool knot_partials = forms && objective.boundary().free_knots() == 0;
  for (std::size_t a = 0; a < active.size(); ++a) {
    const int j = active[a];
    const Row& row = rows[static_cast<std::size_t>(j)];
    state(j, row.s);
    const int knot = !knot_partials ? -1 : row.s == 0.0 ? j : row.s >= 1.0 - 1e-12 ? j + 1 : -1;
    if (knot >= 0) {
      const double* form = forms + form_size * static_cast<std::size_t>(knot);
      torque.resize(n), dq.setZero(n, n), dqd.resize(n, n), mass.resize(n, n);
      dynamics_.evaluate_form(form, qd.data(), qdd.data(), torque.data());
      dynamics_.form_partials(form, qd.data(), dqd.data(), mass.data());
    } else {
      dynamics_.partials(q, qd, qdd, torque, dq, dqd, mass);
    }
    const int p = row.joint;
    const double scale =
        (torque[p] >= 0.0 ? 1.0 : -1.0) / torque_max_[p] * (penalized ? weights[j] : 1.0);
    for (int k = 0; k < n; ++k) {
      const int c = penalized ? k : static_cast<int>(a) * n + k;
      if (knot < 0) ws.adjoint.seed_value(c, 0, k, j, row.s, scale * dq(p, k));
      ws.adjoint.seed_value(c, 1, k, j, row.s, scale * dqd(p, k));
      ws.adjoint.seed_value(c, 2, k, j, row.s, scale * mass(p, k));
    }
  }
  ws.gradients.resize(static_cast<Eigen::Index>(columns.size()), N);
  ws.adjoint.finish(ws.gradients.data());
  if (penalized) {
    penalized->gradient = ws.gradients.colwise().sum().transpose();
    return;
  }
  for (std::size_t a = 0; a < active.size(); ++a)
    out.jacobian.row(active[a]) =
        ws.gradients.middleRows(static_cast<Eigen::Index>(a) * n, n).colwise().sum();
}

void TorqueConstraint::evaluate(const TimeJerkObjective& objective,
                                const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                LimitConstraints& out, TorquePeaks* peaks,
                                TorqueSkipCache* reuse) const {
  compute(objective, dt, fraction, out, peaks, LimitPenalty(), nullptr, reuse);
}

void TorqueConstraint::penalize(const TimeJerkObjective& objective,
                                const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                const LimitPenalty& penalty, Eigen::VectorXd& rows,
                                PenalizedTorque& out, TorqueSkipCache* reuse) const {
  if (!penalty) argument_message("penalty", "penalty must be callable");
  LimitConstraints c;
  compute(objective, dt, fraction, c, nullptr, penalty, &out, reuse);
  rows = std::move(c.value);
}

}  // namespace timejerk
