// optimize(): a Task's time-jerk objective minimised over the interval lengths dt by the gradient
// planner (SQP, the default; beyond the paper), the particle swarm (PSO or HPSO, the paper's),
// HPSO polished by the SQP, or the uniform baseline.
//
// The search box for dt is [box_lo, box_hi] x the uniform interval T_uniform / N (the paper
// gives none; the default [0.25, 2] lets an interval shrink to a quarter or double). The
// baseline point of Initialization::box_with_baseline / ::around is the uniform dt, so with the
// default initialisation a run never ends worse than the uniform trajectory (when it is feasible).
#pragma once

#include "timejerk/optimize/method.hpp"
#include "timejerk/plan/cartesian_deviation.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/optimize/sqp.hpp"
#include "timejerk/optimize/swarm.hpp"
#include "timejerk/task/task.hpp"
#include "timejerk/plan/trajectory.hpp"

#include <Eigen/Core>

#include <utility>

namespace timejerk {

/// Options of optimize(), plain data.
struct PlanOptions {
  /// uniform, pso, hpso, sqp or hpso_sqp; default sqp (beyond the paper: the gradient planner;
  /// the paper's experiment names hpso and pso explicitly)
  Method method = Method::sqp;
  SwarmOptions swarm;   ///< particles, iterations, seed, threads, ... (its `method` is set from `method`)
  double box_lo = 0.25;  ///< lower bound of every dt_i, in uniform intervals [-], > 0
  double box_hi = 2.0;   ///< upper bound of every dt_i, in uniform intervals [-], > box_lo
  /// The SQP's options (sqp, hpso_sqp; beyond the paper). Its box is its own (default
  /// [0.02, 5] x uniform: the optimum of Task.paper() uses intervals down to 0.14 x uniform);
  /// its reference_interval is set to the baseline's longest interval (the uniform one of a
  /// Cartesian task), so that the box holds the baseline.
  SqpOptions sqp;
  /// Start of the SQP (method sqp): (N,) [s], or empty for the uniform dt.
  Eigen::VectorXd start;
};

/// Checks the box, the method and, for a swarm method, the swarm options with that method
/// (what optimize() checks first); ArgumentError naming the option.
void validate(const PlanOptions& options);

/// The outcome of optimize(). The search's own outcome is `swarm` (for uniform: x = the uniform
/// dt, one evaluation, no iterations), kept whole rather than copied field by field.
///
/// For sqp and hpso_sqp, `swarm` summarises the whole plan: x = dt, evaluations = the swarm's
/// (hpso_sqp) plus the SQP's objective+gradient evaluations, history = the swarm's best per
/// iteration (hpso_sqp) followed by the SQP's best certified-feasible fitness per evaluation,
/// iterations = history.size(); `sqp` holds the SQP run itself (status, message, history).
struct Result {
  explicit Result(Trajectory trajectory_) : trajectory(std::move(trajectory_)) {}
  Method method = Method::hpso;
  SwarmResult swarm;      ///< x = dt (N,) [s], status, iterations, evaluations, history, seed
  SqpResult sqp;          ///< the SQP run (sqp, hpso_sqp); default-constructed otherwise
  Evaluation evaluation;  ///< the objective at dt: T, J, fitness, certified maxima, feasibility
  double wall_time = 0.0;  ///< of the whole plan (search, evaluation, trajectory) [s]
  Trajectory trajectory;   ///< the joint trajectory through the task's waypoints at dt
  /// With a tolerance (TaskSettings::tolerance or orientation_tolerance): the certified
  /// deviation of the trajectory from the path (cartesian_deviation.hpp); zero otherwise.
  CartesianDeviation deviation;
  /// With a tolerance that chooses N: one row per N planned, in order: N, the certified
  /// position [m] and orientation [rad] deviation (k, 3); the plan kept is the smallest N
  /// within the tolerances. Empty otherwise.
  Eigen::MatrixXd interval_search;
  /// (N,) the planned interval lengths [s]: the trajectory's, whichever method planned it
  const Eigen::VectorXd& dt() const { return trajectory.dt(); }
};

/// Plans `task` with `options`. With a tolerance on a Cartesian task (and intervals not fixed),
/// it plans at N = task.settings().intervals first, then at N from a power-law fit of the
/// certified deviation against N (bisecting when the fit leaves the bracket), until the
/// smallest N within the tolerances is known to 2 % (at most 16 plans), then probes 0.82, 0.86,
/// 0.9, 0.94, 0.97 of it, smallest first (the certified deviation of an optimised dt is not
/// monotone in N: each N has its own optimum); the result's task then
/// has that N. timejerk::Error when kMaxIntervals does not meet the tolerance. An N whose plan
/// cannot hold a process speed (ProcessSpeedError) counts as outside the tolerance; the error is
/// rethrown when no N is within.
/// A task with process segments (Segment::speed) whose plan is not feasible throws
/// ProcessSpeedError naming the segment and the first failing interval (method uniform: no).
/// Otherwise:  `callback` is called once per swarm iteration (false cancels:
/// the result then holds the best point so far, status cancelled; hpso_sqp then skips the
/// SQP). Throws std::invalid_argument for bad options. The SQP's result is certified feasible
/// unless no evaluated point was (then sqp.status is SqpStatus::infeasible and the trajectory
/// is the least-violating point, as for the swarm methods).
Result optimize(const Task& task, const PlanOptions& options = {},
                const IterationCallback& callback = {});

}  // namespace timejerk
