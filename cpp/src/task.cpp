#include "timejerk/task.hpp"

#include "timejerk/errors.hpp"
#include "timejerk/interrupt.hpp"
#include "timejerk/validate.hpp"

#include <cmath>
#include <utility>

namespace timejerk {
namespace {

// Checks every setting up front (the limits in broadcast_limits), so that a Task that exists
// always has a valid objective(); the S-curve fractions are checked by SCurve::with_duration.
const TaskSettings& checked(const TaskSettings& s) {
  // 1e5 waypoints already take ~15 s of IK and a 6e5-dimensional swarm search; more is no use.
  if (s.intervals < 1 || s.intervals > kMaxIntervals)
    argument_error("intervals", "", "must be in [1, ", kMaxIntervals, "], got ", s.intervals);
  require_positive(s.duration, "duration");
  require_positive(s.max_joint_step, "max_joint_step");
  require_nonnegative(s.a, "a");
  require_nonnegative(s.b, "b");
  if (s.degree != 3 && s.degree != 5 && s.degree != 7)
    argument_error("degree", "", "must be 3, 5 or 7, got ", s.degree);
  return s;
}

SCurve make_time_scale(const Path& path, const TaskSettings& s) {
  return SCurve::with_duration(path.length(), checked(s).duration, s.accel_fraction,
                               s.jerk_fraction);
}

bool same_sampling(const TaskSettings& x, const TaskSettings& y) {
  return x.intervals == y.intervals && x.duration == y.duration &&
         x.accel_fraction == y.accel_fraction && x.jerk_fraction == y.jerk_fraction &&
         x.max_joint_step == y.max_joint_step;
}

}  // namespace

Task::Task(Robot robot, Path path, Eigen::VectorXd initial_configuration, TaskSettings settings)
    : robot_(std::move(robot)),
      path_(std::move(path)),
      initial_configuration_(std::move(initial_configuration)),
      settings_(std::move(settings)),
      time_scale_(make_time_scale(path_, settings_)) {
  require_size(initial_configuration_, robot_.dof(), "initial_configuration");
  require_finite(initial_configuration_, "initial_configuration");
  broadcast_limits();
  solve_waypoints();
}

void Task::broadcast_limits() {
  const Eigen::Index n = robot_.dof();
  vmax_ = broadcast(settings_.vmax, n, "vmax");
  amax_ = broadcast(settings_.amax, n, "amax");
  require_positive(vmax_, "vmax");
  require_positive(amax_, "amax");
  jmax_.reset();
  if (settings_.jmax) {
    jmax_ = broadcast(*settings_.jmax, n, "jmax");
    require_positive(*jmax_, "jmax");
  }
}

Task Task::with_settings(const TaskSettings& settings) const {
  Task copy = *this;
  copy.settings_ = checked(settings);
  copy.broadcast_limits();
  if (!same_sampling(settings_, settings)) {
    copy.time_scale_ = make_time_scale(path_, settings);
    copy.solve_waypoints();
  }
  return copy;
}

Eigen::VectorXd Task::uniform_dt() const {
  return Eigen::VectorXd::Constant(settings_.intervals, settings_.duration / settings_.intervals);
}

Eigen::VectorXd Task::times() const {
  const int N = settings_.intervals;
  Eigen::VectorXd t(N + 1);
  for (int i = 0; i <= N; ++i) t[i] = settings_.duration * i / N;
  return t;
}

TimeJerkObjective Task::objective() const {
  return TimeJerkObjective(waypoints_, vmax_, amax_, jmax_, settings_.a, settings_.b,
                           settings_.degree);
}

void Task::solve_waypoints() {
  const int N = settings_.intervals;
  const auto segment = [this](double s) { return static_cast<int>(path_.locate(s).first); };
  const int n = robot_.dof();
  const Eigen::VectorXd t = times();
  const Eigen::MatrixX2d limits = robot_.position_limits();
  arc_lengths_.resize(N + 1);
  waypoints_.resize(N + 1, n);
  Eigen::VectorXd previous = initial_configuration_;
  for (int i = 0; i <= N; ++i) {
    if (i % 256 == 255) poll_interrupt();  // Ctrl-C stops a large N within ~10 ms
    // The last sample is the path's end exactly, not the S-curve's rounding of it.
    const double s = i == N ? path_.length() : time_scale_.evaluate(t[i]).position;
    arc_lengths_[i] = s;
    Eigen::VectorXd q;
    try {
      q = robot_.ik(path_.pose(s), previous);
    } catch (const UnreachableError& e) {
      throw UnreachableError(concat("waypoint ", i, " of 0..", N, " (s = ", s, " m): ", e.what()),
                             i, e.joint, segment(s));
    }
    for (int j = 0; j < n; ++j) {
      if (q[j] < limits(j, 0) || q[j] > limits(j, 1))
        throw UnreachableError(concat("waypoint ", i, " of 0..", N, ": joint ", j + 1, " (",
                                      robot_.joint_names()[j], ") at ", q[j],
                                      " rad is outside its position limits [", limits(j, 0), ", ",
                                      limits(j, 1), "]"),
                               i, j, segment(s));
    }
    if (i > 0) {
      Eigen::Index j = 0;
      const double jump = (q - previous).cwiseAbs().maxCoeff(&j);
      if (jump > settings_.max_joint_step)
        throw UnreachableError(concat(
            "waypoint ", i, " of 0..", N, " (s = ", s, " m): joint ", j + 1, " (",
            robot_.joint_names()[j], ") jumps ", jump, " rad from waypoint ", i - 1,
            " (max_joint_step ", settings_.max_joint_step,
            " rad): the path crosses a singularity or leaves the workspace"),
            i, static_cast<int>(j), segment(s));
    }
    waypoints_.row(i) = q.transpose();
    previous = q;
  }
}

}  // namespace timejerk
