// The lagrangian engine's local lengthening onto the limits (lagrangian_detail::stretched, used
// with a binding jerk limit instead of only the uniform scale): on seeded random splines its
// point is certified, holds every limit at 10 kHz samples, and is never longer than the uniform
// scale; a local jerk excess costs far less than the uniform scale; dense jerk-limited plans
// agree with the sparse plan of the same motion.
#include "optimize/lagrangian_run.hpp"
#include "test_spline_support.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/optimize/sqp.hpp"
#include "timejerk/spline/spline.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

namespace {

using timejerk::SqpAlgorithm;
using timejerk::SqpOptions;
using timejerk::SqpResult;
using timejerk::TimeJerkObjective;
using EngineRun = timejerk::lagrangian_detail::Run;
using timejerk::lagrangian_detail::stretch_rounds;
using timejerk::lagrangian_detail::stretched;
using timejerk::testing::Rng;

constexpr double kFraction = 0.9;

// stretched() from dt (evaluated first); `uniform` receives the uniform scale's duration [s].
Eigen::VectorXd stretch_from(EngineRun& run, const Eigen::VectorXd& dt, double& uniform) {
  const timejerk::LimitPenalty none;
  run.evaluate(dt, kFraction, none);
  const Eigen::VectorXd c = run.pl.constraints;
  uniform = run.limit_scale() * run.e.total_time;
  return stretched(run, dt, c, uniform, kFraction);
}

// Every limit at 10 kHz samples of the spline through the objective's waypoints at dt.
void expect_within_limits_sampled(const TimeJerkObjective& obj, const Eigen::VectorXd& dt,
                                  int seed) {
  const timejerk::JointSpline spline(obj.waypoints(), dt, obj.degree());
  for (int d = 1; d <= 3; ++d) {
    const Eigen::VectorXd& limit = d == 1 ? obj.vmax() : d == 2 ? obj.amax() : *obj.jmax();
    const Eigen::VectorXd peak = timejerk::testing::dense_max(spline, d, 1e-4);
    for (Eigen::Index p = 0; p < peak.size(); ++p)
      EXPECT_LE(peak[p], limit[p] * (1.0 + 1e-9)) << "seed " << seed << " d " << d << " p " << p;
  }
}

// 1000 seeded random splines (random-walk waypoints, 1-6 joints, 8-60 intervals of uneven
// lengths), the limits set below the start's maxima (each binds): whenever stretched() returns
// a point, it is certified (and again by an independent evaluation), within every limit at
// 10 kHz samples, no longer than the uniform scale's duration, and cost at most its rounds plus
// Run::scaled's evaluations.
TEST(Stretch, IsCertifiedAndNeverLongerThanTheUniformScale) {
  int returned = 0, shorter = 0;
  for (int seed = 0; seed < 1000; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed) + 1);
    const int N = rng.integer(8, 60), n = rng.integer(1, 6);
    Eigen::MatrixXd q(N + 1, n);
    q.row(0).setZero();
    for (int i = 1; i <= N; ++i)
      for (int p = 0; p < n; ++p) q(i, p) = q(i - 1, p) + rng.uniform(-0.05, 0.1);
    const Eigen::VectorXd dt = timejerk::testing::random_dt(N, rng, 0.005, 0.5, 1.5);
    const TimeJerkObjective probe(q, Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n),
                                  Eigen::VectorXd::Ones(n), 1.0, 0.0, 7);
    const timejerk::Evaluation start = probe.evaluate(dt);
    Eigen::VectorXd vmax(n), amax(n), jmax(n);
    for (int p = 0; p < n; ++p) {
      vmax[p] = std::max(start.max_velocity[p], 1e-3) * rng.uniform(0.5, 1.5);
      amax[p] = std::max(start.max_acceleration[p], 1e-3) * rng.uniform(0.5, 1.5);
      jmax[p] = std::max(start.max_jerk[p], 1e-3) * rng.uniform(0.2, 0.9);
    }
    const TimeJerkObjective obj(q, vmax, amax, jmax, 1.0, 0.0, 7);
    SqpOptions options;
    options.max_evaluations = 1000;
    SqpResult result;
    EngineRun run{obj, options, result};
    double uniform = 0.0;
    const Eigen::VectorXd y = stretch_from(run, dt, uniform);
    EXPECT_LE(result.evaluations, 1 + stretch_rounds() + 1 + 3 + 1) << seed;
    if (y.size() == 0) continue;
    ++returned;
    ASSERT_EQ(y.size(), N);
    EXPECT_TRUE(run.e.feasible) << seed;
    EXPECT_NEAR(run.e.total_time, y.sum(), 1e-12 * y.sum());
    EXPECT_LE(run.e.total_time, uniform * (1.0 + 4e-5)) << seed;  // Run::scaled's retries
    shorter += run.e.total_time < uniform;
    EXPECT_TRUE(obj.evaluate(y).feasible) << seed;
    expect_within_limits_sampled(obj, y, seed);
  }
  std::printf("stretched: %d of 1000 returned a point, %d shorter than the uniform scale\n",
              returned, shorter);
  EXPECT_GT(returned, 300);
  EXPECT_GT(shorter, 300);
}

