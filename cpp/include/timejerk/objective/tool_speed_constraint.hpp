// A tool-speed limit as constraints of the planners over the interval lengths dt (beyond the
// paper): the speed of the flange origin along the executed path,
//   v(t) = |J_v(q(t)) q'(t)|,   v(t) <= tool_speed_max,
// J_v the position rows of the robot's geometric Jacobian.
//
// The rows follow the torque rows (torque_constraint.hpp): each interval j is sampled at
// `samples` equally spaced segment coordinates s (ends included), its sampled peak refined to
// the vertex of the parabola through it and its neighbours (and, for a row that gets a gradient,
// polished to the local maximum by Newton steps, where the fixed-s gradient is exact); row j is
//   c_j = max over the samples of interval j of v / tool_speed_max_planned - 1,
// where tool_speed_max_planned = (1 - kToolSpeedMargin) tool_speed_max leaves room for what the
// samples miss, so that the certified bound (cartesian_deviation.hpp, tool_speed_bound) holds
// the limit itself. The gradient is the chain rule through the spline's adjoint at fixed s:
// dv/dq' = u^T J_v, dv/dq = u^T d(J_v q')/dq (central differences of the Jacobian), u = v / |v|.
#pragma once

#include "timejerk/kinematics/robot.hpp"
#include "timejerk/objective/objective.hpp"

#include <Eigen/Core>

namespace timejerk {

/// Fraction of tool_speed_max the sampled rows leave free for the certified bound [-].
inline constexpr double kToolSpeedMargin = 2e-3;

class ToolSpeedConstraint {
 public:
  /// `tool_speed_max` finite and > 0 [m/s]; `samples` per interval in [2, 1000].
  ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples = 16);
  const Robot& robot() const { return robot_; }
  double tool_speed_max() const { return tool_speed_max_; }
  int samples() const { return samples_; }
  /// The N rows c_j at `dt` (N,) [s] for `objective`'s waypoints and their Jacobian (N, N)
  /// [1/s] for the rows at or above `fraction` - 1 (in [0, 1]).
  void evaluate(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
                double fraction, LimitConstraints& out) const;

 private:
  Robot robot_;
  double tool_speed_max_;
  int samples_;
};

}  // namespace timejerk
