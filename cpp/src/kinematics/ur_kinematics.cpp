// Closed-form UR kinematics. Notation: in the base frame, x1 = (c1, s1, 0), w = (s1, -c1, 0) and
// ez = (0, 0, 1). Joint 1 turns about ez; joints 2, 3, 4 about w (the parallel axes); the planar
// arm lies in the plane spanned by x1 and ez, offset by d4 along w. With q234 = q2 + q3 + q4:
//   x4 = c234 x1 + s234 ez,  y4 = w,  z4 = s234 x1 - c234 ez,
//   x5 = c5 x4 + s5 w,  y5 = -z4,  z5 = -s5 x4 + c5 w   (joint 6 axis),
//   x6 = c6 x5 + s6 y5,  y6 = -s6 x5 + c6 y5,  z6 = z5,
//   p = d1 ez + X x1 + Y ez + d4 w + d5 z4 + d6 z5,  X = a2 c2 + a3 c23,  Y = a2 s2 + a3 s23.
// The IK inverts these equations one joint group at a time (see ur_ik below).
#include "timejerk/kinematics/ur_kinematics.hpp"

#include "timejerk/kinematics/kinematics_util.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace timejerk {

UrParameters UrParameters::ur3() { return {0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819}; }
UrParameters UrParameters::ur5() {
  return {0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823};
}
UrParameters UrParameters::ur10() {
  return {0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922};
}
UrParameters UrParameters::ur3e() {
  return {0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921};
}
UrParameters UrParameters::ur5e() { return {0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996}; }
UrParameters UrParameters::ur10e() {
  return {0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655};
}
UrParameters UrParameters::ur16e() {
  return {0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655};
}

namespace {

using Eigen::Vector3d;

// Axes and origins of the DH frames in the base frame at one configuration.
struct Frames {
  Vector3d x1, w, z4, z5, x6, y6;  // unit axes
  Vector3d o1, o2, o3, o4, o5, p;  // origins of frames 1..5 and the flange
};

Frames frames(const UrParameters& P, const Vector6d& q) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double q23 = q[1] + q[2], q234 = q23 + q[3];
  const double c23 = std::cos(q23), s23 = std::sin(q23);
  const double c234 = std::cos(q234), s234 = std::sin(q234);
  const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
  const double c6 = std::cos(q[5]), s6 = std::sin(q[5]);
  const Vector3d ez = Vector3d::UnitZ();
  Frames f;
  f.x1 = Vector3d(c1, s1, 0.0);
  f.w = Vector3d(s1, -c1, 0.0);
  const Vector3d x4 = c234 * f.x1 + s234 * ez;
  f.z4 = s234 * f.x1 - c234 * ez;
  const Vector3d x5 = c5 * x4 + s5 * f.w;
  f.z5 = -s5 * x4 + c5 * f.w;
  f.x6 = c6 * x5 - s6 * f.z4;  // y5 = -z4
  f.y6 = -s6 * x5 - c6 * f.z4;
  f.o1 = P.d1 * ez;
  f.o2 = f.o1 + P.a2 * (c2 * f.x1 + s2 * ez);
  f.o3 = f.o1 + (P.a2 * c2 + P.a3 * c23) * f.x1 + (P.a2 * s2 + P.a3 * s23) * ez;
  f.o4 = f.o3 + P.d4 * f.w;
  f.o5 = f.o4 + P.d5 * f.z4;
  f.p = f.o5 + P.d6 * f.z5;
  return f;
}

// The roots of cos(x) = c within ur_ik_acos_tolerance: 0 (out of reach), 1 (a double root,
// snapped to exactly 0 or pi) or 2 (+acos, -acos).
int acos_roots(double c, double roots[2]) {
  constexpr double tol = ur_ik_acos_tolerance;
  if (!(std::abs(c) <= 1.0 + tol)) return 0;  // also rejects NaN
  if (std::abs(c) >= 1.0 - tol) {
    roots[0] = c > 0.0 ? 0.0 : M_PI;
    return 1;
  }
  roots[0] = std::acos(c);
  roots[1] = -roots[0];
  return 2;
}

