// The templated recursive Newton-Euler against KDL's, its interval enclosures against point
// evaluations inside their boxes, its dual-number partials against KDL's mass matrix and finite
// differences, the certified torque bound against dense samples of the trajectory, and the
// planner rows' skip of intervals proven far below their limits.
#include "timejerk/dynamics/dynamics.hpp"
#include "timejerk/objective/torque_bound.hpp"
#include "timejerk/objective/torque_constraint.hpp"

#include "test_robot_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace timejerk {
namespace {

using testing::mixed_urdf;

using testing::uniform;

DynamicsSettings loaded() {
  DynamicsSettings s;
  s.payload.mass = 4.0;
  s.payload.center_of_mass << 0.02, -0.01, 0.08;
  s.payload.inertia = Eigen::Vector3d(0.01, 0.02, 0.015).asDiagonal();
  s.viscous = Eigen::VectorXd::Constant(1, 0.6);
  s.coulomb = Eigen::VectorXd::Constant(1, 1.5);
  s.gravity << 0.3, -0.2, -9.81;
  return s;
}

TEST(TemplatedRne, EqualsKdlToRounding) {
  std::mt19937 rng(5);
  for (const Robot& r : {Robot::ur5e(), Robot::ur10e(), Robot::ur3()}) {
    const Dynamics d(r, loaded());
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::VectorXd q = uniform(rng, 6, 3.1), qd = uniform(rng, 6, 3.0),
                            qdd = uniform(rng, 6, 10.0);
      const Eigen::VectorXd kdl = d.inverse_dynamics(q, qd, qdd);
      Eigen::VectorXd ours(6);
      d.evaluate(q.data(), qd.data(), qdd.data(), ours.data());
      EXPECT_LT((ours - kdl).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + kdl.cwiseAbs().maxCoeff()))
          << r.name();
      // a degenerate box: the enclosure is the value, to rounding
      std::vector<Interval> Q(6), V(6), A(6), T(6);
      for (int k = 0; k < 6; ++k) Q[k] = q[k], V[k] = qd[k], A[k] = qdd[k];
      d.enclose(Q.data(), V.data(), A.data(), T.data());
      for (int k = 0; k < 6; ++k) {
        EXPECT_LE(T[k].lo, kdl[k] + 1e-12 * (1.0 + std::abs(kdl[k])));
        EXPECT_GE(T[k].hi, kdl[k] - 1e-12 * (1.0 + std::abs(kdl[k])));
        EXPECT_LT(T[k].width(), 1e-11 * (1.0 + kdl.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST(TemplatedRne, PrismaticAndFixedJointsOfAUrdfChainEqualKdl) {
  const Robot r = Robot::from_urdf(mixed_urdf, "base", "e");
  ASSERT_EQ(r.dof(), 4);
  DynamicsSettings s = loaded();
  const Dynamics d(r, s);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd q = uniform(rng, 4, 1.0), qd = uniform(rng, 4, 2.0),
                          qdd = uniform(rng, 4, 5.0);
    const Eigen::VectorXd kdl = d.inverse_dynamics(q, qd, qdd);
    Eigen::VectorXd ours(4);
    d.evaluate(q.data(), qd.data(), qdd.data(), ours.data());
    EXPECT_LT((ours - kdl).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + kdl.cwiseAbs().maxCoeff()));
    Eigen::VectorXd tau;
    Eigen::MatrixXd dq, dqd, M;
    d.partials(q, qd, qdd, tau, dq, dqd, M);
    EXPECT_LT((M - d.mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + M.norm()));
  }
}

TEST(TemplatedRne, QuadraticFormAtFixedPositionsEqualsNewtonEuler) {
  // tau = g(q) + M(q) q'' + sum c_kl q'_k q'_l + friction, its terms from the Newton-Euler at q:
  // equal to it (and KDL's) at any rates, with payload, friction and a tilted gravity, on UR
  // arms and the mixed revolute / prismatic / fixed chain.
  std::mt19937 rng(21);
  const Robot mixed = Robot::from_urdf(mixed_urdf, "base", "e");
  for (const Robot& r : {Robot::ur5e(), Robot::ur10e(), mixed}) {
    const Dynamics d(r, loaded());
    const int n = r.dof();
    ASSERT_EQ(d.form_size(), n + n * n + n * (n * (n + 1) / 2));
    std::vector<double> form(static_cast<std::size_t>(d.form_size()));
    for (int trial = 0; trial < 100; ++trial) {
      const Eigen::VectorXd q = uniform(rng, n, 3.0);
      d.quadratic_form(q.data(), form.data());
      for (int rates = 0; rates < 5; ++rates) {
        const Eigen::VectorXd qd = uniform(rng, n, 3.0), qdd = uniform(rng, n, 20.0);
        Eigen::VectorXd ours(n), rne(n);
        d.evaluate_form(form.data(), qd.data(), qdd.data(), ours.data());
        d.evaluate(q.data(), qd.data(), qdd.data(), rne.data());
        const Eigen::VectorXd kdl = d.inverse_dynamics(q, qd, qdd);
        const double scale = 1.0 + kdl.cwiseAbs().maxCoeff();
        EXPECT_LT((ours - rne).cwiseAbs().maxCoeff(), 1e-12 * scale) << r.name();
        EXPECT_LT((ours - kdl).cwiseAbs().maxCoeff(), 1e-12 * scale) << r.name();
      }
      // its M is the mass matrix
      const Eigen::Map<const Eigen::MatrixXd> M(form.data() + n, n, n);
      EXPECT_LT((M - d.mass_matrix(q)).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + M.norm()));
    }
  }
}

TEST(TemplatedRne, IntervalBoxesEncloseEveryPointInside) {
  std::mt19937 rng(13);
  const Dynamics d(Robot::ur10e(), loaded());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double width = std::pow(10.0, -3.0 * unit(rng));  // 1e-3 .. 1
    const Eigen::VectorXd q = uniform(rng, 6, 3.0), qd = uniform(rng, 6, 2.0),
                          qdd = uniform(rng, 6, 8.0);
    std::vector<Interval> Q(6), V(6), A(6), T(6);
    for (int k = 0; k < 6; ++k) {
      Q[k] = Interval(q[k], q[k] + width);
      V[k] = Interval(qd[k] - width, qd[k] + width);
      A[k] = Interval(qdd[k], qdd[k] + 3 * width);
    }
    d.enclose(Q.data(), V.data(), A.data(), T.data());
    for (int sample = 0; sample < 50; ++sample) {
      Eigen::VectorXd x(6), v(6), a(6);
      for (int k = 0; k < 6; ++k) {
        x[k] = Q[k].lo + unit(rng) * Q[k].width();
        v[k] = V[k].lo + unit(rng) * V[k].width();
        a[k] = A[k].lo + unit(rng) * A[k].width();
      }
      if (sample == 0) x = q, v = qd, a = qdd;  // a corner
      const Eigen::VectorXd tau = d.inverse_dynamics(x, v, a);
      for (int k = 0; k < 6; ++k) {
        EXPECT_GE(tau[k], T[k].lo) << trial;
        EXPECT_LE(tau[k], T[k].hi) << trial;
      }
    }
  }
}

TEST(TemplatedRne, IntervalSinCosEncloseTheirExtrema) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0), w(0.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = u(rng), b = a + w(rng);
    const Interval s = sin(Interval(a, b)), c = cos(Interval(a, b));
    for (int k = 0; k <= 400; ++k) {
      const double x = std::min(a + (b - a) * k / 400.0, b);
      EXPECT_LE(s.lo, std::sin(x));
      EXPECT_GE(s.hi, std::sin(x));
      EXPECT_LE(c.lo, std::cos(x));
      EXPECT_GE(c.hi, std::cos(x));
    }
  }
}

