// Python glue of the particle swarm, shared with bindings that run the swarm on their own
// objective (e.g. timejerk.optimize(task, ...)): the per-iteration callback with Ctrl-C handling
// and the Python objective adapter. Defined in bind_optimize.cpp; bind_plan.cpp runs the planner
// with python_callback.
#pragma once

#include "bind_common.hpp"

#include "timejerk/optimize/swarm.hpp"

namespace timejerk::bindings {

/// The IterationCallback of a Python run: takes the GIL, checks for signals (Ctrl-C raises
/// KeyboardInterrupt out of minimize, within one iteration), then calls `callback(iteration,
/// best, mean)` unless it is None; its result cancels the run when falsy (None continues).
/// `callback` must be None or callable (ValueError otherwise) and outlive the run.
IterationCallback python_callback(const py::handle& callback);

/// A SwarmObjective calling the Python callable `objective(x) -> float | (fitness, violation)`
/// with the GIL taken per call (x is a fresh float64 array (D,)). `objective` must outlive the
/// run; it is not copied (no reference counting happens without the GIL).
SwarmObjective python_objective(const py::handle& objective);

}  // namespace timejerk::bindings
