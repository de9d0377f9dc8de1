// The linear algebra under the spline: the block-tridiagonal factorisation against dense
// solves, the Hermite tables against polynomials, the pieces against their own definition.
#include "test_spline_support.hpp"
#include "timejerk/spline/block_tridiagonal.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using timejerk::BlockTridiagonal;
using timejerk::HermiteBasis;
using timejerk::kBernsteinStride;
using timejerk::RowMatrixXd;
using timejerk::SplineSystem;
using timejerk::testing::Rng;

// A random, well-conditioned SPD block-tridiagonal matrix: A = L L^T with L block lower
// bidiagonal and diagonally dominant, symmetrised exactly.
BlockTridiagonal random_spd(Rng& rng, int m, int blocks) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(m * blocks, m * blocks);
  for (int i = 0; i < blocks; ++i)
    for (int r = 0; r < m; ++r) {
      for (int c = 0; c < r; ++c) L(i * m + r, i * m + c) = rng.uniform(-0.3, 0.3);
      L(i * m + r, i * m + r) = rng.uniform(2.0, 3.0);
      if (i > 0)
        for (int c = 0; c < m; ++c) L(i * m + r, (i - 1) * m + c) = rng.uniform(-0.3, 0.3);
    }
  Eigen::MatrixXd A = L * L.transpose();
  A = (0.5 * (A + A.transpose())).eval();
  BlockTridiagonal T(m, blocks);
  for (int i = 0; i < blocks; ++i)
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) {
        T.diagonal(i)[r * m + c] = A(i * m + r, i * m + c);
        if (i + 1 < blocks) T.upper(i)[r * m + c] = A(i * m + r, (i + 1) * m + c);
      }
  return T;
}

TEST(BlockTridiagonal, SolvesLikeADenseCholesky) {
  Rng rng(21);
  for (int m = 1; m <= 5; ++m)
    for (int blocks : {1, 2, 7, 40})
      for (int cols : {1, 6, 7}) {
        BlockTridiagonal T = random_spd(rng, m, blocks);
        const Eigen::MatrixXd A = T.dense();
        ASSERT_EQ(A, A.transpose());
        T.factor();
        RowMatrixXd R(m * blocks, cols);
        for (Eigen::Index i = 0; i < R.size(); ++i) R.data()[i] = rng.uniform(-1, 1);
        const Eigen::MatrixXd expected = A.llt().solve(Eigen::MatrixXd(R));
        RowMatrixXd X = R;
        T.solve(X);
        const double scale = expected.cwiseAbs().maxCoeff();
        EXPECT_LT((Eigen::MatrixXd(X) - expected).cwiseAbs().maxCoeff(), 1e-11 * scale)
            << "m=" << m << " blocks=" << blocks << " cols=" << cols;
        EXPECT_LT((A * Eigen::MatrixXd(X) - Eigen::MatrixXd(R)).cwiseAbs().maxCoeff(), 1e-11);
        // The Schur complements' inverses are reachable (for an adjoint solve later).
        const Eigen::MatrixXd S0 = A.topLeftCorner(m, m);
        EXPECT_TRUE((T.schur_inverse(0) * S0).isIdentity(1e-10));
      }
}

TEST(BlockTridiagonal, RejectsIndefiniteMatricesAndMisuse) {
  BlockTridiagonal T(2, 3);
  EXPECT_THROW(T.solve(nullptr, 1), timejerk::Error);  // before factor()
  for (int i = 0; i < 3; ++i) {
    T.diagonal(i)[0] = T.diagonal(i)[3] = 1.0;
    T.diagonal(i)[1] = T.diagonal(i)[2] = 2.0;  // eigenvalues -1, 3
  }
  EXPECT_THROW(T.factor(), timejerk::Error);
  EXPECT_FALSE(T.factored());
  EXPECT_THROW(BlockTridiagonal(0, 3), std::invalid_argument);
  EXPECT_THROW(BlockTridiagonal(9, 3), std::invalid_argument);
  EXPECT_THROW(BlockTridiagonal(2, -1), std::invalid_argument);
  BlockTridiagonal empty(3, 0);
  empty.factor();
  EXPECT_TRUE(empty.factored());
}

const auto poly = timejerk::testing::polynomial;

