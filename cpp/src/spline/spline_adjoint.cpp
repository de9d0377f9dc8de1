#include "spline_adjoint.hpp"
#include "adjoint_tables.hpp"

#include "timejerk/spline/bernstein.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace timejerk {

namespace {

using adjoint_detail::Tables;
using adjoint_detail::horner;
using adjoint_detail::tables;

Tables make_tables(int k) {
  const HermiteBasis& basis = HermiteBasis::get(k);
  Tables t;
  t.k = k;
  t.m = basis.order;
  const int P = 2 * t.m + 2;
  t.order.resize(P);
  for (int e = 0; e < P; ++e) t.order[e] = e <= t.m ? e : e - t.m - 1;
  // Bernstein -> power: B_i^k(s) = sum_l C(k,i) C(k-i,l-i) (-1)^(l-i) s^l.
  Eigen::MatrixXd to_power = Eigen::MatrixXd::Zero(k + 1, k + 1);
  for (int i = 0; i <= k; ++i)
    for (int l = i; l <= k; ++l)
      to_power(l, i) = binomial(k, i) * binomial(k - i, l - i) * ((l - i) % 2 ? -1.0 : 1.0);
  t.mono[0] = to_power * basis.to_bernstein;
  for (int d = 1; d < 4; ++d) {
    const Eigen::MatrixXd& prev = t.mono[d - 1];
    const int rows = std::max<int>(static_cast<int>(prev.rows()) - 1, 1);
    t.mono[d] = Eigen::MatrixXd::Zero(rows, P);
    for (int l = 1; l < prev.rows(); ++l) t.mono[d].row(l - 1) = l * prev.row(l);
  }
  for (int d = 0; d < 4; ++d) {
    t.ends[d].resize(2, P);
    t.ends[d].row(0) = t.mono[d].row(0);
    t.ends[d].row(1) = t.mono[d].colwise().sum();
  }
  const Eigen::MatrixXd& j = t.mono[3];
  t.jerk = Eigen::MatrixXd::Zero(P, P);
  for (int a = 0; a < j.rows(); ++a)
    for (int b = 0; b < j.rows(); ++b) t.jerk += j.row(a).transpose() * j.row(b) / (a + b + 1.0);
  const Eigen::MatrixXd& E = basis.energy;
  const int m = t.m, F = P - 1;
  t.stacked.resize(2 * m + F, F);
  for (int q = 0; q < 2 * m; ++q) {
    const int e = q < m ? 1 + q : m + 2 + (q - m);
    for (int f = 1; f < P; ++f)
      t.stacked(q, f - 1) = E(e, f) * (t.order[e] + t.order[f] - 2 * m - 1);
  }
  t.stacked.bottomRows(F) = t.jerk.bottomRightCorner(F, F);
  return t;
}

// A root of c' in [lo, hi] where c' changes sign (c'(lo) = flo): Newton on c' with a bisection
// fallback whenever the step leaves the bracket.
double polish(const double* d1, const double* d2, int n1, double lo, double hi, double flo) {
  double s = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double f = horner(d1, n1, s);
    if (f == 0.0) return s;
    if ((f < 0.0) == (flo < 0.0)) lo = s; else hi = s;
    const double fp = n1 > 1 ? horner(d2, n1 - 1, s) : 0.0;
    double next = fp != 0.0 ? s - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-16 || hi - lo <= 1e-16) return next;
    s = next;
  }
  return s;
}

// horner() and polish() with the coefficient count NC at compile time (unrolled; the same
// operations in the same order, so the same bits).
template <int NC>
double horner_fixed(const double* c, double s) {
  double v = 0.0;
  for (int l = NC - 1; l >= 0; --l) v = v * s + c[l];
  return v;
}

template <int N1>
double polish_fixed(const double* d1, const double* d2, double lo, double hi, double flo) {
  double s = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double f = horner_fixed<N1>(d1, s);
    if (f == 0.0) return s;
    if ((f < 0.0) == (flo < 0.0)) lo = s; else hi = s;
    const double fp = N1 > 1 ? horner_fixed<N1 - 1>(d2, s) : 0.0;
    double next = fp != 0.0 ? s - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-16 || hi - lo <= 1e-16) return next;
    s = next;
  }
  return s;
}

