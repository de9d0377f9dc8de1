// The lagrangian engine's stop rules against a rival run (lagrangian_run's `rival` and `pace`)
// and the two legs of time alone on ~100 intervals (lagrangian_minimize): a run behind its
// rival's pace ends after as many L-BFGS evaluations as the pace says, with the same
// evaluations up to there; the second leg after a converged first ends after one subproblem
// on the smooth M = 100 path, keeping the first leg's plan.
#include "optimize/lagrangian.hpp"
#include "test_spline_support.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/optimize/sqp.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace {

using timejerk::PolishPace;
using timejerk::SqpAlgorithm;
using timejerk::SqpOptions;
using timejerk::SqpStatus;
using timejerk::TimeJerkObjective;

constexpr double kInf = std::numeric_limits<double>::infinity();

TimeJerkObjective time_alone(int N) {
  return TimeJerkObjective(timejerk::testing::synthetic_waypoints(N, 6),
                           Eigen::VectorXd::Constant(6, 1.0), Eigen::VectorXd::Constant(6, 2.0),
                           std::nullopt, 1.0, 0.0, 7);
}

SqpOptions options(int budget = 3000) {
  SqpOptions o;
  o.algorithm = SqpAlgorithm::lagrangian;
  o.max_evaluations = budget;
  return o;
}

void expect_same_prefix(const timejerk::SqpResult& part, const timejerk::SqpResult& whole) {
  ASSERT_LE(part.evaluations, whole.evaluations);
  for (int i = 0; i < part.evaluations; ++i)
    ASSERT_EQ(part.history[i].fitness, whole.history[i].fitness) << i;
}

// The recorded pace is the certified best after each subproblem, non-increasing, ending at the
// run's fitness; with a rival out of reach, a pace ahead of the run at every entry ends it
// after one subproblem of its own (inner 80, pace inner 80) or after two (pace inner 160), a
// pace never ahead (+inf) leaves only the rival rule's three subproblems.
TEST(LagrangianPace, ARunBehindTheRivalsPaceEnds) {
  const int N = 40;
  const TimeJerkObjective obj = time_alone(N);
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(N, 0.5);
  PolishPace record;
  const auto free = timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, kInf,
                                             nullptr, &record);
  ASSERT_TRUE(free.feasible);
  EXPECT_EQ(record.inner, 80);
  ASSERT_GE(record.best.size(), 4u) << free.message;
  for (std::size_t k = 1; k < record.best.size(); ++k)
    EXPECT_LE(record.best[k], record.best[k - 1]);
  EXPECT_EQ(record.best.back(), free.evaluation.fitness);

  const double rival = 0.5 * free.evaluation.fitness;  // never beaten
  const auto held =
      timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, rival);
  const PolishPace never{80, std::vector<double>(3, kInf)};
  const auto unpaced =
      timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, rival, &never);
  EXPECT_EQ(unpaced.evaluations, held.evaluations);

  const PolishPace ahead{80, std::vector<double>(3, 0.0)};
  const auto one =
      timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, rival, &ahead);
  const PolishPace slow{160, std::vector<double>(3, 0.0)};
  const auto two =
      timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, rival, &slow);
  for (const auto* r : {&one, &two}) {
    EXPECT_TRUE(r->feasible);
    EXPECT_EQ(r->status, SqpStatus::stalled);
    EXPECT_NE(r->message.find("pace"), std::string::npos) << r->message;
    expect_same_prefix(*r, free);
  }
  // Each subproblem is at most 80 L-BFGS evaluations (fewer once L-BFGS converges) plus its
  // end's and the scale's few.
  EXPECT_LT(one.evaluations, two.evaluations);
  EXPECT_LT(two.evaluations, held.evaluations);
  EXPECT_LE(two.evaluations, one.evaluations + 90);
  EXPECT_LE(held.evaluations, two.evaluations + 90);
  // A pace whose entries run out compares with its last one: ahead -> ends at once.
  const PolishPace short_ahead{80, {0.0}};
  const auto last =
      timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0, rival, &short_ahead);
  EXPECT_EQ(last.evaluations, one.evaluations);
  // A beaten rival: the pace is not consulted.
  const auto beaten = timejerk::lagrangian_run(obj, start, options(), nullptr, nullptr, 0,
                                               2.0 * free.evaluation.fitness, &ahead);
  EXPECT_EQ(beaten.evaluations, free.evaluations);
}

// bench_dense.py's smooth 6-joint path at M = 100 (99 intervals, budget 3000): the first leg
// ends on its own stop rules, the second (from reshaped rest ends, 160-evaluation subproblems)
// is behind its pace after one subproblem and ends there; the first leg's plan is returned.
// Without the pace rule the second leg ran three subproblems (1050 evaluations in all).
TEST(LagrangianPace, TheSecondLegEndsBehindAConvergedFirst) {
  const int N = 99;
  const TimeJerkObjective obj = time_alone(N);
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(N, 1.0 / N);
  const auto r = timejerk::sqp_minimize(obj, start, options());
  SqpOptions leg = options();
  leg.max_evaluations = 900;  // the first leg's share
  const auto first = timejerk::lagrangian_run(obj, start, leg);
  ASSERT_EQ(first.status, SqpStatus::converged) << first.message;
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.evaluation.fitness, first.evaluation.fitness) << r.message;
  EXPECT_NE(r.message.find("two legs"), std::string::npos) << r.message;
  // one second-leg subproblem (160) and its starts (~30) after the first leg
  EXPECT_LE(r.evaluations, first.evaluations + 200) << r.message;
  EXPECT_GE(r.evaluations, first.evaluations + 160) << r.message;
}

}  // namespace
