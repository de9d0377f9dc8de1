// The knot layout of a joint path (knot_layout.hpp) and Task::from_joint_path with
// KnotPlacement::automatic: straight stretches, each timed alone near its time optimum (the
// closed-form / S-curve optimum of the line), rests at the corners, waypoints exact.
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/spline/spline.hpp"
#include "timejerk/task/knot_layout.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

using namespace timejerk;

// A corner between two straight stretches; rows 1 and 3 collinear, at fractions whose rounding
// tilts the segments by ~1e-16 rad.
Eigen::MatrixXd polyline() {
  Eigen::MatrixXd W(5, 3);
  const Eigen::RowVector3d a(0.1, -0.2, 0.3), b(0.9, 0.15, -0.45), c(0.4, 1.1, 0.2);
  W << a, a + 0.37 * (b - a), b, b + 0.81 * (c - b), c;
  return W;
}

const Eigen::Vector3d kVmax(1.5, 1.0, 2.0), kAmax(4.0, 3.0, 5.0), kJmax(40.0, 30.0, 60.0);

TEST(KnotLayout, StraightStretchesSeeCollinearRowsThroughRoundingAndTurnsAboveTheAngle) {
  const auto stretches = straight_stretches(polyline());
  ASSERT_EQ(stretches.size(), 2u);
  EXPECT_EQ(stretches[0], std::make_pair(0, 2));
  EXPECT_EQ(stretches[1], std::make_pair(2, 4));
  Eigen::MatrixXd bent = polyline();
  bent(1, 2) += 1e-7;  // ~2e-7 rad: a corner
  EXPECT_EQ(straight_stretches(bent).size(), 3u);
  Eigen::MatrixXd back(3, 1);
  back << 0.0, 1.0, 0.5;  // a reversal ends a stretch
  EXPECT_EQ(straight_stretches(back).size(), 2u);
}

TEST(KnotLayout, LineLimitsAndTheOptimumOfTheLine) {
  const Eigen::Vector3d d(0.5, -2.0, 0.0);
  const LineLimits lim = line_limits(d, kVmax, kAmax, kJmax);
  EXPECT_DOUBLE_EQ(lim.v, std::min(1.5 / 0.5, 1.0 / 2.0));
  EXPECT_DOUBLE_EQ(lim.a, std::min(4.0 / 0.5, 3.0 / 2.0));
  EXPECT_DOUBLE_EQ(*lim.j, std::min(40.0 / 0.5, 30.0 / 2.0));
  EXPECT_THROW(line_limits(Eigen::Vector3d::Zero(), kVmax, kAmax, kJmax), std::invalid_argument);
  // bang-bang: triangular below v^2 / a, trapezoidal above
  EXPECT_DOUBLE_EQ(optimal_duration(0.1, {1.0, 2.0, std::nullopt}), 2.0 * std::sqrt(0.05));
  EXPECT_DOUBLE_EQ(optimal_duration(2.0, {1.0, 2.0, std::nullopt}), 2.0 + 0.5);
}

TEST(KnotLayout, RestLayoutPassesTheWaypointsWithinTheLimitsNearTheOptimum) {
  const Eigen::MatrixXd W = polyline();
  const KnotLayout lay = rest_layout(W, kVmax, kAmax, kJmax, 7);
  ASSERT_EQ(lay.waypoint_indices.size(), 5u);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(lay.knots.row(lay.waypoint_indices[static_cast<std::size_t>(i)]), W.row(i));
  const auto K = lay.knots.rows();
  for (Eigen::Index k = 0; k < K; ++k) {
    const bool corner = k == 0 || k == K - 1 || k == lay.waypoint_indices[2];
    EXPECT_EQ(lay.rest[static_cast<std::size_t>(k)] != 0, corner) << k;
  }
  const Eigen::VectorXd dt = lay.times.tail(K - 1) - lay.times.head(K - 1);
  ASSERT_GT(dt.minCoeff(), 0.0);
  const JointSpline spline(lay.knots, dt, 7, lay.rest);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LE(spline.max_abs(1)[j], kVmax[j] * (1 + 1e-4));
    EXPECT_LE(spline.max_abs(2)[j], kAmax[j] * (1 + 1e-4));
    EXPECT_LE(spline.max_abs(3)[j], kJmax[j] * (1 + 1e-4));
  }
  double optimum = 0.0;
  for (const auto& [first, last] : straight_stretches(W)) {
    const Eigen::VectorXd d = (W.row(last) - W.row(first)).transpose();
    optimum += optimal_duration(1.0, line_limits(d, kVmax, kAmax, kJmax));
  }
  EXPECT_GT(lay.times[K - 1], optimum * (1 - 1e-6));
  EXPECT_LT(lay.times[K - 1], optimum * 1.02);
}

