// Shared by the C++ benchmarks: best of 7 runs of the mean time per call.
#pragma once

#include <algorithm>
#include <chrono>

namespace timejerk::bench {

using Clock = std::chrono::steady_clock;

/// Best of 7 runs of the mean time per call [us]; each run lasts about budget / 7 seconds.
template <typename F>
double time_us(F&& f, double budget) {
  f();
  int reps = 1;
  for (;;) {
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) f();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s > budget / 7 || reps > (1 << 24)) break;
    reps *= 2;
  }
  double best = 1e300;
  for (int k = 0; k < 7; ++k) {
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count() * 1e6 / reps);
  }
  return best;
}

}  // namespace timejerk::bench
