// SplineAdjoint::finish with a full start state (SplineBoundary::start_higher, the bordered
// system of spline_free_start.cpp): unknowns z = (x, p), rows g1 = A x - r(p) and
// g2 = F(x, p, h) - h_0^r q^(r)(t_0). For a function Phi of the spline,
//   dPhi/dh = Phi_h - mu1^T g1_h - mu2^T g2_h,  [A C^T; -R^T D^T] [mu1; mu2] = [Phi_x; Phi_p],
// with C = dF/dx (knot 1's rows), D = dF/dp, R = dr/dp. Eliminating mu1 with A's factoring:
//   lambda = A^-1 Phi_x,  G^T mu2 = Phi_p + R^T lambda  (G = D + C A^-1 R, the forward's),
//   mu1 = A^-1 (Phi_x - C^T mu2):
// two solves with the symmetric factor instead of one, and an m x m solve.
#include "spline_adjoint.hpp"

#include <Eigen/LU>

#include <cmath>

namespace timejerk {

void SplineAdjoint::finish_free(double* out) {
  const int C = static_cast<int>(joints_.size()), m = m_, f = free_;
  const std::size_t offset = static_cast<std::size_t>(m) * C;
  lambda_.topRows(m).setZero();
  lambda_.bottomRows(m).setZero();
  system_->zero_rest_rows(lambda_.data(), C);
  const RowMatrixXd seeds = lambda_;
  system_->matrix().solve(lambda_.data() + offset, C);
  RowMatrixXd coupling;
  system_->free_coupling_transpose(lambda_, coupling);
  // Phi_p: free position l enters increment l (+1) and increment l+1 (-1).
  Eigen::MatrixXd q(f, C);
  for (int l = 0; l < f; ++l)
    for (int c = 0; c < C; ++c)
      q(l, c) = free_seeds_(l, c) - free_seeds_(l + 1, c) + coupling(l, c);
  const Eigen::MatrixXd mu = system_->free_matrix().transpose().fullPivLu().solve(q);
  // mu1 = A^-1 (Phi_x - C^T mu2); C acts on knot 1's rows: dF_i/dx_(1,s) = table(i, m+2+s) h^(s+1).
  const Eigen::MatrixXd& table = system_->start_table();
  const double h = system_->dt()[0];
  lambda_ = seeds;
  for (int s = 0; s < m; ++s) {
    const double hs = std::pow(h, s + 1);
    for (int i = 0; i < f; ++i) {
      const double w = table(i, m + 2 + s) * hs;
      for (int c = 0; c < C; ++c) lambda_(m + s, c) -= w * mu(i, c);
    }
  }
  system_->matrix().solve(lambda_.data() + offset, C);
  contract_any(C);
  // - mu2^T dg2/dh_0: g2_i = sum_e table(i, e) h^order(e) u_e - h^r g_r (r = m+1+i).
  const RowMatrixXd& g = system_->boundary().start_higher;
  const double* u0 = u(0);
  for (int c = 0; c < C; ++c) {
    const int p = joints_[c];
    double total = 0.0;
    for (int i = 0; i < f; ++i) {
      const int r = m + 1 + i;
      double dg = -r * std::pow(h, r - 1) * g(i, p);
      for (int e = 1; e < P_; ++e) {
        const int ord = e <= m ? e : e - m - 1;
        if (ord == 0) continue;
        dg += table(i, e) * ord * std::pow(h, ord - 1) * u0[static_cast<std::size_t>(e) * n_ + p];
      }
      total += mu(i, c) * dg;
    }
    direct_(0, c) -= total;
  }
  Eigen::Map<RowMatrixXd>(out, C, N_) = direct_.transpose();
}

}  // namespace timejerk
