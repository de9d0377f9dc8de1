// The typed options of the particle swarm optimisers (standard PSO, the paper's Algorithm 1, and
// the hybrid PSO with subgroups and breeding of its section III.B). Defaults are the paper's
// Table I where it gives them.
#pragma once

#include "timejerk/optimize/method.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace timejerk {

/// How the swarm starts.
enum class Initialization {
  box,                ///< every particle uniform in [lo, hi] (the paper's).
  box_with_baseline,  ///< as `box`, but particle 0 is the baseline point (needs a baseline).
  around,             ///< particle 0 is the baseline, the others the baseline plus noise of
                      ///< +-around_noise * (hi - lo) per dimension, clamped to the box.
};

/// How constraint violations rank particles in every pbest / subgroup-best / gbest comparison.
enum class ConstraintHandling {
  feasibility_rules,  ///< Deb's rules: feasible beats infeasible; two infeasible compare by
                      ///< violation (ties by fitness); two feasible compare by fitness.
  penalty,            ///< compare fitness + penalty * violation.
};

/// What happens to a coordinate that leaves the box after x <- x + v.
enum class BoundaryHandling {
  clamp,    ///< x_j is set to the bound it crossed and v_j to 0.
  reflect,  ///< x_j is mirrored at the bound it crossed (then clamped, should it cross the
            ///< other one) and v_j changes sign.
};

/// The inertia weight w over the run.
enum class InertiaSchedule {
  constant,  ///< w = inertia in every iteration.
  linear,    ///< w falls linearly from inertia (first update) to inertia_end (last update).
};

/// How the crossover weights p of eq. (10) are drawn for a breeding pair.
enum class CrossoverWeights {
  per_dimension,  ///< one p_j ~ U(0, 1) per dimension (the paper's index on p_i).
  per_pair,       ///< one p ~ U(0, 1) for all dimensions (Lovbjerg et al. 2001).
};

/// Options of ParticleSwarm. Plain data; ParticleSwarm's constructor validates them.
struct SwarmOptions {
  Method method = Method::hpso;  ///< pso or hpso (Method's swarm methods).
  int particles = 100;   ///< swarm size M (Table I: 100), >= 1 (>= 2 for breeding to happen).
  int iterations = 400;  ///< iterations Ger (Table I: 400); each evaluates all M particles.
  double c1 = 1.49445;   ///< cognitive coefficient (Table I), >= 0.
  double c2 = 1.49445;   ///< social coefficient (Table I), >= 0.
  double inertia = 0.8;  ///< inertia w (Table I), >= 0; the start value for a linear schedule.
  double inertia_end = 0.4;  ///< final inertia of InertiaSchedule::linear, >= 0.
  InertiaSchedule inertia_schedule = InertiaSchedule::constant;
  /// Velocity bound as a fraction of the box: |v_j| <= velocity_fraction * (hi_j - lo_j),
  /// in (0, 1]. Initial velocities are uniform in that range (Algorithm 1 with vmin = -vmax).
  double velocity_fraction = 0.2;
  int subgroups = 4;  ///< HPSO: number of subgroups S, in [1, particles]; ignored by PSO.
  double breeding_probability = 0.2;        ///< HPSO: p_b, chance to enter the pool, [0, 1].
  double cross_subgroup_probability = 0.1;  ///< HPSO: chance a mate is sought in another
                                            ///< subgroup instead of the own one, [0, 1].
  CrossoverWeights crossover_weights = CrossoverWeights::per_dimension;  ///< HPSO
  Initialization initialization = Initialization::box_with_baseline;
  double around_noise = 0.1;  ///< `around`: noise amplitude relative to the box width, (0, 1].
  ConstraintHandling constraint_handling = ConstraintHandling::feasibility_rules;
  double penalty = 1e3;  ///< rho of ConstraintHandling::penalty, >= 0 [fitness / violation].
  BoundaryHandling boundary = BoundaryHandling::clamp;
  /// Stop as soon as the best feasible fitness is <= target_fitness (-inf: never).
  double target_fitness = -std::numeric_limits<double>::infinity();
  int threads = 2;         ///< workers evaluating the swarm, the calling thread included, >= 1.
  std::uint64_t seed = 0;  ///< the only source of randomness.
};

/// Throws std::invalid_argument (ValueError) naming the first bad option and its value, e.g.
/// "SwarmOptions.particles must be >= 1, got 0". Checks each field on its own, then the fields
/// that depend on each other (a swarm method; subgroups <= particles for HPSO).
void validate(const SwarmOptions& options);

/// Only the checks of single fields (what a Python setter can check without ordering issues).
void validate_fields(const SwarmOptions& options);

/// Enum names as in C++ and Python ("hpso", "box_with_baseline", ...).
std::string to_string(Initialization value);
std::string to_string(ConstraintHandling value);
std::string to_string(BoundaryHandling value);
std::string to_string(InertiaSchedule value);
std::string to_string(CrossoverWeights value);

}  // namespace timejerk
