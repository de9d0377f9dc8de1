// The plain-data description of a serial chain that dynamics needs beyond kinematics: one
// segment per URDF joint on the path from the base to the tip (fixed joints included), each with
// its joint origin, axis and the inertia of its child link.
//
// Conventions (those of URDF): segment i maps its parent frame to its child link frame by
//   T_i(q) = origin_i * motion(axis_i, q_i),
// motion a rotation about (revolute, continuous) or a translation along (prismatic) the unit
// `axis` given in the child frame, the identity for a fixed segment. The inertial of segment i is
// its child link's mass [kg], centre of mass [m] and rotational inertia about the centre of
// mass [kg m^2], both expressed in the child link frame. Bodies rigidly attached beyond the tip
// (fixed joints, and movable joints locked at their rest position) are lumped into the tip's
// inertial.
#pragma once

#include "timejerk/kinematics/kinematics_util.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace timejerk {

/// Mass properties of one rigid body in a given frame.
struct Inertial {
  double mass = 0.0;                                        ///< [kg]
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< about the centre of mass [kg m^2]

  /// The same body seen from a frame in which this body's frame has pose `T` (4x4).
  Inertial transformed(const Eigen::Matrix4d& T) const;
  /// The rigid union of this body and `other` (both in the same frame).
  Inertial combined(const Inertial& other) const;
};

/// One segment of the chain (see the file comment for the conventions).
struct ChainSegment {
  std::string joint_name;       ///< the URDF joint (or the built-in arm's joint)
  bool movable = true;          ///< false for a fixed joint
  JointType type = JointType::revolute;  ///< when movable
  Eigen::Matrix4d origin = Eigen::Matrix4d::Identity();  ///< parent -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       ///< unit, in the joint frame
  Inertial inertial;            ///< the child link's, in the child frame
};

/// The pose of `segment` at joint value `q` [rad] or [m] (ignored when fixed): origin * motion.
Eigen::Matrix4d segment_pose(const ChainSegment& segment, double q);

}  // namespace timejerk
