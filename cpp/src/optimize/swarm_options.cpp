#include "timejerk/optimize/swarm_options.hpp"

#include "timejerk/common/errors.hpp"
#include "common/thread_pool.hpp"

#include <cmath>

namespace timejerk {
namespace {

// "SwarmOptions.particles must be >= 1, got 0": argument "particles" in context "SwarmOptions.".
template <typename... Parts>
[[noreturn]] void option_error(const char* name, const Parts&... reason) {
  throw ArgumentError("SwarmOptions.", name, "", concat(reason...));
}

void require_at_least(int value, int low, const char* name) {
  if (value < low) option_error(name, "must be >= ", low, ", got ", value);
}

void require_nonnegative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0)
    option_error(name, "must be finite and >= 0, got ", value);
}

void require_probability(double value, const char* name) {
  if (!(value >= 0.0 && value <= 1.0))
    option_error(name, "must be in [0, 1], got ", value);
}

void require_fraction(double value, const char* name) {
  if (!(value > 0.0 && value <= 1.0))
    option_error(name, "must be in (0, 1], got ", value);
}

// An enum holding a value outside its enumerators (possible from C++ by a cast).
template <typename Enum>
void require_enum(Enum value, int count, const char* name) {
  const int v = static_cast<int>(value);
  if (v < 0 || v >= count)
    option_error(name, "is not a valid enumerator, got ", v);
}

}  // namespace

void validate_fields(const SwarmOptions& o) {
  require_enum(o.method, kMethodCount, "method");
  require_at_least(o.particles, 1, "particles");
  require_at_least(o.iterations, 1, "iterations");
  require_nonnegative(o.c1, "c1");
  require_nonnegative(o.c2, "c2");
  require_nonnegative(o.inertia, "inertia");
  require_nonnegative(o.inertia_end, "inertia_end");
  require_enum(o.inertia_schedule, 2, "inertia_schedule");
  require_fraction(o.velocity_fraction, "velocity_fraction");
  require_at_least(o.subgroups, 1, "subgroups");
  require_probability(o.breeding_probability, "breeding_probability");
  require_probability(o.cross_subgroup_probability, "cross_subgroup_probability");
  require_enum(o.crossover_weights, 2, "crossover_weights");
  require_enum(o.initialization, 3, "initialization");
  require_fraction(o.around_noise, "around_noise");
  require_enum(o.constraint_handling, 2, "constraint_handling");
  require_nonnegative(o.penalty, "penalty");
  require_enum(o.boundary, 2, "boundary");
  if (std::isnan(o.target_fitness) || o.target_fitness == std::numeric_limits<double>::infinity())
    option_error("target_fitness", "must be a number < inf, got ", o.target_fitness);
  require_at_least(o.threads, 1, "threads");
  if (o.threads > kMaxThreads)
    option_error("threads", "must be <= ", kMaxThreads, ", got ", o.threads);
}

void validate(const SwarmOptions& o) {
  validate_fields(o);
  if (!is_swarm_method(o.method))
    option_error("method", "must be pso or hpso (a swarm method), got ",
                     to_string(o.method));
  if (o.method == Method::hpso && o.subgroups > o.particles)
    option_error("subgroups", "must be <= particles (", o.particles, "), got ", o.subgroups,
                 " (HPSO splits the swarm into subgroups, 4 by default: give at least that "
                 "many particles or fewer subgroups)");
}

std::string to_string(Initialization value) {
  switch (value) {
    case Initialization::box: return "box";
    case Initialization::box_with_baseline: return "box_with_baseline";
    case Initialization::around: return "around";
  }
  return "invalid";
}

std::string to_string(ConstraintHandling value) {
  switch (value) {
    case ConstraintHandling::feasibility_rules: return "feasibility_rules";
    case ConstraintHandling::penalty: return "penalty";
  }
  return "invalid";
}

std::string to_string(BoundaryHandling value) {
  switch (value) {
    case BoundaryHandling::clamp: return "clamp";
    case BoundaryHandling::reflect: return "reflect";
  }
  return "invalid";
}

std::string to_string(InertiaSchedule value) {
  switch (value) {
    case InertiaSchedule::constant: return "constant";
    case InertiaSchedule::linear: return "linear";
  }
  return "invalid";
}

std::string to_string(CrossoverWeights value) {
  switch (value) {
    case CrossoverWeights::per_dimension: return "per_dimension";
    case CrossoverWeights::per_pair: return "per_pair";
  }
  return "invalid";
}

}  // namespace timejerk
