// Internal: operations on one row of n contiguous values (one per joint) for the spline's hot
// loops. NJ > 0 fixes n at compile time, so Eigen emits a few SIMD packets instead of a loop;
// NJ = 0 takes n at run time.
#pragma once

#include <Eigen/Core>

namespace timejerk::rows {

template <int NJ>
using Row = Eigen::Array<double, NJ, 1>;

/// y = a x
template <int NJ>
inline void scale(double a, const double* x, double* y, int n) {
  if constexpr (NJ > 0) {
    Eigen::Map<Row<NJ>> out(y);
    out = a * Eigen::Map<const Row<NJ>>(x);
  } else {
    for (int p = 0; p < n; ++p) y[p] = a * x[p];
  }
}

/// y += a x
template <int NJ>
inline void axpy(double a, const double* x, double* y, int n) {
  if constexpr (NJ > 0) {
    Eigen::Map<Row<NJ>> out(y);
    out += a * Eigen::Map<const Row<NJ>>(x);
  } else {
    for (int p = 0; p < n; ++p) y[p] += a * x[p];
  }
}

/// z = a x + b y
template <int NJ>
inline void axby(double a, const double* x, double b, const double* y, double* z, int n) {
  if constexpr (NJ > 0) {
    Eigen::Map<Row<NJ>> out(z);
    out = a * Eigen::Map<const Row<NJ>>(x) + b * Eigen::Map<const Row<NJ>>(y);
  } else {
    for (int p = 0; p < n; ++p) z[p] = a * x[p] + b * y[p];
  }
}

}  // namespace timejerk::rows
