// The lagrangian engine's entry point: time alone on few intervals in two legs, else one run
// (lagrangian.cpp).
#include "lagrangian.hpp"

#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <limits>

namespace timejerk {

// Time alone on up to this many intervals (no torque rows) runs in two legs: the polish with
// kFirstLeg of the budget, then once more from its best point with the intervals at both rest
// ends reshaped (each end interval x kEndStretch, the kEndLayer - 1 next to it x kEndShrink).
// Why: the polish ends in a local optimum where the intervals next to a rest end stay long
// (Task.paper()'s waypoints: intervals 1-8 up to 35 % longer, the first 2 % shorter than
// SLSQP's optimum's; 1.0225x TOPP-RA from any start tried); shortening one of them alone
// raises the acceleration near the rest, together with a longer end interval it does not.
// Measured there (default budget 1000): 1.0225x -> 1.0140x in the same 1000 evaluations
// (bench_dense.py); a coarse level and N > kRestartUpTo (the dense paths) are not affected.
// The second leg's subproblems are kSecondLegInner L-BFGS evaluations long (the engine's 80
// elsewhere): from the reshaped ends the polish creeps, each short subproblem gaining less than
// the stop's 0.1 %, where longer ones carry on towards SLSQP's optimum. Task.paper()'s
// waypoints (default budget 1000; SLSQP's best of 10 starts 5.40112 s): 5.43157 s (0.57 %
// above) -> 5.41134 s (0.19 %); 120 / 200 / 240 gave 0.31 / 0.21 / 0.37 %, 160 in both legs
// 0.13 % but 10 % more evaluations on the M = 100 paths of bench_dense.py, where the first
// leg already ends within 0.05 % of their best of 10 starts.
constexpr int kRestartUpTo = 300;
constexpr double kFirstLeg = 0.3, kEndStretch = 1.1, kEndShrink = 0.8;
constexpr int kEndLayer = 3, kSecondLegInner = 160;

SqpResult lagrangian_minimize(const TimeJerkObjective& objective,
                              const Eigen::Ref<const Eigen::VectorXd>& start,
                              const SqpOptions& options, const TorqueConstraint* torque,
                              const ToolSpeedConstraint* tool) {
  const int N = objective.dimension();
  if (objective.b() > 0.0 || torque || tool || N > kRestartUpTo || N < 2 * kEndLayer + 2 ||
      options.max_evaluations < 20)
    return lagrangian_run(objective, start, options, torque, tool);
  SqpOptions leg = options;
  leg.max_evaluations = static_cast<int>(kFirstLeg * options.max_evaluations);
  SqpResult first = lagrangian_run(objective, start, leg, torque, tool);
  leg.max_evaluations = options.max_evaluations - first.evaluations;
  if (!first.feasible || leg.max_evaluations < 1) {
    if (first.feasible) return first;
    return lagrangian_run(objective, start, options, torque, tool);
  }
  Eigen::VectorXd from = first.dt;
  from[0] *= kEndStretch;
  from[N - 1] *= kEndStretch;
  for (int i = 1; i < kEndLayer; ++i) {
    from[i] *= kEndShrink;
    from[N - 1 - i] *= kEndShrink;
  }
  SqpResult second = lagrangian_run(objective, from, leg, torque, tool, kSecondLegInner,
                                    first.evaluation.fitness);
  const bool better = second.feasible && second.evaluation.fitness < first.evaluation.fitness;
  SqpResult out = better ? second : first;
  out.evaluations = first.evaluations + second.evaluations;
  out.history = first.history;
  const double best = out.history.empty() ? std::numeric_limits<double>::infinity()
                                          : out.history.back().best_fitness;
  for (SqpIteration it : second.history) {
    it.evaluation += first.evaluations;
    it.best_fitness = std::min(it.best_fitness, best);
    out.history.push_back(it);
  }
  if (!better) out.status = second.status == SqpStatus::max_evaluations ? second.status : out.status;
  out.message = concat(better ? second.message : first.message, " (two legs: ", first.evaluations,
                       " + ", second.evaluations, " evaluations, the ",
                       better ? "second" : "first", "'s end kept)");
  return out;
}

}  // namespace timejerk
