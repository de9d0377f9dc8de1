// Shared by the swarm tests: small, seeded, serial options.
#pragma once

#include "timejerk/optimize/swarm_options.hpp"

#include <cstdint>

namespace timejerk::testing {

/// `particles` x `iterations` of `method`, initialised uniformly in the box (no baseline), on
/// one thread.
inline SwarmOptions small(Method method, int particles, int iterations, std::uint64_t seed = 0) {
  SwarmOptions o;
  o.method = method;
  o.particles = particles;
  o.iterations = iterations;
  o.initialization = Initialization::box;
  o.seed = seed;
  o.threads = 1;
  return o;
}

}  // namespace timejerk::testing
