// SplineSystem's per-segment work: from the knot derivatives to the Bernstein coefficients of
// the position and its first three derivatives, the closed-form jerk integral, the hull scan and
// the certified maxima. One segment kernel serves all entry points, so pieces(), scan(),
// segment_coefficients() and maxima() see bit-identical coefficients.
#include "branch_bound.hpp"
#include "taylor_start.hpp"
#include "timejerk/common/errors.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <vector>

namespace timejerk {
namespace {

// The constant unit-interval tables of degree K as plain arrays.
template <int K>
struct Tables {
  static constexpr int M = (K - 1) / 2;
  double lc[M + 1][M + 1];     // left end data -> c_0..c_M
  double rc[M + 1][M + 1];     // right end data -> c_K..c_(K-M)
  double chol[K - 2][K - 2];  // R, upper triangular, with R^T R = Bernstein Gram of degree K-3
  double taylor[K][K];        // left Taylor data h^r q^(r)(0), r < K -> c_0..c_(K-1)

  // Built once per degree (thread-safe static initialisation).
  static const Tables& get() {
    static const Tables tables(HermiteBasis::get(K));
    return tables;
  }

  explicit Tables(const HermiteBasis& basis) {
    for (int i = 0; i <= M; ++i)
      for (int r = 0; r <= M; ++r) {
        lc[i][r] = basis.to_bernstein(i, r);
        rc[i][r] = basis.to_bernstein(K - i, M + 1 + r);
      }
    // c_i = sum_r C(i, r) (K-r)!/K! h^r q^(r)(0) (the rows of to_bernstein beyond M too)
    for (int i = 0; i < K; ++i) {
      double falling = 1.0;
      for (int r = 0; r < K; ++r) {
        taylor[i][r] = r <= i ? binomial(i, r) / falling : 0.0;
        falling *= K - r;
      }
    }
    const Eigen::MatrixXd R = basis.jerk_gram.llt().matrixU();
    for (int i = 0; i < K - 2; ++i)
      for (int l = 0; l < K - 2; ++l) chol[i][l] = R(i, l);
  }
};

// The coefficients of segment j for the W joints p0.., as Eigen arrays (one SIMD packet per
// coefficient for W = 2). `n` is the row length of `x` and `dy`.
//
// q^(d) has the Bernstein coefficients F_d * (forward difference)^d c, F_d = k!/(k-d)! h^-d, with
// c those of q - y_j. The differences are kept unscaled: the hull bound and the end values scale
// by F_d exactly (fl(F x) is monotone in x), so the scan multiplies once per segment.
template <int K, int W>
struct Segment {
  using V = Eigen::Array<double, W, 1>;
  static constexpr int M = (K - 1) / 2;
  V c0[K + 1], d1[K], d2[K - 1], d3[K - 2];
  double scale[4];  // F_0 = 1, F_1, F_2, F_3

  Segment(const Tables<K>& t, double h, const double* x, const double* dy, int j, int n) {
    using CMap = Eigen::Map<const V>;
    const double ih = 1.0 / h;
    double hr[M + 1];
    hr[0] = 1.0;
    for (int r = 1; r <= M; ++r) hr[r] = hr[r - 1] * h;
    V ua[M + 1], ub[M + 1];  // the scaled end data h^r q^(r) at both ends
    for (int r = 1; r <= M; ++r) {
      ua[r] = hr[r] * CMap(x + static_cast<std::size_t>(j * M + r - 1) * n);
      ub[r] = hr[r] * CMap(x + static_cast<std::size_t>((j + 1) * M + r - 1) * n);
    }
    // Hermite end data -> Bernstein coefficients (relative to y_j).
    c0[0] = V::Zero();
    for (int i = 1; i <= M; ++i) {
      c0[i] = t.lc[i][1] * ua[1];
      for (int r = 2; r <= i; ++r) c0[i] += t.lc[i][r] * ua[r];
    }
    for (int i = 0; i <= M; ++i) {
      c0[K - i] = CMap(dy);
      for (int r = 1; r <= i; ++r) c0[K - i] += t.rc[i][r] * ub[r];
    }
    for (int i = 0; i < K; ++i) d1[i] = c0[i + 1] - c0[i];
    for (int i = 0; i < K - 1; ++i) d2[i] = d1[i + 1] - d1[i];
    for (int i = 0; i < K - 2; ++i) d3[i] = d2[i + 1] - d2[i];
    scale[0] = 1.0;
    scale[1] = K * ih;
    scale[2] = scale[1] * ((K - 1) * ih);
    scale[3] = scale[2] * ((K - 2) * ih);
  }

