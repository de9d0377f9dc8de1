// TimeJerkObjective::penalized_limits (the gradient of fitness + a penalty of every per-joint
// segment peak, one weighted adjoint solve) against central finite differences and against
// limit_constraints' per-joint Jacobian; the lagrangian engine of sqp_minimize against SLSQP on
// small problems, from several starts, certified, deterministic.
#include "optimize/lagrangian.hpp"
#include "spline/spline_adjoint.hpp"
#include "timejerk/common/errors.hpp"
#include "test_spline_support.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/optimize/sqp.hpp"
#include "timejerk/spline/spline.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

namespace {

using timejerk::Evaluation;
using timejerk::LimitConstraintOptions;
using timejerk::LimitConstraints;
using timejerk::PenalizedLimits;
using timejerk::SqpAlgorithm;
using timejerk::SqpOptions;
using timejerk::SqpStatus;
using timejerk::TimeJerkObjective;

TimeJerkObjective problem(int N, int dof, int degree, bool jerk, double a = 0.9, double b = 0.1) {
  std::optional<Eigen::VectorXd> jmax;
  if (jerk) jmax = Eigen::VectorXd::Constant(dof, 8.0);
  return TimeJerkObjective(timejerk::testing::synthetic_waypoints(N, dof),
                           Eigen::VectorXd::Constant(dof, 1.0), Eigen::VectorXd::Constant(dof, 2.0),
                           jmax, a, b, degree);
}

// A fixed linear penalty sum_m w_m c_m (random w >= 0 on every row).
timejerk::LimitPenalty linear(const Eigen::VectorXd& w) {
  return [w](const Eigen::VectorXd& c, Eigen::VectorXd& out) {
    out = w;
    return w.dot(c);
  };
}

TEST(PenalizedLimits, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.5, 1.6), W(0.0, 1.0);
  for (int degree : {3, 5, 7})
    for (bool jerk : {false, true})
      for (int trial = 0; trial < 3; ++trial) {
        const int N = 9, dof = 3;
        const TimeJerkObjective obj = problem(N, dof, degree, jerk);
        Eigen::VectorXd dt(N);
        for (int i = 0; i < N; ++i) dt[i] = 0.6 * U(rng);
        const int count = obj.limited_quantities() * N * dof;
        Eigen::VectorXd w(count);
        for (int m = 0; m < count; ++m) w[m] = W(rng);
        Evaluation e;
        PenalizedLimits pl;
        obj.penalized_limits(dt, 0.0, linear(w), e, pl);
        ASSERT_EQ(pl.constraints.size(), count);
        ASSERT_EQ(pl.located, count);
        EXPECT_NEAR(pl.value, e.fitness + w.dot(pl.constraints), 1e-12 * std::abs(pl.value));
        for (int i = 0; i < N; ++i) {
          const double h = 1e-6 * dt[i];
          Eigen::VectorXd up = dt, down = dt;
          up[i] += h;
          down[i] -= h;
          PenalizedLimits a, b;
          Evaluation ea, eb;
          obj.penalized_limits(up, 0.0, linear(w), ea, a);
          obj.penalized_limits(down, 0.0, linear(w), eb, b);
          const double fd = (a.value - b.value) / (2 * h);
          EXPECT_NEAR(pl.gradient[i], fd, 1e-5 * (1.0 + std::abs(fd)))
              << "degree " << degree << " jerk " << jerk << " i " << i;
        }
      }
}

TEST(PenalizedLimits, AgreesWithTheConstraintJacobian) {
  const int N = 14, dof = 4;
  const TimeJerkObjective obj = problem(N, dof, 7, true);
  const Eigen::VectorXd dt = Eigen::VectorXd::LinSpaced(N, 0.4, 0.9);
  Evaluation e, e2;
  LimitConstraints lc;
  LimitConstraintOptions o;
  o.fraction = 0.0;
  o.per_joint = true;
  obj.limit_constraints(dt, o, e, lc);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(lc.value.size(), 0.1, 2.0);
  PenalizedLimits pl;
  obj.penalized_limits(dt, 0.0, linear(w), e2, pl);
  ASSERT_EQ(pl.constraints.size(), lc.value.size());
  for (Eigen::Index m = 0; m < lc.value.size(); ++m) EXPECT_EQ(pl.constraints[m], lc.value[m]);
  const Eigen::VectorXd expected = e.fitness_gradient + lc.jacobian.transpose() * w;
  for (int i = 0; i < N; ++i)
    EXPECT_NEAR(pl.gradient[i], expected[i], 1e-9 * (1.0 + std::abs(expected[i])));
  EXPECT_EQ(e2.fitness, e.fitness);
  EXPECT_EQ(e2.feasible, e.feasible);
}

