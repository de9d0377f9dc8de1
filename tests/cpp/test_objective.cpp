// TimeJerkObjective: consistency with JointSpline, the feasibility decision at the limits
// (also between knots), the violation measure, thread safety and input validation.
#include "test_support.hpp"

#include "test_spline_support.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/spline/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace {

using timejerk::Evaluation;
using timejerk::JointSpline;
using timejerk::TimeJerkObjective;
using timejerk::testing::random_dt;
using timejerk::testing::Rng;
using timejerk::testing::synthetic_waypoints;

using timejerk::testing::message_of;

Eigen::VectorXd constant(double v, int n = 1) { return Eigen::VectorXd::Constant(n, v); }

void expect_identical(const Evaluation& a, const Evaluation& b) {
  EXPECT_EQ(a.total_time, b.total_time);
  EXPECT_EQ(a.jerk, b.jerk);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.max_velocity, b.max_velocity);
  EXPECT_EQ(a.max_acceleration, b.max_acceleration);
  EXPECT_EQ(a.max_jerk, b.max_jerk);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.violation, b.violation);
}

TEST(TimeJerkObjective, IsThePapersFitnessOfTheJointSpline) {
  Rng rng(41);
  for (int k : {3, 5, 7}) {
    const int N = 60;
    const Eigen::MatrixXd Q = synthetic_waypoints(N);
    const TimeJerkObjective objective(Q, constant(1.0), constant(2.0), std::nullopt, 0.7, 0.3, k);
    EXPECT_EQ(objective.dimension(), N);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd dt = random_dt(N, rng);
      const Evaluation e = objective.evaluate(dt);
      const JointSpline s(Q, dt, k);
      EXPECT_DOUBLE_EQ(e.total_time, dt.sum());
      EXPECT_EQ(e.total_time, s.duration());
      const double J = (s.jerk_integral() / s.duration()).array().sqrt().sum();
      EXPECT_DOUBLE_EQ(e.jerk, J);
      EXPECT_DOUBLE_EQ(e.fitness, 0.7 * e.total_time + 0.3 * e.jerk);
      // The same certified maxima as the spline's, bit for bit.
      EXPECT_EQ(e.max_velocity, s.max_abs(1));
      EXPECT_EQ(e.max_acceleration, s.max_abs(2));
      EXPECT_EQ(e.max_jerk, s.max_abs(3));
    }
  }
}

TEST(TimeJerkObjective, FeasibilityAndViolationFollowTheCertifiedMaxima) {
  Rng rng(42);
  const int N = 40;
  const Eigen::MatrixXd Q = synthetic_waypoints(N);
  const Eigen::VectorXd dt = random_dt(N, rng);
  const Evaluation probe = TimeJerkObjective(Q, constant(1e9), constant(1e9)).evaluate(dt);
  for (double f : {0.5, 0.999, 1.001, 2.0})
    for (bool with_jerk : {false, true}) {
      const Eigen::VectorXd vmax = probe.max_velocity * f, amax = probe.max_acceleration * 1.5;
      const Eigen::VectorXd jmax = probe.max_jerk * (f < 1 ? 1.0 / f : f);
      const Evaluation e =
          TimeJerkObjective(Q, vmax, amax, with_jerk ? std::optional(jmax) : std::nullopt)
              .evaluate(dt);
      double violation = 0.0;
      for (int p = 0; p < 6; ++p) violation += std::max(0.0, e.max_velocity[p] / vmax[p] - 1.0);
      EXPECT_NEAR(e.violation, violation, 1e-15);
      EXPECT_EQ(e.feasible, f > 1.0);
      EXPECT_EQ(e.violation == 0.0, e.feasible);
      if (f < 1.0) EXPECT_NEAR(e.violation, 6 * (1 / f - 1), 1e-9);
    }
  // A jerk limit counts when given.
  const Evaluation j = TimeJerkObjective(Q, constant(1e9), constant(1e9),
                                         Eigen::VectorXd(probe.max_jerk * 0.5))
                           .evaluate(dt);
  EXPECT_FALSE(j.feasible);
  EXPECT_NEAR(j.violation, 6.0, 1e-9);
}

// The septic rest-to-rest polynomial on knots that avoid T/2: the spline reproduces it, so the
// velocity peaks at T/2 between two knots with 35/16 D/T. A limit 1e-8 below the peak must be
// infeasible and 1e-8 above feasible, although every knot's velocity is far below.
TEST(TimeJerkObjective, DecidesLimitsBetweenKnotsExactly) {
  const double D = 1.2;
  Eigen::VectorXd dt(5);
  dt << 0.31, 0.27, 0.84, 0.29, 0.33;  // T/2 = 1.02 lies mid-way in the third interval
  const double T = dt.sum();
  Eigen::MatrixXd Q(6, 1);
  double t = 0.0;
  for (int i = 0; i <= 5; ++i) {
    const double x = t / T;  // S(x) = 35 x^4 - 84 x^5 + 70 x^6 - 20 x^7
    Q(i, 0) = D * std::pow(x, 4) * (35 - 84 * x + 70 * x * x - 20 * x * x * x);
    if (i < 5) t += dt[i];
  }
  const double peak = 35.0 / 16.0 * D / T;
  const JointSpline s(Q, dt, 7);
  EXPECT_LT(s.evaluate(s.times(), 1).cwiseAbs().maxCoeff(), 0.8 * peak);
  const auto at = [&](double vmax) {
    return TimeJerkObjective(Q, constant(vmax), constant(100.0)).evaluate(dt);
  };
  const Evaluation below = at(peak * (1 - 1e-8)), above = at(peak * (1 + 1e-8));
  EXPECT_FALSE(below.feasible);
  EXPECT_GT(below.violation, 0.0);
  EXPECT_LT(below.violation, 1e-7);
  EXPECT_TRUE(above.feasible);
  EXPECT_GE(above.max_velocity[0], peak * (1 - 1e-11));
  EXPECT_LE(above.max_velocity[0], peak * (1 + 1e-8));
}

