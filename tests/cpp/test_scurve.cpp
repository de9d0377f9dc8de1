// SCurve: the closed forms of each case, the end states, validation, and robustness at the
// case boundaries. (The comparison with Ruckig on thousands of cases is in test_scurve.py.)
#include "test_support.hpp"

#include "timejerk/path/scurve.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using timejerk::SCurve;

using timejerk::testing::message_of;

void expect_phases(const SCurve& c, const std::array<double, 7>& expected) {
  const auto got = c.phase_durations();
  for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << "phase " << k + 1;
  double sum = 0.0;
  for (double x : got) sum += x;
  EXPECT_NEAR(sum, c.duration(), 1e-12);
}

// Closed-form state of phase 1 (jerk +J from rest) and the point symmetry.
void expect_closed_form_shape(const SCurve& c) {
  const double j = c.jmax(), tj = c.phase_durations()[0], t = 0.5 * tj;
  const auto s = c.evaluate(t);
  EXPECT_NEAR(s.position, j * t * t * t / 6.0, 1e-14);
  EXPECT_NEAR(s.velocity, 0.5 * j * t * t, 1e-14);
  EXPECT_NEAR(s.acceleration, j * t, 1e-14);
  EXPECT_DOUBLE_EQ(s.jerk, j);
  const auto mid = c.evaluate(0.5 * c.duration());
  EXPECT_NEAR(mid.position, 0.5 * c.distance(), 1e-12);
  EXPECT_NEAR(mid.acceleration, 0.0, 1e-12);
  const auto end = c.evaluate(c.duration());
  EXPECT_EQ(end.position, c.distance());
  EXPECT_EQ(end.velocity, 0.0);
  EXPECT_EQ(end.acceleration, 0.0);
  EXPECT_EQ(end.jerk, 0.0);
}

TEST(SCurve, AllLimitsReached) {
  // Tj = a/j = 0.2, Tc = v/a - a/j = 0.3, Tv = D/v - Ta = 1 - 0.7 = 0.3.
  const SCurve c(1.0, 1.0, 2.0, 10.0);
  expect_phases(c, {0.2, 0.3, 0.2, 0.3, 0.2, 0.3, 0.2});
  EXPECT_NEAR(c.duration(), 1.7, 1e-14);
  EXPECT_NEAR(c.vmax(), 1.0, 1e-15);
  EXPECT_NEAR(c.amax(), 2.0, 1e-14);
  EXPECT_NEAR(c.jmax(), 10.0, 1e-13);
  // Cruise at vmax; in phase 2 a = amax and v = a Tj / 2 + a (t - Tj).
  EXPECT_NEAR(c.evaluate(0.85).velocity, 1.0, 1e-14);
  EXPECT_NEAR(c.evaluate(0.3).velocity, 0.2 + 2.0 * 0.1, 1e-14);
  EXPECT_NEAR(c.evaluate(0.3).acceleration, 2.0, 1e-14);
  expect_closed_form_shape(c);
}

TEST(SCurve, VelocityNotReached) {
  // D = 0.4 < vmax Ta = 0.7 but >= 2 a^3 / j^2 = 0.16: Tj = 0.2, Ta = (Tj + sqrt(Tj^2 + 4D/a))/2.
  const SCurve c(0.4, 1.0, 2.0, 10.0);
  const double ta = 0.5 * (0.2 + std::sqrt(0.04 + 0.8));
  expect_phases(c, {0.2, ta - 0.4, 0.2, 0.0, 0.2, ta - 0.4, 0.2});
  EXPECT_NEAR(c.amax(), 2.0, 1e-14);
  EXPECT_NEAR(c.vmax(), 2.0 * (ta - 0.2), 1e-14);
  EXPECT_LT(c.vmax(), 1.0);
  expect_closed_form_shape(c);
}

TEST(SCurve, AccelerationNotReached) {
  // vmax jmax = 2 < amax^2 = 4: Tj = sqrt(v/j), Tc = 0, peak a = sqrt(v j) = sqrt(2).
  const SCurve c(5.0, 1.0, 2.0, 2.0);
  const double tj = std::sqrt(0.5);
  expect_phases(c, {tj, 0.0, tj, 5.0 - 2.0 * tj, tj, 0.0, tj});
  EXPECT_NEAR(c.vmax(), 1.0, 1e-15);
  EXPECT_NEAR(c.amax(), std::sqrt(2.0), 1e-14);
  expect_closed_form_shape(c);
}