  // A full start state's first segment (SplineBoundary::start_higher, `higher` (M, n) at
  // joint p0): c_(M+1)..c_(K-1) from the start's Taylor data instead of knot 1's, the same
  // polynomial (q^(0..2M)(0) and q(1) fix it) without the cancellation of the right end's data
  // in the derivatives at the junction; and the derivatives' coefficients from the Taylor form
  // too (taylor_start.hpp), not as differences of q's: their first is the start state exactly.
  void taylor_start(const Tables<K>& t, double h, const double* x, const double* higher,
                    const double* dy, int n) {
    using CMap = Eigen::Map<const V>;
    V ua[K], a[K + 1];
    double hr = 1.0;
    a[0] = V::Zero();
    for (int r = 1; r < K; ++r) {
      hr *= h;
      a[r] = r <= M ? CMap(x + static_cast<std::size_t>(r - 1) * n)
                    : CMap(higher + static_cast<std::size_t>(r - M - 1) * n);
      ua[r] = hr * a[r];
    }
    for (int i = M + 1; i < K; ++i) {
      c0[i] = t.taylor[i][1] * ua[1];
      for (int r = 2; r <= i; ++r) c0[i] += t.taylor[i][r] * ua[r];
    }
    taylor::remainder<K>(a, V(CMap(dy)), h);
    taylor::bernstein<K>(a, h, 1, d1);
    taylor::bernstein<K>(a, h, 2, d2);
    taylor::bernstein<K>(a, h, 3, d3);
    scale[1] = scale[2] = scale[3] = 1.0;  // (d1..d3 hold the scaled coefficients)
  }

  // The closed-form jerk integral over the segment: h F_3^2 |R d3|^2 (R^T R = Gram).
  V jerk_integral(const Tables<K>& t, double h) const {
    V e = V::Zero();
    for (int i = 0; i < K - 2; ++i) {
      V y = t.chol[i][i] * d3[i];
      for (int l = i + 1; l < K - 2; ++l) y += t.chol[i][l] * d3[l];
      e += y * y;
    }
    return (h * scale[3] * scale[3]) * e;
  }

