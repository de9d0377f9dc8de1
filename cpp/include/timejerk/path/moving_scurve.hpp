// The time scale of a path that starts or ends in motion (beyond the paper, whose S-curve
// starts and ends at rest: scurve.hpp, which stays as it is for a task at rest).
//
// A scalar motion s(t) over exactly `duration` T from s = 0 at (v0, a0) to s = distance at
// (v1, a1), with the seven phases of SCurve::with_duration (Tj, Tc, Tj, Tv, Tj, Tc, Tj;
// Ta = accel_fraction T, Tj = jerk_fraction Ta) and piecewise-constant jerk:
//
//   phase 1: acceleration a0 -> A    phase 2: A    phase 3: A -> 0      (velocity v0 -> V)
//   phase 4: cruise at V
//   phase 5: acceleration 0 -> B     phase 6: B    phase 7: B -> a1     (velocity V -> v1)
//
// The velocity changes give A = (V - v0 - a0 Tj / 2) / (Tj + Tc) and
// B = (v1 - V - a1 Tj / 2) / (Tj + Tc); the distance is then linear in the cruise speed V,
// which is solved for. At v0 = a0 = v1 = a1 = 0 this is the with_duration profile (A = V /
// (Ta - Tj)), but a task at rest keeps SCurve itself.
//
// A duration too long for the end speeds needs a cruise below zero, or a velocity that dips
// below zero: the path would be travelled backwards. That throws ArgumentError naming
// `duration` and the longest duration whose cruise is not below zero.
//
// Units: distance [m] (or any unit), time [s], velocity [unit/s], acceleration [unit/s^2],
// jerk [unit/s^3].
#pragma once

#include "timejerk/path/scurve.hpp"

#include <array>

namespace timejerk {

class MovingSCurve {
 public:
  /// The state s', s'' at one end of the motion [unit/s], [unit/s^2].
  struct Ends {
    double velocity = 0.0;
    double acceleration = 0.0;
  };

  /// The profile over `distance` [unit] (finite, > 0) of exactly `duration` [s] (finite, > 0)
  /// from `start` to `end` (finite; velocities >= 0), with the fractions of
  /// SCurve::with_duration. Throws ArgumentError as above.
  MovingSCurve(double distance, double duration, Ends start, Ends end,
               double accel_fraction = 0.25, double jerk_fraction = 1.0 / 3.0);

  double duration() const { return duration_; }    ///< T [s]
  double distance() const { return distance_; }    ///< [unit]
  double cruise_velocity() const { return cruise_; }  ///< V [unit/s]
  /// T1..T7 [s].
  const std::array<double, 7>& phase_durations() const { return durations_; }
  /// The jerk of each phase [unit/s^3].
  const std::array<double, 7>& phase_jerks() const { return jerks_; }

  /// The state at t [s], clamped to [0, duration] (the start state before, the end state at
  /// and after T, with the jerk of phase 1 / 7 there). Throws ArgumentError for NaN.
  SCurve::State evaluate(double t) const;

 private:
  double setup(double duration);  // the profile of this duration; its lowest velocity
  void build(double cruise);  // durations_ fixed: jerks_ and starts_ for cruise speed V

  double distance_ = 0.0, duration_ = 0.0, cruise_ = 0.0;
  double accel_fraction_ = 0.25, jerk_fraction_ = 1.0 / 3.0;
  Ends start_, end_;
  std::array<double, 7> durations_{}, jerks_{};
  std::array<SCurve::State, 8> starts_{};  // the state at the start of each phase, and at T
};

}  // namespace timejerk
