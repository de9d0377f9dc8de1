#include "timejerk/path/path.hpp"

#include "common/brief_number.hpp"
#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace timejerk {
namespace {

constexpr double kDegree = 0.017453292519943295769236907684886;

using detail::brief;

std::string junction(std::size_t k) {  // between the 1-based segments k and k + 1
  return concat("between segments ", k, " and ", k + 1, ": ");
}

// An ArgumentError about segment k (0-based `k` here: the later one of the junction) whose
// `argument` names what is wrong with it: its start, its orientation or (tangent) the segments.
template <typename... Parts>
[[noreturn]] void junction_error(std::size_t k, const char* argument, const std::string& subject,
                                 const Parts&... reason) {
  throw ArgumentError(concat(junction(k), subject), argument, "", concat(reason...),
                      static_cast<int>(k));
}

void check_junction(const Segment& before, const Segment& after, std::size_t k) {
  const double gap = (start(after) - end(before)).norm();
  if (!(gap <= kPointTolerance))
    junction_error(k, "start", concat("segment ", k + 1, "'s "), "is ", brief(gap),
                   " m from the end of the previous segment (at most ", brief(kPointTolerance),
                   " m allowed)");
  const Eigen::Vector3d t0 = tangent(before, length(before));
  const Eigen::Vector3d t1 = tangent(after, 0.0);
  const double turn = std::atan2(t0.cross(t1).norm(), t0.dot(t1)) / kDegree;
  if (!(turn <= kTangentTolerance))
    junction_error(k, "tangent", "", "turns ", brief(turn), " deg (at most ",
                   brief(kTangentTolerance), " deg allowed); insert an arc");
  const double jump = rotation_angle(end_orientation(before), start_orientation(after));
  if (!(jump <= kOrientationTolerance))
    junction_error(k, "orientation", "", "jumps ", brief(jump), " rad (", brief(jump / kDegree),
                   " deg; at most ", brief(kOrientationTolerance),
                   " rad allowed); start the segment with the end orientation of the previous one");
}

}  // namespace

Path::Path(std::vector<Segment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) argument_error("segments", "",
                                        "must hold at least one Line or Arc, got none");
  starts_.reserve(segments_.size());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    if (i > 0) check_junction(segments_[i - 1], segments_[i], i);
    starts_.push_back(length_);
    length_ += timejerk::length(segments_[i]);
  }
}

std::pair<std::size_t, double> Path::locate(double s) const {
  if (!(s >= -kPointTolerance && s <= length_ + kPointTolerance))
    argument_error("s", "", "must be in [0, ", length_, "] m (the path length), got ", s);
  if (s >= length_) return {segments_.size() - 1, timejerk::length(segments_.back())};
  // The last segment that begins at or before s.
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - starts_.begin() - 1, 0));
  return {k, std::max(0.0, s - starts_[k])};
}

Eigen::Matrix4d Path::pose(double s) const {
  const auto [k, local] = locate(s);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = timejerk::orientation(segments_[k], local).toRotationMatrix();
  T.topRightCorner<3, 1>() = timejerk::position(segments_[k], local);
  return T;
}

Eigen::Vector3d Path::position(double s) const {
  const auto [k, local] = locate(s);
  return timejerk::position(segments_[k], local);
}

Eigen::Vector3d Path::tangent(double s) const {
  const auto [k, local] = locate(s);
  return timejerk::tangent(segments_[k], local);
}

Eigen::Quaterniond Path::orientation(double s) const {
  const auto [k, local] = locate(s);
  return timejerk::orientation(segments_[k], local);
}

}  // namespace timejerk
