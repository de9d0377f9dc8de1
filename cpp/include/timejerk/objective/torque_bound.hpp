// A certified bound of the joint torques over continuous time: for a JointSpline q(t) and the
// torque limits of a TorqueConstraint, an upper bound of
//   max over t in [0, T] of |tau_p(t)| / torque_max_p,   tau = ID(q(t), q'(t), q''(t)),
// per joint p, that no instant exceeds (not merely the samples).
//
// Method: branch and bound over time boxes [s0, s1] of the spline's segments. On a box, the
// Bernstein coefficients of q, q', q'', q''' restricted to it (de Casteljau) enclose their ranges
// (the convex hull, widened for rounding); the recursive Newton-Euler in outward-rounded interval
// arithmetic (Dynamics::enclose, enclose_rate) turns them into an enclosure of tau, intersected
// with the mean-value form tau(t_c) + [dtau/dt] [-h, h] (h the box's half length [s]; the
// Coulomb step, not differentiable where q' changes sign, is enclosed apart), whose
// overestimate shrinks with the square of the box. The box with the largest gap between its bound
// and the best value attained so far (tau at the box centres, in double) is bisected until every
// joint's bound is within `relative_tolerance` of its attained value (relative to that value, or to
// 1% of the limit for a joint that stays below it) and is decided against the limit (bound <= 1 or
// attained > 1), or the work cap is hit (the bound is then still certified, only looser).
#pragma once

#include "timejerk/objective/torque_constraint.hpp"
#include "timejerk/spline/spline.hpp"

#include <Eigen/Core>

namespace timejerk {

/// Tuning of certify_torque.
struct TorqueBoundOptions {
  double relative_tolerance = 1e-3;  ///< bound <= attained * (1 + this), > 0
  int max_boxes = 200000;            ///< work cap: at most this many boxes evaluated, >= 1
};

/// Result of certify_torque (all (n,), per joint).
struct TorqueBound {
  /// certified: |tau_p(t)| / torque_max_p <= bound_p for every t in [0, T] [-]
  Eigen::VectorXd bound;
  Eigen::VectorXd ratio;   ///< attained: |tau_p| / torque_max_p at `time` (a lower bound) [-]
  Eigen::VectorXd time;    ///< where `ratio` is attained [s]
  Eigen::VectorXd torque;  ///< tau_p there (signed) [N m]
  bool converged = false;  ///< every joint within the tolerance and decided against its limit
  int boxes = 0;           ///< boxes evaluated
};

/// The certified torque bound of `spline` (its dof must be the constraint's) under `torque`'s
/// dynamics and limits. Throws std::invalid_argument (ArgumentError) naming a mis-sized spline or
/// a bad option. Deterministic; thread-safe.
TorqueBound certify_torque(const TorqueConstraint& torque, const JointSpline& spline,
                           const TorqueBoundOptions& options = {});

}  // namespace timejerk
