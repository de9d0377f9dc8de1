#include "timejerk/kinematics/kinematics_util.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace timejerk {
namespace {

constexpr double two_pi = 2.0 * M_PI;

}  // namespace

double wrap_angle(double angle) {
  if (!std::isfinite(angle)) return angle;
  if (angle > -M_PI && angle <= M_PI) return angle;  // the common case, exact
  double wrapped = std::remainder(angle, two_pi);     // exact, in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += two_pi;
  return wrapped;
}

double nearest_equivalent(double angle, double reference) {
  // ceil(x - 1/2) rounds halves down, so ties go to the smaller equivalent.
  return angle + two_pi * std::ceil((reference - angle) / two_pi - 0.5);
}

std::optional<double> nearest_equivalent(double angle, double reference, double lower,
                                         double upper) {
  // k in [k_min, k_max] keeps angle + 2 pi k within the limits; the distance to the reference
  // is convex in k, so clamping its unconstrained minimiser gives the constrained one.
  const double k_min = std::ceil((lower - limit_slack - angle) / two_pi);
  const double k_max = std::floor((upper + limit_slack - angle) / two_pi);
  if (!(k_min <= k_max)) return std::nullopt;
  const double k_best = std::ceil((reference - angle) / two_pi - 0.5);
  // Onto the limits: a value within the slack outside them (rounding of angle + 2 pi k, e.g.
  // 2 pi + 4e-16 for a joint at its 2 pi limit) would fail a strict limit check downstream.
  return std::clamp(angle + two_pi * std::clamp(k_best, k_min, k_max), lower, upper);
}

std::optional<Eigen::VectorXd> nearest_within_limits(const Eigen::VectorXd& q,
                                                     const Eigen::VectorXd& reference,
                                                     const std::vector<JointType>& types,
                                                     const Eigen::MatrixX2d& limits) {
  Eigen::VectorXd out = q;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double lo = limits(i, 0), hi = limits(i, 1);
    if (types[static_cast<std::size_t>(i)] == JointType::prismatic) {
      if (!(q[i] >= lo - limit_slack && q[i] <= hi + limit_slack)) return std::nullopt;
      out[i] = std::clamp(q[i], lo, hi);
      continue;
    }
    const std::optional<double> shifted = nearest_equivalent(q[i], reference[i], lo, hi);
    if (!shifted) return std::nullopt;
    out[i] = *shifted;
  }
  return out;
}

void require_pose(const Eigen::Matrix4d& pose, const std::string& name) {
  require_finite(pose, name);
  if ((pose.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12)
    argument_error(name, "", "must be a homogeneous transform: its last row must be (0, 0, 0, 1)",
                     ", got (", pose(3, 0), ", ", pose(3, 1), ", ", pose(3, 2), ", ", pose(3, 3),
                     ")");
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-6 || R.determinant() < 0.0)
    argument_error(name, "", "must have a rotation block (orthonormal, det +1); R^T R deviates",
                     " from I by ", err, " and det R = ", R.determinant());
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  // v = sin(angle) axis from the antisymmetric part; atan2 of (sin, cos) stays accurate near 0
  // and pi, unlike acos of the trace.
  const Eigen::Vector3d v = 0.5 * Eigen::Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0),
                                                  R(1, 0) - R(0, 1));
  const double s = v.norm(), c = 0.5 * (R.trace() - 1.0);
  const double angle = std::atan2(s, c);
  if (c > 0.0 || s > 1e-6) return s > 0.0 ? Eigen::Vector3d(angle / s * v) : v;
  // Near pi, v vanishes: the axis is the dominant column of (R + I) / 2 = axis axis^T + O(pi-a).
  const Eigen::Matrix3d B = 0.5 * (R + Eigen::Matrix3d::Identity());
  Eigen::Index k;
  B.diagonal().maxCoeff(&k);
  Eigen::Vector3d axis = B.col(k) / std::sqrt(B(k, k));
  if (axis.dot(v) < 0.0) axis = -axis;
  return angle * axis;
}

PoseError pose_error(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d R = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  PoseError e;
  e.position = (b.topRightCorner<3, 1>() - a.topRightCorner<3, 1>()).norm();
  e.rotation = std::atan2(0.5 * v.norm(), 0.5 * (R.trace() - 1.0));  // as in rotation_vector
  return e;
}

}  // namespace timejerk
