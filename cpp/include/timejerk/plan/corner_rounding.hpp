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
/// Up to this many intervals, time alone by the default SQP plans with both SLSQP and
/// AUGLAG+LBFGS and keeps the better (plan_time_alone); above, the automatic choice alone (the
/// O(N) lagrangian engine: both NLopt engines form a dense constraint Jacobian per evaluation,
/// and SLSQP's dense QP grows as N^3: 0.9 s at N = 99, ~9 min at 999).
inline constexpr int kSlsqpMaxIntervals = 300;

/// Whether optimize() chooses the corners of `task` (optimize_corners), whatever the method (as
/// a Cartesian tolerance chooses N): a joint-space task with automatic knots whose corners are
/// not chosen yet (Task::corner_choice). Method uniform then times every round's layout by its
/// baseline (one evaluation each).
bool chooses_corners(const Task& task);

/// One plan of `task` at its own knots. Time alone (b = 0) by method sqp with the automatic
/// algorithm and no start, up to kSlsqpMaxIntervals intervals: the better (feasible first,
/// then shorter) of AUGLAG+LBFGS and the automatic choice (SLSQP), both from the baseline;
/// neither wins everywhere on joint paths (benchmarks/bench_retime.py). Otherwise optimize()'s
/// plan at these knots.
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