  const V* unscaled(int d) const { return d == 0 ? c0 : d == 1 ? d1 : d == 2 ? d2 : d3; }
  // Coefficient i of the d-th derivative.
  V coefficient(int d, int i) const { return scale[d] * unscaled(d)[i]; }
};

// The joints [p0, p0 + W) over all segments. NT > 0 is the total joint count at compile time
// (constant address offsets). Writes the coefficients when `out`, the hull scan when `hulls`.
template <int K, int W, int NT>
void chunk(const Tables<K>& t, const Eigen::VectorXd& dt, const RowMatrixXd& increments,
           const RowMatrixXd& derivatives, int p0, double* out, double* jerk, double* hulls,
           double* lowers, const double* higher) {
  using V = Eigen::Array<double, W, 1>;
  using OMap = Eigen::Map<V>;
  constexpr int S = kBernsteinStride;
  const int N = static_cast<int>(dt.size());
  const int n = NT > 0 ? NT : static_cast<int>(increments.cols());
  const std::size_t block = static_cast<std::size_t>(S) * n;  // one segment of one derivative
  V acc = V::Zero();
  V lo[3] = {V::Zero(), V::Zero(), V::Zero()};
  for (int j = 0; j < N; ++j) {
    Segment<K, W> seg(t, dt[j], derivatives.data() + p0,
                      increments.data() + static_cast<std::size_t>(j) * n + p0, j, n);
    if (higher && j == 0)
      seg.taylor_start(t, dt[0], derivatives.data() + p0, higher + p0, increments.data() + p0, n);
    acc += seg.jerk_integral(t, dt[j]);
    if (out)
      for (int d = 0; d < kPieceDerivatives; ++d) {
        double* o = out + (static_cast<std::size_t>(d) * N + j) * block + p0;
        for (int i = 0; i <= K - d; ++i) OMap(o + i * n) = seg.coefficient(d, i);
      }
    if (hulls) {  // the first pass of certified_max_abs for d = 1..3, while in registers
      for (int d = 1; d <= 3; ++d) {
        const V* c = seg.unscaled(d);
        V u = c[0].abs();
        for (int i = 1; i <= K - d; ++i) u = u.max(c[i].abs());
        const double F = seg.scale[d];
        OMap(hulls + (static_cast<std::size_t>(d - 1) * N + j) * n + p0) = F * u;
        lo[d - 1] = lo[d - 1].max(F * c[0].abs().max(c[K - d].abs()));
      }
    }
  }
  OMap(jerk + p0) = acc;
  if (lowers)
    for (int d = 0; d < 3; ++d) OMap(lowers + d * n + p0) = lo[d];
}

// All joints, in chunks of two (one SSE2 register per coefficient: a segment's working set
// stays in registers) and a single last joint when n is odd.
template <int K>
void all_chunks(const Eigen::VectorXd& dt,
                const RowMatrixXd& increments, const RowMatrixXd& derivatives, double* out,
                double* jerk, double* hulls, double* lowers, const double* higher) {
  const Tables<K>& t = Tables<K>::get();
  const int n = static_cast<int>(increments.cols());
  if (n == 6) {  // the common arm: compile-time offsets
    for (int p0 = 0; p0 < 6; p0 += 2)
      chunk<K, 2, 6>(t, dt, increments, derivatives, p0, out, jerk, hulls, lowers, higher);
    return;
  }
  int p0 = 0;
  for (; p0 + 2 <= n; p0 += 2)
    chunk<K, 2, 0>(t, dt, increments, derivatives, p0, out, jerk, hulls, lowers, higher);
  for (; p0 < n; ++p0) chunk<K, 1, 0>(t, dt, increments, derivatives, p0, out, jerk, hulls, lowers, higher);
}

template <int K>
void one_segment(const Eigen::VectorXd& dt,
                 const RowMatrixXd& increments, const RowMatrixXd& derivatives, int j, int p,
                 int d, double* out, const double* higher) {
  const Tables<K>& t = Tables<K>::get();
  const int n = static_cast<int>(increments.cols());
  Segment<K, 1> seg(t, dt[j], derivatives.data() + p,
                    increments.data() + static_cast<std::size_t>(j) * n + p, j, n);
  if (higher && j == 0)
    seg.taylor_start(t, dt[0], derivatives.data() + p, higher + p, increments.data() + p, n);
  for (int i = 0; i <= K - d; ++i) out[i] = seg.coefficient(d, i)[0];
}

// Calls take(j, p) for every segment j (ascending) and joint p whose hull exceeds lower[p] after
// the rounding margin. The hulls of a segment are contiguous (n joints), so NJ > 0 tests whole
// rows as SIMD packets and skips the (many) rows without a candidate at once.
template <int NJ, typename Take>
void exceeding(const double* hull, int N, int n_runtime, const double* lower, Take&& take) {
  constexpr double grow = 1.0 + kBernsteinRoundingMargin;
  const int n = NJ > 0 ? NJ : n_runtime;
  if constexpr (NJ > 0) {
    using Row = Eigen::Array<double, NJ, 1>;
    const Row floor = Eigen::Map<const Row>(lower);
    for (int j = 0; j < N; ++j) {
      const Row row = Eigen::Map<const Row>(hull + static_cast<std::size_t>(j) * n);
      if (((row * grow) > floor).any())
        for (int p = 0; p < n; ++p)
          if (row[p] * grow > lower[p]) take(j, p);
    }
  } else {
    for (int j = 0; j < N; ++j)
      for (int p = 0; p < n; ++p)
        if (hull[static_cast<std::size_t>(j) * n + p] * grow > lower[p]) take(j, p);
  }
}

// Per-thread candidate lists, reused: no allocation in steady state.
struct Candidates {
  std::vector<int> segments, counts;
  std::vector<double> hulls;
};

// SplineSystem::maxima for degree K and derivative D (compile-time coefficient count K+1-D, the
// candidates recomputed by the inlined segment kernel).
template <int K, int D>
void maxima_of(const Eigen::VectorXd& dt, const RowMatrixXd& increments,
               const RowMatrixXd& derivatives, const double* hull, const double* lower,
               const double* limits, MaxAbsResult* results, const double* higher) {
  const int N = static_cast<int>(dt.size()), n = static_cast<int>(increments.cols());
  thread_local Candidates c;
  c.segments.resize(static_cast<std::size_t>(n) * N);
  c.hulls.resize(static_cast<std::size_t>(n) * N);
  c.counts.assign(n, 0);
  // Candidates: per joint, the segments whose hull exceeds a value already attained. Their
  // coefficients are recomputed only when the branch and bound reaches them: most are ruled
  // out by the first values it finds.
  const auto take = [&](int j, int p) {
    const std::size_t at = static_cast<std::size_t>(p) * N + c.counts[p]++;
    c.segments[at] = j;
    c.hulls[at] = hull[static_cast<std::size_t>(j) * n + p];
  };
  if (n == 6)
    exceeding<6>(hull, N, n, lower, take);
  else
    exceeding<0>(hull, N, n, lower, take);
  for (int p = 0; p < n; ++p) {
    const std::size_t at = static_cast<std::size_t>(p) * N;
    const auto fetch = [&](int k, double* coefficients) {
      one_segment<K>(dt, increments, derivatives, c.segments[at + k], p, D, coefficients, higher);
    };
    const double limit = limits ? limits[p] : std::numeric_limits<double>::infinity();
    results[p] = bb::branch_and_bound<K + 1 - D>(c.counts[p], c.hulls.data() + at, fetch,
                                                 lower[p], limit, MaxAbsOptions{});
  }
}

template <int K>
void maxima_of(int d, const Eigen::VectorXd& dt, const RowMatrixXd& increments,
               const RowMatrixXd& derivatives, const double* hull, const double* lower,
               const double* limits, MaxAbsResult* results, const double* higher) {
  switch (d) {
    case 1:
      return maxima_of<K, 1>(dt, increments, derivatives, hull, lower, limits, results, higher);
    case 2:
      return maxima_of<K, 2>(dt, increments, derivatives, hull, lower, limits, results, higher);
    default:
      return maxima_of<K, 3>(dt, increments, derivatives, hull, lower, limits, results, higher);
  }
}

void check_shapes(int N, const RowMatrixXd& increments, const RowMatrixXd& derivatives, int m) {
  if (increments.rows() != N)
    argument_error("increments", "", "must have ", N, " rows, got ", increments.rows());
  if (derivatives.rows() != static_cast<Eigen::Index>(N + 1) * m ||
      derivatives.cols() != increments.cols())
    argument_error("derivatives", "", "must have shape (", (N + 1) * m, ", ", increments.cols(),
                   "), got (", derivatives.rows(), ", ", derivatives.cols(), ")");
}

// A NaN or inf jerk integral means an overflowed coefficient somewhere in that joint (each
// coefficient enters the jerk); its maxima would silently ignore the NaNs.
void require_finite_integrals(const double* jerk_integrals, Eigen::Index n) {
  for (Eigen::Index p = 0; p < n; ++p)
    if (!std::isfinite(jerk_integrals[p]))
      throw Error(concat("the spline of joint ", p, " is not finite (its jerk integral is ",
                         jerk_integrals[p], "): the waypoint increments or the interval lengths ",
                         "dt are too extreme for double precision"));
}

}  // namespace

void SplineSystem::pieces(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                          double* coefficients, double* jerk_integrals, double* hulls,
                          double* lowers) const {
  check_shapes(intervals(), increments, derivatives, order());
  if (!hulls != !lowers) argument_error_in("pieces", "give both hulls and lowers, or neither");
  double* c = coefficients;
  double* J = jerk_integrals;
  switch (degree()) {
    case 3: all_chunks<3>(dt_, increments, derivatives, c, J, hulls, lowers, higher()); break;
    case 5: all_chunks<5>(dt_, increments, derivatives, c, J, hulls, lowers, higher()); break;
    default: all_chunks<7>(dt_, increments, derivatives, c, J, hulls, lowers, higher()); break;
  }
  require_finite_integrals(J, increments.cols());
}

void SplineSystem::scan(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                        double* jerk_integrals, double* hulls, double* lowers) const {
  check_shapes(intervals(), increments, derivatives, order());
  double* J = jerk_integrals;
  switch (degree()) {
    case 3: all_chunks<3>(dt_, increments, derivatives, nullptr, J, hulls, lowers, higher()); break;
    case 5: all_chunks<5>(dt_, increments, derivatives, nullptr, J, hulls, lowers, higher()); break;
    default: all_chunks<7>(dt_, increments, derivatives, nullptr, J, hulls, lowers, higher()); break;
  }
  require_finite_integrals(J, increments.cols());
}

void SplineSystem::segment_coefficients(const RowMatrixXd& increments,
                                        const RowMatrixXd& derivatives, int segment, int joint,
                                        int derivative, double* out) const {
  if (segment < 0 || segment >= intervals())
    argument_error("segment", "", "must be in [0, ", intervals(), "), got ", segment);
  if (joint < 0 || joint >= increments.cols())
    argument_error("joint", "", "must be in [0, ", increments.cols(), "), got ", joint);
  if (derivative < 0 || derivative > 3)
    argument_error("derivative", "", "must be in 0..3, got ", derivative);
  switch (degree()) {
    case 3: return one_segment<3>(dt_, increments, derivatives, segment, joint, derivative, out,
                                       higher());
    case 5: return one_segment<5>(dt_, increments, derivatives, segment, joint, derivative, out,
                                       higher());
    default: return one_segment<7>(dt_, increments, derivatives, segment, joint, derivative, out,
                                       higher());
  }
}

namespace {
template <int K>
void start_taylor(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                  const RowMatrixXd& higher, double h, int p, int d, double* out) {
  constexpr int M = (K - 1) / 2;
  double a[K + 1];
  a[0] = 0.0;
  for (int r = 1; r < K; ++r) a[r] = r <= M ? derivatives(r - 1, p) : higher(r - M - 1, p);
  taylor::remainder<K>(a, increments(0, p), h);
  taylor::bernstein<K>(a, h, d, out);
}
}  // namespace

void SplineSystem::start_coefficients(const RowMatrixXd& increments,
                                      const RowMatrixXd& derivatives, int joint, int derivative,
                                      double* out) const {
  if (!higher()) argument_error_in("start_coefficients", "needs a full start state");
  if (joint < 0 || joint >= increments.cols())
    argument_error("joint", "", "must be in [0, ", increments.cols(), "), got ", joint);
  if (derivative < 1 || derivative > degree())
    argument_error("derivative", "", "must be in 1..", degree(), ", got ", derivative);
  const RowMatrixXd& g = boundary_.start_higher;
  const double h = dt_[0];
  switch (degree()) {
    case 3: return start_taylor<3>(increments, derivatives, g, h, joint, derivative, out);
    case 5: return start_taylor<5>(increments, derivatives, g, h, joint, derivative, out);
    default: return start_taylor<7>(increments, derivatives, g, h, joint, derivative, out);
  }
}

void SplineSystem::maxima(const RowMatrixXd& increments, const RowMatrixXd& derivatives,
                          const double* hulls, const double* lowers, int derivative,
                          const double* limits, MaxAbsResult* results) const {
  check_shapes(intervals(), increments, derivatives, order());
  if (derivative < 1 || derivative > 3)
    argument_error("derivative", "", "must be in 1..3, got ", derivative);
  const int N = intervals(), n = static_cast<int>(increments.cols()), d = derivative;
  const double* hull = hulls + static_cast<std::size_t>(d - 1) * N * n;
  const double* lower = lowers + static_cast<std::size_t>(d - 1) * n;
  switch (degree()) {
    case 3: return maxima_of<3>(d, dt_, increments, derivatives, hull, lower, limits, results,
                                        higher());
    case 5: return maxima_of<5>(d, dt_, increments, derivatives, hull, lower, limits, results,
                                        higher());
    default: return maxima_of<7>(d, dt_, increments, derivatives, hull, lower, limits, results,
                                        higher());
  }
}

}  // namespace timejerk
