// Internal: the augmented-Lagrangian engine of sqp_minimize (SqpAlgorithm::lagrangian), linear
// in the number of intervals per iteration.
#pragma once

#include "timejerk/optimize/sqp.hpp"

#include <limits>

namespace timejerk {

/// sqp_minimize with SqpAlgorithm::lagrangian (options validated, start checked); `torque`
/// (optional): its N rows are penalised beside the objective's (TorqueConstraint::penalize);
/// `tool` (optional, without process bands): likewise its tool-speed and tool-acceleration
/// rows (ToolSpeedConstraint::penalize), the uniform scale onto the limits counting them.
SqpResult lagrangian_minimize(const TimeJerkObjective& objective,
                              const Eigen::Ref<const Eigen::VectorXd>& start,
                              const SqpOptions& options,
                              const TorqueConstraint* torque = nullptr,
                              const ToolSpeedConstraint* tool = nullptr);

/// One run of the engine (lagrangian.cpp's header comment): lagrangian_minimize without its
/// two legs for time alone on few intervals (lagrangian_legs.cpp). `inner_evaluations`: the
/// L-BFGS evaluations per augmented-Lagrangian subproblem of the polish (0: the engine's
/// default, 80). `rival`: a fitness to beat; when the polish's first few subproblems
/// (kRivalSubproblems) have not found a certified point below it, the run ends there (status
/// stalled).
SqpResult lagrangian_run(const TimeJerkObjective& objective,
                         const Eigen::Ref<const Eigen::VectorXd>& start, const SqpOptions& options,
                         const TorqueConstraint* torque = nullptr,
                         const ToolSpeedConstraint* tool = nullptr, int inner_evaluations = 0,
                         double rival = std::numeric_limits<double>::infinity());

/// A time-alone start (N,) [s] by a forward-backward pass over the knots (TOPP on the knot
/// polyline: path speed limited by the velocity and acceleration limits with finite-difference
/// path derivatives, at rest at both ends, or with `moving_ends` at a moving end at the speed
/// of its velocity along the path's tangent), not yet certified.
Eigen::VectorXd forward_backward_start(const TimeJerkObjective& objective,
                                       bool moving_ends = false);

/// The knots of a coarser level (starts.cpp): 0, every `stride`-th knot, every rest knot,
/// N, ascending.
std::vector<int> coarse_knots(const TimeJerkObjective& objective, int stride);

/// Fine dt (N,) [s] summed onto the coarse intervals between `knots` (K,).
Eigen::VectorXd restrict_dt(const std::vector<int>& knots, const Eigen::VectorXd& dt);

/// Coarse interval lengths (K,) [s] between `knots` spread smoothly onto the fine intervals
/// (knots.back(),) [s]: a natural cubic spline of the rates (length per fine interval) in the
/// knot index, within [1/2, 2] of each coarse interval's own rate.
/// With `shape` (knots.back(),) > 0 [-]: the rates are per unit of shape instead of per fine
/// interval (a coarse interval's fine lengths in proportion to shape, smoothly across).
Eigen::VectorXd prolong_dt(const std::vector<int>& knots, const Eigen::VectorXd& coarse_dt,
                           const Eigen::VectorXd& shape = Eigen::VectorXd());

/// A shape for prolong_dt (knots.back(),) [-]: near the rest knots (both ends and every rest
/// knot; fully within `reach` intervals, fading out over the next 2 `reach`) the fine-scale
/// shape of the forward-backward pass (forward_backward_start over its own spread from the
/// coarse knots), 1 elsewhere.
Eigen::VectorXd rest_shape(const TimeJerkObjective& objective, const std::vector<int>& knots,
                           int reach);

/// With a full start state (SplineBoundary::start_higher, free knots 1..m): a start `x` (N,)
/// [s] whose first m + 1 intervals (the path's first interval, split at the free knots) are
/// re-laid in place as m short ones of 2.5 % of that interval each, then the rest of it.
void free_head(const TimeJerkObjective& objective, Eigen::VectorXd& x);

}  // namespace timejerk
