#include "timejerk/task/task.hpp"

#include "task/task_check.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace timejerk {

namespace detail {

// Checks every setting up front (the limits in broadcast_limits), so that a Task that exists
// always has a valid objective(); the S-curve fractions are checked by SCurve::with_duration.
const TaskSettings& checked(const TaskSettings& s) {
  // 1e5 waypoints already take ~15 s of IK and a 6e5-dimensional swarm search; more is no use.
  if (s.intervals < 1 || s.intervals > kMaxIntervals)
    argument_error("intervals", "", "must be in [1, ", kMaxIntervals, "], got ", s.intervals);
  require_positive(s.duration, "duration");
  if (s.max_joint_step != std::numeric_limits<double>::infinity())  // inf: no guard (a
    require_positive(s.max_joint_step, "max_joint_step");           // joint path's default)
  require_nonnegative(s.a, "a");
  require_nonnegative(s.b, "b");
  if (s.degree != 3 && s.degree != 5 && s.degree != 7)
    argument_error("degree", "", "must be 3, 5 or 7, got ", s.degree);
  if (s.path_tolerance && !(std::isfinite(*s.path_tolerance) && *s.path_tolerance >= 0.0))
    argument_error("path_tolerance", "", "must be finite and >= 0 [rad], got ",
                   *s.path_tolerance);
  return s;
}

}  // namespace detail

namespace {

using detail::checked;


SCurve make_time_scale(const Path& path, const TaskSettings& s) {
  return SCurve::with_duration(path.length(), checked(s).duration, s.accel_fraction,
                               s.jerk_fraction);
}

bool same_sampling(const TaskSettings& x, const TaskSettings& y) {
  // The end states set a moving task's time scale (moving_task.cpp).
  auto same = [](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    return u.size() == v.size() && u == v;
  };
  return x.intervals == y.intervals && x.duration == y.duration &&
         x.accel_fraction == y.accel_fraction && x.jerk_fraction == y.jerk_fraction &&
         x.max_joint_step == y.max_joint_step && same(x.start_velocity, y.start_velocity) &&
         same(x.start_acceleration, y.start_acceleration) &&
         same(x.end_velocity, y.end_velocity) && same(x.end_acceleration, y.end_acceleration);
}

}  // namespace

Task::Task(Robot robot, Path path, Eigen::VectorXd initial_configuration, TaskSettings settings)
    : robot_(std::move(robot)),
      path_(std::move(path)),
      initial_configuration_(std::move(initial_configuration)),
      settings_(std::move(settings)),
      time_scale_(make_time_scale(*path_, settings_)) {
  if (settings_.path_tolerance)
    argument_error("path_tolerance", "", "is a setting of a joint-space task (the polyline of "
                   "its waypoints), not of a Cartesian one");
  require_size(initial_configuration_, robot_->dof(), "initial_configuration");
  require_finite(initial_configuration_, "initial_configuration");
  joint_names_ = robot_->joint_names();
  waypoints_.resize(0, robot_->dof());
  broadcast_limits();
  moving_time_scale_from_states();
  solve_waypoints();
  plan_processes();
}

const Robot& Task::robot() const {
  if (!robot_) throw std::logic_error("this joint-space task has no robot");
  return *robot_;
}

const Path& Task::path() const {
  if (!path_) throw std::logic_error("a joint-space task has no Cartesian path");
  return *path_;
}

const SCurve& Task::time_scale() const {
  if (!time_scale_) throw std::logic_error("a joint-space task has no time scale");
  return *time_scale_;
}

Eigen::MatrixX2d Task::position_limits() const {
  const Eigen::Index n = dof();
  Eigen::MatrixX2d out(n, 2);
  out.col(0).setConstant(-std::numeric_limits<double>::infinity());
  out.col(1).setConstant(std::numeric_limits<double>::infinity());
  if (robot_) out = robot_->position_limits();
  if (settings_.position_limits) {
    const Eigen::MatrixX2d& given = *settings_.position_limits;
    out.col(0) = out.col(0).cwiseMax(given.col(0));
    out.col(1) = out.col(1).cwiseMin(given.col(1));
  }
  return out;
}

