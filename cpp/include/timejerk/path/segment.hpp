// The segments of a Cartesian path: straight lines and spatial circular arcs, each carrying a
// tool orientation that is interpolated along it.
//
// Conventions (shared by every class here and by the Python API):
// - Units: positions [m], arc lengths [m], angles [rad].
// - s is the arc length along ONE segment [m], measured from its start and clamped to
//   [0, length()]; NaN throws std::invalid_argument.
// - Orientation: Eigen::Quaterniond (stored normalised; q and -q are the same orientation).
//   Along a segment the orientation is the slerp from start_orientation() to end_orientation()
//   by the fraction s / length() of its arc length, along the shorter of the two great arcs.
//   A constant orientation (end = start, the default) is the simplest case. Python accepts an
//   orientation as a (3, 3) rotation matrix or a (4,) quaternion (x, y, z, w) (scalar last, as
//   in ROS, SciPy and Eigen's coeffs()); it is normalised; a zero-norm quaternion is a ValueError.
// - Construction validates everything (finite input, non-degenerate geometry, non-zero
//   quaternions) and throws std::invalid_argument whose message starts with the segment kind
//   ("Line: ...", "Arc: ..."), so an existing segment is always well-formed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <variant>

namespace timejerk {

/// Two points closer than this [m] coincide (segment validation and path continuity).
inline constexpr double kPointTolerance = 1e-9;

/// A straight segment from start() to end().
class Line {
 public:
  /// From start to end [m] (finite, at least kPointTolerance apart). The orientation goes from
  /// start_orientation to end_orientation (default: start_orientation, i.e. constant).
  Line(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
       const Eigen::Quaterniond& start_orientation = Eigen::Quaterniond::Identity(),
       std::optional<Eigen::Quaterniond> end_orientation = std::nullopt);

  /// |end - start| [m].
  double length() const { return length_; }
  /// Point at arc length s [m] (clamped to [0, length]); exactly start()/end() at the ends.
  Eigen::Vector3d position(double s) const;
  /// Unit direction of travel (the same everywhere) [-].
  Eigen::Vector3d tangent(double s) const;
  /// Slerped orientation at arc length s [m] (clamped to [0, length]).
  Eigen::Quaterniond orientation(double s) const;

  const Eigen::Vector3d& start() const { return start_; }  ///< start [m]
  const Eigen::Vector3d& end() const { return end_; }      ///< end [m]
  const Eigen::Quaterniond& start_orientation() const { return start_orientation_; }
  const Eigen::Quaterniond& end_orientation() const { return end_orientation_; }
  /// The process speed [m/s] the tool holds on this segment (beyond the paper: a constant-speed
  /// process segment, e.g. a bead), or none: the planner is free here.
  std::optional<double> speed() const { return speed_; }
  /// A copy with process speed `speed` [m/s] (finite and > 0; nullopt: none). Throws
  /// ArgumentError ("Line: speed ..." / "Arc: speed ...") otherwise.
  Line with_speed(std::optional<double> speed) const;

 private:
  Eigen::Vector3d start_, end_, direction_;
  double length_;
  Eigen::Quaterniond start_orientation_, end_orientation_;
  std::optional<double> speed_;
};

/// A circular arc in any plane of space, travelled by a rotation of angle() about axis()
/// through center().
class Arc {
 public:
  /// The arc of the circle through start, via and end [m] that starts at start, passes via and ends at
  /// end. The three points must be finite, pairwise at least kPointTolerance apart and not
  /// collinear (sine of the angle at `via` >= 1e-9).
  Arc(const Eigen::Vector3d& start, const Eigen::Vector3d& via, const Eigen::Vector3d& end,
      const Eigen::Quaterniond& start_orientation = Eigen::Quaterniond::Identity(),
      std::optional<Eigen::Quaterniond> end_orientation = std::nullopt);

