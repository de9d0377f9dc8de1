"""The curve a robot controller executes from exported knots, as exact Bernstein pieces.

ros2_controllers' joint_trajectory_controller (JTC) does not play our spline: it receives knots
(time_from_start, positions, velocities, accelerations) and rebuilds the motion between each
pair of neighbouring knots (``Trajectory::interpolate_between_points`` in
joint_trajectory_controller/src/trajectory.cpp) as

- ``quintic``: positions, velocities and accelerations given: the quintic matching all three at
  both ends (coefficients c0 = p0, c1 = v0, c2 = a0 / 2, c3..c5 from the end state);
- ``cubic``: positions and velocities only: the cubic matching p and v at both ends (its
  acceleration jumps at the knots);
- ``linear``: positions only: straight lines (velocity jumps at the knots).

Times are ``builtin_interfaces/Duration`` (whole nanoseconds), so the knots here are at whole
nanoseconds too and the controller's interval lengths are exactly ``(t1_ns - t0_ns) * 1e-9``.
The first knot is at time 0 (the start at rest); after the last one the controller holds it.

This module builds exactly that piecewise polynomial from the knots (``executed_bernstein``),
its deviation from our trajectory (``knot_deviation``) and the steps of its derivatives at the
knots (``knot_jumps``), each bound by the core's certified-range kernel
(``_core.certified_max_abs``). ``timejerk.certify.controller`` certifies it against the limits
and chooses the knots; ``timejerk.certify.servoj`` does the same for a URScript stream.
"""

from __future__ import annotations

import dataclasses
import enum
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.errors import joint_label

NS = 1_000_000_000  # [ns/s]: builtin_interfaces/Duration counts whole nanoseconds


class Interpolation(enum.Enum):
    """How JTC interpolates between knots, chosen by the fields a point carries."""

    quintic = 2  # positions, velocities, accelerations
    cubic = 1    # positions, velocities
    linear = 0   # positions only


def as_interpolation(value: str | Interpolation) -> Interpolation:
    """Interpolation from its name; ValueError naming the value otherwise."""
    if isinstance(value, Interpolation):
        return value
    if isinstance(value, str) and value in Interpolation.__members__:
        return Interpolation[value]
    raise ValueError(f"interpolation must be one of {', '.join(Interpolation.__members__)}, "
                     f"got {value!r}")


@dataclasses.dataclass(frozen=True)
class Knots:
    """Exported trajectory points: t_ns (K,) int64 time_from_start [ns]; q, qd, qdd (K, n) our
    trajectory's position [rad], velocity [rad/s] and acceleration [rad/s^2] at t_ns * 1e-9."""

    t_ns: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    @property
    def t(self) -> np.ndarray:
        """(K,) knot times [s], exactly as the controller computes them."""
        return self.t_ns * 1e-9

    def __len__(self) -> int:
        """K, the number of knots."""
        return len(self.t_ns)


def spline_of(x: Any) -> tuple[_core.JointSpline, _core.Trajectory | None]:
    """(spline, trajectory) of a Result, Trajectory or JointSpline (trajectory None for a bare
    JointSpline, which has no task and so no limits); TypeError for anything else."""
    if isinstance(x, _core.Result):
        x = x.trajectory
    if isinstance(x, _core.Trajectory):
        return x.spline, x
    if isinstance(x, _core.JointSpline):
        return x, None
    raise TypeError(f"expected a timejerk Result, Trajectory or JointSpline, got "
                    f"{type(x).__name__}")


def evaluate_spline(spline: _core.JointSpline, t: np.ndarray, derivative: int) -> np.ndarray:
    """Our trajectory's derivative (m, n) [rad/s^derivative] at t (m,) [s], held at rest after
    its end."""
    t = np.clip(np.asarray(t, dtype=float), 0.0, spline.duration)
    return np.asarray(spline.evaluate(t, derivative)).reshape(len(t), spline.dof)


def knots_at(x: Any, t_ns: np.ndarray) -> Knots:
    """Knots of trajectory x at the given whole-nanosecond times (strictly increasing, from 0)."""
    spline, _ = spline_of(x)
    t_ns = np.asarray(t_ns, dtype=np.int64)
    if t_ns.ndim != 1 or len(t_ns) < 2 or t_ns[0] != 0 or np.any(np.diff(t_ns) <= 0):
        raise ValueError("knot times must be (K,) whole nanoseconds, K >= 2, from 0, strictly "
                         "increasing")
    t = t_ns * 1e-9
    return Knots(t_ns, *(evaluate_spline(spline, t, d) for d in range(3)))


# ---- Bernstein pieces (exact algebra; the certified bounds are the core's) ----

