"""Knots apart from the user's waypoints: the knot layout of a joint path (beyond the paper).

A joint path's geometry is the user's polyline through the waypoints W (M, n) [rad]. The
trajectory passes through every waypoint, in order; the planner chooses the spline's knots:

- On a straight stretch between two rest knots, with every knot on the line and zero end
  derivatives, the interpolating spline is exactly q(t) = w + d s(t), s the scalar spline
  through the knots' line parameters (interpolation is linear in the data): it stays on the
  line. So each stretch is a rest-to-rest 1-DoF move along the line, with each joint's limits
  scaled onto it (``line_limits``). Its knots are placed where the stretch's time-optimal
  profile (the S-curve, or bang-bang without jmax) is at evenly spaced times, so that the knots
  crowd where the motion needs them; the user's waypoints on the stretch are knots too.
- A corner (a change of direction) is a rest knot at path tolerance 0: a C^1 curve through a
  corner of the polyline stays on it only if it stops there.
- At path tolerance > 0 a corner may be passed without stopping: two extra knots on the
  neighbouring segments, within the tolerance of the corner, confine the curve near it; the
  certified deviation (``timejerk.certify.deviation``) decides, and a corner whose neighbourhood
  leaves the tolerance stops after all.

``layout`` returns the KnotLayout: knots (K+1, n) [rad], the knots' baseline times (K+1,) [s],
the rest flags (K+1,) and the indices of the waypoints among the knots. ``rest_layout`` is the
layout with a rest at every corner whose times are already near each stretch's time optimum
(time alone): the rest knots make the stretches independent 1-DoF moves, each timed alone.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from timejerk import _core

#: Intervals per straight rest-to-rest stretch of a sparse path in the layouts the optimiser
#: times (flowing corners, b > 0, torques): with them the SQP came within 2-5 % of a stretch's
#: time optimum (benchmarks/bench_knots.py); time alone at rest corners uses rest_layout.
KNOTS_PER_STRETCH = 24
#: Rounds of corner choice at path tolerance > 0 (each plans once).
CORNER_ROUNDS = 6
#: Up to this many corners, a path tolerance > 0 also plans the stop-at-every-corner layout
#: and keeps it if it is better (a dense path's corners at every waypoint would make it slow).
COMPARE_CORNERS = 20
#: Below this turning angle [rad] consecutive segments are one straight stretch.
COLLINEAR_ANGLE = 1e-9
#: The default path tolerance of a joint path [rad] (10 mrad: about 1 cm at 1 m from the
#: axis): corners are passed without stopping where the certified deviation stays within it. 0 stops
#: at every corner (the only way a smooth motion turns a corner exactly), which a densely
#: sampled curve, a corner at every waypoint, would pay for at every waypoint.
DEFAULT_PATH_TOLERANCE = 0.01


class KnotLayout(NamedTuple):
    """A joint path's knots: knots (K+1, n) [rad], times (K+1,) [s] (a baseline timing, the
    time-optimal profile of each stretch), rest (K+1,) bools (True where the trajectory stops;
    the ends always), waypoint_indices (M,) ints (the knot index of every input waypoint)."""

    knots: np.ndarray
    times: np.ndarray
    rest: np.ndarray
    waypoint_indices: np.ndarray


def line_limits(direction: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
                jmax: np.ndarray | None) -> tuple[float, float, float | None]:
    """Limits of the line parameter s of q = w + direction s, s in [0, 1]: (v, a, j or None)
    [1/s, 1/s^2, 1/s^3], the largest with |direction_j| s^(r) within every joint's limit
    (min over the moving joints of limit_j / |direction_j|)."""
    d = np.abs(np.asarray(direction, dtype=float))
    moving = d > 0
    if not moving.any():
        raise ValueError("direction must be nonzero")

    def scaled(limit: np.ndarray) -> float:
        return float(np.min(np.asarray(limit, dtype=float)[moving] / d[moving]))

    return scaled(vmax), scaled(amax), None if jmax is None else scaled(jmax)


def optimal_duration(distance: float, v: float, a: float, j: float | None) -> float:
    """The minimum rest-to-rest duration [s] of a 1-DoF move over `distance` under v, a and j
    (None: bang-bang in the acceleration, the limit of the S-curve as j grows)."""
    D = abs(distance)
    if D == 0.0:
        return 0.0
    if j is None:
        return D / v + v / a if D >= v * v / a else 2.0 * math.sqrt(D / a)
    return _core.SCurve(D, v, a, j).duration


def _profile(v: float, a: float, j: float | None) -> _core.SCurve:
    # Without jmax the bang-bang profile, as an S-curve whose jerk phases are 1e-6 of the
    # acceleration time (the knots need only its positions).
    if j is None:
        ta = v / a if 1.0 >= v * v / a else math.sqrt(1.0 / a)
        j = a / (1e-6 * ta)
    return _core.SCurve(1.0, v, a, j)


def _stretches(W: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) waypoint indices of the maximal straight runs of segments that keep their
    direction (a reversal or a corner ends a run)."""
    M = len(W)
    breaks = [0]
    for i in range(1, M - 1):
        u, w = W[i] - W[i - 1], W[i + 1] - W[i]
        cos = float(u @ w) / (np.linalg.norm(u) * np.linalg.norm(w))
        if not cos >= math.cos(COLLINEAR_ANGLE):
            breaks.append(i)
    breaks.append(M - 1)
    return list(zip(breaks[:-1], breaks[1:]))


