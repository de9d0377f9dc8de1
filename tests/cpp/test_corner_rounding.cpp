// Corner rounding (plan/corner_rounding.hpp): a joint path with automatic knots at path
// tolerance > 0 passes corners without stopping, faster than the stop at every corner, with
// the certified deviation within the tolerance, every waypoint passed and the limits certified.
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/corner_rounding.hpp"
#include "timejerk/plan/path_deviation.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace timejerk;

// 3 joints: corners, a reversal and a collinear waypoint (row 1)
Eigen::MatrixXd polyline() {
  Eigen::MatrixXd W(7, 3);
  W << 0.0, 0.0, 0.0, 0.8, 0.2, -0.3, 1.2, 0.3, -0.45, 1.2, 1.0, 0.1, 0.2, 0.4, 0.4, 0.9, 0.5,
      0.4, 0.1, 0.5, 0.4;
  return W;
}

Task corner_task(double tolerance, double b = 0.0) {
  TaskSettings s;
  s.vmax = Eigen::Vector3d(1.5, 1.0, 2.0);
  s.amax = Eigen::Vector3d(4.0, 3.0, 5.0);
  s.jmax = Eigen::Vector3d(40.0, 30.0, 60.0);
  s.a = 1.0;
  s.b = b;
  s.max_joint_step = 10.0;
  s.path_tolerance = tolerance;
  return Task::from_joint_path(polyline(), std::nullopt, s, {}, std::nullopt, std::nullopt, {},
                               {}, KnotPlacement::automatic);
}

TEST(CornerRounding, PassesCornersWithinTheCertifiedTolerance) {
  const Task stop_task = corner_task(0.0);
  const Result stop = optimize(stop_task);
  ASSERT_TRUE(stop.evaluation.feasible);
  ASSERT_TRUE(stop.trajectory.task().corner_choice());
  EXPECT_TRUE(stop.trajectory.task().corner_choice()->flowing.empty());
  for (double tolerance : {0.004, 0.01}) {
    const Task task = corner_task(tolerance);
    EXPECT_EQ(task.corners(), (std::vector<int>{2, 3, 4, 5}));
    EXPECT_FALSE(task.corner_choice());
    EXPECT_TRUE(chooses_corners(task));
    const Result r = optimize(task);
    ASSERT_TRUE(r.evaluation.feasible);
    const Task& chosen = r.trajectory.task();
    ASSERT_TRUE(chosen.corner_choice());
    EXPECT_FALSE(chosen.corner_choice()->flowing.empty());
    EXPECT_LT(r.evaluation.total_time, stop.evaluation.total_time);
    const PathDeviation d = path_deviation(r.trajectory.spline(), chosen.waypoint_indices());
    EXPECT_LE(d.max_deviation, tolerance);
    const TrajectoryCheck c = check_trajectory(r.trajectory, 1000.0);
    EXPECT_TRUE(c.within_limits);
    EXPECT_TRUE(c.within_path_tolerance);
    const std::vector<int> idx = chosen.waypoint_indices();
    const Eigen::VectorXd t = r.trajectory.times();
    Eigen::VectorXd at(static_cast<Eigen::Index>(idx.size()));
    for (std::size_t i = 0; i < idx.size(); ++i) at[static_cast<Eigen::Index>(i)] = t[idx[i]];
    const Eigen::MatrixXd q = r.trajectory.spline().evaluate(at);  // (M, n)
    EXPECT_LE((q - polyline()).cwiseAbs().maxCoeff(), 1e-9);
    // the choice is the plan's: planned again (or replayed by with_corners), the same dt
    const Result again = optimize(chosen);
    EXPECT_EQ(again.dt(), r.dt());
    const Result replay = optimize(task.with_corners(*chosen.corner_choice()));
    EXPECT_EQ(replay.dt(), r.dt());
  }
}

TEST(CornerRounding, ToleranceZeroRestsAtEveryCorner) {
  const Result stop = optimize(corner_task(0.0, 0.1));  // with the jerk term: the optimiser
  ASSERT_TRUE(stop.evaluation.feasible);
  EXPECT_LE(path_deviation(stop.trajectory.spline(), stop.trajectory.task().waypoint_indices())
                .max_deviation,
            kPathToleranceRounding);
}

TEST(CornerRounding, WithCornersNamesABadChoice) {
  const Task task = corner_task(0.01);
  EXPECT_THROW(task.with_corners({{1}, {}}), std::invalid_argument);     // collinear: no corner
  EXPECT_THROW(task.with_corners({{4, 3}, {}}), std::invalid_argument);  // not increasing
  EXPECT_THROW(task.with_corners({{3}, {0.1}}), std::invalid_argument);  // not M offsets
  PlanOptions start;
  start.start = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(optimize(task, start), std::invalid_argument);
}

}  // namespace
