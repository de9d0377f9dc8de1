// Internal: the SQP's start under a tool-speed or tool-acceleration limit (planner.cpp).
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/objective/tool_speed_constraint.hpp"

#include <Eigen/Core>

namespace timejerk::detail {

/// A start that already respects the tool rows: each interval of `dt` (N,) [s] scaled by its
/// own largest ratio (peak / limit)^(1/d) over the tool rows (speed d = 1, acceleration d = 2)
/// and the certified joint limits (velocity 1, acceleration 2, jerk 3) -- damped Jacobi steps
/// towards "every interval touches a limit", smoothed over neighbours -- then the whole scaled
/// uniformly onto the limits (a time scale s divides the tool speed by s and its acceleration
/// by s^2 exactly). Each iterate is judged by its duration after that uniform scale; the best
/// is returned, scaled (feasible when the uniform scale reaches the limits). Process bands
/// (two-sided rows) are left to the caller: their intervals keep the ratio 1.
Eigen::VectorXd tool_start(const TimeJerkObjective& objective, const ToolSpeedConstraint& tool,
                           Eigen::VectorXd dt, int iterations = 40);

}  // namespace timejerk::detail
