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
  // The objective whose spline at prepared_dt `system` and `adjoint` hold (set by
  // limit_constraints and penalized_limits, cleared by every new solve): a constraint evaluated
  // next at the same dt on this thread shares it instead of solving again.
  const void* prepared = nullptr;
  Eigen::MatrixXd prepared_waypoints;  // its waypoints then (an address can be reused)
};

inline ObjectiveWorkspace& objective_workspace(int degree) {
  thread_local ObjectiveWorkspace ws;
  if (ws.system.degree() != degree) ws.system.set_degree(degree);
  return ws;
}

}  // namespace timejerk
