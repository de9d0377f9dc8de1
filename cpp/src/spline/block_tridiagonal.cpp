#include "timejerk/spline/block_tridiagonal.hpp"

#include "joint_rows.hpp"
#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk {
namespace {

// Hand-written kernels: the blocks are tiny (m <= 3 for the spline), where general-purpose
// solvers cost more than the arithmetic. M > 0 fixes the block size at compile time (the loops
// unroll); M = 0 reads it from `m` (any size up to kMaxBlockSize). The right-hand-side loops run
// over contiguous columns (one per joint) and vectorise; NJ > 0 fixes their count.
//
// The Schur complements are inverted explicitly (closed form for m <= 3): the factorisation is a
// chain S_i -> S_{i+1}, and the adjugate formula has a far shorter dependency chain than a
// Cholesky factor (no square roots, one division). Both are invariant under the diagonal
// scaling that separates the unknowns' units (each cofactor term carries the same scale), so the
// accuracy is governed by the equilibrated condition number, as for Cholesky; positive
// definiteness is checked by Sylvester's criterion.
constexpr int kMax = BlockTridiagonal::kMaxBlockSize;

// Inverse of the symmetric m x m block `a` (row-major) into `inv`; false unless a is
// numerically positive definite.
bool spd_inverse_general(int m, const double* a, double* inv) {
  double L[kMax * kMax];
  for (int c = 0; c < m; ++c) {  // Cholesky, lower
    double d = a[c * m + c];
    for (int k = 0; k < c; ++k) d -= L[c * m + k] * L[c * m + k];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    L[c * m + c] = std::sqrt(d);
    for (int r = c + 1; r < m; ++r) {
      double v = a[r * m + c];
      for (int k = 0; k < c; ++k) v -= L[r * m + k] * L[c * m + k];
      L[r * m + c] = v / L[c * m + c];
    }
  }
  for (int col = 0; col < m; ++col) {  // solve L L^T x = e_col
    double x[kMax];
    for (int r = 0; r < m; ++r) {
      double v = r == col ? 1.0 : 0.0;
      for (int k = 0; k < r; ++k) v -= L[r * m + k] * x[k];
      x[r] = v / L[r * m + r];
    }
    for (int r = m - 1; r >= 0; --r) {
      double v = x[r];
      for (int k = r + 1; k < m; ++k) v -= L[k * m + r] * x[k];
      x[r] = v / L[r * m + r];
    }
    for (int r = 0; r < m; ++r) inv[r * m + col] = x[r];
  }
  return true;
}

// The adjugate (det S^{-1}) and determinant of a symmetric 3 x 3 block; false unless it is
// numerically positive definite (Sylvester: a00 > 0, the leading 2 x 2 minor > 0, det > 0).
inline bool adjugate3(const double* a, double* adj, double& det) {
  const double c00 = a[4] * a[8] - a[5] * a[5];
  const double c01 = a[5] * a[6] - a[3] * a[8];
  const double c02 = a[3] * a[7] - a[4] * a[6];
  const double c11 = a[0] * a[8] - a[2] * a[2];
  const double c12 = a[2] * a[3] - a[0] * a[5];
  const double c22 = a[0] * a[4] - a[1] * a[1];
  det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  const bool ok = a[0] > 0.0 && c22 > 0.0 && det > 0.0 && std::isfinite(det);
  adj[0] = c00;
  adj[1] = adj[3] = c01;
  adj[2] = adj[6] = c02;
  adj[4] = c11;
  adj[5] = adj[7] = c12;
  adj[8] = c22;
  return ok;
}

template <int M>
bool spd_inverse(int m, const double* a, double* inv) {
  if constexpr (M == 1) {
    if (!(a[0] > 0.0) || !std::isfinite(a[0])) return false;
    inv[0] = 1.0 / a[0];
    return true;
  } else if constexpr (M == 2) {
    const double det = a[0] * a[3] - a[1] * a[1];
    if (!(a[0] > 0.0) || !(det > 0.0) || !std::isfinite(det)) return false;
    const double f = 1.0 / det;
    inv[0] = a[3] * f;
    inv[1] = inv[2] = -a[1] * f;
    inv[3] = a[0] * f;
    return true;
  } else if constexpr (M == 3) {
    double adj[9], det;
    if (!adjugate3(a, adj, det)) return false;
    const double f = 1.0 / det;
    for (int e = 0; e < 9; ++e) inv[e] = adj[e] * f;
    return true;
  } else {
    return spd_inverse_general(m, a, inv);
  }
}

template <int M>
struct Kernel {
  // S_0 = D_0; per block: S_i^{-1}, W_i = S_i^{-1} B_i, S_{i+1} = D_{i+1} - B_i^T W_i.
  static bool factor(int m_runtime, int blocks, const double* diag, const double* upper,
                     double* inv, double* gain) {
    const int m = M > 0 ? M : m_runtime;
    const int mm = m * m;
    double S[kMax * kMax];
    std::copy(diag, diag + mm, S);
    for (int i = 0; i < blocks; ++i) {
      double* Si = inv + i * mm;
      if constexpr (M == 3) {
        // With the adjugate A = det S^{-1}: W = (A B) / det and S_{i+1} = D - (B^T A B) / det,
        // so the products do not wait for the division (a shorter dependency chain).
        if (i + 1 < blocks) {
          if (!factor_step3(S, upper + i * mm, diag + (i + 1) * mm, Si, gain + i * mm))
            return false;
          continue;
        }
      }
      if (!spd_inverse<M>(m, S, Si)) return false;
      if (i + 1 == blocks) break;
      const double* B = upper + i * mm;
      double* W = gain + i * mm;
      for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) {
          double v = 0.0;
          for (int k = 0; k < m; ++k) v += Si[r * m + k] * B[k * m + c];
          W[r * m + c] = v;
        }
      const double* D = diag + (i + 1) * mm;
      for (int r = 0; r < m; ++r)  // symmetrised
        for (int c = 0; c <= r; ++c) {
          double v = D[r * m + c];
          for (int k = 0; k < m; ++k) v -= B[k * m + r] * W[k * m + c];
          S[r * m + c] = S[c * m + r] = v;
        }
    }
    return true;
  }

