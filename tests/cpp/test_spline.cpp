// JointSpline: interpolation, continuity, boundary values, polynomial reproduction, time
// scaling, finite differences, certified maxima and input validation.
#include "test_support.hpp"

#include "test_spline_support.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using timejerk::JointSpline;
using timejerk::testing::dense_max;
using timejerk::testing::random_dt;
using timejerk::testing::Rng;
using timejerk::testing::synthetic_waypoints;

using timejerk::testing::message_of;

Eigen::VectorXd scalar(double t) { return Eigen::VectorXd::Constant(1, t); }

// The rest-to-rest polynomial of degree k = 2m+1: S(0) = 0, S(1) = 1, S' = c tau^m (1-tau)^m,
// so S^(r)(0) = S^(r)(1) = 0 for r = 1..m: the spline with rest conditions must reproduce
// y0 + D S(t / T) exactly, whatever the knots.
struct Smoothstep {
  int k;
  std::vector<double> a;  // monomial coefficients of S
  explicit Smoothstep(int degree) : k(degree), a(degree + 1, 0.0) {
    const int m = (k - 1) / 2;
    double total = 0.0;
    for (int j = 0; j <= m; ++j) {
      const double c = timejerk::binomial(m, j) * (j % 2 ? -1.0 : 1.0) / (m + j + 1);
      a[m + j + 1] = c;
      total += c;
    }
    for (double& v : a) v /= total;
  }
  double operator()(double tau, int r) const { return timejerk::testing::polynomial(a, tau, r); }
};

TEST(JointSpline, InterpolatesTheWaypointsWithRestEnds) {
  Rng rng(31);
  for (int k : {3, 5, 7}) {
    const int N = 40;
    const Eigen::MatrixXd Q = synthetic_waypoints(N);
    const JointSpline s(Q, random_dt(N, rng), k);
    EXPECT_EQ(s.degree(), k);
    EXPECT_EQ(s.dof(), 6);
    EXPECT_EQ(s.intervals(), N);
    EXPECT_DOUBLE_EQ(s.duration(), s.dt().sum());
    EXPECT_EQ(s.times()[0], 0.0);
    EXPECT_LT((s.evaluate(s.times()) - Q).cwiseAbs().maxCoeff(), 1e-14);
    for (int r = 1; r <= (k - 1) / 2; ++r) {  // rest: exactly zero at both ends
      EXPECT_TRUE(s.evaluate(scalar(0.0), r).isZero(0.0)) << "k=" << k << " r=" << r;
      EXPECT_TRUE(s.evaluate(scalar(s.duration()), r).isZero(0.0)) << "k=" << k << " r=" << r;
    }
  }
}

