// Closed-form kinematics of the Universal Robots arms (UR3/5/10, e-Series): forward kinematics,
// geometric Jacobian and all analytic IK solutions, from the standard DH parameters.
//
// DH convention (standard/distal, as in UR's published table): T_i = Rz(q_i) Tz(d_i) Tx(a_i)
// Rx(alpha_i) with a = (0, a2, a3, 0, 0, 0), d = (d1, 0, 0, d4, d5, d6) and
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0). The base frame is DH frame 0 (the UR controller's "Base"
// frame), the flange frame is DH frame 6 (the controller's tool flange with zero TCP).
// Sources of the numbers: third_party/README.md.
//
// The IK is the closed form of Hawkins, "Analytic inverse kinematics for the Universal Robots
// UR-5/UR-10 arms" (2013), derived afresh here with singular poses handled explicitly (see
// ur_ik). Every function is pure: safe to call concurrently.
#pragma once

#include <Eigen/Core>

#include <array>

namespace timejerk {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The six non-zero DH lengths of a UR arm [m] (the alphas are the same for every model).
struct UrParameters {
  double d1 = 0.0;  ///< base to shoulder height [m]
  double a2 = 0.0;  ///< upper arm length [m] (negative in UR's table)
  double a3 = 0.0;  ///< forearm length [m] (negative in UR's table)
  double d4 = 0.0;  ///< shoulder-to-wrist lateral offset [m]
  double d5 = 0.0;  ///< wrist 1 to wrist 2 [m]
  double d6 = 0.0;  ///< wrist 2 to flange [m]

  static UrParameters ur3();    ///< UR3 (CB3)
  static UrParameters ur5();    ///< UR5 (CB3)
  static UrParameters ur10();   ///< UR10 (CB3)
  static UrParameters ur3e();   ///< UR3e
  static UrParameters ur5e();   ///< UR5e
  static UrParameters ur10e();  ///< UR10e
  static UrParameters ur16e();  ///< UR16e
};

/// Tolerance on the arguments of the IK's acos terms (dimensionless, O(1) quantities): an
/// argument within this of +-1 is a double root (shoulder singular, elbow straight or folded),
/// returned once and exactly; beyond +-(1 + tolerance) the branch is out of reach. Snapping moves
/// the flange by at most ~1e-12 m, and rounding (~1e-15) can never drop such a solution.
inline constexpr double ur_ik_acos_tolerance = 1e-12;

/// |sin q5| below which the wrist counts as singular (axes 2, 3, 4 and 6 parallel): q6 is then
/// not determined by the pose and is taken from the caller's hint. Treating |sin q5| <= 1e-12 as
/// zero moves the flange orientation by at most ~3e-12 rad.
inline constexpr double ur_ik_wrist_tolerance = 1e-12;

/// Base -> flange transform at joint angles `q` [rad].
Eigen::Matrix4d ur_fk(const UrParameters& p, const Vector6d& q);

/// Geometric Jacobian (6 x 6) at `q`: rows 0-2 the flange-origin linear velocity [m/s per rad/s],
/// rows 3-5 the angular velocity [rad/s per rad/s], both in the base frame.
Matrix6d ur_jacobian(const UrParameters& p, const Vector6d& q);

/// All analytic IK solutions of one pose, without heap allocation.
struct UrIkSolutions {
  std::array<Vector6d, 8> q;  ///< solutions [rad], the first `count` are valid
  int count = 0;              ///< 0 when the pose is out of reach

  const Vector6d& operator[](int i) const { return q[static_cast<std::size_t>(i)]; }
};

/// All joint vectors whose flange pose is `pose` (base frame, homogeneous), up to 8.
///
/// Each angle is wrapped to (-pi, pi]. Order: by shoulder branch (q1 = phi + pi/2 + acos(d4/r)
/// before the "-acos" branch, phi and r being the polar angle and radius of the wrist-2 origin
/// in the base xy plane), then wrist branch (q5 in [0, pi] before q5 in (-pi, 0)), then elbow
/// branch (q3 in [0, pi] before q3 in (-pi, 0)).
///
/// Singular poses: a double root of the shoulder or elbow equation (see ur_ik_acos_tolerance)
/// yields one solution instead of two equal ones. At a wrist singularity (see
/// ur_ik_wrist_tolerance) q5 = 0 or pi and the pose fixes only q2 + q3 + q4 + cos(q5) q6: q6 =
/// wrap(q6_hint) and q2, q3, q4 follow (this self-motion moves the elbow), one solution per
/// shoulder/elbow branch; if that q6 would put the wrist-1 origin out of the planar arm's reach
/// (e.g. at the upright pose only one q6 works), the reachable q6 nearest to the hint is used.
/// The pose is not validated here (Robot::ik does).
UrIkSolutions ur_ik(const UrParameters& p, const Eigen::Matrix4d& pose, double q6_hint = 0.0);

}  // namespace timejerk