constexpr int kPeakGrid = 16;  // segment_peak's bracketing grid in s

// SplineAdjoint::segment_peak for NC = k + 1 - d >= 3 coefficients and P end data at compile
// time: the grid's values first (independent Horner passes, which the compiler interleaves),
// then the same scan as the general loop, so the same peak to the bit. `mono` is
// Tables::mono[d] (NC, P) column-major, `us` the segment's unscaled end data of the joint
// (stride n), `hp` the segment's powers h^e at e = 0.
template <int NC, int P>
SegmentPeak peak_fixed(const double* mono, const int* order, const double* us, int n,
                       const double* hp, int derivative, int joint, int segment) {
  constexpr int N1 = NC - 1;
  double c[NC] = {0}, d1[N1] = {0}, d2[N1] = {0};
  for (int e = 1; e < P; ++e) {
    const double w = us[static_cast<std::size_t>(e) * n] * hp[order[e] - derivative];
    if (w == 0.0) continue;
    for (int l = 0; l < NC; ++l) c[l] += mono[e * NC + l] * w;
  }
  for (int l = 1; l < NC; ++l) d1[l - 1] = l * c[l];
  for (int l = 1; l + 1 < NC; ++l) d2[l - 1] = l * d1[l];
  SegmentPeak best{derivative, joint, segment, 0.0, c[0]};
  auto consider = [&](double s) {
    const double v = horner_fixed<NC>(c, s);
    if (std::abs(v) > std::abs(best.value)) best = SegmentPeak{derivative, joint, segment, s, v};
  };
  consider(1.0);
  double f[kPeakGrid + 1];
  for (int g = 0; g <= kPeakGrid; ++g)
    f[g] = horner_fixed<N1>(d1, static_cast<double>(g) / kPeakGrid);
  double s0 = 0.0;
  for (int g = 1; g <= kPeakGrid; ++g) {
    const double s1 = static_cast<double>(g) / kPeakGrid, f0 = f[g - 1], f1 = f[g];
    if (f0 == 0.0) consider(s0);
    else if ((f0 < 0.0) != (f1 < 0.0) && f1 != 0.0)
      consider(polish_fixed<N1>(d1, d2, s0, s1, f0));
    s0 = s1;
  }
  return best;
}

}  // namespace

namespace adjoint_detail {
const Tables& tables(int k) {
  static const std::array<Tables, 3> all{make_tables(3), make_tables(5), make_tables(7)};
  return all[(k - 3) / 2];
}
}  // namespace adjoint_detail

