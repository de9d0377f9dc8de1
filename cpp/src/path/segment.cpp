#include "timejerk/path/segment.hpp"

#include "common/brief_number.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>

namespace timejerk {
namespace {

using detail::brief;

constexpr double kTwoPi = 6.283185307179586476925286766559;

// s clamped to [0, length]; NaN is an error (a clamp would hide it).
double clamp_arc_length(double s, double length) {
  if (std::isnan(s)) argument_error("s", "", "must not be NaN");
  return std::clamp(s, 0.0, length);
}

// Positions beyond this are not a robot's workspace, and their squares overflow (a 1e200 m arc
// would report "collinear (sine nan)" and a 1e300 m line an infinite length).
constexpr double kMaxCoordinate = 1e6;  // [m]

void require_point(const Eigen::Vector3d& p, const char* kind, const char* name) {
  require_finite(p, concat(kind, ": ", name));
  if (!(p.cwiseAbs().maxCoeff() <= kMaxCoordinate))
    argument_error(concat(kind, ": ", name), "", "must have coordinates within +-", kMaxCoordinate,
                     " m, got (", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

// v / |v| for a non-zero finite v. Where |v|^2 would overflow or underflow (components beyond
// ~1e150 or below ~1e-150: [1e300]*4 became (0, 0, 0, 0)) v is first divided by max |v_i|;
// ordinary vectors keep the plain v / |v| (bit-identical to before).
template <typename Vector>
Vector scaled_unit(const Vector& v) {
  const double norm = v.norm();
  if (norm > 1e-150 && norm < 1e150) return v / norm;
  const Vector w = v / v.cwiseAbs().maxCoeff();
  return w / w.norm();
}

void require_apart(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* kind,
                   const char* name_a, const char* name_b) {
  const double gap = (b - a).norm();
  if (!(gap >= kPointTolerance))
    argument_error(concat(kind, ": ", name_b), "", "coincides with ", name_a, " (", brief(gap),
                   " m apart; at least ", brief(kPointTolerance), " m needed)");
}

// The end orientation: the given one, or the start (constant orientation).
Eigen::Quaterniond end_or_start(const std::optional<Eigen::Quaterniond>& end,
                                const Eigen::Quaterniond& start, const char* kind) {
  if (!end) return start;
  return normalized_orientation(*end, concat(kind, ": end_orientation"));
}

Eigen::Quaterniond slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                         double fraction) {
  if (fraction <= 0.0) return q0;
  if (fraction >= 1.0) return q1;
  return q0.slerp(fraction, q1).normalized();  // Eigen's slerp takes the shorter arc
}

}  // namespace

Eigen::Quaterniond normalized_orientation(const Eigen::Quaterniond& q, const std::string& name) {
  if (!q.coeffs().allFinite())
    argument_error(name, "", "must be a finite quaternion, got (x, y, z, w) = (", q.x(), ", ",
                     q.y(), ", ", q.z(), ", ", q.w(), ")");
  if (!(q.coeffs().cwiseAbs().maxCoeff() > 0.0))
    argument_error(name, "", "must be a quaternion with non-zero norm, got norm 0");
  return Eigen::Quaterniond(scaled_unit(Eigen::Vector4d(q.coeffs())));
}

double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);  // 2 atan2(|vec(a b*)|, |w(a b*)|): accurate near 0
}

// ---- Line ----

Line::Line(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
           const Eigen::Quaterniond& start_orientation,
           std::optional<Eigen::Quaterniond> end_orientation)
    : start_(p0), end_(p1) {
  require_point(p0, "Line", "start");
  require_point(p1, "Line", "end");
  require_apart(p0, p1, "Line", "start", "end");
  length_ = (p1 - p0).norm();
  direction_ = (p1 - p0) / length_;
  start_orientation_ = normalized_orientation(start_orientation, "Line: start_orientation");
  end_orientation_ = end_or_start(end_orientation, start_orientation_, "Line");
}

Eigen::Vector3d Line::position(double s) const {
  s = clamp_arc_length(s, length_);
  if (s >= length_) return end_;
  return start_ + s * direction_;
}

Eigen::Vector3d Line::tangent(double s) const {
  clamp_arc_length(s, length_);
  return direction_;
}

Eigen::Quaterniond Line::orientation(double s) const {
  return slerp(start_orientation_, end_orientation_, clamp_arc_length(s, length_) / length_);
}

// ---- Arc ----

Arc::Arc(const Eigen::Vector3d& p0, const Eigen::Vector3d& via, const Eigen::Vector3d& p1,
         const Eigen::Quaterniond& start_orientation,
         std::optional<Eigen::Quaterniond> end_orientation)
    : start_(p0), via_(via), end_(p1) {
  require_point(p0, "Arc", "start");
  require_point(via, "Arc", "via");
  require_point(p1, "Arc", "end");
  require_apart(p0, via, "Arc", "start", "via");
  require_apart(via, p1, "Arc", "via", "end");
  require_apart(p0, p1, "Arc", "start", "end");
  // Circumcentre relative to via: ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2).
  const Eigen::Vector3d a = p0 - via, b = p1 - via;
  const Eigen::Vector3d n = a.cross(b);
  const double sine = n.norm() / (a.norm() * b.norm());
  if (!(sine >= 1e-9))
    argument_error("Arc: via", "", "is collinear with start and end (sine of the angle at via ",
                   brief(sine), " < 1e-09); use a Line");
  center_ = via + (a.squaredNorm() * b - b.squaredNorm() * a).cross(n) / (2.0 * n.squaredNorm());
  // Travel p0 -> via -> p1 turns about (via - p0) x (p1 - via) = b x a.
  axis_ = -n / n.norm();
  radius_ = (p0 - center_).norm();
  e1_ = (p0 - center_) / radius_;
  e2_ = axis_.cross(e1_);
  const Eigen::Vector3d r1 = p1 - center_;
  angle_ = std::atan2(r1.dot(e2_), r1.dot(e1_));
  if (angle_ <= 0.0) angle_ += kTwoPi;
  start_orientation_ = normalized_orientation(start_orientation, "Arc: start_orientation");
  end_orientation_ = end_or_start(end_orientation, start_orientation_, "Arc");
}

