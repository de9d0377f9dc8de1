// cartesian_deviation(): how far the executed tool path FK(q(t)) strays from a Cartesian task's
// path, certified over continuous time (beyond the paper: it fixes N = 100; this bound lets a
// tolerance choose N).
//
// Method (branch and bound on a second-order Taylor bound, stated in the README):
// - The arm: for a serial chain with unit joint axes z_j through o_j, the flange position p(q)
//   has dp/dq_j = z_j x (p - o_j) and d2p/dq_j dq_k = z_j x (z_k x (p - o_k)) (j <= k), so
//   |dp/dq_j| <= C_j and |d2p/dq_j dq_k| <= C_max(j,k), where C_j is the sum of the lengths of
//   the chain's link offsets beyond joint j (prismatic joints: their largest travel; their
//   column norm is 1). On a spline piece with |q_j'| <= V_j and |q_j''| <= A_j (the maxima of
//   its Bernstein coefficients, a certified hull), |p'| <= sum C_j V_j and
//   |p''| <= sum C_j A_j + sum_jk C_max(j,k) V_j V_k. The angular speed is <= sum V_j (revolute).
// - The path: on a line the distance vector g = (I - u u^T)(p - a), on an arc
//   g = (n.(p - o), |p_perp| - radius); |g| is the distance to the segment while the projection
//   stays within it, and |g''| <= |p''| (+ |p'|^2 / |p_perp|min on an arc). On a sub-interval of
//   radius r about c: |g(t)| <= max(|g(c) - r g'(c)|, |g(c) + r g'(c)|) + |g''|max r^2 / 2.
//   Elsewhere (a projection that may leave the segment) the distance to the clamped segment is
//   1-Lipschitz in p: d(c) + r |p'|max.
// - The orientation: the angle of the error rotation E = O(sigma)^T R between FK's rotation and
//   the path's (slerped) orientation at the closest point sigma of the segment. E turns at
//   omega_E = omega - sigma' w_seg b (w_seg the slerp rate [rad/m], b its axis, fixed in space),
//   and |omega_E'| <= |omega'| + w_seg |sigma''| with |omega'| <= sum A_j + sum_j V_j sum_{k<j} V_k:
//   angle(E(t)) <= angle(E(c)) + r |omega_E(c)| + (|omega'|max + w_seg |sigma''|max) r^2 / 2.
//   Where the projection may leave the segment: the Lipschitz bound, constant
//   |omega|max + w_seg |sigma'|max.
// Sub-intervals whose bound exceeds the largest attained value by more than `relative_tolerance`
// are halved until none does: the result is never below the true maximum and at most that
// fraction above the largest value found at an evaluated point. The position and the orientation
// are refined apart, so that the position certificate does not depend on whether the orientation
// is certified too (check() certifies both, a plan without orientation tolerance the position).
#pragma once

#include "timejerk/spline/spline.hpp"
#include "timejerk/task/task.hpp"
#include "timejerk/plan/tool_bounds.hpp"

#include <Eigen/Core>

namespace timejerk {

/// Options of cartesian_deviation(), plain data.
struct DeviationOptions {
  /// the certificate may exceed the largest attained deviation by this fraction [-], > 0
  double relative_tolerance = 0.25;
  double position_floor = 1e-9;     ///< deviations below this are not refined [m]
  double orientation_floor = 1e-9;  ///< deviations below this are not refined [rad]
  bool orientation = true;          ///< also certify the orientation deviation
  int max_depth = 30;               ///< halvings of one interval at most
  /// forward-kinematics evaluations at most for each quantity (the position, then the
  /// orientation, refined apart): beyond them the open sub-intervals keep their (still
  /// certified, looser) bounds, so that the cost stays bounded on any trajectory. The widest
  /// bound is halved first, so that those left open are the tightest the budget allows.
  int max_evaluations = 400000;
};

/// What cartesian_deviation() found.
struct CartesianDeviation {
  double position = 0.0;              ///< certified max distance of FK(q(t)) from the path [m]
  double position_attained = 0.0;     ///< the largest distance at an evaluated point [m]
  double position_time = 0.0;         ///< t of position_attained [s]
  double orientation = 0.0;           ///< certified max orientation deviation [rad]
  double orientation_attained = 0.0;  ///< the largest at an evaluated point [rad]
  double orientation_time = 0.0;      ///< t of orientation_attained [s]
  int evaluations = 0;                ///< forward-kinematics evaluations
};

/// (n,) the constants C_j [m] of the file comment for `robot` (revolute: the summed link offsets
/// beyond joint j plus the travel of prismatic joints beyond it; prismatic: 1). ArgumentError
/// for a prismatic joint without finite position limits.
Eigen::VectorXd reach_bounds(const Robot& robot);

/// The certified deviation of `spline` (the task's waypoints at some dt) from the path of
/// `task` (a Cartesian task). ArgumentError for a joint-space task or a spline of other
/// waypoints.
CartesianDeviation cartesian_deviation(const Task& task, const JointSpline& spline,
                                       const DeviationOptions& options = {});

}  // namespace timejerk
