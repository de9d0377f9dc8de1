#include "timejerk/kinematics/chain_model.hpp"

#include <Eigen/Geometry>

namespace timejerk {

Inertial Inertial::transformed(const Eigen::Matrix4d& T) const {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  Inertial out;
  out.mass = mass;
  out.center_of_mass = R * center_of_mass + T.topRightCorner<3, 1>();
  out.inertia = R * inertia * R.transpose();
  return out;
}

Inertial Inertial::combined(const Inertial& other) const {
  const double m = mass + other.mass;
  if (!(m > 0.0)) return Inertial{};
  Inertial out;
  out.mass = m;
  out.center_of_mass = (mass * center_of_mass + other.mass * other.center_of_mass) / m;
  // Parallel axes: each body's inertia moved from its own centre of mass to the common one.
  const auto shifted = [&](const Inertial& b) {
    const Eigen::Vector3d r = b.center_of_mass - out.center_of_mass;
    return Eigen::Matrix3d(b.inertia + b.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                 r * r.transpose()));
  };
  out.inertia = shifted(*this) + shifted(other);
  return out;
}

Eigen::Matrix4d segment_pose(const ChainSegment& segment, double q) {
  if (!segment.movable) return segment.origin;
  Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();
  if (segment.type == JointType::prismatic)
    motion.topRightCorner<3, 1>() = q * segment.axis;
  else
    motion.topLeftCorner<3, 3>() = Eigen::AngleAxisd(q, segment.axis).toRotationMatrix();
  return segment.origin * motion;
}

}  // namespace timejerk
