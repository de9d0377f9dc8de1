// The structured errors: ArgumentError keeps its parts, junction and unreachable errors their
// 0-based indices; the one Method enum and the options' validation at the entry points.
#include "timejerk/common/errors.hpp"
#include "timejerk/path/path.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/optimize/swarm.hpp"
#include "timejerk/task/task.hpp"
#include "timejerk/common/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace timejerk;
using Eigen::Vector3d;

template <typename E, typename F>
E caught(F f) {
  try {
    f();
  } catch (const E& e) {
    return e;
  }
  ADD_FAILURE() << "no exception";
  throw std::logic_error("unreachable");
}

TEST(ArgumentError, KeepsArgumentElementAndReason) {
  Eigen::Vector3d v(1.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  const auto e = caught<ArgumentError>([&] { require_finite(v, "Line: start"); });
  EXPECT_EQ(std::string(e.what()), "Line: start[1] must be finite, got nan");
  EXPECT_EQ(e.argument(), "start");
  EXPECT_EQ(e.element(), "[1]");
  EXPECT_EQ(e.reason(), "must be finite, got nan");
  EXPECT_EQ(e.segment(), -1);
  const auto coincide = caught<ArgumentError>([] { Line(Vector3d::UnitX(), Vector3d::UnitX()); });
  EXPECT_EQ(coincide.argument(), "end");
}

TEST(ArgumentError, JunctionsNameTheLaterSegment) {
  const auto e = caught<ArgumentError>([] {
    Path({Line(Vector3d(0, 0, 0), Vector3d(1, 0, 0)), Line(Vector3d(1, 1e-3, 0), Vector3d(2, 0, 0))});
  });
  EXPECT_EQ(e.segment(), 1);
  EXPECT_EQ(e.argument(), "start");
}

TEST(UnreachableError, CarriesWaypointJointAndSegment) {
  const Robot robot = Robot::ur10();
  const Eigen::Quaterniond down(0.0, 1.0, 0.0, 0.0);  // (w, x, y, z): tool down
  const Path path({Line(Vector3d(0.5, -0.3, 0.2), Vector3d(0.5, 0.3, 0.2), down),
                   Line(Vector3d(0.5, 0.3, 0.2), Vector3d(0.5, 3.0, 0.2), down)});
  const Eigen::VectorXd q0 = robot.ik(path.pose(0.0)).row(0).transpose();
  TaskSettings settings;
  settings.intervals = 40;
  const auto e = caught<UnreachableError>([&] { Task(robot, path, q0, settings); });
  EXPECT_EQ(e.segment, 1);
  EXPECT_GT(e.waypoint, 0);
  EXPECT_LE(e.waypoint, 40);
}

TEST(Method, OneEnumForPlannerAndSwarm) {
  EXPECT_EQ(to_string(Method::uniform), "uniform");
  SwarmOptions o;
  o.method = Method::uniform;  // a plan method, not a swarm method
  const auto e = caught<ArgumentError>([&] { ParticleSwarm swarm(o); });
  EXPECT_EQ(e.argument(), "method");
  PlanOptions plan;
  plan.method = Method::uniform;
  plan.swarm.method = Method::uniform;
  EXPECT_NO_THROW(validate(plan));  // uniform runs no swarm
  plan.method = Method::hpso;
  plan.swarm.particles = 2;  // fewer than the 4 subgroups
  EXPECT_EQ(caught<ArgumentError>([&] { validate(plan); }).argument(), "subgroups");
}

}  // namespace
