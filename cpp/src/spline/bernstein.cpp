#include "timejerk/spline/bernstein.hpp"

#include "branch_bound.hpp"
#include "timejerk/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double out = 1.0;
  for (int i = 1; i <= k; ++i) out = out * (n - k + i) / i;
  return std::round(out);
}

Eigen::MatrixXd bernstein_gram(int degree) {
  if (degree < 0) argument_error("degree", "", "must be >= 0, got ", degree);
  const int n = degree;
  Eigen::MatrixXd gram(n + 1, n + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      gram(i, j) = binomial(n, i) * binomial(n, j) / ((2 * n + 1) * binomial(2 * n, i + j));
  return gram;
}

double bernstein_value(const double* coefficients, int n_coef, double s) {
  double work[kBernsteinStride];
  std::copy(coefficients, coefficients + n_coef, work);
  const double r = 1.0 - s;
  for (int level = n_coef - 1; level > 0; --level)
    for (int i = 0; i < level; ++i) work[i] = r * work[i] + s * work[i + 1];
  return work[0];
}

void bernstein_split(const double* coefficients, int n_coef, double* left, double* right) {
  double work[kBernsteinStride];
  std::copy(coefficients, coefficients + n_coef, work);
  for (int level = n_coef - 1;; --level) {
    left[n_coef - 1 - level] = work[0];
    right[level] = work[level];
    if (level == 0) break;
    for (int i = 0; i < level; ++i) work[i] = 0.5 * (work[i] + work[i + 1]);
  }
}

namespace {

// Coefficient (j, i, p) of a packed set of piecewise polynomials sits at
// base[j * seg_stride + i * columns + p].
struct Layout {
  const double* base;
  std::ptrdiff_t seg_stride;
  int columns;
  int segments;
};

// Per-thread scratch, reused across calls: no allocation in steady state.
struct Scratch {
  std::vector<double> upper, lower;  // hull bound per (segment, column); best value per column
  std::vector<int> candidates;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Branch and bound for column p over the candidate segments (bound > lower).
template <int NC>
MaxAbsResult refine(const Layout& L, int p, const int* candidates, int count, const double* hull,
                    double lower, double limit, const MaxAbsOptions& options) {
  thread_local std::vector<double> hulls;
  hulls.resize(count);
  for (int k = 0; k < count; ++k)
    hulls[k] = hull[static_cast<std::size_t>(candidates ? candidates[k] : k) * L.columns + p];
  const auto fetch = [&](int k, double* c) {
    const double* src = L.base + (candidates ? candidates[k] : k) * L.seg_stride + p;
    for (int i = 0; i < NC; ++i) c[i] = src[i * L.columns];
  };
  return bb::branch_and_bound<NC>(count, hulls.data(), fetch, lower, limit, options);
}

// NJ > 0: the column count at compile time (the scan's column loops unroll).
template <int NC, int NJ>
void search(const Layout& L, const double* limits, MaxAbsResult* results,
            const MaxAbsOptions& options) {
  Scratch& w = scratch();
  const int C = NJ > 0 ? NJ : L.columns;
  // One pass over every coefficient, vectorised across the columns: hull bounds and the exact
  // end values.
  w.upper.resize(static_cast<std::size_t>(L.segments) * C);
  w.lower.assign(C, 0.0);
  double* lower = w.lower.data();
  for (int j = 0; j < L.segments; ++j) {
    const double* c = L.base + j * L.seg_stride;
    double* u = w.upper.data() + static_cast<std::size_t>(j) * C;
    for (int p = 0; p < C; ++p) u[p] = std::abs(c[p]);
    for (int i = 1; i < NC; ++i)
      for (int p = 0; p < C; ++p) u[p] = std::max(u[p], std::abs(c[i * C + p]));
    for (int p = 0; p < C; ++p)
      lower[p] = std::max(lower[p], std::max(std::abs(c[p]), std::abs(c[(NC - 1) * C + p])));
  }
  const double* hull = w.upper.data();
  w.candidates.resize(L.segments);
  constexpr double grow = 1.0 + kBernsteinRoundingMargin;
  for (int p = 0; p < C; ++p) {
    int count = 0;
    for (int j = 0; j < L.segments; ++j)
      if (hull[static_cast<std::size_t>(j) * C + p] * grow > lower[p]) w.candidates[count++] = j;
    const double limit = limits ? limits[p] : std::numeric_limits<double>::infinity();
    results[p] = refine<NC>(L, p, w.candidates.data(), count, hull, lower[p], limit, options);
  }
}

void check(int segments, int n_coef, const MaxAbsOptions& options) {
  if (segments < 0) argument_error("segments", "", "must be >= 0, got ", segments);
  if (n_coef < 1 || n_coef > kBernsteinStride)
    argument_error("n_coef", "", "must be in 1..", kBernsteinStride, ", got ", n_coef);
  if (!(options.relative_tolerance > 0.0))
    argument_error("relative_tolerance", "", "must be > 0, got ", options.relative_tolerance);
}

void dispatch(int n_coef, const Layout& L, const double* limits, MaxAbsResult* results,
              const MaxAbsOptions& options) {
  if (L.columns == 6) {  // the common arm
    switch (n_coef) {
      case 1: return search<1, 6>(L, limits, results, options);
      case 2: return search<2, 6>(L, limits, results, options);
      case 3: return search<3, 6>(L, limits, results, options);
      case 4: return search<4, 6>(L, limits, results, options);
      case 5: return search<5, 6>(L, limits, results, options);
      case 6: return search<6, 6>(L, limits, results, options);
      case 7: return search<7, 6>(L, limits, results, options);
      default: return search<8, 6>(L, limits, results, options);
    }
  }
  switch (n_coef) {
    case 1: return search<1, 0>(L, limits, results, options);
    case 2: return search<2, 0>(L, limits, results, options);
    case 3: return search<3, 0>(L, limits, results, options);
    case 4: return search<4, 0>(L, limits, results, options);
    case 5: return search<5, 0>(L, limits, results, options);
    case 6: return search<6, 0>(L, limits, results, options);
    case 7: return search<7, 0>(L, limits, results, options);
    default: return search<8, 0>(L, limits, results, options);
  }
}

}  // namespace

MaxAbsResult certified_max_abs(const double* coefficients, std::ptrdiff_t stride, int segments,
                               int n_coef, double limit, const MaxAbsOptions& options) {
  check(segments, n_coef, options);
  if (segments > 1 && stride < n_coef)
    argument_error("stride", "", "must be >= n_coef = ", n_coef, ", got ", stride);
  if (std::isnan(limit)) argument_error("limit", "", "must not be nan");
  MaxAbsResult result;
  dispatch(n_coef, Layout{coefficients, stride, 1, segments}, &limit, &result, options);
  return result;
}

MaxAbsResult refine_max_abs(const double* coefficients, const double* hulls, int count,
                            int n_coef, double lower, double limit,
                            const MaxAbsOptions& options) {
  check(count, n_coef, options);
  if (std::isnan(limit)) argument_error("limit", "", "must not be nan");
  if (!(lower >= 0.0)) argument_error("lower", "", "must be >= 0, got ", lower);
  const auto fetch = [&](int k, double* c) {
    std::copy(coefficients + k * kBernsteinStride, coefficients + k * kBernsteinStride + n_coef, c);
  };
  return bb::branch_and_bound(n_coef, count, hulls, fetch, lower, limit, options);
}

void certified_max_abs(const double* coefficients, int segments, int n_coef, int columns,
                       const double* limits, MaxAbsResult* results,
                       const MaxAbsOptions& options) {
  check(segments, n_coef, options);
  if (columns < 1) argument_error("columns", "", "must be >= 1, got ", columns);
  if (limits)
    for (int p = 0; p < columns; ++p)
      if (std::isnan(limits[p])) argument_error("limits", concat("[", p, "]"), "must not be nan");
  const Layout L{coefficients, static_cast<std::ptrdiff_t>(kBernsteinStride) * columns, columns,
                 segments};
  dispatch(n_coef, L, limits, results, options);
}

}  // namespace timejerk
