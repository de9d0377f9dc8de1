// The flange's acceleration from the Jacobian against finite differences, the tool-acceleration
// rows against finite differences of the whole constraint, and the certified tool-speed range
// and peak tool acceleration against dense samples (beyond the paper).
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/kinematics/tool_acceleration.hpp"
#include "timejerk/objective/tool_speed_constraint.hpp"
#include "timejerk/plan/tool_bounds.hpp"
#include "timejerk/spline/spline.hpp"

#include "test_robot_support.hpp"
#include "test_rows_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace timejerk {
namespace {

using testing::mixed_urdf;

using testing::smooth_joint_path;

using testing::uniform;

// p'' from the Jacobian against central differences of the velocity J_v(q(t)) q'(t) along
// q(t) = q + t qd + t^2 qdd / 2, on a UR arm and on a chain with a prismatic joint.
TEST(ToolAcceleration, MatchesFiniteDifferencesOfTheToolVelocity) {
  for (const Robot& robot : {Robot::ur10(), Robot::from_urdf(mixed_urdf, "base", "e")}) {
    const int n = robot.dof();
    std::mt19937 rng(n);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::VectorXd q = uniform(rng, n, 0.9), qd = uniform(rng, n, 2.0),
                            qdd = uniform(rng, n, 5.0);
      const auto velocity = [&](double t) {
        const Eigen::VectorXd at = q + t * qd + 0.5 * t * t * qdd, rate = qd + t * qdd;
        return Eigen::Vector3d(robot.jacobian(at).topRows(3) * rate);
      };
      const double h = 1e-5;
      const Eigen::Vector3d fd = (velocity(h) - velocity(-h)) / (2 * h);
      const Eigen::Vector3d exact = tool_acceleration(robot.jacobian(q), qd, qdd);
      EXPECT_LT((exact - fd).norm(), 1e-7 * (1.0 + fd.norm())) << robot.name() << " " << trial;
    }
  }
}

TEST(ToolAccelerationRows, JacobianMatchesFiniteDifferencesAndDenseSamples) {
  for (int degree : {5, 7}) {
    const int N = 12;
    const Eigen::MatrixXd W = smooth_joint_path(N);
    const TimeJerkObjective objective(W, Eigen::VectorXd::Constant(1, 3.0),
                                      Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9,
                                      0.1, degree);
    const double limit = 20.0;
    const ToolSpeedConstraint tool(Robot::ur10(), std::numeric_limits<double>::infinity(), 16, {},
                                   limit);
    ASSERT_EQ(tool.rows(N), 2 * N);
    std::mt19937 rng(degree);
    std::uniform_real_distribution<double> u(0.08, 0.2);
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    LimitConstraints c;
    tool.evaluate(objective, dt, 0.0, c);
    ASSERT_EQ(c.value.size(), 2 * N);
    EXPECT_EQ(c.with_gradient, N);  // the acceleration rows (no speed limit)
    for (int j = 0; j < N; ++j) EXPECT_EQ(c.value[j], -1.0);
    // the values: dense samples of |p''| on each interval
    const JointSpline spline(W, dt, degree);
    const Robot robot = Robot::ur10();
    double t0 = 0.0;
    for (int j = 0; j < N; ++j) {
      double hi = 0.0;
      const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(2001, t0, t0 + dt[j]);
      const Eigen::MatrixXd q = spline.evaluate(t, 0), qd = spline.evaluate(t, 1),
                            qdd = spline.evaluate(t, 2);
      for (Eigen::Index k = 0; k < t.size(); ++k)
        hi = std::max(hi, tool_acceleration(robot.jacobian(q.row(k).transpose()),
                                            qd.row(k).transpose(), qdd.row(k).transpose())
                              .norm());
      const double sampled = hi / ((1 - kToolAccelerationMargin) * limit) - 1.0;
      EXPECT_NEAR(c.value[N + j], sampled, 1e-6 * (1.0 + std::abs(sampled))) << j;
      t0 += dt[j];
    }
    const int compared =
        testing::expect_rows_match_finite_differences(tool, objective, dt, c, 1e-4, -1.0);
    EXPECT_GT(compared, N * N * 8 / 10);
  }
  EXPECT_THROW(ToolSpeedConstraint(Robot::ur10(), 1.0, 9, {}, -1.0), std::invalid_argument);
}

