// A Cartesian task with a moving start or end state (beyond the paper, whose tasks start and
// end at rest): its waypoints sample a time scale that starts and ends at the path speeds
// those states imply, so that they are spaced as the motion runs, not as from rest.
#include "timejerk/task/task.hpp"

#include "timejerk/common/errors.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

namespace timejerk {

namespace {

// The path's angular velocity per metre of travel at s, in the base frame [rad/m]: the slerp
// within a segment turns at a constant rate, so a difference over a small step is exact to
// rounding.
Eigen::Vector3d turn_per_metre(const Path& path, double s) {
  const auto [index, local] = path.locate(s);
  const double length = timejerk::length(path.segments()[index]);
  const double h = 1e-3 * length;
  const double from = local + h <= length ? s : s - h;
  Eigen::Quaterniond dq = path.orientation(from + h) * path.orientation(from).conjugate();
  if (dq.w() < 0.0) dq.coeffs() *= -1.0;
  const Eigen::AngleAxisd turn(dq);
  return turn.axis() * (turn.angle() / h);
}

// The path's curvature vector d(tangent)/ds at s [1/m]: zero on a line, 1/r towards the centre
// on an arc (exact, from the segment's own geometry).
Eigen::Vector3d curvature(const Path& path, double s) {
  const auto [index, local] = path.locate(s);
  const Segment& segment = path.segments()[index];
  if (const auto* arc = std::get_if<Arc>(&segment))
    return (arc->center() - arc->position(local)) / (arc->radius() * arc->radius());
  return Eigen::Vector3d::Zero();
}

// The path motion of the joint state (q, qd, qdd) at arc length s.
PathMotion path_motion(const Robot& robot, const Path& path, double s, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const Eigen::MatrixXd J = robot.jacobian(q);
  const Eigen::Vector3d v = J.topRows(3) * qd, w = J.bottomRows(3) * qd;
  Eigen::Vector3d a = J.topRows(3) * qdd;
  const double rate = qd.cwiseAbs().maxCoeff();
  if (rate > 0.0) {  // + dJ/dt qd, by a central difference along qd (error ~ h^2)
    const double h = 1e-5 / rate;
    a += (robot.jacobian(q + h * qd) - robot.jacobian(q - h * qd)).topRows(3) * qd / (2.0 * h);
  }
  const Eigen::Vector3d t = path.tangent(s);
  PathMotion m;
  m.speed = t.dot(v);
  m.acceleration = t.dot(a);  // an arc's centripetal part is normal to t
  m.across = (v - m.speed * t).norm();
  // what is left of the tool's acceleration once the path's own is taken out: s'' along the
  // tangent and the centripetal s'^2 kappa n that its curvature needs at this speed
  m.acceleration_across = (a - m.acceleration * t - m.speed * m.speed * curvature(path, s)).norm();
  m.tool_acceleration = a.norm();
  m.turn_across = (w - m.speed * turn_per_metre(path, s)).norm();
  return m;
}

}  // namespace

void Task::moving_time_scale_from_states() {
  moving_scale_.reset();
  start_motion_ = end_motion_ = PathMotion{};
  if (boundary_.rest()) return;  // the paper's S-curve, unchanged
  const double length = path_->length();
  auto motion = [&](const RowMatrixXd& state, double s, const Eigen::VectorXd& q,
                    const std::string& end) {
    if (state.size() == 0) return PathMotion{};
    PathMotion m = path_motion(*robot_, *path_, s, q, state.row(0).transpose(),
                               state.row(1).transpose());
    const double allowed = kAcrossPathSpeed + kAcrossPathRelative * std::abs(m.speed);
    const Eigen::Vector3d t = path_->tangent(s);
    if (m.across > allowed || m.speed < -allowed)
      throw BoundaryStateError(
          concat(end, " state cannot be followed along the path: it moves the tool ",
                 m.across, " m/s across the path and ", m.speed, " m/s along it (tangent [",
                 t[0], ", ", t[1], ", ", t[2], "] at s = ", s, " m), more than ", allowed,
                 " m/s across or against it by ", std::max(m.across, -m.speed) - allowed,
                 " m/s; a Cartesian task must ", end == "start" ? "start" : "end",
                 " along the running motion"),
          end, -1, "path deviation", std::max(m.across, -m.speed), allowed);
    const double turn = kAcrossPathTurn + kAcrossPathRelative * (state.row(0).size() ?
        (robot_->jacobian(q).bottomRows(3) * state.row(0).transpose()).norm() : 0.0);
    if (m.turn_across > turn)
      throw BoundaryStateError(
          concat(end, " state cannot be followed along the path: it turns the tool ",
                 m.turn_across, " rad/s away from the path's orientation, more than ", turn,
                 " rad/s by ", m.turn_across - turn, " rad/s; a Cartesian task must ",
                 end == "start" ? "start" : "end", " along the running motion"),
          end, -1, "orientation deviation", m.turn_across, turn);
    // An acceleration across the path is held to the across speed a state may have: over the
    // time scale's first (last) jerk phase Tj, in which it turns the state's path acceleration
    // s'' into its own, an across acceleration a adds a Tj of speed across the path, which must
    // stay within `allowed` (a state that would be refused for its speed Tj later is refused
    // now). Tj does not depend on N, so a tolerance search that changes N never meets this
    // check half-way. The relative part is the speed check's: kAcrossPathRelative of the
    // tool's whole acceleration (the running plan's own bend about its path between waypoints
    // and J q'' rounding).
    const double tj = settings_.duration * settings_.accel_fraction * settings_.jerk_fraction;
    const double accel_allowed = allowed / tj + kAcrossPathRelative * m.tool_acceleration;
    if (m.acceleration_across > accel_allowed)
      throw BoundaryStateError(
          concat(end, " state cannot be followed along the path: it accelerates the tool ",
                 m.acceleration_across, " m/s^2 across the path (beyond the centripetal ",
                 m.speed * m.speed * curvature(*path_, s).norm(), " m/s^2 of its curvature at ",
                 m.speed, " m/s along it, s = ", s, " m), more than ", accel_allowed,
                 " m/s^2 by ", m.acceleration_across - accel_allowed,
                 " m/s^2; a Cartesian task must ", end == "start" ? "start" : "end",
                 " along the running motion"),
          end, -1, "path deviation acceleration", m.acceleration_across, accel_allowed);
    m.speed = std::max(0.0, m.speed);
    return m;
  };
  if (boundary_.start.size() != 0) {
    Eigen::VectorXd q0;
    try {
      q0 = robot_->ik(path_->pose(0.0), initial_configuration_);
    } catch (const UnreachableError&) {
      return;  // solve_waypoints words it for waypoint 0
    }
    start_motion_ = motion(boundary_.start, 0.0, q0, "start");
  }
  if (boundary_.end.size() != 0) {
    solve_waypoints();  // on the rest S-curve: the branch at the end
    end_motion_ = motion(boundary_.end, length,
                         waypoints_.row(waypoints_.rows() - 1).transpose(), "end");
  }
  moving_scale_.emplace(length, settings_.duration,
                        MovingSCurve::Ends{start_motion_.speed, start_motion_.acceleration},
                        MovingSCurve::Ends{end_motion_.speed, end_motion_.acceleration},
                        settings_.accel_fraction, settings_.jerk_fraction);
}

}  // namespace timejerk
