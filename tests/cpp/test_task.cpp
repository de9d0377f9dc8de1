// Task (waypoints by IK), the planner (optimize) and the trajectory check, in C++.
#include "test_support.hpp"

#include "timejerk/plan/check.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace timejerk;

const Task& paper() {
  static const Task task = Task::paper();
  return task;
}

TEST(Task, PaperWaypointsAreIkOfThePathPoses) {
  const Task& task = paper();
  ASSERT_EQ(task.waypoints().rows(), 101);
  ASSERT_EQ(task.waypoints().cols(), 6);
  for (int i = 0; i <= 100; ++i) {
    const Eigen::VectorXd q = task.waypoints().row(i).transpose();
    const Eigen::Matrix4d expected = task.path().pose(task.arc_lengths()[i]);
    EXPECT_LE((task.robot().fk(q) - expected).cwiseAbs().maxCoeff(), 1e-9) << "waypoint " << i;
    if (i > 0) {
      const Eigen::VectorXd previous = task.waypoints().row(i - 1).transpose();
      EXPECT_LT((q - previous).cwiseAbs().maxCoeff(), task.settings().max_joint_step);
    }
  }
  EXPECT_EQ(task.arc_lengths()[0], 0.0);
  EXPECT_EQ(task.arc_lengths()[100], task.path().length());
  // The waypoints sample the S-curve at the uniform times.
  for (int i = 1; i < 100; ++i)
    EXPECT_EQ(task.arc_lengths()[i], task.time_scale().evaluate(task.times()[i]).position);
}

TEST(Task, WithSettingsKeepsWaypointsUnlessTheSamplingChanges) {
  TaskSettings s = paper().settings();
  s.a = 1.0;
  s.b = 0.0;
  s.vmax = Eigen::VectorXd::Constant(6, 1.5);
  const Task reweighted = paper().with_settings(s);
  EXPECT_EQ(reweighted.waypoints(), paper().waypoints());
  EXPECT_EQ(reweighted.vmax(), Eigen::VectorXd::Constant(6, 1.5));
  const Evaluation e = reweighted.objective().evaluate(reweighted.uniform_dt());
  EXPECT_DOUBLE_EQ(e.fitness, e.total_time);
  s.intervals = 40;
  const Task coarse = paper().with_settings(s);
  EXPECT_EQ(coarse.waypoints().rows(), 41);
  EXPECT_EQ(coarse.waypoints().row(0), paper().waypoints().row(0));
  EXPECT_LE((coarse.waypoints().row(40) - paper().waypoints().row(100)).cwiseAbs().maxCoeff(),
            1e-9);
}

TEST(Task, BadSettingsNameTheField) {
  auto message = [](const TaskSettings& s) {
    return timejerk::testing::message_of([&] { paper().with_settings(s); });
  };
  TaskSettings s = paper().settings();
  s.intervals = 0;
  EXPECT_EQ(message(s), "intervals must be in [1, 100000], got 0");
  s = paper().settings();
  s.amax = Eigen::VectorXd::Constant(6, 2.0);
  s.amax[4] = 0.0;
  EXPECT_EQ(message(s), "amax[4] must be finite and > 0, got 0");
  s = paper().settings();
  s.max_joint_step = -0.1;
  EXPECT_EQ(message(s), "max_joint_step must be finite and > 0, got -0.1");
  // Weights are checked when the Task is made, not first by objective() (a Task that exists
  // has a valid objective).
  s = paper().settings();
  s.a = -1.0;
  EXPECT_EQ(message(s), "a must be >= 0, got -1");
  s = paper().settings();
  s.b = -0.5;
  EXPECT_EQ(timejerk::testing::message_of(
                [&] { Task(paper().robot(), paper().path(), paper().initial_configuration(), s); }),
            "b must be >= 0, got -0.5");
}

TEST(Task, JumpBetweenWaypointsIsUnreachable) {
  TaskSettings s;
  s.intervals = 5;
  s.max_joint_step = 0.01;
  const std::string what = timejerk::testing::message_of<UnreachableError>(
      [&] { Task(paper().robot(), paper().path(), paper().initial_configuration(), s); });
  EXPECT_NE(what.find("waypoint 1 of 0..5"), std::string::npos) << what;
  EXPECT_NE(what.find("(max_joint_step 0.01 rad)"), std::string::npos) << what;
}

TEST(Planner, UniformIsTheBaselineAndSwarmsBeatIt) {
  PlanOptions options;
  options.method = Method::uniform;
  const Result uniform = optimize(paper(), options);
  EXPECT_EQ(uniform.dt(), paper().uniform_dt());
  EXPECT_TRUE(uniform.evaluation.feasible);
  options.method = Method::hpso;
  options.swarm.particles = 20;
  options.swarm.iterations = 40;
  const Result hpso = optimize(paper(), options);
  EXPECT_TRUE(hpso.evaluation.feasible);
  EXPECT_LT(hpso.evaluation.fitness, uniform.evaluation.fitness);
  EXPECT_EQ(hpso.swarm.evaluations, 800);
  EXPECT_EQ(hpso.trajectory.dt(), hpso.dt());
}