TEST(SCurve, NeitherReached) {
  // D = 0.1 < 2 a^3 / j^2 = 0.16: Tj = cbrt(D / (2 j)), peak v = j Tj^2, peak a = j Tj.
  const SCurve c(0.1, 1.0, 2.0, 10.0);
  const double tj = std::cbrt(0.005);
  expect_phases(c, {tj, 0.0, tj, 0.0, tj, 0.0, tj});
  EXPECT_NEAR(c.vmax(), 10.0 * tj * tj, 1e-14);
  EXPECT_NEAR(c.amax(), 10.0 * tj, 1e-14);
  EXPECT_NEAR(c.jmax(), 10.0, 1e-12);
  expect_closed_form_shape(c);
}

TEST(SCurve, NegativeDistanceMirrors) {
  const SCurve up(0.7, 1.5, 3.0, 20.0), down(-0.7, 1.5, 3.0, 20.0);
  EXPECT_EQ(down.distance(), -0.7);
  EXPECT_EQ(down.duration(), up.duration());
  EXPECT_EQ(down.vmax(), up.vmax());
  for (double t = -0.1; t < up.duration() + 0.1; t += 0.013) {
    const auto a = up.evaluate(t), b = down.evaluate(t);
    EXPECT_EQ(b.position, -a.position);
    EXPECT_EQ(b.velocity, -a.velocity);
    EXPECT_EQ(b.acceleration, -a.acceleration);
    EXPECT_EQ(b.jerk, -a.jerk);
  }
}

TEST(SCurve, ZeroDistanceIsZeroDuration) {
  const SCurve c(0.0, 1.0, 2.0, 10.0);
  EXPECT_EQ(c.duration(), 0.0);
  EXPECT_EQ(c.vmax(), 0.0);
  for (double x : c.phase_durations()) EXPECT_EQ(x, 0.0);
  const auto s = c.evaluate(1.0);
  EXPECT_EQ(s.position, 0.0);
  EXPECT_EQ(s.velocity, 0.0);
}

TEST(SCurve, ClampsOutsideTheDuration) {
  const SCurve c(2.0, 1.0, 2.0, 10.0);
  const auto before = c.evaluate(-5.0), after = c.evaluate(1e9);
  EXPECT_EQ(before.position, 0.0);
  EXPECT_EQ(before.jerk, 0.0);
  EXPECT_EQ(after.position, 2.0);
  EXPECT_EQ(after.velocity, 0.0);
  EXPECT_EQ(c.evaluate(std::numeric_limits<double>::infinity()).position, 2.0);
  EXPECT_EQ(c.evaluate(0.0).jerk, c.jmax());  // right-continuous: t = 0 is in phase 1
}

TEST(SCurve, RejectsBadArguments) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([] { SCurve(1.0, 0.0, 1.0, 1.0); }), "vmax must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { SCurve(1.0, 1.0, -2.0, 1.0); }), "amax must be finite and > 0, got -2");
  EXPECT_EQ(message_of([&] { SCurve(1.0, 1.0, 1.0, nan); }),
            "jmax must be finite and > 0, got nan");
  EXPECT_EQ(message_of([&] { SCurve(nan, 1.0, 1.0, 1.0); }), "distance must be finite, got nan");
  EXPECT_EQ(message_of([] { SCurve::with_duration(1.0, 0.0); }),
            "duration must be finite and > 0, got 0");
  EXPECT_EQ(message_of([] { SCurve::with_duration(1.0, 2.0, 0.6); }),
            "accel_fraction must be in (0, 0.5], got 0.6");
  EXPECT_EQ(message_of([] { SCurve::with_duration(1.0, 2.0, 0.25, 0.0); }),
            "jerk_fraction must be in (0, 0.5], got 0");
  EXPECT_EQ(message_of([&] { SCurve(1.0, 1.0, 1.0, 1.0).evaluate(nan); }), "t must not be NaN");
  // A duration so short that the peak jerk overflows (evaluate gave NaN states before).
  EXPECT_EQ(message_of([] { SCurve::with_duration(1.0, 1e-300); }),
            "duration 1e-300 s is too short for distance 1: the peak jerk inf is not a finite "
            "positive number");
  EXPECT_EQ(message_of([] { SCurve::with_duration(-2.0, 1e-110); }).substr(0, 46),
            "duration 1e-110 s is too short for distance -2");
}

