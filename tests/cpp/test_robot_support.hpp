// Shared by the kinematics tests: seeded random numbers (our own double conversion, so results
// do not depend on the standard library) and the UR10 URDF path; message_of comes from
// test_support.hpp.
#pragma once

#include "test_support.hpp"

#include "timejerk/kinematics/robot.hpp"

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <random>
#include <string>

namespace timejerk::testing {

/// A chain of fixed, revolute and prismatic joints with tilted axes and rotated origins, every
/// link massive (base "base", tip "e"): the kinematics and dynamics tests' non-UR robot.
inline const char* const mixed_urdf = R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.01 0.02 0.1" rpy="0.1 0.2 0.3"/><mass value="3"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.01"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.2 0 0.01"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="c"><inertial><origin xyz="0 0.1 0"/><mass value="1.5"/>
    <inertia ixx="0.005" ixy="0" ixz="0.001" iyy="0.004" iyz="0" izz="0.006"/></inertial></link>
  <link name="d"><inertial><origin xyz="0.03 0 0.05"/><mass value="0.8"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>
  <link name="e"><inertial><origin xyz="0 0 0.02"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.2" rpy="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 0 0.3" rpy="0.3 -0.2 0.1"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-1" upper="1" effort="200" velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="b"/><child link="c"/>
    <origin xyz="0.3 0.05 0" rpy="0 0.5 0"/></joint>
  <joint name="j3" type="revolute"><parent link="c"/><child link="d"/>
    <origin xyz="0 0.2 0.1" rpy="-0.4 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/></joint>
  <joint name="j4" type="revolute"><parent link="d"/><child link="e"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 0"/><axis xyz="0.48 0.6 0.64"/>
    <limit lower="-3" upper="3" effort="20" velocity="3"/></joint>
</robot>)";

/// Uniform in [lo, hi) from a 64-bit draw.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// (n,) uniform in [-half, half] per entry.
inline Eigen::VectorXd uniform(std::mt19937& rng, int n, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

/// n joint values uniform in [lo, hi).
inline Eigen::VectorXd random_q(std::mt19937_64& rng, int n, double lo = -M_PI,
                                double hi = M_PI) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = uniform(rng, lo, hi);
  return q;
}

inline std::string ur10_urdf_path() {
  return std::string(TIMEJERK_SOURCE_DIR) + "/third_party/ur10/ur10.urdf";
}

/// Largest |a_i - b_i| after wrapping each difference to (-pi, pi] (angles equal mod 2 pi).
inline double wrapped_distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double d = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2.0 * M_PI)));
  return d;
}

/// Smallest wrapped_distance from `q` to a row of `solutions`.
inline double distance_to_rows(const Eigen::MatrixXd& solutions, const Eigen::VectorXd& q) {
  double best = INFINITY;
  for (Eigen::Index i = 0; i < solutions.rows(); ++i)
    best = std::min(best, wrapped_distance(solutions.row(i).transpose(), q));
  return best;
}

/// Central finite-difference geometric Jacobian of robot.fk at q (step h).
inline Eigen::MatrixXd numeric_jacobian(const Robot& robot, const Eigen::VectorXd& q,
                                        double h = 1e-6) {
  const int n = robot.dof();
  Eigen::MatrixXd J(6, n);
  const Eigen::Matrix3d R = robot.fk(q).topLeftCorner<3, 3>();
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Matrix4d Tp = robot.fk(qp), Tm = robot.fk(qm);
    J.block<3, 1>(0, i) = (Tp.topRightCorner<3, 1>() - Tm.topRightCorner<3, 1>()) / (2 * h);
    // dR/dq R^T is the skew matrix of the angular velocity per unit joint speed.
    const Eigen::Matrix3d W =
        (Tp.topLeftCorner<3, 3>() - Tm.topLeftCorner<3, 3>()) / (2 * h) * R.transpose();
    J.block<3, 1>(3, i) << 0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
        0.5 * (W(1, 0) - W(0, 1));
  }
  return J;
}

}  // namespace timejerk::testing
