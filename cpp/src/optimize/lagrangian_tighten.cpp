// The per-interval steps of the augmented-Lagrangian engine on a run's tracked evaluations
// (lagrangian_run.hpp): the time-alone tightening (phase 2 of lagrangian.cpp's header comment)
// and the local lengthening onto the limits (lengthened: stretched with a jerk limit, fit_locally
// for a coarse level's spread), and the repair of a splice's subproblem ends (repaired).
#include "lagrangian_run.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

namespace timejerk::lagrangian_detail {
namespace {

// out[j] = the mean of x over [j - b, j + b], the ends replicated (prefix sums: O(N)).
void box_mean(const Eigen::VectorXd& x, int b, Eigen::VectorXd& out, std::vector<double>& sums) {
  const int N = static_cast<int>(x.size());
  sums.assign(static_cast<std::size_t>(N) + 2 * b + 1, 0.0);
  for (int i = 0; i < N + 2 * b; ++i)
    sums[i + 1] = sums[i] + x[std::clamp(i - b, 0, N - 1)];
  out.resize(N);
  for (int j = 0; j < N; ++j) out[j] = (sums[j + 2 * b + 1] - sums[j]) / (2 * b + 1);
}

}  // namespace

Eigen::VectorXd lengthened(Run& run, const Eigen::VectorXd& dt, Eigen::VectorXd c, double& best,
                           bool start_evaluated, const Lengthening& how, double fraction) {
  const int N = run.objective.dimension();
  const LimitPenalty none;
  Eigen::VectorXd taper(how.reach + 1);
  for (int d = 0; d <= how.reach; ++d)
    taper[d] = how.taper ? 0.5 * (1.0 + std::cos(M_PI * d / (how.reach + 1.0))) : 1.0;
  Eigen::VectorXd y = dt, best_y = dt, g(N), wide(N), a(N), c2(N);
  std::vector<double> sums;
  bool last_best = start_evaluated;  // run.e holds best_y's evaluation
  bool improved = false;
  for (int round = 0; round < how.rounds; ++round) {
    double top = 0.0;
    for (int j = 0; j < N; ++j) {
      g[j] = std::min(std::log(std::max(run.interval_ratio(j, c), 1.0)), how.cap);
      top = std::max(top, g[j]);
    }
    if (!(top > how.over)) break;
    wide.setZero();
    for (int j = 0; j < N; ++j) {
      if (!(g[j] > 0.0)) continue;
      for (int i = std::max(j - how.reach, 0); i <= std::min(j + how.reach, N - 1); ++i)
        wide[i] = std::max(wide[i], g[j] * taper[std::abs(i - j)]);
    }
    if (how.box > 0) {
      box_mean(wide, how.box, a, sums);
      box_mean(a, how.box, c2, sums);
      box_mean(c2, how.box, wide, sums);
    }
    y = y.cwiseProduct(wide.array().exp().matrix());
    run.evaluate(y, fraction, none);
    const double estimate = run.limit_scale() * run.e.total_time;
    last_best = estimate < best;
    if (last_best) {
      best = estimate;
      best_y = y;
      improved = true;
    }
    c = run.pl.constraints;
  }
  if (!last_best && (improved || start_evaluated)) run.evaluate(best_y, fraction, none);
  return best_y;
}

Eigen::VectorXd stretched(Run& run, const Eigen::VectorXd& y0, const Eigen::VectorXd& constraints,
                          double uniform, double fraction) {
  const int N = run.objective.dimension();
  // The spread: three box means of half-width b (a quadratic B-spline of half-width 3b, so a
  // lengthened block turns into a C^2 ramp of the interval lengths: the jerk of the spline
  // through dense knots follows their second differences) over the largest lengthening within
  // 3b intervals (so that each exceeding interval gets all of its own). 3b ~ 1 % of the knots:
  // on bench_dense.py's 6-joint path with jmax 20, a first version (one cosine smoothing pass
  // of half-width w, no cap per round) stretched the coarse start of M = 1000 (999 intervals;
  // uniformly scaled: 23.51 s) with w = 5 / 8 / 10 / 15 / 20 into plans of 18.84 (unstable) /
  // 12.88 / 12.19 / 12.24 / 12.31 s, and M = 100's subproblem ends with w = 2 / 5 / 10 into
  // 11.7916 / 11.7950 / 11.8056 s; this version (3b = 9 there): 12.19 s and 11.7930 s.
  Lengthening how;
  how.box = std::max(1, (N + 150) / 300);
  how.reach = 3 * how.box;
  how.taper = false;
  // At most this factor per round: a larger one, itself a sharp change of the lengths, raises
  // the jerk it was meant to lower (half-width 5 above).
  how.cap = std::log(1.25);
  // Nothing exceeds beyond the certification's round-off: the uniform scale finishes.
  how.over = 1e-9;
  how.rounds = stretch_rounds();
  double best = uniform;
  const Eigen::VectorXd y = lengthened(run, y0, constraints, best, false, how, fraction);
  if (!(best < uniform)) return {};
  return run.scaled(y, fraction, LimitPenalty{});
}

Eigen::VectorXd fit_locally(Run& run, Eigen::VectorXd dt, double fraction, int steps, int reach) {
  run.evaluate(dt, fraction, LimitPenalty{});
  double best = run.limit_scale() * run.e.total_time;
  Lengthening how;
  how.reach = reach;
  how.taper = true;
  how.box = 0;
  how.cap = kInf;
  how.over = std::log(1.0 + 1e-4);
  how.rounds = steps;
  return lengthened(run, dt, run.pl.constraints, best, true, how, fraction);
}

bool repaired(const Run& run, const Eigen::VectorXd& dt, Eigen::VectorXd& y) {
  const int N = run.objective.dimension();
  y = dt;
  bool any = false;
  Eigen::VectorXd rs(N);
  for (int j = 0; j < N; ++j) {
    const double r = std::max(run.interval_ratio(j), 1.0);
    if (r > kRepairAbove) return false;  // far over: the uniform scale
    rs[j] = r;
  }
  for (int j = 0; j < N; ++j) {
    const double r = std::max({rs[j], rs[std::max(j - 1, 0)], rs[std::min(j + 1, N - 1)]});
    if (r > 1.0) {
      y[j] *= std::pow(r, kRepairGain) * (1.0 + kRepairPad);
      any = true;
    }
  }
  return any;
}

}  // namespace timejerk::lagrangian_detail
