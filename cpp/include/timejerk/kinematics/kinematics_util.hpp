// Small kinematics helpers shared by the robot models and their users: angle wrapping, the
// nearest 2*pi-equivalent of a joint angle, pose checks and pose distances.
//
// All functions are pure and safe to call concurrently.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace timejerk {

/// Kind of a movable joint. Continuous joints are revolute joints without position limits.
enum class JointType {
  revolute,    ///< rotates about its axis [rad], within position limits
  continuous,  ///< rotates about its axis [rad], unlimited
  prismatic,   ///< slides along its axis [m]
};

/// `angle` [rad] wrapped to (-pi, pi]. Non-finite input is returned unchanged.
double wrap_angle(double angle);

/// Slack [rad or m] by which a value may exceed a position limit and still count as inside it:
/// a few ulps of 2*pi, so that rounding in `angle + 2*pi*k` never rejects a value on a limit.
inline constexpr double limit_slack = 1e-12;

/// The value `angle + 2*pi*k` (integer k) closest to `reference` [rad].
double nearest_equivalent(double angle, double reference);

/// The value `angle + 2*pi*k` closest to `reference` among those within [lower, upper]
/// (+- limit_slack; infinite bounds allowed), or nullopt if no equivalent lies in the range.
/// Ties between two equally close equivalents go to the smaller one. The result is clamped
/// into [lower, upper], so it moves by at most limit_slack and always passes a strict check.
std::optional<double> nearest_equivalent(double angle, double reference, double lower,
                                         double upper);

/// `q` with each revolute/continuous angle replaced by its nearest_equivalent to `reference`
/// within `limits` (n x 2), prismatic values kept (clamped into the limits like the angles);
/// nullopt if some joint cannot be placed within its limits (+- limit_slack). All sizes must
/// agree (not checked).
std::optional<Eigen::VectorXd> nearest_within_limits(const Eigen::VectorXd& q,
                                                     const Eigen::VectorXd& reference,
                                                     const std::vector<JointType>& types,
                                                     const Eigen::MatrixX2d& limits);

/// Checks that `pose` is a homogeneous transform: finite, last row (0, 0, 0, 1), rotation block
/// orthonormal with det +1 to 1e-6. Throws std::invalid_argument naming `name` otherwise.
void require_pose(const Eigen::Matrix4d& pose, const std::string& name);

/// The rotation vector (axis times angle in [0, pi]) [rad] of the rotation matrix `R`, accurate
/// for small angles and near pi alike (R is assumed orthonormal).
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);

/// Distance between two poses: translation [m] and rotation angle [rad] of a^-1 b.
struct PoseError {
  double position = 0.0;  ///< |p_b - p_a| [m]
  double rotation = 0.0;  ///< angle of R_a^T R_b in [0, pi] [rad]
};

/// The distance between homogeneous transforms `a` and `b`.
PoseError pose_error(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b);

}  // namespace timejerk
