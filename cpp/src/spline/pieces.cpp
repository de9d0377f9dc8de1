#include "timejerk/spline/pieces.hpp"

#include "timejerk/common/errors.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>

namespace timejerk {
namespace {

void check(int count, int n_coef, const int* groups, int group_count) {
  if (count < 0) argument_error("pieces", "", "must have >= 0 rows, got ", count);
  if (n_coef < 1 || n_coef > kBernsteinStride)
    argument_error("pieces", "", "must have 1..", kBernsteinStride, " columns (degree 0..",
                   kMaxBernsteinDegree, "), got ", n_coef);
  if (group_count < 0) argument_error("group_count", "", "must be >= 0, got ", group_count);
  if (groups) {
    for (int k = 0; k < count; ++k)
      if (groups[k] < 0 || groups[k] >= group_count)
        argument_error("groups", concat("[", k, "]"), "must be in [0, ", group_count, "), got ",
                       groups[k]);
  } else if (group_count != count) {
    argument_error("group_count", "", "must equal the piece count ", count,
                   " without groups, got ", group_count);
  }
}

// The pieces of each group, contiguous (stride n_coef): first[g]..first[g + 1] in `packed`.
struct Packed {
  std::vector<double> coefficients;
  std::vector<int> first;
};

Packed pack(const double* pieces, int count, int n_coef, const int* groups, int group_count) {
  Packed out;
  out.first.assign(group_count + 1, 0);
  for (int k = 0; k < count; ++k) ++out.first[groups[k] + 1];
  for (int g = 0; g < group_count; ++g) out.first[g + 1] += out.first[g];
  std::vector<int> next(out.first.begin(), out.first.end() - 1);
  out.coefficients.resize(static_cast<std::size_t>(count) * n_coef);
  for (int k = 0; k < count; ++k)  // stable: the pieces keep their order within a group
    std::copy(pieces + static_cast<std::size_t>(k) * n_coef,
              pieces + static_cast<std::size_t>(k + 1) * n_coef,
              out.coefficients.data() + static_cast<std::size_t>(next[groups[k]]++) * n_coef);
  return out;
}

// The range of the `segments` contiguous pieces at c: max |p - lo| + lo and hi - max |hi - p|.
RangeResult range_of(const double* c, int segments, int n_coef, const MaxAbsOptions& options,
                     std::vector<double>& shifted) {
  RangeResult out;
  if (segments == 0) {
    out.lowest = out.lowest_attained = std::numeric_limits<double>::infinity();
    out.highest = out.highest_attained = -std::numeric_limits<double>::infinity();
    return out;
  }
  const std::size_t size = static_cast<std::size_t>(segments) * n_coef;
  const auto [lo_it, hi_it] = std::minmax_element(c, c + size);
  const double lo = *lo_it, hi = *hi_it;
  constexpr double inf = std::numeric_limits<double>::infinity();
  shifted.resize(size);
  // p - lo >= 0 (the hull): its max |.| is its max; the subtraction rounds relative to p - lo.
  for (std::size_t i = 0; i < size; ++i) shifted[i] = c[i] - lo;
  const MaxAbsResult up = certified_max_abs(shifted.data(), n_coef, segments, n_coef, inf, options);
  for (std::size_t i = 0; i < size; ++i) shifted[i] = hi - c[i];
  const MaxAbsResult down =
      certified_max_abs(shifted.data(), n_coef, segments, n_coef, inf, options);
  out.highest = std::nextafter(lo + up.bound, inf);  // one rounding of the sum: one ulp out
  out.lowest = std::nextafter(hi - down.bound, -inf);
  out.highest_attained = std::min(lo + up.lower, out.highest);
  out.lowest_attained = std::max(hi - down.lower, out.lowest);
  out.converged = up.converged && down.converged;
  return out;
}

// H (d+1, d+1), d = 2m+1: b = H [p(0), p'(0), ..., p^(m)(0), p(1), ..., p^(m)(1)] (d/ds).
const Eigen::MatrixXd& hermite_matrix(int m) {
  static std::array<Eigen::MatrixXd, 4> cache;
  static std::once_flag once;
  std::call_once(once, [] {
    for (int mm = 0; mm < 4; ++mm) {
      const int d = 2 * mm + 1;
      // Row r at s = 0: d!/(d-r)! times the r-th forward difference of b_0; at s = 1 the same
      // of b_{d-r..d}.
      Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(d + 1, d + 1);
      for (int end = 0; end < 2; ++end)
        for (int r = 0; r <= mm; ++r) {
          double scale = 1.0;
          for (int i = 0; i < r; ++i) scale *= d - i;
          for (int k = 0; k <= r; ++k) {
            const double c = scale * binomial(r, k) * ((r - k) % 2 ? -1.0 : 1.0);
            rows(end * (mm + 1) + r, end == 0 ? k : d - r + k) += c;
          }
        }
      cache[mm] = rows.inverse();
    }
  });
  return cache[m];
}

}  // namespace

MaxAbsOptions certified_options() {
  MaxAbsOptions o;
  o.relative_tolerance = kCertifiedRelativeTolerance;
  o.absolute_tolerance = kCertifiedAbsoluteTolerance;
  return o;
}

std::vector<MaxAbsResult> certified_max_abs(const double* pieces, int count, int n_coef,
                                            const int* groups, int group_count,
                                            const MaxAbsOptions& options) {
  check(count, n_coef, groups, group_count);
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<MaxAbsResult> out(group_count);
  if (!groups) {
    for (int k = 0; k < count; ++k)
      out[k] = certified_max_abs(pieces + static_cast<std::size_t>(k) * n_coef, n_coef, 1, n_coef,
                                 inf, options);
    return out;
  }
  const Packed p = pack(pieces, count, n_coef, groups, group_count);
  for (int g = 0; g < group_count; ++g)
    out[g] = certified_max_abs(
        p.coefficients.data() + static_cast<std::size_t>(p.first[g]) * n_coef, n_coef,
        p.first[g + 1] - p.first[g], n_coef, inf, options);
  return out;
}

std::vector<RangeResult> certified_range(const double* pieces, int count, int n_coef,
                                         const int* groups, int group_count,
                                         const MaxAbsOptions& options) {
  check(count, n_coef, groups, group_count);
  std::vector<RangeResult> out(group_count);
  std::vector<double> shifted;
  if (!groups) {
    for (int k = 0; k < count; ++k)
      out[k] = range_of(pieces + static_cast<std::size_t>(k) * n_coef, 1, n_coef, options, shifted);
    return out;
  }
  const Packed p = pack(pieces, count, n_coef, groups, group_count);
  for (int g = 0; g < group_count; ++g)
    out[g] = range_of(p.coefficients.data() + static_cast<std::size_t>(p.first[g]) * n_coef,
                      p.first[g + 1] - p.first[g], n_coef, options, shifted);
  return out;
}

Eigen::MatrixXd hermite_bernstein(const Eigen::Ref<const Eigen::VectorXd>& h,
                                  const Eigen::Ref<const Eigen::MatrixXd>& start,
                                  const Eigen::Ref<const Eigen::MatrixXd>& end) {
  const Eigen::Index P = h.size();
  if (start.rows() != P || end.rows() != P || start.cols() != end.cols())
    argument_error("start", "", "and end must both be (", P, ", m+1) like h (", P, ",), got (",
                   start.rows(), ", ", start.cols(), ") and (", end.rows(), ", ", end.cols(), ")");
  const int m = static_cast<int>(start.cols()) - 1;
  if (m < 0 || m > 3)
    argument_error("start", "", "must have 1..4 columns (derivatives 0..m, degree 2m+1 <= 7), got ",
                   start.cols());
  for (Eigen::Index k = 0; k < P; ++k)
    if (!(std::isfinite(h[k]) && h[k] > 0.0))
      argument_error("h", concat("[", k, "]"), "must be finite and > 0, got ", h[k]);
  const Eigen::MatrixXd& H = hermite_matrix(m);
  Eigen::MatrixXd data(P, 2 * m + 2);
  for (Eigen::Index k = 0; k < P; ++k) {
    double power = 1.0;  // d^r/ds^r = h^r d^r/dt^r
    for (int r = 0; r <= m; ++r, power *= h[k]) {
      data(k, r) = start(k, r) * power;
      data(k, m + 1 + r) = end(k, r) * power;
    }
  }
  return data * H.transpose();
}

}  // namespace timejerk

// One tolerance: the planner's spline maxima (MaxAbsOptions' default) and the kernel's agree.
static_assert(timejerk::MaxAbsOptions{}.relative_tolerance ==
              timejerk::kCertifiedRelativeTolerance);
