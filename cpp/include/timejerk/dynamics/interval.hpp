// Interval: a closed range [lo, hi] of reals with outward-rounded arithmetic, so that every
// operation's result contains the exact result for every pair of reals in its operands. Each
// computed endpoint is moved one ulp outward (std::nextafter) after the round-to-nearest
// operation, which covers its rounding error of at most half an ulp; sin and cos (glibc: within
// one ulp) are moved two ulps. This is what certifies the torque bound: the recursive
// Newton-Euler of rne.hpp run on Intervals encloses tau over a box of joint states.
//
// Dual<T, K>: forward-mode derivatives in K directions over a scalar T (double or Interval), for
// the same templated recursive Newton-Euler: Dual<double, K> gives dtau/dq and dtau/dq' exactly
// (to rounding), Dual<Interval, 1> encloses dtau/dt over a time box (the mean-value form).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace timejerk {

struct Interval {
  double lo = 0.0, hi = 0.0;  ///< lo <= hi (a point: lo == hi)

  Interval() = default;
  Interval(double x) : lo(x), hi(x) {}  // NOLINT: a point is an interval
  Interval(double l, double h) : lo(l), hi(h) {}

  double mid() const { return 0.5 * (lo + hi); }
  double width() const { return hi - lo; }
  /// max |x| over the interval
  double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
  bool contains(double x) const { return lo <= x && x <= hi; }
};

namespace interval_detail {
// std::nextafter(x, +inf) bit for bit, inlined (the libm call dominated interval arithmetic):
// a finite x != 0 steps one unit of its bit pattern (up for x > 0, down for x < 0 toward -0).
inline double up(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = x > 0.0 ? bits + 1 : bits - 1;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
inline double down(double x) { return -up(-x); }
}  // namespace interval_detail

inline Interval operator+(const Interval& a, const Interval& b) {
  return {interval_detail::down(a.lo + b.lo), interval_detail::up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  return {interval_detail::down(a.lo - b.hi), interval_detail::up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  if (a.lo == a.hi && b.lo == b.hi) {  // points: one product
    const double p = a.lo * b.lo;
    return {interval_detail::down(p), interval_detail::up(p)};
  }
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {interval_detail::down(std::min({p1, p2, p3, p4})),
          interval_detail::up(std::max({p1, p2, p3, p4}))};
}
inline Interval operator*(double a, const Interval& b) {
  const double p1 = a * b.lo, p2 = a * b.hi;
  return {interval_detail::down(std::min(p1, p2)), interval_detail::up(std::max(p1, p2))};
}
inline Interval operator*(const Interval& a, double b) { return b * a; }
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }

/// The smallest interval holding both.
inline Interval hull(const Interval& a, const Interval& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
/// The intersection of two enclosures of the same quantity (both contain it: so does this).
inline Interval intersect(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lo, b.lo), hi = std::min(a.hi, b.hi);
  return lo <= hi ? Interval{lo, hi} : hull(a, b);  // empty only through a bug: stay safe
}

namespace interval_detail {
// cos over [a, b] (b - a < 2 pi), given the endpoint values: extremes at 2 k pi (+1) and
// (2k+1) pi (-1) when inside. The inclusion tests are widened by 1e-12 rad: including an
// extremum that is just outside only loosens the enclosure.
inline Interval cos_range(double a, double b, double ca, double cb) {
  constexpr double two_pi = 6.283185307179586, pi = 3.141592653589793, slack = 1e-12;
  double lo = std::min(ca, cb), hi = std::max(ca, cb);
  lo = down(down(lo)), hi = up(up(hi));
  const double k_max = std::ceil((a - slack) / two_pi);
  if (k_max * two_pi <= b + slack) hi = 1.0;
  const double k_min = std::ceil((a - pi - slack) / two_pi);
  if (k_min * two_pi + pi <= b + slack) lo = -1.0;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}
}  // namespace interval_detail

inline Interval cos(const Interval& x) {
  if (!(x.hi - x.lo < 6.0)) return {-1.0, 1.0};
  return interval_detail::cos_range(x.lo, x.hi, std::cos(x.lo), std::cos(x.hi));
}
inline Interval sin(const Interval& x) {
  // sin x = cos(x - pi/2): the shifted endpoints only place the extremum tests.
  if (!(x.hi - x.lo < 6.0)) return {-1.0, 1.0};
  constexpr double half_pi = 1.5707963267948966;
  return interval_detail::cos_range(x.lo - half_pi, x.hi - half_pi, std::sin(x.lo),
                                    std::sin(x.hi));
}
/// sign(x) in {-1, 0, 1} over the interval.
inline Interval sign(const Interval& x) {
  return {x.lo > 0.0 ? 1.0 : (x.lo == 0.0 ? 0.0 : -1.0), x.hi < 0.0 ? -1.0 : (x.hi == 0.0 ? 0.0 : 1.0)};
}
inline double sign(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }

/// value + sum_k d[k] eps_k with eps_k^2 = eps_k eps_l = 0.
template <typename T, int K>
struct Dual {
  T value{};
  std::array<T, K> d{};

  Dual() = default;
  Dual(const T& x) : value(x) {}  // NOLINT: a constant
  template <typename U = T, typename = std::enable_if_t<!std::is_same_v<U, double>>>
  Dual(double x) : value(x) {}  // NOLINT: a constant (T = Interval)
};

template <typename T, int K>
Dual<T, K> operator+(const Dual<T, K>& a, const Dual<T, K>& b) {
  Dual<T, K> r;
  r.value = a.value + b.value;
  for (int k = 0; k < K; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> operator-(const Dual<T, K>& a, const Dual<T, K>& b) {
  Dual<T, K> r;
  r.value = a.value - b.value;
  for (int k = 0; k < K; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> operator-(const Dual<T, K>& a) {
  Dual<T, K> r;
  r.value = -a.value;
  for (int k = 0; k < K; ++k) r.d[k] = -a.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> operator*(const Dual<T, K>& a, const Dual<T, K>& b) {
  Dual<T, K> r;
  r.value = a.value * b.value;
  for (int k = 0; k < K; ++k) r.d[k] = a.d[k] * b.value + a.value * b.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> operator*(double a, const Dual<T, K>& b) {
  Dual<T, K> r;
  r.value = a * b.value;
  for (int k = 0; k < K; ++k) r.d[k] = a * b.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> operator*(const Dual<T, K>& a, double b) {
  return b * a;
}
template <typename T, int K>
Dual<T, K>& operator+=(Dual<T, K>& a, const Dual<T, K>& b) {
  return a = a + b;
}
template <typename T, int K>
Dual<T, K> sin(const Dual<T, K>& x) {
  using std::cos;
  using std::sin;
  Dual<T, K> r;
  r.value = sin(x.value);
  const T c = cos(x.value);
  for (int k = 0; k < K; ++k) r.d[k] = c * x.d[k];
  return r;
}
template <typename T, int K>
Dual<T, K> cos(const Dual<T, K>& x) {
  using std::cos;
  using std::sin;
  Dual<T, K> r;
  r.value = cos(x.value);
  const T s = -sin(x.value);
  for (int k = 0; k < K; ++k) r.d[k] = s * x.d[k];
  return r;
}
/// sign has derivative 0 off its jump (the Coulomb friction model's convention).
template <typename T, int K>
Dual<T, K> sign(const Dual<T, K>& x) {
  return Dual<T, K>(sign(x.value));
}

}  // namespace timejerk
