// The collocation system of the rest-to-rest interpolating spline of odd degree k = 2m+1, and
// the conversion of its solution into per-segment Bernstein coefficients.
//
// Hermite formulation. Segment j covers [t_j, t_j + h], h = dt[j], s = (t - t_j) / h, and is the
// degree-k polynomial fixed by q and its first m derivatives at both ends (so the spline is C^m
// by construction). The unknowns are the derivatives 1..m at the N-1 interior knots; the
// boundary conditions fix derivatives 1..m at t_0 and t_N, to zero (rest) or to a given
// SplineBoundary (a moving start or end):
//   k = 7: v, a, j given,  k = 5: v, a given,  k = 3: v given (the end accelerations of a cubic
//   are whatever the data give: k = 3 cannot fix them, and the cubic spline is only C^2).
// A given boundary enters only the right-hand side (its coupling to the first and last
// interior knot), so the matrix, its factoring and the adjoint's matrix are those of rest.
// The unknowns are fixed by minimising E = sum_j int (q^(m+1))^2 dt over them: its stationarity
// conditions are exactly the continuity of the derivatives m+1..2m at the interior knots (by
// integration by parts), so the minimiser is the C^(k-1) interpolating spline, and the Hessian
// of E is a symmetric positive definite block-tridiagonal matrix with m x m blocks — factored
// once per dt by block Cholesky and solved for all joints as multiple right-hand sides.
#pragma once

#include "timejerk/spline/bernstein.hpp"
#include "timejerk/spline/block_tridiagonal.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace timejerk {

/// Constant unit-interval matrices of the degree-k Hermite segment (k in {3, 5, 7}).
/// "End data" of a segment on s in [0, 1] is d = [p(0), p'(0), ..., p^(m)(0), p(1), ..., p^(m)(1)].
struct HermiteBasis {
  int degree = 0;  ///< k
  int order = 0;   ///< m = (k - 1) / 2
  /// (k+1, 2m+2): Bernstein coefficients of p from the end data. Rows 0..m use the left data
  /// only, rows m+1..k the right data only.
  Eigen::MatrixXd to_bernstein;
  /// (2m+2, 2m+2): int_0^1 (p^(m+1)(s))^2 ds = d^T energy d.
  Eigen::MatrixXd energy;
  /// (k-2, k-2): Gram matrix of the Bernstein polynomials of degree k-3 (the jerk's degree).
  Eigen::MatrixXd jerk_gram;

  /// The tables for `degree`, built once; invalid_argument unless degree is 3, 5 or 7.
  static const HermiteBasis& get(int degree);
};

/// Throws invalid_argument naming `degree` unless it is 3, 5 or 7.
void require_spline_degree(int degree);

/// Waypoints (N+1, n) with N >= 1, n >= 1, all finite, and so are the increments between
/// neighbouring rows (no overflow); else invalid_argument naming `waypoints`.
void require_waypoints(const Eigen::Ref<const Eigen::MatrixXd>& waypoints);

/// The interval lengths a spline system accepts [s]: beyond them its entries (~dt^-k) overflow.
inline constexpr double kMinIntervalLength = 1e-30, kMaxIntervalLength = 1e30;

/// dt has `intervals` entries, all finite and in [kMinIntervalLength, kMaxIntervalLength];
/// else invalid_argument naming `dt`.
void require_intervals(const Eigen::Ref<const Eigen::VectorXd>& dt, Eigen::Index intervals);

/// The derivatives 1..3 of every joint at the spline's two ends: `start` and `end` (3, n)
/// row-major, rows velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3]; an empty matrix is
/// rest (all zero). A spline of degree k = 2m+1 fixes rows 0..m-1; the rows beyond must be zero
/// (require_boundary).
///
/// Full start state (beyond the end rows; the junction of a splice): `start_higher` (m, n)
/// row-major, rows d^(m+1) q / dt^(m+1) .. d^(2m) q / dt^(2m) at t_0 [rad/s^r] (k = 7: the 4th,
/// 5th and 6th derivatives; k = 5: the 3rd and 4th; k = 3: the 2nd), or empty. With it the
/// spline starts with all of q, q', ..., q^(k-1) given, so that it continues a C^(k-1) motion,
/// and stays a C^(k-1) spline of degree k: the m knots 1..m are then free knots, their positions
/// solved (the waypoint rows given for them are ignored), and the m rows "q^(m+1..2m)(t_0) =
/// start_higher" close the system (spline_free_start.cpp). Needs N >= m + 1 and no rest flag on
/// knots 1..m.
struct SplineBoundary {
  RowMatrixXd start, end;
  RowMatrixXd start_higher;
  /// True when both ends rest (empty or all zero) and no start_higher is given.
  bool rest() const;
  /// m when start_higher is given (knots 1..m are free), else 0.
  int free_knots() const { return static_cast<int>(start_higher.rows()); }
};

/// Throws ArgumentError unless each of `boundary`'s matrices is empty or (3, dof), finite, with
/// zero rows from m = (degree - 1) / 2 on (a cubic cannot fix an end acceleration, a quintic an
/// end jerk), and start_higher is empty or (m, dof) and finite; the message names start_/end_
/// and the quantity.
void require_boundary(const SplineBoundary& boundary, int degree, int dof);

