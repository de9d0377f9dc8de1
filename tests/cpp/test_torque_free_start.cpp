// The torque rows of a spline with a full start state (SplineBoundary::start_higher, knots 1..m
// free, their positions solved): the rows' Jacobian and the penalised gradient against central
// differences, at degrees 5 and 7. The free knots move with dt, so every row's gradient goes
// through the bordered adjoint.
#include "timejerk/objective/objective.hpp"
#include "timejerk/objective/torque_constraint.hpp"

#include "test_robot_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

namespace timejerk {
namespace {

using testing::uniform;

TEST(TorqueConstraintFreeStart, JacobianAndPenalisedGradientMatchCentralDifferences) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0), du(0.2, 0.4), wu(0.5, 2.0);
  DynamicsSettings s;
  s.payload.mass = 3.0;
  s.payload.center_of_mass << 0.01, 0.02, 0.05;
  s.viscous = Eigen::VectorXd::Constant(1, 0.4);
  const TorqueConstraint torque(Dynamics(Robot::ur10e(), s), Robot::ur10e().effort_limits() * 0.3);
  int compared = 0, rows_seen = 0;
  for (int degree : {5, 7}) {
    const int m = (degree - 1) / 2;
    for (int trial = 0; trial < 4; ++trial) {
      const int N = 8;
      Eigen::MatrixXd W(N + 1, 6);
      W.row(0) = uniform(rng, 6, 1.5).transpose();
      for (int i = 1; i <= N; ++i)
        for (int k = 0; k < 6; ++k) W(i, k) = W(i - 1, k) + 0.5 * u(rng);
      SplineBoundary b;
      b.start = RowMatrixXd::Zero(3, 6);
      for (int r = 0; r < m; ++r) b.start.row(r) = uniform(rng, 6, 0.8).transpose();
      b.start_higher = RowMatrixXd(m, 6);
      for (int r = 0; r < m; ++r) b.start_higher.row(r) = uniform(rng, 6, 3.0).transpose();
      const TimeJerkObjective objective(W, Eigen::VectorXd::Constant(1, 3.0),
                                        Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9,
                                        0.1, degree, {}, b);
      Eigen::VectorXd dt(N), weight(N);
      for (int i = 0; i < N; ++i) dt[i] = du(rng), weight[i] = wu(rng);
      LimitConstraints c;
      torque.evaluate(objective, dt, 0.0, c);
      ASSERT_EQ(c.with_gradient, N);
      // the weighted rows' gradient of penalize() is the Jacobian's
      const LimitPenalty linear = [&](const Eigen::VectorXd&, Eigen::VectorXd& w) {
        w = weight;
        return 0.0;
      };
      Eigen::VectorXd rows;
      PenalizedTorque pt;
      torque.penalize(objective, dt, 0.0, linear, rows, pt);
      const Eigen::VectorXd from_jacobian = c.jacobian.transpose() * weight;
      EXPECT_LT((pt.gradient - from_jacobian).cwiseAbs().maxCoeff(),
                1e-9 * (1.0 + from_jacobian.cwiseAbs().maxCoeff()));
      // each row against central differences, where its argmax does not switch (the left and
      // right differences agree)
      for (int i = 0; i < N; ++i) {
        const double h = 1e-6 * dt[i];
        Eigen::VectorXd a = dt, bb = dt;
        a[i] += h, bb[i] -= h;
        LimitConstraints ca, cb;
        torque.evaluate(objective, a, 0.0, ca);
        torque.evaluate(objective, bb, 0.0, cb);
        for (int j = 0; j < N; ++j) {
          ++rows_seen;
          const double fd = (ca.value[j] - cb.value[j]) / (2 * h);
          const double right = (ca.value[j] - c.value[j]) / h, left = (c.value[j] - cb.value[j]) / h;
          if (std::abs(right - left) > 1e-4 * (1.0 + std::abs(fd))) continue;
          EXPECT_NEAR(c.jacobian(j, i), fd, 1e-5 * (1.0 + std::abs(fd)))
              << "degree " << degree << " row " << j << " dt " << i;
          ++compared;
        }
      }
    }
  }
  EXPECT_GE(compared, rows_seen * 9 / 10);
}

}  // namespace
}  // namespace timejerk
