#include "timejerk/planner.hpp"

#include "timejerk/errors.hpp"
#include "timejerk/validate.hpp"

#include <chrono>
#include <limits>

namespace timejerk {

void validate(const PlanOptions& options) {
  require_positive(options.box_lo, "box_lo");
  require_positive(options.box_hi, "box_hi");
  if (!(options.box_hi > options.box_lo))
    argument_error("box_hi", "", "must be > box_lo, got box_lo = ", options.box_lo,
                   ", box_hi = ", options.box_hi);
  if (static_cast<int>(options.method) < 0 || static_cast<int>(options.method) >= kMethodCount)
    argument_error("method", "", "is not a valid Method, got ", static_cast<int>(options.method));
  if (is_swarm_method(options.method)) {
    SwarmOptions swarm = options.swarm;
    swarm.method = options.method;
    validate(swarm);
  }
}

namespace {

// The swarm's search over dt in the box; an interval vector the spline system cannot solve
// (timejerk::Error: dt ratios beyond ~1e7, far outside any sane box) ranks last instead of
// ending the run.
SwarmResult search(const TimeJerkObjective& objective, const Eigen::VectorXd& uniform,
                   const PlanOptions& options, const IterationCallback& callback) {
  SwarmOptions swarm = options.swarm;
  swarm.method = options.method;
  const ParticleSwarm optimizer(swarm);
  return optimizer.minimize(
      [&objective](const Eigen::Ref<const Eigen::VectorXd>& dt) {
        try {
          const Evaluation e = objective.evaluate(dt);
          return PointValue(e.fitness, e.violation);
        } catch (const Error&) {
          return PointValue(std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity());
        }
      },
      options.box_lo * uniform, options.box_hi * uniform, uniform, callback);
}

}  // namespace

Result optimize(const Task& task, const PlanOptions& options, const IterationCallback& callback) {
  validate(options);
  const auto start = std::chrono::steady_clock::now();
  const TimeJerkObjective objective = task.objective();
  const Eigen::VectorXd uniform = task.uniform_dt();

  SwarmResult run;
  if (options.method == Method::uniform) {
    run.x = uniform;
    run.evaluations = 1;
    run.seed = options.swarm.seed;
  } else {
    run = search(objective, uniform, options, callback);
  }
  Result result(Trajectory(task, run.x));
  result.method = options.method;
  result.evaluation = objective.evaluate(run.x);
  run.fitness = result.evaluation.fitness;  // the search saw the same (uniform: no search)
  run.violation = result.evaluation.violation;
  run.feasible = result.evaluation.feasible;
  result.swarm = std::move(run);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace timejerk