def _hermite(h: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """_core.hermite_bernstein over pieces (P, n, m+1) of intervals h (P,) [s]: (P, n, 2m+2)."""
    P, n, m1 = start.shape
    out = _core.hermite_bernstein(np.repeat(h, n), start.reshape(P * n, m1),
                                  end.reshape(P * n, m1))
    return np.asarray(out).reshape(P, n, 2 * m1)


def bernstein_derivative(b: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of d/dt of pieces b (..., d+1) of length h (...,) [s]."""
    d = b.shape[-1] - 1
    return d * np.diff(b, axis=-1) / np.asarray(h, dtype=float)[..., None]


def _elevate(b: np.ndarray, degree: int) -> np.ndarray:
    """The same polynomials (..., d+1) written with degree >= d Bernstein coefficients."""
    while b.shape[-1] - 1 < degree:
        d = b.shape[-1] - 1
        i = np.arange(1, d + 1) / (d + 1)
        inner = i * b[..., :-1] + (1 - i) * b[..., 1:]
        b = np.concatenate([b[..., :1], inner, b[..., -1:]], axis=-1)
    return b


def max_abs_pieces(b: np.ndarray, groups: np.ndarray | None = None, count: int | None = None
             ) -> np.ndarray:
    """The core's certified max |p| of pieces b (..., d+1): per group, or per piece (b's shape
    without its last axis) without groups."""
    flat = np.ascontiguousarray(b.reshape(-1, b.shape[-1]))
    if groups is None:
        return np.asarray(_core.certified_max_abs(flat)[0]).reshape(b.shape[:-1])
    return np.asarray(_core.certified_max_abs(flat, groups, count)[0])


# ---- the executed curve ----

def executed_bernstein(knots: Knots, mode: Interpolation = Interpolation.quintic
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The executed positions as Bernstein pieces: h (K-1,) [s] and coefficients
    (K-1, n, d+1) [rad] of degree 5 (quintic), 3 (cubic) or 1 (linear) on each knot interval."""
    h = np.diff(knots.t_ns) * 1e-9
    m = mode.value
    state = np.stack([knots.q, knots.qd, knots.qdd][:m + 1], axis=-1)  # (K, n, m+1)
    return h, _hermite(h, state[:-1], state[1:])


def jtc_sample(knots: Knots, t: np.ndarray, mode: Interpolation = Interpolation.quintic
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The controller's own evaluation at times t (m,) [s], transcribed from
    ``Trajectory::interpolate_between_points`` (power basis, its coefficient formulas): positions,
    velocities, accelerations (m, n). Before 0 / after the last knot: the first / last knot."""
    t = np.asarray(t, dtype=float)
    tk = knots.t
    i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 2)
    T = (tk[i + 1] - tk[i])[:, None]
    s = np.clip(t - tk[i], 0.0, None)[:, None]
    after = (t >= tk[-1])[:, None]
    s = np.where(after, T, s)
    p0, v0, a0 = knots.q[i], knots.qd[i], knots.qdd[i]
    p1, v1, a1 = knots.q[i + 1], knots.qd[i + 1], knots.qdd[i + 1]
    if mode is Interpolation.linear:
        c = [p0, (p1 - p0) / T]
    elif mode is Interpolation.cubic:
        c = [p0, v0, (-3.0 * p0 + 3.0 * p1 - 2.0 * v0 * T - v1 * T) / T**2,
             (2.0 * p0 - 2.0 * p1 + v0 * T + v1 * T) / T**3]
    else:
        c = [p0, v0, 0.5 * a0,
             (-20.0 * p0 + 20.0 * p1 - 3.0 * a0 * T**2 + a1 * T**2 - 12.0 * v0 * T
              - 8.0 * v1 * T) / (2.0 * T**3),
             (30.0 * p0 - 30.0 * p1 + 3.0 * a0 * T**2 - 2.0 * a1 * T**2 + 16.0 * v0 * T
              + 14.0 * v1 * T) / (2.0 * T**4),
             (-12.0 * p0 + 12.0 * p1 - a0 * T**2 + a1 * T**2 - 6.0 * v0 * T
              - 6.0 * v1 * T) / (2.0 * T**5)]
    pos = sum(ck * s**k for k, ck in enumerate(c))
    vel = sum(k * ck * s**(k - 1) for k, ck in enumerate(c) if k >= 1)
    acc = sum(k * (k - 1) * ck * s**(k - 2) for k, ck in enumerate(c) if k >= 2)
    acc = acc if isinstance(acc, np.ndarray) else np.zeros_like(pos)
    # past the end the controller holds the last point, at rest
    return (np.where(after, knots.q[-1], pos), np.where(after, 0.0, vel),
            np.where(after, 0.0, acc))


def _ours_bernstein(spline: _core.JointSpline, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Our spline on sub-intervals [a, b] (P,) that lie within single spline pieces, as
    Bernstein pieces (P, n, k+1): the degree-k Hermite interpolant of its own derivatives."""
    m = (spline.degree - 1) // 2
    start = np.stack([evaluate_spline(spline, a, d) for d in range(m + 1)], axis=-1)
    end = np.stack([evaluate_spline(spline, b, d) for d in range(m + 1)], axis=-1)
    return _hermite(b - a, start, end)


def knot_deviation(spline: _core.JointSpline, knots: Knots, mode: Interpolation) -> np.ndarray:
    """Certified max |ours - executed| per (knot interval, joint): (K-1, n) [rad]."""
    tk = knots.t
    cuts = np.unique(np.concatenate([tk, spline.times[(spline.times > 0)
                                                     & (spline.times < tk[-1])]]))
    a, b = cuts[:-1], cuts[1:]
    keep = b - a > 1e-12
    a, b = a[keep], b[keep]
    interval = np.clip(np.searchsorted(tk, 0.5 * (a + b)) - 1, 0, len(tk) - 2)
    ours = _ours_bernstein(spline, a, b)
    # the executed piece restricted to [a, b]: its Hermite data at a and b
    m = mode.value
    pieces = executed_bernstein(knots, mode)
    ends = [np.stack(_state_in(knots, pieces, interval, edge)[:m + 1], axis=-1)
            for edge in (a, b)]
    executed = _hermite(b - a, ends[0], ends[1])
    degree = max(ours.shape[-1], executed.shape[-1]) - 1
    diff = _elevate(ours, degree) - _elevate(executed, degree)
    n = spline.dof
    groups = (interval[:, None] * n + np.arange(n)).ravel()
    upper = max_abs_pieces(diff, groups, (len(tk) - 1) * n)
    return upper.reshape(len(tk) - 1, n)


def _state_in(knots: Knots, pieces: tuple[np.ndarray, np.ndarray], interval: np.ndarray,
              t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The executed position, velocity, acceleration (P, n) at t (P,) on the given knot
    intervals (P,) (their right ends included), from the Bernstein pieces."""
    h, coeffs = pieces
    b = coeffs[interval]  # (P, n, d+1)
    hh = h[interval][:, None]
    s = np.repeat((t - knots.t[interval]) / h[interval], b.shape[1])
    P, n, _ = b.shape
    out = []
    for _d in range(3):
        out.append(np.asarray(_core.bernstein_value(np.ascontiguousarray(b.reshape(P * n, -1)),
                                                    s)).reshape(P, n) if b.shape[-1]
                   else np.zeros((P, n)))
        b = bernstein_derivative(b, hh) if b.shape[-1] > 1 else np.zeros((P, n, 0))
    return out[0], out[1], out[2]


#: Rounding of a knot's acceleration step [rad] x (1 + max |q|) / h^2 (about 500 eps: the
#: coefficients' second difference times d (d - 1)); a step below it is the arithmetic's.
ROUNDING_STEP = 1e-13


def knot_jumps(c: np.ndarray, before: np.ndarray | None = None) -> np.ndarray:
    """(K+1, n) steps of a derivative with pieces c (K-1, n, k+1) at the start, at each interior
    knot and at the end: the end coefficient left vs the start coefficient right; before the
    first knot the derivative is `before` (n,) (the motion the trajectory starts from; None:
    rest), and after the last one the controller holds still (0)."""
    start = np.abs(c[:1, :, 0] - (0.0 if before is None else np.asarray(before)[None, :]))
    end = np.abs(c[-1:, :, -1])
    return np.concatenate([start, np.abs(c[1:, :, 0] - c[:-1, :, -1]), end])


def jump_place(steps: np.ndarray) -> str:
    """Where the largest of the (K+1,) steps of knot_jumps is."""
    k = int(np.argmax(steps))
    if k == 0:
        return "at the start (from rest; a degree-3 spline starts with q'' != 0)"
    if k == len(steps) - 1:
        return "at the end (to rest; a degree-3 spline ends with q'' != 0)"
    return f"at knot {k} (the interpolation does not carry this derivative)"


def jump_findings(velocity_jumps: np.ndarray, acceleration_jumps: np.ndarray, knots: Any,
                  h: np.ndarray, jerk_limited: bool) -> list[str]:
    """The violations of the (K+1, n) knot steps of knot_jumps: any velocity step (unbounded
    acceleration), and with a jerk limit any acceleration step beyond the arithmetic's rounding;
    knots: the controller's knots (q, qd, qdd (K+1, n)), h (K,) [s] their spacing."""
    found = []
    velocity_jump, acceleration_jump = velocity_jumps.max(axis=0), acceleration_jumps.max(axis=0)
    for j in np.flatnonzero(velocity_jump > 1e-9 * (1 + np.abs(knots.qd).max())):
        found.append(f"{joint_label(j)} velocity jumps by {velocity_jump[j]:.3g} rad/s "
                     f"{jump_place(velocity_jumps[:, j])} (unbounded acceleration)")
    if jerk_limited:
        # the steps come from the pieces' Bernstein coefficients, whose second difference / h^2
        # rounds by ~ eps |q| / h^2 on a short interval: that much is no step
        short = np.minimum(np.concatenate([h[:1], h]), np.concatenate([h, h[-1:]]))
        rounding = ROUNDING_STEP * (1 + np.abs(knots.q).max()) / short ** 2
        beyond = (acceleration_jumps - rounding[:, None]).max(axis=0)
        for j in np.flatnonzero(beyond > 1e-9 * (1 + np.abs(knots.qdd).max())):
            found.append(f"{joint_label(j)} acceleration jumps by {acceleration_jump[j]:.3g} "
                         f"rad/s^2 {jump_place(acceleration_jumps[:, j])} (unbounded jerk > jmax)")
    return found
