// The joint-space Task (Task::from_joint_path): waypoints given in joint space, their knot
// layout, the merge of held waypoints, the baseline timing over their distance and its checks.
#include "timejerk/task/task.hpp"

#include "task/task_check.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/interrupt.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace timejerk {

using detail::checked;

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
  // time alone at rest corners (up to kRestLayoutCorners of them): each stretch timed alone by
  // its knots; else (flowing corners, the jerk term, or torque or tool speed limits, which
  // couple the joints) the layout the optimiser times (the time-alone layout's ~200 knots per
  // stretch, some 1e-5 of its duration apart, leave the jerk term's optimum far from its start)
  const std::vector<int> flowing = laid_out_flowing();
  const std::vector<double> none;
  const std::vector<double>& offset = corner_choice_ ? corner_choice_->offset : none;
  const bool time_alone = settings_.b == 0.0 && !torque_ && !tool_speed_;
  KnotLayout lay =
      time_alone && flowing.empty() && static_cast<int>(corners().size()) <= kRestLayoutCorners
          ? rest_layout(user_waypoints_, vmax_, amax_, jmax_, settings_.degree)
          : stretch_layout(user_waypoints_, vmax_, amax_, jmax_, kKnotsPerStretch, flowing,
                           offset);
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

// The corners the layout lets flow: the choice's; before one, none, except at path tolerance
// > 0 with more than kRestLayoutCorners corners: all (the corner rounds' first layout; a dense
// path's corner at every waypoint would need kKnotsPerStretch knots per waypoint at rest).
std::vector<int> Task::laid_out_flowing() const {
  if (corner_choice_) return corner_choice_->flowing;
  std::vector<int> all = corners();
  if (settings_.path_tolerance.value_or(0.0) > 0.0 &&
      static_cast<int>(all.size()) > kRestLayoutCorners)
    return all;
  return {};
}

std::vector<int> Task::corners() const {
  std::vector<int> out;
  if (path_) return out;
  const std::vector<std::pair<int, int>> runs = straight_stretches(joint_path());
  for (std::size_t k = 1; k < runs.size(); ++k) out.push_back(runs[k].first);
  return out;
}

Task Task::with_corners(CornerChoice choice) const {
  if (path_ || knots_ != KnotPlacement::automatic)
    argument_error("corners", "", "can only be chosen on a joint-space task with knots 'auto'");
  const std::vector<int> all = corners();
  for (std::size_t k = 0; k < choice.flowing.size(); ++k) {
    const int i = choice.flowing[k];
    if (!std::binary_search(all.begin(), all.end(), i))
      argument_error("flowing", concat("[", k, "]"), "must be a corner of the path (a waypoint "
                     "index where the direction changes), got ", i);
    if (k > 0 && !(i > choice.flowing[k - 1]))
      argument_error("flowing", concat("[", k, "]"), "must be greater than flowing[", k - 1,
                     "] = ", choice.flowing[k - 1], ", got ", i);
  }
  const auto M = static_cast<std::size_t>(user_waypoints_.rows());
  if (!choice.offset.empty() && choice.offset.size() != M)
    argument_error("corner_offset", "", "must have one entry per waypoint (", M, "), got ",
                   choice.offset.size());
  for (std::size_t i = 0; i < choice.offset.size(); ++i)
    if (!(std::isfinite(choice.offset[i]) && choice.offset[i] >= 0.0))
      argument_error("corner_offset", concat("[", i, "]"), "must be finite and >= 0 [rad], got ",
                     choice.offset[i]);
  Task copy = *this;
  const bool same = choice.flowing.empty() && laid_out_flowing().empty();
  copy.corner_choice_ = std::move(choice);
  if (same) return copy;  // every corner rests either way: the same layout
  copy.waypoints_ = user_waypoints_;
  copy.lay_out_knots();
  copy.baseline_shape();
  if (copy.auto_duration_) copy.shortest_uniform_duration();
  return copy;
}

Task Task::with_start_knots(const std::vector<double>& fractions) const {
  if (path_ || knots_ != KnotPlacement::waypoints)
    argument_error("fractions", "", "can only be inserted into a joint-space task with knots "
                   "'waypoints' (its rows are the knots)");
  for (std::size_t k = 0; k < fractions.size(); ++k)
    if (!(fractions[k] > (k ? fractions[k - 1] : 0.0) && fractions[k] < 1.0))
      argument_error("fractions", concat("[", k, "]"), "must be increasing in (0, 1), got ",
                     fractions[k]);
  const Eigen::Index M = waypoints_.rows(), f = static_cast<Eigen::Index>(fractions.size());
  if (f == 0) return *this;
  Task copy = *this;
  const auto at = [&](double a, double b, double x) { return a + (b - a) * x; };
  copy.waypoints_.resize(M + f, dof());
  copy.waypoints_.row(0) = waypoints_.row(0);
  for (Eigen::Index k = 0; k < f; ++k)
    copy.waypoints_.row(k + 1) =
        waypoints_.row(0) + fractions[static_cast<std::size_t>(k)] * (waypoints_.row(1) - waypoints_.row(0));
  copy.waypoints_.bottomRows(M - 1) = waypoints_.bottomRows(M - 1);
  if (given_times_) {
    const Eigen::VectorXd& t = *given_times_;
    Eigen::VectorXd u(M + f);
    u[0] = t[0];
    for (Eigen::Index k = 0; k < f; ++k) u[k + 1] = at(t[0], t[1], fractions[static_cast<std::size_t>(k)]);
    u.tail(M - 1) = t.tail(M - 1);
    copy.given_times_ = std::move(u);
  }
  if (!rest_.empty()) copy.rest_.insert(copy.rest_.begin() + 1, static_cast<std::size_t>(f), 0);
  // the inserted knots are none of the user's waypoints
  std::vector<int> indices = waypoint_indices();
  for (std::size_t i = 1; i < indices.size(); ++i) indices[i] += static_cast<int>(f);
  copy.waypoint_indices_ = std::move(indices);
  copy.settings_.intervals = static_cast<int>(M + f) - 1;
  copy.arc_lengths_ = Eigen::VectorXd::Zero(M + f);
  copy.baseline_shape();
  if (copy.auto_duration_) copy.shortest_uniform_duration();
  return copy;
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
// waypoint is one waypoint (distinct_waypoints). A knot layout (rest flags or waypoint indices
// given: the planner's knots, e.g. read back from a record) need only have distinct rows: the
// end ramps of a short move are closer than kDuplicateTolerance.
void Task::merge_duplicates() {
  const Eigen::MatrixXd& q = waypoints_;
  const bool layout = !rest_.empty() || !waypoint_indices_.empty();
  const std::vector<Eigen::Index> keep =
      distinct_waypoints(q, layout ? 0.0 : kDuplicateTolerance);
  if (keep.size() < 2)
    argument_error("waypoints", "", "must hold at least 2 distinct waypoints, all ", q.rows(),
                   " are the same");
  if (static_cast<Eigen::Index>(keep.size()) == q.rows()) return;
  if (!rest_.empty() || !waypoint_indices_.empty())
    argument_error("waypoints", "", "hold consecutive equal rows, which a knot layout (rest, "
                   "waypoint_indices) cannot have");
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

}  // namespace timejerk