// The per-segment work of prepare(); NJ > 0 fixes the joint count at compile time.
template <int M, int NJ, bool Jerk>
void SplineAdjoint::prepare_segments(const RowMatrixXd& increments,
                                     const RowMatrixXd& derivatives) {
  const int n = NJ > 0 ? NJ : n_;
  const int F = M > 0 ? 2 * M + 1 : P_ - 1, R = M > 0 ? 4 * M + 1 : 2 * m_ + F;
  segment_.resize(static_cast<std::size_t>(F + R) * n);
  const Tables& t = tables(k_);
  double* V = segment_.data();             // (F, n): V_f = h^r(f) u_f, f = 1..2m+1
  double* S = V + static_cast<std::size_t>(F) * n;  // (R, n): Tables::stacked V
  for (int j = 0; j < N_; ++j) {  // one segment at a time: its data stay in L1
    double* uj = u_.data() + static_cast<std::size_t>(j) * P_ * n;
    std::fill(uj, uj + n, 0.0);
    for (int e = 1; e < P_; ++e) {
      double* o = uj + static_cast<std::size_t>(e) * n;
      const double* src = e == m_ + 1 ? &increments(j, 0) : &derivatives(row(j, e), 0);
      const double w = hp(j, t.order[e]);
      double* v = V + static_cast<std::size_t>(e - 1) * n;
      for (int p = 0; p < n; ++p) {
        o[p] = src[p];
        v[p] = w * src[p];
      }
    }
    for (int r = 0; r < (Jerk ? R : 2 * m_); ++r) {
      double* out = S + static_cast<std::size_t>(r) * n;
      std::fill(out, out + n, 0.0);
      for (int f = 0; f < F; ++f) {
        const double w = t.stacked(r, f);
        const double* v = V + static_cast<std::size_t>(f) * n;
        for (int p = 0; p < n; ++p) out[p] += w * v[p];
      }
    }
    // With x = r(e) + r(f) - 2m - 1 and V_f = h^r(f) u_f:
    //   d/dh (1/2) dE_j/du_e = sum_f E(e,f) x h^(x-1) u_f = h^(r(e)-2m-2) sum_f E(e,f) x V_f,
    //   dI_j/du_e = 2 h^(r(e)-5) (Q V)_e,   dI_j/dh = (1/h) sum_e (r(e) - 5/2) u_e dI_j/du_e
    // (the last because the exponent r(e) + r(f) - 5 splits symmetrically between e and f).
    for (int q = 0; q < 2 * m_; ++q) {
      const int e = q < m_ ? 1 + q : m_ + 2 + (q - m_);
      const double w = hp(j, t.order[e] - 2 * m_ - 2);
      double* out = dg_.data() + (static_cast<std::size_t>(j) * 2 * m_ + q) * n;
      const double* in = S + static_cast<std::size_t>(q) * n;
      for (int p = 0; p < n; ++p) out[p] = w * in[p];
    }
    if (!Jerk) continue;
    double* jh = jerk_h_.data() + static_cast<std::size_t>(j) * n;
    std::fill(jh, jh + n, 0.0);
    for (int e = 1; e < P_; ++e) {
      const double w = 2.0 * hp(j, t.order[e] - 5), c = (t.order[e] - 2.5) * hp(j, -1);
      double* ju = jerk_u_.data() + (static_cast<std::size_t>(j) * P_ + e) * n;
      const double* ue = uj + static_cast<std::size_t>(e) * n;
      const double* in = S + static_cast<std::size_t>(2 * m_ + e - 1) * n;
      for (int p = 0; p < n; ++p) {
        ju[p] = w * in[p];
        jh[p] += c * ue[p] * ju[p];
      }
    }
  }
}

// prepare_segments with compile-time sizes: the tables are copied to fixed-size locals and the
// outputs written through local pointers, so the compiler keeps the products in registers (no
// reloads for fear of aliasing through the members); same formulas as below.
template <int M, int NJ, bool Jerk>
void SplineAdjoint::prepare_fixed(const RowMatrixXd& increments, const RowMatrixXd& derivatives) {
  constexpr int P = 2 * M + 2, F = P - 1, R = 2 * M + F;
  using Row = Eigen::Array<double, 1, NJ>;
  using Data = Eigen::Matrix<double, F, NJ, Eigen::RowMajor>;
  const Tables& t = tables(k_);
  const Eigen::Matrix<double, R, F> stacked = t.stacked;
  int order[P];
  for (int e = 0; e < P; ++e) order[e] = t.order[e];
  double* u_all = u_.data();
  double* dg = dg_.data();
  double* ju_all = jerk_u_.data();
  double* jh_all = jerk_h_.data();
  const double* hpow = hpow_.data();
  for (int j = 0; j < N_; ++j) {
    const double* hp = hpow + static_cast<std::size_t>(j) * kSpan + kOffset;
    double* uj = u_all + static_cast<std::size_t>(j) * P * NJ;
    Data V;
    Eigen::Map<Row>(uj).setZero();
    for (int e = 1; e < P; ++e) {
      const double* src = e == M + 1 ? &increments(j, 0)
                                     : e <= M ? &derivatives(j * M + e - 1, 0)
                                              : &derivatives((j + 1) * M + (e - M - 2), 0);
      const Eigen::Map<const Row> x(src);
      Eigen::Map<Row>(uj + e * NJ) = x;
      V.row(e - 1) = hp[order[e]] * x.matrix();
    }
    // Summed in the order of the general loop (f = 0, 1, ...): bit-identical results.
    Eigen::Matrix<double, R, NJ, Eigen::RowMajor> S;
    for (int r = 0; r < (Jerk ? R : 2 * M); ++r) {
      Row a = Row::Zero();
      for (int f = 0; f < F; ++f) a += stacked(r, f) * V.row(f).array();
      S.row(r) = a.matrix();
    }
    double* dgj = dg + static_cast<std::size_t>(j) * 2 * M * NJ;
    for (int q = 0; q < 2 * M; ++q) {
      const int e = q < M ? 1 + q : M + 2 + (q - M);
      Eigen::Map<Row>(dgj + q * NJ) = hp[order[e] - 2 * M - 2] * S.row(q).array();
    }
    if (!Jerk) continue;
    Row jh = Row::Zero();
    double* juj = ju_all + static_cast<std::size_t>(j) * P * NJ;
    for (int e = 1; e < P; ++e) {
      const Row ju = (2.0 * hp[order[e] - 5]) * S.row(2 * M + e - 1).array();
      Eigen::Map<Row>(juj + e * NJ) = ju;
      jh += ((order[e] - 2.5) * hp[-1]) * Eigen::Map<const Row>(uj + e * NJ) * ju;
    }
    Eigen::Map<Row>(jh_all + static_cast<std::size_t>(j) * NJ) = jh;
  }
}