namespace {

// The (3, n) end state from its three (n,) vectors (empty: zero), or an empty matrix at rest.
RowMatrixXd end_state(const Eigen::VectorXd& v, const Eigen::VectorXd& a, const Eigen::VectorXd& j,
                      Eigen::Index n, const std::string& side) {
  if (v.size() == 0 && a.size() == 0 && j.size() == 0) return {};
  RowMatrixXd state = RowMatrixXd::Zero(3, n);
  const Eigen::VectorXd* rows[3] = {&v, &a, &j};
  static const char* const kQuantity[3] = {"velocity", "acceleration", "jerk"};
  for (int r = 0; r < 3; ++r) {
    if (rows[r]->size() == 0) continue;
    const std::string name = side + kQuantity[r];
    require_size(*rows[r], n, name.c_str());
    require_finite(*rows[r], name.c_str());
    state.row(r) = rows[r]->transpose();
  }
  if (state.isZero(0.0)) return {};
  return state;
}

}  // namespace

void Task::broadcast_limits() {
  const Eigen::Index n = dof();
  boundary_.start = end_state(settings_.start_velocity, settings_.start_acceleration,
                              settings_.start_jerk, n, "start_");
  boundary_.end = end_state(settings_.end_velocity, settings_.end_acceleration,
                            settings_.end_jerk, n, "end_");
  boundary_.start_higher = settings_.start_higher;
  require_boundary(boundary_, settings_.degree, static_cast<int>(n));
  vmax_ = broadcast(settings_.vmax, n, "vmax");
  amax_ = broadcast(settings_.amax, n, "amax");
  require_positive(vmax_, "vmax");
  require_positive(amax_, "amax");
  jmax_.reset();
  if (settings_.jmax) {
    jmax_ = broadcast(*settings_.jmax, n, "jmax");
    require_positive(*jmax_, "jmax");
  }
  torque_.reset();
  if (settings_.torque_max) {
    if (!robot_)
      argument_error("torque_max", "", "needs a robot (its inverse dynamics); this joint-space "
                     "task has none");
    Eigen::VectorXd limit = *settings_.torque_max;
    if (limit.size() == 0) {
      limit = robot_->effort_limits();
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(limit[i]))
          argument_error("torque_max", "", "was left to the robot, but robot '", robot_->name(),
                         "' gives no effort limit for joint '",
                         robot_->joint_names()[static_cast<std::size_t>(i)], "'");
    } else {
      limit = broadcast(limit, n, "torque_max");
      require_positive(limit, "torque_max");
    }
    if (settings_.torque_samples < 2 || settings_.torque_samples > 1000)
      argument_error("torque_samples", "", "must be in [2, 1000], got ", settings_.torque_samples);
    torque_ = std::make_shared<const TorqueConstraint>(Dynamics(*robot_, settings_.dynamics),
                                                       limit, settings_.torque_samples);
  }
  tool_speed_.reset();
  if (settings_.tool_acceleration_max &&
      !(std::isfinite(*settings_.tool_acceleration_max) && *settings_.tool_acceleration_max > 0.0))
    argument_error("tool_acceleration_max", "", "must be finite and > 0 [m/s^2], got ",
                   *settings_.tool_acceleration_max);
  if (settings_.tool_speed_max || settings_.tool_acceleration_max) {
    const char* key = settings_.tool_speed_max ? "tool_speed_max" : "tool_acceleration_max";
    if (!robot_)
      argument_error(key, "", "needs a robot (its kinematics); this joint-space task has none");
    if (settings_.tool_speed_max &&
        !(std::isfinite(*settings_.tool_speed_max) && *settings_.tool_speed_max > 0.0))
      argument_error("tool_speed_max", "", "must be finite and > 0 [m/s], got ",
                     *settings_.tool_speed_max);
    tool_speed_ = std::make_shared<const ToolSpeedConstraint>(
        *robot_,
        settings_.tool_speed_max ? *settings_.tool_speed_max
                                 : std::numeric_limits<double>::infinity(),
        settings_.tool_samples, std::vector<ProcessBand>(),
        settings_.tool_acceleration_max ? *settings_.tool_acceleration_max
                                        : std::numeric_limits<double>::infinity());
  }
  check_position_settings();
  for (const auto& [value, name] : {std::pair(settings_.tolerance, "tolerance"),
                                    std::pair(settings_.orientation_tolerance,
                                              "orientation_tolerance")}) {
    if (!value) continue;
    if (!path_)
      argument_error(name, "", "needs a Cartesian path; this joint-space task has none");
    if (!(std::isfinite(*value) && *value > 0.0))
      argument_error(name, "", "must be finite and > 0, got ", *value);
  }
}

