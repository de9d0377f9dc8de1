// Shared helpers of the spline and objective tests (and of benchmarks/cpp/bench_objective.cpp):
// a seeded RNG, the synthetic joint path of the benchmarks, dense sampling.
#pragma once

#include "optimize/random.hpp"
#include "timejerk/spline/spline.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk::testing {

constexpr double kPi = 3.14159265358979323846;

/// timejerk::Random (std::mt19937_64 with the project's double conversion) plus integers.
class Rng : public Random {
 public:
  using Random::Random;
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
};

/// The benchmark path (synthetic_waypoints of tests/python/reference.py): smooth, rest to rest, (N+1, dof):
/// q_p(tau) = 0.1 p + A_p sigma(tau) + B_p sin^2(pi tau) sin((p+4) pi tau + 0.3 p), tau = i/N,
/// sigma(tau) = tau - sin(2 pi tau) / (2 pi) (rest to rest), B_p = 0.5 + 0.05 (p mod 6).
inline Eigen::MatrixXd synthetic_waypoints(int N, int dof = 6) {
  const double A[6] = {1.5, -1.0, 2.0, -0.5, 1.0, -2.0};
  Eigen::MatrixXd Q(N + 1, dof);
  for (int i = 0; i <= N; ++i) {
    const double tau = static_cast<double>(i) / N;
    const double sigma = tau - std::sin(2 * kPi * tau) / (2 * kPi);
    const double bump = std::sin(kPi * tau) * std::sin(kPi * tau);
    for (int p = 0; p < dof; ++p)
      Q(i, p) = 0.1 * p + A[p % 6] * sigma +
                (0.5 + 0.05 * (p % 6)) * bump * std::sin((p + 4) * kPi * tau + 0.3 * p);
  }
  return Q;
}

/// dt_i = nominal * uniform(lo, hi).
inline Eigen::VectorXd random_dt(int N, Rng& rng, double nominal = 0.2, double lo = 0.7,
                                 double hi = 1.3) {
  Eigen::VectorXd dt(N);
  for (int i = 0; i < N; ++i) dt[i] = nominal * rng.uniform(lo, hi);
  return dt;
}

/// The r-th derivative at s of the polynomial sum_i a_i s^i.
inline double polynomial(const std::vector<double>& a, double s, int r) {
  double v = 0.0;
  for (int i = r; i < static_cast<int>(a.size()); ++i) {
    double f = 1.0;
    for (int q = 0; q < r; ++q) f *= i - q;
    v += a[i] * f * std::pow(s, i - r);
  }
  return v;
}

/// max over t = 0, step, 2 step, ..., T of |q^(d)(t)| per joint.
inline Eigen::VectorXd dense_max(const JointSpline& s, int d, double step) {
  const int m = static_cast<int>(std::floor(s.duration() / step)) + 1;
  Eigen::VectorXd t(m + 1);
  for (int i = 0; i < m; ++i) t[i] = std::min(i * step, s.duration());
  t[m] = s.duration();
  return s.evaluate(t, d).cwiseAbs().colwise().maxCoeff().transpose();
}

}  // namespace timejerk::testing
