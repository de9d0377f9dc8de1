// timejerk::Robot: one serial arm's kinematics and joint limits, either a built-in Universal
// Robots arm (closed-form FK, Jacobian and all analytic IK solutions) or a chain read from a URDF
// (Orocos KDL; numeric IK from a seed).
//
// Frames: fk() maps joint values to the flange pose in the robot's base frame. For the built-in
// arms these are UR's DH frames 0 and 6 (the controller's Base and tool flange; ROS
// ur_description's `base` and `tool0`); third_party/ur10/ur10.urdf reproduces them as
// `base_link` and `tool0`.
//
// Thread-safety: Robot is a copyable value; a copy is deep and independent. All const methods
// of a built-in arm are pure and may run concurrently on one object. A URDF robot's KDL chain
// caches state in mutable members, so its const methods lock an internal mutex: sharing one
// object across threads is safe but serialises the calls; copy it per thread for parallelism.
#pragma once

#include "timejerk/kinematics/chain_model.hpp"
#include "timejerk/kinematics/kinematics_util.hpp"
#include "timejerk/kinematics/ur_kinematics.hpp"
#include "timejerk/kinematics/urdf_chain.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace timejerk {

class Robot {
 public:
  /// Built-in UR arms from UR's published DH table, named "ur10" etc., joints named as in ROS
  /// (shoulder_pan_joint ... wrist_3_joint). Position limits +-2*pi, elbow +-pi (as in
  /// ur_description; the elbow cannot physically pass the upper arm); the UR3's wrist 3 is
  /// unlimited (continuous). Velocity limits from the user manuals: 120 deg/s for base and
  /// shoulder of the UR10/UR10e/UR16e, 360 deg/s for the UR3/UR3e wrists, else 180 deg/s.
  static Robot ur3();
  static Robot ur5();
  static Robot ur10();
  static Robot ur3e();
  static Robot ur5e();
  static Robot ur10e();
  static Robot ur16e();
  /// The names of the built-in arms, in the order above ("ur3" ... "ur16e").
  static const std::vector<std::string>& builtin_names();
  /// The built-in arm of that name; ArgumentError naming `name` and the choices otherwise.
  static Robot named(const std::string& name);

  /// The chain from link `base` to link `tip` of a URDF (`source`: a file path, or XML text if
  /// it starts with '<'); named after the URDF's <robot name>. See UrdfChain::parse for the
  /// joint types, the limits and the errors (std::invalid_argument).
  static Robot from_urdf(const std::string& source, const std::string& base,
                         const std::string& tip);

  int dof() const { return static_cast<int>(joint_names_.size()); }
  const std::string& name() const { return name_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::vector<JointType>& joint_types() const { return joint_types_; }
  /// (dof, 2): lower and upper position limit per joint [rad] or [m]; +-inf when unlimited.
  Eigen::MatrixX2d position_limits() const { return position_limits_; }
  /// (dof,): maximum joint speed [rad/s] or [m/s]; +inf when unlimited.
  Eigen::VectorXd velocity_limits() const { return velocity_limits_; }
  /// (dof,): the joint torque [N m] (prismatic: force [N]) limit the maker publishes: for the
  /// built-in arms UR's (ur_description's joint_limits.yaml), for a URDF its <limit effort>;
  /// +inf where none is given.
  Eigen::VectorXd effort_limits() const { return effort_limits_; }
  /// The chain with its mass properties, base to flange (chain_model.hpp): the built-in arms'
  /// from UR's published parameters (ur_inertia.cpp), a URDF's from its <inertial> elements
  /// (what hangs below the tip lumped into the tip).
  const std::vector<ChainSegment>& segments() const { return segments_; }
  /// True for the built-in UR arms: ik(pose) returns all solutions in closed form.
  bool has_analytic_ik() const { return ur_.has_value(); }
  /// The DH lengths of a built-in arm, nullopt for a URDF robot.
  std::optional<UrParameters> ur_parameters() const { return ur_; }

  /// Base -> flange homogeneous transform at joint values `q` (dof,) [rad] or [m].
  /// Throws std::invalid_argument if q has the wrong size or a non-finite entry.
  Eigen::Matrix4d fk(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Geometric Jacobian (6, dof) at `q`: rows 0-2 the flange-origin linear velocity [m/s],
  /// rows 3-5 the angular velocity [rad/s], both in the base frame, per unit joint speed.
  Eigen::MatrixXd jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Yoshikawa's manipulability sqrt(det(J J^T)) at `q` (the product of J's singular values;
  /// for dof < 6, sqrt(det(J^T J)) instead, which is not identically 0). [m^3] for a 6R arm.
  /// 0 exactly at a singular configuration up to rounding (~1e-16).
  double manipulability(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// All analytic IK solutions (k, 6), 1 <= k <= 8, of the flange pose `pose` (base frame),
  /// each angle in (-pi, pi], ordered by shoulder, wrist, elbow branch as documented at ur_ik.
  /// At a wrist singularity (q5 = 0 or pi) q6 is set to 0 (or the nearest value that keeps the
  /// elbow in reach) and q2, q3, q4 follow; double roots at shoulder/elbow singularities appear
  /// once. The joint limits of the built-in arms contain
  /// [-pi, pi], so every solution is within them.
  /// Throws UnreachableError (with the position) if no solution exists, std::invalid_argument
  /// for a malformed pose or a URDF robot (which needs a seed: use the other overload).
  Eigen::MatrixXd ik(const Eigen::Matrix4d& pose) const;

  /// The IK solution closest to `seed` (dof,) within the position limits. Built-in arms: among
  /// the analytic solutions (q6 from seed[5] at a wrist singularity, see ur_ik), each revolute
  /// angle shifted by a multiple of 2*pi towards the seed where the limits allow, the one with
  /// the smallest Euclidean joint distance to the seed (first in ik(pose) order on ties). URDF
  /// robots: KDL's numeric solver from the seed (UrdfChain::ik), accurate to 1e-9 m and rad.
  /// A revolute seed beyond 1e6 rad is first reduced exactly modulo 2*pi (a solution near it
  /// could not be represented to 1e-9 rad).
  /// Throws UnreachableError (with the position) when no solution exists within the limits.
  Eigen::VectorXd ik(const Eigen::Matrix4d& pose,
                     const Eigen::Ref<const Eigen::VectorXd>& seed) const;

 private:
  Robot() = default;
  static Robot builtin(const std::string& name, const UrParameters& parameters,
                       const Eigen::Matrix<double, 6, 1>& velocity_limits,
                       bool continuous_wrist_3 = false);
  void check_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* name) const;
  [[noreturn]] void unreachable(const Eigen::Matrix4d& pose, const std::string& why) const;

  std::string name_;
  std::vector<std::string> joint_names_;
  std::vector<JointType> joint_types_;
  Eigen::MatrixX2d position_limits_;
  Eigen::VectorXd velocity_limits_;
  Eigen::VectorXd effort_limits_;
  std::vector<ChainSegment> segments_;
  std::optional<UrParameters> ur_;     // set for the built-in arms
  std::optional<UrdfChain> chain_;     // set for URDF robots
};

}  // namespace timejerk