// A smooth dense timing whose first five intervals are cut to 60 %: the jerk there exceeds its
// limit several times over, while the rest of the motion is within it. The uniform scale pays
// the cube root of that excess on the whole motion; the local lengthening far less.
TEST(Stretch, ALocalJerkExcessCostsLittle) {
  const int N = 400, n = 6;
  const Eigen::MatrixXd q = timejerk::testing::synthetic_waypoints(N, n);
  Eigen::VectorXd dt = Eigen::VectorXd::Constant(N, 12.0 / N);
  const TimeJerkObjective probe(q, Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n),
                                std::nullopt, 1.0, 0.0, 7);
  const timejerk::Evaluation smooth = probe.evaluate(dt);
  for (int i = 0; i < 5; ++i) dt[i] *= 0.6;
  const TimeJerkObjective obj(q, smooth.max_velocity * 1.01, smooth.max_acceleration * 1.01,
                              Eigen::VectorXd(smooth.max_jerk * 1.01), 1.0, 0.0, 7);
  SqpOptions options;
  SqpResult result;
  EngineRun run{obj, options, result};
  double uniform = 0.0;
  const Eigen::VectorXd y = stretch_from(run, dt, uniform);
  ASSERT_EQ(y.size(), N);
  EXPECT_TRUE(obj.evaluate(y).feasible);
  EXPECT_GT(uniform, 1.2 * dt.sum());           // the uniform scale: > 20 % longer
  EXPECT_LT(y.sum(), 1.03 * dt.sum()) << uniform;  // the local one: < 3 %
  std::printf("uniform %.4f s, stretched %.4f s (from %.4f s)\n", uniform, y.sum(), dt.sum());
}

// bench_dense.py's smooth 6-joint path (vmax 1, amax 2) with a binding jerk limit of 20: time
// alone on 1000 intervals (from the coarse level) ends within 6 % of the same motion on 100
// intervals (it ended 22 % above with only the uniform scale: 14.383 against 11.795 s), in
// fewer evaluations than the plan without the jerk limit, certified, deterministically.
TEST(Stretch, DenseJerkLimitedPlanAgreesWithTheSparse) {
  std::vector<double> T;
  std::vector<int> evaluations;
  SqpOptions o;
  o.algorithm = SqpAlgorithm::lagrangian;
  o.max_evaluations = 3000;
  for (int N : {100, 1000}) {
    const Eigen::MatrixXd q = timejerk::testing::synthetic_waypoints(N, 6);
    const TimeJerkObjective obj(q, Eigen::VectorXd::Ones(6), Eigen::VectorXd::Constant(6, 2.0),
                                Eigen::VectorXd::Constant(6, 20.0), 1.0, 0.0, 7);
    const Eigen::VectorXd start = Eigen::VectorXd::Constant(N, 1.0 / N);
    const SqpResult r = timejerk::sqp_minimize(obj, start, o);
    ASSERT_TRUE(r.feasible) << r.message;
    EXPECT_TRUE(obj.evaluate(r.dt).feasible);
    T.push_back(r.evaluation.total_time);
    std::printf("N = %d, jmax 20: T = %.6f s, %s\n", N, r.evaluation.total_time, r.message.c_str());
    if (N == 1000) {
      const SqpResult again = timejerk::sqp_minimize(obj, start, o);
      EXPECT_EQ(again.evaluation.total_time, r.evaluation.total_time);
      const TimeJerkObjective free(q, obj.vmax(), obj.amax(), std::nullopt, 1.0, 0.0, 7);
      const SqpResult unlimited = timejerk::sqp_minimize(free, start, o);
      // the evaluations of every level: the dense run's and its coarse levels' (the message)
      auto total = [](const SqpResult& s) {
        const auto at = s.message.find("(and ");
        return s.evaluations + (at == std::string::npos ? 0 : std::stoi(s.message.substr(at + 5)));
      };
      EXPECT_LT(total(r), total(unlimited)) << r.message << " / " << unlimited.message;
    }
  }
  EXPECT_LT(T[1] / T[0], 1.06);  // measured 1.044
}

}  // namespace
