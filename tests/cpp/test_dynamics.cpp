// The dynamics domain: the built-in arms' chains against their closed-form kinematics, KDL's
// RNE against its own mass matrix, the payload and friction terms, the argument errors, and the
// torque constraint's Jacobian against finite differences of the whole constraint.
#include "timejerk/dynamics/dynamics.hpp"
#include "timejerk/objective/torque_constraint.hpp"

#include "test_rows_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace timejerk {
namespace {

Eigen::VectorXd random_q(std::mt19937& rng, int n, double scale = 3.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

TEST(Dynamics, BuiltinSegmentsReproduceTheClosedFormKinematics) {
  std::mt19937 rng(7);
  for (const Robot& r : {Robot::ur3(), Robot::ur5(), Robot::ur10(), Robot::ur3e(), Robot::ur5e(),
                         Robot::ur10e(), Robot::ur16e()}) {
    ASSERT_EQ(r.segments().size(), 6u) << r.name();
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = random_q(rng, 6);
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      for (int i = 0; i < 6; ++i) T = T * segment_pose(r.segments()[static_cast<std::size_t>(i)], q[i]);
      EXPECT_LT((T - r.fk(q)).cwiseAbs().maxCoeff(), 1e-12) << r.name();
    }
    EXPECT_TRUE((r.effort_limits().array() > 0.0).all());
  }
  EXPECT_DOUBLE_EQ(Robot::ur5e().effort_limits()[0], 150.0);
  EXPECT_DOUBLE_EQ(Robot::ur10e().effort_limits()[5], 54.0);
}

TEST(Dynamics, RneMatchesItsMassMatrixAndGravity) {
  std::mt19937 rng(11);
  const Dynamics d(Robot::ur10e());
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_q(rng, 6), qd = random_q(rng, 6, 2.0),
                          qdd = random_q(rng, 6, 5.0);
    const Eigen::MatrixXd M = d.mass_matrix(q);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
    const Eigen::VectorXd lhs = d.inverse_dynamics(q, qd, qdd) - d.inverse_dynamics(q, qd, zero);
    EXPECT_LT((lhs - M * qdd).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + (M * qdd).norm()));
  }
  // Gravity: the base joint carries no gravity torque (its axis is vertical); a payload
  // increases the shoulder's holding torque by m g r at the stretched-out pose.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd g0 = d.inverse_dynamics(q, zero, zero);
  EXPECT_NEAR(g0[0], 0.0, 1e-9);
  DynamicsSettings s;
  s.payload.mass = 5.0;
  const Dynamics loaded(Robot::ur10e(), s);
  const Eigen::VectorXd g5 = loaded.inverse_dynamics(q, zero, zero);
  const Eigen::Matrix4d flange = Robot::ur10e().fk(q);
  // Moment arm about the shoulder axis (horizontal, through the shoulder): the flange's
  // horizontal distance from it.
  const double arm = std::abs(flange(0, 3));
  EXPECT_NEAR(std::abs(g5[1] - g0[1]), 5.0 * 9.81 * arm, 1e-9);
}

TEST(Dynamics, FrictionModel) {
  DynamicsSettings s;
  s.viscous = Eigen::VectorXd::Constant(1, 2.0);
  s.coulomb = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0);
  const Dynamics f(Robot::ur5e(), s), rigid(Robot::ur5e());
  Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3), qd(6), qdd = Eigen::VectorXd::Zero(6);
  qd << 1.0, -2.0, 0.0, 0.5, -0.5, 3.0;
  const Eigen::VectorXd diff = f.inverse_dynamics(q, qd, qdd) - rigid.inverse_dynamics(q, qd, qdd);
  for (int i = 0; i < 6; ++i) {
    const double sign = (qd[i] > 0) - (qd[i] < 0);
    EXPECT_NEAR(diff[i], 2.0 * qd[i] + s.coulomb[i] * sign, 1e-12);
  }
}