TEST(Planner, ThreadCountDoesNotChangeTheResult) {
  PlanOptions options;
  options.method = Method::pso;
  options.swarm.particles = 16;
  options.swarm.iterations = 30;
  options.swarm.seed = 11;
  options.swarm.threads = 1;
  const Result serial = optimize(paper(), options);
  options.swarm.threads = 2;
  const Result parallel = optimize(paper(), options);
  EXPECT_EQ(serial.dt(), parallel.dt());
  EXPECT_EQ(serial.swarm.history, parallel.swarm.history);
  EXPECT_EQ(serial.swarm.mean_history, parallel.swarm.mean_history);
}

TEST(Trajectory, SamplesEndAtRestAndCheckAgreesWithTheObjective) {
  const Trajectory trajectory(paper(), paper().uniform_dt());
  const TrajectorySamples s = trajectory.sample(250.0);
  ASSERT_EQ(s.t.size(), 5001);  // 0, 4 ms, ..., 20 s
  EXPECT_EQ(s.t[5000], trajectory.duration());
  EXPECT_LE((s.q.row(5000) - paper().waypoints().row(100)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(s.qd.row(5000).cwiseAbs().maxCoeff(), 1e-12);
  const TrajectoryCheck check = check_trajectory(trajectory, 250.0);
  EXPECT_TRUE(check.within_limits);
  for (int j = 0; j < 6; ++j) {
    EXPECT_LE(check.sampled_max_acceleration[j], check.certified.max_acceleration[j]);
    EXPECT_GE(check.sampled_max_acceleration[j], 0.99 * check.certified.max_acceleration[j]);
  }
  EXPECT_GT(check.max_position_deviation, 0.0);
  EXPECT_LT(check.max_position_deviation, 1e-3);
  EXPECT_THROW(trajectory.sample(-1.0), std::invalid_argument);
}

// A 10 km path (a robot on a rail): beyond ~8 km an ulp of the arc length exceeds the search's
// 1e-12 m tolerance, and the golden-section search of the deviation never ended.
TEST(Trajectory, CheckEndsOnAVeryLongPath) {
  const Robot rail = Robot::from_urdf(R"(<robot name="rail"><link name="base"/><link name="cart"/>
    <joint name="x" type="prismatic"><parent link="base"/><child link="cart"/>
    <axis xyz="1 0 0"/><limit lower="-1e5" upper="1e5" velocity="1e4" effort="1"/></joint>
    </robot>)",
                                      "base", "cart");
  TaskSettings s;
  s.intervals = 1;
  s.max_joint_step = 2e4;
  s.vmax = Eigen::VectorXd::Constant(1, 1e4);
  s.amax = Eigen::VectorXd::Constant(1, 1e4);
  const Task task(rail, Path({Line(Eigen::Vector3d::Zero(), Eigen::Vector3d(1e4, 0, 0))}),
                  Eigen::VectorXd::Zero(1), s);
  const TrajectoryCheck check = check_trajectory(Trajectory(task, task.uniform_dt()), 1.0);
  EXPECT_LT(check.max_position_deviation, 1e-6);  // the cart moves exactly along the line
}

// A rate below 1e-6 / T: the grid is t = 0 alone and the end is appended (the end-on-grid test
// overwrote t = 0 with T, so sample(1e-9) was the end only).
TEST(Trajectory, TinyRatesKeepTheFirstSample) {
  const Trajectory trajectory(paper(), paper().uniform_dt());
  for (const double rate : {1e-9, 1e-20, 1e-300}) {
    const TrajectorySamples s = trajectory.sample(rate);
    ASSERT_EQ(s.t.size(), 2) << rate;
    EXPECT_EQ(s.t[0], 0.0);
    EXPECT_EQ(s.t[1], trajectory.duration());
  }
}

}  // namespace

// The one duplicate rule of joint paths: row 0, then every row beyond the tolerance (max norm)
// from the last row kept; a creep of steps each within it is kept once it adds up beyond it.
TEST(DistinctWaypoints, KeepsTheFirstOfEachRunAndAddsUpACreep) {
  Eigen::MatrixXd q(6, 2);
  q << 0.0, 0.0,  //
      0.0, 0.0,   // held
      0.6, 0.0,   // within 1 of row 0
      1.2, 0.0,   // beyond 1 of row 0 (the last kept): kept
      1.2, -0.5,  // within 1 of row 3
      1.2, -2.5;  // beyond
  const std::vector<Eigen::Index> keep = timejerk::distinct_waypoints(q, 1.0);
  EXPECT_EQ(keep, (std::vector<Eigen::Index>{0, 3, 5}));
  EXPECT_EQ(timejerk::distinct_waypoints(q, 0.0), (std::vector<Eigen::Index>{0, 2, 3, 4, 5}));
  EXPECT_TRUE(timejerk::distinct_waypoints(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_THROW(timejerk::distinct_waypoints(q, -1.0), timejerk::ArgumentError);
  EXPECT_THROW(timejerk::distinct_waypoints(q, std::nan("")), timejerk::ArgumentError);
}
