#include "timejerk/spline/spline_system.hpp"

#include "joint_rows.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/common/validate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace timejerk {
namespace {

HermiteBasis make_basis(int k) {
  HermiteBasis basis;
  const int m = (k - 1) / 2;
  basis.degree = k;
  basis.order = m;
  // c_j = sum_r C(j,r) (k-r)!/k! p^(r)(0) and c_{k-j} = sum_r (-1)^r C(j,r) (k-r)!/k! p^(r)(1),
  // from p^(r)(0) = k!/(k-r)! (forward difference)^r c_0 and its mirror image at s = 1.
  Eigen::MatrixXd& tb = basis.to_bernstein;
  tb.setZero(k + 1, 2 * m + 2);
  for (int j = 0; j <= m; ++j) {
    double falling = 1.0;  // k (k-1) ... (k-r+1)
    for (int r = 0; r <= j; ++r) {
      tb(j, r) = binomial(j, r) / falling;
      tb(k - j, m + 1 + r) = (r % 2 ? -1.0 : 1.0) * binomial(j, r) / falling;
      falling *= k - r;
    }
  }
  // Bernstein coefficients of p^(m+1) (degree m): k!/(m!) * (forward difference)^(m+1) c.
  const int q = m + 1;
  double factor = 1.0;
  for (int i = 0; i < q; ++i) factor *= k - i;
  Eigen::MatrixXd diff = Eigen::MatrixXd::Zero(k + 1 - q, k + 1);
  for (int i = 0; i < k + 1 - q; ++i)
    for (int l = 0; l <= q; ++l) diff(i, i + l) = ((q - l) % 2 ? -1.0 : 1.0) * binomial(q, l);
  const Eigen::MatrixXd a = factor * diff * tb;
  basis.energy = a.transpose() * bernstein_gram(k - q) * a;
  basis.energy = 0.5 * (basis.energy + basis.energy.transpose()).eval();
  basis.jerk_gram = bernstein_gram(k - 3);
  return basis;
}

}  // namespace

void require_spline_degree(int degree) {
  if (degree != 3 && degree != 5 && degree != 7)
    argument_error("degree", "", "must be 3, 5 or 7, got ", degree);
}

void require_waypoints(const Eigen::Ref<const Eigen::MatrixXd>& waypoints) {
  if (waypoints.rows() < 2 || waypoints.cols() < 1)
    argument_error("waypoints", "", "must have shape (N+1, n) with N >= 1 and n >= 1, got (",
                   waypoints.rows(), ", ", waypoints.cols(), ")");
  require_finite(waypoints, "waypoints");
  // The spline sees the positions only through these differences: an overflow would turn into
  // NaN coefficients.
  for (Eigen::Index j = 0; j + 1 < waypoints.rows(); ++j)
    for (Eigen::Index p = 0; p < waypoints.cols(); ++p)
      if (!std::isfinite(waypoints(j + 1, p) - waypoints(j, p)))
        argument_error("waypoints", concat("[", j + 1, ", ", p, "]"), "- waypoints[", j, ", ", p,
                       "] must be finite, got ", waypoints(j + 1, p) - waypoints(j, p));
}

void require_intervals(const Eigen::Ref<const Eigen::VectorXd>& dt, Eigen::Index intervals) {
  require_size(dt, intervals, "dt");
  require_positive(dt, "dt");
  // The system's entries scale like dt^-k: beyond these bounds they overflow, and the factoring
  // failed with a misleading "dt differ by too many orders of magnitude" for equal dt = 1e-300.
  for (Eigen::Index j = 0; j < dt.size(); ++j)
    if (!(dt[j] >= kMinIntervalLength && dt[j] <= kMaxIntervalLength))
      argument_error("dt", concat("[", j, "]"), "must be in [", kMinIntervalLength, ", ",
                     kMaxIntervalLength, "] s, got ", dt[j]);
}

bool SplineBoundary::rest() const {
  return (start.size() == 0 || start.isZero(0.0)) && (end.size() == 0 || end.isZero(0.0)) &&
         start_higher.size() == 0;
}

