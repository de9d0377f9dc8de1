// Breeding of the hybrid PSO: eq. (9) and (10) exactly, and the choice of pairs.
#include "optimize/breeding.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

namespace {

using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values) v[k++] = x;
  return v;
}

TEST(Breed, Eq10PositionsPerEntry) {
  VectorXd x1 = vec({0.0, 4.0, -2.0}), x2 = vec({8.0, 0.0, 2.0});
  VectorXd v1 = vec({1.0, 0.0, 0.0}), v2 = vec({0.0, 1.0, 0.0});
  const VectorXd p = vec({0.25, 0.5, 1.0});
  timejerk::breed(p, x1, v1, x2, v2);
  // child1 = p x1 + (1 - p) x2, child2 = p x2 + (1 - p) x1 (values exact in binary).
  EXPECT_EQ(x1, vec({6.0, 2.0, -2.0}));
  EXPECT_EQ(x2, vec({2.0, 2.0, 2.0}));
}

TEST(Breed, Eq9VelocitiesDirectionOfSumNormOfOwnParent) {
  VectorXd x1 = VectorXd::Zero(2), x2 = VectorXd::Ones(2);
  VectorXd v1 = vec({0.0, 3.0}), v2 = vec({4.0, 0.0});
  timejerk::breed(vec({0.5, 0.5}), x1, v1, x2, v2);
  // v1 + v2 = (4, 3), |.| = 5: child1 = (4, 3) / 5 * 3, child2 = (4, 3) / 5 * 4.
  EXPECT_NEAR(v1[0], 2.4, 1e-15);
  EXPECT_NEAR(v1[1], 1.8, 1e-15);
  EXPECT_NEAR(v2[0], 3.2, 1e-15);
  EXPECT_NEAR(v2[1], 2.4, 1e-15);
}

TEST(Breed, OppositeVelocitiesKeepTheirOwn) {
  VectorXd x1 = VectorXd::Zero(3), x2 = VectorXd::Ones(3);
  VectorXd v1 = vec({1.0, -2.0, 0.5}), v2 = -v1;
  const VectorXd v1_before = v1, v2_before = v2;
  timejerk::breed(VectorXd::Constant(3, 0.3), x1, v1, x2, v2);
  EXPECT_EQ(v1, v1_before);
  EXPECT_EQ(v2, v2_before);
}

TEST(Breed, RandomPropertiesThousandsOfCases) {
  // Seeded property test: convex positions, norms preserved, both children parallel to v1 + v2,
  // and the closed forms of eq. (9) and (10) entry by entry.
  timejerk::Random random(11);
  for (int trial = 0; trial < 5000; ++trial) {
    const Eigen::Index n = 1 + static_cast<Eigen::Index>(random.index(12));
    VectorXd x1(n), x2(n), v1(n), v2(n), p(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      x1[j] = random.uniform(-10, 10);
      x2[j] = random.uniform(-10, 10);
      v1[j] = random.uniform(-3, 3);
      v2[j] = random.uniform(-3, 3);
      p[j] = trial % 2 ? random.uniform() : 0.7;
    }
    VectorXd c1 = x1, c2 = x2, w1 = v1, w2 = v2;
    timejerk::breed(p, c1, w1, c2, w2);
    const VectorXd sum = v1 + v2;
    for (Eigen::Index j = 0; j < n; ++j) {
      EXPECT_EQ(c1[j], p[j] * x1[j] + (1 - p[j]) * x2[j]);
      EXPECT_EQ(c2[j], p[j] * x2[j] + (1 - p[j]) * x1[j]);
      EXPECT_GE(c1[j], std::min(x1[j], x2[j]));
      EXPECT_LE(c1[j], std::max(x1[j], x2[j]));
      EXPECT_GE(c2[j], std::min(x1[j], x2[j]));
      EXPECT_LE(c2[j], std::max(x1[j], x2[j]));
    }
    EXPECT_NEAR(w1.norm(), v1.norm(), 1e-13 * (1 + v1.norm()));
    EXPECT_NEAR(w2.norm(), v2.norm(), 1e-13 * (1 + v2.norm()));
    const VectorXd u = sum / sum.norm();
    EXPECT_LT((w1 - u * v1.norm()).norm(), 1e-13);
    EXPECT_LT((w2 - u * v2.norm()).norm(), 1e-13);
  }
}

