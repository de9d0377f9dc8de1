#include "timejerk/kinematics/urdf_chain.hpp"

#include "timejerk/common/errors.hpp"
#include "urdf_source.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>

namespace timejerk {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// ---- conversion to KDL ----

KDL::Frame to_kdl(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  const double norm = std::sqrt(x * x + y * y + z * z + w * w);
  return KDL::Frame(KDL::Rotation::Quaternion(x / norm, y / norm, z / norm, w / norm),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

Eigen::Matrix4d to_matrix(const KDL::Frame& f) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = f.M(r, c);
    T(r, 3) = f.p(r);
  }
  return T;
}

KDL::Frame to_frame(const Eigen::Matrix4d& T) {
  return KDL::Frame(KDL::Rotation(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), T(2, 0),
                                  T(2, 1), T(2, 2)),
                    KDL::Vector(T(0, 3), T(1, 3), T(2, 3)));
}

Eigen::Matrix4d to_matrix(const urdf::Pose& pose) { return to_matrix(to_kdl(pose)); }

// A link's <inertial> in its own frame (zero mass when it has none).
Inertial link_inertial(const urdf::Link& link) {
  Inertial out;
  if (!link.inertial) return out;
  const urdf::Inertial& i = *link.inertial;
  Inertial body;
  body.mass = i.mass;
  body.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  return body.transformed(to_matrix(i.origin));  // the inertial frame sits at the centre of mass
}

// The rest position of a joint locked beyond the tip: 0 clamped into its position limits.
double rest_position(const urdf::Joint& j) {
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::PRISMATIC) return 0.0;
  if (!j.limits) return 0.0;
  return std::min(std::max(0.0, j.limits->lower), j.limits->upper);
}

// Everything rigidly attached below `link` (its descendants, every joint locked at its rest
// position: fixed joints as they are, revolute and prismatic ones at rest_position, floating and
// planar ones at their origin), in the frame of `link`, added into `total`.
void lump_subtree(const urdf::ModelInterface& model, const urdf::Link& link,
                  const Eigen::Matrix4d& to_root, Inertial& total, int depth,
                  const std::string& skip = std::string()) {
  if (depth > 10000) argument_error_in("source", "the links below the tip nest too deep");
  for (const urdf::JointSharedPtr& j : link.child_joints) {
    if (!skip.empty() && j->child_link_name == skip) continue;  // the chain goes on there
    Eigen::Matrix4d T = to_root * to_matrix(j->parent_to_joint_origin_transform);
    const double q = rest_position(*j);
    if (q != 0.0) {
      const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();
      if (j->type == urdf::Joint::PRISMATIC)
        motion.topRightCorner<3, 1>() = q * axis.normalized();
      else
        motion.topLeftCorner<3, 3>() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
      T = T * motion;
    }
    const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
    if (!child) continue;
    total = total.combined(link_inertial(*child).transformed(T));
    lump_subtree(model, *child, T, total, depth + 1);
  }
}

KDL::JntArray to_jnt(const Eigen::VectorXd& q) {
  KDL::JntArray j(static_cast<unsigned int>(q.size()));
  j.data = q;
  return j;
}

}  // namespace

// Everything KDL: the chain and solvers that reference it (so a copy rebuilds them).
struct UrdfChain::Impl {
  std::string robot_name;
  std::vector<std::string> joint_names;
  std::vector<JointType> joint_types;
  Eigen::MatrixX2d position_limits;
  Eigen::VectorXd velocity_limits;
  Eigen::VectorXd effort_limits;
  std::vector<ChainSegment> segments;
  KDL::Chain chain;

  mutable std::mutex mutex;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> vel;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr_jl;

