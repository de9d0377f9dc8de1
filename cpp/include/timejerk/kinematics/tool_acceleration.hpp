// The flange's linear acceleration from the geometric Jacobian alone (beyond the paper: the
// tool-acceleration limit and the certified process-speed ripple use it).
//
// For a serial chain the derivative of the geometric Jacobian's linear column b along joint a
// is J_w,min(a,b) x J_v,max(a,b) (its angular column: J_w,a x J_w,b for a < b, else 0; the
// angular column of a prismatic joint is 0, so the rule holds for prismatic joints too). Hence
//   p'' = J_v q'' + sum_ab (J_w,min(a,b) x J_v,max(a,b)) q_a' q_b'
//       = J_v q'' + sum_b (2 w_b + J_w,b q_b') x J_v,b q_b',   w_b = sum_{a<b} J_w,a q_a',
// exact (no finite differences), O(n) given J.
#pragma once

#include <Eigen/Core>

namespace timejerk {

/// The flange-origin acceleration p'' [m/s^2] (base frame) of a chain with geometric Jacobian
/// `J` (6, n) (Robot::jacobian at q) moving at joint rates `qd` (n,) [rad/s] and accelerations
/// `qdd` (n,) [rad/s^2].
Eigen::Vector3d tool_acceleration(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdd);

}  // namespace timejerk