def layout(W: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray | None,
           knots_per_stretch: int = KNOTS_PER_STRETCH,
           flowing: set[int] | None = None,
           corner_offset: dict[int, float] | None = None) -> KnotLayout:
    """The knot layout of the polyline W (M, n) [rad] (no consecutive duplicates) under the
    joint limits (n,) [rad/s, rad/s^2, rad/s^3 or None].

    Every straight stretch gets `knots_per_stretch` intervals placed evenly in time along its
    time-optimal rest-to-rest profile (the waypoints on it are knots as well; a stretch of more
    waypoints than that keeps them as its knots). Corners are rest knots, except the waypoint
    indices in `flowing`: there the trajectory may pass without stopping, and knots at
    corner_offset[i] [rad] from corner i on both neighbouring segments (if that is less than a
    third of the gap to the next knot) confine it."""
    W = np.asarray(W, dtype=float)
    flowing = flowing or set()
    stretches = _stretches(W)
    budget = _budget(W, stretches, vmax, amax, jmax, knots_per_stretch, flowing)
    rows: list[np.ndarray] = [W[:1]]
    times: list[np.ndarray] = [np.zeros(1)]
    rest: list[np.ndarray] = [np.ones(1, dtype=bool)]
    index = np.zeros(len(W), dtype=int)
    t0 = 0.0
    for (first, last), count in zip(stretches, budget):
        d = W[last] - W[first]
        length = float(np.linalg.norm(d))
        lim = line_limits(d, vmax, amax, jmax)
        profile = _profile(*lim)
        T = optimal_duration(1.0, *lim)
        # the waypoints' line parameters, and their times on the profile (by bisection of s(t))
        s_way = np.array([float((W[i] - W[first]) @ d) / length ** 2
                          for i in range(first, last + 1)])
        t_even = np.linspace(0.0, T, count + 1)
        s_even = np.asarray(profile.evaluate(t_even))[:, 0] if count else np.zeros(0)
        t_way = _times_of(profile, s_way, T)
        if last - first >= count:  # dense: the waypoints are the knots
            s_all, t_all, is_way = s_way, t_way, np.ones(len(s_way), dtype=bool)
        else:
            s_all = np.concatenate([s_even[1:-1], s_way])
            t_all = np.concatenate([t_even[1:-1], t_way])
            is_way = np.concatenate([np.zeros(len(s_even) - 2, dtype=bool),
                                     np.ones(len(s_way), dtype=bool)])
            order = np.lexsort((~is_way, t_all))
            s_all, t_all, is_way = s_all[order], t_all[order], is_way[order]
            # drop the profile knots too close to a waypoint (a duplicate knot has no timing)
            keep = np.ones(len(s_all), dtype=bool)
            gap = 0.25 / count
            for k in np.flatnonzero(~is_way):
                near = np.abs(s_all[is_way] - s_all[k]) * length < 1e-9
                near |= np.abs(t_all[is_way] - t_all[k]) < gap * T
                keep[k] = not near.any()
            s_all, t_all, is_way = s_all[keep], t_all[keep], is_way[keep]
        way_pos = np.flatnonzero(is_way)
        base = sum(len(r) for r in rows) - 1  # knot index of W[first]
        index[first:last + 1] = base + way_pos
        rows.append(W[first] + np.outer(s_all[1:], d))
        times.append(t0 + t_all[1:])
        flags = np.zeros(len(s_all) - 1, dtype=bool)
        flags[-1] = True  # a corner (or the end): rest unless it flows
        rest.append(flags)
        t0 += T
    knots = np.concatenate(rows)
    knot_times = np.concatenate(times)
    flags = np.concatenate(rest)
    for i in flowing:
        if 0 < i < len(W) - 1:
            flags[index[i]] = False
    knots, knot_times, flags, index = _corner_knots(knots, knot_times, flags, index, W,
                                                    flowing, corner_offset)
    knots[index] = W  # the waypoints themselves, not their rounding through the line parameter
    return KnotLayout(knots, knot_times, flags, index)