void Task::check_position_settings() const {
  if (!settings_.position_limits) return;
  const Eigen::MatrixX2d& given = *settings_.position_limits;
  if (given.rows() != dof())
    argument_error("position_limits", "", "must be (", dof(), ", 2) [rad], got (", given.rows(),
                   ", 2)");
  for (Eigen::Index j = 0; j < given.rows(); ++j)
    if (std::isnan(given(j, 0)) || std::isnan(given(j, 1)) || !(given(j, 0) < given(j, 1)))
      argument_error("position_limits", concat("[", j, "]"), "(joint ", j + 1, " ",
                     joint_names_[j], ") must be lower < upper [rad], got [", given(j, 0), ", ",
                     given(j, 1), "]");
}

Task Task::with_settings(const TaskSettings& settings) const {
  Task copy = *this;
  if (!path_) {  // joint-space: the waypoints fix N; the baseline follows the limits
    TaskSettings s = settings;
    if (s.intervals != settings_.intervals)
      argument_error("intervals", "", "of a joint-space task are its waypoints - 1 = ",
                     settings_.intervals, ", got ", s.intervals);
    if (s.duration != settings_.duration) copy.auto_duration_ = false;
    const bool lay_out = knots_ == KnotPlacement::automatic;
    if (lay_out) {  // the layout follows the limits and the degree: from the user's waypoints
      copy.waypoints_ = user_waypoints_;
      s.intervals = static_cast<int>(user_waypoints_.rows()) - 1;
    }
    copy.settings_ = checked(s);
    copy.check_joint_path();
    copy.broadcast_limits();
    if (lay_out) copy.lay_out_knots();
    copy.baseline_shape();
    if (copy.auto_duration_) copy.shortest_uniform_duration();
    return copy;
  }
  if (settings.path_tolerance)
    argument_error("path_tolerance", "", "is a setting of a joint-space task (the polyline of "
                   "its waypoints), not of a Cartesian one");
  copy.settings_ = checked(settings);
  copy.broadcast_limits();
  if (!same_sampling(settings_, settings)) {
    copy.time_scale_ = make_time_scale(*path_, settings);
    copy.moving_time_scale_from_states();
    copy.solve_waypoints();
  } else if (settings.position_limits) {
    copy.check_joint_path();  // the same waypoints against the new position limits
  }
  copy.plan_processes();
  return copy;
}

Eigen::VectorXd Task::uniform_dt() const {
  if (!path_) return settings_.duration * shape_;
  return Eigen::VectorXd::Constant(settings_.intervals, settings_.duration / settings_.intervals);
}

Eigen::VectorXd Task::times() const {
  const int N = settings_.intervals;
  Eigen::VectorXd t(N + 1);
  if (!path_) {
    const Eigen::VectorXd dt = uniform_dt();
    t[0] = 0.0;
    for (int i = 0; i < N; ++i) t[i + 1] = t[i] + dt[i];
    return t;
  }
  for (int i = 0; i <= N; ++i) t[i] = settings_.duration * i / N;
  return t;
}

TimeJerkObjective Task::objective() const {
  return TimeJerkObjective(waypoints_, vmax_, amax_, jmax_, settings_.a, settings_.b,
                           settings_.degree, rest_, boundary_);
}

