// sqp_minimize: certified feasibility of the result, never worse than a feasible start,
// determinism, an infeasible start driven to feasibility, every NLopt algorithm, and option
// validation. (SciPy SLSQP agreement is tested in tests/python/test_sqp.py.)
#include "test_spline_support.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/plan/check.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/plan/planner.hpp"
#include "timejerk/optimize/sqp.hpp"
#include "timejerk/task/task.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using timejerk::SqpAlgorithm;
using timejerk::SqpOptions;
using timejerk::SqpStatus;
using timejerk::TimeJerkObjective;

TimeJerkObjective small_problem(int N = 12, double a = 0.9, double b = 0.1) {
  return TimeJerkObjective(timejerk::testing::synthetic_waypoints(N, 3),
                           Eigen::VectorXd::Constant(3, 1.0), Eigen::VectorXd::Constant(3, 2.0),
                           std::nullopt, a, b, 7);
}

TEST(Sqp, ImprovesAFeasibleStartAndStaysCertifiedFeasible) {
  const TimeJerkObjective objective = small_problem();
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 2.5);  // slow: feasible
  const auto e0 = objective.evaluate(start);
  ASSERT_TRUE(e0.feasible);
  for (SqpAlgorithm algorithm : {SqpAlgorithm::slsqp, SqpAlgorithm::mma, SqpAlgorithm::ccsaq,
                                 SqpAlgorithm::auglag_lbfgs}) {
    SqpOptions options;
    options.algorithm = algorithm;
    options.max_evaluations = 400;
    const auto r = timejerk::sqp_minimize(objective, start, options);
    ASSERT_TRUE(r.feasible) << r.message;
    EXPECT_NE(r.status, SqpStatus::infeasible);
    EXPECT_LE(r.evaluation.fitness, e0.fitness);
    const auto check = objective.evaluate(r.dt);  // independent re-evaluation
    EXPECT_TRUE(check.feasible);
    EXPECT_EQ(check.fitness, r.evaluation.fitness);
    EXPECT_EQ(static_cast<int>(r.history.size()), r.evaluations);
    EXPECT_LE(r.evaluations, options.max_evaluations);
    for (std::size_t i = 1; i < r.history.size(); ++i)
      EXPECT_LE(r.history[i].best_fitness, r.history[i - 1].best_fitness);
    if (algorithm == SqpAlgorithm::slsqp) {
      EXPECT_LT(r.evaluation.fitness, 0.8 * e0.fitness);  // a real descent, not the start
      // A limit is active at the optimum of a time-weighted fitness.
      const double ratio = std::max((r.evaluation.max_velocity.array() / 1.0).maxCoeff(),
                                    (r.evaluation.max_acceleration.array() / 2.0).maxCoeff());
      EXPECT_GT(ratio, 0.999);
      EXPECT_LE(ratio, 1.0);
    }
  }
}

TEST(Sqp, AutomaticPicksSlsqpForTimeAloneAndAuglagOtherwise) {
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 2.5);
  const auto weighted = timejerk::sqp_minimize(small_problem(), start);
  EXPECT_EQ(weighted.algorithm, SqpAlgorithm::auglag_lbfgs);
  const TimeJerkObjective time_alone = small_problem(12, 1.0, 0.0);
  const auto fast = timejerk::sqp_minimize(time_alone, start);
  EXPECT_EQ(fast.algorithm, SqpAlgorithm::slsqp);
  ASSERT_TRUE(fast.feasible) << fast.message;
  // Time alone: T = sum dt, and some limit binds on every stretch of the path; the result is
  // no slower than any uniform timing that is feasible (the slowest uniform scale that is
  // feasible bounds it from above).
  EXPECT_DOUBLE_EQ(fast.evaluation.fitness, fast.dt.sum());
  double lo = 0.01, hi = 10.0;  // bisection on the uniform interval
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (time_alone.evaluate(Eigen::VectorXd::Constant(12, mid)).feasible ? hi : lo) = mid;
  }
  EXPECT_LT(fast.evaluation.total_time, 12 * hi);
}

TEST(Sqp, IsDeterministic) {
  const TimeJerkObjective objective = small_problem();
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 0.8);
  const auto a = timejerk::sqp_minimize(objective, start);
  const auto b = timejerk::sqp_minimize(objective, start);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(Sqp, DrivesAnInfeasibleStartToFeasibility) {
  const TimeJerkObjective objective = small_problem();
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 0.05);  // far too fast
  ASSERT_FALSE(objective.evaluate(start).feasible);
  SqpOptions options;
  options.reference_interval = 0.5;
  const auto r = timejerk::sqp_minimize(objective, start, options);
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_TRUE(objective.evaluate(r.dt).feasible);
}

