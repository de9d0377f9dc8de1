#include "timejerk/task/knot_layout.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/path/scurve.hpp"
#include "timejerk/spline/spline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace timejerk {
namespace {

// A profile knot closer to a fixed knot than this fraction of its other interval gives way.
constexpr double kFixedKnotRatio = 0.5;

// num evenly spaced values from start to stop (the last exactly stop), like numpy.linspace.
std::vector<double> linspace(double start, double stop, int num) {
  std::vector<double> out(static_cast<std::size_t>(num));
  const double step = (stop - start) / (num - 1);
  for (int i = 0; i < num; ++i) out[static_cast<std::size_t>(i)] = i * step + start;
  out.back() = stop;
  return out;
}

// The profile's position at time t [s] convolved with the triangle kernel of support [0, 2w]
// (composite Gauss-Legendre, 16 panels of 4 nodes; the profile held at its ends outside
// [0, T]).
double smoothed(const SCurve& profile, double T, double w, double t) {
  static const std::array<double, 4> x = {-0.8611363115940526, -0.33998104358485626,
                                          0.33998104358485626, 0.8611363115940526};
  static const std::array<double, 4> wg = {0.34785484513745385, 0.6521451548625461,
                                           0.6521451548625461, 0.34785484513745385};
  const std::vector<double> edges = linspace(0.0, 2.0 * w, 17);
  double sum = 0.0;
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double half = 0.5 * (edges[p + 1] - edges[p]), mid = 0.5 * (edges[p] + edges[p + 1]);
    for (std::size_t k = 0; k < 4; ++k) {
      const double u = half * x[k] + mid;
      const double weight = half * wg[k] * (u < w ? u : 2.0 * w - u) / (w * w);
      sum += profile.evaluate(std::clamp(t - u, 0.0, T)).position * weight;
    }
  }
  return sum;
}

// A knot's row is w + s d rounded to double: near a rest end of a short move (s ~ 1e-13 at
// the first knot of an end ramp, |d| ~ 1e-3 rad) the rounding is a large part of the knot's
// offset, and the spline through the rounded rows swings (measured: a 0.56 mrad move 1.024x
// its optimum instead of 1.004x). So every knot that is not fixed takes the line parameter its
// row holds in joint J (the one whose rounding weighs most against the limit it uses), and its
// time moves to where the smoothed profile reaches that parameter (a secant step for a small
// shift, else bisection between the last knot kept and the next fixed one): the knots stay on
// the profile in that joint. A knot that is not fixed is kept only where its
// row is at least kLineKnotGap [rad] from the last one kept and from the next fixed one (the
// rows distinct). Returns the kept indices; line.t and line.s hold the snapped values.
std::vector<Eigen::Index> snap_and_thin(const Eigen::VectorXd& w, const Eigen::VectorXd& d,
                                        Eigen::Index J, LineKnots& line) {
  const double length = d.cwiseAbs().maxCoeff();
  const SCurve profile(1.0, line.v, line.a, line.jerk);
  Eigen::VectorXd& t = line.t;
  Eigen::VectorXd& s = line.s;
  const std::vector<unsigned char>& keep = line.fixed;
  std::vector<Eigen::Index> out = {0};
  Eigen::Index next = 0;  // the next fixed knot at or after k
  for (Eigen::Index k = 1; k < s.size(); ++k) {
    if (next < k)
      for (next = k; !keep[static_cast<std::size_t>(next)]; ++next) {
      }
    if (keep[static_cast<std::size_t>(k)]) {
      out.push_back(k);
      continue;
    }
    const double held = ((w[J] + s[k] * d[J]) - w[J]) / d[J];
    const Eigen::Index last = out.back();
    if (!(std::min(held - s[last], s[next] - held) * length >= kLineKnotGap)) continue;
    const double gap = std::min(s[k] - s[k - 1], s[k + 1] - s[k]);
    if (std::abs(held - s[k]) <= 1e-3 * gap) {
      // a small shift: one secant step through the neighbours (its error is second order)
      t[k] += (held - s[k]) * (t[k + 1] - t[k - 1]) / (s[k + 1] - s[k - 1]);
    } else {
      double lo = t[last], hi = t[next];  // the smoothed profile is monotone
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (smoothed(profile, profile.duration(), line.width, mid) < held ? lo : hi) = mid;
      }
      t[k] = 0.5 * (lo + hi);
    }
    if (!(t[k] > t[last] && t[k] < t[next])) continue;
    s[k] = held;
    out.push_back(k);
  }
  return out;
}

}  // namespace

