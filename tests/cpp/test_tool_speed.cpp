// The tool-speed rows (beyond the paper): their Jacobian against finite differences of the
// whole constraint, and the certified peak tool speed against dense samples.
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/objective/tool_speed_constraint.hpp"
#include "timejerk/plan/cartesian_deviation.hpp"
#include "timejerk/spline/spline.hpp"

#include "test_rows_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace timejerk {
namespace {

using testing::smooth_joint_path;

TEST(ToolSpeedConstraint, JacobianMatchesFiniteDifferencesOfTheWholeConstraint) {
  for (int degree : {5, 7}) {
    const int N = 12;
    const TimeJerkObjective objective(smooth_joint_path(N), Eigen::VectorXd::Constant(1, 3.0),
                                      Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9, 0.1,
                                      degree);
    const ToolSpeedConstraint tool(Robot::ur10(), 0.5, 9);
    std::mt19937 rng(degree);
    std::uniform_real_distribution<double> u(0.08, 0.2);
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    LimitConstraints c;
    tool.evaluate(objective, dt, 0.0, c);  // every row with its gradient
    ASSERT_EQ(c.with_gradient, N);
    // (the rows' peaks are polished to their local maxima: their motion with dt adds nothing)
    const int compared = testing::expect_rows_match_finite_differences(tool, objective, dt, c, 1e-4);
    EXPECT_GT(compared, N * N * 9 / 10);
  }
  EXPECT_THROW(ToolSpeedConstraint(Robot::ur10(), -1.0), std::invalid_argument);
  EXPECT_THROW(ToolSpeedConstraint(Robot::ur10(), 0.1, 1), std::invalid_argument);
}

// A process band: the lower rows (1 - min / limit) and the band's upper rows against finite
// differences, and their values against dense samples of the speed.
TEST(ToolSpeedConstraint, ProcessBandRowsMatchFiniteDifferencesAndDenseSamples) {
  const int N = 12;
  const Eigen::MatrixXd W = smooth_joint_path(N);
  const TimeJerkObjective objective(W, Eigen::VectorXd::Constant(1, 3.0),
                                    Eigen::VectorXd::Constant(1, 10.0), std::nullopt, 0.9, 0.1, 7);
  ProcessBand band;
  band.segment = 1, band.first = 4, band.last = 7, band.speed = 0.6;
  const ToolSpeedConstraint tool(Robot::ur10(), std::numeric_limits<double>::infinity(), 9, {band});
  ASSERT_EQ(tool.rows(N), N + 4);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.08, 0.2);
  Eigen::VectorXd dt(N);
  for (int i = 0; i < N; ++i) dt[i] = u(rng);
  LimitConstraints c;
  tool.evaluate(objective, dt, 0.0, c);
  ASSERT_EQ(c.value.size(), N + 4);
  EXPECT_EQ(c.with_gradient, 8);  // the band's upper and lower rows (no free limit elsewhere)
  // the values: dense samples of the speed on each band interval
  const JointSpline spline(W, dt, 7);
  const Robot robot = Robot::ur10();
  double t0 = 0.0;
  for (int j = 0; j < band.first; ++j) t0 += dt[j];
  for (int j = band.first; j <= band.last; ++j) {
    double lo = 1e300, hi = 0.0;
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(2001, t0, t0 + dt[j]);
    const Eigen::MatrixXd q = spline.evaluate(t, 0), qd = spline.evaluate(t, 1);
    for (Eigen::Index k = 0; k < t.size(); ++k) {
      const Eigen::VectorXd at = q.row(k).transpose(), rate = qd.row(k).transpose();
      const double v = (robot.jacobian(at).topRows(3) * rate).norm();
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const double upper = (1 + kProcessRipple - kProcessMargin) * band.speed;
    const double lower = (1 - kProcessRipple + kProcessMargin) * band.speed;
    EXPECT_NEAR(c.value[j], hi / upper - 1.0, 1e-6) << "interval " << j;
    EXPECT_NEAR(c.value[N + j - band.first], 1.0 - lo / lower, 1e-6) << "interval " << j;
    t0 += dt[j];
  }
  for (int j = 0; j < N; ++j)
    if (j < band.first || j > band.last) EXPECT_EQ(c.value[j], -1.0);  // no limit there
  // rows at -1 have no limit there
  const int compared = testing::expect_rows_match_finite_differences(tool, objective, dt, c, 1e-4, -1.0);
  EXPECT_GT(compared, 8 * N * 8 / 10);
  band.first = 10, band.last = 12;  // beyond the objective's intervals
  const ToolSpeedConstraint outside(Robot::ur10(), 1.0, 9, {band});
  EXPECT_THROW(outside.evaluate(objective, dt, 0.0, c), std::invalid_argument);
}

TEST(ToolSpeedBound, NeverBelowDenseSamplesAndTight) {
  const Robot robot = Robot::ur10();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    const int N = 6 + trial;
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    const JointSpline spline(smooth_joint_path(N), dt, trial % 2 ? 7 : 5);
    const ToolSpeedBound bound = tool_speed_bound(robot, spline, 1e-3);
    double dense = 0.0;
    const int samples = 20000;
    Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(samples, 0.0, spline.duration());
    const Eigen::MatrixXd q = spline.evaluate(t, 0), qd = spline.evaluate(t, 1);
    for (int k = 0; k < samples; ++k)
      dense = std::max(dense, (robot.jacobian(q.row(k).transpose()).topRows(3) *
                               qd.row(k).transpose()).norm());
    EXPECT_GE(bound.certified, dense) << trial;
    EXPECT_LE(bound.certified, dense * (1.0 + 1.1e-3)) << trial;
    EXPECT_LE(bound.attained, dense * (1.0 + 1e-6)) << trial;
  }
}

}  // namespace
}  // namespace timejerk