  void make_solvers() {
    fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
    jac = std::make_unique<KDL::ChainJntToJacSolver>(chain);
    Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
    lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, weights, 1e-20, 500, 1e-15);
    vel = std::make_unique<KDL::ChainIkSolverVel_pinv>(chain);
    // NR_JL clamps to the limits; unlimited joints get a wide finite box.
    KDL::JntArray lo(chain.getNrOfJoints()), hi(chain.getNrOfJoints());
    for (unsigned int i = 0; i < chain.getNrOfJoints(); ++i) {
      lo(i) = std::isfinite(position_limits(i, 0)) ? position_limits(i, 0) : -1e9;
      hi(i) = std::isfinite(position_limits(i, 1)) ? position_limits(i, 1) : 1e9;
    }
    nr_jl = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain, lo, hi, *fk, *vel, 500, 1e-12);
  }

  std::unique_ptr<Impl> clone() const {
    auto copy = std::make_unique<Impl>();
    copy->robot_name = robot_name;
    copy->joint_names = joint_names;
    copy->joint_types = joint_types;
    copy->position_limits = position_limits;
    copy->velocity_limits = velocity_limits;
    copy->effort_limits = effort_limits;
    copy->segments = segments;
    {
      std::lock_guard<std::mutex> lock(mutex);  // KDL joints' caches are mutable
      copy->chain = chain;
    }
    copy->make_solvers();
    return copy;
  }

  // Gauss-Newton steps with an exact pose error, keeping the best iterate: KDL's diff() rounds
  // rotations below ~1e-6 rad to zero, so its solvers stop short of numeric_ik_tolerance.
  // Returns the best residual max(position [m], rotation [rad]); the caller holds the lock.
  double polish(KDL::JntArray& q, const Eigen::Matrix4d& pose) const {
    const unsigned int n = chain.getNrOfJoints();
    KDL::JntArray trial = q;
    KDL::Jacobian J(n);
    double best = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < 30; ++iteration) {
      KDL::Frame f;
      if (fk->JntToCart(trial, f) < 0) break;
      const Eigen::Matrix4d T = to_matrix(f);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = pose.topRightCorner<3, 1>() - T.topRightCorner<3, 1>();
      e.tail<3>() =
          rotation_vector(pose.topLeftCorner<3, 3>() * T.topLeftCorner<3, 3>().transpose());
      const double residual = std::max(e.head<3>().norm(), e.tail<3>().norm());
      if (!(residual < best)) break;  // no progress (or NaN): keep the best iterate
      best = residual;
      q = trial;
      if (residual < 1e-14) break;
      if (jac->JntToJac(trial, J) < 0) break;
      // As a dynamic matrix: Eigen 3.4's JacobiSVD of a 6 x n (n < 6) fixed-row matrix resizes
      // a fixed 6-vector workspace to n (an assertion failure in `make sanitize`'s debug build).
      const Eigen::MatrixXd Jd = J.data;
      trial.data += Jd.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(e);
    }
    return best;
  }

  // The IK result of one solver run, polished and moved into the limits, if it is one.
  std::optional<Eigen::VectorXd> accept(KDL::JntArray& q, const Eigen::Matrix4d& pose,
                                        const Eigen::VectorXd& seed) const {
    if (!(polish(q, pose) <= numeric_ik_tolerance)) return std::nullopt;
    return nearest_within_limits(q.data, seed, joint_types, position_limits);
  }
};

UrdfChain::UrdfChain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UrdfChain::UrdfChain(const UrdfChain& other) : impl_(other.impl_->clone()) {}
UrdfChain& UrdfChain::operator=(const UrdfChain& other) {
  if (this != &other) impl_ = other.impl_->clone();
  return *this;
}
UrdfChain::UrdfChain(UrdfChain&& other) noexcept = default;
UrdfChain& UrdfChain::operator=(UrdfChain&& other) noexcept = default;
UrdfChain::~UrdfChain() = default;

