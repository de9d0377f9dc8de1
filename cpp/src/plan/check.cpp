#include "timejerk/plan/check.hpp"

#include "timejerk/common/validate.hpp"
#include "timejerk/objective/torque_bound.hpp"
#include "timejerk/plan/path_deviation.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace timejerk {
namespace {

// The arc length in [lo, hi] whose path point is closest to p, by golden-section search (the
// distance is unimodal over a window a few waypoints wide: the path's radii of curvature are
// far larger than the window).
double closest_arc_length(const Path& path, const Eigen::Vector3d& p, double lo, double hi) {
  constexpr double kInvPhi = 0.6180339887498949;
  auto distance2 = [&](double s) { return (path.position(s) - p).squaredNorm(); };
  double a = lo, b = hi;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = distance2(c), fd = distance2(d);
  // 1e-12 m, or as close as rounding allows: beyond s ~ 8 km an ulp of s exceeds 1e-12 and the
  // bracket stops shrinking, so the iterations are capped too (0.618^200 ~ 1e-42 of the window).
  for (int iteration = 0; iteration < 200 && b - a > 1e-12; ++iteration) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - kInvPhi * (b - a), fc = distance2(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + kInvPhi * (b - a), fd = distance2(d);
    }
  }
  const double s = 0.5 * (a + b);
  // The window's ends are candidates too (golden section only brackets interior minima).
  double best = s, best_d = distance2(s);
  for (double e : {lo, hi})
    if (distance2(e) < best_d) best = e, best_d = distance2(e);
  return best;
}

}  // namespace

