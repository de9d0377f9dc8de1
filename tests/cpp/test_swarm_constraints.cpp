// ParticleSwarm: constraint handling, termination, callbacks, errors and option validation.
#include "test_support.hpp"
#include "test_swarm_support.hpp"

#include "timejerk/optimize/swarm.hpp"
#include "timejerk/optimize/benchmark_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using timejerk::ConstraintHandling;
using timejerk::Initialization;
using timejerk::Method;
using timejerk::ParticleSwarm;
using timejerk::PointValue;
using timejerk::SwarmOptions;
using timejerk::SwarmResult;
using Eigen::VectorXd;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

using timejerk::testing::small;

using timejerk::testing::message_of;

TEST(IsBetter, DebsRulesAndPenalty) {
  const auto rules = [](PointValue a, PointValue b) {
    return timejerk::is_better(a, b, ConstraintHandling::feasibility_rules, 0.0);
  };
  EXPECT_TRUE(rules({5.0, 0.0}, {-100.0, 0.1}));  // feasible beats infeasible
  EXPECT_FALSE(rules({-100.0, 0.1}, {5.0, 0.0}));
  EXPECT_TRUE(rules({1.0, 0.0}, {2.0, 0.0}));     // both feasible: fitness
  EXPECT_TRUE(rules({9.0, 0.1}, {1.0, 0.2}));     // both infeasible: violation
  EXPECT_TRUE(rules({1.0, 0.2}, {2.0, 0.2}));     // equal violation: fitness
  EXPECT_FALSE(rules({1.0, 0.0}, {1.0, 0.0}));    // strict
  const auto penalty = [](PointValue a, PointValue b) {
    return timejerk::is_better(a, b, ConstraintHandling::penalty, 10.0);
  };
  EXPECT_TRUE(penalty({0.0, 0.1}, {2.5, 0.0}));   // 1 < 2.5
  EXPECT_FALSE(penalty({0.0, 0.3}, {2.5, 0.0}));  // 3 > 2.5
  EXPECT_TRUE(timejerk::is_better({1.0, inf}, {2.0, inf}, ConstraintHandling::penalty, 0.0));
}

// Feasible iff x0 >= 2; the fitness x0 + x1 is lower on the infeasible side, and the baseline
// (the best fitness in the box) is infeasible.
PointValue half_plane(const Eigen::Ref<const VectorXd>& x) {
  return {x[0] + x[1], std::max(0.0, 2.0 - x[0])};
}

TEST(Constraints, FeasibilityRulesReturnTheFeasibleOptimum) {
  for (Method method : {Method::pso, Method::hpso}) {
    SwarmOptions o = small(method, 30, 150, 5);
    o.initialization = Initialization::box_with_baseline;
    const VectorXd lo = VectorXd::Constant(2, -5.0), hi = VectorXd::Constant(2, 5.0);
    const SwarmResult r = ParticleSwarm(o).minimize(half_plane, lo, hi, VectorXd(lo));
    EXPECT_TRUE(r.feasible);
    EXPECT_EQ(r.violation, 0.0);
    EXPECT_NEAR(r.x[0], 2.0, 1e-3);
    EXPECT_NEAR(r.x[1], -5.0, 1e-3);
    EXPECT_NEAR(r.fitness, -3.0, 2e-3);
  }
}

TEST(Constraints, PenaltyModeStillReturnsTheBestFeasiblePointSeen) {
  // rho = 0.1 makes the infeasible corner (-5, -5) the penalised optimum (-10 + 0.7); the result
  // is nonetheless the best feasible point evaluated.
  SwarmOptions o = small(Method::pso, 30, 100, 5);
  o.constraint_handling = ConstraintHandling::penalty;
  o.penalty = 0.1;
  double best_feasible = inf;
  const SwarmResult r = ParticleSwarm(o).minimize(
      [&](const Eigen::Ref<const VectorXd>& x) {
        const PointValue v = half_plane(x);
        if (v.feasible()) best_feasible = std::min(best_feasible, v.fitness);
        return v;
      },
      VectorXd::Constant(2, -5.0), VectorXd::Constant(2, 5.0));
  ASSERT_LT(best_feasible, inf);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.fitness, best_feasible);
  EXPECT_EQ(r.history.back(), best_feasible);
  EXPECT_EQ(half_plane(r.x).fitness, r.fitness);
}

TEST(Constraints, AnInfeasibleBestNeverWinsOverAnEvaluatedFeasiblePoint) {
  // A thin feasible shell; infeasible points have the better fitness. Over many seeds and both
  // methods, whenever a feasible point was evaluated the result is feasible and no feasible
  // evaluated point is better.
  int runs_with_feasible = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed)
    for (Method method : {Method::pso, Method::hpso}) {
      SwarmOptions o = small(method, 8, 6, seed);
      o.initialization = Initialization::box_with_baseline;
      double best_feasible = inf;
      const auto f = [&](const Eigen::Ref<const VectorXd>& x) {
        const double r = x.norm();
        const PointValue v(-r, std::abs(r - 3.0) < 0.4 ? 0.0 : std::abs(r - 3.0));
        if (v.feasible()) best_feasible = std::min(best_feasible, v.fitness);
        return v;
      };
      const VectorXd lo = VectorXd::Constant(3, -4.0), hi = VectorXd::Constant(3, 4.0);
      const SwarmResult r = ParticleSwarm(o).minimize(f, lo, hi, VectorXd(hi));  // infeasible start
      if (best_feasible < inf) {
        ++runs_with_feasible;
        EXPECT_TRUE(r.feasible) << seed;
        EXPECT_EQ(r.fitness, best_feasible) << seed;
      } else {
        EXPECT_FALSE(r.feasible);
      }
    }
  EXPECT_GT(runs_with_feasible, 60);  // the property was exercised, not vacuous
}

