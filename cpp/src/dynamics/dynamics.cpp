#include "timejerk/dynamics/dynamics.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "rne.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <cmath>
#include <mutex>
#include <vector>

namespace timejerk {
namespace {

KDL::Frame to_frame(const Eigen::Matrix4d& T) {
  return KDL::Frame(KDL::Rotation(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), T(2, 0),
                                  T(2, 1), T(2, 2)),
                    KDL::Vector(T(0, 3), T(1, 3), T(2, 3)));
}

KDL::RigidBodyInertia to_kdl(const Inertial& b) {
  const Eigen::Matrix3d& I = b.inertia;
  return KDL::RigidBodyInertia(
      b.mass, KDL::Vector(b.center_of_mass.x(), b.center_of_mass.y(), b.center_of_mass.z()),
      KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

// The KDL chain of `segments` (the URDF conventions of chain_model.hpp), the payload added to the
// last segment's body.
KDL::Chain make_chain(const std::vector<ChainSegment>& segments, const Payload& payload) {
  KDL::Chain chain;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ChainSegment& s = segments[i];
    Inertial body = s.inertial;
    if (i + 1 == segments.size() && payload.mass > 0.0) {
      Inertial load{payload.mass, payload.center_of_mass, payload.inertia};
      body = body.combined(load);
    }
    const KDL::Frame origin = to_frame(s.origin);
    KDL::Joint joint(s.joint_name);
    if (s.movable) {
      const KDL::Vector axis = origin.M * KDL::Vector(s.axis.x(), s.axis.y(), s.axis.z());
      joint = KDL::Joint(s.joint_name, origin.p, axis,
                         s.type == JointType::prismatic ? KDL::Joint::TransAxis
                                                        : KDL::Joint::RotAxis);
    }
    chain.addSegment(KDL::Segment(s.joint_name, joint, origin, to_kdl(body)));
  }
  return chain;
}

Eigen::VectorXd broadcast(const Eigen::VectorXd& v, int n, const char* name) {
  if (v.size() == 0) return v;
  if (v.size() != 1 && v.size() != n)
    argument_error(name, "", "must have 1 or ", n, " entries (one per joint), got ", v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(std::isfinite(v[i]) && v[i] >= 0.0))
      argument_error(name, concat("[", i, "]"), "must be finite and >= 0, got ", v[i]);
  return v.size() == 1 ? Eigen::VectorXd::Constant(n, v[0]) : v;
}

// The templated RNE's chain: the same frames, axes and bodies as make_chain's KDL chain.
rne::Chain make_rne_chain(const std::vector<ChainSegment>& segments,
                          const DynamicsSettings& settings) {
  rne::Chain chain;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const ChainSegment& s = segments[i];
    Inertial body = s.inertial;
    if (i + 1 == segments.size() && settings.payload.mass > 0.0)
      body = body.combined(
          Inertial{settings.payload.mass, settings.payload.center_of_mass, settings.payload.inertia});
    rne::Link link;
    link.movable = s.movable;
    link.prismatic = s.type == JointType::prismatic;
    link.R = s.origin.topLeftCorner<3, 3>();
    link.p = s.origin.topRightCorner<3, 1>();
    link.a = s.axis;
    link.m = body.mass;
    link.h = body.mass * body.center_of_mass;
    const Eigen::Vector3d& c = body.center_of_mass;
    link.I = body.inertia +
             body.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    rne::prepare_link(link);
    chain.links.push_back(link);
    if (s.movable) ++chain.dof;
  }
  chain.gravity = settings.gravity;
  chain.viscous = settings.viscous;
  chain.coulomb = settings.coulomb;
  return chain;
}

}  // namespace

struct Dynamics::Impl {
  rne::Chain rne_chain;
  std::vector<ChainSegment> segments;
  DynamicsSettings settings;
  KDL::Chain chain;
  mutable std::mutex mutex;
  std::unique_ptr<KDL::ChainIdSolver_RNE> rne;
  std::unique_ptr<KDL::ChainDynParam> param;
  mutable KDL::JntArray q, qd, qdd, tau;
  mutable KDL::Wrenches f_ext;

