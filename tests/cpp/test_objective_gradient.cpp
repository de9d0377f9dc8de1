// TimeJerkObjective::evaluate(dt, true): the adjoint gradients of T, J, the fitness and the
// joint maxima against central finite differences, on random dt (0.3..2 x uniform), degrees 3, 5
// and 7, with and without jmax. The reference maxima are located independently of the
// objective: JointSpline's Bernstein coefficients, dense sampling, then Newton on p' = 0.
#include "test_spline_support.hpp"
#include "timejerk/spline/bernstein.hpp"
#include "timejerk/objective/objective.hpp"
#include "timejerk/spline/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace {

using timejerk::Evaluation;
using timejerk::JointSpline;
using timejerk::TimeJerkObjective;
using timejerk::testing::Rng;
using timejerk::testing::synthetic_waypoints;

std::vector<double> differences(const std::vector<double>& c) {
  std::vector<double> d(c.size() > 1 ? c.size() - 1 : 1, 0.0);
  for (std::size_t i = 0; i + 1 < c.size(); ++i) d[i] = (c.size() - 1) * (c[i + 1] - c[i]);
  return d;
}

double value(const std::vector<double>& c, double s) {
  return timejerk::bernstein_value(c.data(), static_cast<int>(c.size()), s);
}

// The local maximiser of |p| near s0 on [0, 1] (Newton on p' = 0, kept inside).
double polish(const std::vector<double>& c, double s) {
  if (c.size() < 3) return s;
  const auto d1 = differences(c), d2 = differences(d1);
  for (int it = 0; it < 50; ++it) {
    const double f = value(d1, s), fp = value(d2, s);
    if (fp == 0.0) break;
    const double next = std::min(1.0, std::max(0.0, s - f / fp));
    if (std::abs(next - s) < 1e-15) return next;
    s = next;
  }
  return s;
}

struct Located {
  int segment = -1;
  double s = 0.0, peak = 0.0, runner_up = 0.0;  // the largest and the second local peak of |p|
};

// All local maxima of |p| per segment by sampling (64 points) and polishing.
Located locate(const JointSpline& spline, int joint, int d) {
  Located out;
  std::vector<std::pair<double, std::pair<int, double>>> peaks;
  for (int j = 0; j < spline.intervals(); ++j) {
    const Eigen::VectorXd b = spline.bernstein(joint, j, d);
    const std::vector<double> c(b.data(), b.data() + b.size());
    constexpr int G = 64;
    std::vector<double> v(G + 1);
    for (int g = 0; g <= G; ++g) v[g] = std::abs(value(c, static_cast<double>(g) / G));
    for (int g = 0; g <= G; ++g) {
      const bool left = g == 0 || v[g] >= v[g - 1], right = g == G || v[g] >= v[g + 1];
      if (!(left && right)) continue;
      double s = g / double(G);
      if (g == 0 || g == G) {
        // An end sample may stand for a stationary point just inside the segment.
        const double inner = polish(c, g == 0 ? 0.5 / G : 1.0 - 0.5 / G);
        if (std::abs(inner - s) <= 1.0 / G && std::abs(value(c, inner)) > std::abs(value(c, s)))
          s = inner;
      } else {
        s = polish(c, s);
      }
      peaks.push_back({std::abs(value(c, s)), {j, s}});
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](auto& a, auto& b) { return a.first > b.first; });
  out.peak = peaks[0].first;
  out.segment = peaks[0].second.first;
  out.s = peaks[0].second.second;
  // A knot peak appears in both neighbouring segments: the runner-up is the next distinct time.
  const auto& spline_times = spline.times();
  const double t0 = spline_times[out.segment] + out.s * spline.dt()[out.segment];
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    const int j = peaks[i].second.first;
    const double t = spline_times[j] + peaks[i].second.second * spline.dt()[j];
    if (std::abs(t - t0) > 1e-9) {
      out.runner_up = peaks[i].first;
      break;
    }
  }
  return out;
}