std::vector<std::pair<int, int>> straight_stretches(const Eigen::Ref<const Eigen::MatrixXd>& W) {
  const auto M = static_cast<int>(W.rows());
  if (M < 2) argument_error("waypoints", "", "must have at least 2 rows, got ", M);
  std::vector<int> breaks = {0};
  for (int i = 1; i < M - 1; ++i) {
    const Eigen::VectorXd u = (W.row(i) - W.row(i - 1)).transpose();
    const Eigen::VectorXd w = (W.row(i + 1) - W.row(i)).transpose();
    // the turning angle's sine from w's component normal to u: unlike 1 - cos (which rounds
    // to 0 or 1e-16 below ~1e-8 rad), it resolves angles down to ~1e-16 rad
    const double along = u.dot(w) / u.squaredNorm();
    const double sine = (w - along * u).norm() / w.norm();
    if (!(along > 0.0 && sine < std::sin(kCollinearAngle))) breaks.push_back(i);
  }
  breaks.push_back(M - 1);
  std::vector<std::pair<int, int>> out;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) out.emplace_back(breaks[k], breaks[k + 1]);
  return out;
}

LineLimits line_limits(const Eigen::Ref<const Eigen::VectorXd>& direction,
                       const Eigen::Ref<const Eigen::VectorXd>& vmax,
                       const Eigen::Ref<const Eigen::VectorXd>& amax,
                       const std::optional<Eigen::VectorXd>& jmax) {
  const Eigen::Index n = direction.size();
  if (vmax.size() != n || amax.size() != n || (jmax && jmax->size() != n))
    argument_error("direction", "", "has ", n, " entries, the limits ", vmax.size(), ", ",
                   amax.size(), jmax ? concat(", ", jmax->size()) : std::string());
  const Eigen::ArrayXd d = direction.array().abs();
  if (!(d > 0.0).any()) argument_error("direction", "", "must be nonzero");
  const auto scaled = [&](const Eigen::VectorXd& limit) {
    double out = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (d[j] > 0.0) out = std::min(out, limit[j] / d[j]);
    return out;
  };
  LineLimits out;
  out.v = scaled(vmax);
  out.a = scaled(amax);
  if (jmax) out.j = scaled(*jmax);
  return out;
}

double optimal_duration(double distance, const LineLimits& lim) {
  const double D = std::abs(distance);
  if (D == 0.0) return 0.0;
  if (!lim.j)
    return D >= lim.v * lim.v / lim.a ? D / lim.v + lim.v / lim.a : 2.0 * std::sqrt(D / lim.a);
  return SCurve(D, lim.v, lim.a, *lim.j).duration();
}

LineKnots line_knots(const LineLimits& lim, const Eigen::Ref<const Eigen::VectorXd>& s_fixed) {
  double jerk = lim.a / (kLineJerkPhase * optimal_duration(1.0, {lim.v, lim.a, std::nullopt}));
  if (lim.j) jerk = std::min(*lim.j, jerk);
  const SCurve profile(1.0, lim.v, lim.a, jerk);
  const double T = profile.duration(), w = kLineSmoothing * T, end = T + 2.0 * w;
  std::vector<double> t = linspace(0.0, end, kLineCoarse + 1);
  double tau = 0.0;
  const std::array<double, 7> phases = profile.phase_durations();
  for (std::size_t p = 0; p <= phases.size(); ++p) {
    for (double r : linspace(0.0, 2.0 * w, kLineRamp)) t.push_back(tau + r);
    if (p < phases.size()) tau += phases[p];
  }
  for (double& v : t) v = std::clamp(v, 0.0, end);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  const double gap = 0.3 * w / kLineRamp;  // overlapping ramps (short phases): none closer
  std::vector<double> kept = {t[0]};
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] - kept.back() > gap) kept.push_back(t[k]);
  kept.back() = t.back();
  std::vector<double> s(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) s[k] = smoothed(profile, T, w, kept[k]);
  s.front() = 0.0;
  s.back() = 1.0;
  std::vector<unsigned char> fixed(kept.size(), 0);
  if (s_fixed.size() > 0) {
    std::vector<double> t_fixed(static_cast<std::size_t>(s_fixed.size()));
    for (Eigen::Index f = 0; f < s_fixed.size(); ++f) {  // bisection of the monotone profile
      double lo = 0.0, hi = end;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (smoothed(profile, T, w, mid) < s_fixed[f] ? lo : hi) = mid;
      }
      t_fixed[static_cast<std::size_t>(f)] = 0.5 * (lo + hi);
    }
    std::vector<double> t2, s2;
    std::vector<unsigned char> f2;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      bool near = false;
      for (double tf : t_fixed) near |= std::abs(kept[k] - tf) < gap;
      if (near && k != 0 && k + 1 != kept.size()) continue;
      t2.push_back(kept[k]);
      s2.push_back(s[k]);
      f2.push_back(0);
    }
    for (std::size_t f = 0; f < t_fixed.size(); ++f) {
      t2.push_back(t_fixed[f]);
      s2.push_back(s_fixed[static_cast<Eigen::Index>(f)]);
      f2.push_back(1);
    }
    std::vector<std::size_t> order(t2.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return t2[x] < t2[y]; });
    // A fixed knot next to a profile knot much closer to it than that knot's other neighbour
    // makes an interval far shorter than its neighbours, across which the septic spline
    // interpolating the smoothed profile swings (measured: 72x the acceleration limit at a
    // ratio of 7e-4): such a profile knot gives way to the fixed one.
    std::vector<unsigned char> drop(order.size(), 0);
    for (std::size_t k = 1; k + 1 < order.size(); ++k) {
      if (f2[order[k]]) continue;
      const double before = t2[order[k]] - t2[order[k - 1]];
      const double after = t2[order[k + 1]] - t2[order[k]];
      drop[k] = (f2[order[k - 1]] && before < kFixedKnotRatio * after) ||
                (f2[order[k + 1]] && after < kFixedKnotRatio * before);
    }
    kept.clear();
    s.clear();
    fixed.clear();
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (drop[k]) continue;
      kept.push_back(t2[order[k]]);
      s.push_back(s2[order[k]]);
      fixed.push_back(f2[order[k]]);
    }
  }
  LineKnots out;
  out.t = Eigen::Map<const Eigen::VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
  out.s = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
  out.fixed = std::move(fixed);
  out.v = lim.v;
  out.a = lim.a;
  out.jerk = jerk;
  out.width = w;
  return out;
}

