// ParticleSwarm: determinism, convergence on standard functions, initialisation, movement.
#include "test_swarm_support.hpp"

#include "optimize/random.hpp"
#include "timejerk/optimize/swarm.hpp"
#include "timejerk/optimize/benchmark_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <thread>
#include <vector>

namespace {

using timejerk::Initialization;
using timejerk::Method;
using timejerk::ParticleSwarm;
using timejerk::SwarmOptions;
using timejerk::SwarmResult;
using timejerk::BenchmarkFunction;
using timejerk::BenchmarkFunctionKind;
using Eigen::VectorXd;

using timejerk::testing::small;

SwarmResult run(const SwarmOptions& o, const BenchmarkFunction& f) {
  return ParticleSwarm(o).minimize(f.objective(), f.lo(), f.hi());
}

void expect_identical(const SwarmResult& a, const SwarmResult& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.mean_history, b.mean_history);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.status, b.status);
}

TEST(ParticleSwarm, SameSeedIsBitIdenticalForAnyThreadCount) {
  // A small per-evaluation cost makes the workers interleave differently in every run.
  const BenchmarkFunction f(BenchmarkFunctionKind::rastrigin, 8, 2e-6);
  for (Method method : {Method::pso, Method::hpso})
    for (Initialization init : {Initialization::box, Initialization::around}) {
      SwarmOptions o = small(method, 30, 60, 123);
      o.initialization = init;
      o.breeding_probability = 0.5;
      const VectorXd baseline = VectorXd::Constant(8, 1.0);
      const auto go = [&](int threads) {
        o.threads = threads;
        return ParticleSwarm(o).minimize(f.objective(), f.lo(), f.hi(), baseline);
      };
      const SwarmResult serial = go(1);
      expect_identical(serial, go(1));
      expect_identical(serial, go(2));
      expect_identical(serial, go(3));
      EXPECT_EQ(serial.history.size(), 60u);
      EXPECT_EQ(serial.evaluations, 30 * 60);
      EXPECT_EQ(serial.seed, 123u);
    }
}

TEST(ParticleSwarm, DifferentSeedsDiffer) {
  const BenchmarkFunction f(BenchmarkFunctionKind::rastrigin, 5);
  for (Method method : {Method::pso, Method::hpso}) {
    const SwarmResult a = run(small(method, 20, 30, 1), f);
    const SwarmResult b = run(small(method, 20, 30, 2), f);
    EXPECT_NE(a.x, b.x);
    EXPECT_NE(a.history, b.history);
  }
}

TEST(ParticleSwarm, HistoryIsTheMonotoneBestAndMeanIsTheSwarmMean) {
  const BenchmarkFunction f(BenchmarkFunctionKind::ackley, 6);
  for (Method method : {Method::pso, Method::hpso}) {
    const SwarmResult r = run(small(method, 25, 80, 4), f);
    ASSERT_EQ(r.history.size(), 80u);
    ASSERT_EQ(r.mean_history.size(), 80u);
    for (std::size_t k = 1; k < r.history.size(); ++k) EXPECT_LE(r.history[k], r.history[k - 1]);
    for (std::size_t k = 0; k < r.history.size(); ++k) EXPECT_GE(r.mean_history[k], r.history[k]);
    EXPECT_EQ(r.history.back(), r.fitness);
    EXPECT_EQ(f(r.x), r.fitness);  // the returned x is the point that scored the fitness
    EXPECT_TRUE(r.feasible);
    EXPECT_EQ(r.status, timejerk::SwarmStatus::max_iterations);
  }
}

TEST(ParticleSwarm, SphereReachesZero) {
  const BenchmarkFunction f(BenchmarkFunctionKind::sphere, 5);
  for (Method method : {Method::pso, Method::hpso})
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const SwarmResult r = run(small(method, 30, 300, seed), f);
      EXPECT_LT(r.fitness, 1e-8) << timejerk::to_string(method) << " seed " << seed;
      EXPECT_LT((r.x - f.minimizer()).norm(), 1e-4);
    }
}

TEST(ParticleSwarm, RosenbrockReachesItsValley) {
  const BenchmarkFunction f(BenchmarkFunctionKind::rosenbrock, 2);
  for (Method method : {Method::pso, Method::hpso})
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const SwarmResult r = run(small(method, 30, 300, seed), f);
      EXPECT_LT(r.fitness, 1e-6) << timejerk::to_string(method) << " seed " << seed;
      EXPECT_LT((r.x - f.minimizer()).norm(), 1e-2);
    }
}

TEST(ParticleSwarm, RastriginFindsTheGlobalMinimumIn2D) {
  const BenchmarkFunction f(BenchmarkFunctionKind::rastrigin, 2);
  for (Method method : {Method::pso, Method::hpso}) {
    int hits = 0;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const SwarmResult r = run(small(method, 30, 200, seed), f);
      // The global basin (every other local minimum has f >= 0.99): HPSO's subgroups converge
      // more slowly at the end, so 200 iterations leave it up to ~1e-4 above the minimum.
      hits += r.fitness < 1e-3 && r.x.norm() < 1e-2;
    }
    EXPECT_GE(hits, 9) << timejerk::to_string(method);
  }
}

