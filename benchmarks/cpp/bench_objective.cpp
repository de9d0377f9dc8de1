// Microseconds per TimeJerkObjective::evaluate on one thread, for degrees 3, 5, 7 and
// N = 25 ... 1600, 6 joints, on two inputs of the synthetic path of
// synthetic_waypoints of tests/python/reference.py (same formulas in benchmarks/bench_objective.py, which
// times the SciPy reference on identical input):
//   nominal:   dt_i = 20 s / N (the paper's "Uniform" timing),
//   perturbed: dt_i = 20 s / N * (1 + 0.3 u_i), u_i = 2 frac(43758.5453 sin(12.9898 (i+1))) - 1,
//              like a PSO particle (a reproducible pseudo-random spread of +-30%).
// Also the share of the spline alone (assemble, solve, jerk integrals, hull scan; the rest is
// the certified maxima search) and evaluate_batch throughput on 1 and 2 threads.
// Each figure is the best of 7 runs of the mean over many calls (the machine is shared).
// Output: one JSON object per line.
//
//   build/cmake/bench_objective [--quick]
#include "../../tests/cpp/test_spline_support.hpp"  // synthetic_waypoints, shared with the tests
#include "bench_timing.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using timejerk::testing::synthetic_waypoints;

Eigen::VectorXd bench_dt(int N, bool perturbed) {
  Eigen::VectorXd dt(N);
  for (int i = 0; i < N; ++i) {
    const double x = 43758.5453 * std::sin(12.9898 * (i + 1));
    const double u = 2.0 * (x - std::floor(x)) - 1.0;
    dt[i] = 20.0 / N * (perturbed ? 1.0 + 0.3 * u : 1.0);
  }
  return dt;
}

using timejerk::bench::time_us;

volatile double sink = 0.0;

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const double budget = quick ? 0.05 : 0.5;
  const int dof = 6;
  const std::vector<int> sizes = quick ? std::vector<int>{25, 100, 400}
                                       : std::vector<int>{25, 50, 100, 200, 400, 800, 1600};
  const Eigen::VectorXd vmax = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd amax = Eigen::VectorXd::Constant(1, 2.0);
  for (int degree : {3, 5, 7})
    for (bool perturbed : {false, true})
      for (int N : sizes) {
        const Eigen::MatrixXd Q = synthetic_waypoints(N, dof);
        const Eigen::VectorXd dt = bench_dt(N, perturbed);
        const timejerk::TimeJerkObjective objective(Q, vmax, amax, std::nullopt, 0.9, 0.1, degree);
        const double full = time_us([&] { sink = sink + objective.evaluate(dt).fitness; }, budget);
        timejerk::SplineSystem system(degree);
        timejerk::RowMatrixXd increments, derivatives;
        timejerk::SplineSystem::increments(Q, increments);
        std::vector<double> jerk(dof), hulls(3 * N * dof), lowers(3 * dof);
        const double spline = time_us(
            [&] {
              system.assemble(dt);
              system.solve(increments, derivatives);
              system.scan(increments, derivatives, jerk.data(), hulls.data(), lowers.data());
              sink = sink + jerk[0];
            },
            budget);
        const timejerk::Evaluation e = objective.evaluate(dt);
        std::printf(
            "{\"degree\": %d, \"input\": \"%s\", \"N\": %d, \"dof\": %d, \"evaluate_us\": %.3f, "
            "\"spline_us\": %.3f, \"fitness\": %.17g, \"jerk\": %.17g}\n",
            degree, perturbed ? "perturbed" : "nominal", N, dof, full, spline, e.fitness, e.jerk);
        std::fflush(stdout);
      }
  // evaluate_batch throughput at N = 100, k = 7, perturbed rows: 1 and 2 threads.
  const int N = 100, M = 1024;
  const timejerk::TimeJerkObjective objective(synthetic_waypoints(N, dof), vmax, amax);
  Eigen::MatrixXd X(M, N);
  for (int r = 0; r < M; ++r) X.row(r) = (bench_dt(N, true) * (0.8 + 0.4 * r / M)).transpose();
  for (int threads : {1, 2}) {
    const double us =
        time_us([&] { sink = sink + objective.evaluate_batch(X, threads).fitness[0]; }, budget * 4);
    std::printf("{\"batch_rows\": %d, \"N\": %d, \"threads\": %d, \"us_per_row\": %.3f}\n", M, N,
                threads, us / M);
  }
  return 0;
}