// |q^(d)| of the located peak after moving dt: re-polished in the same segment.
double peak_at(const Eigen::MatrixXd& Q, const Eigen::VectorXd& dt, int k, int joint, int d,
               const Located& at) {
  const JointSpline spline(Q, dt, k);
  const Eigen::VectorXd b = spline.bernstein(joint, at.segment, d);
  const std::vector<double> c(b.data(), b.data() + b.size());
  const bool end = at.s == 0.0 || at.s == 1.0;
  return std::abs(value(c, end ? at.s : polish(c, at.s)));
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

TEST(ObjectiveGradient, MatchesCentralFiniteDifferences) {
  Rng rng(2027);
  int checked_maxima = 0, skipped_ties = 0, trials = 0;
  for (int k : {3, 5, 7}) {
    for (bool with_jmax : {false, true}) {
      // n = 3 takes the generic kernels, n = 6 the compile-time ones of the common arm.
      const int N = 9, n = with_jmax ? 6 : 3;
      const Eigen::MatrixXd Q = synthetic_waypoints(N, n);
      std::optional<Eigen::VectorXd> jmax;
      if (with_jmax) jmax = Eigen::VectorXd::Constant(n, 40.0);
      const TimeJerkObjective objective(Q, Eigen::VectorXd::Constant(n, 1.0),
                                        Eigen::VectorXd::Constant(n, 2.0), jmax, 0.6, 0.4, k);
      const double uniform = 0.25;
      for (int trial = 0; trial < 40; ++trial, ++trials) {
        Eigen::VectorXd dt(N);
        for (int i = 0; i < N; ++i) dt[i] = uniform * rng.uniform(0.3, 2.0);
        const Evaluation e = objective.evaluate(dt, true);
        ASSERT_EQ(e.fitness_gradient.size(), N);
        ASSERT_EQ(e.max_velocity_gradient.rows(), n);
        ASSERT_EQ(e.max_velocity_gradient.cols(), N);
        Eigen::VectorXd fd_fitness(N), fd_jerk(N), fd_time(N);
        const JointSpline base(Q, dt, k);
        std::vector<Located> located;
        for (int d = 1; d <= 3; ++d)
          for (int p = 0; p < n; ++p) located.push_back(locate(base, p, d));
        Eigen::MatrixXd fd_max(3 * n, N);
        // Five-point central differences with h = 2e-4 dt_i: truncation O(h^4) ~ 1e-14 relative,
        // and the step is large against the ~1e-10 relative noise of a value computed through
        // the spline system (with h = 1e-6 dt_i that noise alone reaches 1e-6 on short intervals).
        for (int i = 0; i < N; ++i) {
          const double h = 2e-4 * dt[i];
          const double w[4] = {1.0, -8.0, 8.0, -1.0}, step[4] = {-2.0, -1.0, 1.0, 2.0};
          fd_fitness[i] = fd_jerk[i] = fd_time[i] = 0.0;
          fd_max.col(i).setZero();
          for (int q = 0; q < 4; ++q) {
            Eigen::VectorXd x = dt;
            x[i] += step[q] * h;
            const Evaluation ex = objective.evaluate(x);
            fd_fitness[i] += w[q] * ex.fitness / (12 * h);
            fd_jerk[i] += w[q] * ex.jerk / (12 * h);
            fd_time[i] += w[q] * ex.total_time / (12 * h);
            for (int r = 0; r < 3 * n; ++r)
              fd_max(r, i) += w[q] * peak_at(Q, x, k, r % n, r / n + 1, located[r]) / (12 * h);
          }
        }
        EXPECT_LE(max_abs(fd_time - Eigen::VectorXd::Ones(N)), 1e-6);
        EXPECT_LE(max_abs(e.jerk_gradient - fd_jerk), 1e-6 * max_abs(fd_jerk))
            << "k=" << k << "\n" << e.jerk_gradient.transpose() << "\n" << fd_jerk.transpose()
            << "\n" << dt.transpose();
        EXPECT_LE(max_abs(e.fitness_gradient - fd_fitness), 1e-6 * max_abs(fd_fitness));
        for (int r = 0; r < 3 * n; ++r) {
          const Located& at = located[r];
          // Away from ties only: a second peak within 1e-4 may take over inside the FD step.
          if (at.runner_up > at.peak * (1.0 - 1e-4)) {
            ++skipped_ties;
            continue;
          }
          const int d = r / n + 1, p = r % n;
          const Eigen::MatrixXd& G = d == 1   ? e.max_velocity_gradient
                                     : d == 2 ? e.max_acceleration_gradient
                                              : e.max_jerk_gradient;
          const Eigen::VectorXd g = G.row(p).transpose(), ref = fd_max.row(r).transpose();
          EXPECT_LE(max_abs(g - ref), 1e-5 * max_abs(ref))
              << "k=" << k << " d=" << d << " joint=" << p << " trial=" << trial << " seg="
              << at.segment << " s=" << at.s << " peak=" << at.peak << " runner=" << at.runner_up
              << "\n" << g.transpose() << "\n" << ref.transpose();
          ++checked_maxima;
        }
      }
    }
  }
  EXPECT_EQ(trials, 240);
  EXPECT_GT(checked_maxima, 120 * 9 * 3 / 2);  // ties (and k = 3's piecewise-constant jerk) aside
  (void)skipped_ties;
}

TEST(ObjectiveGradient, PlainEvaluationComputesNoGradient) {
  const Eigen::MatrixXd Q = synthetic_waypoints(5, 2);
  const TimeJerkObjective objective(Q, Eigen::VectorXd::Constant(2, 1.0),
                                    Eigen::VectorXd::Constant(2, 2.0));
  const Eigen::VectorXd dt = Eigen::VectorXd::Constant(5, 0.3);
  const Evaluation plain = objective.evaluate(dt), without = objective.evaluate(dt, false);
  EXPECT_EQ(plain.fitness_gradient.size(), 0);
  EXPECT_EQ(without.max_velocity_gradient.size(), 0);
  const Evaluation with = objective.evaluate(dt, true);
  EXPECT_EQ(with.fitness, plain.fitness);  // the value is the plain path's, bit for bit
  EXPECT_EQ(with.max_velocity, plain.max_velocity);
}

}  // namespace
