#include "timejerk/plan/planner.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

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
  if (is_swarm_method(options.method) || options.method == Method::hpso_sqp) {
    SwarmOptions swarm = options.swarm;
    swarm.method = options.method == Method::hpso_sqp ? Method::hpso : options.method;
    validate(swarm);
  }
  if (is_sqp_method(options.method)) validate(options.sqp);
  if (options.start.size() > 0 && options.method != Method::sqp)
    argument_error("start", "", "is only used by method sqp, got method ",
                   to_string(options.method));
}

namespace {

// The swarm's search over dt in the box; an interval vector the spline system cannot solve
// (timejerk::Error: dt ratios beyond ~1e7, far outside any sane box) ranks last instead of
// ending the run.
SwarmResult search(const TimeJerkObjective& objective, const TorqueConstraint* torque,
                   const Eigen::VectorXd& uniform, const PlanOptions& options,
                   const IterationCallback& callback) {
  SwarmOptions swarm = options.swarm;
  swarm.method = options.method == Method::hpso_sqp ? Method::hpso : options.method;
  const ParticleSwarm optimizer(swarm);
  return optimizer.minimize(
      [&objective, torque](const Eigen::Ref<const Eigen::VectorXd>& dt) {
        try {
          const Evaluation e = objective.evaluate(dt);
          if (!torque) return PointValue(e.fitness, e.violation);
          LimitConstraints rows;  // the torque excesses join the violation
          torque->evaluate(objective, dt, 1.0, rows);
          return PointValue(e.fitness, e.violation + rows.value.cwiseMax(0.0).sum());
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
  SqpResult sqp;
  if (options.method == Method::uniform || options.method == Method::sqp) {
    run.x = uniform;
    run.evaluations = options.method == Method::uniform ? 1 : 0;
    run.seed = options.swarm.seed;
  } else {
    run = search(objective, task.torque(), uniform, options, callback);
  }
  if (is_sqp_method(options.method) && run.status != SwarmStatus::cancelled) {
    SqpOptions sqp_options = options.sqp;
    // The box [box_lo, box_hi] x reference must hold the baseline: a joint-space task's is not
    // uniform (its S-curve shape), and clamping its longest interval into a box around its
    // first one made a feasible start infeasible. For a Cartesian task every entry is equal.
    sqp_options.reference_interval = uniform.maxCoeff();
    const Eigen::VectorXd& from =
        options.method == Method::sqp && options.start.size() > 0 ? options.start : run.x;
    sqp = sqp_minimize(objective, from, sqp_options, task.torque());
    run.x = sqp.dt;
    run.evaluations += sqp.evaluations;
    for (const SqpIteration& it : sqp.history) run.history.push_back(it.best_fitness);
    run.iterations = static_cast<int>(run.history.size());
  }
  Result result(Trajectory(task, run.x));
  result.sqp = std::move(sqp);
  result.method = options.method;
  result.evaluation = objective.evaluate(run.x);
  if (task.torque()) {  // sampled torque limits join the acceptance (as in the planners)
    LimitConstraints rows;
    task.torque()->evaluate(objective, run.x, 1.0, rows);
    const double excess = rows.value.cwiseMax(0.0).sum();
    result.evaluation.violation += excess;
    result.evaluation.feasible = result.evaluation.feasible && excess == 0.0;
  }
  run.fitness = result.evaluation.fitness;  // the search saw the same (uniform: no search)
  run.violation = result.evaluation.violation;
  run.feasible = result.evaluation.feasible;
  result.swarm = std::move(run);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace timejerk