def _budget(W, stretches, vmax, amax, jmax, per_group: int, flowing: set[int]) -> list[int]:
    """Intervals per stretch: each group of stretches between two rest knots shares
    `per_group`, in proportion to each stretch's rest-to-rest time optimum (at least 1; a
    dense path keeps one interval per waypoint pair)."""
    durations = []
    for first, last in stretches:
        d = W[last] - W[first]
        durations.append(optimal_duration(1.0, *line_limits(d, vmax, amax, jmax)))
    out = [1] * len(stretches)
    group: list[int] = []
    for k, (first, last) in enumerate(stretches):
        group.append(k)
        if last == len(W) - 1 or last not in flowing:  # a rest knot closes the group
            total = sum(durations[g] for g in group)
            for g in group:
                out[g] = max(1, int(round(per_group * durations[g] / total)))
            group = []
    return out


def _times_of(profile: _core.SCurve, s: np.ndarray, T: float) -> np.ndarray:
    """The times [s] at which the monotone profile reaches the line parameters s (bisection)."""
    lo = np.zeros(len(s))
    hi = np.full(len(s), T)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        below = np.asarray(profile.evaluate(mid))[:, 0] < s
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    out = 0.5 * (lo + hi)
    out[s <= 0.0] = 0.0
    out[s >= 1.0] = T
    return out


def _corner_knots(knots, times, rest, index, W, flowing, offset):
    """Inserts, around every flowing corner i, a knot at offset[i] [rad] before and after it on
    its segments (when the neighbouring knots are farther away)."""
    if not flowing or not offset:
        return knots, times, rest, index
    k_rows, k_times, k_rest = list(knots), list(times), list(rest)
    for i in sorted(flowing):
        if not 0 < i < len(W) - 1 or not offset.get(i, 0.0) > 0:
            continue
        k = index[i]
        for side in (-1, 1):
            nb = k + side
            gap = float(np.linalg.norm(knots[nb] - knots[k]))
            if gap <= 3 * offset[i]:
                continue
            f = offset[i] / gap
            pos = knots[k] + f * (knots[nb] - knots[k])
            t = times[k] + f * (times[nb] - times[k])
            k_rows.append(pos)
            k_times.append(t)
            k_rest.append(False)
    order = np.argsort(np.asarray(k_times), kind="stable")
    new_knots = np.asarray(k_rows)[order]
    new_times = np.asarray(k_times)[order]
    new_rest = np.asarray(k_rest)[order]
    position = np.empty(len(order), dtype=int)
    position[order] = np.arange(len(order))
    return new_knots, new_times, new_rest, position[index]