TEST(TemplatedRne, DualPartialsEqualMassMatrixAndFiniteDifferences) {
  std::mt19937 rng(17);
  DynamicsSettings s = loaded();
  s.coulomb.resize(0);  // smooth: the differences below stay exact
  const Dynamics d(Robot::ur10e(), s);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = uniform(rng, 6, 3.0), qd = uniform(rng, 6, 2.0),
                          qdd = uniform(rng, 6, 5.0);
    Eigen::VectorXd tau;
    Eigen::MatrixXd dq, dqd, M;
    d.partials(q, qd, qdd, tau, dq, dqd, M);
    const Eigen::MatrixXd kdl_mass = d.mass_matrix(q);
    EXPECT_LT((M - kdl_mass).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + kdl_mass.norm()));
    EXPECT_LT((tau - d.inverse_dynamics(q, qd, qdd)).cwiseAbs().maxCoeff(), 1e-10);
    for (int i = 0; i < 6; ++i) {
      const double h = 1e-6;
      Eigen::VectorXd a = q, b = q;
      a[i] += h, b[i] -= h;
      const Eigen::VectorXd fd =
          (d.inverse_dynamics(a, qd, qdd) - d.inverse_dynamics(b, qd, qdd)) / (2 * h);
      EXPECT_LT((fd - dq.col(i)).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + fd.norm()));
      Eigen::VectorXd va = qd, vb = qd;
      va[i] += 1.0, vb[i] -= 1.0;  // tau is quadratic in qd: the central difference is exact
      const Eigen::VectorXd fv =
          (d.inverse_dynamics(q, va, qdd) - d.inverse_dynamics(q, vb, qdd)) / 2.0;
      EXPECT_LT((fv - dqd.col(i)).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + fv.norm()));
    }
  }
}