void require_boundary(const SplineBoundary& boundary, int degree, int dof) {
  require_spline_degree(degree);
  static const char* const kQuantity[3] = {"velocity", "acceleration", "jerk"};
  const int m = (degree - 1) / 2;
  for (int e = 0; e < 2; ++e) {
    const RowMatrixXd& b = e == 0 ? boundary.start : boundary.end;
    const std::string side = e == 0 ? "start_" : "end_";
    if (b.size() == 0) continue;
    if (b.rows() != 3 || b.cols() != dof)
      argument_error(side + "state", "", "must be (3, ", dof, ") (velocity, acceleration, "
                     "jerk per joint), got (", b.rows(), ", ", b.cols(), ")");
    for (int r = 0; r < 3; ++r)
      for (int p = 0; p < dof; ++p) {
        const std::string name = side + kQuantity[r];
        if (!std::isfinite(b(r, p)))
          argument_error(name, concat("[", p, "]"), "must be finite, got ", b(r, p));
        if (r >= m && b(r, p) != 0.0)
          argument_error(name, concat("[", p, "]"), "must be 0 for degree ", degree,
                         " (its spline fixes derivatives 1..", m, " at the ends only), got ",
                         b(r, p));
      }
  }
  const RowMatrixXd& h = boundary.start_higher;
  if (h.size() != 0) {
    if (h.rows() != m || h.cols() != dof)
      argument_error("start_higher", "", "must be (", m, ", ", dof, ") (derivatives ", m + 1,
                     "..", 2 * m, " per joint for degree ", degree, "), got (", h.rows(), ", ",
                     h.cols(), ")");
    for (int r = 0; r < m; ++r)
      for (int p = 0; p < dof; ++p)
        if (!std::isfinite(h(r, p)))
          argument_error("start_higher", concat("[", r, ", ", p, "]"), "must be finite, got ",
                         h(r, p));
  }
}

const HermiteBasis& HermiteBasis::get(int degree) {
  require_spline_degree(degree);
  static const std::array<HermiteBasis, 3> bases{make_basis(3), make_basis(5), make_basis(7)};
  return bases[(degree - 3) / 2];
}

SplineSystem::SplineSystem(int degree) : basis_(&HermiteBasis::get(degree)) {}

void SplineSystem::set_degree(int degree) {
  basis_ = &HermiteBasis::get(degree);
  dt_.resize(0);
  matrix_.resize(basis_->order, 0);
}

namespace {

// The blocks are written directly (no accumulation into zeros): interior knot i couples
// segment i-1 (knot i is its right end) and segment i (its left end).
template <int M>
void assemble_blocks(const Eigen::MatrixXd& E, const Eigen::VectorXd& dt,
                     std::vector<double>& powers, std::vector<double>& weights,
                     BlockTridiagonal& A) {
  constexpr int P = 2 * M + 2;
  const int N = static_cast<int>(dt.size());
  powers.resize(static_cast<std::size_t>(N) * P);
  weights.resize(static_cast<std::size_t>(N) * 2 * M);
  double ea[M][M], eb[M][M], eab[M][M], wa[M], wb[M];
  for (int r = 0; r < M; ++r) {
    for (int s = 0; s < M; ++s) {
      ea[r][s] = E(1 + r, 1 + s);
      eb[r][s] = E(M + 2 + r, M + 2 + s);
      eab[r][s] = E(1 + r, M + 2 + s);
    }
    wa[r] = -E(1 + r, M + 1);
    wb[r] = -E(M + 2 + r, M + 1);
  }
  for (int j = 0; j < N; ++j) {  // h^-e, e = 0..2m+1, and the right-hand-side weights
    double* ip = powers.data() + static_cast<std::size_t>(j) * P;
    const double ih = 1.0 / dt[j];
    ip[0] = 1.0;
    for (int e = 1; e < P; ++e) ip[e] = ip[e - 1] * ih;
    double* w = weights.data() + static_cast<std::size_t>(j) * 2 * M;
    for (int r = 0; r < M; ++r) {
      w[r] = wa[r] * ip[2 * M - r];
      w[M + r] = wb[r] * ip[2 * M - r];
    }
  }
  for (int i = 1; i < N; ++i) {
    const double* left = powers.data() + static_cast<std::size_t>(i - 1) * P;  // segment i-1
    const double* right = powers.data() + static_cast<std::size_t>(i) * P;     // segment i
    double* D = A.diagonal(i - 1);
    for (int r = 0; r < M; ++r)
      for (int s = 0; s < M; ++s)
        D[r * M + s] = eb[r][s] * left[2 * M - 1 - r - s] + ea[r][s] * right[2 * M - 1 - r - s];
    if (i + 1 < N) {
      double* U = A.upper(i - 1);
      for (int r = 0; r < M; ++r)
        for (int s = 0; s < M; ++s) U[r * M + s] = eab[r][s] * right[2 * M - 1 - r - s];
    }
  }
}

// -dE/dx at x = 0, written directly. E depends on the positions only through y_b - y_a (the
// energy of a constant is zero), which keeps large joint offsets out of the arithmetic.
template <int M, int NJ>
void assemble_rhs(const std::vector<double>& weights, const RowMatrixXd& increments,
                  RowMatrixXd& X) {
  const int N = static_cast<int>(increments.rows());
  const int n = NJ > 0 ? NJ : static_cast<int>(increments.cols());
  double* x = X.data();
  std::fill(x, x + static_cast<std::size_t>(M) * n, 0.0);  // rest at t_0 and t_N
  std::fill(x + static_cast<std::size_t>(N) * M * n, x + static_cast<std::size_t>(N + 1) * M * n,
            0.0);
  for (int i = 1; i < N; ++i) {
    const double* wl = weights.data() + static_cast<std::size_t>(i - 1) * 2 * M + M;
    const double* wr = weights.data() + static_cast<std::size_t>(i) * 2 * M;
    const double* dl = increments.data() + static_cast<std::size_t>(i - 1) * n;
    const double* dr = dl + n;
    for (int r = 0; r < M; ++r)
      rows::axby<NJ>(wl[r], dl, wr[r], dr, x + static_cast<std::size_t>(i * M + r) * n, n);
  }
}

}  // namespace