TEST(Dynamics, BadSettingsNameTheField) {
  const auto message = [](const DynamicsSettings& s) {
    try {
      Dynamics d(Robot::ur5e(), s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  DynamicsSettings s;
  s.payload.mass = -1.0;
  EXPECT_EQ(message(s).rfind("payload.mass", 0), 0u) << message(s);
  s = {};
  s.payload.center_of_mass[1] = std::nan("");
  EXPECT_EQ(message(s).rfind("payload.center_of_mass", 0), 0u) << message(s);
  s = {};
  s.gravity[2] = INFINITY;
  EXPECT_EQ(message(s).rfind("gravity", 0), 0u) << message(s);
  s = {};
  s.viscous = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_EQ(message(s).rfind("viscous", 0), 0u) << message(s);
  s = {};
  s.coulomb = Eigen::VectorXd::Constant(1, -1.0);
  EXPECT_EQ(message(s).rfind("coulomb", 0), 0u) << message(s);
}

TEST(Dynamics, PartialsMatchFiniteDifferences) {
  std::mt19937 rng(3);
  DynamicsSettings s;
  s.viscous = Eigen::VectorXd::Constant(1, 0.7);
  s.payload.mass = 2.0;
  s.payload.center_of_mass << 0.01, 0.02, 0.05;
  const Dynamics d(Robot::ur5e(), s);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_q(rng, 6), qd = random_q(rng, 6, 2.0),
                          qdd = random_q(rng, 6, 5.0);
    Eigen::VectorXd tau;
    Eigen::MatrixXd dq, dqd, M;
    d.partials(q, qd, qdd, tau, dq, dqd, M);
    EXPECT_LT((tau - d.inverse_dynamics(q, qd, qdd)).norm(), 1e-12);
    for (int i = 0; i < 6; ++i) {
      const double h = 1e-5;
      Eigen::VectorXd a = q, b = q;
      a[i] += h;
      b[i] -= h;
      const Eigen::VectorXd fd = (d.inverse_dynamics(a, qd, qdd) - d.inverse_dynamics(b, qd, qdd)) / (2 * h);
      EXPECT_LT((fd - dq.col(i)).norm(), 1e-6 * (1.0 + fd.norm()));
      Eigen::VectorXd va = qd, vb = qd;
      va[i] += h;
      vb[i] -= h;
      const Eigen::VectorXd fv = (d.inverse_dynamics(q, va, qdd) - d.inverse_dynamics(q, vb, qdd)) / (2 * h);
      EXPECT_LT((fv - dqd.col(i)).norm(), 1e-6 * (1.0 + fv.norm()));
    }
  }
}

using testing::smooth_joint_path;

namespace {

// A 12-interval smooth path on one joint at `degree` and UR5e dynamics with a 3 kg payload and
// viscous friction, its torque rows at `samples` per interval, and seeded random dt in
// [0.08, 0.2] s: the setting of the torque Jacobian tests below.
struct TorqueCase {
  static constexpr int N = 12;
  TimeJerkObjective objective;
  DynamicsSettings settings;
  Eigen::VectorXd dt;
  TorqueCase(int degree, unsigned seed)
      : objective(smooth_joint_path(N), Eigen::VectorXd::Constant(1, 3.0),
                  Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9, 0.1, degree),
        dt(N) {
    settings.payload.mass = 3.0;
    settings.viscous = Eigen::VectorXd::Constant(1, 0.5);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.08, 0.2);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
  }
  TorqueConstraint torque(int samples) const {
    return TorqueConstraint(Dynamics(Robot::ur5e(), settings), Robot::ur5e().effort_limits(),
                            samples);
  }
};

}  // namespace

TEST(TorqueConstraint, JacobianMatchesFiniteDifferencesOfTheWholeConstraint) {
  for (int degree : {5, 7}) {
    const TorqueCase k(degree, degree);
    const int N = k.N;
    const TimeJerkObjective& objective = k.objective;
    const Eigen::VectorXd& dt = k.dt;
    const TorqueConstraint torque = k.torque(9);
    LimitConstraints c;
    torque.evaluate(objective, dt, 0.0, c);  // every row with its gradient
    ASSERT_EQ(c.with_gradient, N);
    const int compared = testing::expect_rows_match_finite_differences(torque, objective, dt, c, 1e-5);
    EXPECT_GT(compared, N * N * 9 / 10);
  }
}

// At a fixed position the quadratic form's partials (dtau/dq' with the viscous term, M) are the
// dual-number Newton-Euler's, on 2000 seeded states with a payload and both friction terms.
TEST(Dynamics, FormPartialsEqualTheDualPartialsAtTheFormsPosition) {
  DynamicsSettings s;
  s.payload.mass = 4.0;
  s.payload.center_of_mass = Eigen::Vector3d(0.02, -0.01, 0.06);
  s.viscous = Eigen::VectorXd::LinSpaced(6, 0.2, 1.2);
  s.coulomb = Eigen::VectorXd::Constant(1, 0.7);
  const Dynamics d(Robot::ur10e(), s);
  const int n = d.dof();
  std::mt19937 rng(53);
  std::vector<double> form(static_cast<std::size_t>(d.form_size()));
  Eigen::MatrixXd dqd(n, n), mass(n, n), dq_ref, dqd_ref, mass_ref;
  Eigen::VectorXd tau(n), tau_ref;
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::VectorXd q = random_q(rng, n), qd = random_q(rng, n, 2.0),
                          qdd = random_q(rng, n, 8.0);
    d.quadratic_form(q.data(), form.data());
    d.form_partials(form.data(), qd.data(), dqd.data(), mass.data());
    d.evaluate_form(form.data(), qd.data(), qdd.data(), tau.data());
    d.partials(q, qd, qdd, tau_ref, dq_ref, dqd_ref, mass_ref);
    const double scale = 1.0 + dqd_ref.cwiseAbs().maxCoeff() + mass_ref.cwiseAbs().maxCoeff();
    worst = std::max({worst, (dqd - dqd_ref).cwiseAbs().maxCoeff() / scale,
                      (mass - mass_ref).cwiseAbs().maxCoeff() / scale});
    EXPECT_LT((tau - tau_ref).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau_ref.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-11);
}

// With a TorqueSkipCache (the knots' quadratic forms) the rows whose peak is at a knot take
// their gradient from the form (form_partials, q fixed there): the Jacobian still matches
// finite differences of the whole constraint and the dual-number Jacobian without the cache.
TEST(TorqueConstraint, KnotRowsGradientFromTheFormsMatchesFiniteDifferences) {
  for (int degree : {5, 7}) {
    const TorqueCase k(degree, degree + 100);
    const int N = k.N;
    const TimeJerkObjective& objective = k.objective;
    const Eigen::VectorXd& dt = k.dt;
    const TorqueConstraint torque = k.torque(9), knots = k.torque(2);
    TorqueSkipCache cache;
    LimitConstraints c, plain, ends;
    torque.evaluate(objective, dt, 0.0, c, nullptr, &cache);  // every row with its gradient
    torque.evaluate(objective, dt, 0.0, plain);
    knots.evaluate(objective, dt, 0.0, ends);
    ASSERT_EQ(c.with_gradient, N);
    int at_knot = 0;
    for (int j = 0; j < N; ++j) {
      if (std::abs(c.value[j] - ends.value[j]) < 1e-12) ++at_knot;
      const double scale = 1.0 + plain.jacobian.row(j).cwiseAbs().maxCoeff();
      EXPECT_LT((c.jacobian.row(j) - plain.jacobian.row(j)).cwiseAbs().maxCoeff(), 1e-9 * scale)
          << degree << " " << j;
    }
    EXPECT_GE(at_knot, 3) << degree;
    const int compared = testing::expect_rows_match_finite_differences(torque, objective, dt, c, 1e-5);
    EXPECT_GT(compared, N * N * 9 / 10);
  }
}

TEST(TorqueConstraint, PeaksAndRowsAgreeWithDirectSampling) {
  const int N = 8;
  const TimeJerkObjective objective(smooth_joint_path(N), Eigen::VectorXd::Constant(1, 3.0),
                                    Eigen::VectorXd::Constant(1, 10.0));
  const Dynamics dyn(Robot::ur5e());
  const TorqueConstraint torque(dyn, Robot::ur5e().effort_limits(), 5);
  const Eigen::VectorXd dt = Eigen::VectorXd::Constant(N, 0.15);
  LimitConstraints c;
  TorquePeaks peaks;
  torque.evaluate(objective, dt, 0.5, c, &peaks);
  EXPECT_EQ(peaks.ratio.size(), 6);
  EXPECT_NEAR(peaks.ratio.maxCoeff(), c.value.maxCoeff() + 1.0, 1e-12);
  for (int p = 0; p < 6; ++p) {
    EXPECT_GE(peaks.time[p], 0.0);
    EXPECT_LE(peaks.time[p], dt.sum() + 1e-12);
    EXPECT_NEAR(std::abs(peaks.torque[p]) / Robot::ur5e().effort_limits()[p], peaks.ratio[p], 1e-12);
  }
  EXPECT_THROW(TorqueConstraint(dyn, Eigen::VectorXd::Constant(1, -1.0)), std::invalid_argument);
  EXPECT_THROW(TorqueConstraint(dyn, Eigen::VectorXd::Constant(3, 1.0)), std::invalid_argument);
  EXPECT_THROW(TorqueConstraint(dyn, Eigen::VectorXd::Constant(1, 1.0), 1), std::invalid_argument);
}

}  // namespace
}  // namespace timejerk