TrajectoryCheck check_trajectory(const Trajectory& trajectory, double rate) {
  require_positive(rate, "rate");
  const Task& task = trajectory.task();
  const TrajectorySamples samples = trajectory.sample(rate);
  TrajectoryCheck out;
  out.rate_hz = rate;
  out.sampled_max_velocity = samples.qd.cwiseAbs().colwise().maxCoeff().transpose();
  out.sampled_max_acceleration = samples.qdd.cwiseAbs().colwise().maxCoeff().transpose();
  out.sampled_max_jerk = samples.qddd.cwiseAbs().colwise().maxCoeff().transpose();
  out.certified = task.objective().evaluate(trajectory.dt());
  out.within_limits = out.certified.feasible;
  // Outside [0, T] the robot is in its end states (at rest unless given): the spline's end
  // accelerations are steps from theirs (zero but for rounding at degrees 5 and 7).
  Eigen::MatrixXd ends = trajectory.spline().evaluate(
      Eigen::Vector2d(0.0, trajectory.duration()), 2);
  const SplineBoundary& boundary = task.boundary();
  if (boundary.start.size() != 0) ends.row(0) -= boundary.start.row(1);
  if (boundary.end.size() != 0) ends.row(1) -= boundary.end.row(1);
  out.end_acceleration_step = ends.cwiseAbs().colwise().maxCoeff().transpose();
  if (task.jmax() &&
      (out.end_acceleration_step.array() > kEndStepTolerance * task.amax().array()).any())
    out.within_limits = false;
  out.position_range = trajectory.spline().position_range();
  out.position_limits = task.position_limits();
  out.within_position_limits =
      (out.position_range.col(0).array() >= out.position_limits.col(0).array()).all() &&
      (out.position_range.col(1).array() <= out.position_limits.col(1).array()).all();
  out.within_limits = out.within_limits && out.within_position_limits;
  if (const TorqueConstraint* torque = task.torque()) {
    const int n = task.dof();
    out.torque_ratio.setZero(n);
    out.torque_time.setZero(n);
    out.torque_peak.setZero(n);
    for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
      const Eigen::VectorXd tau = torque->dynamics().inverse_dynamics(
          samples.q.row(k).transpose(), samples.qd.row(k).transpose(),
          samples.qdd.row(k).transpose());
      for (int p = 0; p < n; ++p) {
        const double r = std::abs(tau[p]) / torque->torque_max()[p];
        if (r > out.torque_ratio[p]) {
          out.torque_ratio[p] = r;
          out.torque_time[p] = samples.t[k];
          out.torque_peak[p] = tau[p];
        }
      }
    }
    // The certified bound over continuous time decides; its attained peaks join the samples'.
    const TorqueBound bound = certify_torque(*torque, trajectory.spline());
    out.torque_bound = bound.bound;
    for (int p = 0; p < n; ++p)
      if (bound.ratio[p] > out.torque_ratio[p]) {
        out.torque_ratio[p] = bound.ratio[p];
        out.torque_time[p] = bound.time[p];
        out.torque_peak[p] = bound.torque[p];
      }
    if (out.torque_bound.maxCoeff() > 1.0) out.within_limits = false;
  }
  if (task.has_robot()) {
    const ToolSpeedConstraint* limit = task.tool_speed();
    out.tool_speed = tool_speed_bound(task.robot(), trajectory.spline(), limit ? 1e-3 : 1e-2);
    if (limit && out.tool_speed.certified > limit->tool_speed_max()) out.within_limits = false;
    const bool accel_limit = limit && std::isfinite(limit->tool_acceleration_max());
    out.tool_acceleration =
        tool_acceleration_bound(task.robot(), trajectory.spline(), accel_limit ? 1e-3 : 1e-2);
    if (accel_limit && out.tool_acceleration.certified > limit->tool_acceleration_max())
      out.within_limits = false;
    if (limit) {
      const Eigen::VectorXd knots = trajectory.times();
      for (const ProcessBand& b : limit->bands()) {
        ProcessCertificate c;
        c.segment = b.segment, c.speed = b.speed;
        c.start_time = knots[b.first], c.end_time = knots[b.last + 1];
        const ToolSpeedRange range =
            tool_speed_range(task.robot(), trajectory.spline(), c.start_time, c.end_time,
                             kProcessCertificateTolerance * b.speed);
        c.minimum = range.minimum, c.maximum = range.maximum;
        c.attained_minimum = range.attained_minimum, c.attained_maximum = range.attained_maximum;
        c.ripple = std::max(c.maximum / b.speed - 1.0, 1.0 - c.minimum / b.speed);
        c.spread = (c.maximum - c.minimum) / b.speed;
        c.evaluations = range.evaluations;
        if (!(c.ripple <= kProcessRipple)) out.within_process = false;
        out.process.push_back(c);
      }
      out.within_limits = out.within_limits && out.within_process;
    }
  }
  if (!task.has_path()) {  // a joint-space task: its polyline in joint space
    out.max_joint_deviation =
        path_deviation(trajectory.spline(), task.waypoint_indices()).max_deviation;
    if (task.settings().path_tolerance)
      out.within_path_tolerance = out.max_joint_deviation <=
                                  *task.settings().path_tolerance + kPathToleranceRounding;
    return out;
  }

  out.certified_deviation = cartesian_deviation(task, trajectory.spline());
  const TaskSettings& settings = task.settings();
  out.within_tolerance =
      (!settings.tolerance || out.certified_deviation.position <= *settings.tolerance) &&
      (!settings.orientation_tolerance ||
       out.certified_deviation.orientation <= *settings.orientation_tolerance);
  out.within_limits = out.within_limits && out.within_tolerance;
  const Eigen::VectorXd times = trajectory.times();
  const Eigen::VectorXd& s = task.arc_lengths();
  const int N = static_cast<int>(times.size()) - 1;
  int i = 0;
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    const double t = samples.t[k];
    while (i < N - 1 && t >= times[i + 1]) ++i;
    const double lo = s[std::max(i - 1, 0)], hi = s[std::min(i + 2, N)];
    const Eigen::Matrix4d pose = task.robot().fk(samples.q.row(k).transpose());
    const Eigen::Vector3d p = pose.topRightCorner<3, 1>();
    const double closest = closest_arc_length(task.path(), p, lo, hi);
    const double deviation = (task.path().position(closest) - p).norm();
    if (deviation > out.max_position_deviation) {
      out.max_position_deviation = deviation;
      out.worst_time = t;
    }
    const Eigen::Quaterniond executed(Eigen::Matrix3d(pose.topLeftCorner<3, 3>()));
    out.max_orientation_deviation =
        std::max(out.max_orientation_deviation,
                 executed.angularDistance(task.path().orientation(closest)));
  }
  return out;
}

}  // namespace timejerk
