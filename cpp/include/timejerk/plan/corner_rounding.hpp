// Corner rounding (beyond the paper): a joint path with automatic knots passes its corners
// without stopping, jerk-limited, within its path tolerance, certified over continuous time.
//
// A C^1 curve through a corner of the polyline stays on it only if it stops there, so at path
// tolerance 0 every corner rests. At path_tolerance > 0, optimize() plans in rounds: each plans
// the layout with the candidate corners flowing (stretch_layout), certifies the deviation of
// each waypoint segment (path_deviation) and gives a corner next to a segment beyond the
// tolerance knots at path_tolerance from it on both neighbouring segments, in the next round at
// a quarter of that, then a stop. After kCornerRounds rounds the corners still failing stop
// and the others keep flowing. With up to kRestLayoutCorners corners (or when nothing flowing
// holds the tolerance) the stop-at-every-corner plan competes; the best certified-feasible
// fitness within the tolerance is kept, and its task records the choice (Task::corner_choice).
// The same on a task and in timejerk.retime: one routine.
#pragma once

#include "timejerk/plan/planner.hpp"

namespace timejerk {

/// Rounds of corner choice at path tolerance > 0 (each plans once, or twice by plan_time_alone).
inline constexpr int kCornerRounds = 6;
/// Time alone by the default SQP on a joint path with torque limits (plan_time_alone; without
/// them from kLagrangianBesideIntervals): from this many intervals on the O(N) lagrangian
/// engine alone (both NLopt engines form a dense constraint Jacobian per
/// evaluation, SLSQP's dense QP grows as N^3, and both end in local optima near their
/// baseline on dense paths: a recorded 200-waypoint path ended at 1.46x TOPP-RA, the
/// lagrangian engine at 1.005x; at M = 50 and 100 it reaches their duration to 2e-4 in a fifth
/// to a sixteenth of their CPU time; benchmarks/bench_dense.py part 4).
inline constexpr int kLagrangianMinIntervals = 120;
/// From this many intervals the lagrangian engine alone without torque rows (its two legs end
/// within 0.2 % of SLSQP's best of 10 starts on Task.paper()'s 101 waypoints and within 0.4 %
/// of SLSQP on bench_dense.py's paths of 49-121 waypoints), and with torque rows up to
/// kLagrangianMinIntervals the better of it and the automatic choice (SLSQP); below, the
/// better of AUGLAG+LBFGS and SLSQP (neither wins everywhere on short joint paths: SLSQP
/// reaches 0.99x TOPP-RA on Task.paper()'s waypoints where AUGLAG stops at 1.5x, AUGLAG 1.02x
/// on a Panda path where SLSQP stops at 1.6x; benchmarks/bench_retime.py).
inline constexpr int kLagrangianBesideIntervals = kLagrangianTimeAloneIntervals;

/// Whether optimize() chooses the corners of `task` (optimize_corners), whatever the method (as
/// a Cartesian tolerance chooses N): a joint-space task with automatic knots whose corners are
/// not chosen yet (Task::corner_choice). Method uniform then times every round's layout by its
/// baseline (one evaluation each).
bool chooses_corners(const Task& task);

/// One plan of `task` at its own knots. Time alone (b = 0) of a joint-space task by method sqp
/// with the automatic algorithm and no start: by the interval count and the torque rows, the
/// lagrangian engine alone, or the better (feasible first, then shorter) of two engines, both
/// from the baseline (kLagrangianMinIntervals, kLagrangianBesideIntervals). Otherwise
/// optimize()'s plan at these
/// knots.
Result plan_time_alone(const Task& task, const PlanOptions& options,
                       const IterationCallback& callback = {});

/// Whether optimize() plans `task` by plan_layout: a joint-space task with automatic knots
/// (whose corners are chosen: Task::corner_choice).
bool plans_layout(const Task& task);

/// One plan of a joint-space task with automatic knots at its own layout (what each corner
/// round plans, so that the result's task planned again gives the same plan). With every
/// corner at rest, time alone's rest_layout (up to kRestLayoutCorners corners, no torque or
/// tool-speed limits) is timed by its knots (method uniform: no optimiser runs, each stretch
/// is near its time optimum) when `options` would plan it by the default SQP (method sqp,
/// automatic algorithm, no start) and that is feasible; otherwise plan_time_alone.
Result plan_layout(const Task& task, const PlanOptions& options,
                   const IterationCallback& callback = {});

/// The corner rounds of `task` (see the header comment; chooses_corners must hold): the best
/// plan within task.settings().path_tolerance (tolerance 0, or no corner: the
/// stop-at-every-corner plan alone), each layout planned by plan_layout. Its trajectory's
/// task has the corner choice. ArgumentError for a start (its size is the layout's N).
Result optimize_corners(const Task& task, const PlanOptions& options,
                        const IterationCallback& callback = {});

}  // namespace timejerk
