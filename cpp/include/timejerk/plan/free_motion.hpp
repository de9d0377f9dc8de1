// free_motion(): the time-optimal motion from a moving state to one target at rest, with
// nothing but per-joint velocity, acceleration and jerk limits constraining it (beyond the
// paper; Ruckig's problem without a path).
//
// Per joint, the jerk-limited time-optimal profile (piecewise-constant jerk) is found among
// Ruckig's seven-phase templates, searched numerically: a ramp of the acceleration (and a hold
// at the limit), a second ramp, then the time-optimal velocity change to rest; or the velocity
// change to +-vmax, a cruise, and the velocity change to rest. A faster joint arrives early and
// rests (a target at rest needs no time synchronisation).
//
// timejerk's splines of degree k are C^(k-1), a jump of jerk is not. The profile is therefore
// smoothed by the convolution with m = k - 3 boxes of width w / m each (a B-spline kernel on
// [0, w], w = smoothing x the slowest joint's duration): the convolution of a motion with a
// non-negative kernel of unit mass keeps |q'|, |q''|, |q'''| within the profile's own bounds,
// and it is a piecewise polynomial of degree k, C^(k-1), with breakpoints at the profile's
// switch times plus multiples of w / m. Knots there make the spline of degree k through its
// values that very motion. Before t = 0 the profile continues as the polynomial P whose
// convolution is the running state's Taylor polynomial (degree 3 from q..q''', up to 6 when
// q^(4..6) are given too), so the smoothed motion, C^(k-1) at 0, starts with every derivative
// given exactly (all of q..q^(k-1) for a splice's C^(k-1) junction); each joint's profile
// starts from P's state at 0. (With P of degree > 3 the smoothed motion on [0, w] is of degree
// up to 10: there the spline of degree k follows it only to about the 4th-order term's share,
// ~q^(4) t^4 / 24, tests/python/test_free_splice.py; from the kernel's width on it is exact.) The smoothed motion is w longer; it rests at
// the target from its end on. Intervals more than twice a neighbour are halved (the spline
// system keeps its digits), and knots a task would merge (positions within its duplicate
// tolerance, intervals below its floor) are dropped.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// Options of free_motion().
struct FreeMotionOptions {
  double smoothing = 0.003;  ///< kernel width / the slowest profile's duration [1]
  double margin = 0.9999;    ///< fraction of each limit the profiles use [1], in (0, 1]
};

/// The free motion: knot times and positions of a spline from the start state to the target.
struct FreeMotion {
  Eigen::VectorXd times;            ///< (N + 1,) knot times from 0 [s], strictly increasing
  Eigen::MatrixXd knots;            ///< (N + 1, n) positions [rad]: the start, ..., the target
  Eigen::VectorXd joint_durations;  ///< (n,) each joint's time-optimal duration from the
                                    ///< unsmoothed start state, at margin x the limits [s]
  double kernel_width = 0.0;        ///< w [s]
  double duration = 0.0;            ///< times[N] [s]
};

/// The free motion (see above) from state (4..7, n): rows q [rad], q' [rad/s], q'' [rad/s^2],
/// q''' [rad/s^3], then optionally q^(4), q^(5), q^(6) [rad/s^r] (0 when not given), to target (n,) [rad] at rest, under vmax, amax (n,) and jmax (n,) (empty: no
/// jerk limit, a jerk of 1e4 amax / duration is used) for a spline of degree 3, 5 or 7.
/// ArgumentError for malformed input; Error when no profile exists (a state beyond a limit).
FreeMotion free_motion(const Eigen::MatrixXd& state, const Eigen::VectorXd& target,
                       const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                       const Eigen::VectorXd& jmax, int degree,
                       const FreeMotionOptions& options = {});

/// One joint's time-optimal duration [s] from (p0 [rad], v0 [rad/s], a0 [rad/s^2]) to p1 [rad]
/// at rest under vmax, amax, jmax (the profile free_motion() smooths).
double time_optimal_duration(double p0, double v0, double a0, double p1, double vmax,
                             double amax, double jmax);

}  // namespace timejerk
