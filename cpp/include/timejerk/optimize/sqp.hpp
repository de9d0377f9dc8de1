// The gradient planner's engine (beyond the paper): a deterministic local NLP over the interval
// lengths dt, solved by NLopt with the objective's exact adjoint gradients.
//
//   minimise  fitness(dt)            over z = log(dt / reference), z in [log box_lo, log box_hi]
//   s.t.      c(dt) + margin <= 0    (LimitConstraints: per segment and limited quantity,
//                                     peak / limit - 1, with the peaks' gradients)
//
// The constraint model uses located peaks (smooth in dt); acceptance uses the certified bounds
// (TimeJerkObjective::evaluate): an iterate counts only if it is certified feasible, and the
// result is the best certified-feasible iterate seen. The margin (> the certification tolerance
// 1e-6) keeps the model's optimum certified feasible. From a feasible start the result is
// never worse than the start; an infeasible start is driven towards feasibility (the solvers
// accept infeasible iterates) and reported as SqpStatus::infeasible when no evaluated point was
// feasible.
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/objective/tool_speed_constraint.hpp"
#include "timejerk/objective/torque_constraint.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace timejerk {

/// NLopt algorithm of the SQP planner.
enum class SqpAlgorithm {
  slsqp,         ///< NLOPT_LD_SLSQP: sequential least-squares QP (BFGS Hessian)
  mma,           ///< NLOPT_LD_MMA: method of moving asymptotes
  ccsaq,         ///< NLOPT_LD_CCSAQ: conservative convex separable quadratic approximations
  /// NLOPT_AUGLAG with NLOPT_LD_LBFGS for the subproblems: on Task.paper() it reaches SLSQP's
  /// optimum in ~1.5x its evaluations but ~6x faster (SLSQP's dense QP over the 2N constraint
  /// rows costs ~1.5 ms per iteration at N = 100; benchmarks/README.md).
  auglag_lbfgs,
  /// Our augmented Lagrangian (not NLopt's AUGLAG): O(N) time and memory per iteration, for
  /// dense paths. Starts scaled onto the limits (for time alone also a forward-backward pass
  /// over the knots and a per-interval tightening), then the PHR augmented Lagrangian of the
  /// per-(quantity, segment, joint) peaks with NLopt's L-BFGS on the subproblems, the gradient
  /// of the whole Lagrangian from one weighted adjoint solve (no constraint Jacobian). Its rows
  /// are located from max(gradient_fraction, 0.9) of their limit; without a
  /// reference_interval its box is relative to the start scaled onto the limits; per_joint
  /// does not apply (its rows are always per joint).
  lagrangian,
  /// The default: lagrangian above 300 intervals (the NLopt engines' dense constraint
  /// Jacobian costs O(N^2) per evaluation there) and for time alone (b = 0) without torque
  /// rows from kLagrangianTimeAloneIntervals (within 0.2 % of SLSQP's optimum on
  /// Task.paper() in a tenth of its time); otherwise auglag_lbfgs when the fitness weighs the
  /// jerk (b > 0) and slsqp for time alone, where the objective is linear, every limit binds,
  /// and AUGLAG's penalty subproblems stall far from the optimum (8.45 s against SLSQP's
  /// 5.40 s on Task.paper()), and slsqp with process speeds (their two-sided
  /// tool-speed band, which AUGLAG ends just outside). A tool-speed or tool-acceleration limit
  /// without process speeds runs lagrangian at any N (its rows enter one weighted adjoint
  /// solve; the NLopt engines need their dense Jacobian, n adjoint columns per row).
  automatic,
};

/// From this many intervals `automatic` runs time alone (b = 0, no torque rows, no process
/// speeds) by the lagrangian engine (benchmarks/bench_dense.py part 3; below, SLSQP).
inline constexpr int kLagrangianTimeAloneIntervals = 48;

enum class SqpStatus {
  converged,        ///< the solver's tolerance test passed; `dt` certified feasible
  max_evaluations,  ///< stopped at max_evaluations (or max_time); `dt` the best feasible iterate
  stalled,          ///< the solver stopped early (round-off, line search failure); best kept
  infeasible,       ///< no evaluated point was certified feasible; `dt` the least violation
};