TEST(TimeJerkObjective, ConcurrentEvaluationsAreBitIdenticalToSerial) {
  Rng rng(43);
  const int N = 80, M = 200;
  const TimeJerkObjective objective(synthetic_waypoints(N), constant(1.0), constant(2.0));
  std::vector<Eigen::VectorXd> inputs;
  for (int r = 0; r < 2 * M; ++r) inputs.push_back(random_dt(N, rng));
  std::vector<Evaluation> serial, parallel(2 * M);
  for (const auto& dt : inputs) serial.push_back(objective.evaluate(dt));
  const auto work = [&](int first) {
    for (int r = first; r < 2 * M; r += 2) parallel[r] = objective.evaluate(inputs[r]);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int r = 0; r < 2 * M; ++r) expect_identical(serial[r], parallel[r]);
}

TEST(TimeJerkObjective, BatchMatchesSingleEvaluationsForAnyThreadCount) {
  Rng rng(44);
  const int N = 30, M = 37;
  const TimeJerkObjective objective(synthetic_waypoints(N), constant(1.0), constant(2.0),
                                    constant(50.0), 0.9, 0.1, 5);
  Eigen::MatrixXd X(M, N);
  for (int r = 0; r < M; ++r) X.row(r) = random_dt(N, rng, 0.2, 0.5, 1.5).transpose();
  for (int threads : {1, 2, 3, 64}) {
    const timejerk::EvaluationBatch batch = objective.evaluate_batch(X, threads);
    ASSERT_EQ(batch.fitness.size(), M);
    for (int r = 0; r < M; ++r) {
      const Evaluation e = objective.evaluate(X.row(r).transpose());
      EXPECT_EQ(batch.total_time[r], e.total_time);
      EXPECT_EQ(batch.jerk[r], e.jerk);
      EXPECT_EQ(batch.fitness[r], e.fitness);
      EXPECT_EQ(batch.violation[r], e.violation);
      EXPECT_EQ(batch.feasible[r], e.feasible);
      EXPECT_EQ(Eigen::VectorXd(batch.max_velocity.row(r).transpose()), e.max_velocity);
      EXPECT_EQ(Eigen::VectorXd(batch.max_acceleration.row(r).transpose()), e.max_acceleration);
      EXPECT_EQ(Eigen::VectorXd(batch.max_jerk.row(r).transpose()), e.max_jerk);
    }
  }
  EXPECT_EQ(objective.evaluate_batch(Eigen::MatrixXd(0, N), 2).fitness.size(), 0);
}

// One thread, objectives of several degrees and sizes interleaved: the per-thread scratch
// space must not leak state between them.
TEST(TimeJerkObjective, InterleavedObjectivesDoNotShareState) {
  Rng rng(45);
  const TimeJerkObjective a(synthetic_waypoints(20), constant(1.0), constant(2.0));
  const TimeJerkObjective b(synthetic_waypoints(7, 3), constant(1.0), constant(2.0), std::nullopt,
                            0.9, 0.1, 3);
  const Eigen::VectorXd da = random_dt(20, rng), db = random_dt(7, rng);
  const Evaluation ea = a.evaluate(da), eb = b.evaluate(db);
  for (int r = 0; r < 3; ++r) {
    expect_identical(b.evaluate(db), eb);
    expect_identical(a.evaluate(da), ea);
  }
  const Evaluation one = TimeJerkObjective(synthetic_waypoints(1, 2), constant(1.0), constant(2.0))
                             .evaluate(constant(2.0));
  EXPECT_EQ(one.total_time, 2.0);
  EXPECT_GT(one.jerk, 0.0);
}

