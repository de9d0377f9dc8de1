// path_deviation(): how far a joint trajectory strays from the polyline of its waypoints, in
// joint space, certified over continuous time.
//
// Between input waypoints i and i+1 (knots waypoint_indices[i] .. waypoint_indices[i+1]) the
// trajectory is compared with the segment [w_i, w_{i+1}]: the Euclidean distance [rad] from q(t)
// to the segment (the perpendicular part and any overshoot beyond its ends). Each spline piece
// is a Bezier curve inside the convex hull of its control points (its Bernstein coefficients);
// the distance to a segment is convex, so its largest value at a control point bounds it on the
// whole piece. Pieces whose bound exceeds the largest distance attained on their segment (by
// more than rtol relative plus atol) are halved by de Casteljau until none does.
#pragma once

#include "timejerk/spline/spline.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// What path_deviation() found.
struct PathDeviation {
  double max_deviation = 0.0;  ///< certified max distance from the polyline [rad]
  Eigen::VectorXd per_segment;  ///< (M-1,) certified max per waypoint segment [rad]
  Eigen::VectorXd attained;     ///< (M-1,) the largest distance at an evaluated point [rad]
  double worst_time = 0.0;      ///< t of the largest attained distance [s]
};

/// (Knots 1..m of a spline with a full start state, SplineBoundary::start_higher, are skipped:
/// free knots are no waypoints.)
/// The certified deviation of `spline` from the polyline through its knots `waypoint_indices`
/// (M,) (strictly increasing, first 0, last N; the knots there are the waypoints).
/// per_segment[i] is never below the true maximum and at most rtol relative plus atol [rad]
/// above it (or the bound at max_depth halvings). invalid_argument for bad indices.
PathDeviation path_deviation(const JointSpline& spline, const std::vector<int>& waypoint_indices,
                             double rtol = 1e-6, double atol = 1e-12, int max_depth = 40);

}  // namespace timejerk
