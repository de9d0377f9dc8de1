// A Cartesian tool path: a tangent-continuous chain of Line and Arc segments (segment.hpp),
// parametrised by arc length s [m] from its start.
//
// Continuity is checked on construction, at every junction (segments are numbered from 1 in
// every message, as in "between segments 2 and 3: ..."):
// - position: segment k+1 starts within kPointTolerance (1e-9 m) of the end of segment k;
// - tangent: the directions of travel agree within kTangentTolerance (1 deg), because the time
//   scale never stops on the way and a corner would need infinite joint acceleration;
// - orientation: the end orientation of segment k equals the start orientation of segment k+1
//   within kOrientationTolerance (1e-9 rad of rotation angle; q and -q are equal).
// A violation, or an empty list, throws std::invalid_argument (ValueError in Python).
//
// Queries take s in [0, length()] [m]; values within kPointTolerance outside are clamped (they
// come from rounding), anything further out or NaN throws std::invalid_argument. At a junction
// the later segment is used (positions agree there; tangents to within 1 deg).
#pragma once

#include "timejerk/path/segment.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <utility>
#include <vector>

namespace timejerk {

/// Largest turn of the tangent at a junction [deg].
inline constexpr double kTangentTolerance = 1.0;
/// Largest orientation jump at a junction [rad].
inline constexpr double kOrientationTolerance = 1e-9;

class Path {
 public:
  /// The chain of `segments` (at least one), checked for continuity (see above).
  explicit Path(std::vector<Segment> segments);

  /// Total arc length [m]: the sum of the segments' exact lengths.
  double length() const { return length_; }
  /// Homogeneous tool pose at arc length s [m]: rotation = orientation(s), translation =
  /// position(s).
  Eigen::Matrix4d pose(double s) const;
  /// Tool position at arc length s [m].
  Eigen::Vector3d position(double s) const;
  /// Unit direction of travel at arc length s [-].
  Eigen::Vector3d tangent(double s) const;
  /// Tool orientation (slerp within the segment) at arc length s.
  Eigen::Quaterniond orientation(double s) const;

  const std::vector<Segment>& segments() const { return segments_; }
  /// Arc length at which each segment begins [m] (first 0; one entry per segment).
  std::vector<double> segment_starts() const { return starts_; }
  /// The segment holding arc length s and the arc length within it [m] (s checked as above).
  std::pair<std::size_t, double> locate(double s) const;

 private:
  std::vector<Segment> segments_;
  std::vector<double> starts_;
  double length_ = 0.0;
};

}  // namespace timejerk