  // One step for 3 x 3 blocks: S^{-1} -> inv, W -> gain, S := D - B^T W.
  static bool factor_step3(double* S, const double* B, const double* D, double* inv, double* gain) {
    double adj[9], det;
    if (!adjugate3(S, adj, det)) return false;
    double AB[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        AB[r * 3 + c] = adj[r * 3] * B[c] + adj[r * 3 + 1] * B[3 + c] + adj[r * 3 + 2] * B[6 + c];
    const double f = 1.0 / det;
    double next[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c)
        next[r * 3 + c] = next[c * 3 + r] =
            D[r * 3 + c] -
            f * (B[r] * AB[c] + B[3 + r] * AB[3 + c] + B[6 + r] * AB[6 + c]);
    for (int e = 0; e < 9; ++e) {
      inv[e] = f * adj[e];
      gain[e] = f * AB[e];
      S[e] = next[e];
    }
    return true;
  }

  // Forward: R_i := S_i^{-1} (R_i - B_{i-1}^T R_{i-1}); back: R_i -= W_i R_{i+1}.
  // `ld` >= cols is the row stride of rhs (a block of columns of a wider right-hand side).
  template <int NJ>
  static void solve(int m_runtime, int blocks, const double* upper, const double* inv,
                    const double* gain, double* rhs, int cols, int ld) {
    const int m = M > 0 ? M : m_runtime;
    const int n = NJ > 0 ? NJ : cols;
    const int mm = m * m;
    const std::size_t stride = static_cast<std::size_t>(m) * ld;
    double* g = scratch(static_cast<std::size_t>(m) * n);
    for (int i = 0; i < blocks; ++i) {
      double* R = rhs + i * stride;
      for (int r = 0; r < m; ++r) std::copy(R + r * ld, R + r * ld + n, g + r * n);
      if (i > 0) {
        const double* B = upper + (i - 1) * mm;
        const double* P = R - stride;
        for (int r = 0; r < m; ++r)
          for (int s = 0; s < m; ++s) rows::axpy<NJ>(-B[s * m + r], P + s * ld, g + r * n, n);
      }
      const double* Si = inv + i * mm;
      for (int r = 0; r < m; ++r) {
        rows::scale<NJ>(Si[r * m], g, R + r * ld, n);
        for (int s = 1; s < m; ++s) rows::axpy<NJ>(Si[r * m + s], g + s * n, R + r * ld, n);
      }
    }
    for (int i = blocks - 2; i >= 0; --i) {
      double* R = rhs + i * stride;
      const double* X = R + stride;
      const double* W = gain + i * mm;
      for (int r = 0; r < m; ++r)
        for (int s = 0; s < m; ++s) rows::axpy<NJ>(-W[r * m + s], X + s * ld, R + r * ld, n);
    }
  }

  // One block row of scratch per thread (allocated once per size).
  static double* scratch(std::size_t size) {
    thread_local std::vector<double> g;
    if (g.size() < size) g.resize(size);
    return g.data();
  }
};

template <typename F>
void dispatch(int m, F&& f) {
  switch (m) {
    case 1: f(Kernel<1>{}); break;
    case 2: f(Kernel<2>{}); break;
    case 3: f(Kernel<3>{}); break;
    default: f(Kernel<0>{});
  }
}

}  // namespace