TEST(PenalizedLimits, RowsBelowTheFractionCarryNoGradient) {
  const int N = 10, dof = 3;
  const TimeJerkObjective obj = problem(N, dof, 7, false, 1.0, 0.0);
  const Eigen::VectorXd dt = Eigen::VectorXd::Constant(N, 3.0);  // slow: every peak small
  Evaluation e;
  PenalizedLimits pl;
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(2 * N * dof);
  obj.penalized_limits(dt, 0.99, linear(w), e, pl);
  EXPECT_EQ(pl.located, 0);
  for (int i = 0; i < N; ++i) EXPECT_DOUBLE_EQ(pl.gradient[i], 1.0);  // dT/ddt_i only
  for (Eigen::Index m = 0; m < pl.constraints.size(); ++m) EXPECT_LT(pl.constraints[m], -0.01);
}

// Every row located (fraction 0): each c is a segment's peak of |q_p^(d)| over its limit, minus
// 1. Against 4001 samples per segment of the spline (JointSpline, its own coefficients): the
// located peak is at least every sample and within the sampling error above the largest.
// Degree 7 runs the unrolled peak kernel, degree 5 the general one.
TEST(PenalizedLimits, PeaksAreTheSegmentMaximaOfDenseSamples) {
  for (int degree : {7, 5}) {
    for (int dof : {6, 4}) {
      const int N = 9;
      const TimeJerkObjective obj = problem(N, dof, degree, true, 1.0, 0.0);
      timejerk::testing::Rng rng(5 + degree + dof);
      const Eigen::VectorXd dt = timejerk::testing::random_dt(N, rng, 0.3, 0.5, 1.5);
      Evaluation e;
      PenalizedLimits pl;
      const Eigen::VectorXd w = Eigen::VectorXd::Zero(3 * N * dof);
      obj.penalized_limits(dt, 0.0, linear(w), e, pl);
      ASSERT_EQ(pl.located, 3 * N * dof);
      const timejerk::JointSpline spline(obj.waypoints(), dt, degree);
      const Eigen::VectorXd t0 = spline.times();
      constexpr int kSamples = 4000;
      for (int d = 1; d <= 3; ++d) {
        const Eigen::VectorXd limit = d == 1 ? obj.vmax() : d == 2 ? obj.amax() : *obj.jmax();
        for (int j = 0; j < N; ++j) {
          Eigen::VectorXd t(kSamples + 1);
          for (int i = 0; i <= kSamples; ++i)
            t[i] = std::min(t0[j] + dt[j] * i / kSamples, t0[j + 1]);
          const Eigen::MatrixXd v = spline.evaluate(t, d);
          for (int p = 0; p < dof; ++p) {
            const double peak = (1.0 + pl.constraints[((d - 1) * N + j) * dof + p]) * limit[p];
            const double sampled = v.col(p).cwiseAbs().maxCoeff();
            EXPECT_GE(peak, sampled * (1.0 - 1e-12)) << degree << " " << d << " " << j << " " << p;
            EXPECT_LE(peak, sampled * (1.0 + 1e-6) + 1e-12) << degree << " " << d << " " << j;
          }
        }
      }
    }
  }
}