// Any polynomial of degree <= k is reproduced from its end data by the unit-interval tables,
// and its energy int (p^(m+1))^2 equals d^T E d.
TEST(HermiteBasis, ReproducesPolynomialsAndTheirEnergy) {
  Rng rng(22);
  for (int k : {3, 5, 7}) {
    const HermiteBasis& B = HermiteBasis::get(k);
    const int m = (k - 1) / 2;
    ASSERT_EQ(B.degree, k);
    ASSERT_EQ(B.order, m);
    EXPECT_TRUE(B.jerk_gram.isApprox(timejerk::bernstein_gram(k - 3), 0.0));
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> a(rng.integer(1, k + 1));
      for (double& v : a) v = rng.uniform(-1, 1);
      Eigen::VectorXd d(2 * m + 2);
      for (int r = 0; r <= m; ++r) {
        d[r] = poly(a, 0.0, r);
        d[m + 1 + r] = poly(a, 1.0, r);
      }
      const Eigen::VectorXd c = B.to_bernstein * d;
      for (double s : {0.0, 0.13, 0.5, 0.77, 1.0})
        EXPECT_NEAR(timejerk::bernstein_value(c.data(), k + 1, s), poly(a, s, 0), 1e-13);
      // int_0^1 (p^(m+1))^2 by the exact monomial product integral.
      double energy = 0.0;
      for (int i = m + 1; i < static_cast<int>(a.size()); ++i)
        for (int j = m + 1; j < static_cast<int>(a.size()); ++j) {
          double fi = 1.0, fj = 1.0;
          for (int q = 0; q <= m; ++q) fi *= i - q, fj *= j - q;
          energy += a[i] * a[j] * fi * fj / (i + j - 2 * (m + 1) + 1);
        }
      EXPECT_NEAR(d.dot(B.energy * d), energy, 1e-10 * (1 + energy));
    }
  }
  EXPECT_THROW(HermiteBasis::get(4), std::invalid_argument);
}

// pieces(), scan() and segment_coefficients() agree bit for bit, and the scan is exactly the
// hull and end-value pass it stands for.
TEST(SplineSystem, PiecesScanAndSegmentsAgree) {
  Rng rng(23);
  for (int k : {3, 5, 7})
    for (int n : {1, 5, 6}) {
      const int N = 17;
      const Eigen::MatrixXd Q = timejerk::testing::synthetic_waypoints(N, n);
      const Eigen::VectorXd dt = timejerk::testing::random_dt(N, rng);
      SplineSystem system(k);
      system.assemble(dt);
      RowMatrixXd increments, derivatives;
      SplineSystem::increments(Q, increments);
      system.solve(increments, derivatives);
      std::vector<double> pieces(timejerk::pieces_size(N, n)), jerk(n), jerk2(n);
      std::vector<double> hulls(3 * N * n), lowers(3 * n);
      system.pieces(increments, derivatives, pieces.data(), jerk.data());
      system.scan(increments, derivatives, jerk2.data(), hulls.data(), lowers.data());
      for (int p = 0; p < n; ++p) EXPECT_EQ(jerk[p], jerk2[p]);
      for (int d = 0; d <= 3; ++d)
        for (int p = 0; p < n; ++p) {
          double lower = 0.0;
          for (int j = 0; j < N; ++j) {
            double c[kBernsteinStride];
            system.segment_coefficients(increments, derivatives, j, p, d, c);
            double hull = 0.0;
            for (int i = 0; i <= k - d; ++i) {
              const double stored = pieces[((d * N + j) * kBernsteinStride + i) * n + p];
              ASSERT_EQ(stored, c[i]) << "k=" << k << " d=" << d << " j=" << j << " i=" << i;
              hull = std::max(hull, std::abs(c[i]));
            }
            lower = std::max({lower, std::abs(c[0]), std::abs(c[k - d])});
            if (d > 0) EXPECT_EQ(hulls[((d - 1) * N + j) * n + p], hull);
          }
          if (d > 0) EXPECT_EQ(lowers[(d - 1) * n + p], lower);
        }
      // maxima() from the scan = certified_max_abs on the stored pieces, bit for bit.
      for (int d = 1; d <= 3; ++d) {
        std::vector<timejerk::MaxAbsResult> a(n), b(n);
        system.maxima(increments, derivatives, hulls.data(), lowers.data(), d, nullptr, a.data());
        timejerk::certified_max_abs(pieces.data() + d * N * kBernsteinStride * n, N, k + 1 - d, n,
                                    nullptr, b.data());
        for (int p = 0; p < n; ++p) {
          EXPECT_EQ(a[p].bound, b[p].bound) << "k=" << k << " d=" << d;
          EXPECT_EQ(a[p].lower, b[p].lower);
        }
      }
    }
}

TEST(SplineSystem, KnotDerivativesVanishAtTheEnds) {
  Rng rng(24);
  const int N = 9, n = 3;
  for (int k : {3, 5, 7}) {
    SplineSystem system(k);
    system.assemble(timejerk::testing::random_dt(N, rng));
    RowMatrixXd increments, derivatives;
    SplineSystem::increments(timejerk::testing::synthetic_waypoints(N, n), increments);
    system.solve(increments, derivatives);
    const int m = (k - 1) / 2;
    ASSERT_EQ(derivatives.rows(), (N + 1) * m);
    EXPECT_TRUE(derivatives.topRows(m).isZero(0.0));
    EXPECT_TRUE(derivatives.bottomRows(m).isZero(0.0));
    EXPECT_GT(derivatives.middleRows(m, (N - 1) * m).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_EQ(system.matrix().blocks(), N - 1);
    EXPECT_EQ(system.matrix().block_size(), m);
  }
}

}  // namespace
