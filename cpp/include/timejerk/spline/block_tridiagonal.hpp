// A symmetric positive definite block-tridiagonal matrix with its block LDL^T (block Thomas)
// factorisation: O(blocks * m^3) to factor, O(blocks * m^2) per right-hand side to solve.
//
// The spline's collocation system has this form (m x m blocks, one block row per interior knot).
// The factors stay reachable here so that a later step can reuse them, e.g. for the adjoint
// solve of a derivative with respect to dt: the matrix is symmetric, so solve() is also the
// solve with the transpose.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace timejerk {

/// Row-major dynamic matrix: the layout of right-hand sides (one block row = m contiguous rows).
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class BlockTridiagonal {
 public:
  BlockTridiagonal() = default;
  /// Largest supported block size (the spline needs m <= 3).
  static constexpr int kMaxBlockSize = 8;

  /// Zero matrix of `blocks` block rows of size `block_size` (1..kMaxBlockSize); see resize().
  BlockTridiagonal(int block_size, int blocks);

  /// Re-shapes to zero (keeping the allocated storage when it is large enough) and drops the
  /// factorisation.
  void resize(int block_size, int blocks);

  /// As resize(), but leaves the blocks unspecified: for callers that then write every block
  /// (no zeroing in the hot path).
  void reshape(int block_size, int blocks);

  int block_size() const { return m_; }
  int blocks() const { return blocks_; }
  int size() const { return m_ * blocks_; }
  bool factored() const { return factored_; }

  /// Block (i, i) as an m x m row-major array; writable until factor() is called.
  double* diagonal(int i) { return diag_.data() + offset(i); }
  const double* diagonal(int i) const { return diag_.data() + offset(i); }
  /// Block (i, i+1) (i < blocks - 1), row-major; block (i+1, i) is its transpose.
  double* upper(int i) { return upper_.data() + offset(i); }
  const double* upper(int i) const { return upper_.data() + offset(i); }

  /// Block LDL^T (block Thomas): S_0 = D_0, S_{i+1} = D_{i+1} - B_i^T S_i^{-1} B_i, keeping
  /// S_i^{-1} and W_i = S_i^{-1} B_i. Throws timejerk::Error if a Schur complement is not
  /// numerically positive definite.
  void factor();

  /// Solves A X = R in place for R of size() rows and `columns` columns, row-major.
  /// Requires factor(). As A is symmetric, this is also the adjoint (A^T) solve.
  void solve(double* rhs, int columns) const;
  void solve(Eigen::Ref<RowMatrixXd> rhs) const;

  /// A as a dense matrix (tests and diagnostics; the blocks as assembled, not the factors).
  Eigen::MatrixXd dense() const;

  /// S_i^{-1}, the inverse of the i-th Schur complement (symmetric, m x m).
  Eigen::MatrixXd schur_inverse(int i) const;

 private:
  std::size_t offset(int i) const { return static_cast<std::size_t>(i) * m_ * m_; }

  int m_ = 0;
  int blocks_ = 0;
  bool factored_ = false;
  std::vector<double> diag_, upper_;  // the assembled blocks
  std::vector<double> inv_;           // S_i^{-1}, row-major
  std::vector<double> gain_;          // W_i = S_i^{-1} B_i, row-major
};

}  // namespace timejerk