struct SqpOptions {
  SqpAlgorithm algorithm = SqpAlgorithm::automatic;
  /// The uniform interval the box is relative to [s]; 0: the mean of the start.
  double reference_interval = 0.0;
  double box_lo = 0.02;  ///< lower bound of every dt_i in reference intervals [-], > 0
  double box_hi = 5.0;   ///< upper bound of every dt_i in reference intervals [-], > box_lo
  double ftol_rel = 1e-8;  ///< stop when the fitness changes by less than this, relatively
  double xtol_rel = 1e-9;   ///< stop when log dt changes by less than this, relatively
  /// Lagrangian engine only, in [0, 1): its polish also ends at a subproblem that settled (the
  /// augmented Lagrangian's measure of infeasibility and complementarity below 1e-3) whose end,
  /// scaled onto the limits, is certified and within this (relative) of the end's own
  /// fitness; 0: only ftol_rel's test (which asks the multipliers to settle to 1e-6). 1e-4
  /// (splice's): 27-30 % fewer evaluations on splices onto 20 and 200 waypoints, within 1e-4
  /// of the converged fitness.
  double gap_rel = 0.0;
  int max_evaluations = 1000;  ///< objective+gradient evaluations, >= 1
  double max_time = 0.0;       ///< wall-clock cap [s]; 0: none
  /// The model's limits are (1 - margin) x limit, in [0, 0.5). The certified bounds sit at most
  /// 1e-6 relative above the located peaks, so margin > 1e-6 makes the converged point
  /// certified feasible.
  double margin = 1e-5;
  /// Constraint rows whose peak is below this fraction of its limit carry no gradient (their
  /// adjoint columns and peak searches are saved). Too high a fraction misleads SLSQP's linear
  /// model on long steps: on a 20-interval time-optimal task 0.9 stopped at 4.50 s where 0.5
  /// reaches the optimum 2.04 s.
  double gradient_fraction = 0.5;
  bool per_joint = false;  ///< one constraint per (quantity, segment, joint) instead of the max
                           ///< over the joints per (quantity, segment)
};

/// One objective+gradient evaluation of the run.
struct SqpIteration {
  int evaluation = 0;         ///< 1-based evaluation count
  double fitness = 0.0;       ///< fitness at this point
  double violation = 0.0;     ///< certified violation at this point (0 iff feasible)
  double best_fitness = 0.0;  ///< best certified-feasible fitness so far (+inf before the first)
};

struct SqpResult {
  SqpStatus status = SqpStatus::infeasible;
  std::string message;            ///< what stopped the run, in words
  Eigen::VectorXd dt;             ///< (N,) [s] the best certified-feasible iterate
  Evaluation evaluation;          ///< the objective at dt (plain: no gradient fields)
  bool feasible = false;          ///< dt certified feasible
  std::vector<SqpIteration> history;  ///< per evaluation, in order
  int evaluations = 0;            ///< objective+gradient evaluations
  SqpAlgorithm algorithm = SqpAlgorithm::automatic;  ///< the algorithm that ran (never automatic)
  int nlopt_result = 0;           ///< NLopt's nlopt_result code (diagnostics)
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const SqpOptions& options);

/// Minimises objective.fitness from `start` (N,) [s] (finite, > 0; clamped into the box).
/// Deterministic: the same inputs give bit-identical results. Throws std::invalid_argument for
/// bad arguments and timejerk::Error if the objective cannot be evaluated at the start.
/// `tool_speed` (optional): a tool-speed limit, N more rows after the torque rows
/// (tool_speed_constraint.hpp), accepted like them.
/// `torque` (optional): joint torque limits, N more constraint rows (sampled, see
/// torque_constraint.hpp); a point is then accepted only when its torque rows are <= 0 too, and
/// its violation adds their excesses. Every engine takes them: the NLopt engines as
/// constraints, lagrangian penalised beside the objective's rows (TorqueConstraint::penalize).
SqpResult sqp_minimize(const TimeJerkObjective& objective,
                       const Eigen::Ref<const Eigen::VectorXd>& start,
                       const SqpOptions& options = {},
                       const TorqueConstraint* torque = nullptr,
                       const ToolSpeedConstraint* tool_speed = nullptr);

}  // namespace timejerk