UrdfChain UrdfChain::parse(const std::string& source, const std::string& base,
                           const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr model = parse_urdf_model(load_urdf_source(source));
  const std::string& robot = model->getName();
  if (!model->getLink(base))
    argument_error_in("base", "no link named '", base, "' in URDF robot '", robot, "'");
  if (!model->getLink(tip))
    argument_error_in("tip", "no link named '", tip, "' in URDF robot '", robot, "'");
  if (base == tip) argument_error("tip", "", "must differ from base, both are '", base, "'");

  // Walk up from the tip; urdfdom guarantees a tree, so this ends at the root or at the base.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(tip); link->name != base;) {
    if (!link->parent_joint)
      argument_error_in("tip", "link '", tip, "' is not below base link '", base,
                        "' in URDF robot '", robot, "'");
    path.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }

  auto impl = std::make_unique<Impl>();
  impl->robot_name = robot;
  std::vector<std::array<double, 4>> limits;  // lower, upper, velocity, effort
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& j = **it;
    const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
    ChainSegment segment;
    segment.joint_name = j.name;
    segment.origin = to_matrix(j.parent_to_joint_origin_transform);
    segment.inertial = link_inertial(*model->getLink(j.child_link_name));
    if (j.type == urdf::Joint::FIXED) {
      impl->chain.addSegment(KDL::Segment(j.child_link_name, KDL::Joint(j.name), origin));
      segment.movable = false;
      impl->segments.push_back(std::move(segment));
      continue;
    }
    if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS &&
        j.type != urdf::Joint::PRISMATIC)
      argument_error_in("source", "joint '", j.name, "' has unsupported type ", type_name(j.type),
                        " (supported: revolute, continuous, prismatic, fixed)");
    if (j.mimic)
      argument_error_in("source", "joint '", j.name, "' mimics joint '", j.mimic->joint_name,
                        "'; mimic joints are not supported");
    const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
    const double norm = axis.Norm();
    if (!(norm > 1e-12) || !std::isfinite(norm))
      argument_error_in("source", "joint '", j.name, "' has axis (", j.axis.x, ", ", j.axis.y, ", ",
                        j.axis.z, "), which is not a direction");
    const bool prismatic = j.type == urdf::Joint::PRISMATIC;
    const KDL::Joint joint(j.name, origin.p, origin.M * (axis / norm),
                           prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    impl->chain.addSegment(KDL::Segment(j.child_link_name, joint, origin));

    double lower = -inf, upper = inf, velocity = inf, effort = inf;
    if (j.type != urdf::Joint::CONTINUOUS) {  // urdfdom requires <limit> for these
      lower = j.limits->lower;
      upper = j.limits->upper;
      if (!(lower <= upper))
        argument_error_in("source", "joint '", j.name, "' has lower limit ", lower,
                          " above its upper limit ", upper);
    }
    if (j.limits && j.limits->velocity != 0.0) velocity = j.limits->velocity;
    if (!(velocity > 0.0))
      argument_error_in("source", "joint '", j.name, "' has velocity limit ", velocity,
                        "; it must be > 0 (or 0 for unlimited)");
    // effort="0" (or none, allowed for continuous joints) means: not given.
    if (j.limits && j.limits->effort != 0.0) effort = j.limits->effort;
    if (!(effort > 0.0))
      argument_error_in("source", "joint '", j.name, "' has effort limit ", effort,
                        "; it must be > 0 (or 0 for unlimited)");
    impl->joint_names.push_back(j.name);
    impl->joint_types.push_back(prismatic ? JointType::prismatic
                                : j.type == urdf::Joint::CONTINUOUS ? JointType::continuous
                                                                    : JointType::revolute);
    segment.type = impl->joint_types.back();
    segment.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z) / norm;
    impl->segments.push_back(std::move(segment));
    limits.push_back({lower, upper, velocity, effort});
  }
  if (limits.empty())
    argument_error_in("tip", "no movable joint between base link '", base, "' and tip link '", tip,
                      "'");

  // What the tip carries (a hand and its fingers at rest) loads the tip; likewise bodies that
  // branch off a chain link (an ee_link beside tool0) load that link.
  for (std::size_t i = 0; i < impl->segments.size(); ++i) {
    const std::string& child = path[path.size() - 1 - i]->child_link_name;
    const std::string next = i + 1 < impl->segments.size()
                                 ? path[path.size() - 2 - i]->child_link_name
                                 : std::string();
    lump_subtree(*model, *model->getLink(child), Eigen::Matrix4d::Identity(),
                 impl->segments[i].inertial, 0, next);
  }

  const auto n = static_cast<Eigen::Index>(limits.size());
  impl->position_limits.resize(n, 2);
  impl->velocity_limits.resize(n);
  impl->effort_limits.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& l = limits[static_cast<std::size_t>(i)];
    impl->position_limits.row(i) << l[0], l[1];
    impl->velocity_limits[i] = l[2];
    impl->effort_limits[i] = l[3];
  }
  impl->make_solvers();
  return UrdfChain(std::move(impl));
}

int UrdfChain::dof() const { return static_cast<int>(impl_->joint_names.size()); }
const std::string& UrdfChain::robot_name() const { return impl_->robot_name; }
const std::vector<std::string>& UrdfChain::joint_names() const { return impl_->joint_names; }
const std::vector<JointType>& UrdfChain::joint_types() const { return impl_->joint_types; }
const Eigen::MatrixX2d& UrdfChain::position_limits() const { return impl_->position_limits; }
const Eigen::VectorXd& UrdfChain::velocity_limits() const { return impl_->velocity_limits; }
const Eigen::VectorXd& UrdfChain::effort_limits() const { return impl_->effort_limits; }
const std::vector<ChainSegment>& UrdfChain::segments() const { return impl_->segments; }

Eigen::Matrix4d UrdfChain::fk(const Eigen::VectorXd& q) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  KDL::Frame f;
  if (impl_->fk->JntToCart(to_jnt(q), f) < 0) throw Error("KDL forward kinematics failed");
  return to_matrix(f);
}

Eigen::MatrixXd UrdfChain::jacobian(const Eigen::VectorXd& q) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  KDL::Jacobian J(static_cast<unsigned int>(q.size()));
  if (impl_->jac->JntToJac(to_jnt(q), J) < 0) throw Error("KDL Jacobian failed");
  return J.data;
}

std::optional<Eigen::VectorXd> UrdfChain::ik(const Eigen::Matrix4d& pose,
                                             const Eigen::VectorXd& seed) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const KDL::JntArray init = to_jnt(seed);
  const KDL::Frame goal = to_frame(pose);
  KDL::JntArray q(init.rows());
  // LMA converges from far more seeds; NR_JL is the fallback when LMA's solution cannot be moved
  // into the limits. Return codes are not trusted: the polished pose residual decides.
  impl_->lma->CartToJnt(init, goal, q);
  if (auto placed = impl_->accept(q, pose, seed)) return placed;
  impl_->nr_jl->CartToJnt(init, goal, q);
  if (auto placed = impl_->accept(q, pose, seed)) return placed;
  return std::nullopt;
}

}  // namespace timejerk
