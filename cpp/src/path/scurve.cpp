#include "timejerk/path/scurve.hpp"

#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <cmath>

namespace timejerk {

SCurve::SCurve(double distance, double vmax, double amax, double jmax) {
  require_finite(distance, "distance");
  require_positive(vmax, "vmax");
  require_positive(amax, "amax");
  require_positive(jmax, "jmax");
  const double d = std::abs(distance);
  double tj = 0.0, tc = 0.0, tv = 0.0;
  if (d > 0.0) {
    // Acceleration to vmax: with amax reached (trapezoidal acceleration) or not (triangular).
    // Compared as ratios: vmax jmax >= amax^2 overflowed to inf >= inf for limits near 1e300
    // (SCurve(1, 1e12, 1e300, 1e300) then peaked at 6.3e99, far above vmax).
    if (vmax / amax >= amax / jmax) {
      tj = amax / jmax;
      tc = std::max(0.0, vmax / amax - tj);
    } else {
      tj = std::sqrt(vmax / jmax);
    }
    tv = d / vmax - (2.0 * tj + tc);
    if (!(tv > 0.0)) {
      // vmax is not reached: no cruise; the peak velocity follows from the distance.
      tv = 0.0;
      if (d >= 2.0 * amax * (amax / jmax) * (amax / jmax)) {  // D >= 2 amax^3 / jmax^2
        tj = amax / jmax;
        // Ta = (Tj + sqrt(Tj^2 + 4 D/amax)) / 2 solves D = amax (Ta - Tj) Ta; Tc = Ta - 2 Tj.
        tc = std::max(0.0, 0.5 * (std::sqrt(tj * tj + 4.0 * d / amax) - 3.0 * tj));
      } else {
        tj = std::cbrt(d / (2.0 * jmax));  // D = 2 J Tj^3
        tc = 0.0;
      }
    }
  }
  *this = SCurve(distance, 2.0 * (2.0 * tj + tc) + tv, tj, tc, tv);
}

SCurve SCurve::with_duration(double distance, double duration, double accel_fraction,
                             double jerk_fraction) {
  require_finite(distance, "distance");
  require_positive(duration, "duration");
  if (!(accel_fraction > 0.0 && accel_fraction <= 0.5))
    argument_error("accel_fraction", "", "must be in (0, 0.5], got ", accel_fraction);
  if (!(jerk_fraction > 0.0 && jerk_fraction <= 0.5))
    argument_error("jerk_fraction", "", "must be in (0, 0.5], got ", jerk_fraction);
  const double ta = accel_fraction * duration;
  const double tj = jerk_fraction * ta;
  return SCurve(distance, duration, tj, std::max(0.0, ta - 2.0 * tj),
                std::max(0.0, duration - 2.0 * ta));
}

SCurve::SCurve(double distance, double duration, double jerk_time, double const_accel_time,
               double cruise_time)
    : sign_(distance < 0.0 ? -1.0 : 1.0),
      magnitude_(std::abs(distance)),
      duration_(duration),
      tj_(jerk_time),
      tc_(const_accel_time),
      tv_(cruise_time) {
  if (magnitude_ == 0.0) return;  // at rest throughout: V = A = J = 0
  velocity_ = magnitude_ / (2.0 * tj_ + tc_ + tv_);  // V = D / (Ta + Tv)
  acceleration_ = velocity_ / (tj_ + tc_);           // A = V / (Ta - Tj)
  jerk_ = acceleration_ / tj_;                       // J = A / Tj
  // E.g. with_duration(1, 1e-300): J = D / (Ta Tj (Ta - Tj)) overflows and evaluate() would
  // return NaN states. (SCurve's own peaks stay below its finite limits.)
  // And with_duration(1, 1e300) underflows it to 0: too long, not too short.
  if (!std::isfinite(jerk_) || !(jerk_ > 0.0))
    argument_error("duration", "", duration, " s is too ", jerk_ > 0.0 ? "short" : "long",
                   " for distance ", distance, ": the peak jerk ", jerk_,
                   " is not a finite positive number");
}

std::array<double, 7> SCurve::phase_durations() const {
  return {tj_, tc_, tj_, tv_, tj_, tc_, tj_};
}

std::array<double, 3> SCurve::first_half(double tau) const {
  const double j = jerk_, a = acceleration_, v = velocity_;
  const double ta = 2.0 * tj_ + tc_;
  if (tau < tj_)  // jerk +J from rest
    return {j * tau * tau * tau / 6.0, 0.5 * j * tau * tau, j * tau};
  if (tau < tj_ + tc_) {  // constant acceleration A
    const double u = tau - tj_;
    const double v1 = 0.5 * a * tj_;
    return {j * tj_ * tj_ * tj_ / 6.0 + v1 * u + 0.5 * a * u * u, v1 + a * u, a};
  }
  if (tau < ta) {  // jerk -J into the cruise, written backwards from Ta as in eq. (1)
    const double r = ta - tau;
    return {0.5 * v * ta - v * r + j * r * r * r / 6.0, v - 0.5 * j * r * r, j * r};
  }
  return {0.5 * v * ta + v * (tau - ta), v, 0.0};  // cruise
}

SCurve::State SCurve::evaluate(double t) const {
  if (std::isnan(t)) argument_error("t", "", "must not be NaN");
  if (t >= duration_) return {distance(), 0.0, 0.0, 0.0};
  if (t < 0.0) return {0.0, 0.0, 0.0, 0.0};

  // Jerk of the phase holding t (right-continuous: a boundary belongs to the later phase).
  static constexpr std::array<double, 7> jerk_sign = {1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0};
  const auto phases = phase_durations();
  double jerk = 0.0, end = 0.0;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    end += phases[k];
    if (t < end) {
      jerk = jerk_sign[k] * jerk_;
      break;
    }
  }

  // Point symmetry s(T - t) = D - s(t): the second half is evaluated from the end.
  const bool second = t > 0.5 * duration_;
  const auto [p, v, a] = first_half(second ? duration_ - t : t);
  const double position = second ? magnitude_ - p : p;
  const double acceleration = second ? -a : a;
  return {sign_ * position, sign_ * v, sign_ * acceleration, sign_ * jerk};
}

}  // namespace timejerk