// flat_below: a PHR term (multipliers on some rows) is flat with zero weight below
// -lambda / mu - margin; rows whose hull bound lies below that are not located, and the value
// and gradient are bit-identical to those with every row located; the skipped rows hold their
// hull bound, at least the located c (to rounding).
TEST(PenalizedLimits, RowsFlatInThePenaltyNeedNoPeak) {
  for (bool jerk : {false, true}) {
    const int N = 30, dof = 6;
    const TimeJerkObjective obj = problem(N, dof, 7, jerk, 1.0, jerk ? 0.1 : 0.0);
    timejerk::testing::Rng rng(23);
    const Eigen::VectorXd dt = timejerk::testing::random_dt(N, rng, 0.25, 0.6, 1.4);
    const Eigen::Index count = static_cast<Eigen::Index>(obj.limited_quantities()) * N * dof;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(count);
    for (Eigen::Index m = 0; m < count; m += 7) lambda[m] = 0.02 * rng.uniform(0.0, 1.0);
    const double mu = 3.0, margin = 1e-5;
    const timejerk::LimitPenalty phr = [&](const Eigen::VectorXd& c, Eigen::VectorXd& w) {
      double v = 0.0;
      for (Eigen::Index m = 0; m < c.size(); ++m) {
        const double g = c[m] + margin, t = lambda[m] + mu * g;
        if (t > 0.0) {
          v += lambda[m] * g + 0.5 * mu * g * g;
          w[m] = t;
        } else {
          v -= 0.5 * lambda[m] * lambda[m] / mu;
        }
      }
      return v;
    };
    Eigen::VectorXd flat(count);
    for (Eigen::Index m = 0; m < count; ++m) flat[m] = -lambda[m] / mu - margin - 1e-9;
    Evaluation e0, e1;
    PenalizedLimits all, screened;
    obj.penalized_limits(dt, 0.5, phr, e0, all);
    obj.penalized_limits(dt, 0.5, phr, e1, screened, &flat);
    EXPECT_LT(screened.located, all.located);
    EXPECT_GT(screened.located, 0);
    EXPECT_EQ(screened.value, all.value);
    for (int i = 0; i < N; ++i) EXPECT_EQ(screened.gradient[i], all.gradient[i]) << i;
    for (Eigen::Index m = 0; m < count; ++m)
      EXPECT_GE(screened.constraints[m], all.constraints[m] - 1e-12)
          << m << " " << screened.constraints[m] - all.constraints[m];
    EXPECT_GT(all.weights.cwiseAbs().sum(), 0.0);  // some rows are active: a real test
    Eigen::VectorXd short_flat(3);
    EXPECT_THROW(obj.penalized_limits(dt, 0.5, phr, e1, screened, &short_flat),
                 timejerk::ArgumentError);
  }
}

// prepare() without the jerk tables (time alone's evaluations): seed_jerk_integrals builds them
// on demand, and the gradient is bit-identical to the one prepared with them.
TEST(SplineAdjoint, JerkTablesOnDemandGiveTheSameGradient) {
  for (int degree : {7, 5, 3}) {
    for (int dof : {6, 3}) {
      const int N = 14;
      const Eigen::MatrixXd q = timejerk::testing::synthetic_waypoints(N, dof);
      timejerk::testing::Rng rng(17);
      const Eigen::VectorXd dt = timejerk::testing::random_dt(N, rng);
      timejerk::SplineSystem system(degree);
      system.assemble(dt);
      timejerk::RowMatrixXd increments, derivatives;
      timejerk::SplineSystem::increments(q, increments);
      system.solve(increments, derivatives);
      std::vector<int> joints(static_cast<std::size_t>(dof));
      for (int p = 0; p < dof; ++p) joints[p] = p;
      std::vector<double> weights(static_cast<std::size_t>(dof));
      for (int p = 0; p < dof; ++p) weights[p] = 0.5 + p;
      for (bool weighted : {false, true}) {
        timejerk::RowMatrixXd out[2];
        for (int eager = 0; eager < 2; ++eager) {
          timejerk::SplineAdjoint adjoint;
          adjoint.prepare(system, increments, derivatives, eager == 1);
          adjoint.begin(joints);
          adjoint.seed_peak(0, adjoint.segment_peak(2, 0, 3), 0.7);
          adjoint.seed_jerk_integrals(weighted ? weights.data() : nullptr);
          out[eager].resize(dof, N);
          adjoint.finish(out[eager].data());
        }
        for (int p = 0; p < dof; ++p)
          for (int i = 0; i < N; ++i) {
            EXPECT_EQ(out[0](p, i), out[1](p, i)) << degree << " " << p << " " << i;
            EXPECT_TRUE(std::isfinite(out[0](p, i)));
          }
        EXPECT_GT(out[1].cwiseAbs().maxCoeff(), 0.0);
      }
    }
  }
}

SqpOptions lagrangian_options() {
  SqpOptions o;
  o.algorithm = SqpAlgorithm::lagrangian;
  o.max_evaluations = 3000;
  return o;
}

