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
  // The waypoint increments of the last solve: the objective's own, or with a full start state
  // (SplineBoundary::start_higher) `free_increments`, its free knots solved.
  const RowMatrixXd* increments = nullptr;
  RowMatrixXd free_increments;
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

// The waypoints of the last solve on this thread: `given` (the objective's), with a full start
// state its free knots 1..m at their solved positions (a copy in `out`).
inline const Eigen::MatrixXd& solved_waypoints(const Eigen::MatrixXd& given, int free_knots,
                                               const ObjectiveWorkspace& ws,
                                               Eigen::MatrixXd& out) {
  if (free_knots == 0) return given;
  out = given;
  for (int j = 0; j < free_knots; ++j) out.row(j + 1) = out.row(j) + ws.increments->row(j);
  return out;
}

inline ObjectiveWorkspace& objective_workspace(int degree) {
  thread_local ObjectiveWorkspace ws;
  if (ws.system.degree() != degree) ws.system.set_degree(degree);
  return ws;
}

}  // namespace timejerk
