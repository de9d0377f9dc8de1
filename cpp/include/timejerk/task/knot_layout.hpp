// The knot layout of a joint path (beyond the paper: knots apart from the user's waypoints).
//
// A joint path's geometry is the user's polyline through the waypoints W (M, n) [rad]. On a
// straight stretch between two rest knots, with every knot on the line and zero end
// derivatives, the interpolating spline is exactly q(t) = w + d s(t), s the scalar spline
// through the knots' line parameters (interpolation is linear in the data): it stays on the
// line. So each stretch is a rest-to-rest 1-DoF move along the line, with each joint's limits
// scaled onto it (line_limits), and a rest knot at every corner keeps the whole trajectory on
// the polyline (a C^1 curve through a corner stays on it only if it stops there).
//
// rest_layout times each stretch alone: its knots follow the stretch's S-curve smoothed by a
// triangle kernel (two boxes) of support 2 x kLineSmoothing of its duration, which keeps every
// limit, makes the jerk continuous and lengthens the move by that support; kLineCoarse
// intervals evenly in time, and kLineRamp knots across each smoothed switch of the jerk (~200
// intervals per stretch). The times are then scaled onto the 1-DoF spline's certified limits.
// Measured on 1000 random moves (degree 7, no optimiser): 1.0028x the S-curve in median, at
// most 1.0057x; without jmax 1.0062x, at most 1.0076x (benchmarks/bench_knots.py).
//
// Corner rounding (passing a corner without stopping, within a path tolerance) needs planning
// rounds and the certified deviation: it is the planner's (plan/corner_rounding.hpp), which
// lays the flowing corners out by stretch_layout.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <utility>
#include <vector>