TEST(Constraints, AllInfeasibleReturnsTheLeastViolation) {
  SwarmOptions o = small(Method::hpso, 20, 60, 1);
  double least = inf;
  const SwarmResult r = ParticleSwarm(o).minimize(
      [&](const Eigen::Ref<const VectorXd>& x) {
        const PointValue v(x[0], 1.0 + (x[0] - 0.3) * (x[0] - 0.3));
        least = std::min(least, v.violation);
        return v;
      },
      VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0));
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.violation, least);
  EXPECT_NEAR(r.x[0], 0.3, 1e-3);
}

TEST(Constraints, NanFitnessRanksLastNegativeViolationIsAnError) {
  const SwarmResult r = ParticleSwarm(small(Method::pso, 10, 30)).minimize(
      [](const Eigen::Ref<const VectorXd>& x) { return PointValue(x[0] > 0 ? nan : x[0]); },
      VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0));
  EXPECT_LE(r.x[0], 0.0);
  EXPECT_EQ(message_of([] {
              ParticleSwarm(small(Method::pso, 4, 3)).minimize(
                  [](const Eigen::Ref<const VectorXd>&) { return PointValue(0.0, -0.5); },
                  VectorXd::Zero(1), VectorXd::Ones(1));
            }),
            "the objective returned violation -0.5 (must be >= 0) for particle 0");
}

TEST(Termination, TargetStopsTheRun) {
  const timejerk::BenchmarkFunction f(timejerk::BenchmarkFunctionKind::sphere, 3);
  SwarmOptions o = small(Method::hpso, 20, 500, 3);
  o.target_fitness = 1e-3;
  const SwarmResult r = ParticleSwarm(o).minimize(f.objective(), f.lo(), f.hi());
  EXPECT_EQ(r.status, timejerk::SwarmStatus::target_reached);
  ASSERT_GE(r.history.size(), 2u);
  EXPECT_LT(r.iterations, 500);
  EXPECT_EQ(static_cast<std::size_t>(r.iterations), r.history.size());
  EXPECT_EQ(r.evaluations, 20L * r.iterations);
  EXPECT_LE(r.history.back(), 1e-3);
  EXPECT_GT(r.history[r.history.size() - 2], 1e-3);
}

TEST(Termination, CallbackSeesEveryIterationAndCancels) {
  const timejerk::BenchmarkFunction f(timejerk::BenchmarkFunctionKind::rastrigin, 3);
  for (int threads : {1, 2}) {
    SwarmOptions o = small(Method::hpso, 12, 100, 9);
    o.threads = threads;
    std::vector<double> best, mean;
    const SwarmResult r = ParticleSwarm(o).minimize(
        f.objective(), f.lo(), f.hi(), std::nullopt, [&](int k, double b, double m) {
          EXPECT_EQ(k, static_cast<int>(best.size()));
          best.push_back(b);
          mean.push_back(m);
          return k < 5;
        });
    EXPECT_EQ(r.status, timejerk::SwarmStatus::cancelled);
    EXPECT_EQ(r.iterations, 6);
    EXPECT_EQ(r.evaluations, 72);
    EXPECT_EQ(best, r.history);
    EXPECT_EQ(mean, r.mean_history);
  }
}

TEST(Errors, ObjectiveAndCallbackExceptionsReachTheCaller) {
  for (int threads : {1, 2, 4}) {
    SwarmOptions o = small(Method::hpso, 20, 10, 1);
    o.threads = threads;
    int calls = 0;
    try {
      ParticleSwarm(o).minimize(
          [&](const Eigen::Ref<const VectorXd>& x) -> PointValue {
            if (x[0] > 0.5) throw std::runtime_error("objective failed");
            return x[0];
          },
          VectorXd::Zero(1), VectorXd::Ones(1));
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "objective failed");
    }
    EXPECT_THROW(ParticleSwarm(o).minimize(
                     [](const Eigen::Ref<const VectorXd>& x) { return PointValue(x[0]); },
                     VectorXd::Zero(1), VectorXd::Ones(1), std::nullopt,
                     [&](int, double, double) -> bool {
                       if (++calls == 3) throw std::logic_error("callback failed");
                       return true;
                     }),
                 std::logic_error);
    EXPECT_EQ(calls, 3);
  }
}

