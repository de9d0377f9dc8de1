// Task::plan_processes(): the process segments (Segment::speed, beyond the paper) as speed bands
// of the tool-speed rows, after the checks that reject a speed the joint limits cannot hold.
//
// A band covers every interval that overlaps its segment (the constant-speed stretch extends
// past the segment's ends by less than one interval), so the whole segment is held at speed.
// Before planning, the speed is checked at each waypoint on the segment: along the path at
// constant speed v the joints move at q'(s) v and accelerate at q''(s) v^2 (s'' = 0), q' and q''
// the divided differences of the IK waypoints over their arc lengths; either above vmax / amax
// is a ProcessSpeedError naming the segment, the point and the joint. A segment that starts the
// path at rest (or ends it) cannot hold a speed from its first millimetre: also an error, which
// asks for a lead-in (lead-out) segment.
#include "timejerk/task/task.hpp"

#include "common/brief_number.hpp"
#include "timejerk/common/errors.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace timejerk {
namespace {

using detail::brief;

std::string segment_name(const Path& path, std::size_t k) {
  return concat("path.segments[", k, "] (",
                std::holds_alternative<Line>(path.segments()[k]) ? "Line" : "Arc", ")");
}

bool at_rest(const RowMatrixXd& state) { return state.size() == 0 || state.row(0).isZero(); }

}  // namespace

void Task::plan_processes() {
  if (!path_) return;
  const std::vector<Segment>& segments = path_->segments();
  const std::vector<double> starts = path_->segment_starts();
  bool any = false;
  for (const Segment& s : segments) any = any || speed(s).has_value();
  if (!any) return;
  if (!robot_)
    argument_error("path", "", "has process speeds, which need a robot (its kinematics)");
  const int N = settings_.intervals, n = dof();
  const Eigen::VectorXd& S = arc_lengths_;
  std::vector<ProcessBand> bands;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::optional<double> v = speed(segments[k]);
    if (!v) continue;
    const double a = starts[k], b = a + length(segments[k]);
    const std::string name = segment_name(*path_, k);
    if (k == 0 && at_rest(boundary_.start))
      throw ProcessSpeedError(
          concat(name, " starts the path, at rest, so it cannot move at its process speed ",
                 *v, " m/s from its first point: add a lead-in segment before it (a free "
                 "segment on which the tool gets up to speed)"),
          static_cast<int>(k), a, -1);
    if (k + 1 == segments.size() && at_rest(boundary_.end))
      throw ProcessSpeedError(
          concat(name, " ends the path, at rest, so it cannot move at its process speed ", *v,
                 " m/s up to its last point: add a lead-out segment after it"),
          static_cast<int>(k), b, -1);
    // the intervals overlapping [a, b]
    ProcessBand band;
    band.segment = static_cast<int>(k);
    band.speed = *v;
    band.first = -1;
    for (int j = 0; j < N; ++j)
      if (S[j + 1] > a + kPointTolerance && S[j] < b - kPointTolerance) {
        if (band.first < 0) band.first = j;
        band.last = j;
      }
    // the joint rates at constant speed, at every waypoint of the band's interior
    for (int i = std::max(band.first, 1); i <= std::min(band.last + 1, N - 1); ++i) {
      const double h0 = S[i] - S[i - 1], h1 = S[i + 1] - S[i];
      if (!(h0 > 0.0 && h1 > 0.0)) continue;
      const Eigen::VectorXd d0 = (waypoints_.row(i) - waypoints_.row(i - 1)).transpose() / h0;
      const Eigen::VectorXd d1 = (waypoints_.row(i + 1) - waypoints_.row(i)).transpose() / h1;
      const Eigen::VectorXd first = (h1 * d0 + h0 * d1) / (h0 + h1);
      const Eigen::VectorXd second = 2.0 * (d1 - d0) / (h0 + h1);
      for (int p = 0; p < n; ++p) {
        const double rate = std::abs(first[p]) * *v, accel = std::abs(second[p]) * *v * *v;
        const char* what = rate > vmax_[p] ? "velocity" : accel > amax_[p] ? "acceleration" : "";
        if (*what == '\0') continue;
        const Eigen::Vector3d x = path_->position(S[i]);
        throw ProcessSpeedError(
            concat(name, ": the process speed ", *v, " m/s needs joint ", p + 1, " (",
                   joint_names_[p], ") ", what, " ",
                   brief(rate > vmax_[p] ? rate : accel),
                   rate > vmax_[p] ? concat(" rad/s > vmax ", vmax_[p], " rad/s")
                                   : concat(" rad/s^2 > amax ", amax_[p], " rad/s^2"),
                   " first at s = ", brief(S[i]), " m along the path, point (", brief(x[0]),
                   ", ", brief(x[1]), ", ", brief(x[2]), ") m",
                   path_->locate(S[i]).first == k
                       ? std::string()
                       : concat(" (in the interval the speed band shares with ",
                                segment_name(*path_, path_->locate(S[i]).first), ")"),
                   "; lower the speed or raise the limits"),
            static_cast<int>(k), S[i], p);
      }
    }
    if (!bands.empty() && band.first <= bands.back().last) {
      if (bands.back().speed != band.speed)
        throw ProcessSpeedError(
            concat(segment_name(*path_, bands.back().segment), " and ", name,
                   " have different process speeds (", bands.back().speed, " and ", band.speed,
                   " m/s) but share interval ", band.first, " of 0..", N - 1,
                   ": put a free segment between them, or more intervals"),
            static_cast<int>(k), a, -1);
      bands.back().last = band.last;  // the same speed: one band
      continue;
    }
    bands.push_back(band);
  }
  tool_speed_ = std::make_shared<const ToolSpeedConstraint>(
      *robot_,
      settings_.tool_speed_max ? *settings_.tool_speed_max
                               : std::numeric_limits<double>::infinity(),
      settings_.tool_samples, std::move(bands),
      settings_.tool_acceleration_max ? *settings_.tool_acceleration_max
                                      : std::numeric_limits<double>::infinity());
}

}  // namespace timejerk
