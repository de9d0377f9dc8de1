// Internal: the per-thread scratch of TimeJerkObjective, shared by objective.cpp (the value)
// and objective_gradient.cpp (the derivatives of the last evaluation on this thread).
#pragma once

#include "spline/spline_adjoint.hpp"
#include "timejerk/spline/bernstein.hpp"
#include "timejerk/spline/spline_system.hpp"

#include <vector>

namespace timejerk {

// After the first call of a given size, evaluate() does not allocate except for the (n,) result
// vectors.
struct ObjectiveWorkspace {
  SplineSystem system;
  RowMatrixXd derivatives;
  std::vector<double> jerk_integrals, hulls, lowers;
  std::vector<MaxAbsResult> maxima;
  SplineAdjoint adjoint;  // the gradient path only
  std::vector<int> columns;
  std::vector<SegmentPeak> peaks;  // penalized_limits: the located peak of each row
  RowMatrixXd gradients;
};

inline ObjectiveWorkspace& objective_workspace(int degree) {
  thread_local ObjectiveWorkspace ws;
  if (ws.system.degree() != degree) ws.system.set_degree(degree);
  return ws;
}

}  // namespace timejerk
