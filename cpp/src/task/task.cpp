#include "timejerk/task/task.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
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
      time_scale_(make_time_scale(*path_, settings_)) {
  if (settings_.path_tolerance)
    argument_error("path_tolerance", "", "is a setting of a joint-space task (the polyline of "
                   "its waypoints), not of a Cartesian one");
  require_size(initial_configuration_, robot_->dof(), "initial_configuration");
  require_finite(initial_configuration_, "initial_configuration");
  joint_names_ = robot_->joint_names();
  waypoints_.resize(0, robot_->dof());
  broadcast_limits();
  solve_waypoints();
  plan_processes();
}

Task Task::from_joint_path(Eigen::MatrixXd waypoints, std::optional<Robot> robot,
                           TaskSettings settings, std::vector<std::string> joint_names,
                           std::optional<double> duration,
                           std::optional<Eigen::VectorXd> times,
                           std::vector<unsigned char> rest,
                           std::vector<int> waypoint_indices, KnotPlacement knots) {
  if (waypoints.rows() < 2 || waypoints.cols() < 1)
    argument_error("waypoints", "", "must be (M, n) with M >= 2 and n >= 1, got (",
                   waypoints.rows(), ", ", waypoints.cols(), ")");
  if (waypoints.rows() - 1 > kMaxIntervals)
    argument_error("waypoints", "", "must be at most ", kMaxIntervals + 1, " rows, got ",
                   waypoints.rows());
  const auto n = static_cast<int>(waypoints.cols());
  if (robot && robot->dof() != n)
    argument_error("waypoints", "", "have ", n, " joints but robot ", robot->name(), " has ",
                   robot->dof());
  if (joint_names.empty()) {
    if (robot) {
      joint_names = robot->joint_names();
    } else {
      for (int j = 1; j <= n; ++j) joint_names.push_back(concat("joint_", j));
    }
  }
  if (static_cast<int>(joint_names.size()) != n)
    argument_error("joint_names", "", "must name the ", n, " joints, got ", joint_names.size());
  if (times) {
    if (times->size() != waypoints.rows())
      argument_error("times", "", "must have one entry per waypoint (", waypoints.rows(),
                     "), got ", times->size());
    for (Eigen::Index i = 0; i < times->size(); ++i) {
      if (!std::isfinite((*times)[i]))
        argument_error("times", concat("[", i, "]"), "must be finite, got ", (*times)[i]);
      if (i > 0 && !((*times)[i] > (*times)[i - 1]))
        argument_error("times", concat("[", i, "]"), "must be greater than times[", i - 1,
                       "] = ", (*times)[i - 1], ", got ", (*times)[i]);
    }
  }
  if (knots == KnotPlacement::automatic) {  // the layout gives these three
    if (times) argument_error("times", "", "cannot be given with knots 'auto' (the knot layout "
                              "times the knots)");
    if (!rest.empty())
      argument_error("rest", "", "cannot be given with knots 'auto' (it rests at every corner)");
    if (!waypoint_indices.empty())
      argument_error("waypoint_indices", "", "cannot be given with knots 'auto' (the layout "
                     "places the waypoints among its knots)");
    if (!settings.path_tolerance) settings.path_tolerance = kDefaultPathTolerance;
  }
  const auto M = static_cast<std::size_t>(waypoints.rows());
  if (!rest.empty() && rest.size() != M)
    argument_error("rest", "", "must have one flag per waypoint row (", M, "), got ",
                   rest.size());
  if (!waypoint_indices.empty()) {
    if (waypoint_indices.front() != 0 || waypoint_indices.back() != static_cast<int>(M) - 1)
      argument_error("waypoint_indices", "", "must start at 0 and end at ", M - 1);
    for (std::size_t i = 1; i < waypoint_indices.size(); ++i)
      if (!(waypoint_indices[i] > waypoint_indices[i - 1]))
        argument_error("waypoint_indices", concat("[", i, "]"), "must be greater than ",
                       waypoint_indices[i - 1], ", got ", waypoint_indices[i]);
  }
  Task task;
  task.rest_ = std::move(rest);
  task.waypoint_indices_ = std::move(waypoint_indices);
  task.given_times_ = std::move(times);
  task.robot_ = std::move(robot);
  task.joint_names_ = std::move(joint_names);
  task.waypoints_ = std::move(waypoints);
  settings.intervals = static_cast<int>(task.waypoints_.rows()) - 1;
  task.auto_duration_ = !duration.has_value();
  if (duration) settings.duration = *duration;
  task.settings_ = checked(settings);
  task.initial_configuration_ = task.waypoints_.row(0).transpose();
  task.arc_lengths_ = Eigen::VectorXd::Zero(task.waypoints_.rows());
  task.check_joint_path();  // (indices in its messages are the given rows)
  task.merge_duplicates();
  task.broadcast_limits();
  task.knots_ = knots;
  if (knots == KnotPlacement::automatic) {
    task.user_waypoints_ = task.waypoints_;
    task.lay_out_knots();
  }
  task.baseline_shape();
  if (task.auto_duration_) task.shortest_uniform_duration();
  return task;
}