TEST(KnotLayout, StretchLayoutSharesTheBudgetAndConfinesFlowingCorners) {
  const Eigen::MatrixXd W = polyline();
  const KnotLayout rest = stretch_layout(W, kVmax, kAmax, kJmax);
  // two groups (the corner rests) of kKnotsPerStretch intervals; row 1 replaces a profile knot
  // near it or adds one
  const auto K = rest.knots.rows();
  EXPECT_GE(K - 1, 2 * kKnotsPerStretch);
  EXPECT_LE(K - 1, 2 * kKnotsPerStretch + 2);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(rest.knots.row(rest.waypoint_indices[static_cast<std::size_t>(i)]), W.row(i));
  EXPECT_TRUE(rest.rest[static_cast<std::size_t>(rest.waypoint_indices[2])]);
  double optimum = 0.0;  // the baseline times are the stretches' optima
  for (const auto& [first, last] : straight_stretches(W))
    optimum += optimal_duration(
        1.0, line_limits((W.row(last) - W.row(first)).transpose(), kVmax, kAmax, kJmax));
  EXPECT_NEAR(rest.times[K - 1], optimum, 1e-12 * optimum);
  // flowing at the corner: one group shares the budget, and two knots 0.002 rad from it (the
  // profile knots next to it are 0.0098 and 0.0064 rad away, more than 3x that)
  std::vector<double> offset(5, 0.0);
  offset[2] = 0.002;
  const KnotLayout flow = stretch_layout(W, kVmax, kAmax, kJmax, kKnotsPerStretch, {2}, offset);
  const int c = flow.waypoint_indices[2];
  EXPECT_FALSE(flow.rest[static_cast<std::size_t>(c)]);
  EXPECT_NEAR((flow.knots.row(c - 1) - W.row(2)).norm(), 0.002, 1e-12);
  EXPECT_NEAR((flow.knots.row(c + 1) - W.row(2)).norm(), 0.002, 1e-12);
  EXPECT_LE(flow.knots.rows() - 1, kKnotsPerStretch + 1 + 2 + 1);
  EXPECT_THROW(stretch_layout(W, kVmax, kAmax, kJmax, 0), std::invalid_argument);
}

TaskSettings settings() {
  TaskSettings s;
  s.vmax = kVmax;
  s.amax = kAmax;
  s.jmax = kJmax;
  s.a = 1.0;
  s.b = 0.0;
  s.max_joint_step = std::numeric_limits<double>::infinity();
  return s;
}

TEST(KnotLayout, TaskFromJointPathLaysTheKnotsOutAndRecordsThePathTolerance) {
  const Eigen::MatrixXd W = polyline();
  const Task task = Task::from_joint_path(W, std::nullopt, settings(), {}, std::nullopt,
                                          std::nullopt, {}, {}, KnotPlacement::automatic);
  EXPECT_EQ(task.knots(), KnotPlacement::automatic);
  ASSERT_TRUE(task.settings().path_tolerance.has_value());
  EXPECT_EQ(*task.settings().path_tolerance, kDefaultPathTolerance);
  EXPECT_GT(task.settings().intervals, 300);
  const Result r = optimize(task, PlanOptions{Method::uniform});
  const TrajectoryCheck c = check_trajectory(r.trajectory);
  EXPECT_TRUE(c.within_limits);
  EXPECT_TRUE(c.within_path_tolerance);
  EXPECT_LE(c.max_joint_deviation, kPathToleranceRounding);
  const Task plain = Task::from_joint_path(W, std::nullopt, settings());
  EXPECT_EQ(plain.settings().intervals, 4);
  EXPECT_FALSE(plain.settings().path_tolerance.has_value());
  try {
    Task::from_joint_path(W, std::nullopt, settings(), {}, std::nullopt,
                          Eigen::VectorXd::LinSpaced(5, 0.0, 1.0), {}, {},
                          KnotPlacement::automatic);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("times"), std::string::npos) << e.what();
  }
  TaskSettings bad = settings();
  bad.path_tolerance = -1.0;
  EXPECT_THROW(Task::from_joint_path(W, std::nullopt, bad), std::invalid_argument);
}

}  // namespace
