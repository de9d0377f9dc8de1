// Internal: the best-first branch and bound behind certified_max_abs, shared by bernstein.cpp
// and the objective's hot path. Boxes are sub-intervals of candidate segments in Bernstein form;
// a candidate's coefficients are fetched only when its box is first popped, so candidates that
// a better value found meanwhile rules out cost nothing.
#pragma once

#include "timejerk/spline/bernstein.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace timejerk::bb {

template <int NC>
struct Box {
  double upper;  // bound on the box including the rounding margin
  int depth;     // subdivision depth; -1: a candidate whose coefficients are not fetched yet
  int source;    // the candidate's index
  double c[NC];
};

// Heap order (a functor, so that the heap operations inline it).
struct ByUpper {
  template <typename B>
  bool operator()(const B& x, const B& y) const {
    return x.upper < y.upper;
  }
};

template <int NC>
double hull_bound(const double* c) {
  double m = std::abs(c[0]);
  for (int i = 1; i < NC; ++i) m = std::max(m, std::abs(c[i]));
  return m * (1.0 + kBernsteinRoundingMargin);
}

// de Casteljau subdivision at s: `left` on [0, s], `right` on [s, 1], both on [0, 1].
template <int NC>
void split(const double* c, double s, double* left, double* right) {
  const double r = 1.0 - s;
  double work[NC];
  for (int i = 0; i < NC; ++i) work[i] = c[i];
  for (int level = NC - 1;; --level) {
    left[NC - 1 - level] = work[0];
    right[level] = work[level];
    if (level == 0) break;
    for (int i = 0; i < level; ++i) work[i] = r * work[i] + s * work[i + 1];
  }
}

// Where to split a box: at the local maximiser of |p| when Newton's method on p' = 0 (started
// at the largest control point) finds one well inside the box, else at 1/2. Splitting at the
// maximiser makes it an end of both children, whose hulls then hug the value there (the next
// control point differs by p' * w / n, and p' = 0): the bound converges in one or two splits
// instead of about two per factor 4 of plain bisection. Any split point keeps the bound certified.
template <int NC>
double split_point(const double* c) {
  if constexpr (NC < 3) {
    return 0.5;
  } else {
    int top = 0;
    for (int i = 1; i < NC; ++i)
      if (std::abs(c[i]) > std::abs(c[top])) top = i;
    if (top == 0 || top == NC - 1) return 0.5;  // the hull peak is at an end: bisect
    const double sign = c[top] >= 0.0 ? 1.0 : -1.0;
    double s = static_cast<double>(top) / (NC - 1);
    for (int it = 0; it < 3; ++it) {
      // de Casteljau down to three points b gives p' ~ (a1 - a0) and p'' ~ (b2 - 2 b1 + b0),
      // a = the next level; p'/p'' = (a1 - a0) / ((n - 1)(b2 - 2 b1 + b0)), n = NC - 1.
      const double r = 1.0 - s;
      double w[NC];
      for (int i = 0; i < NC; ++i) w[i] = c[i];
      for (int level = NC - 1; level > 2; --level)
        for (int i = 0; i < level; ++i) w[i] = r * w[i] + s * w[i + 1];
      const double curvature = w[2] - 2.0 * w[1] + w[0];
      if (!(sign * curvature < 0.0)) return 0.5;  // not a maximum of |p| here
      const double slope = (r * w[1] + s * w[2]) - (r * w[0] + s * w[1]);
      const double step = slope / ((NC - 2) * curvature);
      s -= step;
      if (!(s > 1.0 / 64 && s < 63.0 / 64)) return 0.5;
      if (std::abs(step) < 1e-3) break;  // the split point is then accurate to ~1e-6
    }
    return s;
  }
}

// p is monotone on [0, 1] when the Bernstein coefficients of p' (the differences of c) do not
// change sign; then max |p| = max(|c_0|, |c_n|) exactly, with no hull overshoot. This resolves
// the segments whose maximum is at an end, and both children of a split at an interior
// maximiser, without further subdivision.
template <int NC>
bool monotone(const double* c) {
  bool up = true, down = true;
  for (int i = 0; i + 1 < NC; ++i) {
    const double d = c[i + 1] - c[i];
    up = up && d >= 0.0;
    down = down && d <= 0.0;
  }
  return up || down;
}

