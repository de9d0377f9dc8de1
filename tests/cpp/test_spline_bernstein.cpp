// Bernstein tools and the certified maximum: against explicit sums, numerical quadrature,
// dense sampling and constructed maxima between samples.
#include "test_spline_support.hpp"
#include "timejerk/spline/bernstein.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using timejerk::bernstein_value;
using timejerk::certified_max_abs;
using timejerk::kBernsteinStride;
using timejerk::MaxAbsOptions;
using timejerk::MaxAbsResult;
using timejerk::testing::Rng;

// p(s) = sum_i c_i C(n,i) s^i (1-s)^(n-i), summed directly.
double explicit_value(const std::vector<double>& c, double s) {
  const int n = static_cast<int>(c.size()) - 1;
  double v = 0.0;
  for (int i = 0; i <= n; ++i)
    v += c[i] * timejerk::binomial(n, i) * std::pow(s, i) * std::pow(1.0 - s, n - i);
  return v;
}

// Gauss-Legendre nodes and weights on [0, 1] (Golub-Welsch).
void gauss_legendre(int n, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) J(i, i - 1) = J(i - 1, i) = i / std::sqrt(4.0 * i * i - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J);
  x = (eig.eigenvalues().array() + 1.0) / 2.0;
  w = eig.eigenvectors().row(0).transpose().array().square();  // sums to 1 on [0, 1]
}

std::vector<double> random_coefficients(Rng& rng, int n_coef) {
  std::vector<double> c(n_coef);
  for (double& v : c) v = rng.uniform(-1.0, 1.0);
  return c;
}

double dense_max(const std::vector<double>& c, int samples) {
  double m = 0.0;
  for (int i = 0; i <= samples; ++i)
    m = std::max(m, std::abs(bernstein_value(c.data(), static_cast<int>(c.size()),
                                             static_cast<double>(i) / samples)));
  return m;
}

// Bernstein coefficients (degree n) of the monomial polynomial sum_k a_k s^k (k <= n):
// s^k = sum_{i >= k} C(i,k) / C(n,k) B_i^n.
std::vector<double> from_monomials(const std::vector<double>& a, int n) {
  std::vector<double> c(n + 1, 0.0);
  for (int k = 0; k < static_cast<int>(a.size()); ++k)
    for (int i = k; i <= n; ++i) c[i] += a[k] * timejerk::binomial(i, k) / timejerk::binomial(n, k);
  return c;
}

TEST(Bernstein, BinomialIsExact) {
  EXPECT_EQ(timejerk::binomial(7, 3), 35.0);
  EXPECT_EQ(timejerk::binomial(14, 7), 3432.0);
  EXPECT_EQ(timejerk::binomial(5, 0), 1.0);
  EXPECT_EQ(timejerk::binomial(5, 6), 0.0);
}

TEST(Bernstein, ValueMatchesTheExplicitSum) {
  Rng rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto c = random_coefficients(rng, rng.integer(1, 8));
    const double s = rng.uniform();
    EXPECT_NEAR(bernstein_value(c.data(), static_cast<int>(c.size()), s), explicit_value(c, s),
                1e-14);
  }
}

TEST(Bernstein, SplitReparametrisesBothHalves) {
  Rng rng(12);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto c = random_coefficients(rng, rng.integer(1, 8));
    const int nc = static_cast<int>(c.size());
    double left[kBernsteinStride], right[kBernsteinStride];
    timejerk::bernstein_split(c.data(), nc, left, right);
    const double s = rng.uniform();
    EXPECT_NEAR(bernstein_value(left, nc, s), explicit_value(c, s / 2), 1e-14);
    EXPECT_NEAR(bernstein_value(right, nc, s), explicit_value(c, (1 + s) / 2), 1e-14);
  }
}

TEST(Bernstein, GramMatchesQuadrature) {
  Eigen::VectorXd x, w;
  gauss_legendre(12, x, w);  // exact to degree 23 >= 2 * 7
  for (int n = 0; n <= 7; ++n) {
    const Eigen::MatrixXd G = timejerk::bernstein_gram(n);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        std::vector<double> ei(n + 1, 0.0), ej(n + 1, 0.0);
        ei[i] = ej[j] = 1.0;
        double q = 0.0;
        for (int k = 0; k < x.size(); ++k)
          q += w[k] * explicit_value(ei, x[k]) * explicit_value(ej, x[k]);
        EXPECT_NEAR(G(i, j), q, 1e-14) << "n=" << n << " i=" << i << " j=" << j;
      }
  }
  EXPECT_THROW(timejerk::bernstein_gram(-1), std::invalid_argument);
}

// Thousands of random piecewise polynomials: the bound is never below a dense sample and at
// most the tolerance (plus the sample's own error) above it.
TEST(CertifiedMax, BoundsDenseSamplesOfRandomPolynomials) {
  Rng rng(13);
  for (int trial = 0; trial < 3000; ++trial) {
    const int nc = rng.integer(1, 8), segments = rng.integer(1, 4);
    std::vector<double> packed(segments * kBernsteinStride, 0.0);
    double sampled = 0.0;
    for (int j = 0; j < segments; ++j) {
      const auto c = random_coefficients(rng, nc);
      std::copy(c.begin(), c.end(), packed.begin() + j * kBernsteinStride);
      sampled = std::max(sampled, dense_max(c, 4000));
    }
    const MaxAbsResult r = certified_max_abs(packed.data(), kBernsteinStride, segments, nc);
    ASSERT_GE(r.bound, sampled) << "trial " << trial;
    // Sampling error of 4000 points on [0, 1]: |p''| <= n (n-1) * 2 * max|c| < 100, h^2/8.
    EXPECT_LE(r.bound, sampled * (1 + 1e-6) + 100.0 / (8.0 * 4000 * 4000)) << "trial " << trial;
    EXPECT_LE(r.lower, r.bound);
    EXPECT_TRUE(r.converged);
  }
}

