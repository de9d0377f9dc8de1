// JointSpline: for every joint, the interpolating spline of odd degree k in {3, 5, 7} through
// waypoints at the times t_i = sum(dt[:i]), with rest boundary conditions.
//
// Degree k = 2m+1 gives a C^(k-1) spline (knots at the waypoint times) whose derivatives 1..m
// vanish at both ends: k = 7 (default, the paper's "seven times spline"): velocity, acceleration
// and jerk start and end at zero; k = 5: velocity and acceleration; k = 3: only the velocity — a
// cubic spline cannot also make the end accelerations zero, and it is only C^2 (its jerk jumps
// at every knot). See spline_system.hpp for the formulation.
#pragma once

#include "timejerk/spline/bernstein.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

class JointSpline {
 public:
  /// `waypoints` (N+1, n) [rad], N >= 1, n >= 1, finite; `dt` (N,) [s], finite and > 0;
  /// `degree` in {3, 5, 7}. Throws std::invalid_argument naming the offending argument, and
  /// timejerk::Error when the spline cannot be computed in double precision (see
  /// TimeJerkObjective::evaluate).
  /// `rest` (N+1,) rest-knot flags (nonzero: derivatives 1..m are zero there, the spline stops
  /// at that knot), or empty for none. `boundary`: the end states (SplineBoundary; empty: rest).
  JointSpline(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
              const Eigen::Ref<const Eigen::VectorXd>& dt, int degree = 7,
              std::vector<unsigned char> rest = {}, SplineBoundary boundary = {});

  int degree() const { return degree_; }
  int dof() const { return static_cast<int>(waypoints_.cols()); }
  int intervals() const { return static_cast<int>(dt_.size()); }
  /// T = t_N [s].
  double duration() const { return times_[intervals()]; }
  /// Knot times t_0 = 0, ..., t_N (N+1,) [s].
  Eigen::VectorXd times() const { return times_; }
  const Eigen::VectorXd& dt() const { return dt_; }
  const Eigen::MatrixXd& waypoints() const { return waypoints_; }
  /// The rest-knot flags ((N+1,) or empty).
  const std::vector<unsigned char>& rest() const { return rest_; }
  /// The end states (empty matrices: rest).
  const SplineBoundary& boundary() const { return boundary_; }

  /// d^derivative q / dt^derivative at the times `t` (m,) [s] within [0, T]: (m, n) in rad/s^d.
  /// `derivative` in 0..k. At a knot the right-hand segment is used (the last segment at T).
  Eigen::MatrixXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& t, int derivative = 0) const;

  /// Exact int_0^T (q'''(t))^2 dt per joint (n,) [rad^2/s^5] (closed form per segment).
  Eigen::VectorXd jerk_integral() const { return jerk_integral_; }

  /// Certified max over [0, T] of |q^(d)| per joint (n,) [rad/s^d], d in 0..3: never below the
  /// true maximum and at most MaxAbsOptions{}.relative_tolerance (1e-6) relative above it.
  Eigen::VectorXd max_abs(int derivative) const;

  /// (n, 2) certified lowest and highest position per joint over [0, T] [rad] (the range
  /// kernel of pieces.hpp over the spline's own pieces): never inside the true range, at most
  /// kCertifiedRelativeTolerance of the joint's coefficient span outside it.
  Eigen::MatrixX2d position_range() const;

  /// Bernstein coefficients of joint `joint`'s d-th derivative on segment j (k+1-d entries,
  /// d in 0..3; d = 0 relative to waypoints(j, joint)), in rad/s^d.
  Eigen::VectorXd bernstein(int joint, int segment, int derivative) const;

 private:
  const double* piece(int joint, int derivative, int segment) const;
  int locate(double t) const;

  int degree_;
  std::vector<unsigned char> rest_;
  SplineBoundary boundary_;
  Eigen::MatrixXd waypoints_;
  Eigen::VectorXd dt_, times_, jerk_integral_;
  SplineSystem system_;                // the factored system (kept for the maxima)
  RowMatrixXd increments_, derivatives_;
  std::vector<double> coefficients_;  // pieces_size(N, n), layout in spline_system.hpp
  std::vector<double> hulls_, lowers_;  // the scan of the maxima
};

}  // namespace timejerk
