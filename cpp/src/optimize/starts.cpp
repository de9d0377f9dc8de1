// Time-alone starts of the lagrangian engine: the forward-backward pass over the knots (TOPP on
// the knot polyline), and the pieces of the coarse-level (multigrid) start: the knots every
// `stride`-th waypoint (both ends and every rest knot kept) are timed first, their interval
// lengths are spread back onto the dense knots (near the rest knots in the forward-backward
// pass's shape; lagrangian_tighten.cpp's fit_locally then lengthens it where it exceeds the
// limits); and a full start state's free-knot head (free_head).
//
// Why the spread is smooth: the spline through dense knots turns a relative jump eps between
// neighbouring interval lengths h into an acceleration ~ eps v / h, so the coarse lengths are
// not split piecewise constant (each coarse interval's fine lengths equal): the fine lengths
// follow a natural cubic spline of the coarse rates (length per fine interval) through the
// coarse intervals' midpoints, in the knot index.
//
// Why near the rest knots the shape: a coarse interval at a rest knot holds the whole start (or
// stop) of the motion, where the fine lengths change fastest (from rest at a constant
// acceleration the time to the i-th of equal chords grows like sqrt(i)); a smooth spread there
// needed 6.5x amax on a velocity-limited 1000-waypoint UR5e path.
#include "lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace timejerk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Eigen::VectorXd forward_backward_start(const TimeJerkObjective& objective, bool moving_ends) {
  const Eigen::MatrixXd& q = objective.waypoints();
  const int N = objective.dimension(), n = objective.dof();
  const Eigen::VectorXd &vmax = objective.vmax(), &amax = objective.amax();
  // Knot arc lengths (Euclidean chords) and finite-difference path derivatives q'(s), q''(s).
  Eigen::VectorXd s(N + 1), ds(N);
  s[0] = 0.0;
  for (int i = 0; i < N; ++i) {
    ds[i] = std::max((q.row(i + 1) - q.row(i)).norm(), 1e-12);
    s[i + 1] = s[i] + ds[i];
  }
  Eigen::MatrixXd d1(N + 1, n), d2(N + 1, n);
  for (int i = 0; i <= N; ++i) {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, N);
    d1.row(i) = (q.row(b) - q.row(a)) / (s[b] - s[a]);
    if (i > 0 && i < N) {
      const Eigen::RowVectorXd fwd = (q.row(i + 1) - q.row(i)) / ds[i];
      const Eigen::RowVectorXd bwd = (q.row(i) - q.row(i - 1)) / ds[i - 1];
      d2.row(i) = 2.0 * (fwd - bwd) / (ds[i] + ds[i - 1]);
    } else {
      d2.row(i).setZero();
    }
  }
  // The admissible path accelerations u at knot i and squared speed x: [lo, hi] (lo > hi: x
  // too high for the acceleration limits).
  auto bounds = [&](int i, double x, double& lo, double& hi) {
    lo = -kInf;
    hi = kInf;
    for (int p = 0; p < n; ++p) {
      const double a = d1(i, p), b = d2(i, p) * x;
      if (std::abs(a) < 1e-12) {
        if (std::abs(b) > amax[p]) { lo = kInf; hi = -kInf; }
        continue;
      }
      double u1 = (amax[p] - b) / a, u2 = (-amax[p] - b) / a;
      if (u1 < u2) std::swap(u1, u2);
      lo = std::max(lo, u2);
      hi = std::min(hi, u1);
    }
  };
  // Maximum velocity curve: the velocity limits, and the acceleration limits by bisection.
  Eigen::VectorXd mvc(N + 1);
  for (int i = 0; i <= N; ++i) {
    double x = kInf;
    for (int p = 0; p < n; ++p)
      if (std::abs(d1(i, p)) > 1e-12) x = std::min(x, std::pow(vmax[p] / std::abs(d1(i, p)), 2));
    double lo, hi;
    if (!std::isfinite(x)) x = 1e12;
    bounds(i, x, lo, hi);
    if (lo > hi) {
      double a = 0.0, b = x;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (a + b);
        bounds(i, mid, lo, hi);
        (lo <= hi ? a : b) = mid;
      }
      x = a;
    }
    mvc[i] = x;
  }
  // The ends: at rest, or at a moving end the path speed of its velocity along the path's
  // tangent there (d1 is a unit chord direction: the least-squares fit of v = d1 s'), within
  // the curve.
  auto end_speed = [&](int row, int i) {
    const SplineBoundary& boundary = objective.boundary();
    const RowMatrixXd& state = row == 0 ? boundary.start : boundary.end;
    if (!moving_ends || state.rows() == 0) return 0.0;
    const double along = std::max(state.row(0).dot(d1.row(i)), 0.0);
    return std::min(along * along, mvc[i]);
  };
  mvc[0] = end_speed(0, 0);
  mvc[N] = end_speed(1, N);
  Eigen::VectorXd x = mvc;
  for (int i = 0; i < N; ++i) {  // forward: the fastest acceleration from x_i
    double lo, hi;
    bounds(i, x[i], lo, hi);
    const double u = lo <= hi ? std::max(hi, 0.0) : 0.0;
    x[i + 1] = std::min(x[i + 1], x[i] + 2.0 * ds[i] * u);
  }
  for (int i = N; i > 0; --i) {  // backward: the hardest braking into x_i
    double lo, hi;
    bounds(i, x[i], lo, hi);
    const double u = lo <= hi ? std::min(lo, 0.0) : 0.0;
    x[i - 1] = std::min(x[i - 1], x[i] - 2.0 * ds[i - 1] * u);
  }
  // A standing knot pair (no chord) or a stop gets no speed-based length: it takes the
  // longest moving interval; lengths stay within 1e4 of each other (the spline system's
  // conditioning).
  Eigen::VectorXd dt(N);
  const double tiny = 1e-9 * std::max(s[N], 1e-12);
  double longest = 0.0;
  for (int i = 0; i < N; ++i) {
    const double v = std::sqrt(std::max(x[i], 0.0)) + std::sqrt(std::max(x[i + 1], 0.0));
    dt[i] = v > 0.0 && ds[i] > tiny ? 2.0 * ds[i] / v : kInf;
    if (std::isfinite(dt[i])) longest = std::max(longest, dt[i]);
  }
  if (!(longest > 0.0)) longest = 1.0;
  for (int i = 0; i < N; ++i) dt[i] = std::clamp(dt[i], 1e-4 * longest, longest);
  return dt;
}