TEST(ParticleSwarm, HybridIsNotWorseThanStandardOnMultimodalAckley) {
  // Fixed seeds, deterministic engine: a statistical comparison that cannot flake.
  const BenchmarkFunction f(BenchmarkFunctionKind::ackley, 30);
  double pso_sum = 0.0, hpso_sum = 0.0;
  int hpso_wins = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const double pso = run(small(Method::pso, 40, 300, seed), f).fitness;
    const double hpso = run(small(Method::hpso, 40, 300, seed), f).fitness;
    pso_sum += pso;
    hpso_sum += hpso;
    hpso_wins += hpso <= pso;
  }
  EXPECT_LE(hpso_sum, pso_sum);
  EXPECT_GE(hpso_wins, 7);
}

// Records every evaluated point; with threads = 1 the calls come in particle order.
struct Recorder {
  std::vector<VectorXd> points;
  timejerk::SwarmObjective objective(const BenchmarkFunction& f) {
    return [this, f](const Eigen::Ref<const VectorXd>& x) {
      points.emplace_back(x);
      return timejerk::PointValue(f(x));
    };
  }
};

TEST(ParticleSwarm, BaselineModesStartFromTheBaseline) {
  const BenchmarkFunction f(BenchmarkFunctionKind::sphere, 4);
  const VectorXd baseline = (VectorXd(4) << 0.5, -1.0, 2.0, 0.0).finished();
  const int M = 12;
  std::vector<std::vector<VectorXd>> starts;
  for (Initialization init :
       {Initialization::box, Initialization::box_with_baseline, Initialization::around}) {
    SwarmOptions o = small(Method::pso, M, 3, 8);
    o.initialization = init;
    o.around_noise = 0.05;
    Recorder rec;
    const SwarmResult r = ParticleSwarm(o).minimize(rec.objective(f), f.lo(), f.hi(), baseline);
    ASSERT_EQ(rec.points.size(), static_cast<std::size_t>(3 * M));
    starts.emplace_back(rec.points.begin(), rec.points.begin() + M);
    if (init != Initialization::box) {
      EXPECT_EQ(rec.points[0], baseline);
      EXPECT_LE(r.fitness, f(baseline));  // never worse than the baseline
    }
    if (init == Initialization::around)
      for (int i = 0; i < M; ++i)  // within +-5% of the box width (10.24) of the baseline
        EXPECT_LE((rec.points[static_cast<std::size_t>(i)] - baseline).cwiseAbs().maxCoeff(),
                  0.05 * 10.24 + 1e-12);
  }
  // box and box_with_baseline draw the same numbers: they differ in particle 0 only.
  EXPECT_NE(starts[0][0], starts[1][0]);
  for (int i = 1; i < M; ++i) EXPECT_EQ(starts[0][static_cast<std::size_t>(i)],
                                        starts[1][static_cast<std::size_t>(i)]);
}

TEST(ParticleSwarm, InitialisationAndDrawOrderAsDocumented) {
  // With c1 = c2 = 0 and w = 1 each particle keeps its initial velocity: x_k = x_0 + k v_0.
  // Replaying Random(seed) gives x_0 = lo + (hi - lo) u and v_0 = vmax (2u - 1), positions first.
  SwarmOptions o = small(Method::pso, 3, 20, 77);
  o.c1 = o.c2 = 0.0;
  o.inertia = 1.0;
  o.velocity_fraction = 0.01;  // vmax = 1, so 20 steps stay inside [0, 100] when x_0 is
  const VectorXd lo = VectorXd::Constant(2, 0.0), hi = VectorXd::Constant(2, 100.0);
  std::vector<VectorXd> points;
  ParticleSwarm(o).minimize([&](const Eigen::Ref<const VectorXd>& x) {
    points.emplace_back(x);
    return timejerk::PointValue(x.sum());
  }, lo, hi);
  timejerk::Random replay(77);
  Eigen::MatrixXd x(2, 3), v(2, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) x(j, i) = 0.0 + 100.0 * replay.uniform();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) v(j, i) = 1.0 * (2.0 * replay.uniform() - 1.0);
  ASSERT_EQ(points.size(), 60u);
  int compared = 0;
  for (int i = 0; i < 3; ++i) {
    if (x.col(i).minCoeff() < 20.0 || x.col(i).maxCoeff() > 80.0) continue;  // might clamp
    VectorXd expected = x.col(i);
    for (int k = 0; k < 20; ++k, expected += v.col(i), ++compared)
      EXPECT_EQ(points[static_cast<std::size_t>(3 * k + i)], expected) << k << " " << i;
  }
  EXPECT_GE(compared, 20);
}