BlockTridiagonal::BlockTridiagonal(int block_size, int blocks) { resize(block_size, blocks); }

void BlockTridiagonal::resize(int block_size, int blocks) {
  reshape(block_size, blocks);
  std::fill(diag_.begin(), diag_.end(), 0.0);
  std::fill(upper_.begin(), upper_.end(), 0.0);
}

void BlockTridiagonal::reshape(int block_size, int blocks) {
  if (block_size < 1 || block_size > kMaxBlockSize)
    argument_error("block_size", "", "must be in 1..", kMaxBlockSize, ", got ", block_size);
  if (blocks < 0) argument_error("blocks", "", "must be >= 0, got ", blocks);
  m_ = block_size;
  blocks_ = blocks;
  factored_ = false;
  const std::size_t mm = static_cast<std::size_t>(m_) * m_;
  diag_.resize(mm * blocks_);
  upper_.resize(mm * std::max(blocks_ - 1, 0));
  inv_.resize(diag_.size());
  gain_.resize(upper_.size());
}

void BlockTridiagonal::factor() {
  factored_ = false;
  bool ok = true;
  if (blocks_ > 0)
    dispatch(m_, [&](auto kernel) {
      ok = kernel.factor(m_, blocks_, diag_.data(), upper_.data(), inv_.data(), gain_.data());
    });
  if (!ok)
    throw Error("block-tridiagonal system is not numerically positive definite (for a spline: "
                "the interval lengths dt differ by too many orders of magnitude)");
  factored_ = true;
}

void BlockTridiagonal::solve(double* rhs, int columns) const {
  if (!factored_) throw Error("BlockTridiagonal::solve called before factor()");
  if (blocks_ == 0 || columns == 0) return;
  dispatch(m_, [&](auto kernel) {
    // The common arm (6 joints, or a multiple of 6 adjoint right-hand sides): blocks of 6
    // columns with a compile-time width; the columns are independent.
    // The gradient's 4 x 6 adjoint right-hand sides run 24 at a time: one pass over the factor.
    if (columns % 6 == 0) {
      int c = 0;
      for (; c + 24 <= columns; c += 24)
        kernel.template solve<24>(m_, blocks_, upper_.data(), inv_.data(), gain_.data(), rhs + c,
                                  24, columns);
      for (; c < columns; c += 6)
        kernel.template solve<6>(m_, blocks_, upper_.data(), inv_.data(), gain_.data(), rhs + c,
                                 6, columns);
    } else {
      kernel.template solve<0>(m_, blocks_, upper_.data(), inv_.data(), gain_.data(), rhs,
                               columns, columns);
    }
  });
}

void BlockTridiagonal::solve(Eigen::Ref<RowMatrixXd> rhs) const {
  if (rhs.rows() != size())
    argument_error("rhs", "", "must have ", size(), " rows, got ", rhs.rows());
  if (rhs.cols() > 1 && rhs.outerStride() != rhs.cols()) {
    RowMatrixXd copy = rhs;  // non-contiguous view: solve a packed copy
    solve(copy.data(), static_cast<int>(copy.cols()));
    rhs = copy;
    return;
  }
  solve(rhs.data(), static_cast<int>(rhs.cols()));
}

Eigen::MatrixXd BlockTridiagonal::dense() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size(), size());
  using Map = Eigen::Map<const RowMatrixXd>;
  for (int i = 0; i < blocks_; ++i) {
    A.block(i * m_, i * m_, m_, m_) = Map(diagonal(i), m_, m_);
    if (i + 1 < blocks_) {
      A.block(i * m_, (i + 1) * m_, m_, m_) = Map(upper(i), m_, m_);
      A.block((i + 1) * m_, i * m_, m_, m_) = Map(upper(i), m_, m_).transpose();
    }
  }
  return A;
}

Eigen::MatrixXd BlockTridiagonal::schur_inverse(int i) const {
  if (!factored_) throw Error("BlockTridiagonal::schur_inverse called before factor()");
  if (i < 0 || i >= blocks_) argument_message("i", "block index must be in [0, ", blocks_,
                                              "), got ", i);
  return Eigen::Map<const RowMatrixXd>(inv_.data() + static_cast<std::size_t>(i) * m_ * m_, m_, m_);
}

}  // namespace timejerk
