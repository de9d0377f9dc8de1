// A planning task: a robot, a Cartesian path, the time scale that samples it, the joint limits
// and the fitness weights; it solves and caches the joint waypoints.
//
// Data flow: path + time scale s(t) -> poses at s(t_i), t_i = i T_uniform / N -> joint
// waypoints by IK with branch continuity (each waypoint is the IK solution closest to the
// previous one, the first the one closest to initial_configuration) -> TimeJerkObjective.
#pragma once

#include "timejerk/objective.hpp"
#include "timejerk/path.hpp"
#include "timejerk/robot.hpp"
#include "timejerk/scurve.hpp"

#include <Eigen/Core>

#include <optional>

namespace timejerk {

/// The largest TaskSettings::intervals (N).
inline constexpr int kMaxIntervals = 100000;

/// The settings of a Task, plain data. Limits take one entry (broadcast to every joint) or one
/// per joint.
struct TaskSettings {
  int intervals = 100;                    ///< N, the number of time intervals (N + 1 waypoints)
  double duration = 20.0;                 ///< T_uniform, duration of the S-curve time scale [s]
  double accel_fraction = 0.25;           ///< acceleration phase / duration of the S-curve [-]
  double jerk_fraction = 1.0 / 3.0;       ///< jerk phase / acceleration phase [-]
  Eigen::VectorXd vmax = Eigen::VectorXd::Constant(1, 1.0);  ///< joint velocity limit [rad/s]
  Eigen::VectorXd amax = Eigen::VectorXd::Constant(1, 2.0);  ///< joint acceleration limit [rad/s^2]
  std::optional<Eigen::VectorXd> jmax;    ///< optional joint jerk limit [rad/s^3]
  double a = 0.9;                         ///< weight of the total time T in the fitness [1/s]
  double b = 0.1;                         ///< weight of the jerk measure J in the fitness [s^3/rad]
  int degree = 7;                         ///< degree of the joint splines, 3, 5 or 7
  double max_joint_step = 0.25;           ///< largest joint change between neighbouring waypoints [rad]
};

/// An immutable planning task. Construction validates everything and solves the waypoints;
/// a Task that exists is reachable along its whole path on one IK branch.
class Task {
 public:
  /// Throws std::invalid_argument for malformed settings (naming the field) and
  /// UnreachableError when a waypoint cannot be reached, lies outside the joint position
  /// limits, or jumps more than max_joint_step from its neighbour (a singularity or a branch
  /// change on the way); the message names the waypoint index, the joint and the jump.
  Task(Robot robot, Path path, Eigen::VectorXd initial_configuration, TaskSettings settings = {});

  /// The paper's experiment on our own path (UR10; see paper_task.cpp for the geometry).
  static Task paper();

  /// A copy with other settings; the waypoints are re-solved only when the sampling changed
  /// (intervals, duration, S-curve fractions or max_joint_step).
  Task with_settings(const TaskSettings& settings) const;

  const Robot& robot() const { return robot_; }
  const Path& path() const { return path_; }
  const Eigen::VectorXd& initial_configuration() const { return initial_configuration_; }
  const TaskSettings& settings() const { return settings_; }
  /// vmax broadcast to (n,) [rad/s]; likewise amax [rad/s^2] and jmax [rad/s^3].
  const Eigen::VectorXd& vmax() const { return vmax_; }
  const Eigen::VectorXd& amax() const { return amax_; }
  const std::optional<Eigen::VectorXd>& jmax() const { return jmax_; }

  /// The S-curve s(t) over the path length and settings().duration.
  const SCurve& time_scale() const { return time_scale_; }
  /// (N,) all equal to duration / N [s].
  Eigen::VectorXd uniform_dt() const;
  /// (N+1,) the uniform sample times i * duration / N [s].
  Eigen::VectorXd times() const;
  /// (N+1,) the arc lengths s(t_i) of the waypoints [m].
  const Eigen::VectorXd& arc_lengths() const { return arc_lengths_; }
  /// (N+1, n) the joint waypoints [rad].
  const Eigen::MatrixXd& waypoints() const { return waypoints_; }
  /// The time-jerk objective over dt for these waypoints, limits, weights and degree.
  TimeJerkObjective objective() const;

 private:
  void broadcast_limits();       // broadcasts and checks the limits of settings_
  void solve_waypoints();   // arc_lengths_ and waypoints_ from time_scale_

  Robot robot_;
  Path path_;
  Eigen::VectorXd initial_configuration_;
  TaskSettings settings_;
  Eigen::VectorXd vmax_, amax_;
  std::optional<Eigen::VectorXd> jmax_;
  SCurve time_scale_;
  Eigen::VectorXd arc_lengths_;
  Eigen::MatrixXd waypoints_;
};

}  // namespace timejerk
