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
// the limit itself.
//
// Process segments (Segment::speed, beyond the paper) add a band on the intervals that cover
// them: on interval j of a ProcessBand with speed v the upper row's limit is
// (1 + kProcessRipple - kProcessMargin) v (or the tool_speed_max row's, whichever is lower) and
// a lower row follows the N upper rows,
//   c = 1 - min over the samples of interval j of v / ((1 - kProcessRipple + kProcessMargin) v_p),
// its minimum located like the peaks. The gradient is the chain rule through the spline's adjoint at fixed s:
// dv/dq' = u^T J_v, dv/dq = u^T d(J_v q')/dq (central differences of the Jacobian), u = v / |v|.
//
// A tool-acceleration limit adds N more rows last, c_j = max over interval j of
// |p''| / ((1 - kToolAccelerationMargin) tool_acceleration_max) - 1, with p'' the flange
// acceleration exact from the Jacobian (tool_acceleration.hpp), located like the speed peaks;
// its gradient: dp''/dq'' = J_v, dp''/dq' by central differences (p'' is quadratic in q', so
// they are exact up to rounding), dp''/dq by central differences of the Jacobian.
#pragma once

#include "timejerk/kinematics/robot.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/objective/torque_constraint.hpp"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace timejerk {

/// Fraction of tool_speed_max the sampled rows leave free for the certified bound [-].
inline constexpr double kToolSpeedMargin = 2e-3;
/// The largest relative deviation of the tool speed from a process speed [-].
inline constexpr double kProcessRipple = 0.01;
/// Fraction of a process speed its rows leave free on each side for what the samples miss [-].
inline constexpr double kProcessMargin = 2e-3;
/// Fraction of tool_acceleration_max the sampled rows leave free for the certified bound [-].
inline constexpr double kToolAccelerationMargin = 2e-3;

/// The intervals first..last (0-based, inclusive) that cover process segment `segment`, whose
/// tool speed is `speed` [m/s].
struct ProcessBand {
  int segment = -1;
  int first = 0, last = -1;
  double speed = 0.0;
};

class ToolSpeedConstraint {
 public:
  /// `tool_speed_max` finite and > 0 [m/s]; `samples` per interval in [2, 1000].
  ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples = 16);
  /// With process bands (disjoint, in order, within 0..N-1 of the objective evaluated); the
  /// tool_speed_max may be +inf (none beside the bands).
  ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples,
                      std::vector<ProcessBand> bands);
  /// With a tool-acceleration limit `tool_acceleration_max` [m/s^2] (> 0; +inf: none) too.
  ToolSpeedConstraint(Robot robot, double tool_speed_max, int samples,
                      std::vector<ProcessBand> bands, double tool_acceleration_max);
  const Robot& robot() const { return robot_; }
  /// [m/s]; +inf when only process bands are planned.
  double tool_speed_max() const { return tool_speed_max_; }
  int samples() const { return samples_; }
  /// [m/s^2]; +inf without a tool-acceleration limit.
  double tool_acceleration_max() const { return tool_acceleration_max_; }
  const std::vector<ProcessBand>& bands() const { return bands_; }
  /// N + the number of intervals in the bands (+ N with a tool-acceleration limit): the row
  /// count for N intervals.
  int rows(int N) const;
  /// The rows(N) rows c (N upper rows, then the bands' lower rows, then with a
  /// tool-acceleration limit its N rows) at `dt` (N,) [s] for
  /// `objective`'s waypoints and their Jacobian (rows(N), N) [1/s] for the rows at or above `fraction` - 1 (in [0, 1]) and every band row.
  void evaluate(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
                double fraction, LimitConstraints& out) const;
  /// The rows(N) rows at `dt` into `rows`, and P = penalty(rows) with the gradient (N,) of
  /// sum_r w_r c_r, w = dP/dc fixed, from one adjoint solve with n columns (rows located from
  /// `fraction` - 1, as evaluate()): what the augmented-Lagrangian engine adds to
  /// TimeJerkObjective::penalized_limits, like TorqueConstraint::penalize.
  void penalize(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
                double fraction, const LimitPenalty& penalty, Eigen::VectorXd& rows,
                PenalizedTorque& out) const;

 private:
  void compute(const TimeJerkObjective& objective, const Eigen::Ref<const Eigen::VectorXd>& dt,
               double fraction, const LimitPenalty* penalty, LimitConstraints& out,
               PenalizedTorque* penalized) const;

  Robot robot_;
  double tool_speed_max_;
  int samples_;
  std::vector<ProcessBand> bands_;
  double tool_acceleration_max_ = std::numeric_limits<double>::infinity();
};

}  // namespace timejerk
