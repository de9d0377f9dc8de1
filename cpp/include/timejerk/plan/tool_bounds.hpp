// Certified bounds on the flange's motion over continuous time (beyond the paper): the peak
// tool speed, the lowest and highest tool speed over a window (the process-speed ripple) and
// the peak tool acceleration, by branch and bound over the spline's intervals.
//
// Method: on one interval the Bernstein hulls of q', q'', q''' bound |q_j'| <= V_j,
// |q_j''| <= A_j, |q_j'''| <= K_j, and the reach bounds C_j (reach_bounds,
// cartesian_deviation.hpp) bound every mixed partial derivative of the flange position:
// |d^m p / dq_j1 .. dq_jm| <= C_max(j1..jm) (nested cross products of unit axes applied to
// p - o_max). So over the interval
//   |p''|  <= sum_j C_j A_j + sum_jk C_max(j,k) V_j V_k                             (= P2),
//   |p'''| <= sum_j C_j K_j + 3 sum_jk C_max(j,k) A_j V_k + sum_jkl C_max(j,k,l) V_j V_k V_l (= P3).
// At the centre c of a sub-interval of radius r the tool velocity a = J_v q' and acceleration
// b = p'' (tool_acceleration.hpp, exact from the Jacobian) are evaluated; for |tau| <= r
//   p'(c + tau) = a + tau b + E,  |E| <= tau^2 P3 / 2,
// so |p'| <= max(|a - r b|, |a + r b|) + r^2 P3 / 2 (also <= |a| + r P2) and
// |p'| >= min_|tau|<=r |a + tau b| - r^2 P3 / 2 (also >= |a| - r P2): a second-order enclosure
// of the speed from both sides. The peak acceleration: |p''| <= |b| + r P3. Sub-intervals whose
// bound is not within the tolerance of the extreme attained at an evaluated centre are halved
// until it is (or a depth / evaluation cap keeps their looser, still certified, bound).
#pragma once

#include "timejerk/kinematics/robot.hpp"
#include "timejerk/spline/spline.hpp"

namespace timejerk {

/// What tool_speed_bound() found.
struct ToolSpeedBound {
  double certified = 0.0;  ///< certified max of |J_v(q(t)) q'(t)| over [0, T] [m/s]
  double attained = 0.0;   ///< the largest speed at an evaluated point [m/s]
  double time = 0.0;       ///< t of `attained` [s]
  int evaluations = 0;     ///< Jacobian evaluations
};

/// The certified peak tool (flange) speed of `spline` on `robot`: on a sub-interval of radius
/// r about c, |v(t)| <= |v(c)| + r |p''|max (|p''|max as in the file comment, from the
/// interval's Bernstein hulls), halved until every bound is within `relative_tolerance` of the
/// largest speed found (then never below the true peak, at most that fraction above it).
/// At most `max_evaluations` Jacobians: beyond them the open sub-intervals keep their (still
/// certified, looser) bounds.
ToolSpeedBound tool_speed_bound(const Robot& robot, const JointSpline& spline,
                                double relative_tolerance = 1e-3, int max_depth = 40,
                                int max_evaluations = 400000);

/// What tool_speed_range() found.
struct ToolSpeedRange {
  double minimum = 0.0;           ///< certified lowest tool speed over the window [m/s]
  double maximum = 0.0;           ///< certified highest tool speed over the window [m/s]
  double attained_minimum = 0.0;  ///< the lowest speed at an evaluated point [m/s]
  double attained_maximum = 0.0;  ///< the highest speed at an evaluated point [m/s]
  double minimum_time = 0.0;      ///< t of attained_minimum [s]
  double maximum_time = 0.0;      ///< t of attained_maximum [s]
  int evaluations = 0;            ///< Jacobian evaluations
};

/// The certified lowest and highest tool speed of `spline` on `robot` over the window
/// [t0, t1] (within [0, T], t0 <= t1) [s], by the second-order enclosure of the file comment,
/// refined until `minimum` is within `tolerance` [m/s] (> 0) below attained_minimum and
/// `maximum` within it above attained_maximum (or the caps are reached: then looser, still
/// certified). ArgumentError for a bad window or tolerance.
ToolSpeedRange tool_speed_range(const Robot& robot, const JointSpline& spline, double t0,
                                double t1, double tolerance, int max_depth = 40,
                                int max_evaluations = 400000);

/// What tool_acceleration_bound() found.
struct ToolAccelerationBound {
  double certified = 0.0;  ///< certified max of |p''(t)| over [0, T] [m/s^2]
  double attained = 0.0;   ///< the largest acceleration at an evaluated point [m/s^2]
  double time = 0.0;       ///< t of `attained` [s]
  int evaluations = 0;     ///< Jacobian evaluations
};

/// The certified peak tool (flange) acceleration |p''(t)| of `spline` on `robot`: on a
/// sub-interval of radius r about c, |p''(t)| <= |p''(c)| + r |p'''|max (file comment), halved
/// until every bound is within `relative_tolerance` of the largest value found (or the caps).
ToolAccelerationBound tool_acceleration_bound(const Robot& robot, const JointSpline& spline,
                                              double relative_tolerance = 1e-3,
                                              int max_depth = 40, int max_evaluations = 400000);

}  // namespace timejerk