TEST(Sqp, ReportsAnInfeasibleRunWithAStatus) {
  const TimeJerkObjective objective = small_problem();
  SqpOptions options;
  options.reference_interval = 0.01;  // the box [0.0002, 0.05] s holds no feasible timing
  const auto r = timejerk::sqp_minimize(objective, Eigen::VectorXd::Constant(12, 0.01), options);
  EXPECT_EQ(r.status, SqpStatus::infeasible);
  EXPECT_FALSE(r.feasible);
  EXPECT_GT(r.evaluation.violation, 0.0);
  EXPECT_NE(r.message.find("no certified-feasible point"), std::string::npos);
}

TEST(Sqp, ValidatesItsArguments) {
  const TimeJerkObjective objective = small_problem();
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 0.5);
  SqpOptions bad;
  bad.box_hi = 0.01;
  EXPECT_THROW(timejerk::sqp_minimize(objective, start, bad), std::invalid_argument);
  bad = SqpOptions();
  bad.max_evaluations = 0;
  EXPECT_THROW(timejerk::sqp_minimize(objective, start, bad), std::invalid_argument);
  bad = SqpOptions();
  bad.margin = -1;
  EXPECT_THROW(timejerk::sqp_minimize(objective, start, bad), std::invalid_argument);
  EXPECT_THROW(timejerk::sqp_minimize(objective, Eigen::VectorXd::Constant(5, 0.5)),
               std::invalid_argument);
  Eigen::VectorXd negative = start;
  negative[3] = -1.0;
  EXPECT_THROW(timejerk::sqp_minimize(objective, negative), std::invalid_argument);
}

}  // namespace


namespace {

TEST(SqpPlanner, PlansThePaperTaskToTheOptimumCertifiedFeasible) {
  const timejerk::Task task = timejerk::Task::paper();
  timejerk::PlanOptions options;
  options.method = timejerk::Method::sqp;
  const timejerk::Result r = timejerk::optimize(task, options);
  EXPECT_EQ(r.method, timejerk::Method::sqp);
  EXPECT_EQ(r.sqp.status, SqpStatus::converged) << r.sqp.message;
  EXPECT_TRUE(r.evaluation.feasible);
  EXPECT_TRUE(timejerk::check_trajectory(r.trajectory).within_limits);
  // SciPy SLSQP with finite differences on the same objective: 8.2075.
  EXPECT_LT(r.evaluation.fitness, 8.2075 * 1.0005);
  EXPECT_EQ(r.swarm.evaluations, r.sqp.evaluations);
  EXPECT_EQ(r.swarm.history.size(), r.sqp.history.size());
  EXPECT_EQ(r.swarm.x, r.dt());

  // hpso+sqp: a short swarm, then SQP from its best — no worse than that best.
  options.method = timejerk::Method::hpso_sqp;
  options.swarm.particles = 20;
  options.swarm.iterations = 20;
  const timejerk::Result h = timejerk::optimize(task, options);
  ASSERT_TRUE(h.evaluation.feasible) << h.sqp.message;
  EXPECT_EQ(h.swarm.evaluations, 20 * 20 + h.sqp.evaluations);
  EXPECT_EQ(h.swarm.history.size(), 20 + h.sqp.history.size());
  EXPECT_LE(h.evaluation.fitness, h.swarm.history[19]);
  EXPECT_LT(h.evaluation.fitness, 8.2075 * 1.001);

  // From a start: the result is never worse than a feasible start.
  options.method = timejerk::Method::sqp;
  options.start = r.dt();
  const timejerk::Result again = timejerk::optimize(task, options);
  EXPECT_LE(again.evaluation.fitness, r.evaluation.fitness);
}

TEST(SqpPlanner, ValidatesTheStartAndTheSqpOptions) {
  const timejerk::Task task = timejerk::Task::paper();
  timejerk::PlanOptions options;
  options.method = timejerk::Method::hpso;
  options.start = task.uniform_dt();
  EXPECT_THROW(timejerk::validate(options), std::invalid_argument);  // start only for sqp
  options.method = timejerk::Method::sqp;
  options.start = Eigen::VectorXd::Constant(3, 0.2);
  EXPECT_THROW(timejerk::optimize(task, options), std::invalid_argument);  // wrong size
  options.start.resize(0);
  options.sqp.max_evaluations = 0;
  EXPECT_THROW(timejerk::validate(options), std::invalid_argument);
  // a reference interval whose box leaves the spline's interval range is named up front
  timejerk::SqpOptions sqp;
  sqp.reference_interval = 1e300;
  try {
    timejerk::validate(sqp);
    ADD_FAILURE() << "reference_interval 1e300 accepted";
  } catch (const timejerk::ArgumentError& e) {
    EXPECT_EQ(e.argument(), "reference_interval");
  }
  sqp.reference_interval = 1.0;
  EXPECT_NO_THROW(timejerk::validate(sqp));
}

}  // namespace