/// Number of derivative orders (0..3) kept per segment by SplineSystem::pieces.
inline constexpr int kPieceDerivatives = 4;

/// Doubles needed for the pieces of N intervals and n joints: 4 * N * kBernsteinStride * n.
/// Layout (joints innermost, so that loops over joints vectorise and certified_max_abs can scan
/// all joints at once): `coefficients[((d * N + j) * kBernsteinStride + i) * n + p]` for
/// derivative d in 0..3, segment j, Bernstein coefficient i < k + 1 - d and joint p, in rad,
/// rad/s, rad/s^2, rad/s^3 (the time scaling h^-d is applied). The d = 0 coefficients are
/// relative to the segment's first waypoint: q = waypoints(j, p) + p(s), which keeps the small
/// in-segment motion accurate.
inline std::size_t pieces_size(int intervals, int dof) {
  return static_cast<std::size_t>(kPieceDerivatives) * intervals * kBernsteinStride * dof;
}

/// The spline's linear system for one vector of interval lengths, shared by all joints.
class SplineSystem {
 public:
  explicit SplineSystem(int degree = 7);

  /// Switches to another degree (keeps the storage); drops the assembled system.
  void set_degree(int degree);

  /// Assembles and factors the system for `dt` (N,) [s]. The caller validates dt (finite, > 0).
  /// Throws timejerk::Error if the system is numerically singular (extreme dt ratios).
  void assemble(const Eigen::Ref<const Eigen::VectorXd>& dt);

  /// The same with rest knots: `rest` (N+1,) flags (nonzero: the knot's derivatives 1..m are
  /// fixed at zero, so the spline stops there), or empty for none; the end flags are ignored
  /// (the ends always rest). A rest knot's unknowns drop out: its block row becomes the
  /// identity with zero right-hand side and no coupling, so the system decouples into
  /// independent rest-to-rest splines. invalid_argument unless rest is empty or (N+1,).
  void assemble(const Eigen::Ref<const Eigen::VectorXd>& dt, const std::vector<unsigned char>& rest);

  /// The same with the end derivatives of `boundary` (require_boundary holds; the caller
  /// checks it once) instead of rest; solve() writes them to the end rows and moves their
  /// coupling to the right-hand side.
  void assemble(const Eigen::Ref<const Eigen::VectorXd>& dt, const std::vector<unsigned char>& rest,
                const SplineBoundary& boundary);

  /// The boundary of the last assemble() (empty matrices: rest).
  const SplineBoundary& boundary() const { return boundary_; }

  /// The rest flags of the last assemble() ((N+1,) or empty).
  const std::vector<unsigned char>& rest() const { return rest_; }

  /// Zeroes the rows of the interior rest knots in `x`, ((N+1) m, columns) row-major: the
  /// right-hand side of a solve with the factored matrix (the adjoint's seeds too).
  void zero_rest_rows(double* x, int columns) const;

  /// The waypoint increments y_{j+1} - y_j (N, n) [rad], the form in which the positions enter.
  static void increments(const Eigen::Ref<const Eigen::MatrixXd>& waypoints, RowMatrixXd& out);

  /// With boundary().start_higher (free knots 1..m): as solve(), and the free knots' positions
  /// too: rows 0..m of `increments` (N, n) are replaced by the solved y_{j+1} - y_j (the rows
  /// given are only a first guess). The m start rows hold to rounding: the correction is
  /// repeated once (iterative refinement). Without start_higher it is solve().
  void solve_free(RowMatrixXd& increments, RowMatrixXd& derivatives) const;

  /// (m, m) the free start's matrix G (start rows r = m+1..2m, scaled by h_0^r, against the
  /// free positions 1..m), empty without start_higher: the adjoint's bordered solve.
  const Eigen::MatrixXd& free_matrix() const { return free_matrix_; }

  /// The start rows of segment 0, scaled by h_0^r (r = m+1..2m): `out` (m, n) row-major gets
  /// h_0^r q^(r)(t_0) = sum_e start_table()(r-m-1, e) h_0^order(e) u_e per joint from the
  /// segment's end data u (`increments` row 0, the knot rows of `derivatives`).
  void start_rows(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                  RowMatrixXd& out) const;
  /// (m, 2m+2) H_e^(r)(0) of the unit Hermite segment for r = m+1..2m (rows) and its end data
  /// e = 0..2m+1 (columns; order(e) = e for e <= m, e - m - 1 beyond).
  const Eigen::MatrixXd& start_table() const { return start_table_; }
  /// The adjoint of the free positions' coupling: `out` (m, C) row-major gets R^T lambda, R the
  /// derivative of the right-hand side (the interior rows) with respect to the free positions
  /// 1..m, for `lambda` ((N+1) m, C) row-major in the layout of solve()'s derivatives.
  void free_coupling_transpose(const RowMatrixXd& lambda, RowMatrixXd& out) const;

