// The time-alone tightening of the augmented-Lagrangian engine (phase 2 of lagrangian.cpp's
// header comment), on a run's tracked evaluations (lagrangian_run.hpp).
#include "lagrangian_run.hpp"

namespace timejerk::lagrangian_detail {

Eigen::VectorXd tighten(Run& run, Eigen::VectorXd x, double fraction, int iterations,
                        double gamma, int patience) {
  const TimeJerkObjective& obj = run.objective;
  const int N = obj.dimension();
  const LimitPenalty none;
  run.evaluate(x, fraction, none);
  Eigen::VectorXd y = x, rho(N), smooth(N), best_y = x;
  // Per-step factors within [0.8, 1.25] and half the log-ratio from the neighbours: on the
  // 6-joint M = 1000 path of benchmarks/bench_dense.py these reach 1.023x TOPP-RA after the
  // polish where unsmoothed steps in [0.5, 2] stop at 1.054x.
  constexpr double kClampLo = 0.8, smoothing = 0.5;
  double best = run.limit_scale() * run.e.total_time;
  int since = 0;
  for (int it = 0; it < iterations && since < patience; ++it) {
    for (int j = 0; j < N; ++j) {
      const double r = run.interval_ratio(j);
      rho[j] = std::log(std::clamp(r, kClampLo, 1.0 / kClampLo));
    }
    // Smoothed over neighbours (1/4, 1/2, 1/4 in log): an interval's peak also depends on its
    // neighbours' lengths, and the odd-even mode of the plain Jacobi step does not settle.
    for (int j = 0; j < N; ++j) {
      const double l = rho[std::max(j - 1, 0)], r = rho[std::min(j + 1, N - 1)];
      smooth[j] = std::exp(gamma * (smoothing * 0.5 * (l + r) + (1.0 - smoothing) * rho[j]));
    }
    y = y.cwiseProduct(smooth);
    run.evaluate(y, fraction, none);
    const double fy = run.limit_scale() * run.e.total_time;
    if (fy < best * (1.0 - 1e-6)) {
      since = 0;
    } else {
      ++since;
    }
    if (fy < best) {
      best = fy;
      best_y = y;
    }
  }
  run.evaluate(best_y, fraction, none);
  return run.scaled(best_y, fraction, none);
}

}  // namespace timejerk::lagrangian_detail