KnotLayout rest_layout(const Eigen::Ref<const Eigen::MatrixXd>& W,
                       const Eigen::Ref<const Eigen::VectorXd>& vmax,
                       const Eigen::Ref<const Eigen::VectorXd>& amax,
                       const std::optional<Eigen::VectorXd>& jmax, int degree) {
  const Eigen::Index n = W.cols();
  std::vector<Eigen::VectorXd> rows = {W.row(0).transpose()};
  std::vector<double> times = {0.0};
  std::vector<unsigned char> rest = {1};
  std::vector<int> index(static_cast<std::size_t>(W.rows()), 0);
  double t0 = 0.0;
  int base = 0;
  for (const auto& [first, last] : straight_stretches(W)) {
    const Eigen::VectorXd d = (W.row(last) - W.row(first)).transpose();
    const LineLimits lim = line_limits(d, vmax, amax, jmax);
    Eigen::VectorXd s_way(last - first - 1);
    for (int i = first + 1; i < last; ++i)
      s_way[i - first - 1] = (W.row(i) - W.row(first)).dot(d.transpose()) / d.dot(d);
    LineKnots line = line_knots(lim, s_way);
    line.fixed.front() = line.fixed.back() = 1;
    // the joint snapped: the largest rounding (an ulp of its positions) per unit of the limit
    // that binds near a rest end (jerk, else acceleration), weighted by the share of that
    // limit the line uses
    Eigen::Index J = 0;
    double worst = -1.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (d[j] == 0.0) continue;
      const double limit = jmax ? (*jmax)[j] : amax[j], on_line = jmax ? *lim.j : lim.a;
      const double top = std::max(std::abs(W(first, j)), std::abs(W(last, j)));
      const double ulp = std::nextafter(top, std::numeric_limits<double>::infinity()) - top;
      const double score = ulp / limit * (std::abs(d[j]) * on_line / limit);
      if (score > worst) {
        worst = score;
        J = j;
      }
    }
    const std::vector<Eigen::Index> kept = snap_and_thin(W.row(first).transpose(), d, J, line);
    const auto K = static_cast<Eigen::Index>(kept.size());
    Eigen::VectorXd t(K), s(K);
    for (Eigen::Index k = 0; k < K; ++k) {
      t[k] = line.t[kept[static_cast<std::size_t>(k)]];
      s[k] = line.s[kept[static_cast<std::size_t>(k)]];
    }
    // the 1-DoF spline's certified maxima scale as c^-1, c^-2, c^-3 with the times
    const JointSpline spline(s, t.tail(K - 1) - t.head(K - 1), degree);
    double scale = std::pow(spline.max_abs(1)[0] / lim.v, 1.0);
    scale = std::max(scale, std::pow(spline.max_abs(2)[0] / lim.a, 0.5));
    if (lim.j) scale = std::max(scale, std::pow(spline.max_abs(3)[0] / *lim.j, 1.0 / 3.0));
    t *= scale;
    int way = first;
    for (Eigen::Index k = 0; k < K; ++k) {
      if (line.fixed[static_cast<std::size_t>(kept[static_cast<std::size_t>(k)])] && way <= last)
        index[static_cast<std::size_t>(way++)] = base + static_cast<int>(k);
      if (k == 0) continue;
      rows.push_back(W.row(first).transpose() + s[k] * d);
      times.push_back(t0 + t[k]);
      rest.push_back(k + 1 == K ? 1 : 0);
    }
    t0 += t[K - 1];
    base += static_cast<int>(K) - 1;
  }
  KnotLayout out;
  out.knots.resize(static_cast<Eigen::Index>(rows.size()), n);
  for (std::size_t k = 0; k < rows.size(); ++k)
    out.knots.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  for (Eigen::Index i = 0; i < W.rows(); ++i)  // the waypoints themselves, not their rounding
    out.knots.row(index[static_cast<std::size_t>(i)]) = W.row(i);
  out.times = Eigen::Map<const Eigen::VectorXd>(times.data(),
                                                static_cast<Eigen::Index>(times.size()));
  out.rest = std::move(rest);
  out.waypoint_indices = std::move(index);
  return out;
}

}  // namespace timejerk