  void build() {
    chain = make_chain(segments, settings.payload);
    rne_chain = make_rne_chain(segments, settings);
    const KDL::Vector g(settings.gravity.x(), settings.gravity.y(), settings.gravity.z());
    rne = std::make_unique<KDL::ChainIdSolver_RNE>(chain, g);
    param = std::make_unique<KDL::ChainDynParam>(chain, g);
    const unsigned int n = chain.getNrOfJoints();
    q = qd = qdd = tau = KDL::JntArray(n);
    f_ext.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
  }

  // RNE without friction; the caller holds the lock.
  void rigid(const Eigen::VectorXd& qv, const Eigen::VectorXd& qdv, const Eigen::VectorXd& qddv,
             Eigen::VectorXd& out) const {
    q.data = qv;
    qd.data = qdv;
    qdd.data = qddv;
    if (rne->CartToJnt(q, qd, qdd, f_ext, tau) < 0) throw Error("KDL inverse dynamics failed");
    out = tau.data;
  }

  void friction(const Eigen::VectorXd& qdv, Eigen::VectorXd& out) const {
    if (settings.viscous.size()) out.array() += settings.viscous.array() * qdv.array();
    if (settings.coulomb.size())
      for (Eigen::Index i = 0; i < out.size(); ++i)
        out[i] += settings.coulomb[i] * ((qdv[i] > 0.0) - (qdv[i] < 0.0));
  }

  Eigen::MatrixXd mass(const Eigen::VectorXd& qv) const {
    KDL::JntSpaceInertiaMatrix M(static_cast<unsigned int>(qv.size()));
    q.data = qv;
    if (param->JntToMass(q, M) < 0) throw Error("KDL mass matrix failed");
    return M.data;
  }
};

Dynamics::Dynamics(const Robot& robot, DynamicsSettings settings)
    : impl_(std::make_unique<Impl>()) {
  const int n = robot.dof();
  require_finite(settings.gravity, "gravity");
  const Payload& p = settings.payload;
  if (!(std::isfinite(p.mass) && p.mass >= 0.0))
    argument_error("payload.mass", "", "must be finite and >= 0 [kg], got ", p.mass);
  require_finite(p.center_of_mass, "payload.center_of_mass");
  if (!p.inertia.allFinite() || !p.inertia.isApprox(p.inertia.transpose(), 1e-12))
    argument_error("payload.inertia", "", "must be a finite symmetric 3x3 matrix [kg m^2]");
  settings.viscous = broadcast(settings.viscous, n, "viscous");
  settings.coulomb = broadcast(settings.coulomb, n, "coulomb");
  impl_->segments = robot.segments();
  impl_->settings = std::move(settings);
  impl_->build();
}

Dynamics::Dynamics(const Dynamics& other) : impl_(std::make_unique<Impl>()) {
  impl_->segments = other.impl_->segments;
  impl_->settings = other.impl_->settings;
  impl_->build();
}
Dynamics& Dynamics::operator=(const Dynamics& other) {
  if (this != &other) *this = Dynamics(other);
  return *this;
}
Dynamics::Dynamics(Dynamics&&) noexcept = default;
Dynamics& Dynamics::operator=(Dynamics&&) noexcept = default;
Dynamics::~Dynamics() = default;

int Dynamics::dof() const { return static_cast<int>(impl_->chain.getNrOfJoints()); }
const DynamicsSettings& Dynamics::settings() const { return impl_->settings; }

Eigen::VectorXd Dynamics::inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                                           const Eigen::Ref<const Eigen::VectorXd>& qdd) const {
  const int n = dof();
  require_size(q, n, "q");
  require_size(qd, n, "qd");
  require_size(qdd, n, "qdd");
  require_finite(q, "q");
  require_finite(qd, "qd");
  require_finite(qdd, "qdd");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Eigen::VectorXd tau;
  impl_->rigid(q, qd, qdd, tau);
  impl_->friction(qd, tau);
  return tau;
}

Eigen::MatrixXd Dynamics::mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  require_size(q, dof(), "q");
  require_finite(q, "q");
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->mass(q);
}

void Dynamics::evaluate(const double* q, const double* qd, const double* qdd,
                        double* tau) const {
  rne::inverse_dynamics_values(impl_->rne_chain, q, qd, qdd, tau);
}

