#include "timejerk/kinematics/robot.hpp"

#include "ur_inertia.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <sstream>

namespace timejerk {
namespace {

constexpr double deg = M_PI / 180.0;

// Velocity limits from the UR user manuals (via ur_description's joint_limits.yaml).
Vector6d speeds(double base_shoulder, double elbow, double wrists) {
  Vector6d v;
  v << base_shoulder, base_shoulder, elbow, wrists, wrists, wrists;
  return v * deg;
}

// Numbers in messages with 6 significant digits, e.g. "(3, 0, 0.5) m".
template <typename... Parts>
std::string short_text(const Parts&... parts) {
  std::ostringstream out;
  out.precision(6);
  (out << ... << parts);
  return out.str();
}

}  // namespace

Robot Robot::builtin(const std::string& name, const UrParameters& parameters,
                     const Vector6d& velocity_limits, bool continuous_wrist_3) {
  Robot r;
  r.name_ = name;
  r.joint_names_ = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  r.joint_types_.assign(6, JointType::revolute);
  r.position_limits_.resize(6, 2);
  for (int i = 0; i < 6; ++i) r.position_limits_.row(i) << -2.0 * M_PI, 2.0 * M_PI;
  r.position_limits_.row(2) << -M_PI, M_PI;
  if (continuous_wrist_3) {
    r.joint_types_[5] = JointType::continuous;
    const double inf = std::numeric_limits<double>::infinity();
    r.position_limits_.row(5) << -inf, inf;
  }
  r.velocity_limits_ = velocity_limits;
  r.effort_limits_ = ur_effort_limits(name);
  r.segments_ = ur_segments(name, parameters);
  for (std::size_t i = 0; i < 6; ++i) r.segments_[i].type = r.joint_types_[i];
  r.ur_ = parameters;
  return r;
}

Robot Robot::ur3() { return builtin("ur3", UrParameters::ur3(), speeds(180, 180, 360), true); }
Robot Robot::ur5() { return builtin("ur5", UrParameters::ur5(), speeds(180, 180, 180)); }
Robot Robot::ur10() { return builtin("ur10", UrParameters::ur10(), speeds(120, 180, 180)); }
Robot Robot::ur3e() { return builtin("ur3e", UrParameters::ur3e(), speeds(180, 180, 360)); }
Robot Robot::ur5e() { return builtin("ur5e", UrParameters::ur5e(), speeds(180, 180, 180)); }
Robot Robot::ur10e() { return builtin("ur10e", UrParameters::ur10e(), speeds(120, 180, 180)); }
Robot Robot::ur16e() { return builtin("ur16e", UrParameters::ur16e(), speeds(120, 180, 180)); }

const std::vector<std::string>& Robot::builtin_names() {
  static const std::vector<std::string> names = {"ur3",  "ur5",   "ur10", "ur3e",
                                                 "ur5e", "ur10e", "ur16e"};
  return names;
}

Robot Robot::named(const std::string& name) {
  using Make = Robot (*)();
  static const Make make[] = {&Robot::ur3,  &Robot::ur5,   &Robot::ur10, &Robot::ur3e,
                              &Robot::ur5e, &Robot::ur10e, &Robot::ur16e};
  const auto& names = builtin_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return make[i]();
  std::string choices;
  for (const auto& n : names) choices += (choices.empty() ? "" : ", ") + n;
  argument_error("name", "", "must be one of ", choices, ", got '", name, "'");
}

Robot Robot::from_urdf(const std::string& source, const std::string& base,
                       const std::string& tip) {
  UrdfChain chain = UrdfChain::parse(source, base, tip);
  Robot r;
  r.name_ = chain.robot_name();
  r.joint_names_ = chain.joint_names();
  r.joint_types_ = chain.joint_types();
  r.position_limits_ = chain.position_limits();
  r.velocity_limits_ = chain.velocity_limits();
  r.effort_limits_ = chain.effort_limits();
  r.segments_ = chain.segments();
  r.chain_ = std::move(chain);
  return r;
}

void Robot::check_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* name) const {
  require_size(q, dof(), name);
  require_finite(q, name);
}

void Robot::unreachable(const Eigen::Matrix4d& pose, const std::string& why) const {
  throw UnreachableError(short_text(name_, " cannot reach the pose at position (", pose(0, 3),
                                    ", ", pose(1, 3), ", ", pose(2, 3), ") m: ", why));
}

Eigen::Matrix4d Robot::fk(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_q(q, "q");
  if (ur_) return ur_fk(*ur_, q);
  return chain_->fk(q);
}

Eigen::MatrixXd Robot::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_q(q, "q");
  if (ur_) return ur_jacobian(*ur_, q);
  return chain_->jacobian(q);
}

double Robot::manipulability(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const Eigen::MatrixXd J = jacobian(q);
  if (J.cols() == 6) return std::abs(Matrix6d(J).determinant());
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().prod();
}

Eigen::MatrixXd Robot::ik(const Eigen::Matrix4d& pose) const {
  require_pose(pose, "pose");
  if (!ur_)
    argument_error("seed", "", "is required: robot '", name_,
                   "' has no analytic IK, so ik() needs a seed for its numeric solver");
  const UrIkSolutions s = ur_ik(*ur_, pose);
  if (s.count == 0) unreachable(pose, "no analytic IK solution (out of reach)");
  Eigen::MatrixXd out(s.count, 6);
  for (int i = 0; i < s.count; ++i) out.row(i) = s[i].transpose();
  return out;
}

Eigen::VectorXd Robot::ik(const Eigen::Matrix4d& pose,
                          const Eigen::Ref<const Eigen::VectorXd>& seed) const {
  require_pose(pose, "pose");
  check_q(seed, "seed");
  // A revolute seed beyond kMaxSeedAngle is first reduced modulo 2 pi, exactly (sin and cos
  // reduce their argument exactly): near 1e15 rad, angle + 2 pi k is not representable to
  // 1e-9 rad, and the solution there missed the pose by up to 1.7 rad (and 174 deg in a plan).
  constexpr double kMaxSeedAngle = 1e6;  // [rad]; ulp 1.2e-10 there
  Eigen::VectorXd reference = seed;
  for (Eigen::Index i = 0; i < reference.size(); ++i) {
    if (joint_types_[static_cast<std::size_t>(i)] != JointType::prismatic &&
        std::abs(reference[i]) > kMaxSeedAngle)
      reference[i] = std::atan2(std::sin(reference[i]), std::cos(reference[i]));
  }
  if (!ur_) {
    std::optional<Eigen::VectorXd> q = chain_->ik(pose, reference);
    if (!q)
      unreachable(pose, short_text("numeric IK from the seed did not converge to ",
                                   numeric_ik_tolerance, " m and rad within the joint limits"));
    return *q;
  }
  const UrIkSolutions s = ur_ik(*ur_, pose, reference[5]);
  if (s.count == 0) unreachable(pose, "no analytic IK solution (out of reach)");
  std::optional<Eigen::VectorXd> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.count; ++i) {
    std::optional<Eigen::VectorXd> q =
        nearest_within_limits(s[i], reference, joint_types_, position_limits_);
    if (!q) continue;
    const double d = (*q - reference).squaredNorm();
    if (!best || d < best_distance) {  // !best: a far (finite) seed overflows d to inf
      best_distance = d;
      best = std::move(q);
    }
  }
  if (!best) unreachable(pose, "no IK solution within the joint position limits");
  return *best;
}

}  // namespace timejerk