namespace timejerk {
namespace {

// The time-optimal unit profile of a stretch; without jmax the bang-bang one, as an S-curve
// whose jerk phases are 1e-6 of the acceleration time (the knots need only its positions).
SCurve unit_profile(const LineLimits& lim) {
  double j = 0.0;
  if (lim.j) {
    j = *lim.j;
  } else {
    const double ta = 1.0 >= lim.v * lim.v / lim.a ? lim.v / lim.a : std::sqrt(1.0 / lim.a);
    j = lim.a / (1e-6 * ta);
  }
  return SCurve(1.0, lim.v, lim.a, j);
}

// The time [s] at which the monotone profile reaches s (bisection on [0, T]).
double time_of(const SCurve& profile, double s, double T) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return T;
  double lo = 0.0, hi = T;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (profile.evaluate(mid).position < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Intervals per stretch: each group of stretches between two rest knots shares `per_group`, in
// proportion to each stretch's time optimum (at least 1; rounded half to even).
std::vector<int> budget(const Eigen::Ref<const Eigen::MatrixXd>& W,
                        const std::vector<std::pair<int, int>>& stretches,
                        const std::vector<LineLimits>& limits, int per_group,
                        const std::vector<int>& flowing) {
  std::vector<double> durations;
  for (const LineLimits& lim : limits) durations.push_back(optimal_duration(1.0, lim));
  std::vector<int> out(stretches.size(), 1), group;
  for (std::size_t k = 0; k < stretches.size(); ++k) {
    group.push_back(static_cast<int>(k));
    const int last = stretches[k].second;
    if (last == W.rows() - 1 || !contains(flowing, last)) {  // a rest knot closes the group
      double total = 0.0;
      for (int g : group) total += durations[static_cast<std::size_t>(g)];
      for (int g : group)
        out[static_cast<std::size_t>(g)] = std::max(
            1, static_cast<int>(std::nearbyint(per_group * durations[static_cast<std::size_t>(g)] /
                                               total)));
      group.clear();
    }
  }
  return out;
}

}  // namespace

KnotLayout stretch_layout(const Eigen::Ref<const Eigen::MatrixXd>& W,
                          const Eigen::Ref<const Eigen::VectorXd>& vmax,
                          const Eigen::Ref<const Eigen::VectorXd>& amax,
                          const std::optional<Eigen::VectorXd>& jmax, int knots_per_stretch,
                          const std::vector<int>& flowing,
                          const std::vector<double>& corner_offset) {
  if (knots_per_stretch < 1)
    argument_error("knots_per_stretch", "", "must be >= 1, got ", knots_per_stretch);
  const auto M = static_cast<int>(W.rows());
  if (!corner_offset.empty() && static_cast<int>(corner_offset.size()) != M)
    argument_error("corner_offset", "", "must have one entry per waypoint (", M, "), got ",
                   corner_offset.size());
  const auto stretches = straight_stretches(W);
  std::vector<LineLimits> limits;
  for (const auto& [first, last] : stretches)
    limits.push_back(line_limits((W.row(last) - W.row(first)).transpose(), vmax, amax, jmax));
  const std::vector<int> counts = budget(W, stretches, limits, knots_per_stretch, flowing);
  std::vector<Eigen::VectorXd> rows = {W.row(0).transpose()};
  std::vector<double> times = {0.0};
  std::vector<unsigned char> rest = {1};
  std::vector<int> index(static_cast<std::size_t>(M), 0);
  double t0 = 0.0;
  for (std::size_t k = 0; k < stretches.size(); ++k) {
    const auto [first, last] = stretches[k];
    const int count = counts[k];
    const Eigen::VectorXd d = (W.row(last) - W.row(first)).transpose();
    const double length = d.norm();
    const SCurve profile = unit_profile(limits[k]);
    const double T = optimal_duration(1.0, limits[k]);
    struct Knot { double t, s; bool way; };
    std::vector<Knot> way, all;
    for (int i = first; i <= last; ++i) {
      // the ends exactly: 1 - 1e-16 would sit ~1e-6 T before the end of a jerk-limited profile
      const double s = i == last ? 1.0
                                 : (W.row(i) - W.row(first)).dot(d.transpose()) / (length * length);
      way.push_back({time_of(profile, s, T), s, true});
    }
    if (last - first >= count) {  // dense: the waypoints are the knots
      all = way;
    } else {
      const std::vector<double> t_even = linspace(0.0, T, count + 1);
      for (int e = 1; e < count; ++e) {
        const double te = t_even[static_cast<std::size_t>(e)];
        const double se = profile.evaluate(te).position;
        bool near = false;  // a profile knot too close to a waypoint (a duplicate has no timing)
        for (const Knot& w : way)
          near |= std::abs(w.s - se) * length < 1e-9 || std::abs(w.t - te) < 0.25 / count * T;
        if (!near) all.push_back({te, se, false});
      }
      all.insert(all.end(), way.begin(), way.end());
      std::stable_sort(all.begin(), all.end(), [](const Knot& x, const Knot& y) {
        return x.t < y.t || (x.t == y.t && x.way && !y.way);
      });
    }
    const int base = static_cast<int>(rows.size()) - 1;  // knot index of W[first]
    int next = first;
    for (std::size_t q = 0; q < all.size(); ++q) {
      if (all[q].way) index[static_cast<std::size_t>(next++)] = base + static_cast<int>(q);
      if (q == 0) continue;
      rows.push_back(W.row(first).transpose() + all[q].s * d);
      times.push_back(t0 + all[q].t);
      rest.push_back(q + 1 == all.size() ? 1 : 0);  // a corner (or the end): rest unless it flows
    }
    t0 += T;
  }
  for (int i : flowing)
    if (0 < i && i < M - 1) rest[static_cast<std::size_t>(index[static_cast<std::size_t>(i)])] = 0;
  // around every flowing corner i, a knot at corner_offset[i] before and after it on its
  // segments (when the neighbouring knots are farther away)
  struct Extra { Eigen::VectorXd q; double t; };
  std::vector<Extra> extra;
  std::vector<int> sorted_flowing = flowing;
  std::sort(sorted_flowing.begin(), sorted_flowing.end());
  for (int i : corner_offset.empty() ? std::vector<int>{} : sorted_flowing) {
    if (!(0 < i && i < M - 1) || !(corner_offset[static_cast<std::size_t>(i)] > 0.0)) continue;
    const double offset = corner_offset[static_cast<std::size_t>(i)];
    const auto c = static_cast<std::size_t>(index[static_cast<std::size_t>(i)]);
    for (const std::size_t nb : {c - 1, c + 1}) {
      const double gap = (rows[nb] - rows[c]).norm();
      if (gap <= 3 * offset) continue;
      const double f = offset / gap;
      extra.push_back({rows[c] + f * (rows[nb] - rows[c]), times[c] + f * (times[nb] - times[c])});
    }
  }
  for (const Extra& e : extra) {
    rows.push_back(e.q);
    times.push_back(e.t);
    rest.push_back(0);
  }
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return times[x] < times[y]; });
  std::vector<int> position(order.size());
  KnotLayout out;
  out.knots.resize(static_cast<Eigen::Index>(order.size()), W.cols());
  out.times.resize(static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    position[order[k]] = static_cast<int>(k);
    out.knots.row(static_cast<Eigen::Index>(k)) = rows[order[k]].transpose();
    out.times[static_cast<Eigen::Index>(k)] = times[order[k]];
    out.rest.push_back(rest[order[k]]);
  }
  for (int& i : index) i = position[static_cast<std::size_t>(i)];
  for (int i = 0; i < M; ++i)  // the waypoints themselves, not their rounding
    out.knots.row(index[static_cast<std::size_t>(i)]) = W.row(i);
  out.waypoint_indices = std::move(index);
  return out;
}

}  // namespace timejerk