#: Straight stretches timed alone (time alone, a rest knot at every corner): the knots follow
#: the stretch's S-curve smoothed by a triangle kernel (two boxes) of support 2 x LINE_SMOOTHING
#: of its duration, which keeps every limit, makes the jerk continuous and lengthens the move by
#: that support; LINE_COARSE intervals evenly in time, and LINE_RAMP knots across each smoothed
#: switch of the jerk (~190 intervals per stretch). Measured on 200 random moves (degree 7, each
#: stretch scaled onto its certified limits, no optimiser): 1.0028x the S-curve in median, at
#: most 1.0062x; without jmax 1.0068x, at most 1.0116x (24 evenly timed knots and the SQP:
#: 1.023x / 1.047x in 100-190 ms; benchmarks/bench_knots.py).
LINE_SMOOTHING = 0.001
LINE_COARSE = 30
LINE_RAMP = 20
#: The knots follow an S-curve whose jerk phases are at least this fraction of the bang-bang
#: duration (without jmax, or with one so large that its acceleration nearly jumps: the spline
#: cannot follow a jump as closely); it costs at most that fraction of the duration.
LINE_JERK_PHASE = 0.003
#: Knots closer than this [rad] in every joint are dropped (a task merges rows within 1e-12).
LINE_KNOT_GAP = 2e-12

_GAUSS = np.polynomial.legendre.leggauss(4)


def _smoothed(profile: _core.SCurve, T: float, w: float, t: np.ndarray) -> np.ndarray:
    """The profile's position at times t [s] convolved with the triangle kernel of support
    [0, 2w] (composite Gauss-Legendre, 16 panels of 4 nodes; the profile held at its ends
    outside [0, T])."""
    x, wg = _GAUSS
    edges = np.linspace(0.0, 2.0 * w, 17)
    half = 0.5 * np.diff(edges)[:, None]
    u = (half * x[None, :] + 0.5 * (edges[:-1] + edges[1:])[:, None]).ravel()
    weight = (half * wg[None, :]).ravel() * np.where(u < w, u, 2.0 * w - u) / (w * w)
    at = np.clip(t[:, None] - u[None, :], 0.0, T)
    s = np.asarray(profile.evaluate(at.ravel()))[:, 0].reshape(at.shape)
    return s @ weight


