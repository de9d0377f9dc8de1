// ParticleSwarm: standard PSO (the paper's Algorithm 1) and the hybrid PSO with subgroups and
// breeding (section III.B, eq. 7-10) over a box, with constraint handling, evaluated on a fixed
// pool of threads, deterministic for a seed whatever the thread count.
//
// One iteration (Algorithm 1's order; `iterations` of them, so M * iterations evaluations):
//  1. evaluate all M particles (in parallel);
//  2. update each pbest, then each subgroup best (HPSO; qBest of eq. 7) in particle order, then
//     the global best (the best subgroup best); append to history / mean_history;
//  3. call the callback (false cancels; when the target is reached it is still called, and the
//     status is target_reached); stop after the last iteration;
//  4. v <- w v + c1 r1 (pbest - x) + c2 r2 (best - x), r1, r2 ~ U(0, 1) per dimension, where
//     best is gbest (PSO) or the particle's subgroup best (HPSO). We keep the inertia w of
//     Algorithm 1 in HPSO too: eq. (7) omits it, i.e. w = 1, with which the swarm does not
//     converge (it only stays bounded by the velocity bound), and Table I gives w = 0.8 for
//     HPSO as well. Then |v_j| <= vmax_j = velocity_fraction (hi_j - lo_j); x <- x + v;
//     positions kept in the box (BoundaryHandling);
//  5. HPSO: breeding (breeding.hpp): pairs are drawn, eq. (9) and (10) replace both parents by
//     their children in place (same subgroup slots, so the population size is constant). A child's
//     personal best is reset to its own position, as in Lovbjerg et al. 2001: its pbest becomes
//     whatever it scores at the next evaluation (subgroup and global bests are kept, so nothing
//     found is lost). Child velocities are not clamped here (eq. 9 keeps the parents' norms);
//     they enter the next update through w v, whose result is clamped.
// Subgroups are contiguous blocks of particle indices: particle i is in subgroup
// floor(i * S / M), so sizes differ by at most one.
//
// Randomness: one Random(seed) stream drawn only on the calling thread, in a fixed order:
// positions (particle by particle, dimension by dimension), then velocities, likewise; then per
// iteration that moves, r1, r2 interleaved per (particle, dimension) (drawn while the workers
// evaluate, as they do not depend on the values), then breeding (draw_breeding_pairs, then the
// crossover weights of each pair in pair order). Objective values are written to per-particle
// slots and reduced in index order, so results are bit-identical for any thread count.
#pragma once

#include "timejerk/optimize/swarm_options.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace timejerk {

/// An objective value: fitness to minimise and a constraint violation (>= 0, 0 == feasible).
/// Non-numbers rank last: a NaN fitness counts as +inf, a NaN violation as +inf.
struct PointValue {
  PointValue(double fitness_ = 0.0, double violation_ = 0.0)  // NOLINT: implicit from a fitness
      : fitness(fitness_), violation(violation_) {}
  double fitness;
  double violation;
  bool feasible() const { return violation == 0.0; }
};

/// The objective: x (D,) -> value. Called concurrently from `threads` threads (it must be
/// thread-safe, or use the factory overload of minimize). It may throw; the exception reaches
/// the caller of minimize.
using SwarmObjective = std::function<PointValue(const Eigen::Ref<const Eigen::VectorXd>& x)>;

/// Makes one SwarmObjective per worker thread (for objectives holding non-thread-safe state,
/// e.g. KDL solvers). Called `threads` times on the calling thread before the first evaluation;
/// objective k is only ever called from worker k.
using SwarmObjectiveFactory = std::function<SwarmObjective()>;

/// Per-iteration callback, on the calling thread: (iteration (0-based index into history),
/// best fitness so far, mean fitness of the swarm this iteration). Return false to cancel.
using IterationCallback = std::function<bool(int iteration, double best_fitness,
                                             double mean_fitness)>;

enum class SwarmStatus {
  max_iterations,  ///< all `iterations` ran.
  target_reached,  ///< the best feasible fitness reached target_fitness.
  cancelled,       ///< the callback returned false.
};

std::string to_string(SwarmStatus value);

/// The outcome of a run. The best point is the best by the constraint handling rule; should
/// that be infeasible (possible with ConstraintHandling::penalty) while a feasible point was
/// evaluated, it is the best feasible point evaluated instead.
struct SwarmResult {
  Eigen::VectorXd x;       ///< the best point (D,)
  double fitness = 0.0;    ///< its fitness
  double violation = 0.0;  ///< its violation (0 when feasible)
  bool feasible = false;
  SwarmStatus status = SwarmStatus::max_iterations;
  int iterations = 0;      ///< iterations run (history.size())
  long evaluations = 0;    ///< objective evaluations (particles * iterations)
  double wall_time = 0.0;  ///< [s] of minimize
  std::vector<double> history;       ///< fitness of the best point after each iteration
  std::vector<double> mean_history;  ///< mean fitness of the swarm in each iteration
  std::uint64_t seed = 0;
};

/// Is `a` strictly better than `b` under `handling` (penalty: compare f + penalty * violation)?
bool is_better(const PointValue& a, const PointValue& b, ConstraintHandling handling,
               double penalty);

/// The optimiser. Stateless between runs: minimize is const and may run concurrently.
class ParticleSwarm {
 public:
  /// Validates the options (ValueError naming the option and value).
  explicit ParticleSwarm(SwarmOptions options = {});

  /// Minimises f over the box [lo, hi] (lo < hi per dimension, finite, same size D >= 1;
  /// ValueError naming lo / hi otherwise). `baseline` (D,), inside the box, is required by
  /// Initialization::box_with_baseline and ::around and ignored by ::box.
  SwarmResult minimize(const SwarmObjective& f, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi,
                       const std::optional<Eigen::VectorXd>& baseline = std::nullopt,
                       const IterationCallback& callback = {}) const;

  /// As above with one objective per worker thread, made by `make_objective`.
  SwarmResult minimize(const SwarmObjectiveFactory& make_objective, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi,
                       const std::optional<Eigen::VectorXd>& baseline = std::nullopt,
                       const IterationCallback& callback = {}) const;

  const SwarmOptions& options() const { return options_; }

 private:
  SwarmResult run(const std::vector<const SwarmObjective*>& objectives, const Eigen::VectorXd& lo,
                  const Eigen::VectorXd& hi, const std::optional<Eigen::VectorXd>& baseline,
                  const IterationCallback& callback) const;

  SwarmOptions options_;
};

}  // namespace timejerk
