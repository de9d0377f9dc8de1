// A start for dense time-alone problems from a coarser level of the same path (the lagrangian
// engine's multigrid start): the knots every `stride`-th waypoint (both ends and every rest
// knot kept) are timed first, and their interval lengths are spread back onto the dense knots.
//
// Why the spread is smooth: the spline through dense knots turns a relative jump eps between
// neighbouring interval lengths h into an acceleration ~ eps v / h, so the coarse lengths are
// not split piecewise constant (each coarse interval's fine lengths equal): the fine lengths
// follow a natural cubic spline of the coarse rates (length per fine interval) through the
// coarse intervals' midpoints, in the knot index.
#include "lagrangian.hpp"

#include <algorithm>
#include <cmath>

namespace timejerk {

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

Eigen::VectorXd prolong_dt(const std::vector<int>& knots, const Eigen::VectorXd& coarse_dt) {
  const int K = static_cast<int>(knots.size()) - 1, N = knots.back();
  Eigen::VectorXd x(K), y(K);  // coarse midpoints (in fine intervals) and rates
  for (int k = 0; k < K; ++k) {
    const int len = knots[k + 1] - knots[k];
    x[k] = 0.5 * (knots[k] + knots[k + 1]);
    y[k] = coarse_dt[k] / len;
  }
  Eigen::VectorXd piecewise(N);  // each coarse interval's rate on its fine intervals
  for (int k = 0; k < K; ++k)
    piecewise.segment(knots[k], knots[k + 1] - knots[k]).setConstant(y[k]);
  if (K < 3) return piecewise;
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
  return out;
}

}  // namespace timejerk
