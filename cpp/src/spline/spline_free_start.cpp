// SplineSystem's free start (SplineBoundary::start_higher): a spline of degree k = 2m+1 that
// starts with all of q, q', ..., q^(2m) given and stays C^(2m).
//
// A C^(2m) spline of degree k on N intervals has N + k coefficients; interpolation takes N + 1,
// the end rows m at each end. The m more start rows (q^(m+1..2m)(t_0) given) need m more
// coefficients: knots 1..m become free knots, their positions unknown. The unknowns are then
// the Hermite data x (derivatives 1..m at the interior knots) and the positions p (m per
// joint), and the system is
//   A x - r(p) = 0      (the energy rows: continuity of q^(m+1..2m) at every interior knot,
//                        the free knots included; A the usual SPD block-tridiagonal matrix)
//   F(x, p) = g         (segment 0's derivatives m+1..2m at t_0, scaled by h_0^r)
// a bordered system, solved here by superposition so that A keeps its symmetric factoring: x is
// affine in p, and G = dF/dp along x(p) is an m x m matrix shared by every joint (m extra
// right-hand sides of A per assemble()). The square system is regular for any positive dt
// (Schoenberg-Whitney: the start's k conditions, then one interpolation point per knot
// interval), so G is too. The adjoint is the bordered transpose (spline_adjoint_free.cpp).
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <Eigen/LU>

#include <array>
#include <cmath>

