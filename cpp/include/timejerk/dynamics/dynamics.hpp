// timejerk::Dynamics: the inverse dynamics of a Robot's chain (Orocos KDL's recursive
// Newton-Euler ChainIdSolver_RNE, its mass matrix by ChainDynParam), with a payload at the flange,
// gravity and an optional joint friction model.
//
//   tau = M(q) q'' + C(q, q') q' + g(q) + viscous .* q' + coulomb .* sign(q')     [N m] or [N]
// M the joint-space mass matrix [kg m^2], C q' the Coriolis and centrifugal torques, g the
// gravity torques for the gravity vector in the base frame; the friction is a per-joint viscous
// term [N m s/rad] and a Coulomb term [N m] with sign(0) = 0 (the torque the motor must supply).
// The robot's mass properties come from Robot::segments() (UR's published parameters or the
// URDF's <inertial> elements, what hangs below the tip lumped into it); the payload is a
// rigid body fixed to the flange (the tip link) frame.
//
// Two implementations of the same recursive Newton-Euler on the same chain data: KDL's (the
// public inverse_dynamics and mass_matrix) and a templated one (rne.hpp: evaluate, partials,
// enclose, enclose_rate), which runs on dual numbers and intervals alike, with its recursion
// specialised for doubles (evaluate: one frame matrix per joint); the tests hold them equal to
// 1e-12.
//
// Thread-safety: KDL's solvers keep scratch state, so the KDL methods lock an internal mutex; a
// Dynamics may be shared across threads (calls then run one at a time) or copied per thread.
// The templated methods use per-thread scratch and take no lock.
#pragma once

#include "timejerk/dynamics/interval.hpp"
#include "timejerk/kinematics/robot.hpp"

#include <Eigen/Core>

#include <memory>

namespace timejerk {

/// A rigid load fixed to the flange.
struct Payload {
  double mass = 0.0;                                         ///< [kg], finite and >= 0
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< in the flange frame [m], finite
  /// about the centre of mass, flange axes [kg m^2]; symmetric, finite (zero: a point mass)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// What the dynamics take beyond the robot: plain data, validated by Dynamics' constructor.
struct DynamicsSettings {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< in the base frame [m/s^2]
  Payload payload;
  Eigen::VectorXd viscous;  ///< (n,), one entry broadcast, or empty for none [N m s/rad], >= 0
  Eigen::VectorXd coulomb;  ///< (n,), one entry broadcast, or empty for none [N m], >= 0
};

class Dynamics {
 public:
  /// Throws std::invalid_argument naming the field (payload.mass, payload.center_of_mass,
  /// payload.inertia, gravity, viscous, coulomb) for a non-finite, negative or mis-sized value.
  explicit Dynamics(const Robot& robot, DynamicsSettings settings = {});
  Dynamics(const Dynamics& other);
  Dynamics& operator=(const Dynamics& other);
  Dynamics(Dynamics&&) noexcept;
  Dynamics& operator=(Dynamics&&) noexcept;
  ~Dynamics();

  int dof() const;
  const DynamicsSettings& settings() const;  ///< friction broadcast to (n,) (or empty)

  /// tau (n,) [N m] at joint position q [rad], velocity qd [rad/s], acceleration qdd [rad/s^2]
  /// (each (n,), finite; else std::invalid_argument naming it).
  Eigen::VectorXd inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                   const Eigen::Ref<const Eigen::VectorXd>& qdd) const;

  /// The joint-space mass matrix M(q) (n, n) [kg m^2], symmetric positive definite.
  Eigen::MatrixXd mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// tau and its partial derivatives at (q, qd, qdd), unchecked sizes (the planner's path), by
  /// forward-mode dual numbers through the templated recursive Newton-Euler (rne.hpp, the same
  /// chain data as KDL's; equal to KDL's RNE to rounding): dtau/dq (n, n), dtau/dqd (n, n) with
  /// the viscous term (the Coulomb step has derivative 0 off q' = 0) and dtau/dqdd = M(q),
  /// all exact up to rounding. Thread-safe without locking (per-thread scratch).
  void partials(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                Eigen::VectorXd& tau, Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd,
                Eigen::MatrixXd& mass) const;

  /// tau (n,) [N m] by the RNE specialised for doubles (rne::inverse_dynamics_values):
  /// unchecked pointers to n entries each, no lock (the planner's samples); equal to
  /// inverse_dynamics to rounding.
  void evaluate(const double* q, const double* qd, const double* qdd, double* tau) const;

  /// At a fixed q the inverse dynamics is a quadratic in the rates: tau = g(q) + M(q) q'' +
  /// sum_{k<=l} c_kl(q) q'_k q'_l + friction(q'). form_size() = n + n^2 + n n(n+1)/2 doubles
  /// hold g (n,), M (n, n) and the c_kl (n, n(n+1)/2), column-major, pairs ordered (0,0),
  /// (0,1), ..., (0,n-1), (1,1), ...: written by quadratic_form at q [rad] (1 + n + n(n+1)/2
  /// Newton-Euler calls), read by evaluate_form (no trigonometry, ~n^3/2 multiply-adds), which
  /// equals evaluate(q, qd, qdd) to rounding. For states at fixed positions (a spline's knots)
  /// evaluated again and again.
  int form_size() const;
  void quadratic_form(const double* q, double* form) const;
  void evaluate_form(const double* form, const double* qd, const double* qdd, double* tau) const;
  /// The partial derivatives of evaluate_form's tau at the form's position: dtau/dqd (n, n)
  /// [N m s/rad] (with the viscous term; the Coulomb step has derivative 0 off q' = 0) into
  /// `dqd` and dtau/dqdd = M(q) (n, n) [kg m^2] into `mass`, both column-major (n^2 doubles
  /// each); equal to partials() at that position to rounding, without its dual numbers.
  void form_partials(const double* form, const double* qd, double* dqd, double* mass) const;

  /// An enclosure of tau (n,) [N m] over every state in the box q x qd x qdd (n Intervals each,
  /// [rad], [rad/s], [rad/s^2]): the templated RNE in outward-rounded interval arithmetic;
  /// without the Coulomb step when `coulomb` is false.
  void enclose(const Interval* q, const Interval* qd, const Interval* qdd, Interval* tau,
               bool coulomb = true) const;

  /// Along a trajectory whose states over a time box lie in q, qd, qdd, with its jerk in qddd
  /// [rad/s^3]: enclosures over the box of tau without its Coulomb step (n,) [N m] and of its
  /// rate d/dt (n,) [N m/s] (the mean-value form's slope: dual numbers over intervals). The
  /// step, not differentiable where q' changes sign, is the caller's to enclose.
  void enclose_rate(const Interval* q, const Interval* qd, const Interval* qdd,
                    const Interval* qddd, Interval* tau, Interval* rate) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace timejerk
