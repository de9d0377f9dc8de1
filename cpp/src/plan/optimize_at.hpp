// The planner's single plan of a task as it is (no tolerance search over N, no corner rounds),
// shared by optimize() and the corner rounds (corner_rounding.cpp).
#pragma once

#include "timejerk/plan/planner.hpp"

namespace timejerk::detail {

/// `task` planned with `options` at its own knots (see optimize()).
Result optimize_at(const Task& task, const PlanOptions& options,
                   const IterationCallback& callback);

}  // namespace timejerk::detail