void expect_certified(const TimeJerkObjective& obj, const timejerk::SqpResult& r) {
  ASSERT_TRUE(r.feasible) << r.message;
  EXPECT_NE(r.status, SqpStatus::infeasible);
  EXPECT_EQ(r.algorithm, SqpAlgorithm::lagrangian);
  const Evaluation check = obj.evaluate(r.dt);  // independent re-evaluation
  EXPECT_TRUE(check.feasible);
  EXPECT_EQ(check.fitness, r.evaluation.fitness);
  EXPECT_EQ(static_cast<int>(r.history.size()), r.evaluations);
  for (std::size_t i = 1; i < r.history.size(); ++i)
    EXPECT_LE(r.history[i].best_fitness, r.history[i - 1].best_fitness);
}

TEST(Lagrangian, MatchesSlsqpOnSmallProblems) {
  for (bool jerk : {false, true})
    for (double b : {0.0, 0.1}) {
      const TimeJerkObjective obj = problem(12, 3, 7, jerk, b > 0 ? 0.9 : 1.0, b);
      const Eigen::VectorXd start = Eigen::VectorXd::Constant(12, 2.5);
      SqpOptions slsqp;
      slsqp.algorithm = SqpAlgorithm::slsqp;
      slsqp.max_evaluations = 2000;
      const auto ref = timejerk::sqp_minimize(obj, start, slsqp);
      const auto r = timejerk::sqp_minimize(obj, start, lagrangian_options());
      expect_certified(obj, r);
      ASSERT_TRUE(ref.feasible);
      // Same optimum within 0.5 % (a different local method; never far worse).
      EXPECT_LE(r.evaluation.fitness, ref.evaluation.fitness * 1.005)
          << "jerk " << jerk << " b " << b << ": " << r.message;
    }
}

TEST(Lagrangian, TimeAloneFromTenStartsAgrees) {
  for (bool jerk : {false, true}) {
    const int N = 30;
    const TimeJerkObjective obj = problem(N, 6, 7, jerk, 1.0, 0.0);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(0.3, 3.0);
    std::vector<double> T;
    for (int s = 0; s < 10; ++s) {
      Eigen::VectorXd start(N);
      for (int i = 0; i < N; ++i) start[i] = U(rng);
      const auto r = timejerk::sqp_minimize(obj, start, lagrangian_options());
      expect_certified(obj, r);
      T.push_back(r.evaluation.total_time);
    }
    const double best = *std::min_element(T.begin(), T.end());
    for (double t : T) EXPECT_LE(t, 1.005 * best) << "jerk " << jerk;
  }
}

TEST(Lagrangian, IsDeterministicAndRespectsTheBudget) {
  const TimeJerkObjective obj = problem(20, 4, 7, true, 1.0, 0.0);
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(20, 1.0);
  const auto a = timejerk::sqp_minimize(obj, start, lagrangian_options());
  const auto b = timejerk::sqp_minimize(obj, start, lagrangian_options());
  ASSERT_EQ(a.dt.size(), b.dt.size());
  for (Eigen::Index i = 0; i < a.dt.size(); ++i) EXPECT_EQ(a.dt[i], b.dt[i]);
  EXPECT_EQ(a.evaluations, b.evaluations);
  SqpOptions few = lagrangian_options();
  few.max_evaluations = 7;
  const auto c = timejerk::sqp_minimize(obj, start, few);
  EXPECT_LE(c.evaluations, 7);
  EXPECT_EQ(c.status, SqpStatus::max_evaluations);
  expect_certified(obj, c);
}

// A rival fitness that the run does not beat ends it after three subproblems of the polish:
// the same evaluations as the unrivalled run up to there (deterministic), far fewer of them,
// status stalled; an infinite rival changes nothing.
TEST(Lagrangian, ARivalNotBeatenEndsTheRun) {
  const int N = 40;
  const TimeJerkObjective obj = problem(N, 6, 7, false, 1.0, 0.0);
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(N, 0.5);
  const auto free = timejerk::lagrangian_run(obj, start, lagrangian_options());
  const auto inf = timejerk::lagrangian_run(obj, start, lagrangian_options(), nullptr, nullptr, 0,
                                            std::numeric_limits<double>::infinity());
  ASSERT_EQ(inf.evaluations, free.evaluations);
  EXPECT_EQ(inf.evaluation.fitness, free.evaluation.fitness);
  const auto beaten = timejerk::lagrangian_run(obj, start, lagrangian_options(), nullptr, nullptr, 0,
                                               free.evaluation.fitness * 2.0);
  EXPECT_EQ(beaten.evaluations, free.evaluations);  // beaten at once: the rule never acts
  const auto held = timejerk::lagrangian_run(obj, start, lagrangian_options(), nullptr, nullptr, 0,
                                             0.5 * free.evaluation.fitness);
  expect_certified(obj, held);
  EXPECT_EQ(held.status, SqpStatus::stalled);
  ASSERT_LT(held.evaluations, free.evaluations);
  for (int i = 0; i < held.evaluations; ++i)
    EXPECT_EQ(held.history[i].fitness, free.history[i].fitness) << i;
}