void SplineSystem::assemble_matrix(const Eigen::Ref<const Eigen::VectorXd>& dt) {
  dt_ = dt;
  const int m = basis_->order;
  matrix_.reshape(m, std::max(intervals() - 1, 0));
  switch (m) {
    case 1: assemble_blocks<1>(basis_->energy, dt_, powers_, weights_, matrix_); break;
    case 2: assemble_blocks<2>(basis_->energy, dt_, powers_, weights_, matrix_); break;
    default: assemble_blocks<3>(basis_->energy, dt_, powers_, weights_, matrix_); break;
  }
}

void SplineSystem::assemble(const Eigen::Ref<const Eigen::VectorXd>& dt) {
  rest_.clear();
  boundary_ = SplineBoundary{};
  assemble_free_start();
  assemble_matrix(dt);
  matrix_.factor();
}

void SplineSystem::assemble(const Eigen::Ref<const Eigen::VectorXd>& dt,
                            const std::vector<unsigned char>& rest) {
  boundary_ = SplineBoundary{};
  assemble_rest(dt, rest);
  assemble_free_start();
}

void SplineSystem::assemble_rest(const Eigen::Ref<const Eigen::VectorXd>& dt,
                                 const std::vector<unsigned char>& rest) {
  if (!rest.empty() && rest.size() != static_cast<std::size_t>(dt.size()) + 1)
    argument_message("rest", "rest must have ", dt.size() + 1, " entries (one per knot), got ",
                     rest.size());
  assemble_matrix(dt);
  rest_.assign(rest.begin(), rest.end());
  const int m = basis_->order, N = intervals();
  for (int i = 1; i < N && !rest_.empty(); ++i) {
    if (!rest_[i]) continue;
    // Block row i-1 belongs to knot i: the identity, uncoupled from its neighbours.
    double* D = matrix_.diagonal(i - 1);
    for (int r = 0; r < m * m; ++r) D[r] = 0.0;
    for (int r = 0; r < m; ++r) D[r * m + r] = 1.0;
    if (i >= 2) std::fill(matrix_.upper(i - 2), matrix_.upper(i - 2) + m * m, 0.0);
    if (i + 1 < N) std::fill(matrix_.upper(i - 1), matrix_.upper(i - 1) + m * m, 0.0);
  }
  matrix_.factor();
}

void SplineSystem::assemble(const Eigen::Ref<const Eigen::VectorXd>& dt,
                            const std::vector<unsigned char>& rest,
                            const SplineBoundary& boundary) {
  assemble_rest(dt, rest);
  // copied into the same-sized storage on every evaluation of a moving task: no allocation
  if (boundary.rest()) {
    boundary_ = SplineBoundary{};
  } else {
    boundary_.start = boundary.start;
    boundary_.end = boundary.end;
    boundary_.start_higher = boundary.start_higher;
  }
  assemble_free_start();
}

