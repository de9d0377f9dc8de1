// The planning method: one enum for the planner (optimize) and for the particle swarm, which
// runs the swarm methods among them. A new engine adds its value here (after hpso, so that the
// existing values keep their numbers), raises kMethodCount, names it in to_string (method.cpp)
// and in the Python enum (bind_optimizer.cpp), and dispatches on it in optimize (planner.cpp).
#pragma once

#include <string>

namespace timejerk {

/// How a task is planned (PlanOptions::method) and, for the swarm methods, which swarm runs
/// (SwarmOptions::method, where only pso and hpso are valid).
enum class Method {
  uniform,  ///< no search: the uniform dt (the paper's "Uniform" row); not a swarm method.
  pso,      ///< standard PSO (the paper's Algorithm 1): one swarm, global best.
  hpso,     ///< hybrid PSO: subgroups with their own best (eq. 7) plus breeding (eq. 9, 10).
  // Beyond the paper: the gradient planner (sqp.hpp).
  sqp,       ///< SQP (NLopt) with exact adjoint gradients from the uniform dt (or a start).
  hpso_sqp,  ///< HPSO at the given budget, then SQP from its best ("hpso+sqp" in task files).
  /// Reported, not asked for: time alone by the default SQP of a joint path whose corners all
  /// rest, timed by its knots (each straight stretch near its 1-DoF time optimum; no optimiser
  /// runs, the SQP would only move it away from there: corner_rounding.hpp, plan_layout).
  /// PlanOptions and SwarmOptions refuse it.
  knots,
};

/// Number of Method values (for validation of values cast from integers).
inline constexpr int kMethodCount = 6;

/// Whether optimize() runs the SQP (sqp, hpso_sqp).
constexpr bool is_sqp_method(Method method) {
  return method == Method::sqp || method == Method::hpso_sqp;
}

/// Whether ParticleSwarm runs `method` (pso, hpso).
constexpr bool is_swarm_method(Method method) {
  return method == Method::pso || method == Method::hpso;
}

/// "uniform", "pso", "hpso", "sqp", "hpso_sqp", "knots" (the names in C++ and Python; task
/// files also accept "hpso+sqp").
std::string to_string(Method value);

}  // namespace timejerk
