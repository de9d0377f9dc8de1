// SplineAdjoint's seeds: the weights of values, located peaks and jerk integrals on the
// adjoint's right-hand sides (and on the free knots' seeds with a full start state), which
// finish() contracts into the gradient.
#include "adjoint_tables.hpp"
#include "spline_adjoint.hpp"

#include <cmath>

namespace timejerk {

using adjoint_detail::Tables;
using adjoint_detail::horner;
using adjoint_detail::tables;

void SplineAdjoint::seed_value(int column, int derivative, int joint, int segment, double s,
                               double weight) {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& M = t.mono[derivative];
  const int nc = static_cast<int>(M.rows());
  const int P = 2 * m_ + 2, j = segment, d = derivative;
  double direct = 0.0;
  for (int e = 0; e < P; ++e) {
    const double a = horner(M.col(e).data(), nc, s);
    if (a == 0.0) continue;
    const int x = t.order[e] - d;
    direct += weight * a * x * hp(j, x - 1) * u(j)[static_cast<std::size_t>(e) * n_ + joint];
    const int r = row(j, e);
    if (r >= 0) lambda_(r, column) += weight * a * hp(j, x);
    else if (free_ && e == m_ + 1 && j <= free_) free_seeds_(j, column) += weight * a * hp(j, x);
  }
  direct_(j, column) += direct;
  // A position is relative to the segment's first waypoint, which is free on segments 1..m.
  if (free_ && d == 0 && j <= free_)
    for (int i = 0; i < j; ++i) free_seeds_(i, column) += weight;
}

void SplineAdjoint::seed_peak(int column, const SegmentPeak& peak, double weight) {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& M = t.mono[peak.derivative];
  const int nc = static_cast<int>(M.rows());
  const int P = 2 * m_ + 2, j = peak.segment, d = peak.derivative;
  const double sign = peak.value >= 0.0 ? weight : -weight;
  double direct = 0.0;
  for (int e = 0; e < P; ++e) {
    const double a = horner(M.col(e).data(), nc, peak.s);  // H_e^(d)(s*)
    if (a == 0.0) continue;
    const int x = t.order[e] - d;
    direct += sign * a * x * hp(j, x - 1) * u(j)[static_cast<std::size_t>(e) * n_ + peak.joint];
    const int r = row(j, e);
    if (r >= 0) lambda_(r, column) += sign * a * hp(j, x);
    else if (free_ && e == m_ + 1 && j <= free_) free_seeds_(j, column) += sign * a * hp(j, x);
  }
  direct_(j, column) += direct;
}

void SplineAdjoint::seed_jerk_integrals(const double* weights) {
  if (!jerk_ready_) prepare_tables(true);  // prepared without the jerk tables: the same values
  if (weights) {
    seed_weighted_jerk(weights);
    return;
  }
  const int C = static_cast<int>(joints_.size());
  const int n = n_, m = m_, P = P_;
  const double* ju_all = jerk_u_.data();
  const double* jh_all = jerk_h_.data();
  double* lambda = lambda_.data();
  double* direct = direct_.data();
  for (int j = 0; j < N_; ++j) {
    for (int e = 1; e < P; ++e) {
      if (e == m + 1) {  // the increment: no unknown, but for the free knots'
        if (free_ && j <= free_) {
          const double* ju = ju_all + (static_cast<std::size_t>(j) * P + e) * n;
          for (int p = 0; p < n; ++p) free_seeds_(j, p) += ju[p];
        }
        continue;
      }
      const int r = e <= m ? j * m + e - 1 : (j + 1) * m + (e - m - 2);
      const double* ju = ju_all + (static_cast<std::size_t>(j) * P + e) * n;
      double* l = lambda + static_cast<std::size_t>(r) * C;
      for (int p = 0; p < n; ++p) l[p] += ju[p];
    }
    const double* jh = jh_all + static_cast<std::size_t>(j) * n;
    double* d = direct + static_cast<std::size_t>(j) * C;
    for (int p = 0; p < n; ++p) d[p] += jh[p];
  }
}

// seed_jerk_integrals with per-joint weights (a separate loop: the unweighted one stays
// bit-identical to its history).
void SplineAdjoint::seed_weighted_jerk(const double* weights) {
  const int C = static_cast<int>(joints_.size());
  const int n = n_, m = m_, P = P_;
  for (int j = 0; j < N_; ++j) {
    for (int e = 1; e < P; ++e) {
      if (e == m + 1) {
        if (free_ && j <= free_) {
          const double* ju = jerk_u_.data() + (static_cast<std::size_t>(j) * P + e) * n;
          for (int p = 0; p < n; ++p) free_seeds_(j, p) += weights[p] * ju[p];
        }
        continue;
      }
      const int r = e <= m ? j * m + e - 1 : (j + 1) * m + (e - m - 2);
      const double* ju = jerk_u_.data() + (static_cast<std::size_t>(j) * P + e) * n;
      double* l = lambda_.data() + static_cast<std::size_t>(r) * C;
      for (int p = 0; p < n; ++p) l[p] += weights[p] * ju[p];
    }
    const double* jh = jerk_h_.data() + static_cast<std::size_t>(j) * n;
    double* d = direct_.data() + static_cast<std::size_t>(j) * C;
    for (int p = 0; p < n; ++p) d[p] += weights[p] * jh[p];
  }
}

}  // namespace timejerk
