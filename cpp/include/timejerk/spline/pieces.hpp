// The certified-range kernel over explicit polynomial pieces: every certified bound of a
// piecewise polynomial (the planner's splines, the curve a controller executes between exported
// knots, its deviation from ours) goes through these calls, with one tolerance.
//
// Pieces are rows of Bernstein coefficients on [0, 1] (count, n_coef), n_coef = degree + 1 in
// 1..kBernsteinStride, row-major; `groups` (count,) says which result each piece counts towards
// (nullptr: each piece its own). The bounds come from certified_max_abs (bernstein.hpp).
#pragma once

#include "timejerk/spline/bernstein.hpp"

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// The relative tolerance of every certified bound (MaxAbsOptions' default): a bound is never
/// below the true maximum and at most this far (relative) above a value attained.
inline constexpr double kCertifiedRelativeTolerance = 1e-6;
/// Its absolute floor (unit of p), for maxima that are rounding noise.
inline constexpr double kCertifiedAbsoluteTolerance = 1e-15;

/// The options of every call below: kCertifiedRelativeTolerance, kCertifiedAbsoluteTolerance.
MaxAbsOptions certified_options();

/// Certified max |p| per group: results (group_count,), a group without pieces gives
/// bound = lower = 0.
std::vector<MaxAbsResult> certified_max_abs(const double* pieces, int count, int n_coef,
                                            const int* groups, int group_count,
                                            const MaxAbsOptions& options = certified_options());

/// Certified range of p per group.
struct RangeResult {
  double lowest = 0.0;   ///< certified: p >= lowest on every piece of the group
  double highest = 0.0;  ///< certified: p <= highest on every piece of the group
  /// attained values (lowest <= lowest_attained, highest_attained <= highest), within the
  /// tolerance relative to the group's coefficient span
  double lowest_attained = 0.0, highest_attained = 0.0;
  bool converged = true;  ///< both ends within the tolerance
};

/// Certified range per group: results (group_count,); a group without pieces gives +inf, -inf.
/// p's range is bounded through max |p - c| with c the group's smallest (largest) coefficient,
/// so the tolerance is relative to the group's coefficient span; the sums are rounded outwards.
std::vector<RangeResult> certified_range(const double* pieces, int count, int n_coef,
                                         const int* groups, int group_count,
                                         const MaxAbsOptions& options = certified_options());

/// Bernstein coefficients (count, 2m+2) of the degree-(2m+1) polynomials on [0, 1] that match
/// the values and time derivatives 0..m at both ends of intervals of length h (count,) [s]:
/// start, end (count, m+1) [unit/s^r], m in 0..3 (d/ds = h d/dt). Throws ArgumentError for a
/// shape mismatch, m outside 0..3 or h not finite and > 0.
Eigen::MatrixXd hermite_bernstein(const Eigen::Ref<const Eigen::VectorXd>& h,
                                  const Eigen::Ref<const Eigen::MatrixXd>& start,
                                  const Eigen::Ref<const Eigen::MatrixXd>& end);

}  // namespace timejerk
