// Parallel speed-up of the swarm engine: the paper's budget (100 particles x 400 iterations) on
// a 100-D Rastrigin function with an artificial cost per evaluation (a busy wait), threads 1 vs
// 2, PSO and HPSO; plus the engine's own overhead (cost 0). One JSON object per line on stdout,
// read by benchmarks/bench_swarm.py.
//
// usage: bench_swarm [cost_us=20] [repeats=3]
#include "timejerk/optimize/benchmark_functions.hpp"
#include "timejerk/optimize/swarm.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace timejerk;

SwarmResult best_of(const SwarmOptions& o, const BenchmarkFunction& f, int repeats) {
  SwarmResult best;
  for (int k = 0; k < repeats; ++k) {
    SwarmResult r = ParticleSwarm(o).minimize(f.objective(), f.lo(), f.hi());
    if (k == 0 || r.wall_time < best.wall_time) best = std::move(r);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const double cost_us = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  for (double cost : {cost_us * 1e-6, 0.0}) {
    const BenchmarkFunction f(BenchmarkFunctionKind::rastrigin, 100, cost);
    for (Method method : {Method::pso, Method::hpso}) {
      SwarmOptions o;
      o.method = method;
      o.initialization = Initialization::box;
      o.seed = 1;
      o.threads = 1;
      const SwarmResult one = best_of(o, f, repeats);
      o.threads = 2;
      const SwarmResult two = best_of(o, f, repeats);
      const bool identical = one.history == two.history && one.x == two.x;
      std::printf(
          "{\"method\": \"%s\", \"cost_us\": %g, \"particles\": %d, \"iterations\": %d, "
          "\"dimension\": %d, \"evaluations\": %ld, \"wall_time_1\": %.6f, \"wall_time_2\": %.6f, "
          "\"speedup\": %.4f, \"fitness\": %.6g, \"identical\": %s}\n",
          to_string(method).c_str(), cost * 1e6, o.particles, o.iterations, f.dimension(),
          two.evaluations, one.wall_time, two.wall_time, one.wall_time / two.wall_time,
          two.fitness, identical ? "true" : "false");
      std::fflush(stdout);
    }
  }
  return 0;
}
