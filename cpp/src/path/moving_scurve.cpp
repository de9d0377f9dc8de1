#include "timejerk/path/moving_scurve.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>

namespace timejerk {

namespace {

// The state u [s] after `from` under constant jerk j.
SCurve::State advance(const SCurve::State& from, double j, double u) {
  return {from.position + u * (from.velocity + u * (0.5 * from.acceleration + u * j / 6.0)),
          from.velocity + u * (from.acceleration + 0.5 * j * u), from.acceleration + j * u, j};
}

// The lowest velocity within a phase of length d from `from` under jerk j [unit/s].
double lowest_velocity(const SCurve::State& from, double j, double d) {
  double low = std::min(from.velocity, advance(from, j, d).velocity);
  if (j != 0.0) {
    const double u = -from.acceleration / j;  // where the acceleration crosses zero
    if (u > 0.0 && u < d) low = std::min(low, advance(from, j, u).velocity);
  }
  return low;
}

}  // namespace

MovingSCurve::MovingSCurve(double distance, double duration, Ends start, Ends end,
                           double accel_fraction, double jerk_fraction)
    : distance_(distance), duration_(duration), start_(start), end_(end) {
  require_positive(distance, "distance");
  require_positive(duration, "duration");
  for (const auto& [value, name] :
       {std::pair(start.velocity, "start velocity"), std::pair(end.velocity, "end velocity")})
    if (!(std::isfinite(value) && value >= 0.0))
      argument_error(name, "", "must be finite and >= 0 [unit/s], got ", value);
  require_finite(start.acceleration, "start acceleration");
  require_finite(end.acceleration, "end acceleration");
  if (!(accel_fraction > 0.0 && accel_fraction <= 0.5))
    argument_error("accel_fraction", "", "must be in (0, 0.5], got ", accel_fraction);
  if (!(jerk_fraction > 0.0 && jerk_fraction <= 0.5))
    argument_error("jerk_fraction", "", "must be in (0, 0.5], got ", jerk_fraction);
  accel_fraction_ = accel_fraction;
  jerk_fraction_ = jerk_fraction;
  // A velocity below zero by more than rounding (the end's own 0 comes out at -1e-17).
  const auto reverses = [&](double low) {
    return !(low >= -1e-12 * std::max({1.0, start.velocity, end.velocity, std::abs(cruise_)}));
  };
  const double low = setup(duration);
  if (reverses(low)) {
    // The longest duration that keeps every velocity >= 0, by bisection (for the message).
    MovingSCurve probe = *this;
    double lo = 0.0, hi = duration;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (reverses(probe.setup(mid)) ? hi : lo) = mid;
    }
    argument_error("duration", "", duration, " s is too long for a path of ", distance,
                   " m that starts at ", start.velocity, " m/s and ends at ", end.velocity,
                   " m/s: the motion would reverse (lowest path speed ", low,
                   " m/s); at most ", lo, " s");
  }
}

double MovingSCurve::setup(double duration) {
  duration_ = duration;
  const double ta = accel_fraction_ * duration, tj = jerk_fraction_ * ta;
  const double tc = std::max(0.0, ta - 2.0 * tj), tv = std::max(0.0, duration - 2.0 * ta);
  durations_ = {tj, tc, tj, tv, tj, tc, tj};
  // The end position is linear in the cruise speed V: two profiles give the line.
  build(0.0);
  const double at_rest = starts_[7].position;
  build(1.0);
  const double slope = starts_[7].position - at_rest;
  build((distance_ - at_rest) / slope);
  double low = cruise_;
  for (int k = 0; k < 7; ++k)
    low = std::min(low, lowest_velocity(starts_[k], jerks_[k], durations_[k]));
  return low;
}

void MovingSCurve::build(double cruise) {
  cruise_ = cruise;
  const double tj = durations_[0], tc = durations_[1];
  const double a = (cruise - start_.velocity - 0.5 * start_.acceleration * tj) / (tj + tc);
  const double b = (end_.velocity - cruise - 0.5 * end_.acceleration * tj) / (tj + tc);
  jerks_ = {(a - start_.acceleration) / tj, 0.0, -a / tj, 0.0, b / tj, 0.0,
            (end_.acceleration - b) / tj};
  starts_[0] = {0.0, start_.velocity, start_.acceleration, jerks_[0]};
  for (int k = 0; k < 7; ++k) starts_[k + 1] = advance(starts_[k], jerks_[k], durations_[k]);
}

SCurve::State MovingSCurve::evaluate(double t) const {
  if (std::isnan(t)) argument_error("t", "", "must not be NaN");
  if (t >= duration_) return {distance_, end_.velocity, end_.acceleration, jerks_[6]};
  if (t <= 0.0) return {0.0, start_.velocity, start_.acceleration, jerks_[0]};
  double begin = 0.0;
  for (int k = 0; k < 6; ++k) {
    if (t < begin + durations_[k]) return advance(starts_[k], jerks_[k], t - begin);
    begin += durations_[k];
  }
  return advance(starts_[6], jerks_[6], t - begin);
}

}  // namespace timejerk