void Task::lay_out_knots() {
  // time alone: each stretch timed alone by its knots; else (the jerk term, or torque or tool
  // speed limits, which couple the joints) the layout the optimiser times (the time-alone
  // layout's ~190 knots per stretch, some 1e-5 of its duration apart, leave the jerk term's
  // optimum far from its start)
  KnotLayout lay = settings_.b == 0.0 && !torque_ && !tool_speed_
                       ? rest_layout(user_waypoints_, vmax_, amax_, jmax_, settings_.degree)
                       : stretch_layout(user_waypoints_, vmax_, amax_, jmax_);
  if (lay.knots.rows() - 1 > kMaxIntervals)
    argument_error("waypoints", "", "need ", lay.knots.rows(), " knots with knots 'auto', more "
                   "than the ", kMaxIntervals + 1, " a task takes (", user_waypoints_.rows(),
                   " waypoints)");
  waypoints_ = std::move(lay.knots);
  given_times_ = std::move(lay.times);
  rest_ = std::move(lay.rest);
  waypoint_indices_ = std::move(lay.waypoint_indices);
  settings_.intervals = static_cast<int>(waypoints_.rows()) - 1;
  arc_lengths_ = Eigen::VectorXd::Zero(waypoints_.rows());
}

std::vector<Eigen::Index> distinct_waypoints(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                                             double tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    argument_error("tolerance", "", "must be finite and >= 0 [rad], got ", tolerance);
  std::vector<Eigen::Index> keep;
  if (waypoints.rows() == 0) return keep;
  keep.push_back(0);
  for (Eigen::Index i = 1; i < waypoints.rows(); ++i)
    if ((waypoints.row(i) - waypoints.row(keep.back())).cwiseAbs().maxCoeff() > tolerance)
      keep.push_back(i);
  return keep;
}

// A zero-length interval has no valid timing (the optimisers would divide by it), so a held
// waypoint is one waypoint (distinct_waypoints).
void Task::merge_duplicates() {
  const Eigen::MatrixXd& q = waypoints_;
  const std::vector<Eigen::Index> keep = distinct_waypoints(q);
  if (keep.size() < 2)
    argument_error("waypoints", "", "must hold at least 2 distinct waypoints, all ", q.rows(),
                   " are the same");
  if (static_cast<Eigen::Index>(keep.size()) == q.rows()) return;
  if (!rest_.empty() || !waypoint_indices_.empty())
    argument_error("waypoints", "", "hold consecutive duplicates (within ", kDuplicateTolerance,
                   " rad), which a knot layout (rest, waypoint_indices) cannot have");
  Eigen::MatrixXd kept(static_cast<Eigen::Index>(keep.size()), q.cols());
  Eigen::VectorXd kept_times(kept.rows());
  for (Eigen::Index k = 0; k < kept.rows(); ++k) {
    kept.row(k) = q.row(keep[k]);
    if (given_times_) kept_times[k] = (*given_times_)[keep[k]];
  }
  waypoints_ = std::move(kept);
  if (given_times_) given_times_ = std::move(kept_times);
  settings_.intervals = static_cast<int>(waypoints_.rows()) - 1;
  arc_lengths_ = Eigen::VectorXd::Zero(waypoints_.rows());
}

