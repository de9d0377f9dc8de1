// Internal: the augmented-Lagrangian engine of sqp_minimize (SqpAlgorithm::lagrangian), linear
// in the number of intervals per iteration.
#pragma once

#include "timejerk/optimize/sqp.hpp"

namespace timejerk {

/// sqp_minimize with SqpAlgorithm::lagrangian (options validated, start checked); `torque`
/// (optional): its N rows are penalised beside the objective's (TorqueConstraint::penalize).
SqpResult lagrangian_minimize(const TimeJerkObjective& objective,
                              const Eigen::Ref<const Eigen::VectorXd>& start,
                              const SqpOptions& options,
                              const TorqueConstraint* torque = nullptr);

/// A time-alone start (N,) [s] by a forward-backward pass over the knots (TOPP on the knot
/// polyline: path speed limited by the velocity and acceleration limits with finite-difference
/// path derivatives, at rest at both ends), not yet certified.
Eigen::VectorXd forward_backward_start(const TimeJerkObjective& objective);

}  // namespace timejerk