// k = 3 only fixes the end velocity: its end acceleration is whatever the data give.
TEST(JointSpline, CubicCannotStopTheEndAcceleration) {
  Rng rng(32);
  const JointSpline s(synthetic_waypoints(20), random_dt(20, rng), 3);
  EXPECT_GT(s.evaluate(scalar(0.0), 2).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(JointSpline, IsContinuousUpToOrderKMinusOne) {
  Rng rng(33);
  for (int k : {3, 5, 7}) {
    const int N = 30;
    const JointSpline s(synthetic_waypoints(N), random_dt(N, rng), k);
    const Eigen::VectorXd knots = s.times().segment(1, N - 1);
    Eigen::VectorXd before(N - 1);
    for (int i = 0; i < N - 1; ++i) before[i] = std::nextafter(knots[i], 0.0);
    for (int r = 0; r <= k; ++r) {
      const double scale = dense_max(s, r, 1e-3).maxCoeff();
      const double jump = (s.evaluate(knots, r) - s.evaluate(before, r)).cwiseAbs().maxCoeff();
      if (r < k)
        EXPECT_LT(jump, 1e-9 * scale) << "k=" << k << " r=" << r;
      else  // the k-th derivative is piecewise constant and jumps
        EXPECT_GT(jump, 1e-2 * scale) << "k=" << k;
    }
  }
}

// On PSO-like knots (spacing ratio < 2) every derivative is reproduced; on knots spaced 10:1
// the first three (the ones that are limited) still are to 1e-7. The tolerances grow with r:
// the r-th derivative is an r-th difference of coefficients of size |y|, over h^r.
TEST(JointSpline, ReproducesTheRestToRestPolynomialOnAnyKnots) {
  Rng rng(34);
  struct Knots {
    double lo, hi;
    int orders;  // derivatives 0..orders-1 checked (0: all, 0..k)
    double tol[8];
  };
  const Knots cases[] = {{0.7, 1.3, 0, {1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-6, 1e-4}},
                         {0.2, 2.0, 4, {1e-11, 1e-10, 1e-9, 1e-7}}};
  for (const Knots& knots : cases)
    for (int k : {3, 5, 7}) {
      const Smoothstep S(k);
      const int orders = knots.orders ? knots.orders : k + 1;
      for (int trial = 0; trial < 40; ++trial) {
        const int N = rng.integer(1, 25), n = 3;
        const Eigen::VectorXd dt = random_dt(N, rng, 0.3, knots.lo, knots.hi);
        const JointSpline probe(Eigen::MatrixXd::Zero(N + 1, n), dt, k);
        const double T = probe.duration();
        const Eigen::VectorXd t = probe.times();
        Eigen::RowVectorXd y0(n), D(n);
        for (int p = 0; p < n; ++p) y0[p] = rng.uniform(-2, 2), D[p] = rng.uniform(-3, 3);
        Eigen::MatrixXd Q(N + 1, n);
        for (int i = 0; i <= N; ++i) Q.row(i) = y0 + D * S(t[i] / T, 0);
        const JointSpline s(Q, dt, k);
        for (int r = 0; r < orders; ++r) {
          double peak = 0.0;  // max |S^(r)| on [0, 1]
          for (int i = 0; i <= 1000; ++i) peak = std::max(peak, std::abs(S(i / 1000.0, r)));
          const double scale = D.cwiseAbs().maxCoeff() * std::pow(T, -r) * peak;
          for (int q = 0; q < 25; ++q) {
            const double tq = rng.uniform(0, T);
            const Eigen::RowVectorXd expected = (r == 0 ? y0 : Eigen::RowVectorXd::Zero(n)) +
                                                D * (S(tq / T, r) * std::pow(T, -r));
            EXPECT_LT((s.evaluate(scalar(tq), r) - expected).cwiseAbs().maxCoeff(),
                      knots.tol[r] * scale)
                << "k=" << k << " N=" << N << " r=" << r << " spacing " << knots.hi / knots.lo;
          }
        }
      }
    }
}

TEST(JointSpline, ConstantWaypointsGiveAConstant) {
  Rng rng(35);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(12, 2, 0.7);
  const JointSpline s(Q, random_dt(11, rng), 7);
  for (int r = 1; r <= 3; ++r) EXPECT_TRUE(s.max_abs(r).isZero(0.0));
  EXPECT_TRUE(s.jerk_integral().isZero(0.0));
  EXPECT_LT((s.max_abs(0).array() - 0.7).abs().maxCoeff(), 1e-12);  // the rounding margin
}

// t -> lambda t: the jerk integral scales by lambda^-5, the maxima by lambda^-d.
TEST(JointSpline, UniformTimeScaling) {
  Rng rng(36);
  for (int trial = 0; trial < 30; ++trial) {
    const int k = 3 + 2 * rng.integer(0, 2), N = rng.integer(2, 40);
    const Eigen::MatrixXd Q = synthetic_waypoints(N, 4);
    const Eigen::VectorXd dt = random_dt(N, rng);
    const double lambda = std::exp(rng.uniform(-1.5, 1.5));
    const JointSpline s(Q, dt, k), scaled(Q, lambda * dt, k);
    const Eigen::VectorXd jerk = s.jerk_integral() * std::pow(lambda, -5);
    EXPECT_LT((scaled.jerk_integral() - jerk).cwiseAbs().maxCoeff(), 1e-9 * jerk.maxCoeff());
    for (int d = 1; d <= 3; ++d) {
      const Eigen::VectorXd expected = s.max_abs(d) * std::pow(lambda, -d);
      // Both are certified bounds within 1e-6 of the truth.
      EXPECT_LT((scaled.max_abs(d) - expected).cwiseAbs().maxCoeff(), 3e-6 * expected.maxCoeff());
    }
  }
}

TEST(JointSpline, DerivativesMatchFiniteDifferences) {
  Rng rng(37);
  for (int k : {3, 5, 7}) {
    const int N = 20;
    const JointSpline s(synthetic_waypoints(N), random_dt(N, rng), k);
    for (int q = 0; q < 200; ++q) {
      const int j = rng.integer(0, N - 1);
      const double t = s.times()[j] + s.dt()[j] * rng.uniform(0.1, 0.9);
      const double h = 1e-5 * s.dt()[j];
      for (int r = 0; r < k; ++r) {
        const Eigen::MatrixXd fd =
            (s.evaluate(scalar(t + h), r) - s.evaluate(scalar(t - h), r)) / (2 * h);
        const double scale = dense_max(s, r + 1, 1e-2).maxCoeff() + 1e-12;
        EXPECT_LT((fd - s.evaluate(scalar(t), r + 1)).cwiseAbs().maxCoeff(), 1e-5 * scale)
            << "k=" << k << " r=" << r;
      }
    }
  }
}

TEST(JointSpline, JerkIntegralMatchesQuadratureOfEvaluate) {
  Rng rng(38);
  const int N = 15;
  const JointSpline s(synthetic_waypoints(N), random_dt(N, rng), 7);
  // Simpson on a fine grid per segment (the jerk^2 is a polynomial of degree 8 there).
  Eigen::VectorXd total = Eigen::VectorXd::Zero(6);
  for (int j = 0; j < N; ++j) {
    const int m = 400;
    for (int i = 0; i <= m; ++i) {
      const double w = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double t = std::min(s.times()[j] + s.dt()[j] * i / m, s.duration());
      const Eigen::ArrayXd jerk = s.evaluate(scalar(t), 3).row(0).transpose().array();
      total += (w * s.dt()[j] / (3.0 * m)) * jerk.square().matrix();
    }
  }
  EXPECT_LT((s.jerk_integral() - total).cwiseAbs().maxCoeff(), 1e-9 * total.maxCoeff());
}

// The bound is never below a 1 kHz sample, and above it by at most the tolerance plus the
// sampling error (max |q^(d+1)| * step / 2: the maximiser is within step/2 of a sample).
TEST(JointSpline, CertifiedMaximaBoundDenseSamples) {
  Rng rng(39);
  const double step = 1e-3;
  for (int k : {3, 5, 7}) {
    const int N = 50;
    const JointSpline s(synthetic_waypoints(N), random_dt(N, rng), k);
    for (int d = 0; d <= 3; ++d) {
      const Eigen::VectorXd bound = s.max_abs(d), sampled = dense_max(s, d, step);
      const Eigen::VectorXd slope =
          d + 1 <= k ? dense_max(s, d + 1, step) : Eigen::VectorXd::Zero(s.dof());
      for (int p = 0; p < s.dof(); ++p) {
        EXPECT_GE(bound[p], sampled[p]) << "k=" << k << " d=" << d;
        EXPECT_LE(bound[p], sampled[p] + 1e-6 * bound[p] + 1.01 * slope[p] * step / 2)
            << "k=" << k << " d=" << d;
      }
    }
  }
}

// One interval: the septic rest-to-rest polynomial. Its velocity peaks at T/2 with
// 35/16 D/T, where the knots (the only samples a knot-wise check sees) have zero velocity.
TEST(JointSpline, CertifiedMaximumCatchesThePeakBetweenKnots) {
  Eigen::MatrixXd Q(2, 1);
  Q << 0.2, 1.7;
  const double T = 1.3, D = 1.5;
  const JointSpline s(Q, scalar(T), 7);
  const double vpeak = 35.0 / 16.0 * D / T;
  EXPECT_TRUE(s.evaluate(s.times(), 1).isZero(0.0));
  EXPECT_GE(s.max_abs(1)[0], vpeak);
  EXPECT_LE(s.max_abs(1)[0], vpeak * (1 + 1e-6));
  for (int d = 2; d <= 3; ++d) {
    const double fine = dense_max(s, d, 1e-5)[0];
    EXPECT_GE(s.max_abs(d)[0], fine);
    EXPECT_LE(s.max_abs(d)[0], fine * (1 + 1e-6));
  }
}

TEST(JointSpline, RejectsMalformedInputNamingIt) {
  const Eigen::MatrixXd Q = synthetic_waypoints(4, 2);
  Eigen::VectorXd dt = Eigen::VectorXd::Constant(4, 0.5);
  EXPECT_EQ(message_of([&] { JointSpline(Q, dt, 4); }), "degree must be 3, 5 or 7, got 4");
  EXPECT_EQ(message_of([&] { JointSpline(Q, Eigen::VectorXd::Constant(3, 0.5)); }),
            "dt must have 4 entries, got 3");
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    dt[2] = bad;
    EXPECT_NE(message_of([&] { JointSpline(Q, dt); }).find("dt[2] must be finite and > 0"),
              std::string::npos);
  }
  dt[2] = 0.5;
  EXPECT_NE(message_of([&] { JointSpline(Q.topRows(1), dt.head(0)); }).find("waypoints"),
            std::string::npos);
  EXPECT_NE(message_of([&] { JointSpline(Eigen::MatrixXd(5, 0), dt); }).find("waypoints"),
            std::string::npos);
  Eigen::MatrixXd Qnan = Q;
  Qnan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { JointSpline(Qnan, dt); }), "waypoints[1, 1] must be finite, got nan");
  const JointSpline s(Q, dt);
  EXPECT_NE(message_of([&] { s.evaluate(scalar(2.5)); }).find("t must be in [0, T = 2]"),
            std::string::npos);
  EXPECT_NE(message_of([&] { s.evaluate(scalar(-1e-9)); }).find("t must be in"), std::string::npos);
  EXPECT_NE(message_of([&] { s.evaluate(scalar(std::numeric_limits<double>::quiet_NaN())); })
                .find("got nan"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { s.evaluate(scalar(1.0), 8); }), "derivative must be in 0..7, got 8");
  EXPECT_EQ(message_of([&] { s.max_abs(4); }), "derivative must be in 0..3, got 4");
  EXPECT_EQ(message_of([&] { s.bernstein(2, 0, 1); }), "joint must be in [0, 2), got 2");
  Eigen::MatrixXd Qbig = Q;
  Qbig(1, 0) = 1e308;
  Qbig(2, 0) = -1e308;
  EXPECT_EQ(message_of([&] { JointSpline(Qbig, dt); }),
            "waypoints[2, 0] - waypoints[1, 0] must be finite, got -inf");
}

