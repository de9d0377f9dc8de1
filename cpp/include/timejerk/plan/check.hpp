// check_trajectory(): what every exported trajectory goes through. Dense sampling and the
// certified maxima against the task's limits, and the deviation of the executed tool path
// FK(q(t)) from the task's Cartesian path between the waypoints.
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/plan/cartesian_deviation.hpp"
#include "timejerk/plan/trajectory.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// An end acceleration step above this fraction of amax breaks a jmax (a step is an unbounded
/// jerk); below it, it is the rounding of a spline that ends at rest.
inline constexpr double kEndStepTolerance = 1e-9;

/// The tool speed on one process segment (Segment::speed), certified over continuous time on
/// the window of the intervals that cover it (its speed band, Task::tool_speed()->bands()):
/// the lowest and highest tool speed there (tool_speed_range, tool_bounds.hpp, refined to
/// kProcessCertificateTolerance of the process speed).
struct ProcessCertificate {
  int segment = -1;         ///< 0-based path segment
  double speed = 0.0;       ///< process speed [m/s]
  double minimum = 0.0;     ///< certified lowest tool speed in the window [m/s]
  double maximum = 0.0;     ///< certified highest tool speed in the window [m/s]
  /// certified max |v / speed - 1| over the window [-]: max(maximum / speed - 1,
  /// 1 - minimum / speed); within_limits needs it <= kProcessRipple
  double ripple = 0.0;
  double spread = 0.0;      ///< (maximum - minimum) / speed [-]
  double attained_minimum = 0.0, attained_maximum = 0.0;  ///< at evaluated points [m/s]
  double start_time = 0.0;  ///< window start (the first covering interval's knot) [s]
  double end_time = 0.0;    ///< window end [s]
  int evaluations = 0;      ///< Jacobian evaluations
};

/// The certified process-speed range is refined to this fraction of the process speed [-].
inline constexpr double kProcessCertificateTolerance = 1e-5;

/// What check() found: sampled and certified maxima against the task's limits, and how far the
/// executed tool path strays from the task's path.
struct TrajectoryCheck {
  double rate_hz = 0.0;                ///< sampling rate [Hz]
  Eigen::VectorXd sampled_max_velocity, sampled_max_acceleration, sampled_max_jerk;  ///< (n,)
  Evaluation certified;                ///< the objective at dt (certified maxima over continuous time)
  /// (n,) max |q''| at t = 0 and t = T [rad/s^2]: the robot holds still before and after, so this
  /// is a step in acceleration (an unbounded jerk). 0 for degrees 5 and 7 (they start and end at
  /// rest in velocity and acceleration); degree 3 clamps only the velocity.
  Eigen::VectorXd end_acceleration_step;
  /// (n, 2) certified lowest and highest position per joint over [0, T] [rad]
  /// (JointSpline::position_range), and the position limits they are checked against (n, 2)
  /// [rad] (Task::position_limits: the robot's and the task's, +-inf where none)
  Eigen::MatrixX2d position_range, position_limits;
  bool within_position_limits = false;  ///< position_range within position_limits
  /// every limit of the task holds: the certified maxima (hence every sample) within vmax, amax
  /// (and jmax), the certified position range within position_limits and, with a jmax, no
  /// end_acceleration_step (above kEndStepTolerance amax)
  bool within_limits = false;
  /// With torque limits (Task::torque(), else empty), per joint: the largest attained
  /// |tau| / torque_max [-] (over the samples at `rate` and the certified bound's evaluations),
  /// its time [s] and the torque there (signed) [N m].
  Eigen::VectorXd torque_ratio, torque_time, torque_peak;
  /// With torque limits, per joint: the certified bound of |tau| / torque_max over continuous
  /// time [-] (certify_torque, torque_bound.hpp: at most 1e-3 relative above the attained peak
  /// where it converges); within_limits also needs every bound <= 1.
  Eigen::VectorXd torque_bound;
  double max_position_deviation = 0.0;     ///< max distance of FK(q(t)) from the path [m]
  double max_orientation_deviation = 0.0;  ///< max rotation angle from the path's orientation there [rad]
  double worst_time = 0.0;             ///< t of the largest position deviation [s]
  /// A Cartesian task: the deviation certified over continuous time (cartesian_deviation.hpp),
  /// never below the sampled maxima above; within_limits also needs it within the task's
  /// tolerance and orientation_tolerance, when given.
  CartesianDeviation certified_deviation;
  bool within_tolerance = true;        ///< certified_deviation within the task's tolerances
  /// With a robot: the certified peak tool (flange) speed and where it was attained
  /// (tool_speed_bound; to 1e-3 relative with a tool_speed_max, else 1e-2); within_limits also
  /// needs tool_speed.certified <= tool_speed_max.
  ToolSpeedBound tool_speed;
  /// With a robot: the certified peak tool acceleration |p''| (tool_acceleration_bound; to
  /// 1e-3 relative with a tool_acceleration_max, else 1e-2); within_limits also needs
  /// tool_acceleration.certified <= tool_acceleration_max.
  ToolAccelerationBound tool_acceleration;
  /// One per process segment (in path order; empty without them); within_limits also needs
  /// every ripple <= kProcessRipple.
  std::vector<ProcessCertificate> process;
  bool within_process = true;  ///< every process ripple <= kProcessRipple (true without one)
  /// A joint-space task: the certified max distance [rad] in joint space of q(t) from the
  /// polyline of the user's waypoints (path_deviation.hpp); 0 for a Cartesian task.
  double max_joint_deviation = 0.0;
  /// A joint-space task with a path tolerance (TaskSettings::path_tolerance): whether
  /// max_joint_deviation is within it (up to kPathToleranceRounding); true without one. Not
  /// part of within_limits (the velocity, acceleration, jerk, position and torque limits).
  bool within_path_tolerance = true;
};

/// The rounding [rad] a path tolerance holds up to (path tolerance 0: on the polyline; the
/// certified deviation's own atol is 1e-12).
inline constexpr double kPathToleranceRounding = 1e-9;

/// Samples `trajectory` at `rate` [Hz] (> 0; default 1 kHz). Each sample's tool position is
/// compared with the closest point of the path between the arc lengths of its waypoint interval
/// (widened by one interval each side), found by golden-section search to 1e-12 m (or to the
/// rounding of the arc length on paths longer than ~8 km).
TrajectoryCheck check_trajectory(const Trajectory& trajectory, double rate = 1000.0);

}  // namespace timejerk
