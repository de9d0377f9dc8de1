#include "timejerk/kinematics/tool_acceleration.hpp"

#include <Eigen/Geometry>

namespace timejerk {

Eigen::Vector3d tool_acceleration(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  Eigen::Vector3d out = J.topRows<3>() * qdd;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // angular velocity of the joints before b
  for (Eigen::Index b = 0; b < J.cols(); ++b) {
    const Eigen::Vector3d wb = J.block<3, 1>(3, b) * qd[b];
    out += (2.0 * w + wb).cross(J.block<3, 1>(0, b) * qd[b]);
    w += wb;
  }
  return out;
}

}  // namespace timejerk