  /// The arc that rotates `start` [m] by `angle` [rad] about the line through `center` [m]
  /// along `axis` (any non-zero length; right-handed: a positive angle turns counter-clockwise
  /// seen from the tip of axis; a negative angle turns the other way, 0 < |angle| < 2 pi).
  /// `center` may be any point of the rotation axis: the circle's centre is its projection onto
  /// the plane through `start` normal to `axis`. The start must be at least kPointTolerance off
  /// the axis. The stored axis() is flipped for a negative angle, so angle() is always > 0.
  static Arc from_center(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double angle,
                         const Eigen::Vector3d& start,
                         const Eigen::Quaterniond& start_orientation =
                             Eigen::Quaterniond::Identity(),
                         std::optional<Eigen::Quaterniond> end_orientation = std::nullopt);

  /// Centre of the circle [m].
  const Eigen::Vector3d& center() const { return center_; }
  /// Unit normal of the plane of the arc, oriented so that travel is a positive rotation.
  const Eigen::Vector3d& axis() const { return axis_; }
  /// Radius [m].
  double radius() const { return radius_; }
  /// Swept angle [rad], in (0, 2 pi).
  double angle() const { return angle_; }
  /// radius * angle [m].
  double length() const { return radius_ * angle_; }
  /// Point at arc length s [m] (clamped to [0, length]); exactly start()/end() at the ends.
  Eigen::Vector3d position(double s) const;
  /// Unit direction of travel axis x (p - center) / radius [-].
  Eigen::Vector3d tangent(double s) const;
  /// Slerped orientation at arc length s [m] (clamped to [0, length]).
  Eigen::Quaterniond orientation(double s) const;

  const Eigen::Vector3d& start() const { return start_; }  ///< start [m]
  const Eigen::Vector3d& end() const { return end_; }      ///< end [m]
  /// The given via point, or the mid-point of the arc for from_center [m].
  const Eigen::Vector3d& via() const { return via_; }
  const Eigen::Quaterniond& start_orientation() const { return start_orientation_; }
  const Eigen::Quaterniond& end_orientation() const { return end_orientation_; }
  /// The process speed [m/s] the tool holds on this segment (beyond the paper: a constant-speed
  /// process segment, e.g. a bead), or none: the planner is free here.
  std::optional<double> speed() const { return speed_; }
  /// A copy with process speed `speed` [m/s] (finite and > 0; nullopt: none). Throws
  /// ArgumentError ("Line: speed ..." / "Arc: speed ...") otherwise.
  Arc with_speed(std::optional<double> speed) const;

 private:
  Arc() = default;
  double clamp(double s) const;  // s in [0, length], NaN throws
  Eigen::Vector3d radial(double s) const;  // unit vector from the centre at s

  Eigen::Vector3d start_, via_, end_, center_, axis_;
  Eigen::Vector3d e1_, e2_;  // in-plane frame: e1 towards start, e2 = axis x e1
  double radius_ = 0.0, angle_ = 0.0;
  Eigen::Quaterniond start_orientation_, end_orientation_;
  std::optional<double> speed_;
};

/// One piece of a Path.
using Segment = std::variant<Line, Arc>;

// The common interface of both kinds, for code that holds a Segment.
double length(const Segment& segment);
Eigen::Vector3d position(const Segment& segment, double s);
Eigen::Vector3d tangent(const Segment& segment, double s);
Eigen::Quaterniond orientation(const Segment& segment, double s);
const Eigen::Vector3d& start(const Segment& segment);
const Eigen::Vector3d& end(const Segment& segment);
const Eigen::Quaterniond& start_orientation(const Segment& segment);
const Eigen::Quaterniond& end_orientation(const Segment& segment);
/// The segment's process speed [m/s], or nullopt (see Line::speed).
std::optional<double> speed(const Segment& segment);

/// `q` normalised; throws std::invalid_argument("`name` must be a finite quaternion with
/// non-zero norm ...") when it is not finite or its norm is below 1e-12.
Eigen::Quaterniond normalized_orientation(const Eigen::Quaterniond& q, const std::string& name);

/// Angle of the rotation between two orientations [rad], in [0, pi] (q and -q are equal).
double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace timejerk