TEST(SCurve, WithDurationFormulas) {
  // T = 20, Ta = 5, Tj = 5/3: V = D/(T - Ta), A = V/(Ta - Tj), J = A/Tj.
  const double d = 1.3, T = 20.0, ta = 5.0, tj = 5.0 / 3.0;
  const auto c = SCurve::with_duration(d, T);
  EXPECT_EQ(c.duration(), T);
  expect_phases(c, {tj, ta - 2 * tj, tj, T - 2 * ta, tj, ta - 2 * tj, tj});
  EXPECT_NEAR(c.vmax(), d / (T - ta), 1e-15);
  EXPECT_NEAR(c.amax(), d / (T - ta) / (ta - tj), 1e-15);
  EXPECT_NEAR(c.jmax(), d / (T - ta) / (ta - tj) / tj, 1e-15);
  EXPECT_EQ(c.evaluate(T).position, d);
  expect_closed_form_shape(c);
  // The extreme fractions: no constant-acceleration phase, no cruise.
  const auto tri = SCurve::with_duration(d, T, 0.5, 0.5);
  expect_phases(tri, {5.0, 0.0, 5.0, 0.0, 5.0, 0.0, 5.0});
  expect_closed_form_shape(tri);
  const auto rest = SCurve::with_duration(0.0, T);
  EXPECT_EQ(rest.duration(), T);
  EXPECT_EQ(rest.evaluate(3.0).position, 0.0);
  EXPECT_EQ(rest.vmax(), 0.0);
}

// Random draw in [lo, hi) from our own double conversion (the standard distributions are
// implementation-defined).
double draw(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Continuity of position, velocity and acceleration, and the limits, sampled densely.
void expect_sound(const SCurve& c, double vmax, double amax, double jmax) {
  ASSERT_TRUE(std::isfinite(c.duration()));
  const double slack = 1.0 + 1e-9;
  const int n = 2000;
  const double dt = c.duration() / n;
  auto prev = c.evaluate(0.0);
  for (int i = 1; i <= n; ++i) {
    const auto s = c.evaluate(i * dt);
    ASSERT_TRUE(std::isfinite(s.position) && std::isfinite(s.velocity) &&
                std::isfinite(s.acceleration) && std::isfinite(s.jerk));
    ASSERT_LE(std::abs(s.velocity), vmax * slack);
    ASSERT_LE(std::abs(s.acceleration), amax * slack);
    ASSERT_LE(std::abs(s.jerk), jmax * slack);
    // |a(t) - a(t - dt)| <= J dt, |v(t) - v(t - dt)| <= A dt: no jumps.
    ASSERT_LE(std::abs(s.acceleration - prev.acceleration), jmax * dt * slack + 1e-12);
    ASSERT_LE(std::abs(s.velocity - prev.velocity), amax * dt * slack + 1e-12);
    prev = s;
  }
  EXPECT_EQ(prev.position, c.distance());
}

TEST(SCurve, RobustAtTheCaseBoundaries) {
  std::mt19937_64 rng(20240603);
  for (int i = 0; i < 300; ++i) {
    const double v = draw(rng, 0.2, 3.0), a = draw(rng, 0.5, 10.0), j = draw(rng, 1.0, 50.0);
    const double eps = draw(rng, -4.0, 4.0) * std::numeric_limits<double>::epsilon();
    // vmax jmax = amax^2 (trapezoid vs triangle acceleration), to rounding.
    const double v_edge = a * a / j * (1.0 + eps);
    // D = vmax Ta (cruise vanishes) and D = 2 amax^3 / jmax^2 (amax just reached).
    const double ta = (v * j >= a * a) ? a / j + v / a : 2.0 * std::sqrt(v / j);
    for (const double d : {v * ta * (1.0 + eps), 2.0 * a * a * a / (j * j) * (1.0 + eps)}) {
      expect_sound(SCurve(d, v, a, j), v, a, j);
      expect_sound(SCurve(d, v_edge, a, j), v_edge, a, j);
    }
  }
}

TEST(SCurve, TinyAndHugeDistances) {
  for (const double d : {1e-300, 1e-12, 1e-6, 1e6}) {
    const SCurve c(d, 1.0, 2.0, 10.0);
    expect_sound(c, 1.0, 2.0, 10.0);
    EXPECT_GT(c.duration(), 0.0);
  }
}

}  // namespace