void SplineSystem::boundary_rhs(RowMatrixXd& derivatives) const {
  const int m = basis_->order, N = intervals(), P = 2 * m + 2;
  const Eigen::Index n = derivatives.cols();
  const Eigen::MatrixXd& E = basis_->energy;
  // Cross term of segment j between its left data r (knot j) and right data s (knot j+1):
  // E(1+r, m+2+s) h_j^-(2m-1-r-s), the entry of the upper block (assemble_blocks).
  auto coupling = [&](int j, int r, int s) {
    return E(1 + r, m + 2 + s) * powers_[static_cast<std::size_t>(j) * P + 2 * m - 1 - r - s];
  };
  for (int e = 0; e < 2; ++e) {
    const RowMatrixXd& b = e == 0 ? boundary_.start : boundary_.end;
    if (b.size() == 0) continue;
    const int knot = e == 0 ? 0 : N;
    for (int r = 0; r < m; ++r)
      for (Eigen::Index p = 0; p < n; ++p) derivatives(knot * m + r, p) = b(r, p);
    if (N < 2) continue;  // no interior knot
    if (e == 0) {  // knot 1's rows s gain -sum_r coupling(0, r, s) b_r
      for (int s = 0; s < m; ++s)
        for (int r = 0; r < m; ++r) {
          const double w = coupling(0, r, s);
          for (Eigen::Index p = 0; p < n; ++p) derivatives(m + s, p) -= w * b(r, p);
        }
    } else {  // knot N-1's rows r gain -sum_s coupling(N-1, r, s) b_s
      for (int r = 0; r < m; ++r)
        for (int s = 0; s < m; ++s) {
          const double w = coupling(N - 1, r, s);
          for (Eigen::Index p = 0; p < n; ++p) derivatives((N - 1) * m + r, p) -= w * b(s, p);
        }
    }
  }
}

void SplineSystem::zero_rest_rows(double* x, int columns) const {
  const int m = basis_->order, N = intervals();
  for (int i = 1; i < N && !rest_.empty(); ++i)
    if (rest_[i])
      std::fill(x + static_cast<std::size_t>(i) * m * columns,
                x + static_cast<std::size_t>(i + 1) * m * columns, 0.0);
}

void SplineSystem::increments(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                              RowMatrixXd& out) {
  out.resize(waypoints.rows() - 1, waypoints.cols());
  for (Eigen::Index j = 0; j + 1 < waypoints.rows(); ++j)
    out.row(j) = waypoints.row(j + 1) - waypoints.row(j);
}

Eigen::Index SplineSystem::rhs(const RowMatrixXd& increments, RowMatrixXd& derivatives) const {
  const int m = basis_->order, N = intervals();
  if (increments.rows() != N)
    argument_error("increments", "", "must have ", N, " rows, got ", increments.rows());
  const Eigen::Index n = increments.cols();
  derivatives.resize(static_cast<Eigen::Index>(N + 1) * m, n);
  const bool six = n == 6;  // the common arm: a compile-time joint count
  switch (m) {
    case 1: six ? assemble_rhs<1, 6>(weights_, increments, derivatives)
                : assemble_rhs<1, 0>(weights_, increments, derivatives); break;
    case 2: six ? assemble_rhs<2, 6>(weights_, increments, derivatives)
                : assemble_rhs<2, 0>(weights_, increments, derivatives); break;
    default: six ? assemble_rhs<3, 6>(weights_, increments, derivatives)
                 : assemble_rhs<3, 0>(weights_, increments, derivatives); break;
  }
  return n;
}

void SplineSystem::solve(const RowMatrixXd& increments, RowMatrixXd& derivatives) const {
  const int m = order();
  const Eigen::Index n = rhs(increments, derivatives);
  if (boundary_.start.size() != 0 || boundary_.end.size() != 0) {
    if (boundary_.start.size() != 0 && boundary_.start.cols() != n)
      argument_error("increments", "", "must have ", boundary_.start.cols(),
                     " columns (the boundary's joints), got ", n);
    if (boundary_.end.size() != 0 && boundary_.end.cols() != n)
      argument_error("increments", "", "must have ", boundary_.end.cols(),
                     " columns (the boundary's joints), got ", n);
    boundary_rhs(derivatives);
  }
  zero_rest_rows(derivatives.data(), static_cast<int>(n));
  matrix_.solve(derivatives.data() + static_cast<std::size_t>(m) * n, static_cast<int>(n));
}

}  // namespace timejerk