void Task::baseline_shape() {
  const Eigen::MatrixXd& q = waypoints_;
  const Eigen::Index N = q.rows() - 1;
  if (given_times_) {  // the given timing's shape, no interval below 1e-3 of the mean
    const Eigen::VectorXd& t = *given_times_;
    shape_ = (t.tail(N) - t.head(N)) / (t[N] - t[0]);
    shape_ = shape_.cwiseMax(1e-3 / static_cast<double>(N));
    shape_ /= shape_.sum();
    return;
  }
  Eigen::VectorXd sigma(N + 1);  // cumulative time-like distance
  sigma[0] = 0.0;
  for (Eigen::Index i = 1; i <= N; ++i)
    sigma[i] = sigma[i - 1] +
               ((q.row(i) - q.row(i - 1)).cwiseAbs().transpose().array() / vmax_.array()).maxCoeff();
  shape_ = Eigen::VectorXd::Constant(N, 1.0 / static_cast<double>(N));
  if (!(sigma[N] > 0.0)) return;  // at rest throughout: uniform
  const SCurve scale = SCurve::with_duration(sigma[N], 1.0, settings_.accel_fraction,
                                             settings_.jerk_fraction);
  Eigen::VectorXd t(N + 1);  // t_i with s(t_i) = sigma_i, by bisection (s is increasing)
  t[0] = 0.0;
  t[N] = 1.0;
  for (Eigen::Index i = 1; i < N; ++i) {
    double lo = t[i - 1], hi = 1.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (scale.evaluate(mid).position < sigma[i] ? lo : hi) = mid;
    }
    t[i] = 0.5 * (lo + hi);
  }
  // A repeated (or nearly repeated) waypoint would get dt ~ 0, which the spline system cannot
  // take; no interval gets less than 1e-3 of the uniform one.
  shape_ = (t.tail(N) - t.head(N)).cwiseMax(1e-3 / static_cast<double>(N));
  shape_ /= shape_.sum();
}

void Task::check_joint_path() const {
  const Eigen::MatrixXd& q = waypoints_;
  for (Eigen::Index i = 0; i < q.rows(); ++i)
    for (Eigen::Index j = 0; j < q.cols(); ++j)
      if (!std::isfinite(q(i, j)))
        argument_error("waypoints", concat("[", i, ", ", j, "]"), "(waypoint ", i, ", joint ",
                       j + 1, " ", joint_names_[j], ") must be finite, got ", q(i, j));
  {
    check_position_settings();
    const Eigen::MatrixX2d limits = position_limits();
    for (Eigen::Index i = 0; i < q.rows(); ++i)
      for (Eigen::Index j = 0; j < q.cols(); ++j)
        if (q(i, j) < limits(j, 0) || q(i, j) > limits(j, 1))
          argument_error("waypoints", concat("[", i, ", ", j, "]"), "(waypoint ", i, ", joint ",
                         j + 1, " ", joint_names_[j], ") at ", q(i, j),
                         " rad is outside its position limits [", limits(j, 0), ", ",
                         limits(j, 1), "] by ",
                         std::max(limits(j, 0) - q(i, j), q(i, j) - limits(j, 1)), " rad");
  }
  for (Eigen::Index i = 1; i < q.rows(); ++i) {
    Eigen::Index j = 0;
    const double step = (q.row(i) - q.row(i - 1)).cwiseAbs().maxCoeff(&j);
    if (step > settings_.max_joint_step)
      argument_error("waypoints", concat("[", i, ", ", j, "]"), "(waypoint ", i, ", joint ",
                     j + 1, " ", joint_names_[j], ") jumps ", step, " rad from waypoint ", i - 1,
                     " (max_joint_step ", settings_.max_joint_step, " rad)");
  }
}

// The spline through the waypoints at dt = c shape is q(t / c) for the one at dt = shape, so
// its maxima scale as c^-1, c^-2, c^-3: the smallest c within every limit is closed form. The
// certified maxima carry a relative tolerance, so c is then raised until evaluate() agrees.
void Task::shortest_uniform_duration() {
  const TimeJerkObjective unit(waypoints_, vmax_, amax_, jmax_, settings_.a, settings_.b,
                               settings_.degree, rest_);
  if (!boundary_.rest()) {
    moving_uniform_duration(unit.evaluate(shape_));
    return;
  }
  const Evaluation e = unit.evaluate(shape_);
  double c = 0.0;
  for (int j = 0; j < dof(); ++j) {
    c = std::max(c, e.max_velocity[j] / vmax_[j]);
    c = std::max(c, std::sqrt(e.max_acceleration[j] / amax_[j]));
    if (jmax_) c = std::max(c, std::cbrt(e.max_jerk[j] / (*jmax_)[j]));
  }
  if (!(c > 0.0)) c = 1.0;  // a path at rest
  c *= 1.0 + 1e-6;
  for (int attempt = 0; attempt < 60 && !unit.evaluate(c * shape_).feasible; ++attempt)
    c *= 1.0 + 1e-4;
  settings_.duration = c;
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
  if (settings_.tool_speed_max) {
    if (!robot_)
      argument_error("tool_speed_max", "", "needs a robot (its kinematics); this joint-space "
                     "task has none");
    tool_speed_ = std::make_shared<const ToolSpeedConstraint>(*robot_, *settings_.tool_speed_max,
                                                              settings_.tool_samples);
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
    const double s = i == N ? path_->length() : time_scale_->evaluate(t[i]).position;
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
