// Internal: the Bernstein hulls of a spline's intervals and the bounds on the flange's motion
// derived from them (cartesian_deviation.hpp, tool_bounds.hpp state the method).
#pragma once

#include "timejerk/kinematics/robot.hpp"
#include "timejerk/spline/spline.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk::detail {

/// Value of a Bernstein polynomial with coefficients b at u in [0, 1] (de Casteljau).
double bezier(const Eigen::VectorXd& b, double u, Eigen::VectorXd& work);

/// One interval of a spline: the Bernstein coefficients of every joint's q [rad], q' [rad/s]
/// and q'' [rad/s^2] over u in [0, 1], and the hull bounds V >= max |q_j'| [rad/s],
/// A >= max |q_j''| [rad/s^2], Jk >= max |q_j'''| [rad/s^3].
struct IntervalHull {
  std::vector<Eigen::VectorXd> position, velocity, acceleration;
  Eigen::VectorXd V, A, Jk;
};

std::vector<IntervalHull> interval_hulls(const JointSpline& spline);

/// Bound on the tool's acceleration [m/s^2] over an interval, from its hull bounds and the reach
/// bounds C (reach_bounds): sum_j C_j |q_j''| + sum_jk C_max(j,k) |q_j'| |q_k'|.
double acceleration_bound(const Eigen::VectorXd& C, const IntervalHull& h);

/// Bound on the tool's jerk [m/s^3] over an interval: sum_j C_j |q_j'''|
/// + 3 sum_jk C_max(j,k) |q_j''| |q_k'| + sum_jkl C_max(j,k,l) |q_j'| |q_k'| |q_l'|.
double jerk_bound(const Eigen::VectorXd& C, const IntervalHull& h);

/// The joint state of interval `i` at local time u in [0, 1]: q [rad], q' [rad/s] and
/// q'' [rad/s^2] (each (n,)).
void hull_state(const IntervalHull& h, double u, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                Eigen::VectorXd& qdd, Eigen::VectorXd& work);

}  // namespace timejerk::detail
