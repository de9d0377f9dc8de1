// free_motion: the 1-DoF time-optimal durations against closed forms, and the smoothed
// motion's knots (its ends, its times, its length beside the profiles). The comparison with
// Ruckig on 1000 random states is in test_free_splice.py.
#include "timejerk/plan/free_motion.hpp"

#include "timejerk/common/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using timejerk::free_motion;
using timejerk::time_optimal_duration;

TEST(FreeMotion, RestToRestWithEveryLimitReached) {
  // jerk to A, hold, jerk to 0 (V reached), cruise, the mirror: T = d/V + V/A + A/J
  EXPECT_NEAR(time_optimal_duration(0.0, 0.0, 0.0, 3.0, 1.0, 2.0, 10.0), 3.0 + 0.5 + 0.2, 1e-9);
  EXPECT_NEAR(time_optimal_duration(1.0, 0.0, 0.0, -2.0, 1.0, 2.0, 10.0), 3.7, 1e-9);
}

TEST(FreeMotion, ShortRestToRestIsFourJerkPhases) {
  // +J, -J, -J, +J of t1 each: d = 2 J t1^3 (neither A nor V reached)
  const double d = 0.01, J = 10.0, t1 = std::cbrt(d / (2.0 * J));
  EXPECT_NEAR(time_optimal_duration(0.0, 0.0, 0.0, d, 1.0, 2.0, J), 4.0 * t1, 1e-9);
}

TEST(FreeMotion, CruisingAtVmaxBrakesAtTheLastMoment) {
  // from V toward a far target: cruise, then the braking S-curve (V/A + A/J long, covering
  // V (V/A + A/J) / 2)
  const double V = 1.0, A = 2.0, J = 10.0, d = 3.0, brake = V / A + A / J;
  EXPECT_NEAR(time_optimal_duration(0.0, V, 0.0, d, V, A, J), (d - V * brake / 2.0) / V + brake,
              1e-9);
}

TEST(FreeMotion, KnotsRunFromTheStateToTheTarget) {
  Eigen::MatrixXd state(4, 2);
  state << 0.0, 0.1, 0.3, -0.2, 0.5, 0.1, 1.0, -2.0;
  const Eigen::VectorXd target = Eigen::Vector2d(1.0, -1.0);
  const Eigen::VectorXd v = Eigen::Vector2d::Constant(1.0), a = Eigen::Vector2d::Constant(2.0),
                        j = Eigen::Vector2d::Constant(10.0);
  const auto m = free_motion(state, target, v, a, j, 7);
  ASSERT_EQ(m.knots.rows(), m.times.size());
  EXPECT_EQ(m.times[0], 0.0);
  EXPECT_DOUBLE_EQ(m.duration, m.times[m.times.size() - 1]);
  for (Eigen::Index i = 1; i < m.times.size(); ++i) EXPECT_GT(m.times[i], m.times[i - 1]);
  EXPECT_EQ(m.knots.row(0), state.row(0));
  EXPECT_EQ(m.knots.row(m.knots.rows() - 1), target.transpose());
  // no faster than the slowest joint's optimum; at most two kernel widths slower (the profile
  // starts from the state about half a width ahead, and the smoothing adds one width)
  EXPECT_GE(m.duration, m.joint_durations.maxCoeff() * (1.0 - 1e-9));
  EXPECT_LE(m.duration, m.joint_durations.maxCoeff() + 2.0 * m.kernel_width);
  EXPECT_LT(m.kernel_width, 0.01 * m.duration);
  const auto again = free_motion(state, target, v, a, j, 7);
  EXPECT_EQ(again.knots, m.knots);  // deterministic
  EXPECT_THROW(free_motion(state, target, v, a, j, 6), timejerk::ArgumentError);
  EXPECT_THROW(free_motion(state.topRows(3), target, v, a, j, 7), timejerk::ArgumentError);
}

}  // namespace
