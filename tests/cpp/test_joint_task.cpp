// Joint-space tasks (Task::from_joint_path): given waypoints, no path, the S-curve baseline.
#include "timejerk/plan/check.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/kinematics/robot.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

using namespace timejerk;

Eigen::MatrixXd arc_path(int m) {
  Eigen::MatrixXd q(m, 3);
  for (int i = 0; i < m; ++i) {
    const double s = static_cast<double>(i) / (m - 1);
    q.row(i) << std::sin(2 * s), s * s, 0.3 * std::cos(3 * s);
  }
  return q;
}

TaskSettings limits() {
  TaskSettings s;
  s.vmax = Eigen::VectorXd::Constant(1, 1.0);
  s.amax = Eigen::VectorXd::Constant(1, 2.0);
  return s;
}

TEST(JointTask, HasNoPathAndItsBaselineIsTheShortestWithinTheLimits) {
  const Task task = Task::from_joint_path(arc_path(200), std::nullopt, limits());
  EXPECT_FALSE(task.has_path());
  EXPECT_FALSE(task.has_robot());
  EXPECT_THROW(task.path(), std::logic_error);
  EXPECT_EQ(task.dof(), 3);
  EXPECT_EQ(task.settings().intervals, 199);
  EXPECT_EQ(task.joint_names()[2], "joint_3");
  const Eigen::VectorXd dt = task.uniform_dt();
  EXPECT_NEAR(dt.sum(), task.settings().duration, 1e-12);
  // S-curve shaped: the first and last intervals are the longest (slow start and end)
  EXPECT_GT(dt[0], 5 * dt[100]);
  EXPECT_GT(dt[198], 5 * dt[100]);
  const Evaluation e = task.objective().evaluate(dt);
  EXPECT_TRUE(e.feasible);
  const double ratio = std::max(e.max_velocity.maxCoeff() / 1.0, e.max_acceleration.maxCoeff() / 2.0);
  EXPECT_GT(ratio, 1 - 1e-3);
  // a slower limit stretches the baseline; a fixed duration stays
  TaskSettings slower = task.settings();
  slower.vmax = Eigen::VectorXd::Constant(1, 0.1);
  slower.amax = Eigen::VectorXd::Constant(1, 0.02);
  EXPECT_NEAR(task.with_settings(slower).settings().duration, 10 * task.settings().duration,
              1e-3 * task.settings().duration);
  const Task fixed = Task::from_joint_path(arc_path(200), std::nullopt, limits(), {}, 30.0);
  TaskSettings fixed_slower = fixed.settings();
  fixed_slower.vmax = slower.vmax;
  EXPECT_EQ(fixed.with_settings(fixed_slower).settings().duration, 30.0);
}

TEST(JointTask, ChecksTheWaypointsAgainstTheRobot) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(3, 6);
  q(1, 2) = 0.1;
  q(2, 2) = 3.5;
  TaskSettings s = limits();
  s.max_joint_step = 10.0;
  try {
    Task::from_joint_path(q, Robot::ur10(), s);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints[2, 2] (waypoint 2, joint 3 elbow_joint) at 3.5 rad"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Task::from_joint_path(Eigen::MatrixXd::Zero(1, 6), std::nullopt, s),
               std::invalid_argument);
  EXPECT_THROW(Task::from_joint_path(q.leftCols(5), Robot::ur10(), s), std::invalid_argument);
  q(2, 2) = 0.2;
  const Task task = Task::from_joint_path(q, Robot::ur10(), s);
  EXPECT_EQ(task.joint_names(), Robot::ur10().joint_names());
  const Result r = optimize(task, PlanOptions{Method::uniform});
  const TrajectoryCheck c = check_trajectory(r.trajectory);
  EXPECT_TRUE(c.within_limits);
  EXPECT_EQ(c.max_position_deviation, 0.0);
}

TEST(JointTask, MergesHeldWaypointsAndNeedsTwoDistinct) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(5, 2);
  q.bottomRows(2).setConstant(0.1);  // rows 0-2 held, rows 3-4 held
  const Task task = Task::from_joint_path(q, std::nullopt, limits());
  EXPECT_EQ(task.settings().intervals, 1);
  EXPECT_EQ(task.waypoints().rows(), 2);
  EXPECT_EQ(task.waypoints()(1, 0), 0.1);
  EXPECT_THROW(Task::from_joint_path(Eigen::MatrixXd::Zero(3, 2), std::nullopt, limits()),
               std::invalid_argument);
}

}  // namespace