TEST(Breed, RejectsSizeMismatch) {
  VectorXd x1 = VectorXd::Zero(2), x2 = VectorXd::Zero(2), v1 = x1, v2 = x2;
  EXPECT_THROW(timejerk::breed(VectorXd::Zero(3), x1, v1, x2, v2), std::invalid_argument);
}

std::vector<int> blocks(int particles, int subgroups) {
  std::vector<int> g(static_cast<std::size_t>(particles));
  for (int i = 0; i < particles; ++i) g[static_cast<std::size_t>(i)] = i * subgroups / particles;
  return g;
}

TEST(BreedingPairs, DisjointPairsOfValidIndices) {
  timejerk::Random random(3);
  const auto g = blocks(100, 4);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto pairs = timejerk::draw_breeding_pairs(g, 0.2, 0.1, random);
    std::set<std::size_t> seen;
    for (const auto& pair : pairs) {
      ASSERT_LT(pair.first, 100u);
      ASSERT_LT(pair.second, 100u);
      EXPECT_TRUE(seen.insert(pair.first).second);
      EXPECT_TRUE(seen.insert(pair.second).second);
    }
  }
}

TEST(BreedingPairs, PoolRateAndOddMember) {
  // The pool holds each particle with probability p_b and all but at most one member are paired.
  // Replays the pool draws (the first M uniforms) to know the pool independently.
  const auto g = blocks(50, 5);
  long bred = 0, pooled = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    timejerk::Random replay(seed), random(seed);
    int pool = 0;
    for (std::size_t i = 0; i < g.size(); ++i) pool += replay.uniform() < 0.3;
    const auto pairs = timejerk::draw_breeding_pairs(g, 0.3, 0.1, random);
    EXPECT_EQ(static_cast<int>(pairs.size()), pool / 2) << seed;
    bred += 2 * static_cast<long>(pairs.size());
    pooled += pool;
  }
  // 2000 x 50 particles at p_b = 0.3: expected 30000 pooled, sd ~145.
  EXPECT_NEAR(static_cast<double>(pooled), 30000.0, 800.0);
  EXPECT_GE(bred, pooled - 2000);
}

TEST(BreedingPairs, CrossProbabilityControlsMates) {
  const auto g = blocks(100, 4);
  auto cross_fraction = [&](double p_cross) {
    timejerk::Random random(5);
    long cross = 0, total = 0;
    for (int trial = 0; trial < 3000; ++trial)
      for (const auto& pair : timejerk::draw_breeding_pairs(g, 0.2, p_cross, random)) {
        cross += g[pair.first] != g[pair.second];
        ++total;
      }
    return static_cast<double>(cross) / static_cast<double>(total);
  };
  // p_cross = 0: a cross pair only when no same-subgroup mate was left (the fallback, ~12% here
  // with ~5 pool members per subgroup); p_cross = 1: same-subgroup pairs only as the fallback.
  EXPECT_LT(cross_fraction(0.0), 0.2);
  EXPECT_GT(cross_fraction(1.0), 0.8);
  const double mid = cross_fraction(0.5);
  EXPECT_GT(mid, 0.35);
  EXPECT_LT(mid, 0.65);
}

TEST(BreedingPairs, SingleSubgroupPairsEveryone) {
  timejerk::Random random(9);
  const std::vector<int> g(20, 0);
  const auto pairs = timejerk::draw_breeding_pairs(g, 1.0, 1.0, random);
  EXPECT_EQ(pairs.size(), 10u);
  const auto none = timejerk::draw_breeding_pairs(g, 0.0, 0.0, random);
  EXPECT_TRUE(none.empty());
}

}  // namespace
