#include "timejerk/objective/torque_constraint.hpp"

#include "objective_workspace.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk {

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
                               const LimitPenalty& penalty, PenalizedTorque* penalized) const {
  const int N = objective.dimension(), n = objective.dof();
  if (n != dynamics_.dof())
    argument_message("objective", "objective has ", n, " joints, the torque limits ", dynamics_.dof());
  if (!(fraction >= 0.0 && fraction <= 1.0))
    argument_message("fraction", "fraction must be in [0, 1], got ", fraction);
  objective.evaluate(dt);  // validates dt; leaves its spline in this thread's workspace
  ObjectiveWorkspace& ws = objective_workspace(objective.degree());
  const Eigen::MatrixXd& W = objective.waypoints();
  const RowMatrixXd increments = W.bottomRows(N) - W.topRows(N);
  ws.adjoint.prepare(ws.system, increments, ws.derivatives);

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
  Eigen::VectorXd q(n), qd(n), qdd(n);
  // The polynomials in s of q, q', q'' on one interval (cached: its samples are Horner passes).
  constexpr int kStride = 8;
  std::vector<double> poly(static_cast<std::size_t>(3 * n * kStride));
  int poly_interval = -1, n_coef[3] = {};
  const auto horner = [](const double* c, int count, double s) {
    double v = 0.0;
    for (int l = count - 1; l >= 0; --l) v = v * s + c[l];
    return v;
  };
  const auto state = [&](int j, double s) {
    if (j != poly_interval) {
      for (int d = 0; d < 3; ++d)
        for (int k = 0; k < n; ++k)
          n_coef[d] = ws.adjoint.segment_polynomial(
              d, k, j, &poly[static_cast<std::size_t>((d * n + k) * kStride)]);
      poly_interval = j;
    }
    for (int k = 0; k < n; ++k) {
      q[k] = W(j, k) + horner(&poly[static_cast<std::size_t>(k * kStride)], n_coef[0], s);
      qd[k] = horner(&poly[static_cast<std::size_t>((n + k) * kStride)], n_coef[1], s);
      qdd[k] = horner(&poly[static_cast<std::size_t>((2 * n + k) * kStride)], n_coef[2], s);
    }
  };
  Eigen::VectorXd tau_at(n);
  // The templated RNE (equal to KDL's to rounding, no lock, no allocation).
  const auto rne = [&]() -> const Eigen::VectorXd& {
    dynamics_.evaluate(q.data(), qd.data(), qdd.data(), tau_at.data());
    return tau_at;
  };
  const auto value_at = [&](int j, double s, int p) {
    state(j, s);
    return rne()[p];
  };
  Eigen::MatrixXd tau(samples_, n);  // one interval's samples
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
    const double step = 1.0 / (samples_ - 1);
    for (int l = 0; l < samples_; ++l) {
      state(j, l * step);
      tau.row(l) = rne().transpose();
      for (int p = 0; p < n; ++p) consider(p, l * step, tau(l, p));
    }
    // Each joint's sampled peak inside the interval (at or above kRefine of its limit),
    // refined to the vertex of the parabola through it and its neighbours; the row's peak is
    // then polished to the local maximum of |tau_p(s)| by Newton steps on central differences,
    // where its fixed-s gradient is exact (envelope theorem). The excess between samples
    // shrinks from O(step^2) to the polish tolerance.
    constexpr double kRefine = 0.5;
    const double row_sampled = row.ratio;
    for (int p = 0; p < n; ++p) {
      int l = 0;
      tau.col(p).cwiseAbs().maxCoeff(&l);
      if (l == 0 || l == samples_ - 1) continue;  // at a knot: the neighbour samples it too
      if (std::abs(tau(l, p)) / torque_max_[p] < kRefine) continue;
      const double a = std::abs(tau(l - 1, p)), b = std::abs(tau(l, p)),
                   c = std::abs(tau(l + 1, p));
      const double curvature = a - 2.0 * b + c;
      if (!(curvature < 0.0)) continue;
      const double offset = std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0);
      const double s = (l + offset) * step;
      state(j, s);
      const Eigen::VectorXd refined = rne();
      for (int k = 0; k < n; ++k) consider(k, s, refined[k]);
    }
    if (row.ratio > row_sampled && row.s > 0.0 && row.s < 1.0) {
      const int p = row.joint;
      const double sign = row.ratio > 0.0 && value_at(j, row.s, p) < 0.0 ? -1.0 : 1.0;
      const double lo = std::max(0.0, row.s - step), hi = std::min(1.0, row.s + step);
      constexpr double delta = 1e-4;
      double s = row.s;
      for (int it = 0; it < 4; ++it) {
        const double f0 = sign * value_at(j, s, p), fp = sign * value_at(j, s + delta, p),
                     fm = sign * value_at(j, s - delta, p);
        const double g = (fp - fm) / (2.0 * delta), H = (fp - 2.0 * f0 + fm) / (delta * delta);
        if (!(H < 0.0)) break;
        const double next = std::clamp(s - g / H, lo, hi);
        const bool done = std::abs(next - s) < 1e-12;
        s = next;
        if (done) break;
      }
      state(j, s);
      const Eigen::VectorXd polished = rne();
      consider(p, s, polished[p]);
    }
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
  for (std::size_t a = 0; a < active.size(); ++a) {
    const int j = active[a];
    const Row& row = rows[static_cast<std::size_t>(j)];
    state(j, row.s);
    dynamics_.partials(q, qd, qdd, torque, dq, dqd, mass);
    const int p = row.joint;
    const double scale =
        (torque[p] >= 0.0 ? 1.0 : -1.0) / torque_max_[p] * (penalized ? weights[j] : 1.0);
    for (int k = 0; k < n; ++k) {
      const int c = penalized ? k : static_cast<int>(a) * n + k;
      ws.adjoint.seed_value(c, 0, k, j, row.s, scale * dq(p, k));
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
                                LimitConstraints& out, TorquePeaks* peaks) const {
  compute(objective, dt, fraction, out, peaks, LimitPenalty(), nullptr);
}

void TorqueConstraint::penalize(const TimeJerkObjective& objective,
                                const Eigen::Ref<const Eigen::VectorXd>& dt, double fraction,
                                const LimitPenalty& penalty, Eigen::VectorXd& rows,
                                PenalizedTorque& out) const {
  if (!penalty) argument_message("penalty", "penalty must be callable");
  LimitConstraints c;
  compute(objective, dt, fraction, c, nullptr, penalty, &out);
  rows = std::move(c.value);
}

}  // namespace timejerk
