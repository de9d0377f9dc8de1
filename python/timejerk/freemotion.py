"""Free motion from a moving state to one target at rest (beyond the paper): nothing but the
joint limits constrains the motion between them (``splice(..., path_tolerance=None)``).

The new spline's intermediate knot positions are unknowns beside its duration. The spline of
degree k on N uniform intervals is linear in its knot positions (its B-spline coefficients),
so for a given duration T the motion within the limits is a linear feasibility problem per
joint: the start state and the target state pinned (k + 1 equalities), |q'| <= vmax,
|q''| <= amax, |q'''| <= jmax at SAMPLES points per interval. Each joint's shortest T is found
by bisection; the joints are independent but for the shared knot times, so the slowest
joint's T is every joint's (a faster joint reaches the target early and rests there). Its
knot positions and times are the layout; the caller plans them (the dt optimiser from this
start) and the core certifies the limits over continuous time.

The layout is within FREE_MARGIN of the limits at the samples only; the certified verdict is
the core's (splice retries with more room where a peak between samples exceeds a limit).
With INTERVALS = 120 within 1 % of Ruckig's optimum from running states (whose jerk the
spline keeps, where Ruckig's may jump; benchmarks/bench_splice.py). Needs SciPy.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import numpy as np

# Uniform spline intervals of the layout (the smooth jerk cannot switch at once; measured
# beside Ruckig from running states, whose jerk the spline keeps): 80 intervals 0.6-1.4 %
# above its optimum (65 % of 40 cases within 1 %), 120 intervals 0.4-0.9 % (12 of 12).
INTERVALS = 120
# Sample points per interval where the limits are imposed.
SAMPLES = 6
# Fraction of each limit the layout may use at the samples (room for the peaks between them).
FREE_MARGIN = 0.999
# The coarse grid (INTERVALS / COARSE_FACTOR) that brackets each joint's T, and how much
# shorter the fine grid's T may be (measured at 20 against 80 intervals: 1-3 %; less at 30
# against 120).
COARSE_FACTOR = 4
COARSE_GAIN = 1.05
# Relative precision of each joint's bisection on T.
PRECISION = 1e-3


class FreeLayout(NamedTuple):
    """knots (N + 1, n) [rad] from the start position to the target; dt (N,) [s]."""

    knots: np.ndarray
    dt: np.ndarray


@functools.lru_cache(maxsize=8)
def _basis(intervals: int, degree: int, samples: int):
    """Sparse B-spline matrices on [0, intervals] (unit intervals, so that every derivative is
    of order one): value and derivatives 1..3 at the sample points, the same at both ends,
    and the coefficient -> knot-value matrix."""
    try:
        from scipy import sparse
        from scipy.interpolate import BSpline
    except ImportError as e:  # scipy is an extra (stats, test); the free motion needs it
        raise ImportError("a free motion (path_tolerance=None) needs SciPy's linear "
                          "programmes: pip install scipy") from e

    k = degree
    knots = np.arange(intervals + 1, dtype=float)
    t = np.r_[[0.0] * k, knots, [float(intervals)] * k]
    nb = len(t) - k - 1
    ts = np.linspace(0.0, intervals, intervals * samples + 1)
    mats = [np.zeros((ts.size, nb)) for _ in range(4)]
    at_knots = np.zeros((knots.size, nb))
    for i in range(nb):
        c = np.zeros(nb)
        c[i] = 1.0
        b = BSpline(t, c, k)
        mats[0][:, i] = b(ts)
        at_knots[:, i] = b(knots)
        for d in (1, 2, 3):
            mats[d][:, i] = b.derivative(d)(ts) if d <= k else 0.0
    for m in mats:
        m[np.abs(m) < 1e-14] = 0.0
    ends = np.array([m[0] for m in mats] + [m[-1] for m in mats])
    return [sparse.csr_matrix(m) for m in mats], ends, at_knots


def _solve(state: np.ndarray, target: float, T: float, limits: tuple, degree: int,
           intervals: int, margin: float = FREE_MARGIN) -> tuple[float, np.ndarray]:
    """The spline of duration T [s] from state (position and derivatives 1..3) to target at
    rest that uses the least of its limits at the samples: (usage, its B-spline
    coefficients), usage the largest |q^(d)| / limit (an always-feasible linear programme,
    quick to solve where an infeasible one is slow to refuse)."""
    from scipy import sparse
    from scipy.optimize import linprog

    mats, ends, _ = _basis(intervals, degree, SAMPLES)
    fixed = (degree + 1) // 2  # q, q', (q'', (q''')) at each end
    h = T / intervals
    scale = np.array([h ** d for d in range(fixed)])
    rows = np.hstack([np.vstack([ends[:fixed], ends[4:4 + fixed]]), np.zeros((2 * fixed, 1))])
    beq = np.r_[state[:fixed] * scale, target, np.zeros(fixed - 1)]
    blocks = []
    for d, lim in zip((1, 2, 3), limits):
        if lim is None or d > degree:
            continue
        row = mats[d] / (lim * h ** d)  # each row against its limit
        ones = sparse.csr_matrix(np.ones((row.shape[0], 1)))
        blocks += [sparse.hstack([row, -ones]), sparse.hstack([-row, -ones])]
    A = sparse.vstack(blocks).tocsr()
    cost = np.zeros(rows.shape[1])
    cost[-1] = 1.0
    r = linprog(cost, A_ub=A, b_ub=np.zeros(A.shape[0]), A_eq=rows, b_eq=beq,
                bounds=(None, None), method="highs")
    if r.status != 0:
        return np.inf, np.zeros(rows.shape[1] - 1)
    return float(r.x[-1]), r.x[:-1]


def _shortest(state, target, limits, degree, intervals, margin, lo=None, hi=None) -> float:
    """The shortest T [s] (to PRECISION) whose layout uses at most `margin` of the limits,
    for one joint: regula falsi (Illinois) on usage(T) - margin, which falls with T; from the
    bracket [lo, hi] when given (hi is moved up until it holds)."""
    def f(T):
        return _solve(state, target, T, limits, degree, intervals, margin)[0] - margin

    if lo is None:
        vmax, amax, _ = limits
        lo = max(abs(target - state[0]) / vmax, abs(state[1]) / amax, 1e-3)  # a bound below
        f_lo = f(lo)
        if f_lo <= 0:
            return lo
        hi = 2.0 * lo
    else:
        f_lo = f(lo)
        if f_lo <= 0:
            return _shortest(state, target, limits, degree, intervals, margin)
    f_hi = f(hi)
    while f_hi > 0:
        lo, f_lo = hi, f_hi
        hi *= 2.0
        if hi > 1e6:
            raise ValueError("no free motion within the limits from this state")
        f_hi = f(hi)
    side = 0
    while hi - lo > PRECISION * hi:
        mid = hi - f_hi * (hi - lo) / (f_hi - f_lo) if np.isfinite(f_lo) else 0.5 * (lo + hi)
        mid = min(max(mid, lo + 0.05 * (hi - lo)), hi - 0.05 * (hi - lo))
        f_mid = f(mid)
        if f_mid > 0:
            lo, f_lo = mid, f_mid
            if side == -1:
                f_hi *= 0.5
            side = -1
        else:
            hi, f_hi = mid, f_mid
            if side == 1:
                f_lo *= 0.5
            side = 1
    return hi


def free_layout(state: np.ndarray, target: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
                jmax: np.ndarray | None, degree: int,
                intervals: int = INTERVALS, margin: float = FREE_MARGIN) -> FreeLayout:
    """The layout (see the module) from state (4, n): q [rad], q' [rad/s], q'' [rad/s^2],
    q''' [rad/s^3], to target (n,) [rad] at rest, under per-joint vmax, amax, jmax (None: no
    jerk limit; degree 7 needs one); margin: the fraction of each limit used at the samples."""
    state = np.asarray(state, dtype=float)
    n = state.shape[1]
    target = np.asarray(target, dtype=float)
    vmax, amax = np.broadcast_to(vmax, (n,)), np.broadcast_to(amax, (n,))
    jerk = [None] * n if jmax is None else list(np.broadcast_to(jmax, (n,)))
    limits = [(float(vmax[j]), float(amax[j]), None if jerk[j] is None else float(jerk[j]))
              for j in range(n)]
    # each joint's T on a coarse grid first (a quick programme): the fine grid refines it, so
    # its T is at most the coarse one and, measured, within COARSE_GAIN of it; only the joints
    # that may be the slowest are refined
    coarse = max(intervals // COARSE_FACTOR, 1)
    rough = [_shortest(state[:, j], target[j], limits[j], degree, coarse, margin)
             for j in range(n)]
    T = 0.0
    for j in np.argsort(rough)[::-1]:
        if rough[j] <= T:
            break  # this joint and every faster one: within the limits at T (checked below)
        T = max(T, _shortest(state[:, j], target[j], limits[j], degree, intervals, margin,
                             max(T, rough[j] / COARSE_GAIN), rough[j]))
    while (knots := _knots_at(state, target, limits, degree, intervals, T, margin)) is None:
        T *= 1.0 + PRECISION  # a faster joint without a layout at the slowest's T (rare)
        if T > 1e6:
            raise ValueError("no common duration for the joints' free motions")
    return FreeLayout(knots, np.full(intervals, T / intervals))


def _knots_at(state, target, limits, degree, intervals, T, margin) -> np.ndarray | None:
    """Every joint's knot positions (N + 1, n) [rad] at duration T [s], or None."""
    _, _, at_knots = _basis(intervals, degree, SAMPLES)
    knots = np.empty((intervals + 1, state.shape[1]))
    for j in range(state.shape[1]):
        usage, c = _solve(state[:, j], target[j], T, limits[j], degree, intervals)
        if usage > margin:
            return None
        knots[:, j] = at_knots @ c
    knots[0], knots[-1] = state[0], target
    return knots