// With moving ends the scaling does not hold (the end states do not scale with c), and the
// feasible scales need not be an interval: a long duration forces a fast start to brake hard.
// A geometric scan around the rest-to-rest scale finds the shortest feasible one, refined by
// bisection against the infeasible scan point below it; without any, the least violating.
void Task::moving_uniform_duration(const Evaluation& rest_unit) {
  const TimeJerkObjective moving = objective();
  double c0 = 0.0;
  for (int j = 0; j < dof(); ++j) {
    c0 = std::max(c0, rest_unit.max_velocity[j] / vmax_[j]);
    c0 = std::max(c0, std::sqrt(rest_unit.max_acceleration[j] / amax_[j]));
    if (jmax_) c0 = std::max(c0, std::cbrt(rest_unit.max_jerk[j] / (*jmax_)[j]));
  }
  if (!(c0 > 0.0)) c0 = 1.0;
  auto at = [&](double c) {
    return moving.evaluate((c * shape_).cwiseMax(kMinIntervalLength));
  };
  double best = c0, least = std::numeric_limits<double>::infinity(), below = 0.0;
  bool found = false;
  // The feasible scales are usually one interval around the rest scale c0: from c0 the walk
  // by quarter-octaves, down while feasible or up while not, brackets its lower end in a few
  // evaluations, where the scan from 2^-10 c0 up takes ~40-60 (1-2 ms of a 20-waypoint splice,
  // ~7 ms of a 200-waypoint one). Without a bracket, that scan.
  {
    const bool feasible = at(c0).feasible;
    double previous = c0;
    for (int k = 1; k <= (feasible ? 40 : 24); ++k) {
      const double c = c0 * std::pow(2.0, (feasible ? -k : k) / 4.0);
      if (at(c).feasible != feasible) {
        best = feasible ? previous : c;
        below = feasible ? c : previous;
        found = true;
        break;
      }
      previous = c;
    }
  }
  for (int k = -40; k <= 24 && !found; ++k) {
    const double c = c0 * std::pow(2.0, k / 4.0);
    const Evaluation e = at(c);
    if (e.feasible) {
      best = c;
      found = true;
    } else {
      below = c;
      if (e.violation < least) {
        least = e.violation;
        best = c;
      }
    }
  }
  if (found && below > 0.0) {
    double lo = below, hi = best;
    for (int it = 0; it < 40 && hi - lo > 1e-9 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (at(mid).feasible ? hi : lo) = mid;
    }
    best = hi;
  }
  settings_.duration = best;
}

std::vector<int> Task::waypoint_indices() const {
  if (!waypoint_indices_.empty()) return waypoint_indices_;
  std::vector<int> all(static_cast<std::size_t>(waypoints_.rows()));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

void Task::solve_waypoints() {
  const int N = settings_.intervals;
  const auto segment = [this](double s) { return static_cast<int>(path_->locate(s).first); };
  const int n = robot_->dof();
  const Eigen::VectorXd t = times();
  const Eigen::MatrixX2d limits = position_limits();
  arc_lengths_.resize(N + 1);
  waypoints_.resize(N + 1, n);
  Eigen::VectorXd previous = initial_configuration_;
  for (int i = 0; i <= N; ++i) {
    if (i % 256 == 255) poll_interrupt();  // Ctrl-C stops a large N within ~10 ms
    // The last sample is the path's end exactly, not the S-curve's rounding of it.
    const double s = i == N ? path_->length()
                     : moving_scale_ ? moving_scale_->evaluate(t[i]).position
                                     : time_scale_->evaluate(t[i]).position;
    arc_lengths_[i] = s;
    Eigen::VectorXd q;
    try {
      q = robot_->ik(path_->pose(s), previous);
    } catch (const UnreachableError& e) {
      throw UnreachableError(concat("waypoint ", i, " of 0..", N, " (s = ", s, " m): ", e.what()),
                             i, e.joint, segment(s));
    }
    for (int j = 0; j < n; ++j) {
      if (q[j] < limits(j, 0) || q[j] > limits(j, 1))
        throw UnreachableError(concat("waypoint ", i, " of 0..", N, ": joint ", j + 1, " (",
                                      joint_names_[j], ") at ", q[j],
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
            joint_names_[j], ") jumps ", jump, " rad from waypoint ", i - 1,
            " (max_joint_step ", settings_.max_joint_step,
            " rad): the path crosses a singularity or leaves the workspace"),
            i, static_cast<int>(j), segment(s));
    }
    waypoints_.row(i) = q.transpose();
    previous = q;
  }
}

}  // namespace timejerk
