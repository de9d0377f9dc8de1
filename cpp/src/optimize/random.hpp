// Portable, seeded random numbers: std::mt19937_64 (its output sequence is fixed by the C++
// standard) with our own conversions, because std::uniform_real_distribution and
// std::uniform_int_distribution are implementation-defined and would make results differ between
// standard libraries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace timejerk {

/// A seeded stream of random numbers, identical on every platform for the same seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// The next raw 64-bit output of std::mt19937_64.
  std::uint64_t bits() { return engine_(); }

  /// Uniform in [0, 1): the top 53 bits of one output, `(x >> 11) * 2^-53`.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Uniform in [a, b): `a + (b - a) * uniform()`.
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

  /// Uniform integer in [0, n) for n >= 1, unbiased: rejects outputs >= the largest multiple of n
  /// (at most a fraction n / 2^64 of draws), then takes the remainder.
  std::size_t index(std::size_t n) {
    const std::uint64_t m = static_cast<std::uint64_t>(n);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % m;  // a multiple of m
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return static_cast<std::size_t>(x % m);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace timejerk
