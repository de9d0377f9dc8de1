// check_trajectory(): what every exported trajectory goes through. Dense sampling and the
// certified maxima against the task's limits, and the deviation of the executed tool path
// FK(q(t)) from the task's Cartesian path between the waypoints.
#pragma once

#include "timejerk/objective/objective.hpp"
#include "timejerk/plan/trajectory.hpp"

#include <Eigen/Core>

#include <memory>

namespace timejerk {

/// What check() found: sampled and certified maxima against the task's limits, and how far the
/// executed tool path strays from the task's path.
struct TrajectoryCheck {
  double rate = 0.0;                   ///< sampling rate [Hz]
  Eigen::VectorXd sampled_max_velocity, sampled_max_acceleration, sampled_max_jerk;  ///< (n,)
  Evaluation certified;                ///< the objective at dt (certified maxima over continuous time)
  /// (n,) max |q''| at t = 0 and t = T [rad/s^2]: the robot holds still before and after, so this
  /// is a step in acceleration (an unbounded jerk). 0 for degrees 5 and 7 (they start and end at
  /// rest in velocity and acceleration); degree 3 clamps only the velocity.
  Eigen::VectorXd end_acceleration_step;
  /// the certified maxima (hence every sample) within the limits and, with a jmax, no
  /// end_acceleration_step (above 1e-9 amax)
  bool within_limits = false;
  double max_position_deviation = 0.0;     ///< max distance of FK(q(t)) from the path [m]
  double max_orientation_deviation = 0.0;  ///< max rotation angle from the path's orientation there [rad]
  double worst_time = 0.0;             ///< t of the largest position deviation [s]
  /// A joint-space task: the certified max distance [rad] in joint space of q(t) from the
  /// polyline of the user's waypoints (path_deviation.hpp); 0 for a Cartesian task.
  double max_joint_deviation = 0.0;
  std::shared_ptr<const Trajectory> trajectory;  ///< what was checked (for the controller certificate)
};

/// Samples `trajectory` at `rate` [Hz] (> 0; default 1 kHz). Each sample's tool position is
/// compared with the closest point of the path between the arc lengths of its waypoint interval
/// (widened by one interval each side), found by golden-section search to 1e-12 m (or to the
/// rounding of the arc length on paths longer than ~8 km).
TrajectoryCheck check_trajectory(const Trajectory& trajectory, double rate = 1000.0);

}  // namespace timejerk