// A random smooth joint path of N intervals for n joints.
Eigen::MatrixXd random_path(std::mt19937& rng, int N, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd W(N + 1, n);
  W.row(0) = uniform(rng, n, 1.5).transpose();
  for (int i = 1; i <= N; ++i)
    for (int k = 0; k < n; ++k) W(i, k) = W(i - 1, k) + 0.6 * u(rng);
  return W;
}

TEST(TorqueBound, CoversDenseSamplesAndIsTight) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.15, 0.5);
  for (int trial = 0; trial < 12; ++trial) {
    const int degree = trial % 2 ? 5 : 7, N = 4 + trial % 5;
    const Robot r = trial % 3 ? Robot::ur10e() : Robot::ur5e();
    const Eigen::MatrixXd W = random_path(rng, N, 6);
    Eigen::VectorXd dt(N);
    for (int i = 0; i < N; ++i) dt[i] = u(rng);
    const JointSpline spline(W, dt, degree);
    DynamicsSettings s = loaded();
    if (trial % 4 == 0) s.coulomb.resize(0);
    // limits near the trajectory's torques, so that the bound must decide them
    const TorqueConstraint torque(Dynamics(r, s), r.effort_limits() * 0.3);
    const TorqueBound b = certify_torque(torque, spline);
    EXPECT_TRUE(b.converged) << trial;
    // 10 kHz samples
    const int samples = static_cast<int>(spline.duration() * 1e4) + 1;
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(samples, 0.0, spline.duration());
    const Eigen::MatrixXd Q = spline.evaluate(t, 0), V = spline.evaluate(t, 1),
                          A = spline.evaluate(t, 2);
    Eigen::VectorXd peak = Eigen::VectorXd::Zero(6);
    for (int k = 0; k < samples; ++k) {
      const Eigen::VectorXd tau = torque.dynamics().inverse_dynamics(
          Q.row(k).transpose(), V.row(k).transpose(), A.row(k).transpose());
      peak = peak.cwiseMax((tau.cwiseAbs().array() / torque.torque_max().array()).matrix());
    }
    for (int p = 0; p < 6; ++p) {
      EXPECT_GE(b.bound[p], peak[p]) << "trial " << trial << " joint " << p;
      EXPECT_LE(b.bound[p], b.ratio[p] + 1e-3 * std::max(b.ratio[p], 0.01) + 1e-12);
      // the attained value is the trajectory's torque at its time, and dense samples come
      // close to it
      const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, b.time[p]);
      const Eigen::VectorXd tau = torque.dynamics().inverse_dynamics(
          spline.evaluate(at, 0).row(0).transpose(), spline.evaluate(at, 1).row(0).transpose(),
          spline.evaluate(at, 2).row(0).transpose());
      EXPECT_NEAR(tau[p], b.torque[p], 1e-9 * (1.0 + std::abs(tau[p])));
      EXPECT_NEAR(std::abs(b.torque[p]) / torque.torque_max()[p], b.ratio[p], 1e-15);
      EXPECT_GE(b.ratio[p], peak[p] * (1.0 - 1e-3)) << "trial " << trial << " joint " << p;
    }
  }
}

