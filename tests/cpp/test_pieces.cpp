// The certified-range kernel (spline/pieces.hpp) against dense evaluation, and the position
// limits of a task in its trajectory's check (one verdict).
#include "timejerk/common/errors.hpp"
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/spline/pieces.hpp"
#include "timejerk/spline/spline.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace timejerk;

TEST(Pieces, RangeAndMaxAbsBoundDenseSamplesWithinTheTolerance) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int n_coef = 1; n_coef <= kBernsteinStride; ++n_coef) {
    const int count = 200, groups_n = 7;
    std::vector<double> c(static_cast<std::size_t>(count) * n_coef);
    std::vector<int> groups(count);
    for (auto& v : c) v = normal(rng);
    for (int k = 0; k < count; ++k) groups[k] = k % groups_n;
    const auto range = certified_range(c.data(), count, n_coef, groups.data(), groups_n);
    const auto peak = certified_max_abs(c.data(), count, n_coef, groups.data(), groups_n);
    for (int g = 0; g < groups_n; ++g) {
      double lo = INFINITY, hi = -INFINITY, cmin = INFINITY, cmax = -INFINITY;
      for (int k = g; k < count; k += groups_n) {
        const double* p = c.data() + static_cast<std::size_t>(k) * n_coef;
        for (int i = 0; i < n_coef; ++i) cmin = std::min(cmin, p[i]), cmax = std::max(cmax, p[i]);
        for (int s = 0; s <= 2000; ++s) {
          const double v = bernstein_value(p, n_coef, s / 2000.0);
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
      }
      const double span = cmax - cmin;
      EXPECT_LE(range[g].lowest, lo);
      EXPECT_GE(range[g].highest, hi);
      EXPECT_GE(range[g].lowest, lo - 2 * kCertifiedRelativeTolerance * span - 1e-12);
      EXPECT_LE(range[g].highest, hi + 2 * kCertifiedRelativeTolerance * span + 1e-12);
      const double abs_max = std::max(std::abs(lo), std::abs(hi));
      EXPECT_GE(peak[g].bound, abs_max);
      EXPECT_LE(peak[g].bound, abs_max * (1 + 2 * kCertifiedRelativeTolerance) + 1e-12);
    }
  }
}

TEST(Pieces, HermiteMatchesTheEndDerivatives) {
  // p(t) = 1 + 2 t - t^2 + 0.5 t^5 on [0, h]: its quintic Hermite data reproduce it.
  const double h = 0.7;
  auto p = [](double t, int d) {
    switch (d) {
      case 0: return 1 + 2 * t - t * t + 0.5 * std::pow(t, 5);
      case 1: return 2 - 2 * t + 2.5 * std::pow(t, 4);
      default: return -2 + 10 * std::pow(t, 3);
    }
  };
  Eigen::MatrixXd start(1, 3), end(1, 3);
  for (int d = 0; d < 3; ++d) start(0, d) = p(0, d), end(0, d) = p(h, d);
  const Eigen::MatrixXd b = hermite_bernstein(Eigen::VectorXd::Constant(1, h), start, end);
  ASSERT_EQ(b.cols(), 6);
  for (int s = 0; s <= 10; ++s)
    EXPECT_NEAR(bernstein_value(b.data(), 6, s / 10.0), p(h * s / 10.0, 0), 1e-12);
  EXPECT_THROW(hermite_bernstein(Eigen::VectorXd::Constant(1, 0.0), start, end), ArgumentError);
}

TEST(Pieces, TheCheckCoversTheTasksPositionLimits) {
  Eigen::MatrixXd q(4, 1);
  q << 0.0, 1.0, 0.2, 0.0;  // the spline overshoots 1 between the waypoints
  TaskSettings s;
  s.vmax = Eigen::VectorXd::Constant(1, 1.0);
  s.amax = Eigen::VectorXd::Constant(1, 2.0);
  s.max_joint_step = kJointPathMaxJointStep;
  const Task free = Task::from_joint_path(q, std::nullopt, s);
  PlanOptions uniform;
  uniform.method = Method::uniform;
  const Result r = optimize(free, uniform);
  const TrajectoryCheck c = check_trajectory(r.trajectory);
  EXPECT_TRUE(c.within_limits && c.within_position_limits);
  const double highest = c.position_range(0, 1);
  EXPECT_GT(highest, 1.0);
  s.position_limits = Eigen::MatrixX2d(1, 2);
  *s.position_limits << -1.0, 0.5 * (1.0 + highest);
  const Task limited = Task::from_joint_path(q, std::nullopt, s);
  EXPECT_EQ(limited.position_limits()(0, 1), 0.5 * (1.0 + highest));
  const TrajectoryCheck d = check_trajectory(optimize(limited, uniform).trajectory);
  EXPECT_FALSE(d.within_position_limits);
  EXPECT_FALSE(d.within_limits);
  *s.position_limits << -1.0, 0.9;  // a waypoint outside: the task is refused
  EXPECT_THROW(Task::from_joint_path(q, std::nullopt, s), ArgumentError);
  *s.position_limits << 1.0, -1.0;
  EXPECT_THROW(Task::from_joint_path(q, std::nullopt, s), ArgumentError);
}

}  // namespace