// penalize(): the penalty's value and the gradient of sum_r w_r c_r from one weighted adjoint
// solve equal the weighted rows of evaluate()'s Jacobian (speed and acceleration rows).
TEST(ToolSpeedConstraint, PenalizeEqualsTheWeightedJacobian) {
  const int N = 12;
  const TimeJerkObjective objective(smooth_joint_path(N), Eigen::VectorXd::Constant(1, 3.0),
                                    Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9, 0.1, 7);
  const ToolSpeedConstraint tool(Robot::ur10(), 0.5, 12, {}, 20.0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.08, 0.2), w(0.0, 2.0);
  Eigen::VectorXd dt(N);
  for (int i = 0; i < N; ++i) dt[i] = u(rng);
  LimitConstraints c;
  tool.evaluate(objective, dt, 0.0, c);
  Eigen::VectorXd weights(c.value.size());
  for (Eigen::Index r = 0; r < weights.size(); ++r) weights[r] = r % 3 == 1 ? 0.0 : w(rng);
  const LimitPenalty penalty = [&](const Eigen::VectorXd& rows, Eigen::VectorXd& out) {
    out = weights;
    return weights.dot(rows);
  };
  Eigen::VectorXd rows;
  PenalizedTorque p;
  tool.penalize(objective, dt, 0.0, penalty, rows, p);
  EXPECT_LT((rows - c.value).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(p.penalty, weights.dot(c.value), 1e-12);
  const Eigen::VectorXd expected = c.jacobian.transpose() * weights;
  EXPECT_LT((p.gradient - expected).cwiseAbs().maxCoeff(),
            1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
  EXPECT_EQ(p.with_gradient, 2 * N - (2 * N + 1) / 3);  // the rows of nonzero weight
}

// Dense speeds and accelerations of `spline` at the times `t`.
void dense(const Robot& robot, const JointSpline& spline, const Eigen::VectorXd& t,
           Eigen::VectorXd& speed, Eigen::VectorXd& accel) {
  const Eigen::MatrixXd q = spline.evaluate(t, 0), qd = spline.evaluate(t, 1),
                        qdd = spline.evaluate(t, 2);
  speed.resize(t.size()), accel.resize(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Eigen::MatrixXd J = robot.jacobian(q.row(k).transpose());
    speed[k] = (J.topRows(3) * qd.row(k).transpose()).norm();
    accel[k] = tool_acceleration(J, qd.row(k).transpose(), qdd.row(k).transpose()).norm();
  }
}

// Random windows of random splines: the certified range never inside the one sampled at
// 10 kHz and at 100 kHz, and within its tolerance of it.
TEST(ToolSpeedRange, NeverInsideDenseSamplesOnRandomWindows) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.05, 0.15), f(0.0, 1.0);
  for (int trial = 0; trial < 32; ++trial) {
    const Robot robot = trial % 4 == 3 ? Robot::from_urdf(mixed_urdf, "base", "e") : Robot::ur5();
    const int N = 6 + trial % 9;
    Eigen::MatrixXd W = smooth_joint_path(N).leftCols(robot.dof());
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    const JointSpline spline(W, dt, trial % 2 ? 7 : 5);
    const double T = spline.duration();
    double t0 = f(rng) * T, t1 = f(rng) * T;
    if (t0 > t1) std::swap(t0, t1);
    const double tolerance = 1e-5;
    const ToolSpeedRange range = tool_speed_range(robot, spline, t0, t1, tolerance);
    for (double rate : {1e4, 1e5}) {
      const int M = std::max(2, static_cast<int>(std::ceil((t1 - t0) * rate)) + 1);
      Eigen::VectorXd speed, accel;
      dense(robot, spline, Eigen::VectorXd::LinSpaced(M, t0, t1), speed, accel);
      EXPECT_LE(range.minimum, speed.minCoeff()) << trial << " at " << rate;
      EXPECT_GE(range.maximum, speed.maxCoeff()) << trial << " at " << rate;
      // tight: within the tolerance of the extremes sampled or evaluated (a minimum where the
      // speed passes near zero is a kink the samples may step over)
      EXPECT_GE(range.minimum, std::min(speed.minCoeff(), range.attained_minimum) - 2 * tolerance)
          << trial;
      EXPECT_LE(range.maximum, std::max(speed.maxCoeff(), range.attained_maximum) + 2 * tolerance)
          << trial;
    }
    EXPECT_LE(range.minimum, range.attained_minimum);
    EXPECT_GE(range.maximum, range.attained_maximum);
  }
  const JointSpline spline(smooth_joint_path(6), Eigen::VectorXd::Constant(6, 0.2), 7);
  EXPECT_THROW(tool_speed_range(Robot::ur10(), spline, 0.5, 0.2, 1e-5), std::invalid_argument);
  EXPECT_THROW(tool_speed_range(Robot::ur10(), spline, 0.0, 5.0, 1e-5), std::invalid_argument);
  EXPECT_THROW(tool_speed_range(Robot::ur10(), spline, 0.0, 1.0, 0.0), std::invalid_argument);
}

TEST(ToolAccelerationBound, NeverBelowDenseSamplesAndTight) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.1, 0.4);
  for (int trial = 0; trial < 12; ++trial) {
    const Robot robot = trial % 3 == 2 ? Robot::from_urdf(mixed_urdf, "base", "e") : Robot::ur10();
    const int N = 6 + trial;
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    const JointSpline spline(smooth_joint_path(N).leftCols(robot.dof()), dt, trial % 2 ? 7 : 5);
    const ToolAccelerationBound bound = tool_acceleration_bound(robot, spline, 1e-3);
    Eigen::VectorXd speed, accel;
    dense(robot, spline, Eigen::VectorXd::LinSpaced(20000, 0.0, spline.duration()), speed, accel);
    EXPECT_GE(bound.certified, accel.maxCoeff()) << trial;
    EXPECT_LE(bound.certified, accel.maxCoeff() * (1.0 + 1.1e-3)) << trial;
    EXPECT_LE(bound.attained, accel.maxCoeff() * (1.0 + 1e-6)) << trial;
  }
}

}  // namespace
}  // namespace timejerk