TEST(TorqueBound, BadOptionsAndSizesNameTheArgument) {
  const Robot r = Robot::ur5e();
  const TorqueConstraint torque(Dynamics(r), r.effort_limits());
  std::mt19937 rng(1);
  const JointSpline three(random_path(rng, 3, 3), Eigen::VectorXd::Constant(3, 0.3));
  EXPECT_THROW(certify_torque(torque, three), std::invalid_argument);
  const JointSpline six(random_path(rng, 3, 6), Eigen::VectorXd::Constant(3, 0.3));
  TorqueBoundOptions o;
  o.relative_tolerance = 0.0;
  EXPECT_THROW(certify_torque(torque, six, o), std::invalid_argument);
  o = {};
  o.max_boxes = 0;
  EXPECT_THROW(certify_torque(torque, six, o), std::invalid_argument);
  // at a tiny work cap the bound is still certified, only looser
  o.max_boxes = 3;
  const TorqueBound capped = certify_torque(torque, six, o), full = certify_torque(torque, six);
  EXPECT_FALSE(capped.converged);
  for (int p = 0; p < 6; ++p) EXPECT_GE(capped.bound[p], full.ratio[p]);
}

}  // namespace
}  // namespace timejerk

namespace timejerk {
namespace {

TEST(TorqueConstraint, PenalizedGradientMatchesFiniteDifferencesOfTheWeightedRows) {
  std::mt19937 rng(29);
  const int N = 10;
  const Eigen::MatrixXd W = random_path(rng, N, 6);
  const TimeJerkObjective objective(W, Eigen::VectorXd::Constant(1, 3.0),
                                    Eigen::VectorXd::Constant(1, 10.0));
  DynamicsSettings s = loaded();
  s.coulomb.resize(0);
  const TorqueConstraint torque(Dynamics(Robot::ur10e(), s), Robot::ur10e().effort_limits() * 0.3);
  std::uniform_real_distribution<double> u(0.2, 0.4), wu(0.5, 2.0);
  Eigen::VectorXd dt(N), weight(N);
  for (int i = 0; i < N; ++i) dt[i] = u(rng), weight[i] = wu(rng);
  // a linear penalty: P = weight . c, so dP/ddt = sum_j weight_j dc_j/ddt
  const LimitPenalty linear = [&](const Eigen::VectorXd& c, Eigen::VectorXd& w) {
    w = weight;
    return weight.dot(c);
  };
  Eigen::VectorXd rows;
  PenalizedTorque pt;
  torque.penalize(objective, dt, 0.0, linear, rows, pt);
  ASSERT_EQ(pt.with_gradient, N);
  LimitConstraints c;
  torque.evaluate(objective, dt, 0.0, c);
  EXPECT_LT((rows - c.value).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(pt.penalty, weight.dot(rows), 1e-12);
  // the same as the weighted Jacobian rows of evaluate()
  const Eigen::VectorXd from_jacobian = c.jacobian.transpose() * weight;
  EXPECT_LT((pt.gradient - from_jacobian).cwiseAbs().maxCoeff(),
            1e-9 * (1.0 + from_jacobian.cwiseAbs().maxCoeff()));
  // and central differences of the weighted sum, where no row's argmax switches
  int compared = 0;
  for (int i = 0; i < N; ++i) {
    const double h = 1e-6 * dt[i];
    Eigen::VectorXd a = dt, b = dt, ra, rb;
    a[i] += h, b[i] -= h;
    PenalizedTorque pa, pb;
    torque.penalize(objective, a, 0.0, linear, ra, pa);
    torque.penalize(objective, b, 0.0, linear, rb, pb);
    const double fd = (pa.penalty - pb.penalty) / (2 * h);
    const double right = (pa.penalty - pt.penalty) / h, left = (pt.penalty - pb.penalty) / h;
    if (std::abs(right - left) > 1e-4 * (1.0 + std::abs(fd))) continue;
    EXPECT_NEAR(pt.gradient[i], fd, 1e-5 * (1.0 + std::abs(fd))) << i;
    ++compared;
  }
  EXPECT_GE(compared, N - 2);
}

TEST(Interval, OutwardStepsEqualNextafter) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs = {0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                            inf, -inf, 1.0, -1.0};
  for (int i = 0; i < 20000; ++i) xs.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (double x : xs) {
    const double up = interval_detail::up(x), down = interval_detail::down(x);
    const double ref_up = std::nextafter(x, inf), ref_down = std::nextafter(x, -inf);
    EXPECT_EQ(up, ref_up) << x;
    EXPECT_EQ(down, ref_down) << x;
    EXPECT_EQ(std::signbit(up), std::signbit(ref_up)) << x;
    EXPECT_EQ(std::signbit(down), std::signbit(ref_down)) << x;
  }
  EXPECT_TRUE(std::isnan(interval_detail::up(std::nan(""))));
  EXPECT_TRUE(std::isnan(interval_detail::down(std::nan(""))));
}

// A smooth 6-joint sweep with a bow over N intervals (limits v 3, a 10), its waypoints drawn from
// rng.
TimeJerkObjective sweep_objective(std::mt19937& rng, int N) {
  Eigen::MatrixXd W(N + 1, 6);
  const Eigen::VectorXd a = uniform(rng, 6, 2.0), b = uniform(rng, 6, 2.0);
  for (int i = 0; i <= N; ++i) {
    const double s = static_cast<double>(i) / N;
    for (int k = 0; k < 6; ++k) W(i, k) = a[k] + (b[k] - a[k]) * s + 0.25 * std::sin(M_PI * s);
  }
  return TimeJerkObjective(W, Eigen::VectorXd::Constant(1, 3.0),
                           Eigen::VectorXd::Constant(1, 10.0));
}

// Its timing: a fast first third, then a slow stretch (random lengths around 0.05 s).
Eigen::VectorXd sweep_dt(std::mt19937& rng, int N) {
  std::uniform_real_distribution<double> u(0.04, 0.06);
  Eigen::VectorXd dt(N);
  for (int i = 0; i < N; ++i) dt[i] = u(rng) * (i < N / 3 ? 0.5 : 1.5);
  return dt;
}

// With a gradient fraction the rows of intervals whose interval enclosure is below fraction -
// 0.1 come from their knots only: every such interval's densely sampled peak (200 samples) is
// below that margin, its row is at most the full row, and the rows near the fraction and
// their Jacobian are those of the full sampling.
TEST(TorqueConstraint, IntervalsSkippedBelowTheMarginAreProvenLowTheOthersUnchanged) {
  std::mt19937 rng(37);
  const int N = 60;
  const TimeJerkObjective objective = sweep_objective(rng, N);
  const Eigen::VectorXd dt = sweep_dt(rng, N);
  const Dynamics dynamics(Robot::ur10e(), DynamicsSettings());
  LimitConstraints probe;
  TorqueConstraint(dynamics, Robot::ur10e().effort_limits()).evaluate(objective, dt, 0.0, probe);
  // limits scaled so that the median row is at half its limit: rows on both sides
  std::vector<double> ratios(probe.value.data(), probe.value.data() + N);
  std::nth_element(ratios.begin(), ratios.begin() + N / 2, ratios.end());
  const Eigen::VectorXd limit = Robot::ur10e().effort_limits() * ((1.0 + ratios[N / 2]) / 0.5);
  const TorqueConstraint torque(dynamics, limit), dense(dynamics, limit, 200),
      ends(dynamics, limit, 2);
  LimitConstraints full, skipped, reference, knots;
  torque.evaluate(objective, dt, 0.0, full);
  torque.evaluate(objective, dt, 0.9, skipped);
  dense.evaluate(objective, dt, 0.0, reference);
  ends.evaluate(objective, dt, 0.0, knots);  // the larger knot of each interval
  int low = 0, kept = 0;
  for (int j = 0; j < N; ++j) {
    // (skipped knots come from the spline's end data, the samples from its polynomials: equal
    // to rounding)
    EXPECT_LE(skipped.value[j], full.value[j] + 1e-12) << j;
    // from its knots although its peak is inside: skipped, so proven below 0.8
    if (std::abs(skipped.value[j] - knots.value[j]) < 1e-12 &&
        full.value[j] > knots.value[j] + 1e-9) {
      EXPECT_LT(reference.value[j] + 1.0, 0.8) << j;
      ++low;
    }
    if (full.value[j] + 1.0 >= 0.86) {  // near the fraction: unchanged (polished in both)
      EXPECT_EQ(skipped.value[j], full.value[j]) << j;
      ++kept;
    }
    if (full.value[j] + 1.0 >= 0.9)  // with a gradient in both: the same
      EXPECT_EQ((skipped.jacobian.row(j) - full.jacobian.row(j)).cwiseAbs().maxCoeff(), 0.0)
          << j;
  }
  EXPECT_GE(low, 5) << kept;
  EXPECT_GE(kept, 5) << low;
}

// Intervals not proven low are sampled at s = 0, 1/3, 2/3, 1 first and keep that row when those
// samples and their parabolas stay below fraction - 0.1. On 50 seeded sweeps of 60 intervals
// (3000 rows, limits scaled so that the median row is at half its limit) every row that differs
// from the full 16-sample row has its 200-sample peak below 0.85 (no row with a gradient or an
// excess is lost); every row is at most the full one, and rows from 0.86 up are those of the
// full sampling to the bit. (Every third sample, s = 0, 1/3, 2/3, 1, failed here: a 0.98 peak
// next to a rest end kept a 0.74 row.)
TEST(TorqueConstraint, CoarselySampledRowsArePeaksFarBelowTheFraction) {
  std::mt19937 rng(59);
  const Dynamics dynamics(Robot::ur10e(), DynamicsSettings());
  int coarse = 0, kept = 0;
  for (int seed = 0; seed < 50; ++seed) {
    const int N = 60;
    const TimeJerkObjective objective = sweep_objective(rng, N);
    const Eigen::VectorXd dt = sweep_dt(rng, N);
    LimitConstraints probe;
    TorqueConstraint(dynamics, Robot::ur10e().effort_limits()).evaluate(objective, dt, 0.0, probe);
    std::vector<double> ratios(probe.value.data(), probe.value.data() + N);
    std::nth_element(ratios.begin(), ratios.begin() + N / 2, ratios.end());
    const Eigen::VectorXd limit =
        Robot::ur10e().effort_limits() * ((1.0 + ratios[N / 2]) / 0.5);
    const TorqueConstraint torque(dynamics, limit), dense(dynamics, limit, 200),
        ends(dynamics, limit, 2);
    LimitConstraints screened, full, reference, knots;
    torque.evaluate(objective, dt, 0.9, screened);
    torque.evaluate(objective, dt, 0.0, full);
    dense.evaluate(objective, dt, 0.0, reference);
    ends.evaluate(objective, dt, 0.0, knots);
    for (int j = 0; j < N; ++j) {
      EXPECT_LE(screened.value[j], full.value[j] + 1e-12) << seed << " " << j;
      if (screened.value[j] != full.value[j]) {
        EXPECT_LT(reference.value[j] + 1.0, 0.85) << seed << " " << j;
        // above both knots, below the full row: from the interior coarse samples
        if (screened.value[j] > knots.value[j] + 1e-12) ++coarse;
      }
      if (full.value[j] + 1.0 >= 0.86) {
        EXPECT_EQ(screened.value[j], full.value[j]) << seed << " " << j;
        ++kept;
      }
    }
  }
  EXPECT_GE(coarse, 100) << kept;
  EXPECT_GE(kept, 300) << coarse;
}

// The skip decisions carried between evaluations (TorqueSkipCache): reused while every interval
// stays within 2 % of the lengths they were proven at, proven again beyond; on 200 random
// timings within 2 % every reused skip is of an interval whose densely sampled peak is below
// the fraction (within 0.05 of the proven 0.8), and the rows near the fraction and their
// Jacobian are those of a fresh proof. A reused interval whose knots reach the skip level is
// sampled densely.
TEST(TorqueConstraint, ReusedSkipsStayBelowTheFractionAndKeepTheRowsNearIt) {
  std::mt19937 rng(41);
  const int N = 60;
  const TimeJerkObjective objective = sweep_objective(rng, N);
  std::uniform_real_distribution<double> wiggle(-0.0199, 0.0199);
  const Eigen::VectorXd dt = sweep_dt(rng, N);
  const Dynamics dynamics(Robot::ur10e(), DynamicsSettings());
  LimitConstraints probe;
  TorqueConstraint(dynamics, Robot::ur10e().effort_limits()).evaluate(objective, dt, 0.0, probe);
  std::vector<double> ratios(probe.value.data(), probe.value.data() + N);
  std::nth_element(ratios.begin(), ratios.begin() + N / 2, ratios.end());
  const Eigen::VectorXd limit = Robot::ur10e().effort_limits() * ((1.0 + ratios[N / 2]) / 0.5);
  const TorqueConstraint torque(dynamics, limit), dense(dynamics, limit, 200);
  TorqueSkipCache cache;
  LimitConstraints rows, fresh, reference;
  torque.evaluate(objective, dt, 0.9, rows, nullptr, &cache);
  EXPECT_EQ(cache.proofs, 1);
  // (the cache's knots come from their quadratic forms: equal to a fresh run's Newton-Euler
  // to rounding)
  torque.evaluate(objective, dt, 0.9, fresh);
  EXPECT_LT((rows.value - fresh.value).cwiseAbs().maxCoeff(), 1e-12);
  const std::vector<double> proven = cache.skip;
  int skipped = 0, near = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd x = dt;
    for (int i = 0; i < N; ++i) x[i] *= 1.0 + wiggle(rng);
    torque.evaluate(objective, x, 0.9, rows, nullptr, &cache);
    torque.evaluate(objective, x, 0.9, fresh);
    dense.evaluate(objective, x, 0.0, reference);
    for (int j = 0; j < N; ++j) {
      if (proven[static_cast<std::size_t>(j)] >= 0.0) {
        EXPECT_LT(reference.value[j] + 1.0, 0.85) << trial << " " << j;
        ++skipped;
      }
      if (fresh.value[j] + 1.0 >= 0.86) {
        EXPECT_NEAR(rows.value[j], fresh.value[j], 1e-12) << trial << " " << j;
        ++near;
      }
      // (the polish locates a peak to 1e-6 in s; from knots equal to rounding it may stop one
      // Newton step apart: the value is stationary there, its gradient moves to first order)
      if (fresh.value[j] + 1.0 >= 0.9)
        EXPECT_LT((rows.jacobian.row(j) - fresh.jacobian.row(j)).cwiseAbs().maxCoeff(),
                  1e-6 * (1.0 + fresh.jacobian.row(j).cwiseAbs().maxCoeff()))
            << trial << " " << j;
    }
  }
  EXPECT_EQ(cache.proofs, 1);
  EXPECT_EQ(cache.reuses, 200);
  EXPECT_GE(skipped, 200 * 5);
  EXPECT_GE(near, 200 * 5);
  // beyond 2 %: proven again
  torque.evaluate(objective, dt * 1.03, 0.9, rows, nullptr, &cache);
  EXPECT_EQ(cache.proofs, 2);
  // a forged cache that claims every interval: those whose knots reach 0.8 are sampled
  // densely (their rows those of a fresh proof), the others come from their knots
  cache.dt = dt;
  cache.skip.assign(static_cast<std::size_t>(N), 0.0);
  cache.unskipped = 0;
  torque.evaluate(objective, dt, 0.9, rows, nullptr, &cache);
  torque.evaluate(objective, dt, 0.9, fresh);
  LimitConstraints knots;
  TorqueConstraint(dynamics, limit, 2).evaluate(objective, dt, 0.0, knots);
  int reached = 0;
  for (int j = 0; j < N; ++j)
    if (knots.value[j] + 1.0 >= 0.8) {
      EXPECT_NEAR(rows.value[j], fresh.value[j], 1e-12) << j;
      ++reached;
    }
  EXPECT_GE(reached, 5);
  EXPECT_GE(cache.unskipped, reached);
}

}  // namespace
}  // namespace timejerk