TEST(Errors, BadBoxAndBaselineNameTheArgument) {
  const ParticleSwarm pso(small(Method::pso, 4, 2));
  const auto f = [](const Eigen::Ref<const VectorXd>& x) { return PointValue(x.sum()); };
  const VectorXd z2 = VectorXd::Zero(2), o2 = VectorXd::Ones(2);
  EXPECT_EQ(message_of([&] { pso.minimize(f, z2, VectorXd::Ones(3)); }),
            "hi must have as many entries as lo (2), got 3");
  EXPECT_EQ(message_of([&] { pso.minimize(f, VectorXd(), VectorXd()); }),
            "lo must have at least 1 entry, got 0");
  EXPECT_EQ(message_of([&] { pso.minimize(f, o2, VectorXd::Constant(2, 1.0)); }),
            "lo[0] must be < hi[0], got lo[0] = 1, hi[0] = 1");
  EXPECT_EQ(message_of([&] { pso.minimize(f, (VectorXd(2) << 0, nan).finished(), o2); }),
            "lo[1] must be finite, got nan");
  EXPECT_EQ(message_of([&] { pso.minimize(f, z2, (VectorXd(2) << 1, inf).finished()); }),
            "hi[1] must be finite, got inf");
  SwarmOptions with = small(Method::pso, 4, 2);
  with.initialization = Initialization::box_with_baseline;
  const ParticleSwarm needs(with);
  EXPECT_EQ(message_of([&] { needs.minimize(f, z2, o2); }),
            "baseline is required with initialization=box_with_baseline (use "
            "Initialization::box without one)");
  EXPECT_EQ(message_of([&] { needs.minimize(f, z2, o2, VectorXd::Zero(3)); }),
            "baseline must have as many entries as lo (2), got 3");
  EXPECT_EQ(message_of([&] { needs.minimize(f, z2, o2, VectorXd::Constant(2, 2.0)); }),
            "baseline[0] must be in [lo[0], hi[0]] = [0, 1], got 2");
  EXPECT_EQ(message_of([&] { pso.minimize(timejerk::SwarmObjective(), z2, o2); }),
            "f must be a callable objective, got an empty function");
}

TEST(Errors, BadOptionsNameTheOption) {
  const std::vector<std::pair<std::function<void(SwarmOptions&)>, std::string>> cases = {
      {[](SwarmOptions& o) { o.particles = 0; }, "SwarmOptions.particles must be >= 1, got 0"},
      {[](SwarmOptions& o) { o.iterations = -3; }, "SwarmOptions.iterations must be >= 1, got -3"},
      {[](SwarmOptions& o) { o.c1 = -1; }, "SwarmOptions.c1 must be finite and >= 0, got -1"},
      {[](SwarmOptions& o) { o.c2 = nan; }, "SwarmOptions.c2 must be finite and >= 0, got nan"},
      {[](SwarmOptions& o) { o.inertia = inf; },
       "SwarmOptions.inertia must be finite and >= 0, got inf"},
      {[](SwarmOptions& o) { o.inertia_end = -0.1; },
       "SwarmOptions.inertia_end must be finite and >= 0, got -0.1"},
      {[](SwarmOptions& o) { o.velocity_fraction = 0; },
       "SwarmOptions.velocity_fraction must be in (0, 1], got 0"},
      {[](SwarmOptions& o) { o.subgroups = 0; }, "SwarmOptions.subgroups must be >= 1, got 0"},
      {[](SwarmOptions& o) { o.subgroups = 101; },
       "SwarmOptions.subgroups must be <= particles (100), got 101 (HPSO splits the swarm into "
       "subgroups, 4 by default: give at least that many particles or fewer subgroups)"},
      {[](SwarmOptions& o) { o.breeding_probability = 1.5; },
       "SwarmOptions.breeding_probability must be in [0, 1], got 1.5"},
      {[](SwarmOptions& o) { o.cross_subgroup_probability = nan; },
       "SwarmOptions.cross_subgroup_probability must be in [0, 1], got nan"},
      {[](SwarmOptions& o) { o.around_noise = 2; },
       "SwarmOptions.around_noise must be in (0, 1], got 2"},
      {[](SwarmOptions& o) { o.penalty = -1; },
       "SwarmOptions.penalty must be finite and >= 0, got -1"},
      {[](SwarmOptions& o) { o.target_fitness = nan; },
       "SwarmOptions.target_fitness must be a number < inf, got nan"},
      {[](SwarmOptions& o) { o.threads = 0; }, "SwarmOptions.threads must be >= 1, got 0"},
      {[](SwarmOptions& o) { o.threads = 1000; }, "SwarmOptions.threads must be <= 256, got 1000"},
      {[](SwarmOptions& o) { o.method = static_cast<Method>(7); },
       "SwarmOptions.method is not a valid enumerator, got 7"},
  };
  for (const auto& [mutate, expected] : cases) {
    SwarmOptions o;
    mutate(o);
    EXPECT_EQ(message_of([&] { ParticleSwarm swarm(o); }), expected);
  }
  SwarmOptions pso;
  pso.method = Method::pso;
  pso.subgroups = 1000;  // ignored by PSO
  EXPECT_NO_THROW(ParticleSwarm swarm(pso));
}

}  // namespace
