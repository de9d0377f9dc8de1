// Internal: the degree-k Hermite tables that SplineAdjoint's peaks and seeds share
// (spline_adjoint.cpp builds them once per degree), and the power-basis evaluation on them.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace timejerk::adjoint_detail {

// Power-basis forms of the degree-k Hermite basis: p(s) = sum_e H_e(s) d_e with the scaled end
// data d_e = h^r(e) u_e (u the t-derivatives, r(e) the derivative order of datum e).
struct Tables {
  int k = 0, m = 0;
  std::vector<int> order;                     // r(e), (2m+2)
  std::array<Eigen::MatrixXd, 4> mono;        // mono[d](l, e): coefficient of s^l in H_e^(d)
  Eigen::MatrixXd jerk;                       // int_0^1 H_e''' H_f''' ds, (2m+2, 2m+2)
  // Acting on the scaled end data V_f = h^r(f) u_f, f = 1..2m+1 (u_0 = 0): rows 0..2m-1 give
  // sum_f E(e,f) x(e,f) V_f for the unknown data e, x = r(e) + r(f) - 2m - 1, and rows 2m..
  // (Q V)_e for e = 1..2m+1 (Q = jerk).
  Eigen::MatrixXd stacked;
  // ends[d](0, e) = H_e^(d)(0) (mono[d]'s constant row), ends[d](1, e) = H_e^(d)(1) (its
  // column sums)
  std::array<Eigen::MatrixXd, 4> ends;
};

// p(s) = sum_l c[l] s^l, l < n_coef, by Horner's rule.
inline double horner(const double* c, int n_coef, double s) {
  double v = 0.0;
  for (int l = n_coef - 1; l >= 0; --l) v = v * s + c[l];
  return v;
}

// The tables of degree k (3, 5 or 7), built on first use.
const Tables& tables(int k);

}  // namespace timejerk::adjoint_detail