void SplineAdjoint::prepare(const SplineSystem& system, const RowMatrixXd& increments,
                            const RowMatrixXd& derivatives, bool jerk) {
  system_ = &system;
  increments_ = &increments;
  derivatives_ = &derivatives;
  N_ = system.intervals();
  n_ = static_cast<int>(increments.cols());
  m_ = system.order();
  k_ = system.degree();
  P_ = 2 * m_ + 2;
  free_ = system.boundary().free_knots();
  const Eigen::VectorXd& dt = system.dt();
  hpow_.resize(static_cast<std::size_t>(N_) * kSpan);
  for (int j = 0; j < N_; ++j) {
    double* p = hpow_.data() + static_cast<std::size_t>(j) * kSpan;
    const double h = dt[j], ih = 1.0 / h;
    p[kOffset] = 1.0;
    for (int e = 1; e <= kOffset; ++e) {
      p[kOffset + e] = p[kOffset + e - 1] * h;
      p[kOffset - e] = p[kOffset - e + 1] * ih;
    }
  }
  u_.resize(static_cast<std::size_t>(N_) * P_ * n_);
  dg_.resize(static_cast<std::size_t>(N_) * 2 * m_ * n_);
  jerk_u_.resize(static_cast<std::size_t>(N_) * P_ * n_);
  jerk_h_.resize(static_cast<std::size_t>(N_) * n_);
  prepare_tables(jerk);
}

void SplineAdjoint::prepare_tables(bool jerk) {
  const RowMatrixXd& increments = *increments_;
  const RowMatrixXd& derivatives = *derivatives_;
  jerk_ready_ = jerk;
  if (jerk) {
    if (n_ == 6 && m_ == 3) prepare_fixed<3, 6, true>(increments, derivatives);  // k = 7, 6 joints
    else if (n_ == 6 && m_ == 2) prepare_fixed<2, 6, true>(increments, derivatives);
    else prepare_segments<0, 0, true>(increments, derivatives);
  } else {
    if (n_ == 6 && m_ == 3) prepare_fixed<3, 6, false>(increments, derivatives);
    else if (n_ == 6 && m_ == 2) prepare_fixed<2, 6, false>(increments, derivatives);
    else prepare_segments<0, 0, false>(increments, derivatives);
  }
}

int SplineAdjoint::row(int segment, int e) const {
  if (e >= 1 && e <= m_) return segment * m_ + e - 1;
  if (e >= m_ + 2) return (segment + 1) * m_ + (e - m_ - 2);
  return -1;
}