Arc Arc::from_center(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double angle,
                     const Eigen::Vector3d& start, const Eigen::Quaterniond& start_orientation,
                     std::optional<Eigen::Quaterniond> end_orientation) {
  require_point(center, "Arc", "center");
  require_finite(axis, "Arc: axis");  // a direction: any finite scale
  require_point(start, "Arc", "start");
  require_finite(angle, "Arc: angle");
  if (!(axis.cwiseAbs().maxCoeff() > 0.0))
    argument_error("Arc: axis", "", "must be non-zero, got norm 0");
  if (!(std::abs(angle) > 0.0 && std::abs(angle) < kTwoPi))
    argument_error("Arc: angle", "", "must satisfy 0 < |angle| < 2 pi [rad], got ", angle);
  Arc arc;
  arc.axis_ = (angle > 0.0 ? 1.0 : -1.0) * scaled_unit(axis);
  arc.angle_ = std::abs(angle);
  arc.center_ = center + arc.axis_ * (start - center).dot(arc.axis_);
  arc.radius_ = (start - arc.center_).norm();
  if (!(arc.radius_ >= kPointTolerance))
    argument_error("Arc: start", "", "lies on the axis (", brief(arc.radius_),
                   " m from it; at least ", brief(kPointTolerance), " m needed)");
  arc.e1_ = (start - arc.center_) / arc.radius_;
  arc.e2_ = arc.axis_.cross(arc.e1_);
  arc.start_ = start;
  arc.via_ = arc.center_ + arc.radius_ * arc.radial(0.5 * arc.length());
  arc.end_ = arc.center_ + arc.radius_ * arc.radial(arc.length());
  arc.start_orientation_ = normalized_orientation(start_orientation, "Arc: start_orientation");
  arc.end_orientation_ = end_or_start(end_orientation, arc.start_orientation_, "Arc");
  return arc;
}

double Arc::clamp(double s) const { return clamp_arc_length(s, length()); }

Eigen::Vector3d Arc::radial(double s) const {
  const double phi = s / radius_;
  return std::cos(phi) * e1_ + std::sin(phi) * e2_;
}

Eigen::Vector3d Arc::position(double s) const {
  s = clamp(s);
  if (s <= 0.0) return start_;
  if (s >= length()) return end_;
  return center_ + radius_ * radial(s);
}

Eigen::Vector3d Arc::tangent(double s) const { return axis_.cross(radial(clamp(s))); }

Eigen::Quaterniond Arc::orientation(double s) const {
  return slerp(start_orientation_, end_orientation_, clamp(s) / length());
}

// ---- Segment ----

double length(const Segment& segment) {
  return std::visit([](const auto& x) { return x.length(); }, segment);
}
Eigen::Vector3d position(const Segment& segment, double s) {
  return std::visit([s](const auto& x) { return x.position(s); }, segment);
}
Eigen::Vector3d tangent(const Segment& segment, double s) {
  return std::visit([s](const auto& x) { return x.tangent(s); }, segment);
}
Eigen::Quaterniond orientation(const Segment& segment, double s) {
  return std::visit([s](const auto& x) { return x.orientation(s); }, segment);
}
const Eigen::Vector3d& start(const Segment& segment) {
  return std::visit([](const auto& x) -> const Eigen::Vector3d& { return x.start(); }, segment);
}
const Eigen::Vector3d& end(const Segment& segment) {
  return std::visit([](const auto& x) -> const Eigen::Vector3d& { return x.end(); }, segment);
}
const Eigen::Quaterniond& start_orientation(const Segment& segment) {
  return std::visit(
      [](const auto& x) -> const Eigen::Quaterniond& { return x.start_orientation(); }, segment);
}
const Eigen::Quaterniond& end_orientation(const Segment& segment) {
  return std::visit(
      [](const auto& x) -> const Eigen::Quaterniond& { return x.end_orientation(); }, segment);
}

}  // namespace timejerk

namespace timejerk {
namespace {

std::optional<double> checked_speed(std::optional<double> speed, const char* kind) {
  if (speed && !(std::isfinite(*speed) && *speed > 0.0))
    argument_error(concat(kind, ": speed"), "", "must be finite and > 0 [m/s], got ", *speed);
  return speed;
}

}  // namespace

Line Line::with_speed(std::optional<double> speed) const {
  Line copy = *this;
  copy.speed_ = checked_speed(speed, "Line");
  return copy;
}

Arc Arc::with_speed(std::optional<double> speed) const {
  Arc copy = *this;
  copy.speed_ = checked_speed(speed, "Arc");
  return copy;
}

std::optional<double> speed(const Segment& segment) {
  return std::visit([](const auto& x) { return x.speed(); }, segment);
}

}  // namespace timejerk