int Dynamics::form_size() const {
  const int n = impl_->rne_chain.dof;
  return n + n * n + n * (n * (n + 1) / 2);
}

void Dynamics::quadratic_form(const double* q, double* form) const {
  const int n = impl_->rne_chain.dof;
  rne::Chain rigid = impl_->rne_chain;  // without friction; then without gravity
  rigid.viscous.resize(0);
  rigid.coulomb.resize(0);
  std::vector<double> zero(static_cast<std::size_t>(n), 0.0), e = zero, e2 = zero,
      h(static_cast<std::size_t>(n));
  rne::inverse_dynamics_values(rigid, q, zero.data(), zero.data(), form);  // g
  rigid.gravity.setZero();
  double* M = form + n;
  for (int k = 0; k < n; ++k) {
    e[static_cast<std::size_t>(k)] = 1.0;
    rne::inverse_dynamics_values(rigid, q, zero.data(), e.data(), M + k * n);
    e[static_cast<std::size_t>(k)] = 0.0;
  }
  // h(q') = C(q)[q', q'] is a quadratic form: c_kk = h(e_k), c_kl = h(e_k + e_l) - c_kk - c_ll.
  double* C = M + n * n;
  std::vector<double> diagonal(static_cast<std::size_t>(n * n));
  for (int k = 0; k < n; ++k) {
    e[static_cast<std::size_t>(k)] = 1.0;
    rne::inverse_dynamics_values(rigid, q, e.data(), zero.data(),
                                 &diagonal[static_cast<std::size_t>(k * n)]);
    e[static_cast<std::size_t>(k)] = 0.0;
  }
  int pair = 0;
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l, ++pair) {
      double* c = C + pair * n;
      if (l == k) {
        for (int p = 0; p < n; ++p) c[p] = diagonal[static_cast<std::size_t>(k * n + p)];
        continue;
      }
      e2[static_cast<std::size_t>(k)] = e2[static_cast<std::size_t>(l)] = 1.0;
      rne::inverse_dynamics_values(rigid, q, e2.data(), zero.data(), h.data());
      e2[static_cast<std::size_t>(k)] = e2[static_cast<std::size_t>(l)] = 0.0;
      for (int p = 0; p < n; ++p)
        c[p] = h[static_cast<std::size_t>(p)] - diagonal[static_cast<std::size_t>(k * n + p)] -
               diagonal[static_cast<std::size_t>(l * n + p)];
    }
}

namespace {
// evaluate_form's sums with the joint count NJ fixed at compile time (NJ = 0: n at run time):
// the fixed loops unroll and vectorise (6 joints: the UR arms).
template <int NJ>
void form_sums(int dof, const double* form, const double* qd, const double* qdd, double* tau) {
  const int n = NJ > 0 ? NJ : dof;
  const double* M = form + n;
  const double* C = M + n * n;
  double acc[NJ > 0 ? NJ : 1];
  double* t = NJ > 0 ? acc : tau;
  for (int p = 0; p < n; ++p) t[p] = form[p];
  for (int k = 0; k < n; ++k) {
    const double a = qdd[k];
    const double* m = M + k * n;
    for (int p = 0; p < n; ++p) t[p] += m[p] * a;
  }
  const double* c = C;
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l, c += n) {
      const double w = qd[k] * qd[l];
      for (int p = 0; p < n; ++p) t[p] += c[p] * w;
    }
  if (NJ > 0)
    for (int p = 0; p < n; ++p) tau[p] = t[p];
}
}  // namespace

void Dynamics::evaluate_form(const double* form, const double* qd, const double* qdd,
                             double* tau) const {
  const rne::Chain& chain = impl_->rne_chain;
  const int n = chain.dof;
  if (n == 6) {
    form_sums<6>(n, form, qd, qdd, tau);
  } else if (n == 7) {
    form_sums<7>(n, form, qd, qdd, tau);
  } else {
    form_sums<0>(n, form, qd, qdd, tau);
  }
  for (int i = 0; i < n; ++i) {
    if (chain.viscous.size()) tau[i] += chain.viscous[i] * qd[i];
    if (chain.coulomb.size()) tau[i] += chain.coulomb[i] * sign(qd[i]);
  }
}