SegmentPeak SplineAdjoint::segment_peak(int derivative, int joint, int segment) const {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& M = t.mono[derivative];
  const int nc = static_cast<int>(M.rows());  // k + 1 - d coefficients
  const int P = 2 * m_ + 2;
  if (k_ == 7) {  // the planners' degree: the unrolled kernel (same bits)
    const double* us = u(segment) + joint;
    const double* h = hpow_.data() + static_cast<std::size_t>(segment) * kSpan + kOffset;
    switch (derivative) {
      case 1: return peak_fixed<7, 8>(M.data(), t.order.data(), us, n_, h, 1, joint, segment);
      case 2: return peak_fixed<6, 8>(M.data(), t.order.data(), us, n_, h, 2, joint, segment);
      case 3: return peak_fixed<5, 8>(M.data(), t.order.data(), us, n_, h, 3, joint, segment);
      default: break;
    }
  }
  double c[8] = {0}, d1[8] = {0}, d2[8] = {0};
  const double* us = u(segment) + joint;
  for (int e = 1; e < P; ++e) {
    const double w = us[static_cast<std::size_t>(e) * n_] * hp(segment, t.order[e] - derivative);
    if (w == 0.0) continue;
    for (int l = 0; l < nc; ++l) c[l] += M(l, e) * w;
  }
  for (int l = 1; l < nc; ++l) d1[l - 1] = l * c[l];
  for (int l = 1; l + 1 < nc; ++l) d2[l - 1] = l * d1[l];
  SegmentPeak best{derivative, joint, segment, 0.0, c[0]};
  auto consider = [&](double s) {
    const double v = horner(c, nc, s);
    if (std::abs(v) > std::abs(best.value)) best = SegmentPeak{derivative, joint, segment, s, v};
  };
  consider(1.0);
  const int n1 = nc - 1;  // coefficients of c'
  if (n1 >= 2) {          // c' is not constant: its roots are the interior extrema
    double s0 = 0.0, f0 = horner(d1, n1, 0.0);
    for (int g = 1; g <= kPeakGrid; ++g) {
      const double s1 = static_cast<double>(g) / kPeakGrid;
      const double f1 = horner(d1, n1, s1);
      if (f0 == 0.0) consider(s0);
      else if ((f0 < 0.0) != (f1 < 0.0) && f1 != 0.0) consider(polish(d1, d2, n1, s0, s1, f0));
      s0 = s1;
      f0 = f1;
    }
  }
  return best;
}

void SplineAdjoint::begin(const std::vector<int>& joints) {
  joints_ = joints;
  const int C = static_cast<int>(joints.size());
  grouped_ = C % n_ == 0;
  for (int c = 0; c < C && grouped_; ++c) grouped_ = joints[c] == c % n_;
  lambda_.setZero(static_cast<Eigen::Index>(N_ + 1) * m_, C);
  direct_.setZero(N_, C);
  if (free_) free_seeds_.setZero(free_ + 1, C);
}

double SplineAdjoint::segment_value(int derivative, int joint, int segment, double s) const {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& M = t.mono[derivative];
  const int nc = static_cast<int>(M.rows());
  const double* us = u(segment) + joint;
  double v = 0.0;
  for (int e = 1; e < P_; ++e) {
    const double w = us[static_cast<std::size_t>(e) * n_] * hp(segment, t.order[e] - derivative);
    if (w != 0.0) v += w * horner(M.col(e).data(), nc, s);
  }
  return v;
}

void SplineAdjoint::segment_ends(int derivative, int joint, int segment, double& at0,
                                 double& at1) const {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& E = t.ends[derivative];
  const double* us = u(segment) + joint;
  at0 = 0.0, at1 = 0.0;
  for (int e = 1; e < P_; ++e) {
    const double w = us[static_cast<std::size_t>(e) * n_] * hp(segment, t.order[e] - derivative);
    if (w == 0.0) continue;
    at0 += E(0, e) * w;
    at1 += E(1, e) * w;
  }
}