TEST(TimeJerkObjective, RejectsMalformedInputNamingIt) {
  const Eigen::MatrixXd Q = synthetic_waypoints(4, 2);
  const auto make = [&](Eigen::VectorXd v, Eigen::VectorXd a, std::optional<Eigen::VectorXd> j,
                        double wa, double wb, int k) {
    return TimeJerkObjective(Q, std::move(v), std::move(a), std::move(j), wa, wb, k);
  };
  EXPECT_EQ(message_of([&] { make(constant(-1.0), constant(1.0), std::nullopt, 0.9, 0.1, 7); }),
            "vmax[0] must be finite and > 0, got -1");
  EXPECT_EQ(message_of([&] { make(constant(1.0, 3), constant(1.0), std::nullopt, 0.9, 0.1, 7); }),
            "vmax must have 2 entries, got 3");
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(0.0), std::nullopt, 0.9, 0.1, 7); }),
            "amax[0] must be finite and > 0, got 0");
  const Eigen::VectorXd nan2 = constant(std::nan(""), 2);
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(1.0), nan2, 0.9, 0.1, 7); }),
            "jmax[0] must be finite and > 0, got nan");
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(1.0), std::nullopt, -0.1, 0.1, 7); }),
            "a must be >= 0, got -0.1");
  const double nan = std::nan("");
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(1.0), std::nullopt, 0.9, nan, 7); }),
            "b must be finite, got nan");
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(1.0), std::nullopt, 0.9, 0.1, 6); }),
            "degree must be 3, 5 or 7, got 6");
  EXPECT_EQ(message_of([&] { make(constant(1.0), constant(1.0), std::nullopt, 0.0, 0.0, 7); }),
            "a and b are both 0: the fitness a T + b J is 0 for every timing; give a > 0 "
            "(time) or b > 0 (jerk)");
  EXPECT_NE(message_of([&] { TimeJerkObjective(Q.topRows(1), constant(1.0), constant(1.0)); })
                .find("waypoints must have shape (N+1, n)"),
            std::string::npos);
  const TimeJerkObjective o(Q, constant(1.0), constant(2.0));
  EXPECT_EQ(message_of([&] { o.evaluate(constant(0.5, 3)); }), "dt must have 4 entries, got 3");
  Eigen::VectorXd dt = constant(0.5, 4);
  dt[1] = -0.5;
  EXPECT_EQ(message_of([&] { o.evaluate(dt); }), "dt[1] must be finite and > 0, got -0.5");
  dt[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { o.evaluate(dt); }), "dt[1] must be finite and > 0, got inf");
  Eigen::MatrixXd X = Eigen::MatrixXd::Constant(3, 4, 0.5);
  EXPECT_EQ(message_of([&] { o.evaluate_batch(X.leftCols(3)); }),
            "X must have shape (M, 4), got (3, 3)");
  X(2, 1) = 0.0;
  EXPECT_EQ(message_of([&] { o.evaluate_batch(X); }), "X[2, 1] must be finite and > 0, got 0");
  EXPECT_EQ(message_of([&] { o.evaluate_batch(Eigen::MatrixXd::Constant(3, 4, 0.5), 0); }),
            "threads must be >= 1, got 0");
  EXPECT_EQ(message_of([&] { o.evaluate_batch(Eigen::MatrixXd::Constant(3, 4, 0.5), 257); }),
            "threads must be <= 256, got 257");
}

// When the OS refuses a thread (here: no address space left for its stack), evaluate_batch
// throws std::system_error (RuntimeError in Python) instead of destroying joinable
// std::threads, which would std::terminate the process.
TEST(TimeJerkObjectiveDeathTest, BatchThreadStartFailureThrowsInsteadOfAborting) {
  const TimeJerkObjective o(synthetic_waypoints(6, 2), constant(1.0), constant(2.0));
  const Eigen::MatrixXd X = Eigen::MatrixXd::Constant(256, 6, 0.5);
  EXPECT_EXIT(
      {
        timejerk::testing::limit_address_space();
        try {
          o.evaluate_batch(X, 256);
        } catch (const std::system_error&) {
          std::_Exit(0);
        }
        std::_Exit(1);  // all threads started: the limit did not bite
      },
      ::testing::ExitedWithCode(0), "");
}

// A spline whose values overflow (finite waypoints 1e306 rad apart) is a timejerk::Error too:
// before, its NaN coefficients escaped the certified maxima, which reported 0, so the point
// came out feasible with a NaN fitness.
TEST(TimeJerkObjective, OverflowingSplineRaisesErrorInsteadOfFeasible) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(3, 2);
  Q(1, 1) = 1e306;
  const TimeJerkObjective o(Q, constant(1.0), constant(2.0));
  for (double h : {1.0, 1e-3}) {
    const std::string what =
        message_of<timejerk::Error>([&] { o.evaluate(Eigen::VectorXd::Constant(2, h)); });
    EXPECT_NE(what.find("the spline of joint 1 is not finite"), std::string::npos) << what;
  }
  EXPECT_THROW(o.evaluate_batch(Eigen::MatrixXd::Constant(4, 2, 1.0), 2), timejerk::Error);
}

// Interval lengths 1e12 apart make the system numerically singular: a timejerk::Error, never
// a crash or a silent garbage result.
TEST(TimeJerkObjective, ExtremeIntervalRatiosRaiseError) {
  const TimeJerkObjective o(synthetic_waypoints(6, 2), constant(1.0), constant(2.0));
  Eigen::VectorXd dt(6);
  dt << 1e-6, 1e6, 1e-6, 1e6, 1e-6, 1e6;
  EXPECT_THROW(o.evaluate(dt), timejerk::Error);
}

}  // namespace
