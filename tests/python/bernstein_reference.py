"""An independent NumPy reference for the core's certified-range kernel (Bernstein form): the
tests compare ``_core.certified_max_abs`` / ``certified_range`` / ``hermite_bernstein`` with it,
and benchmarks/bench_certify.py times the kernel against it on the controller's pieces.

A polynomial p(s) = sum_i b_i B_i^d(s) on s in [0, 1] lies in the convex hull of its
coefficients b_i, so min(b) <= p <= max(b), with equality at the ends (b_0 = p(0), b_d = p(1)).
Splitting a piece in halves (de Casteljau) tightens the hull quadratically; a branch and bound
splits only the halves whose hull can still exceed the best value found, until upper and lower
bound agree within the tolerance. The upper bound is never below the true maximum (up to the
rounding of the conversions, ~1e-15 relative, which ``margin`` covers).

A vectorised breadth-first branch and bound: every round splits all the pieces still open.
"""

from __future__ import annotations

import math

import numpy as np

MARGIN = 1e-12  # relative allowance for the rounding of the conversions


def _binomials(n: int) -> np.ndarray:
    return np.array([math.comb(n, i) for i in range(n + 1)], dtype=float)


def hermite_matrix(degree: int) -> np.ndarray:
    """(d+1, d+1) matrix H with b = H @ [p(0), p'(0), ..., p^(m)(0), p(1), ..., p^(m)(1)] for the
    Bernstein coefficients b of the unique polynomial of odd degree d = 2m + 1 on [0, 1] with
    those end derivatives (derivatives with respect to s)."""
    if degree % 2 != 1 or degree < 1:
        raise ValueError(f"degree must be odd and >= 1, got {degree}")
    m = (degree - 1) // 2
    # Row r of the end conditions: d^r/ds^r at s = 0 is d!/(d-r)! * (forward difference)^r b_0.
    rows = []
    for end in (0, 1):
        for r in range(m + 1):
            row = np.zeros(degree + 1)
            scale = math.factorial(degree) / math.factorial(degree - r)
            for k in range(r + 1):
                c = scale * math.comb(r, k) * (-1) ** (r - k)
                if end == 0:
                    row[k] += c
                else:  # at s = 1: differences of b_{d-r..d}, backward; sign (-1)^... folded in
                    row[degree - r + k] += c
            rows.append(row)
    return np.linalg.inv(np.array(rows))


def hermite_bernstein(h: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Bernstein coefficients (..., 2m+2) of the degree-(2m+1) Hermite interpolants.

    h (...,) interval lengths [s]; start, end (..., m+1): the value and derivatives 0..m with
    respect to time at both ends of each interval [unit/s^r]."""
    m = start.shape[-1] - 1
    powers = np.asarray(h, dtype=float)[..., None] ** np.arange(m + 1)  # d/ds = h d/dt
    data = np.concatenate([start * powers, end * powers], axis=-1)
    return data @ hermite_matrix(2 * m + 1).T


def value(b: np.ndarray, s: np.ndarray) -> np.ndarray:
    """p(s) of pieces b (P, d+1) at s (P,) in [0, 1] (de Casteljau)."""
    work = np.array(b, dtype=float)
    s = np.asarray(s, dtype=float)[:, None]
    for level in range(work.shape[-1] - 1, 0, -1):
        work = (1 - s) * work[:, :level] + s * work[:, 1:level + 1]
    return work[:, 0]


def split(b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The halves [0, 1/2] and [1/2, 1] of pieces b (P, d+1), each re-parametrised on [0, 1]."""
    d = b.shape[-1] - 1
    left, right = np.empty_like(b), np.empty_like(b)
    work = b.copy()
    for level in range(d, -1, -1):
        left[:, d - level] = work[:, 0]
        right[:, level] = work[:, level]
        if level:
            work = 0.5 * (work[:, :level] + work[:, 1:level + 1])
    return left, right


def max_value(b: np.ndarray, groups: np.ndarray, count: int, rtol: float = 1e-9,
              atol: float = 1e-15, max_depth: int = 60) -> tuple[np.ndarray, np.ndarray]:
    """Certified maximum of p over [0, 1] over the pieces of each group.

    b (P, d+1) Bernstein coefficients; groups (P,) in 0..count-1. Returns (upper, lower), each
    (count,): upper >= the true maximum >= lower, upper - lower <= rtol |lower| + atol (unless
    max_depth halvings did not suffice). Groups without pieces give -inf."""
    b = np.asarray(b, dtype=float)
    groups = np.asarray(groups, dtype=np.intp)
    lower = np.full(count, -np.inf)
    upper = np.full(count, -np.inf)  # the best bound of the pieces already discarded
    for _ in range(max_depth + 1):
        if not len(b):
            break
        hull = b.max(axis=1)
        hull += MARGIN * np.abs(b).max(axis=1)
        found = np.maximum(np.maximum(b[:, 0], b[:, -1]), value(b, np.full(len(b), 0.5)))
        np.maximum.at(lower, groups, found)
        done = hull <= lower[groups] + rtol * np.abs(lower[groups]) + atol
        np.maximum.at(upper, groups[done], hull[done])
        b, groups = b[~done], groups[~done]
        if len(b):
            left, right = split(b)
            b, groups = np.concatenate([left, right]), np.concatenate([groups, groups])
    if len(b):  # depth exhausted: the hulls still bound the rest
        np.maximum.at(upper, groups, b.max(axis=1) + MARGIN * np.abs(b).max(axis=1))
    return np.maximum(upper, lower), lower


def max_abs(b: np.ndarray, groups: np.ndarray, count: int, rtol: float = 1e-9,
            atol: float = 1e-15) -> tuple[np.ndarray, np.ndarray]:
    """Certified max |p| over the pieces of each group: (upper, lower), as max_value."""
    b = np.asarray(b, dtype=float)
    groups = np.asarray(groups, dtype=np.intp)
    both = np.concatenate([b, -b])
    up, low = max_value(both, np.concatenate([groups, groups]), count, rtol, atol)
    return np.maximum(up, 0.0), np.maximum(low, 0.0)


def value_range(b: np.ndarray, groups: np.ndarray, count: int, rtol: float = 1e-9,
                atol: float = 1e-15) -> tuple[np.ndarray, np.ndarray]:
    """Certified (lo, hi), each (count,): every piece of a group stays within [lo, hi], and
    lo, hi are within the tolerance of the true minimum and maximum."""
    hi, _ = max_value(b, groups, count, rtol, atol)
    neg, _ = max_value(-np.asarray(b, dtype=float), groups, count, rtol, atol)
    return -neg, hi
