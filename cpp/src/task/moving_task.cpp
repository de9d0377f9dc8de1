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

// The tool's acceleration J q'' + dJ/dt q' [m/s^2] (dJ/dt by a central difference along qd).
Eigen::Vector3d tool_acceleration(const Robot& robot, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  Eigen::Vector3d a = robot.jacobian(q).topRows(3) * qdd;
  const double rate = qd.cwiseAbs().maxCoeff();
  if (rate > 0.0) {  // error ~ h^2
    const double h = 1e-5 / rate;
    a += (robot.jacobian(q + h * qd) - robot.jacobian(q - h * qd)).topRows(3) * qd / (2.0 * h);
  }
  return a;
}

// The peak [m] of x(t) = v t + a t^2 / 2 - j t^3 / 6 over t >= 0 (j > 0), at t* where
// x' = v + a t - j t^2 / 2 returns to zero; zero when x' starts and stays negative.
double peak_under_jerk(double v, double a, double j) {
  const double d = a * a + 2.0 * j * v;
  if (d <= 0.0 || (v <= 0.0 && a <= 0.0)) return 0.0;
  const double t = (a + std::sqrt(d)) / j;
  return std::max(0.0, t * (v + t * (a / 2.0 - j * t / 6.0)));
}

}  // namespace

double least_across_deviation(const Robot& robot, const Path& path, double s,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd, const Eigen::VectorXd& amax,
                              const std::optional<Eigen::VectorXd>& jmax, bool reversed) {
  const Eigen::MatrixXd J = robot.jacobian(q).topRows(3);
  const Eigen::Vector3d t = path.tangent(s);
  const Eigen::Vector3d v = J * qd, a = tool_acceleration(robot, q, qd, qdd);
  const double speed = t.dot(v);
  const Eigen::Vector3d a_across = a - t.dot(a) * t - speed * speed * curvature(path, s);
  // in reversed time the velocity changes sign and the acceleration keeps it
  const Eigen::Vector3d v_across = (reversed ? -1.0 : 1.0) * (v - speed * t);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  // r, the tool's jerk with q''' = 0: a central difference of the tool's acceleration along
  // the state's motion with q''' = 0, q + q' t + q'' t^2 / 2 (error ~ h^2); and dJ/dt q'
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  const double rate = std::max(qd.cwiseAbs().maxCoeff(), std::sqrt(qdd.cwiseAbs().maxCoeff()));
  if (rate > 0.0) {
    const double h = 1e-3 / rate;
    auto accel_at = [&](double dt) {
      return tool_acceleration(robot, q + dt * qd + 0.5 * dt * dt * qdd, qd + dt * qdd, qdd);
    };
    r = (reversed ? -1.0 : 1.0) * (accel_at(h) - accel_at(-h)) / (2.0 * h);
  }
  const Eigen::Vector3d turning = tool_acceleration(robot, q, qd, zero);  // dJ/dt q'
  double least = 0.0;
  for (const Eigen::Vector3d& direction : {a_across, v_across}) {
    if (direction.norm() == 0.0) continue;
    const Eigen::Vector3d e = direction.normalized();
    const double x1 = e.dot(v_across), x2 = e.dot(a_across);
    double reach = 0.0;  // sum_j |e.J_j| times each joint's limit
    if (jmax) {
      for (Eigen::Index j = 0; j < J.cols(); ++j) reach += std::abs(e.dot(J.col(j))) * (*jmax)[j];
      least = std::max(least, peak_under_jerk(x1, x2, kAcrossCapacityMargin *
                                                           (reach + std::abs(e.dot(r)))));
    } else if (x1 > 0.0) {
      for (Eigen::Index j = 0; j < J.cols(); ++j) reach += std::abs(e.dot(J.col(j))) * amax[j];
      least = std::max(least, x1 * x1 / (2.0 * kAcrossCapacityMargin *
                                         (reach + std::abs(e.dot(turning)))));
    }
  }
  return least;
}

namespace {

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
    // The acceleration across the path is refused only when no motion within the joint limits
    // follows the path within the tolerance from this state (least_across_deviation).
    if (settings_.tolerance && m.acceleration_across > 0.0) {
      const double least = least_across_deviation(
          *robot_, *path_, s, q, state.row(0).transpose(), state.row(1).transpose(), amax_,
          jmax_, end == "end");
      if (least > *settings_.tolerance)
        throw BoundaryStateError(
            concat(end, " state cannot be followed along the path: it accelerates the tool ",
                   m.acceleration_across, " m/s^2 across the path (beyond the centripetal ",
                   m.speed * m.speed * curvature(*path_, s).norm(), " m/s^2 of its curvature at ",
                   m.speed, " m/s along it, s = ", s, " m): within the joint limits the least ",
                   "motion turning it back leaves the path by ", least, " m, more than the ",
                   "tolerance ", *settings_.tolerance, " m by ", least - *settings_.tolerance,
                   " m; a Cartesian task must ", end == "start" ? "start" : "end",
                   " along the running motion"),
            end, -1, "path deviation acceleration", least, *settings_.tolerance);
    }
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