std::vector<int> coarse_knots(const TimeJerkObjective& objective, int stride) {
  const int N = objective.dimension();
  const std::vector<unsigned char>& rest = objective.rest();
  std::vector<int> knots;
  int last = 0;
  knots.push_back(0);
  for (int i = 1; i < N; ++i) {
    const bool at_rest = !rest.empty() && rest[static_cast<std::size_t>(i)] != 0;
    if (at_rest || i - last >= stride) {
      knots.push_back(i);
      last = i;
    }
  }
  knots.push_back(N);
  return knots;
}

Eigen::VectorXd restrict_dt(const std::vector<int>& knots, const Eigen::VectorXd& dt) {
  const int K = static_cast<int>(knots.size()) - 1;
  Eigen::VectorXd out(K);
  for (int k = 0; k < K; ++k) out[k] = dt.segment(knots[k], knots[k + 1] - knots[k]).sum();
  return out;
}

Eigen::VectorXd prolong_dt(const std::vector<int>& knots, const Eigen::VectorXd& coarse_dt,
                           const Eigen::VectorXd& shape) {
  const int K = static_cast<int>(knots.size()) - 1, N = knots.back();
  const bool shaped = shape.size() == N;
  Eigen::VectorXd x(K), y(K);  // coarse midpoints (in fine intervals) and rates
  for (int k = 0; k < K; ++k) {
    const int len = knots[k + 1] - knots[k];
    x[k] = 0.5 * (knots[k] + knots[k + 1]);
    y[k] = coarse_dt[k] / (shaped ? shape.segment(knots[k], len).sum() : len);
  }
  Eigen::VectorXd piecewise(N);  // each coarse interval's rate on its fine intervals
  for (int k = 0; k < K; ++k)
    piecewise.segment(knots[k], knots[k + 1] - knots[k]).setConstant(y[k]);
  auto shaped_out = [&](Eigen::VectorXd rate) {
    if (shaped) rate = rate.cwiseProduct(shape);
    return rate;
  };
  if (K < 3) return shaped_out(piecewise);
  // Natural cubic spline's second derivatives m (m_0 = m_{K-1} = 0), Thomas algorithm.
  Eigen::VectorXd m = Eigen::VectorXd::Zero(K), c(K), d(K);
  c.setZero();
  d.setZero();
  for (int k = 1; k < K - 1; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double diag = 2.0 * (h0 + h1);
    const double rhs = 6.0 * ((y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0);
    const double lower = k > 1 ? h0 : 0.0;
    const double denom = diag - lower * c[k - 1];
    c[k] = h1 / denom;
    d[k] = (rhs - lower * d[k - 1]) / denom;
  }
  for (int k = K - 2; k >= 1; --k) m[k] = d[k] - (k < K - 2 ? c[k] * m[k + 1] : 0.0);
  Eigen::VectorXd out(N);
  int k = 0;
  for (int i = 0; i < N; ++i) {
    const double t = i + 0.5;
    while (k < K - 2 && t > x[k + 1]) ++k;
    const double h = x[k + 1] - x[k], a = (x[k + 1] - t) / h, b = (t - x[k]) / h;
    double v = a * y[k] + b * y[k + 1] +
               ((a * a * a - a) * m[k] + (b * b * b - b) * m[k + 1]) * h * h / 6.0;
    if (t < x[0] || t > x[K - 1]) v = a * y[k] + b * y[k + 1];  // linear beyond the ends
    // Near the ends (and rest knots) the rates vary fast: stay within [1/2, 2] of the coarse
    // interval's own rate.
    out[i] = std::clamp(v, 0.5 * piecewise[i], 2.0 * piecewise[i]);
  }
  return shaped_out(out);
}

Eigen::VectorXd rest_shape(const TimeJerkObjective& objective, const std::vector<int>& knots,
                           int reach) {
  const int N = objective.dimension();
  const std::vector<unsigned char>& rest = objective.rest();
  // Each fine interval's distance (in intervals) to its nearest rest knot (the ends included).
  std::vector<int> distance(static_cast<std::size_t>(N), N);
  int last = 0;  // the last rest knot at or before knot i
  for (int i = 0; i < N; ++i) {
    if (i > 0 && !rest.empty() && rest[static_cast<std::size_t>(i)] != 0) last = i;
    distance[static_cast<std::size_t>(i)] = i - last;
  }
  int next = N;  // the first rest knot at or after knot i + 1
  for (int i = N - 1; i >= 0; --i) {
    if (i + 1 < N && !rest.empty() && rest[static_cast<std::size_t>(i + 1)] != 0) next = i + 1;
    int& d = distance[static_cast<std::size_t>(i)];
    d = std::min(d, next - 1 - i);
  }
  const Eigen::VectorXd fb = forward_backward_start(objective);
  const Eigen::VectorXd smooth = prolong_dt(knots, restrict_dt(knots, fb));
  Eigen::VectorXd shape(N);
  for (int i = 0; i < N; ++i) {
    const int d = distance[static_cast<std::size_t>(i)];
    const double w = d < reach       ? 1.0
                     : d < 3 * reach ? 0.5 * (1.0 + std::cos(M_PI * (d - reach) / (2.0 * reach)))
                                     : 0.0;
    shape[i] = std::pow(fb[i] / smooth[i], w);
  }
  return shape;
}


// Why the free-knot head: the first piece keeps the running state's q..q^(2m) and only q^(k)
// is free in it, so a long first piece extends the running state's Taylor polynomial and bends
// its jerk far past jmax (a uniform scale up makes it worse); the optimum's first m intervals are
// short (2-3 % of the path's first interval on bench_splice.py's 20-waypoint splices, 18-28 ms),
// its (m+1)-th nearly the whole of it. On 5 of those splices the engine's starts took the
// polish 228 evaluations (median), 159 with this head (tests/python/test_splice_speed.py).
constexpr double kFreeHead = 0.025;

void free_head(const TimeJerkObjective& objective, Eigen::VectorXd& x) {
  const int m = objective.boundary().free_knots();
  if (m <= 0 || x.size() <= m) return;
  const double total = x.head(m + 1).sum();
  x.head(m).setConstant(kFreeHead * total);
  x[m] = (1.0 - m * kFreeHead) * total;
}

}  // namespace timejerk
