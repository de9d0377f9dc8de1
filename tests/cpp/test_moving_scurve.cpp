// MovingSCurve, the time scale of a path with moving ends: its end states, continuity, the
// rest case against SCurve::with_duration, a finite-difference check of its derivatives, and
// the error for a duration that would travel the path backwards.
#include "test_support.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/path/moving_scurve.hpp"
#include "timejerk/path/scurve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <string>

namespace {

using timejerk::MovingSCurve;
using timejerk::SCurve;

TEST(MovingSCurve, AtRestEndsItIsTheSymmetricProfileOfThatDuration) {
  const MovingSCurve moving(0.7, 2.5, {}, {}, 0.3, 0.25);
  const SCurve rest = SCurve::with_duration(0.7, 2.5, 0.3, 0.25);
  for (int i = 0; i <= 1000; ++i) {
    const double t = 2.5 * i / 1000.0;
    const auto a = moving.evaluate(t), b = rest.evaluate(t);
    EXPECT_NEAR(a.position, b.position, 1e-13) << t;
    EXPECT_NEAR(a.velocity, b.velocity, 1e-13) << t;
    EXPECT_NEAR(a.acceleration, b.acceleration, 1e-12) << t;
  }
  EXPECT_NEAR(moving.cruise_velocity(), rest.vmax(), 1e-14);
}

TEST(MovingSCurve, MeetsItsEndStatesAndIsContinuousWithTheDerivativesOfItsPosition) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int built = 0;
  for (int c = 0; c < 2000; ++c) {
    const double L = 0.05 + u(rng), T = 0.2 + 3.0 * u(rng);
    const MovingSCurve::Ends start{0.5 * u(rng), u(rng) - 0.5}, end{0.5 * u(rng), u(rng) - 0.5};
    std::optional<MovingSCurve> curve;
    try {
      curve.emplace(L, T, start, end, 0.1 + 0.4 * u(rng), 0.1 + 0.4 * u(rng));
    } catch (const timejerk::ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find("too long"), std::string::npos) << e.what();
      continue;
    }
    ++built;
    // The phases integrate to the path's end in the state asked for.
    const auto& d = curve->phase_durations();
    double begin = 0.0;
    SCurve::State before = curve->evaluate(0.0);
    EXPECT_EQ(before.velocity, start.velocity);
    for (int k = 0; k < 7; ++k) {
      begin += d[k];
      if (k == 6) break;
      const auto left = curve->evaluate(begin * (1.0 - 1e-13)), right = curve->evaluate(begin);
      EXPECT_NEAR(left.position, right.position, 1e-9);
      EXPECT_NEAR(left.velocity, right.velocity, 1e-9);
      EXPECT_NEAR(left.acceleration, right.acceleration, 1e-7);
    }
    const auto last = curve->evaluate(T * (1.0 - 1e-15));
    EXPECT_NEAR(last.position, L, 1e-12 * (1.0 + L));
    EXPECT_NEAR(last.velocity, end.velocity, 1e-10);
    EXPECT_NEAR(last.acceleration, end.acceleration, 1e-8);
    // Velocity and acceleration are the position's derivatives (central differences), and
    // the motion never goes backwards.
    for (int i = 1; i < 50; ++i) {
      const double t = T * i / 50.0, h = 1e-6;
      const auto s = curve->evaluate(t);
      EXPECT_GE(s.velocity, -1e-12);
      EXPECT_NEAR((curve->evaluate(t + h).position - curve->evaluate(t - h).position) / (2 * h),
                  s.velocity, 1e-6);
      EXPECT_NEAR((curve->evaluate(t + h).velocity - curve->evaluate(t - h).velocity) / (2 * h),
                  s.acceleration, 1e-4);
    }
  }
  EXPECT_GT(built, 1000);
}

TEST(MovingSCurve, ADurationThatWouldReverseIsRefusedWithTheLongestThatDoesNot) {
  // 1 m/s onto 0.1 m: with Ta = T / 4 the start alone covers 1 * T / 8 > 0.1 m for T > 0.8 s.
  try {
    MovingSCurve(0.1, 2.0, {1.0, 0.0}, {}, 0.25, 1.0 / 3.0);
    FAIL() << "no error";
  } catch (const timejerk::ArgumentError& e) {
    EXPECT_EQ(e.argument(), "duration");
    const std::string m = e.what();
    EXPECT_NE(m.find("too long"), std::string::npos) << m;
    const auto at = m.find("at most ");
    ASSERT_NE(at, std::string::npos) << m;
    EXPECT_NEAR(std::stod(m.substr(at + 8)), 0.8, 1e-9) << m;
  }
  EXPECT_NO_THROW(MovingSCurve(0.1, 0.79, {1.0, 0.0}, {}, 0.25, 1.0 / 3.0));
  EXPECT_THROW(MovingSCurve(0.1, 0.81, {1.0, 0.0}, {}, 0.25, 1.0 / 3.0),
               timejerk::ArgumentError);
  EXPECT_THROW(MovingSCurve(0.1, 1.0, {-1.0, 0.0}, {}), timejerk::ArgumentError);
}

}  // namespace
