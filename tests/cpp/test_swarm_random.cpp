// Random: the standard's fixed mt19937_64 sequence and our portable conversions.
#include "optimize/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

TEST(Random, BitsAreTheStandardMt19937_64Sequence) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489).
  timejerk::Random random(5489u);
  std::uint64_t x = 0;
  for (int k = 0; k < 10000; ++k) x = random.bits();
  EXPECT_EQ(x, 9981545732273789042ull);
}

TEST(Random, UniformIsTheTop53BitsScaled) {
  timejerk::Random random(42);
  std::mt19937_64 engine(42);
  for (int k = 0; k < 1000; ++k) {
    const double u = random.uniform();
    EXPECT_EQ(u, std::ldexp(static_cast<double>(engine() >> 11), -53));
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Random, UniformRangeAndMoments) {
  timejerk::Random random(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = random.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // U(-2, 3): mean 0.5, variance 25/12; standard errors ~0.0032 and ~0.005 (5 sigma bounds).
  EXPECT_NEAR(mean, 0.5, 0.017);
  EXPECT_NEAR(var, 25.0 / 12.0, 0.03);
}

TEST(Random, IndexIsUniformChiSquare) {
  // 7 bins x 70000 draws; chi-square with 6 degrees of freedom stays below 22.46 (p = 0.001)
  // for a uniform generator; fixed seed, so the test is deterministic.
  timejerk::Random random(2024);
  const std::size_t bins = 7;
  const int n = 70000;
  std::vector<int> count(bins, 0);
  for (int k = 0; k < n; ++k) {
    const std::size_t i = random.index(bins);
    ASSERT_LT(i, bins);
    ++count[i];
  }
  double chi2 = 0.0;
  for (int c : count) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
  EXPECT_EQ(random.index(1), 0u);
}

TEST(Random, SameSeedSameStreamOtherSeedOtherStream) {
  timejerk::Random a(1), b(1), c(2);
  int differences = 0;
  for (int k = 0; k < 100; ++k) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differences += x != c.uniform();
  }
  EXPECT_EQ(differences, 100);
}

}  // namespace