namespace timejerk {

/// The default path tolerance of a joint path [rad] (10 mrad: about 1 cm at 1 m from the
/// axis): the bound on the certified distance of the trajectory from the polyline between the
/// user's waypoints. 0 stops at every corner.
inline constexpr double kDefaultPathTolerance = 0.01;
/// Below this turning angle [rad] consecutive segments are one straight stretch.
inline constexpr double kCollinearAngle = 1e-9;
/// Half the support of the smoothing kernel, as a fraction of the stretch's S-curve duration.
inline constexpr double kLineSmoothing = 0.001;
/// Intervals evenly in time over a stretch.
inline constexpr int kLineCoarse = 45;
/// Knots across each smoothed switch of the jerk.
inline constexpr int kLineRamp = 20;
/// The knots follow an S-curve whose jerk phases are at least this fraction of the bang-bang
/// duration (without jmax, or with one so large that its acceleration nearly jumps: the spline
/// cannot follow a jump as closely); it costs at most that fraction of the duration.
inline constexpr double kLineJerkPhase = 0.003;
/// Knots closer than this [rad] in every joint are dropped (about 10 ulp of a joint angle of a
/// few rad: a knot layout's rows need only be distinct, and the end ramps of a short move are
/// 1e-13 rad apart).
inline constexpr double kLineKnotGap = 1e-14;

/// How a joint-space task places its spline knots.
enum class KnotPlacement {
  waypoints,  ///< one spline interval per waypoint pair (Python "waypoints")
  automatic,  ///< rest_layout (Python "auto")
};

/// A joint path's knots, plain data.
struct KnotLayout {
  Eigen::MatrixXd knots;             ///< (K+1, n) [rad]
  Eigen::VectorXd times;             ///< (K+1,) [s], strictly increasing from 0
  std::vector<unsigned char> rest;   ///< (K+1,) nonzero where the trajectory stops (the ends)
  std::vector<int> waypoint_indices; ///< (M,) the knot index of every input waypoint
};

/// Limits of the line parameter s of q = w + d s, s in [0, 1] [1/s, 1/s^2, 1/s^3]: the largest
/// with |d_j| s^(r) within every joint's limit (min over the moving joints of limit_j / |d_j|).
struct LineLimits {
  double v = 0.0;
  double a = 0.0;
  std::optional<double> j;
};

/// (first, last) waypoint indices of the maximal straight runs of segments of W (M, n) [rad]
/// that keep their direction (a corner or a reversal ends a run).
std::vector<std::pair<int, int>> straight_stretches(const Eigen::Ref<const Eigen::MatrixXd>& W);

/// The line limits of direction d (n,) [rad] (nonzero) under the joint limits (n,).
LineLimits line_limits(const Eigen::Ref<const Eigen::VectorXd>& direction,
                       const Eigen::Ref<const Eigen::VectorXd>& vmax,
                       const Eigen::Ref<const Eigen::VectorXd>& amax,
                       const std::optional<Eigen::VectorXd>& jmax);

/// The minimum rest-to-rest duration [s] of a 1-DoF move over `distance` under the limits
/// (no j: bang-bang in the acceleration, the limit of the S-curve as j grows).
double optimal_duration(double distance, const LineLimits& limits);

/// Knots of a unit rest-to-rest stretch s: 0 -> 1 under `limits`: the times t [s] and values s
/// of the smoothed S-curve, and `fixed` flags (nonzero for the entries of s_fixed, line
/// parameters in (0, 1) that must be knots, placed at the times the smoothed profile reaches
/// them). rest_layout scales the times onto the spline's certified limits.
struct LineKnots {
  Eigen::VectorXd t, s;
  std::vector<unsigned char> fixed;
  double v = 0.0, a = 0.0, jerk = 0.0;  ///< the profile's limits [1/s, 1/s^2, 1/s^3]
  double width = 0.0;                   ///< half the smoothing kernel's support [s]
};
LineKnots line_knots(const LineLimits& limits, const Eigen::Ref<const Eigen::VectorXd>& s_fixed);

/// The knot layout of the polyline W (M, n) [rad] (M >= 2, no consecutive duplicates) with a
/// rest knot at every corner, each straight stretch timed alone (see the header comment): the
/// times are within the joint limits (vmax, amax, jmax (n,)) of the degree-`degree` spline and
/// near each stretch's time optimum. The waypoints are knots exactly.
KnotLayout rest_layout(const Eigen::Ref<const Eigen::MatrixXd>& W,
                       const Eigen::Ref<const Eigen::VectorXd>& vmax,
                       const Eigen::Ref<const Eigen::VectorXd>& amax,
                       const std::optional<Eigen::VectorXd>& jmax, int degree = 7);

/// Intervals per group of straight stretches between two rest knots in stretch_layout (the
/// layout the optimiser times): with them the SQP came within 2-5 % of a stretch's time
/// optimum (benchmarks/bench_knots.py).
inline constexpr int kKnotsPerStretch = 24;

/// The knot layout of the polyline W (M, n) [rad] (M >= 2, no consecutive duplicates) that the
/// optimiser times. Every group of straight stretches between two rest knots shares
/// `knots_per_stretch` intervals in proportion to each stretch's time optimum (at least 1),
/// placed evenly in time along the stretch's time-optimal rest-to-rest profile (the S-curve, or
/// bang-bang without jmax); the waypoints on it are knots as well (a stretch of more waypoints
/// keeps them as its knots). The times are that baseline. Corners rest, except the waypoint
/// indices in `flowing`: there the trajectory may pass without stopping, and knots at
/// corner_offset[i] [rad] (M entries, 0: none; or empty) from corner i on both neighbouring
/// segments (where that is less than a third of the gap to the next knot) confine it.
KnotLayout stretch_layout(const Eigen::Ref<const Eigen::MatrixXd>& W,
                          const Eigen::Ref<const Eigen::VectorXd>& vmax,
                          const Eigen::Ref<const Eigen::VectorXd>& amax,
                          const std::optional<Eigen::VectorXd>& jmax,
                          int knots_per_stretch = kKnotsPerStretch,
                          const std::vector<int>& flowing = {},
                          const std::vector<double>& corner_offset = {});

}  // namespace timejerk