// At a wrist singularity q234 is free (q6 follows it), but the wrist-1 origin then moves on the
// circle C + d5 (-sin q234, cos q234) in the arm plane, which the planar arm must reach:
// (a2 - a3)^2 <= |.|^2 <= (a2 + a3)^2. Returns the reachable q234 nearest to `target`, or NaN if
// the circle misses the reach annulus by more than the acos tolerance (a circle just touching
// it, as at the upright pose, counts as touching exactly).
double nearest_reachable_q234(const UrParameters& P, double cx, double cy, double target) {
  const double c = std::hypot(cx, cy);
  const double d2_min = (P.a2 - P.a3) * (P.a2 - P.a3), d2_max = (P.a2 + P.a3) * (P.a2 + P.a3);
  const double base = c * c + P.d5 * P.d5;
  // |.|^2 = base + 2 d5 c cos(q234 - centre), centre = the q234 pointing the offset along C.
  const double scale = 2.0 * P.d5 * c;
  const double lo = (d2_min - base) / scale, hi = (d2_max - base) / scale;
  const double slack = ur_ik_acos_tolerance * 2.0 * std::abs(P.a2 * P.a3) / scale;
  if (!(lo <= 1.0 + slack && hi >= -1.0 - slack)) return NAN;
  const double centre = std::atan2(cy, cx) - M_PI_2;
  const double near = std::acos(std::clamp(hi, -1.0, 1.0));
  const double far = std::acos(std::clamp(lo, -1.0, 1.0));
  const double offset = wrap_angle(target - centre);
  const double clamped = std::clamp(std::abs(offset), near, far);
  return centre + (offset < 0.0 ? -clamped : clamped);
}

}  // namespace

Eigen::Matrix4d ur_fk(const UrParameters& P, const Vector6d& q) {
  const Frames f = frames(P, q);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = f.x6;
  T.block<3, 1>(0, 1) = f.y6;
  T.block<3, 1>(0, 2) = f.z5;
  T.block<3, 1>(0, 3) = f.p;
  return T;
}

Matrix6d ur_jacobian(const UrParameters& P, const Vector6d& q) {
  const Frames f = frames(P, q);
  // Column i: [axis x (p - point on axis); axis] for the revolute joint i.
  const Vector3d axes[6] = {Vector3d::UnitZ(), f.w, f.w, f.w, f.z4, f.z5};
  const Vector3d points[6] = {Vector3d::Zero(), f.o1, f.o2, f.o3, f.o4, f.o5};
  Matrix6d J;
  for (int i = 0; i < 6; ++i) {
    J.block<3, 1>(0, i) = axes[i].cross(f.p - points[i]);
    J.block<3, 1>(3, i) = axes[i];
  }
  return J;
}