void Dynamics::form_partials(const double* form, const double* qd, double* dqd,
                             double* mass) const {
  const rne::Chain& chain = impl_->rne_chain;
  const int n = chain.dof;
  const double* M = form + n;
  for (int i = 0; i < n * n; ++i) mass[i] = M[i];
  for (int i = 0; i < n * n; ++i) dqd[i] = 0.0;
  // d/dq'_k of sum_{a<=b} c_ab q'_a q'_b: c_kk 2 q'_k, c_kl q'_l and c_lk q'_l.
  const double* c = M + n * n;
  for (int k = 0; k < n; ++k)
    for (int l = k; l < n; ++l, c += n) {
      if (l == k) {
        for (int p = 0; p < n; ++p) dqd[k * n + p] += 2.0 * c[p] * qd[k];
        continue;
      }
      for (int p = 0; p < n; ++p) {
        dqd[k * n + p] += c[p] * qd[l];
        dqd[l * n + p] += c[p] * qd[k];
      }
    }
  if (chain.viscous.size())
    for (int i = 0; i < n; ++i) dqd[i * n + i] += chain.viscous[i];
}

void Dynamics::enclose(const Interval* q, const Interval* qd, const Interval* qdd, Interval* tau,
                       bool coulomb) const {
  rne::inverse_dynamics<Interval>(impl_->rne_chain, q, qd, qdd, tau,
                                  coulomb);
}

void Dynamics::enclose_rate(const Interval* q, const Interval* qd, const Interval* qdd,
                            const Interval* qddd, Interval* tau, Interval* rate) const {
  using D = Dual<Interval, 1>;
  const int n = dof();
  thread_local std::vector<D> x, v, a, out;
  x.resize(n), v.resize(n), a.resize(n), out.resize(n);
  for (int k = 0; k < n; ++k) {
    x[k].value = q[k], x[k].d[0] = qd[k];
    v[k].value = qd[k], v[k].d[0] = qdd[k];
    a[k].value = qdd[k], a[k].d[0] = qddd[k];
  }
  rne::inverse_dynamics<D>(impl_->rne_chain, x.data(), v.data(), a.data(), out.data(), false);
  for (int k = 0; k < n; ++k) tau[k] = out[k].value, rate[k] = out[k].d[0];
}

void Dynamics::partials(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& qdd, Eigen::VectorXd& tau, Eigen::MatrixXd& dq,
                        Eigen::MatrixXd& dqd, Eigen::MatrixXd& mass) const {
  // Forward-mode duals through the templated RNE, kK directions per pass over the 3n
  // directions (q_k, qd_k, qdd_k): exact to rounding (tau is linear in qdd, so dtau/dqdd is
  // M(q) itself; the Coulomb step has derivative 0 off q' = 0).
  constexpr int kK = 6;
  using D = Dual<double, kK>;
  const int n = static_cast<int>(q.size());
  tau.resize(n);
  dq.resize(n, n);
  dqd.resize(n, n);
  mass.resize(n, n);
  thread_local std::vector<D> x, v, a, out;
  x.resize(n), v.resize(n), a.resize(n), out.resize(n);
  for (int first = 0; first < 3 * n; first += kK) {
    for (int k = 0; k < n; ++k) x[k] = D(q[k]), v[k] = D(qd[k]), a[k] = D(qdd[k]);
    for (int c = 0; c < kK && first + c < 3 * n; ++c) {
      const int dir = first + c, k = dir % n;
      (dir < n ? x : dir < 2 * n ? v : a)[k].d[c] = 1.0;
    }
    rne::inverse_dynamics<D>(impl_->rne_chain, x.data(), v.data(), a.data(), out.data());
    for (int c = 0; c < kK && first + c < 3 * n; ++c) {
      const int dir = first + c, k = dir % n;
      Eigen::MatrixXd& target = dir < n ? dq : dir < 2 * n ? dqd : mass;
      for (int p = 0; p < n; ++p) target(p, k) = out[p].d[c];
    }
  }
  for (int p = 0; p < n; ++p) tau[p] = out[p].value;
}

}  // namespace timejerk