TEST(Lagrangian, ForwardBackwardStartIsPositiveAndFinite) {
  const TimeJerkObjective obj = problem(50, 6, 7, false, 1.0, 0.0);
  Eigen::MatrixXd q = obj.waypoints();
  q.row(20) = q.row(19);  // a standing pair of knots
  const TimeJerkObjective standing(q, obj.vmax(), obj.amax(), std::nullopt, 1.0, 0.0, 7);
  const auto r = timejerk::sqp_minimize(standing, Eigen::VectorXd::Constant(50, 0.5),
                                        lagrangian_options());
  expect_certified(standing, r);
}

TEST(Lagrangian, ForwardBackwardStartLeavesAMovingStartAtItsSpeed) {
  // A straight line of 3 joints along the unit direction u, N equal chords ds: the pass
  // accelerates at amax / max|u_p| from the start's path speed, x_1 = x_0 + 2 ds amax / max|u_p|,
  // so the first interval is 2 ds / (sqrt(x_0) + sqrt(x_1)) (far from vmax and the braking at
  // the end); x_0 = 0 at rest, (v0 . u)^2 for a start velocity v0, 0 for one against the path.
  const int N = 20, n = 3;
  const Eigen::Vector3d u = Eigen::Vector3d(0.6, -0.8, 0.0);
  Eigen::MatrixXd q(N + 1, n);
  for (int i = 0; i <= N; ++i) q.row(i) = (i / static_cast<double>(N)) * u.transpose();
  const double ds = 1.0 / N, amax = 2.0, climb = 2.0 * ds * amax / 0.8;
  auto first = [&](const Eigen::Vector3d& v0, bool moving) {
    timejerk::SplineBoundary boundary;
    boundary.start = timejerk::RowMatrixXd::Zero(3, n);
    boundary.start.row(0) = v0.transpose();
    boundary.end = timejerk::RowMatrixXd::Zero(3, n);
    const TimeJerkObjective obj(q, Eigen::VectorXd::Constant(n, 10.0),
                                Eigen::VectorXd::Constant(n, amax), std::nullopt, 0.9, 0.1, 7,
                                {}, boundary);
    return timejerk::forward_backward_start(obj, moving)[0];
  };
  const Eigen::Vector3d v0 = 0.5 * u + Eigen::Vector3d(0.0, 0.0, 0.3);  // partly across
  const double x0 = 0.25;  // (v0 . u)^2
  EXPECT_NEAR(first(v0, true), 2.0 * ds / (std::sqrt(x0) + std::sqrt(x0 + climb)), 1e-12);
  EXPECT_NEAR(first(v0, false), 2.0 * ds / std::sqrt(climb), 1e-12);  // at rest
  EXPECT_NEAR(first(-v0, true), 2.0 * ds / std::sqrt(climb), 1e-12);  // against the path
}

TEST(Lagrangian, DurationConvergesInTheSampling) {
  // One smooth 6-joint path sampled at 101 and 401 waypoints: the same motion, so time alone
  // must give nearly the same certified duration (1 %; measured 0.7 %).
  std::vector<double> T;
  for (int N : {100, 400}) {
    const TimeJerkObjective obj = problem(N, 6, 7, false, 1.0, 0.0);
    const auto r = timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(N, 1.0 / N),
                                          lagrangian_options());
    expect_certified(obj, r);
    T.push_back(r.evaluation.total_time);
  }
  EXPECT_NEAR(T[1] / T[0], 1.0, 0.01);
}

