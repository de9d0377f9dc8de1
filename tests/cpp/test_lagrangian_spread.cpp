// The coarse level's spread onto dense knots (starts.cpp): shaped near the rest knots and fitted
// locally onto the limits, against the plain smooth spread, on the coarse level's own plan.
#include "optimize/lagrangian.hpp"
#include "optimize/lagrangian_run.hpp"
#include "test_spline_support.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/optimize/sqp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using timejerk::Evaluation;
using timejerk::SqpAlgorithm;
using timejerk::SqpOptions;
using timejerk::TimeJerkObjective;

// The uniform time scale that puts dt's certified maxima onto the limits (> 1: over them).
double uniform_scale(const TimeJerkObjective& obj, const Eigen::VectorXd& dt) {
  const Evaluation e = obj.evaluate(dt, false);
  double s = 0.0;
  for (int p = 0; p < obj.dof(); ++p) {
    s = std::max(s, e.max_velocity[p] / obj.vmax()[p]);
    s = std::max(s, std::sqrt(e.max_acceleration[p] / obj.amax()[p]));
  }
  return s;
}

// Time alone on every 10th knot of `obj` (the engine's coarse level), certified.
Eigen::VectorXd coarse_plan(const TimeJerkObjective& obj, const std::vector<int>& knots,
                            double& T) {
  Eigen::MatrixXd q(knots.size(), obj.dof());
  for (std::size_t k = 0; k < knots.size(); ++k) q.row(k) = obj.waypoints().row(knots[k]);
  const TimeJerkObjective coarse(q, obj.vmax(), obj.amax(), std::nullopt, 1.0, 0.0, 7);
  SqpOptions o;
  o.algorithm = SqpAlgorithm::lagrangian;
  o.max_evaluations = 1500;
  const int K = static_cast<int>(knots.size()) - 1;
  const auto r = timejerk::sqp_minimize(coarse, Eigen::VectorXd::Constant(K, 1.0 / K), o);
  EXPECT_TRUE(r.feasible);
  T = r.evaluation.total_time;
  return r.dt;
}

// A velocity-limited rest-to-rest sweep of 6 joints at 1000 waypoints (benchmarks/
// bench_torque.py's UR5e path: speed limits ~pi rad/s, amax 200 rad/s^2): the whole start and
// stop lie within one coarse interval at each end.
TimeJerkObjective sweep(int N) {
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.0, -1.9, 1.6, -1.2, -1.6, 0.0).finished();
  const Eigen::VectorXd q1 = (Eigen::VectorXd(6) << 2.4, -0.9, 0.4, -2.4, -0.6, 1.5).finished();
  Eigen::MatrixXd q(N + 1, 6);
  for (int i = 0; i <= N; ++i) {
    const double s = static_cast<double>(i) / N;
    for (int p = 0; p < 6; ++p)
      q(i, p) = q0[p] + (q1[p] - q0[p]) * s + 0.25 * std::sin(M_PI * s) * std::cos(p);
  }
  const Eigen::VectorXd vmax =
      (Eigen::VectorXd(6) << 3.14, 3.14, 3.14, 3.14, 3.14, 3.14).finished();
  return TimeJerkObjective(q, vmax, Eigen::VectorXd::Constant(6, 200.0), std::nullopt, 1.0, 0.0,
                           7);
}

TEST(LagrangianSpread, ShapedAtTheRestsTheSpreadNeedsNoLargeScale) {
  // The plain smooth spread of the coarse plan puts the whole start (and stop) into fine
  // lengths near the coarse rate: ~2.5x over the limits there (measured 2.55, 6.5x amax). In
  // the forward-backward pass's shape near the rests it is ~1.2x (measured 1.21), and the fine
  // lengths still sum to the coarse intervals' (within 10 % each, as the plain spread's rates
  // spline; 1 % in all).
  const TimeJerkObjective obj = sweep(999);
  const std::vector<int> knots = timejerk::coarse_knots(obj, 10);
  double T = 0.0;
  const Eigen::VectorXd coarse = coarse_plan(obj, knots, T);
  const Eigen::VectorXd plain = timejerk::prolong_dt(knots, coarse);
  const Eigen::VectorXd shaped =
      timejerk::prolong_dt(knots, coarse, timejerk::rest_shape(obj, knots, 10));
  const double s_plain = uniform_scale(obj, plain), s_shaped = uniform_scale(obj, shaped);
  std::printf("coarse T %.5f s; uniform scale plain %.4f, shaped %.4f\n", T, s_plain, s_shaped);
  EXPECT_GT(s_plain, 2.0);
  EXPECT_LT(s_shaped, 1.35);
  EXPECT_GT(shaped.minCoeff(), 0.0);
  const Eigen::VectorXd sums = timejerk::restrict_dt(knots, shaped);
  for (Eigen::Index k = 0; k < sums.size(); ++k) EXPECT_NEAR(sums[k] / coarse[k], 1.0, 0.1) << k;
  EXPECT_NEAR(shaped.sum() / coarse.sum(), 1.0, 0.01);
}

