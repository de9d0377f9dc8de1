// The seven-segment ("double-S") jerk-limited rest-to-rest motion profile.
//
// A scalar motion s(t) from 0 to `distance` that starts and ends at rest (zero velocity and
// acceleration) with piecewise-constant jerk over seven phases (durations T1..T7):
//
//   phase        1     2     3     4      5     6     7
//   jerk        +J     0    -J     0     -J     0    +J
//   duration    Tj    Tc    Tj    Tv     Tj    Tc    Tj
//
// Tj: jerk phase, Tc: constant-acceleration phase, Tv: cruise at the peak velocity V;
// Ta = 2 Tj + Tc is the acceleration (and deceleration) time, T = 2 Ta + Tv the duration.
// The peaks are A = J Tj (acceleration) and V = A (Ta - Tj) (velocity), and
// distance = V (Ta + Tv). The profile is point-symmetric: s(T - t) = distance - s(t).
//
// Two constructions:
// - SCurve(distance, vmax, amax, jmax): the minimum-time profile under the limits
//   (Biagiotti & Melchiorri, "Trajectory Planning for Automatic Machines and Robots", 2008,
//   sec. 3.4, for v0 = v1 = 0). With D = |distance|:
//     amax reachable before vmax (vmax jmax >= amax^2): Tj = amax/jmax, Tc = vmax/amax - amax/jmax
//     otherwise:                                         Tj = sqrt(vmax/jmax), Tc = 0
//     Tv = D/vmax - Ta; if Tv >= 0 the peak velocity is vmax. Otherwise Tv = 0 and
//     D >= 2 amax^3/jmax^2 (amax still reached): Tj = amax/jmax,
//                          Ta = (Tj + sqrt(Tj^2 + 4 D/amax)) / 2, Tc = Ta - 2 Tj
//     D <  2 amax^3/jmax^2 (neither reached):    Tj = cbrt(D / (2 jmax)), Tc = 0.
//   All four cases meet continuously at their boundaries, and no case takes a square root of
//   a negative number, so rounding near a boundary cannot produce NaN.
// - SCurve::with_duration(distance, T, accel_fraction, jerk_fraction): the symmetric profile of
//   exactly duration T with Ta = accel_fraction T, Tj = jerk_fraction Ta, Tv = T - 2 Ta, and
//     V = D / (T - Ta),   A = V / (Ta - Tj),   J = A / Tj.
//   This is the time scale of a task (paper, sec. II.A, eq. (1)).
//
// In both, V, A and J are finally derived from (D, Tj, Tc, Tv) by the last three formulas, so
// the distance is met to rounding whatever the case.
//
// Negative distance: the profile is mirrored (position, velocity, acceleration and jerk change
// sign); distance() keeps the sign, vmax()/amax()/jmax() are magnitudes. Distance 0 gives a
// zero-duration profile (SCurve) or a profile at rest for the whole duration (with_duration).
//
// Units: distance in the unit of the motion ([m] along a path, or [rad]), time [s], velocity
// [unit/s], acceleration [unit/s^2], jerk [unit/s^3].
#pragma once

#include <array>

namespace timejerk {

class SCurve {
 public:
  /// The kinematic state at one instant.
  struct State {
    double position;      ///< s(t) [unit]
    double velocity;      ///< ds/dt [unit/s]
    double acceleration;  ///< d2s/dt2 [unit/s^2]
    double jerk;          ///< d3s/dt3 [unit/s^3]; right-continuous at phase boundaries
  };

  /// The minimum-time rest-to-rest profile over `distance` [unit] (any sign, finite) under the
  /// limits vmax [unit/s], amax [unit/s^2], jmax [unit/s^3] (each finite and > 0).
  /// Throws std::invalid_argument naming the argument otherwise.
  SCurve(double distance, double vmax, double amax, double jmax);

  /// The symmetric profile over `distance` [unit] (finite, any sign) that takes exactly
  /// `duration` [s] (finite, > 0), accelerating for accel_fraction * duration
  /// (0 < accel_fraction <= 0.5) of which the two jerk phases take jerk_fraction each
  /// (0 < jerk_fraction <= 0.5). See the header comment for the formulas.
  static SCurve with_duration(double distance, double duration, double accel_fraction = 0.25,
                              double jerk_fraction = 1.0 / 3.0);

  /// Total time T [s] (the sum of phase_durations() to rounding; exact for with_duration).
  double duration() const { return duration_; }
  /// Signed distance travelled [unit].
  double distance() const { return sign_ * magnitude_; }
  /// T1..T7 [s]: (Tj, Tc, Tj, Tv, Tj, Tc, Tj).
  std::array<double, 7> phase_durations() const;
  /// Peak |velocity| reached [unit/s] (0 for distance 0).
  double vmax() const { return velocity_; }
  /// Peak |acceleration| reached [unit/s^2] (0 for distance 0).
  double amax() const { return acceleration_; }
  /// |jerk| in the jerk phases [unit/s^3] (0 for distance 0).
  double jmax() const { return jerk_; }

  /// The state at time t [s]. t is clamped to [0, duration]: at t >= duration the state is
  /// exactly (distance, 0, 0, 0) and for t < 0 exactly (0, 0, 0, 0); at t = 0 the jerk is that
  /// of phase 1 (right-continuous). The second half is evaluated from the end (by the point
  /// symmetry), so the end state is exact.
  /// Throws std::invalid_argument for NaN. Does not allocate (except to throw).
  State evaluate(double t) const;

 private:
  SCurve(double distance, double duration, double jerk_time, double const_accel_time,
         double cruise_time);
  // The first half of the unsigned profile at tau in [0, duration / 2]: (position, velocity,
  // acceleration).
  std::array<double, 3> first_half(double tau) const;

  double sign_ = 1.0;       // +1 or -1: mirror for a negative distance
  double magnitude_ = 0.0;  // |distance| [unit]
  double duration_ = 0.0;   // T [s]
  double tj_ = 0.0;         // jerk phase [s]
  double tc_ = 0.0;         // constant-acceleration phase [s]
  double tv_ = 0.0;         // cruise [s]
  double velocity_ = 0.0;   // V [unit/s]
  double acceleration_ = 0.0;  // A [unit/s^2]
  double jerk_ = 0.0;          // J [unit/s^3]
};

}  // namespace timejerk
