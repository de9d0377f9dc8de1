// Microseconds per TimeJerkObjective::evaluate(dt) and evaluate(dt, true) (exact adjoint
// gradients of T, J, fitness and the 3n maxima) on one thread, degree 7, 6 joints,
// N = 25 ... 1600, on the perturbed synthetic input of bench_objective.cpp (a PSO-like +-30%
// spread). Also limit_constraints() (the SQP's callback). Best of 7 runs of the mean.
// Output: one JSON object per line.
//
//   build/cmake/bench_gradient [--quick]
#include "../../tests/cpp/test_spline_support.hpp"
#include "bench_timing.hpp"
#include "timejerk/objective/objective.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

using timejerk::bench::time_us;

volatile double sink = 0.0;

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const double budget = quick ? 0.05 : 0.4;
  const std::vector<int> sizes = quick ? std::vector<int>{25, 100, 400}
                                       : std::vector<int>{25, 50, 100, 200, 400, 800, 1600};
  for (int N : sizes) {
    const Eigen::MatrixXd Q = timejerk::testing::synthetic_waypoints(N, 6);
    const timejerk::TimeJerkObjective objective(Q, Eigen::VectorXd::Constant(1, 1.0),
                                                Eigen::VectorXd::Constant(1, 2.0));
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) {
      const double x = 43758.5453 * std::sin(12.9898 * (i + 1));
      dt[i] = 20.0 / N * (1.0 + 0.3 * (2.0 * (x - std::floor(x)) - 1.0));
    }
    const double plain = time_us([&] { sink = objective.evaluate(dt).fitness; }, budget);
    const double grad = time_us(
        [&] { sink = objective.evaluate(dt, true).max_velocity_gradient(0, 0); }, budget);
    timejerk::Evaluation e;
    timejerk::LimitConstraints c;
    const double cons = time_us(
        [&] {
          objective.limit_constraints(dt, {}, e, c);
          sink = c.value[0];
        },
        budget);
    objective.limit_constraints(dt, {}, e, c);
    std::printf(
        "{\"N\": %d, \"evaluate_us\": %.2f, \"evaluate_gradient_us\": %.2f, \"ratio\": %.3f, "
        "\"limit_constraints_us\": %.2f, \"constraint_rows\": %d, \"rows_with_gradient\": %d}\n",
        N, plain, grad, grad / plain, cons, static_cast<int>(c.value.size()), c.with_gradient);
  }
  return 0;
}