int SplineAdjoint::segment_polynomial(int derivative, int joint, int segment, double* out) const {
  const Tables& t = tables(k_);
  const Eigen::MatrixXd& M = t.mono[derivative];
  const int nc = static_cast<int>(M.rows());
  const double* us = u(segment) + joint;
  for (int l = 0; l < nc; ++l) out[l] = 0.0;
  for (int e = 1; e < P_; ++e) {
    const double w = us[static_cast<std::size_t>(e) * n_] * hp(segment, t.order[e] - derivative);
    if (w == 0.0) continue;
    for (int l = 0; l < nc; ++l) out[l] += M(l, e) * w;
  }
  return nc;
}

// The contraction of finish() for any column layout.
void SplineAdjoint::contract(int C) {
  const int n = n_;
  for (int j = 0; j < N_; ++j) {
    double* acc = direct_.data() + static_cast<std::size_t>(j) * C;  // row j: in place
    for (int q = 0; q < 2 * m_; ++q) {
      const int r = q < m_ ? j * m_ + q : (j + 1) * m_ + (q - m_);
      const double* l = lambda_.data() + static_cast<std::size_t>(r) * C;
      const double* w = dg_.data() + (static_cast<std::size_t>(j) * 2 * m_ + q) * n;
      if (grouped_) {  // joints_[c] == c mod n: contiguous, no gather
        for (int c0 = 0; c0 < C; c0 += n)
          for (int p = 0; p < n; ++p) acc[c0 + p] -= l[c0 + p] * w[p];
      } else {
        for (int c = 0; c < C; ++c) acc[c] -= l[c] * w[joints_[c]];
      }
    }
  }
}

// The grouped arm with a compile-time joint count: each group of NJ columns of a segment is
// accumulated in registers over the segment's 2m unknowns (no aliasing of acc, lambda, dg).
template <int M, int NJ>
void SplineAdjoint::contract_grouped(int C) {
  using Row = Eigen::Array<double, NJ, 1>;
  for (int j = 0; j < N_; ++j) {
    double* acc = direct_.data() + static_cast<std::size_t>(j) * C;
    const double* w = dg_.data() + static_cast<std::size_t>(j) * 2 * M * NJ;
    const double* l0 = lambda_.data() + static_cast<std::size_t>(j) * M * C;  // rows jm..jm+2m-1
    for (int c0 = 0; c0 < C; c0 += NJ) {
      Row a = Eigen::Map<const Row>(acc + c0);
      for (int q = 0; q < 2 * M; ++q)
        a -= Eigen::Map<const Row>(l0 + static_cast<std::size_t>(q) * C + c0) *
             Eigen::Map<const Row>(w + q * NJ);
      Eigen::Map<Row>(acc + c0) = a;
    }
  }
}

void SplineAdjoint::contract_any(int C) {
  if (grouped_ && n_ == 6 && m_ == 3) contract_grouped<3, 6>(C);
  else if (grouped_ && n_ == 6 && m_ == 2) contract_grouped<2, 6>(C);
  else contract(C);
}

void SplineAdjoint::finish(double* out) {
  const int C = static_cast<int>(joints_.size());
  if (C == 0) return;
  if (free_) {
    finish_free(out);
    return;
  }
  // The end knots hold no unknowns: their seeds do not enter.
  lambda_.topRows(m_).setZero();
  lambda_.bottomRows(m_).setZero();
  system_->zero_rest_rows(lambda_.data(), C);  // a rest knot's derivatives are fixed: no seed
  system_->matrix().solve(lambda_.data() + static_cast<std::size_t>(m_) * C, C);
  // g_c[j] = direct - sum over the unknowns q of segment j of lambda[row, c] dg[j, q, p(c)],
  // accumulated in direct_ (N, C) row by row, then transposed to out (C, N).
  if (grouped_ && n_ == 6 && m_ == 3) contract_grouped<3, 6>(C);
  else if (grouped_ && n_ == 6 && m_ == 2) contract_grouped<2, 6>(C);
  else contract(C);
  Eigen::Map<RowMatrixXd>(out, C, N_) = direct_.transpose();
}

}  // namespace timejerk