namespace timejerk {
namespace {

// H_e^(r)(0) for r = m+1..2m: p^(r)(0) = k!/(k-r)! sum_l (-1)^(r-l) C(r,l) b_l, b the Bernstein
// coefficients of H_e.
Eigen::MatrixXd make_start_table(int k) {
  const HermiteBasis& basis = HermiteBasis::get(k);
  const int m = basis.order, P = 2 * m + 2;
  Eigen::MatrixXd table = Eigen::MatrixXd::Zero(m, P);
  for (int i = 0; i < m; ++i) {
    const int r = m + 1 + i;
    double falling = 1.0;
    for (int f = 0; f < r; ++f) falling *= k - f;
    for (int e = 0; e < P; ++e) {
      double v = 0.0;
      for (int l = 0; l <= r; ++l)
        v += ((r - l) % 2 ? -1.0 : 1.0) * binomial(r, l) * basis.to_bernstein(l, e);
      table(i, e) = falling * v;
    }
  }
  return table;
}

const Eigen::MatrixXd& start_table_of(int k) {
  static const std::array<Eigen::MatrixXd, 3> tables{make_start_table(3), make_start_table(5),
                                                     make_start_table(7)};
  return tables[(k - 3) / 2];
}

}  // namespace

void SplineSystem::assemble_free_start() {
  const int m = order(), N = intervals();
  if (boundary_.free_knots() == 0) {
    free_matrix_.resize(0, 0);
    free_inverse_.resize(0, 0);
    return;
  }
  if (N < m + 1)
    argument_error("start_higher", "", "needs at least ", m + 1, " intervals (", m,
                   " free knots after the start, then a waypoint), got ", N);
  for (int i = 1; i <= m && !rest_.empty(); ++i)
    if (rest_[i])
      argument_error("rest", concat("[", i, "]"), "must be 0: knot ", i,
                     " is a free knot of the full start state (start_higher)");
  start_table_ = start_table_of(degree());
  // The responses of the knot-1 data to a unit change of each free position: p_l enters the
  // increments y_l - y_{l-1} (+1) and y_{l+1} - y_l (-1).
  RowMatrixXd unit = RowMatrixXd::Zero(N, m), x;
  for (int l = 0; l < m; ++l) {
    unit(l, l) = 1.0;
    unit(l + 1, l) = -1.0;
  }
  rhs(unit, x);
  zero_rest_rows(x.data(), m);
  matrix_.solve(x.data() + static_cast<std::size_t>(m) * m, m);
  const double h = dt_[0];
  free_matrix_.resize(m, m);
  for (int i = 0; i < m; ++i)
    for (int l = 0; l < m; ++l) {
      double v = start_table_(i, m + 1) * unit(0, l);
      double hs = 1.0;
      for (int s = 0; s < m; ++s) {
        hs *= h;
        v += start_table_(i, m + 2 + s) * hs * x(m + s, l);
      }
      free_matrix_(i, l) = v;
    }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(free_matrix_);
  free_inverse_ = lu.inverse();
  if (lu.rank() < m || !free_inverse_.allFinite())
    throw Error("the full start state's free knots are numerically singular (the interval "
                "lengths dt differ by too many orders of magnitude)");
}

void SplineSystem::start_rows(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                              RowMatrixXd& out) const {
  const int m = order(), P = 2 * m + 2;
  const Eigen::Index n = increments.cols();
  const double h = dt_[0];
  out.setZero(m, n);
  for (int e = 1; e < P; ++e) {
    const int ord = e <= m ? e : e - m - 1;
    const double* src = e <= m ? &derivatives(e - 1, 0)
                        : e == m + 1 ? &increments(0, 0)
                                     : &derivatives(m + e - m - 2, 0);
    const double he = std::pow(h, ord);
    for (int i = 0; i < m; ++i) {
      const double w = start_table_(i, e) * he;
      for (Eigen::Index p = 0; p < n; ++p) out(i, p) += w * src[p];
    }
  }
}

void SplineSystem::solve_free(RowMatrixXd& increments, RowMatrixXd& derivatives) const {
  const int m = order();
  if (boundary_.free_knots() == 0) {
    solve(increments, derivatives);
    return;
  }
  const Eigen::Index n = increments.cols();
  if (boundary_.start_higher.cols() != n)
    argument_error("increments", "", "must have ", boundary_.start_higher.cols(),
                   " columns (the boundary's joints), got ", n);
  const double h = dt_[0];
  RowMatrixXd rows, residual(m, n);
  // A solve from the given positions, the correction of the free ones by G^-1, and one more
  // (iterative refinement: the second correction removes the rounding of the first).
  for (int pass = 0;; ++pass) {
    solve(increments, derivatives);
    if (pass == 2) break;
    start_rows(increments, derivatives, rows);
    for (int i = 0; i < m; ++i) {
      const double hr = std::pow(h, m + 1 + i);
      for (Eigen::Index p = 0; p < n; ++p)
        residual(i, p) = hr * boundary_.start_higher(i, p) - rows(i, p);
    }
    const RowMatrixXd delta = free_inverse_ * residual;
    for (int l = 0; l < m; ++l) {
      increments.row(l) += delta.row(l);
      increments.row(l + 1) -= delta.row(l);
    }
  }
}

void SplineSystem::free_coupling_transpose(const RowMatrixXd& lambda, RowMatrixXd& out) const {
  // r_(i, r) = weights(i-1)[m + r] (y_i - y_{i-1}) + weights(i)[r] (y_{i+1} - y_i) for the
  // interior knots i (assemble_rhs): increment j enters knot j+1 (as its left segment) and
  // knot j (as its right one).
  const int m = order(), N = intervals();
  const Eigen::Index C = lambda.cols();
  auto increment = [&](int j, Eigen::Index c) {
    double v = 0.0;
    const double* w = weights_.data() + static_cast<std::size_t>(j) * 2 * m;
    for (int r = 0; r < m; ++r) {
      if (j + 1 <= N - 1) v += w[m + r] * lambda((j + 1) * m + r, c);
      if (j >= 1) v += w[r] * lambda(j * m + r, c);
    }
    return v;
  };
  out.resize(m, C);
  for (int l = 0; l < m; ++l)
    for (Eigen::Index c = 0; c < C; ++c) out(l, c) = increment(l, c) - increment(l + 1, c);
}

}  // namespace timejerk
