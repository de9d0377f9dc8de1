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

// Indices of the knots to keep: every one flagged in `keep` (the ends among them), the others
// only where they are at least kLineKnotGap [rad] from the knot before them and from the next
// flagged one; `length` the largest joint step of the stretch (s in [0, 1], increasing).
std::vector<Eigen::Index> thin(const Eigen::VectorXd& s, const std::vector<unsigned char>& keep,
                               double length) {
  std::vector<Eigen::Index> fixed;
  for (Eigen::Index k = 0; k < s.size(); ++k)
    if (keep[static_cast<std::size_t>(k)]) fixed.push_back(k);
  std::vector<Eigen::Index> out = {0};
  for (Eigen::Index k = 1; k < s.size(); ++k) {
    auto it = std::lower_bound(fixed.begin(), fixed.end(), k);
    const Eigen::Index next = it == fixed.end() ? fixed.back() : *it;
    const double gap = std::min(s[k] - s[k - 1], s[next] - s[k]) * length;
    if (keep[static_cast<std::size_t>(k)] || gap >= kLineKnotGap) out.push_back(k);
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
    const std::vector<Eigen::Index> kept = thin(line.s, line.fixed, d.cwiseAbs().maxCoeff());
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