TEST(Lagrangian, DenseTimeAloneFromTheCoarseLevelAgreesWithTheSparse) {
  // Above 400 intervals time alone starts from every 10th knot's plan, spread back smoothly:
  // the same motion sampled at 401 and 1001 waypoints ends within 1 %, both certified,
  // deterministically.
  std::vector<double> T;
  for (int N : {400, 1000}) {
    const TimeJerkObjective obj = problem(N, 6, 7, false, 1.0, 0.0);
    SqpOptions o = lagrangian_options();
    o.max_evaluations = 3000;
    const auto r = timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(N, 1.0 / N), o);
    expect_certified(obj, r);
    EXPECT_LE(r.evaluations, 3000);
    T.push_back(r.evaluation.total_time);
    std::printf("N = %d: T = %.6f s, %d evaluations (%s)\n", N, r.evaluation.total_time,
                r.evaluations, r.message.c_str());
    if (N == 1000) {
      const auto again = timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(N, 1.0 / N), o);
      EXPECT_EQ(again.evaluation.total_time, r.evaluation.total_time);
    }
  }
  EXPECT_NEAR(T[1] / T[0], 1.0, 0.01);
}

TEST(Lagrangian, CoarseKnotsKeepTheEndsAndEveryRestKnot) {
  const TimeJerkObjective plain = problem(25, 2, 7, false, 1.0, 0.0);
  std::vector<unsigned char> rest(26, 0);
  rest[0] = rest[25] = rest[13] = 1;
  const TimeJerkObjective obj(plain.waypoints(), plain.vmax(), plain.amax(), std::nullopt, 1.0,
                              0.0, 7, rest);
  const std::vector<int> k = timejerk::coarse_knots(obj, 10);
  EXPECT_EQ(k, (std::vector<int>{0, 10, 13, 23, 25}));
  // A dt linear in the knot index is spread back exactly (a natural cubic spline holds lines,
  // a coarse interval's mean rate is its midpoint's); a smooth one closely, every length > 0.
  Eigen::VectorXd line(25), wave(25);
  for (int i = 0; i < 25; ++i) {
    line[i] = 1.0 + 0.02 * i;
    wave[i] = 1.0 + 0.5 * std::sin(0.2 * i);
  }
  const Eigen::VectorXd coarse = timejerk::restrict_dt(k, line);
  ASSERT_EQ(coarse.size(), 4);
  EXPECT_NEAR(coarse.sum(), line.sum(), 1e-12);
  const Eigen::VectorXd back = timejerk::prolong_dt(k, coarse);
  ASSERT_EQ(back.size(), 25);
  for (int i = 0; i < 25; ++i) EXPECT_NEAR(back[i], line[i], 1e-12) << i;
  const Eigen::VectorXd smooth = timejerk::prolong_dt(k, timejerk::restrict_dt(k, wave));
  EXPECT_GT(smooth.minCoeff(), 0.0);
  EXPECT_NEAR(smooth.sum() / wave.sum(), 1.0, 0.03);
  EXPECT_LT((smooth - wave).cwiseAbs().maxCoeff(), 0.3);
}

TEST(Lagrangian, AutomaticPicksItAboveThreeHundredIntervalsAndForTimeAlone) {
  const TimeJerkObjective obj = problem(301, 2, 7, false, 1.0, 0.0);
  SqpOptions o;
  o.max_evaluations = 5;
  EXPECT_EQ(timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(301, 0.05), o).algorithm,
            SqpAlgorithm::lagrangian);
  // at most 300: with b > 0 AUGLAG, time alone the lagrangian engine from
  // kLagrangianTimeAloneIntervals and SLSQP below
  const TimeJerkObjective small = problem(300, 2, 7, false, 0.9, 0.1);
  EXPECT_EQ(timejerk::sqp_minimize(small, Eigen::VectorXd::Constant(300, 0.05), o).algorithm,
            SqpAlgorithm::auglag_lbfgs);
  const int n = timejerk::kLagrangianTimeAloneIntervals;
  const TimeJerkObjective alone = problem(n, 2, 7, false, 1.0, 0.0);
  EXPECT_EQ(timejerk::sqp_minimize(alone, Eigen::VectorXd::Constant(n, 0.05), o).algorithm,
            SqpAlgorithm::lagrangian);
  const TimeJerkObjective short_alone = problem(n - 1, 2, 7, false, 1.0, 0.0);
  EXPECT_EQ(
      timejerk::sqp_minimize(short_alone, Eigen::VectorXd::Constant(n - 1, 0.05), o).algorithm,
      SqpAlgorithm::slsqp);
}

}  // namespace
