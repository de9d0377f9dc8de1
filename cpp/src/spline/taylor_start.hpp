// The first segment of a spline with a full start state (SplineBoundary::start_higher) in
// Taylor form at t_0: q(t_0 + t) = q_0 + sum_(r=1..k) a_r t^r / r!, a_1..a_(k-1) the start
// state as given (the knot rows of derivatives 1..m, then start_higher) and a_k the remainder
// that makes the segment end at knot 1 (q(t_0 + h) = q_1). The Bernstein coefficients of q^(d)
// are formed from a_d..a_k directly, not as d-th differences of q's: their first one is a_d
// exactly, so the spline reproduces the start state bit for bit in every order (the d-th
// difference of q's coefficients keeps only ~eps |q_1 - q_0| d! / h^d of q^(d)).
#pragma once

#include "timejerk/spline/bernstein.hpp"

namespace timejerk::taylor {

// table(d, i, r) = C(i, r) (k-d-r)! / (k-d)!: coefficient i of the degree-(k-d) Bernstein form
// of a polynomial from its Taylor data h^r p^(r)(0), r <= i.
template <int K>
struct Tables {
  double b[K + 1][K + 1][K + 1] = {};
  double factorial[K + 1] = {};

  static const Tables& get() {
    static const Tables tables;
    return tables;
  }

  Tables() {
    factorial[0] = 1.0;
    for (int r = 1; r <= K; ++r) factorial[r] = factorial[r - 1] * r;
    for (int d = 0; d <= K; ++d)
      for (int i = 0; i <= K - d; ++i)
        for (int r = 0; r <= i; ++r)
          b[d][i][r] = binomial(i, r) * factorial[K - d - r] / factorial[K - d];
  }
};

// a (K+1,): a[1..K-1] given; writes a[K] from the segment's increment dy = q_1 - q_0 over h.
template <int K, typename V>
void remainder(V* a, const V& dy, double h) {
  const Tables<K>& t = Tables<K>::get();
  V rest = dy;
  double hr = 1.0;
  for (int r = 1; r < K; ++r) {
    hr *= h;
    rest -= (hr / t.factorial[r]) * a[r];
  }
  hr *= h;
  a[K] = (t.factorial[K] / hr) * rest;
}

// The K+1-d Bernstein coefficients of q^(d) on the segment (s = t / h in [0, 1]) [unit/s^d]
// from a (K+1,) (a[K] set): out[0] = a[d] exactly.
template <int K, typename V>
void bernstein(const V* a, double h, int d, V* out) {
  const Tables<K>& t = Tables<K>::get();
  double hr[K + 1];
  hr[0] = 1.0;
  for (int r = 1; r <= K; ++r) hr[r] = hr[r - 1] * h;
  for (int i = 0; i <= K - d; ++i) {
    out[i] = a[d];
    for (int r = 1; r <= i; ++r) out[i] += (t.b[d][i][r] * hr[r]) * a[d + r];
  }
}

}  // namespace timejerk::taylor