  /// Knot derivatives of the spline with waypoint `increments` (N, n): `derivatives` becomes
  /// ((N+1) m, n) row-major, row i*m + r-1 holding d^r q / dt^r at t_i [rad/s^r] for every joint;
  /// the rows of t_0 and t_N are the boundary's (zero at rest). Requires assemble().
  void solve(const RowMatrixXd& increments, RowMatrixXd& derivatives) const;

  /// Bernstein coefficients of every joint's position and first three derivatives written to
  /// `coefficients` (pieces_size(N, n) doubles, layout there), and int_0^T (q''')^2 dt
  /// [rad^2/s^5] per joint to `jerk_integrals` (n,): h * c^T G c per segment (closed form), c the
  /// jerk's coefficients and G the Bernstein Gram matrix of degree k-3.
  /// With `hulls` (3 N n doubles) and `lowers` (3 n) it also writes, for d = 1..3, the hull
  /// bounds and end values that maxima() starts from: hulls[((d-1) N + j) n + p] and
  /// lowers[(d-1) n + p]. Throws timejerk::Error if a jerk integral is not finite: then some
  /// coefficient overflowed (every coefficient enters the jerk), and the hull bounds and maxima
  /// would silently drop the NaNs.
  void pieces(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
              double* coefficients, double* jerk_integrals, double* hulls = nullptr,
              double* lowers = nullptr) const;

  /// The hot path of the objective: the jerk integrals and the hull scan of pieces() without
  /// storing any coefficient; the few segments the maxima search refines are recomputed by
  /// segment_coefficients(). Throws timejerk::Error as pieces() does.
  void scan(const RowMatrixXd& increments, const RowMatrixXd& derivatives, double* jerk_integrals,
            double* hulls, double* lowers) const;

  /// Certified max of |q^(derivative)| (derivative in 1..3) per joint from a scan(): `hulls`
  /// and `lowers` as scan() wrote them, `limits` (n,) in the derivative's unit or nullptr;
  /// writes `results` (n,). The segments whose hull exceeds a value already attained (an end
  /// value) are the candidates of the branch and bound (certified_max_abs's algorithm); each is
  /// recomputed by segment_coefficients() only when reached. Thread-safe.
  void maxima(const RowMatrixXd& increments, const RowMatrixXd& derivatives, const double* hulls,
              const double* lowers, int derivative, const double* limits,
              MaxAbsResult* results) const;

  /// The k+1-d Bernstein coefficients of joint `joint`'s derivative d (0..3) on `segment`,
  /// bit-identical to those pieces() writes.
  void segment_coefficients(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                            int segment, int joint, int derivative, double* out) const;

  /// With a full start state (boundary().start_higher): the k+1-d Bernstein coefficients of
  /// joint `joint`'s derivative d (1..k) on segment 0 from its Taylor form at t_0 (the start
  /// state, and the remainder that ends the segment at knot 1): the first is the given start
  /// derivative exactly. For d <= 3 they are those pieces() writes.
  void start_coefficients(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                          int joint, int derivative, double* out) const;

  int degree() const { return basis_->degree; }
  int order() const { return basis_->order; }
  int intervals() const { return static_cast<int>(dt_.size()); }
  const Eigen::VectorXd& dt() const { return dt_; }
  /// The factored matrix: block row i-1 belongs to interior knot i, unknowns d^r q/dt^r, r=1..m.
  const BlockTridiagonal& matrix() const { return matrix_; }

 private:
  void assemble_matrix(const Eigen::Ref<const Eigen::VectorXd>& dt);
  // assemble(dt, rest) without touching the boundary.
  void assemble_rest(const Eigen::Ref<const Eigen::VectorXd>& dt,
                     const std::vector<unsigned char>& rest);
  // Writes the right-hand side into the interior rows of `derivatives` (zero end rows); returns n.
  Eigen::Index rhs(const RowMatrixXd& increments, RowMatrixXd& derivatives) const;

  // The free start (spline_free_start.cpp): G and its inverse after assemble().
  void assemble_free_start();
  // start_higher's data for the pieces' first segment (its Taylor form), or nullptr.
  const double* higher() const {
    return boundary_.free_knots() ? boundary_.start_higher.data() : nullptr;
  }

  const HermiteBasis* basis_;
  Eigen::MatrixXd free_matrix_, free_inverse_;  // (m, m) or empty
  Eigen::MatrixXd start_table_;                 // (m, 2m+2): H_e^(r)(0), r = m+1..2m
  Eigen::VectorXd dt_;
  BlockTridiagonal matrix_;
  std::vector<double> powers_;   // (N, 2m+2): h_j^-e
  std::vector<double> weights_;  // (N, 2m): right-hand-side weights of y_{j+1} - y_j
  std::vector<unsigned char> rest_;  // (N+1,) rest-knot flags, or empty
  SplineBoundary boundary_;          // empty matrices at rest
  // Writes the boundary rows into `derivatives` and subtracts their coupling from the rows of
  // knots 1 and N-1 (the energy's cross terms of segments 0 and N-1).
  void boundary_rhs(RowMatrixXd& derivatives) const;

};

}  // namespace timejerk