/// Certified max |p| over `count` candidate polynomials of NC coefficients: hulls[k] is an upper
/// bound of |p| on candidate k (without the margin), `lower` a value attained by |p| that also
/// bounds everything outside the candidates, fetch(k, c) writes candidate k's coefficients.
/// Deterministic: the result depends only on the inputs.
template <int NC, typename Fetch>
MaxAbsResult branch_and_bound(int count, const double* hulls, Fetch&& fetch, double lower,
                              double limit, const MaxAbsOptions& options) {
  thread_local std::vector<Box<NC>> heap;  // reused: no allocation in steady state
  heap.clear();
  for (int k = 0; k < count; ++k) {
    Box<NC> box;
    box.upper = hulls[k] * (1.0 + kBernsteinRoundingMargin);
    box.depth = -1;
    box.source = k;
    heap.push_back(box);
  }
  std::make_heap(heap.begin(), heap.end(), ByUpper{});
  MaxAbsResult result;
  const bool has_limit = std::isfinite(limit);
  const double tol = options.relative_tolerance;
  double frozen = 0.0;  // bounds of boxes at the depth cap
  double bound = 0.0;
  for (;;) {
    const double top = heap.empty() ? 0.0 : heap.front().upper;
    bound = std::max({top, frozen, lower * (1.0 + kBernsteinRoundingMargin)});
    result.converged = bound <= lower * (1.0 + tol) + options.absolute_tolerance;
    result.decided = !has_limit || bound <= limit || lower > limit;
    if ((result.converged && result.decided) || heap.empty() ||
        result.splits >= options.max_splits)
      break;
    std::pop_heap(heap.begin(), heap.end(), ByUpper{});
    Box<NC> box = heap.back();
    heap.pop_back();
    if (box.upper <= lower) continue;  // stale: superseded by a later lower bound
    if (box.depth < 0) {
      fetch(box.source, box.c);
      box.depth = 0;
      if (monotone<NC>(box.c)) {  // resolved: its maximum is an end value
        lower = std::max({lower, std::abs(box.c[0]), std::abs(box.c[NC - 1])});
        continue;
      }
    }
    if (box.depth >= options.max_depth) {
      frozen = std::max(frozen, box.upper);
      continue;
    }
    Box<NC> left{0.0, box.depth + 1, box.source, {}};
    Box<NC> right{0.0, box.depth + 1, box.source, {}};
    split<NC>(box.c, split_point<NC>(box.c), left.c, right.c);
    ++result.splits;
    lower = std::max(lower, std::abs(left.c[NC - 1]));  // the value at the split point
    for (Box<NC>* child : {&left, &right}) {
      if (monotone<NC>(child->c)) {  // resolved (its end values are the split value and a box end)
        lower = std::max({lower, std::abs(child->c[0]), std::abs(child->c[NC - 1])});
        continue;
      }
      child->upper = hull_bound<NC>(child->c);
      if (child->upper > lower) {
        heap.push_back(*child);
        std::push_heap(heap.begin(), heap.end(), ByUpper{});
      }
    }
  }
  result.bound = bound;
  result.lower = lower;
  return result;
}

/// branch_and_bound with the coefficient count chosen at run time (1..kBernsteinStride).
template <typename Fetch>
MaxAbsResult branch_and_bound(int n_coef, int count, const double* hulls, Fetch&& fetch,
                              double lower, double limit, const MaxAbsOptions& options) {
  switch (n_coef) {
    case 1: return branch_and_bound<1>(count, hulls, fetch, lower, limit, options);
    case 2: return branch_and_bound<2>(count, hulls, fetch, lower, limit, options);
    case 3: return branch_and_bound<3>(count, hulls, fetch, lower, limit, options);
    case 4: return branch_and_bound<4>(count, hulls, fetch, lower, limit, options);
    case 5: return branch_and_bound<5>(count, hulls, fetch, lower, limit, options);
    case 6: return branch_and_bound<6>(count, hulls, fetch, lower, limit, options);
    case 7: return branch_and_bound<7>(count, hulls, fetch, lower, limit, options);
    default: return branch_and_bound<8>(count, hulls, fetch, lower, limit, options);
  }
}

}  // namespace timejerk::bb
