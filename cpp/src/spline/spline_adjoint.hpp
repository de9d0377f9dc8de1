// Internal: exact derivatives with respect to dt of functions of the spline (the jerk integrals,
// the value of |q^(d)| at a local peak), by the adjoint of the factored Hermite system.
//
// The knot derivatives x solve g(x, h) = A(h) x - r(h) = (1/2) grad_x E(x, h) = 0, E the
// minimised energy (spline_system.hpp). For F(h, x(h)):
//   dF/dh_i = dF/dh_i|_x - lambda^T dg/dh_i,   A lambda = grad_x F,
// one solve of the already factored A for all functions at once (multiple right-hand sides),
// and dg/dh_i involves segment i only (the only energy term with h_i). A peak of |q^(d)| at the
// segment coordinate s* = (t* - t_j) / h_j is differentiated at fixed s* (envelope theorem: the
// segment's domain [0, 1] in s does not move with h).
#pragma once

#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// A local maximum of |q^(d)| of one joint on one segment.
struct SegmentPeak {
  int derivative = 1;  ///< d in 1..3
  int joint = 0;
  int segment = 0;
  double s = 0.0;      ///< argmax in segment coordinates [0, 1]
  double value = 0.0;  ///< q^(d) at s (signed) [rad/s^d]; the peak is |value|
};

class SplineAdjoint {
 public:
  /// Precomputes the per-segment data for `system` (assembled, factored) and its solution.
  /// The references must stay valid until the last call. `jerk` false skips the jerk
  /// integrals' tables (about half the work; time alone never seeds them):
  /// seed_jerk_integrals() then builds them itself, with the same values.
  void prepare(const SplineSystem& system, const RowMatrixXd& increments,
               const RowMatrixXd& derivatives, bool jerk = true);

  /// The maximum of |q^(d)| of `joint` on `segment` (closed interval), located to ~1e-15 in s
  /// by bracketing the roots of the derivative and polishing them (Newton with bisection
  /// fallback). The first of equal candidates wins.
  SegmentPeak segment_peak(int derivative, int joint, int segment) const;

  /// q^(d) of `joint` at segment coordinate `s` in [0, 1] of `segment`, d in 0..3 [rad/s^d];
  /// for d = 0 relative to the segment's first waypoint.
  double segment_value(int derivative, int joint, int segment, double s) const;
  /// The coefficients in s of that polynomial (k + 1 - d of them, the constant first; d = 0
  /// relative to the segment's first waypoint) into `out`; returns their count. Many values
  /// of one segment cost a Horner pass each instead of one segment_value per basis function.
  int segment_polynomial(int derivative, int joint, int segment, double* out) const;
  /// q^(d) of `joint` at both ends s = 0 and s = 1 of `segment` (as segment_value, d in 0..3,
  /// d = 0 relative to the segment's first waypoint), from tables of the basis' end values:
  /// one pass over the end data, where segment_polynomial costs one per coefficient.
  void segment_ends(int derivative, int joint, int segment, double& at0, double& at1) const;
  /// Adds `weight` times q_joint^(d)(s) on `segment` (d in 0..3, s fixed as dt changes) to
  /// column `column`, which must belong to `joint` (seed_peak is the case weight = sign).
  /// With a full start state (free knots 1..m) a d = 0 value is the absolute position: the
  /// segment's first waypoint, free on segments 1..m, is differentiated too.
  void seed_value(int column, int derivative, int joint, int segment, double s, double weight);

  /// Starts `columns` functions; column c belongs to joint joints[c].
  void begin(const std::vector<int>& joints);
  /// Column c gains weight x |value| at the peak (columns are sums of weighted functions of
  /// their joint: one solve serves a whole weighted sum).
  void seed_peak(int column, const SegmentPeak& peak, double weight = 1.0);
  /// Columns 0..n-1 (which must belong to joints 0..n-1) gain the jerk integrals
  /// int_0^T (q_p''')^2 dt of their joints [rad^2/s^5], times weights[p] (nullptr: 1).
  void seed_jerk_integrals(const double* weights = nullptr);
  /// Solves the adjoint systems and writes d column / d dt_i to out[c * N + i] ((C, N)
  /// row-major).
  void finish(double* out);

 private:
  // The unscaled end data of a segment, (2m+2, n): u[e * n + p].
  const double* u(int segment) const { return u_.data() + static_cast<std::size_t>(segment) * P_ * n_; }
  int row(int segment, int e) const;              // derivatives row of end datum e, -1 if none
  void prepare_tables(bool jerk);  // the per-segment tables of prepare()
  template <int M, int NJ, bool Jerk>
  void prepare_fixed(const RowMatrixXd& increments, const RowMatrixXd& derivatives);
  template <int M, int NJ, bool Jerk>
  void prepare_segments(const RowMatrixXd& increments, const RowMatrixXd& derivatives);
  void contract(int C);
  // finish() with a full start state (spline_adjoint_free.cpp): the bordered transpose.
  void finish_free(double* out);
  void contract_any(int C);  // contract_grouped or contract
  void seed_weighted_jerk(const double* weights);
  template <int M, int NJ>
  void contract_grouped(int C);
  double hp(int segment, int e) const { return hpow_[segment * kSpan + e + kOffset]; }

  static constexpr int kOffset = 10, kSpan = 21;  // h^e for e in -10..10

  const SplineSystem* system_ = nullptr;
  const RowMatrixXd* increments_ = nullptr;
  const RowMatrixXd* derivatives_ = nullptr;
  int N_ = 0, n_ = 0, m_ = 0, k_ = 0, P_ = 0;
  std::vector<double> u_;     // (N, 2m+2, n)
  std::vector<double> hpow_;  // (N, kSpan)
  std::vector<double> dg_;    // (N, 2m, n): d/dh of (1/2) dE_j/du_e for the unknown end data
  std::vector<double> jerk_u_;  // (N, 2m+2, n): d I_j / d u_e (I_j: segment j's jerk integral)
  std::vector<double> jerk_h_;  // (N, n): d I_j / d h at fixed u
  std::vector<double> segment_;  // one segment's scaled end data and Tables::stacked times them
  bool jerk_ready_ = false;   // jerk_u_ and jerk_h_ hold the prepared spline's tables
  bool grouped_ = false;      // joints_[c] == c mod n
  std::vector<int> joints_;
  RowMatrixXd lambda_;        // ((N+1) m, C): seeds, then adjoint solutions
  RowMatrixXd direct_;        // (N, C): partial derivatives at fixed x, then the gradients
  // With a full start state (SplineBoundary::start_higher): m free knots, and the seeds of the
  // increments y_{j+1} - y_j of segments 0..m ((m+1, C)), which then depend on the free positions.
  int free_ = 0;
  RowMatrixXd free_seeds_;
};

}  // namespace timejerk