// Finite waypoints whose spline overflows (a 1e306 rad step) must not come out as a spline whose
// NaN coefficients the certified maxima skip (they reported max |q'| = 0 here): timejerk::Error.
TEST(JointSpline, OverflowingSplineIsAnError) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(3, 2);
  Q(1, 0) = 1e306;
  const std::string what = message_of<timejerk::Error>(
      [&] { JointSpline(Q, Eigen::VectorXd::Constant(2, 1.0)); });
  EXPECT_NE(what.find("the spline of joint 0 is not finite"), std::string::npos) << what;
}

}  // namespace

namespace {

using timejerk::RowMatrixXd;
using timejerk::SplineBoundary;

// Moving ends: the interpolant of degree k restricted to [t_0, t_i] is the interpolant of its
// waypoints there with end derivatives 1..m taken from the whole (and likewise after t_i), so
// cutting a spline with given end states at any knot and solving both halves with the knot's
// state as their boundary must reproduce it.
TEST(JointSpline, MovingEndsCutAtAKnotGiveBothHalves) {
  Rng rng(1818);
  for (int degree : {5, 7}) {
    const int m = (degree - 1) / 2;
    for (int trial = 0; trial < 40; ++trial) {
      const int N = rng.integer(2, 10), n = rng.integer(1, 4);
      Eigen::MatrixXd q(N + 1, n);
      q.row(0).setZero();
      for (int i = 1; i <= N; ++i)
        for (int p = 0; p < n; ++p) q(i, p) = q(i - 1, p) + rng.uniform(-0.4, 0.4);
      Eigen::VectorXd dt(N);
      for (int j = 0; j < N; ++j) dt[j] = rng.uniform(0.2, 1.5);
      SplineBoundary b;
      b.start = RowMatrixXd::Zero(3, n);
      b.end = RowMatrixXd::Zero(3, n);
      for (int r = 0; r < m; ++r)
        for (int p = 0; p < n; ++p) {
          b.start(r, p) = rng.uniform(-1, 1);
          b.end(r, p) = rng.uniform(-1, 1);
        }
      const JointSpline whole(q, dt, degree, {}, b);
      // the end rows hold the given states
      for (int r = 0; r < m; ++r) {
        const Eigen::MatrixXd s = whole.evaluate(scalar(0.0), r + 1);
        const Eigen::MatrixXd e = whole.evaluate(scalar(whole.duration()), r + 1);
        for (int p = 0; p < n; ++p) {
          EXPECT_NEAR(s(0, p), b.start(r, p), 1e-9);
          EXPECT_NEAR(e(0, p), b.end(r, p), 1e-9);
        }
      }
      const int i = rng.integer(1, N - 1);
      const double ti = whole.times()[i];
      SplineBoundary left{b.start, RowMatrixXd::Zero(3, n)}, right{RowMatrixXd::Zero(3, n), b.end};
      for (int r = 0; r < m; ++r) {
        const Eigen::MatrixXd s = whole.evaluate(scalar(ti), r + 1);
        left.end.row(r) = s.row(0);
        right.start.row(r) = s.row(0);
      }
      const JointSpline a(q.topRows(i + 1), dt.head(i), degree, {}, left);
      const JointSpline c(q.bottomRows(N + 1 - i), dt.tail(N - i), degree, {}, right);
      for (int k = 0; k <= 20; ++k) {
        const double ta = std::min(ti * k / 20.0, a.duration());
        const double tc = std::min(c.duration() * k / 20.0, c.duration());
        for (int d = 0; d < 4; ++d) {
          const Eigen::MatrixXd wa = whole.evaluate(scalar(ta), d), ga = a.evaluate(scalar(ta), d);
          const Eigen::MatrixXd wc = whole.evaluate(scalar(std::min(ti + tc, whole.duration())), d);
          const Eigen::MatrixXd gc = c.evaluate(scalar(tc), d);
          for (int p = 0; p < n; ++p) {
            EXPECT_NEAR(ga(0, p), wa(0, p), 1e-8 * (1 + std::abs(wa(0, p))));
            EXPECT_NEAR(gc(0, p), wc(0, p), 1e-8 * (1 + std::abs(wc(0, p))));
          }
        }
      }
    }
  }
}

TEST(JointSpline, RefusesEndStatesItsDegreeCannotFix) {
  const Eigen::MatrixXd q = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  const Eigen::VectorXd dt = Eigen::VectorXd::Constant(1, 1.0);
  SplineBoundary b;
  b.start = RowMatrixXd::Zero(3, 1);
  b.start(1, 0) = 0.5;  // an acceleration: a cubic fixes velocities only
  EXPECT_THROW(JointSpline(q, dt, 3, {}, b), timejerk::ArgumentError);
  EXPECT_NO_THROW(JointSpline(q, dt, 5, {}, b));
  b.start(2, 0) = 0.5;  // a jerk: a quintic cannot fix it
  try {
    JointSpline(q, dt, 5, {}, b);
    ADD_FAILURE() << "no error";
  } catch (const timejerk::ArgumentError& e) {
    EXPECT_EQ(e.argument(), "start_jerk");
  }
  b.start.resize(2, 1);  // not (3, n)
  EXPECT_THROW(JointSpline(q, dt, 7, {}, b), timejerk::ArgumentError);
}

}  // namespace