UrIkSolutions ur_ik(const UrParameters& P, const Eigen::Matrix4d& pose, double q6_hint) {
  UrIkSolutions out;
  const Vector3d n = pose.block<3, 1>(0, 0), o = pose.block<3, 1>(0, 1);
  const Vector3d a = pose.block<3, 1>(0, 2), p = pose.block<3, 1>(0, 3);

  // q1: the wrist-2 origin p5 = p - d6 a lies at distance d4 from the plane of the planar arm,
  // i.e. p5 . w = d4, i.e. r sin(q1 - phi) = d4.
  const Vector3d p5 = p - P.d6 * a;
  const double r = std::hypot(p5.x(), p5.y());
  double shoulder[2];
  const int n_shoulder = acos_roots(P.d4 / r, shoulder);
  const double phi = std::atan2(p5.y(), p5.x());

  for (int i1 = 0; i1 < n_shoulder; ++i1) {
    const double q1 = phi + M_PI_2 + shoulder[i1];
    const double c1 = std::cos(q1), s1 = std::sin(q1);
    const Vector3d x1(c1, s1, 0.0), w(s1, -c1, 0.0);

    // q5, q6: a . w = c5, n . w = c6 s5, o . w = -s6 s5. |s5| from the latter two keeps q5
    // accurate near 0 and pi, where acos(c5) would lose half the digits.
    const double c5 = a.dot(w), nw = n.dot(w), ow = o.dot(w);
    const double h = std::hypot(nw, ow);
    const bool wrist_singular = h < ur_ik_wrist_tolerance;
    const int n_wrist = wrist_singular ? 1 : 2;
    const double c5_sign = c5 > 0.0 ? 1.0 : -1.0;

    // The planar arm (q2, q3) must reach the wrist-1 origin (X, Y) in the (x1, ez) plane:
    // X = cx - d5 s234, Y = cy + d5 c234.
    const double cx = p5.dot(x1), cy = p5.z() - P.d1;
    const auto elbow_cosine = [&](double q234) {
      const double X = cx - P.d5 * std::sin(q234), Y = cy + P.d5 * std::cos(q234);
      return (X * X + Y * Y - P.a2 * P.a2 - P.a3 * P.a3) / (2.0 * P.a2 * P.a3);
    };

    for (int i5 = 0; i5 < n_wrist; ++i5) {
      double q5, q6, q234;
      if (wrist_singular) {
        // Only q234 + c5 q6 is fixed (c5 = +-1): K is q234 at q6 = 0 (formula below). Take q6
        // from the hint unless that puts the wrist-1 origin out of reach.
        q5 = c5 > 0.0 ? 0.0 : M_PI;
        const double K = std::atan2(-o.dot(x1), o.z());
        q234 = nearest_reachable_q234(P, cx, cy, K - c5_sign * q6_hint);
        if (std::isnan(q234)) continue;
        q6 = c5_sign * (K - q234);
      } else {
        const double sign = i5 == 0 ? 1.0 : -1.0;
        q5 = std::atan2(sign * h, c5);
        q6 = std::atan2(-sign * ow, sign * nw);
        // q234 from s6 n + c6 o = y5 = -z4 = -s234 x1 + c234 ez: no division by s5.
        const double c6 = std::cos(q6), s6 = std::sin(q6);
        q234 = std::atan2(-(s6 * n.dot(x1) + c6 * o.dot(x1)), s6 * n.z() + c6 * o.z());
      }
      if (!wrist_singular && !(std::abs(elbow_cosine(q234)) <= 1.0 + ur_ik_acos_tolerance)) {
        // Near a wrist singularity, rounding moves q6 and q234 along the self-motion (by
        // ~1e-16 / h) and can push a straight elbow out of reach. Moving back along it by delta
        // changes the pose by only ~h |delta|: allowed up to the singular branch's error bound.
        const double nudged = nearest_reachable_q234(P, cx, cy, q234);
        const double delta = wrap_angle(nudged - q234);
        if (!(h * std::abs(delta) <= M_PI * ur_ik_wrist_tolerance)) continue;
        q234 = nudged;
        q6 -= c5_sign * delta;
      }
      // q2, q3: the two-link arm's elbow angle and the direction of (X, Y).
      const double X = cx - P.d5 * std::sin(q234), Y = cy + P.d5 * std::cos(q234);
      double elbow[2];
      const int n_elbow = acos_roots(elbow_cosine(q234), elbow);
      for (int i3 = 0; i3 < n_elbow; ++i3) {
        const double q3 = elbow[i3];
        const double q2 = std::atan2(Y, X) -
                          std::atan2(P.a3 * std::sin(q3), P.a2 + P.a3 * std::cos(q3));
        Vector6d& q = out.q[static_cast<std::size_t>(out.count++)];
        q << wrap_angle(q1), wrap_angle(q2), wrap_angle(q3), wrap_angle(q234 - q2 - q3),
            wrap_angle(q5), wrap_angle(q6);
      }
    }
  }
  return out;
}

}  // namespace timejerk