TEST(ParticleSwarm, PositionsStayInTheBoxAndStepsRespectTheVelocityBound) {
  // f pushes every particle against hi: exercises the boundary handling.
  for (auto boundary : {timejerk::BoundaryHandling::clamp, timejerk::BoundaryHandling::reflect}) {
    SwarmOptions o = small(Method::pso, 10, 50, 3);
    o.boundary = boundary;
    o.velocity_fraction = 0.3;
    const VectorXd lo = (VectorXd(3) << -1.0, 0.0, 5.0).finished();
    const VectorXd hi = (VectorXd(3) << 1.0, 4.0, 6.0).finished();
    std::vector<VectorXd> points;
    const SwarmResult r = ParticleSwarm(o).minimize([&](const Eigen::Ref<const VectorXd>& x) {
      points.emplace_back(x);
      return timejerk::PointValue(-x.sum());
    }, lo, hi);
    for (const VectorXd& p : points) {
      EXPECT_TRUE((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all());
    }
    const VectorXd vmax = 0.3 * (hi - lo);
    for (std::size_t c = 10; c < points.size(); ++c)  // same particle, consecutive iterations
      EXPECT_TRUE(((points[c] - points[c - 10]).cwiseAbs().array() <= vmax.array() + 1e-12).all());
    if (boundary == timejerk::BoundaryHandling::clamp) EXPECT_EQ(r.x, hi);  // clamped exactly
    EXPECT_NEAR(r.fitness, -hi.sum(), 2e-2);
  }
}

TEST(ParticleSwarm, BreedingReplacesParentsByTheirChildrenInPlace) {
  // w = c1 = c2 = 0: the move keeps every particle still, so only breeding changes positions.
  // With p_b = 1 and an even swarm everyone breeds each iteration; eq. (10) preserves the sum of
  // a pair, so the next generation pairs up by x_i' + x_j' == x_i + x_j, each child inside the
  // box spanned by its parents; the population stays M.
  SwarmOptions o = small(Method::hpso, 10, 6, 21);
  o.inertia = o.c1 = o.c2 = 0.0;
  o.breeding_probability = 1.0;
  o.subgroups = 2;
  const BenchmarkFunction f(BenchmarkFunctionKind::sphere, 3);
  Recorder rec;
  ParticleSwarm(o).minimize(rec.objective(f), f.lo(), f.hi());
  ASSERT_EQ(rec.points.size(), 60u);
  for (std::size_t k = 0; k + 1 < 6; ++k) {
    std::vector<int> partner(10, -1);
    for (std::size_t i = 0; i < 10; ++i)
      for (std::size_t j = 0; j < 10; ++j) {
        if (i == j) continue;
        const VectorXd& a = rec.points[10 * k + i];
        const VectorXd& b = rec.points[10 * k + j];
        const VectorXd& ca = rec.points[10 * (k + 1) + i];
        const VectorXd& cb = rec.points[10 * (k + 1) + j];
        if (((ca + cb) - (a + b)).cwiseAbs().maxCoeff() > 1e-12) continue;
        EXPECT_TRUE((ca.array() >= a.cwiseMin(b).array() - 1e-15).all() &&
                    (ca.array() <= a.cwiseMax(b).array() + 1e-15).all());
        EXPECT_NE(ca, a);
        partner[i] = static_cast<int>(j);
      }
    for (std::size_t i = 0; i < 10; ++i) {
      ASSERT_GE(partner[i], 0) << "generation " << k << " particle " << i;
      EXPECT_EQ(partner[static_cast<std::size_t>(partner[i])], static_cast<int>(i));
    }
  }
}

TEST(ParticleSwarm, LinearInertiaWithEqualEndsIsConstant) {
  const BenchmarkFunction f(BenchmarkFunctionKind::rastrigin, 4);
  SwarmOptions o = small(Method::hpso, 20, 40, 6);
  const SwarmResult constant = run(o, f);
  o.inertia_schedule = timejerk::InertiaSchedule::linear;
  o.inertia_end = o.inertia;
  expect_identical(constant, run(o, f));
  o.inertia = 0.9;
  o.inertia_end = 0.4;
  EXPECT_NE(run(o, f).history, constant.history);
}

TEST(ParticleSwarm, FactoryMakesOneObjectivePerWorker) {
  const BenchmarkFunction f(BenchmarkFunctionKind::sphere, 3, 1e-6);
  SwarmOptions o = small(Method::hpso, 16, 20, 2);
  o.threads = 2;
  struct Counter {
    std::thread::id owner;
    bool shared = false;
  };
  std::vector<std::unique_ptr<Counter>> made;
  const SwarmResult r = ParticleSwarm(o).minimize(
      timejerk::SwarmObjectiveFactory([&]() -> timejerk::SwarmObjective {
        made.push_back(std::make_unique<Counter>());
        Counter* c = made.back().get();
        return [c, f](const Eigen::Ref<const VectorXd>& x) {
          if (c->owner == std::thread::id()) c->owner = std::this_thread::get_id();
          c->shared |= c->owner != std::this_thread::get_id();
          return timejerk::PointValue(f(x));
        };
      }),
      f.lo(), f.hi());
  ASSERT_EQ(made.size(), 2u);
  for (const auto& c : made) EXPECT_FALSE(c->shared);
  o.threads = 1;
  expect_identical(r, run(o, f));
}

}  // namespace