def line_knots(v: float, a: float, j: float | None,
               s_fixed: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Knots of a unit rest-to-rest stretch s: 0 -> 1 under v, a, j (None) [1/s, 1/s^2,
    1/s^3]: (t (K+1,) [s], s (K+1,)), the times and values of the smoothed S-curve (see
    LINE_SMOOTHING); rest_layout scales the times onto the spline's certified limits. s_fixed:
    line parameters in (0, 1) that must be knots (collinear waypoints), placed at the times the
    smoothed profile reaches them."""
    jerk = a / (LINE_JERK_PHASE * optimal_duration(1.0, v, a, None))
    jerk = jerk if j is None else min(j, jerk)
    profile = _core.SCurve(1.0, v, a, jerk)
    T = profile.duration
    w = LINE_SMOOTHING * T
    ends = np.concatenate([[0.0], np.cumsum(profile.phase_durations)])
    t = np.concatenate([np.linspace(0.0, T + 2 * w, LINE_COARSE + 1)]
                       + [tau + np.linspace(0.0, 2 * w, LINE_RAMP) for tau in ends])
    t = np.unique(np.clip(t, 0.0, T + 2 * w))
    gap = 0.3 * w / LINE_RAMP  # overlapping ramps (short phases): no knots closer than this
    kept = [0]
    for k in range(1, len(t)):
        if t[k] - t[kept[-1]] > gap:
            kept.append(k)
    kept[-1] = len(t) - 1
    t = t[kept]
    s = _smoothed(profile, T, w, t)
    s[0], s[-1] = 0.0, 1.0
    if s_fixed is not None and len(s_fixed):
        s_fixed = np.asarray(s_fixed, dtype=float)
        lo, hi = np.zeros(len(s_fixed)), np.full(len(s_fixed), T + 2 * w)
        for _ in range(60):  # bisection of the monotone smoothed profile
            mid = 0.5 * (lo + hi)
            below = _smoothed(profile, T, w, mid) < s_fixed
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        t_fixed = 0.5 * (lo + hi)
        near = np.abs(t[:, None] - t_fixed[None, :]).min(axis=1) < gap
        near[[0, -1]] = False
        t = np.concatenate([t[~near], t_fixed])
        s = np.concatenate([s[~near], s_fixed])
        order = np.argsort(t, kind="stable")
        t, s = t[order], s[order]
    return t, s


def _thin(s: np.ndarray, keep: np.ndarray, length: float) -> np.ndarray:
    """Indices of the knots to keep: every one flagged in `keep` (the ends among them), the
    others only where they are at least LINE_KNOT_GAP [rad] from the knot before them and from
    the next flagged one; `length` the largest joint step of the stretch (s in [0, 1],
    increasing). (A kept knot is then that far from the kept one before it too.)"""
    fixed = np.flatnonzero(keep)
    k = np.arange(1, len(s))
    nxt = fixed[np.minimum(np.searchsorted(fixed, k), len(fixed) - 1)]
    gap = np.minimum(s[k] - s[k - 1], s[nxt] - s[k]) * length
    return np.concatenate([[0], k[keep[k] | (gap >= LINE_KNOT_GAP)]])


def rest_layout(W: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray | None,
                degree: int = 7) -> KnotLayout:
    """The knot layout of the polyline W (M, n) [rad] (no consecutive duplicates) with a rest
    knot at every corner, each straight stretch timed alone (``line_knots``): rest knots make
    the stretches independent rest-to-rest splines, and on a stretch the spline is the line's
    1-DoF spline with each joint's limits scaled onto the line, so the times (K+1,) [s] are
    already within the limits and near each stretch's time optimum (time alone)."""
    W = np.asarray(W, dtype=float)
    rows: list[np.ndarray] = [W[:1]]
    times: list[np.ndarray] = [np.zeros(1)]
    rest: list[np.ndarray] = [np.ones(1, dtype=bool)]
    index = np.zeros(len(W), dtype=int)
    t0, base = 0.0, 0
    for first, last in _stretches(W):
        d = W[last] - W[first]
        v, a, j = line_limits(d, vmax, amax, jmax)
        s_way = np.array([float((W[i] - W[first]) @ d) / float(d @ d)
                          for i in range(first + 1, last)])
        t, s = line_knots(v, a, j, s_way)
        is_way = np.isin(s, s_way)
        is_way[[0, -1]] = True
        kept = _thin(s, is_way, float(np.abs(d).max()))
        t, s, is_way = t[kept], s[kept], is_way[kept]
        dt = np.diff(t)
        spline = _core.JointSpline(s[:, None], dt, degree)
        limits = (v, a) if j is None else (v, a, j)
        scale = max((float(spline.max_abs(r)[0]) / lim) ** (1.0 / r)
                    for r, lim in enumerate(limits, 1))
        t = t * scale
        index[first:last + 1] = base + np.flatnonzero(is_way)
        rows.append(W[first] + np.outer(s[1:], d))
        times.append(t0 + t[1:])
        flags = np.zeros(len(s) - 1, dtype=bool)
        flags[-1] = True
        rest.append(flags)
        t0 += float(t[-1])
        base += len(s) - 1
    knots = np.concatenate(rows)
    knots[index] = W  # the waypoints themselves
    return KnotLayout(knots, np.concatenate(times), np.concatenate(rest), index)


def corners(W: np.ndarray) -> list[int]:
    """The interior waypoints of W (M, n) where the direction changes (rest knots at path
    tolerance 0)."""
    return [first for first, _ in _stretches(np.asarray(W, dtype=float))[1:]]


#: Path tolerance 0 holds up to this rounding [rad] (the certificate's atol is 1e-12).
ON_POLYLINE = 1e-9