// p(s) = 1 - 4 (s - 0.37)^2 in degree 6: the maximum 1 at s = 0.37 is no sample of a dyadic
// grid, and the control polygon overshoots it (hull bound > 1), so the bound must come from
// refinement; it must land on 1 and decide a limit 1e-9 away on either side.
TEST(CertifiedMax, CatchesAMaximumBetweenSamplesAndDecidesNearLimits) {
  const double s0 = 0.37;
  const auto c = from_monomials({1 - 4 * s0 * s0, 8 * s0, -4.0}, 6);
  EXPECT_GT(*std::max_element(c.begin(), c.end()), 1.0 + 1e-3);
  const MaxAbsResult plain = certified_max_abs(c.data(), kBernsteinStride, 1, 7);
  EXPECT_GE(plain.bound, 1.0);
  EXPECT_LE(plain.bound, 1.0 + 1e-6);
  // Coarse samples (the end values and the midpoint) all miss it by far.
  EXPECT_LT(std::abs(bernstein_value(c.data(), 7, 0.5)), 1.0 - 0.05);
  const MaxAbsResult above = certified_max_abs(c.data(), kBernsteinStride, 1, 7, 1.0 + 1e-9);
  EXPECT_TRUE(above.decided);
  EXPECT_LE(above.bound, 1.0 + 1e-9);  // feasible: refined below the tolerance until decided
  const MaxAbsResult below = certified_max_abs(c.data(), kBernsteinStride, 1, 7, 1.0 - 1e-9);
  EXPECT_TRUE(below.decided);
  EXPECT_GT(below.lower, 1.0 - 1e-9);  // infeasible: a value above the limit was found
}

// A constant exactly at the limit cannot be decided (the bound carries the rounding margin):
// at the work cap the bound stays certified and above the limit, i.e. infeasible.
TEST(CertifiedMax, UndecidableCasesEndConservatively) {
  const std::vector<double> c(6, 0.75);
  MaxAbsOptions options;
  options.max_splits = 50;
  const MaxAbsResult r = certified_max_abs(c.data(), kBernsteinStride, 1, 6, 0.75, options);
  EXPECT_FALSE(r.decided);
  EXPECT_GT(r.bound, 0.75);
  EXPECT_LE(r.splits, 50);
}

TEST(CertifiedMax, InterleavedColumnsMatchSingleColumns) {
  Rng rng(14);
  const int segments = 30, columns = 6;
  for (int nc = 1; nc <= 8; ++nc) {
    std::vector<double> packed(segments * kBernsteinStride * columns, 0.0);
    for (double& v : packed) v = rng.uniform(-2.0, 2.0);
    std::vector<double> limits(columns);
    for (int p = 0; p < columns; ++p) limits[p] = rng.uniform(1.0, 2.5);
    std::vector<MaxAbsResult> all(columns);
    certified_max_abs(packed.data(), segments, nc, columns, limits.data(), all.data());
    for (int p = 0; p < columns; ++p) {
      std::vector<double> single(segments * kBernsteinStride);
      for (int j = 0; j < segments; ++j)
        for (int i = 0; i < nc; ++i)
          single[j * kBernsteinStride + i] = packed[(j * kBernsteinStride + i) * columns + p];
      const MaxAbsResult one =
          certified_max_abs(single.data(), kBernsteinStride, segments, nc, limits[p]);
      EXPECT_EQ(one.bound, all[p].bound);
      EXPECT_EQ(one.lower, all[p].lower);
      EXPECT_EQ(one.decided, all[p].decided);
      // refine_max_abs over all segments as candidates, with the end values as lower bound.
      std::vector<double> hulls(segments);
      double lower = 0.0;
      for (int j = 0; j < segments; ++j) {
        const double* c = single.data() + j * kBernsteinStride;
        hulls[j] = 0.0;
        for (int i = 0; i < nc; ++i) hulls[j] = std::max(hulls[j], std::abs(c[i]));
        lower = std::max({lower, std::abs(c[0]), std::abs(c[nc - 1])});
      }
      const MaxAbsResult refined =
          timejerk::refine_max_abs(single.data(), hulls.data(), segments, nc, lower, limits[p]);
      EXPECT_GE(refined.bound, one.lower);
      EXPECT_LE(refined.bound, one.bound * (1 + 1e-6) + 1e-15);
    }
  }
}

TEST(CertifiedMax, RejectsBadArguments) {
  const std::vector<double> c(8, 1.0);
  EXPECT_THROW(certified_max_abs(c.data(), kBernsteinStride, 1, 0), std::invalid_argument);
  EXPECT_THROW(certified_max_abs(c.data(), kBernsteinStride, 1, 9), std::invalid_argument);
  EXPECT_THROW(certified_max_abs(c.data(), kBernsteinStride, -1, 3), std::invalid_argument);
  EXPECT_THROW(certified_max_abs(c.data(), 2, 2, 3), std::invalid_argument);
  EXPECT_THROW(certified_max_abs(c.data(), kBernsteinStride, 1, 3,
                                 std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  MaxAbsOptions bad;
  bad.relative_tolerance = 0.0;
  EXPECT_THROW(certified_max_abs(c.data(), kBernsteinStride, 1, 3, 1.0, bad),
               std::invalid_argument);
  const double h = 1.0;
  EXPECT_THROW(timejerk::refine_max_abs(c.data(), &h, 1, 3, -1.0), std::invalid_argument);
}

}  // namespace