TEST(LagrangianSpread, AShapeOfOnesIsThePlainSpread) {
  const TimeJerkObjective obj = sweep(120);
  const std::vector<int> knots = timejerk::coarse_knots(obj, 10);
  Eigen::VectorXd coarse(static_cast<Eigen::Index>(knots.size()) - 1);
  for (Eigen::Index k = 0; k < coarse.size(); ++k) coarse[k] = 1.0 + 0.3 * std::sin(0.7 * k);
  const Eigen::VectorXd plain = timejerk::prolong_dt(knots, coarse);
  const Eigen::VectorXd ones =
      timejerk::prolong_dt(knots, coarse, Eigen::VectorXd::Ones(obj.dimension()));
  EXPECT_LT((plain - ones).cwiseAbs().maxCoeff(), 1e-15);
  // Away from the rests (beyond 3 reaches) the rest shape is exactly 1.
  const Eigen::VectorXd shape = timejerk::rest_shape(obj, knots, 10);
  for (int i = 30; i < 90; ++i) EXPECT_EQ(shape[i], 1.0) << i;
  EXPECT_NE(shape[0], 1.0);
  EXPECT_NE(shape[119], 1.0);
}

TEST(LagrangianSpread, TheLocalFitLengthensOnlyAndLandsNearTheCoarseDuration) {
  // bench_dense.py's smooth path at 1500 waypoints: the plain spread needs a uniform ~1.03
  // (bumps ~8 intervals wide, in acceleration). Lengthened locally, its duration after the
  // uniform scale loses less than a third of the plain spread's against the coarse duration
  // (measured on this coarse plan: 7.3 % plain, 1.2 % fitted; the engine's own coarse plan,
  // from another start, 0.43 %), and no interval is shorter than in the spread.
  const int N = 1499;
  const TimeJerkObjective obj(timejerk::testing::synthetic_waypoints(N, 6),
                              Eigen::VectorXd::Constant(6, 1.0), Eigen::VectorXd::Constant(6, 2.0),
                              std::nullopt, 1.0, 0.0, 7);
  const std::vector<int> knots = timejerk::coarse_knots(obj, 10);
  double T = 0.0;
  const Eigen::VectorXd coarse = coarse_plan(obj, knots, T);
  const Eigen::VectorXd spread =
      timejerk::prolong_dt(knots, coarse, timejerk::rest_shape(obj, knots, 10));
  const double plain_scaled = uniform_scale(obj, spread) * spread.sum();
  SqpOptions o;
  o.algorithm = SqpAlgorithm::lagrangian;
  timejerk::SqpResult result;
  timejerk::lagrangian_detail::Run run{obj, o, result};
  const Eigen::VectorXd fitted = timejerk::lagrangian_detail::fit_locally(run, spread, 0.9, 6, 20);
  EXPECT_LE(result.evaluations, 7);
  for (int i = 0; i < N; ++i) EXPECT_GE(fitted[i], spread[i]) << i;
  const double fitted_scaled = uniform_scale(obj, fitted) * fitted.sum();
  std::printf("coarse T %.5f s; plain spread scaled %.5f s, fitted %.5f s\n", T, plain_scaled,
              fitted_scaled);
  EXPECT_GT(uniform_scale(obj, spread), 1.01);
  EXPECT_LT(fitted_scaled, plain_scaled);
  EXPECT_LT(fitted_scaled / T, 1.02);
  EXPECT_LT(fitted_scaled - T, (plain_scaled - T) / 3.0);
}

TEST(LagrangianSpread, DenseTimeAloneFromTheFittedSpreadMatchesTheSparseDuration) {
  // The same smooth path at 401 and 1500 waypoints, time alone, certified: within 0.5 % of each
  // other (measured 0.25 %; with the plain spread the 1500-waypoint plan stopped at its scaled
  // start, 2.3 % longer), deterministically.
  std::vector<double> T;
  for (int N : {400, 1499}) {
    const TimeJerkObjective obj(timejerk::testing::synthetic_waypoints(N, 6),
                                Eigen::VectorXd::Constant(6, 1.0),
                                Eigen::VectorXd::Constant(6, 2.0), std::nullopt, 1.0, 0.0, 7);
    SqpOptions o;
    o.algorithm = SqpAlgorithm::lagrangian;
    o.max_evaluations = 3000;
    const auto r = timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(N, 1.0 / N), o);
    ASSERT_TRUE(r.feasible);
    EXPECT_TRUE(obj.evaluate(r.dt, false).feasible);
    T.push_back(r.evaluation.total_time);
    std::printf("N = %d: T = %.6f s (%s)\n", N, r.evaluation.total_time, r.message.c_str());
    if (N == 1499) {
      const auto again = timejerk::sqp_minimize(obj, Eigen::VectorXd::Constant(N, 1.0 / N), o);
      EXPECT_EQ(again.evaluation.total_time, r.evaluation.total_time);
    }
  }
  EXPECT_NEAR(T[1] / T[0], 1.0, 0.005);
}

}  // namespace
