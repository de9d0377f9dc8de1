// Bernstein-basis tools on the unit interval: evaluation, subdivision, Gram matrices and the
// certified maximum of |p| over a piecewise polynomial (branch and bound on convex hulls).
//
// A polynomial of degree n on s in [0, 1] is p(s) = sum_i c_i B_i^n(s) with the Bernstein
// polynomials B_i^n = C(n,i) s^i (1-s)^(n-i).
// The graph lies in the convex hull of the control points, so min c <= p <= max c; c_0 = p(0) and
// c_n = p(1) are exact values. Subdividing (de Casteljau) shrinks the hull quadratically towards
// the curve; subdividing at the maximiser (a few Newton steps) and resolving boxes on which p is
// monotone (the differences of c keep their sign: max |p| is an end value) make the certified
// bound below converge in about one split per competing segment.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <limits>

namespace timejerk {

/// Highest polynomial degree handled by the fixed-size Bernstein buffers.
inline constexpr int kMaxBernsteinDegree = 7;
/// Distance between consecutive segments' coefficient arrays in packed buffers.
inline constexpr int kBernsteinStride = kMaxBernsteinDegree + 1;

/// C(n, k) as a double (exact for the small n used here).
double binomial(int n, int k);

/// (n+1, n+1) Gram matrix of the degree-n Bernstein polynomials on [0, 1]:
/// int_0^1 B_i^n B_j^n ds = C(n,i) C(n,j) / ((2n+1) C(2n, i+j)).
Eigen::MatrixXd bernstein_gram(int degree);

/// p(s) from `n_coef` = degree + 1 coefficients, by de Casteljau (stable for s in [0, 1]).
double bernstein_value(const double* coefficients, int n_coef, double s);

/// Coefficients of p on [0, 1/2] and [1/2, 1], each re-parametrised to [0, 1].
/// `left` and `right` may not alias `coefficients`.
void bernstein_split(const double* coefficients, int n_coef, double* left, double* right);

/// Tuning of certified_max_abs. The defaults are what JointSpline and TimeJerkObjective use.
struct MaxAbsOptions {
  /// Stop once the certified bound is within this relative distance of a value attained by |p|.
  double relative_tolerance = 1e-6;
  /// ... or within this absolute distance (unit of p): a floor for maxima that are rounding
  /// noise (a deviation that is 0 up to rounding), which no relative tolerance reaches.
  double absolute_tolerance = 0.0;
  /// Work cap: at most this many subdivisions per call. At the cap the (still certified, but
  /// looser) bound is returned; compared with a limit it can only err towards "infeasible".
  int max_splits = 2000;
  /// Boxes narrower than 2^-max_depth of a segment are not split further (their bound is kept).
  int max_depth = 40;
};

/// Relative allowance added to every convex-hull bound for the rounding of the subdivisions, so
/// that the bound also covers the computed polynomial values (de Casteljau) it is compared with.
inline constexpr double kBernsteinRoundingMargin = 1e-12;

/// Result of certified_max_abs.
struct MaxAbsResult {
  double bound = 0.0;  ///< certified: |p(s)| <= bound on every segment and every s in [0, 1]
  double lower = 0.0;  ///< attained: |p(s*)| = lower for some segment and s* (a lower bound)
  bool converged = false;  ///< bound <= lower * (1 + relative_tolerance)
  bool decided = true;     ///< with a finite limit: bound <= limit or lower > limit
  int splits = 0;          ///< subdivisions spent
};

/// Certified maximum of |p| over `segments` polynomials of `n_coef` (1..8) Bernstein
/// coefficients each, segment j at `coefficients + j * stride`.
///
/// Best-first branch and bound: every segment's hull gives an upper bound and its end
/// coefficients exact values; the box with the highest bound is split until that bound is within
/// the tolerance of the best value seen. With a finite `limit` (same unit as p) it refines
/// further until the bound is <= limit (feasible) or a value > limit is found (infeasible), or the
/// work cap is hit. The returned bound is never below the true maximum of the polynomials (up to
/// kBernsteinRoundingMargin, which it includes). Thread-safe (per-thread scratch space).
MaxAbsResult certified_max_abs(const double* coefficients, std::ptrdiff_t stride, int segments,
                               int n_coef,
                               double limit = std::numeric_limits<double>::infinity(),
                               const MaxAbsOptions& options = {});

/// The same for `columns` piecewise polynomials stored interleaved (the layout of the spline
/// pieces, one column per joint): coefficient i of segment j of column p at
/// `coefficients[(j * kBernsteinStride + i) * columns + p]`. `limits` (columns,) or nullptr for
/// none (+inf entries: no limit); writes `results` (columns,). The scan over all segments runs
/// across the columns at once; only the segments whose hull exceeds a value already attained are
/// refined, per column.
void certified_max_abs(const double* coefficients, int segments, int n_coef, int columns,
                       const double* limits, MaxAbsResult* results,
                       const MaxAbsOptions& options = {});

/// The branch and bound alone, over explicitly given candidate polynomials: `count` of them,
/// `n_coef` coefficients each at `coefficients + c * kBernsteinStride`, hulls[c] an upper bound
/// of |p| on candidate c (e.g. max_i |c_i|), and `lower` a value attained by |p| that also bounds
/// everything not among the candidates (e.g. the largest end value over all segments).
/// SplineSystem::maxima runs the same algorithm on segments it recomputes on demand.
MaxAbsResult refine_max_abs(const double* coefficients, const double* hulls, int count,
                            int n_coef, double lower,
                            double limit = std::numeric_limits<double>::infinity(),
                            const MaxAbsOptions& options = {});

}  // namespace timejerk
