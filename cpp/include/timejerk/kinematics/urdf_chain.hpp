// A serial kinematic chain read from a URDF (via urdfdom) and evaluated with Orocos KDL: forward
// kinematics, geometric Jacobian and numeric IK within joint limits.
//
// The URDF -> KDL::Chain conversion is our own (kdl_parser is deliberately not used): every
// joint on the path from `base` to `tip` becomes one KDL segment whose fixed frame is the joint
// origin; revolute and continuous joints rotate, prismatic joints slide along the joint axis
// (given in the joint frame, normalised); fixed joints only contribute their origin.
//
// Thread-safety: KDL joints and solvers cache state in mutable members, so every method locks an
// internal mutex; one UrdfChain may be shared by threads, but calls on it then run one at a time.
// For parallel throughput give each thread its own copy (copies are deep and independent).
#pragma once

#include "timejerk/kinematics/chain_model.hpp"
#include "timejerk/kinematics/kinematics_util.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace timejerk {

/// Accuracy [m] and [rad] a numeric IK solution must reach (position error and rotation angle
/// of the flange pose), or it is rejected.
inline constexpr double numeric_ik_tolerance = 1e-9;

class UrdfChain {
 public:
  /// The chain from link `base` to link `tip` of the URDF in `source`: XML text when its first
  /// non-blank character is '<', a file path otherwise.
  ///
  /// Limits: revolute and prismatic joints take <limit lower upper> [rad] or [m]; continuous
  /// joints get (-inf, inf). Velocity limits come from <limit velocity> [rad/s] or [m/s]; a
  /// missing or zero velocity means unlimited (+inf).
  ///
  /// Throws std::invalid_argument (naming `source`, `base` or `tip`) for an unreadable file,
  /// malformed XML or URDF (including loops and links with two parents, which urdfdom rejects),
  /// an unknown link, a tip not below the base, a chain without movable joints, a floating,
  /// planar or mimic joint, a zero joint axis, or inconsistent limits. urdfdom's console output
  /// is captured into the message instead of being printed.
  static UrdfChain parse(const std::string& source, const std::string& base,
                         const std::string& tip);

  UrdfChain(const UrdfChain& other);
  UrdfChain& operator=(const UrdfChain& other);
  UrdfChain(UrdfChain&& other) noexcept;
  UrdfChain& operator=(UrdfChain&& other) noexcept;
  ~UrdfChain();

  int dof() const;                                       ///< number of movable joints
  const std::string& robot_name() const;                 ///< the URDF's <robot name>
  const std::vector<std::string>& joint_names() const;   ///< movable joints, base to tip
  const std::vector<JointType>& joint_types() const;     ///< per movable joint
  const Eigen::MatrixX2d& position_limits() const;       ///< (dof, 2) [rad] or [m]
  const Eigen::VectorXd& velocity_limits() const;        ///< (dof,) [rad/s] or [m/s]
  /// (dof,) <limit effort> [N m] or [N]; +inf where missing or 0.
  const Eigen::VectorXd& effort_limits() const;
  /// Every joint from base to tip with its child link's <inertial> (chain_model.hpp); the tip's
  /// includes the links below it (fixed joints, movable ones locked at 0 clamped into their
  /// limits).
  const std::vector<ChainSegment>& segments() const;

  /// Base -> tip transform at `q` (dof entries, [rad] or [m]; not validated here).
  Eigen::Matrix4d fk(const Eigen::VectorXd& q) const;

  /// Geometric Jacobian (6, dof) of the tip origin in the base frame, linear rows first.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;

  /// A joint vector within the position limits whose tip pose is `pose` to numeric_ik_tolerance,
  /// found from `seed` by KDL's Levenberg-Marquardt solver (revolute angles then shifted by 2*pi
  /// towards the seed where the limits allow) and, if that lands outside the limits, by KDL's
  /// joint-limited Newton-Raphson solver. nullopt when neither converges.
  std::optional<Eigen::VectorXd> ik(const Eigen::Matrix4d& pose,
                                    const Eigen::VectorXd& seed) const;

 private:
  struct Impl;
  explicit UrdfChain(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace timejerk
