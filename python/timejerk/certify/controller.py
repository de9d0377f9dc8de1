"""What a robot controller executes from exported knots, certified over continuous time.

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

``certify_controller`` builds exactly that piecewise polynomial from the knots, converts every
piece to Bernstein form and bounds |q'|, |q''|, |q'''| and its deviation from our trajectory
with the core's certified-range kernel (``_core.certified_max_abs`` and ``certified_range``,
the branch and bound of the planner's splines, with its one tolerance
``CERTIFIED_RELATIVE_TOLERANCE``; upper bounds never below the true maxima). ``controller_knots``
chooses the knots: our own waypoints, or a uniform ``rate_hz`` grid, refined by halving every
interval whose executed curve breaks a limit (or ``max_deviation``) until every limit holds.

``timejerk.certify.servoj`` does the same for a URScript ``servoj`` stream (one setpoint per
controller period h).
"""

from __future__ import annotations

import dataclasses
import enum
import math
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.io.values import check_rate
from timejerk.errors import ControllerLimitError, exceeds, joint_label, leaves, shown
from timejerk.io.values import integer, optional_number

NS = 1_000_000_000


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
        return len(self.t_ns)


def spline_of(x: Any) -> tuple[_core.JointSpline, _core.Trajectory | None]:
    if isinstance(x, _core.Result):
        x = x.trajectory
    if isinstance(x, _core.Trajectory):
        return x.spline, x
    if isinstance(x, _core.JointSpline):
        return x, None
    raise TypeError(f"expected a timejerk Result, Trajectory or JointSpline, got "
                    f"{type(x).__name__}")


def evaluate_spline(spline: _core.JointSpline, t: np.ndarray, derivative: int) -> np.ndarray:
    """Our trajectory at t (m,) [s], held at rest after its end."""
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


MIN_KNOT_RATE_HZ = 1e-3  # [Hz] a knot at least every 1000 s: 1 / rate stays a whole-ns step


def knot_rate(rate_hz: Any, name: str = "rate_hz") -> float:
    """rate_hz when it is a knot rate in [MIN_KNOT_RATE_HZ, MAX_RATE_HZ] [Hz]; else a ValueError
    naming `name`."""
    rate = check_rate(rate_hz, name)
    if rate < MIN_KNOT_RATE_HZ:
        raise ValueError(f"{name} must be at least {MIN_KNOT_RATE_HZ:g} Hz (one knot per "
                         f"{1 / MIN_KNOT_RATE_HZ:g} s), got {rate_hz!r}")
    return rate


def default_times(x: Any, rate_hz: float | None = None) -> np.ndarray:
    """Knot times [ns]: our waypoint times (rate_hz None), or 0, 1/rate_hz, ... and the end."""
    spline, _ = spline_of(x)
    end = math.ceil(spline.duration * NS)  # never before the end: the controller then holds
    if rate_hz is None:
        t_ns = np.round(spline.times[:-1] * NS).astype(np.int64)
    else:
        rate_hz = knot_rate(rate_hz)
        step = NS / float(rate_hz)
        t_ns = np.round(np.arange(0, math.ceil(spline.duration * rate_hz)) * step)
        t_ns = t_ns.astype(np.int64)
    t_ns = np.unique(np.append(t_ns[t_ns < end], end))
    return t_ns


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


def position_range(x: Any) -> tuple[np.ndarray, np.ndarray]:
    """Certified (lowest, highest) position (n,) [rad] of trajectory x over continuous time
    (``JointSpline.position_range``: the core's kernel over the spline's own pieces)."""
    spline, _ = spline_of(x)
    lohi = np.asarray(spline.position_range())
    return lohi[:, 0].copy(), lohi[:, 1].copy()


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


class Verdict:
    """within_limits and its words, for the certificates below."""

    violations: list[str]

    @property
    def within_limits(self) -> bool:
        return not self.violations

    def verdict(self) -> str:
        return "within limits" if self.within_limits else "EXCEEDS " + "; ".join(self.violations)


@dataclasses.dataclass(frozen=True)
class ControllerCertificate(Verdict):
    """What the controller executes from ``knots`` with ``interpolation``, certified over
    continuous time: maxima (n,) of |q'| [rad/s], |q''| [rad/s^2], |q'''| [rad/s^3] of the
    executed curve (upper bounds, never below the true maxima; within one piece for q''' and,
    in cubic mode, q''), the largest jump of q'' (n,) [rad/s^2] in ``acceleration_jump`` and of
    q' [rad/s] in ``velocity_jump`` at a knot or at the start and end, where the controller
    holds still before and after (a step from or to rest: degree-3 splines, whose acceleration
    is not 0 there, cubic knots, linear knots' velocity); a velocity jump is always a
    violation, an acceleration jump when a jmax is given (a step is an unbounded jerk); its
    deviation from our trajectory (n,) [rad], its certified position range (n, 2) [rad]
    (lowest, highest; as TrajectoryCheck.position_range), per-interval maxima (K-1, n) and the
    violations of the limits it was checked against."""

    interpolation: Interpolation
    knots: Knots
    max_velocity: np.ndarray
    max_acceleration: np.ndarray
    max_jerk: np.ndarray
    velocity_jump: np.ndarray
    acceleration_jump: np.ndarray
    max_deviation: np.ndarray
    position_range: np.ndarray
    interval_maxima: dict[str, np.ndarray]
    violations: list[str]

    def summary(self) -> str:
        """One line for a report."""
        state = self.verdict()
        return (f"controller ({self.interpolation.name}, {len(self.knots)} knots): max deviation "
                f"{self.max_deviation.max():.3g} rad, {state}")


def limits_of(trajectory: _core.Trajectory | None, vmax, amax, jmax, n: int):
    def vec(name: str, value, fallback):
        if value is None:
            value = fallback
        if value is None:
            return None
        arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
        if not np.all(arr > 0):
            raise ValueError(f"{name} must be > 0, got {shown(value)}")
        return arr
    task = trajectory.task if trajectory is not None else None
    return (vec("vmax", vmax, None if task is None else task.vmax),
            vec("amax", amax, None if task is None else task.amax),
            vec("jmax", jmax, None if task is None else task.jmax))


def _positionlimits_of(trajectory: _core.Trajectory | None, lower, upper, n: int):
    """The tighter of the task's position limits (Task.position_limits: the robot's and
    joint_limits.yaml's, resolved once by timejerk.limits) and lower, upper (n,) [rad]; None
    where there are none."""
    def vec(name: str, value):
        if value is None:
            return None
        arr = np.array(np.broadcast_to(np.asarray(value, dtype=float), (n,)))
        if np.any(np.isnan(arr)):
            raise ValueError(f"{name} must be numbers [rad], got {shown(value)}")
        return arr
    lower, upper = vec("lower", lower), vec("upper", upper)
    if trajectory is not None:
        limits = np.asarray(trajectory.task.position_limits)
        lower = limits[:, 0] if lower is None else np.maximum(lower, limits[:, 0])
        upper = limits[:, 1] if upper is None else np.minimum(upper, limits[:, 1])
    return lower, upper


def certify_controller(x: Any, knots: Knots | None = None,
                       interpolation: str | Interpolation = Interpolation.quintic,
                       vmax=None, amax=None, jmax=None, max_deviation: float | None = None,
                       lower=None, upper=None) -> ControllerCertificate:
    """Certificate of the curve JTC executes from ``knots`` (default: our waypoints) of x (a
    Result, Trajectory or JointSpline), against vmax, amax, jmax (default: the task's; a
    JointSpline needs them given), max_deviation [rad] (None: not a limit) and the position
    limits lower, upper (n,) [rad] beside the task's (Task.position_limits: the robot's and
    joint_limits.yaml's), whichever is tighter."""
    spline, trajectory = spline_of(x)
    mode = as_interpolation(interpolation)
    if knots is None:
        knots = knots_at(spline, default_times(spline))
    n = spline.dof
    vmax, amax, jmax = limits_of(trajectory, vmax, amax, jmax, n)
    h, pos = executed_bernstein(knots, mode)
    K1 = len(h)
    maxima: dict[str, np.ndarray] = {}
    b = pos
    for name in ("velocity", "acceleration", "jerk"):
        b = bernstein_derivative(b, h[:, None]) if b.shape[-1] > 1 else np.zeros((K1, n, 1))
        maxima[name] = max_abs_pieces(b)  # (K1, n): per knot interval
    vel = bernstein_derivative(pos, h[:, None])
    acc = bernstein_derivative(vel, h[:, None]) if vel.shape[-1] > 1 else np.zeros((K1, n, 1))
    # a moving start enters from its start state (the motion before it), not from rest
    start = None if trajectory is None else np.asarray(trajectory.task.start_state)
    velocity_jumps = knot_jumps(vel, None if start is None else start[0])
    acceleration_jumps = knot_jumps(acc, None if start is None else start[1])
    velocity_jump, acceleration_jump = velocity_jumps.max(axis=0), acceleration_jumps.max(axis=0)
    deviation = knot_deviation(spline, knots, mode)
    maxima["deviation"] = deviation
    lowest, highest = (np.asarray(v) for v in _core.certified_range(
        np.ascontiguousarray(pos.reshape(K1 * n, -1)), np.tile(np.arange(n), K1), n))
    lower, upper = _positionlimits_of(trajectory, lower, upper, n)
    found = leaves(lowest, highest, lower, upper)
    names = [joint_label(j) for j in range(n)]
    for quantity, lim in (("velocity", vmax), ("acceleration", amax), ("jerk", jmax)):
        found += exceeds(quantity, maxima[quantity].max(axis=0), lim)
    found += jump_findings(velocity_jumps, acceleration_jumps, knots, h, jmax is not None)
    peak_dev = deviation.max(axis=0)
    if max_deviation is not None:
        for j in np.flatnonzero(peak_dev > max_deviation):
            found.append(f"{names[j]} deviates {peak_dev[j]:.3g} rad > max_deviation "
                         f"{max_deviation:.3g}")
    return ControllerCertificate(
        mode, knots, maxima["velocity"].max(axis=0), maxima["acceleration"].max(axis=0),
        maxima["jerk"].max(axis=0), velocity_jump, acceleration_jump, peak_dev,
        np.column_stack([lowest, highest]), maxima, found)


def controller_knots(x: Any, rate_hz: float | None = None,
                     interpolation: str | Interpolation = Interpolation.quintic,
                     vmax=None, amax=None, jmax=None, max_deviation: float | None = None,
                     max_knots: int = 100_000, max_rounds: int = 24, lower=None,
                     upper=None) -> ControllerCertificate:
    """Knots whose executed curve keeps every limit: start from our waypoints (or the rate_hz
    grid) and halve each interval whose executed curve exceeds a limit or max_deviation [rad],
    until none does. ControllerLimitError when our trajectory itself exceeds a limit, or that
    needs more than max_knots knots or max_rounds halvings (a trajectory that touches a limit:
    plan with a small margin), or cannot help (velocity jumps of positions-only knots, a
    degree-3 acceleration step at the start or end with a jmax, positions beyond lower, upper
    (n,) [rad] or the robot's limits)."""

    spline, trajectory = spline_of(x)
    mode = as_interpolation(interpolation)
    max_deviation = optional_number(max_deviation, "max_deviation", positive=True, unit="rad")
    max_knots = integer(max_knots, "max_knots", 2, 10_000_000)
    if rate_hz is not None:
        rate = knot_rate(rate_hz)
        if math.ceil(spline.duration * rate) + 1 > max_knots:
            raise ValueError(f"rate_hz {rate:g} Hz over {spline.duration:.6g} s gives more than "
                             f"max_knots = {max_knots} knots; lower the rate")
    n = spline.dof
    lims = limits_of(trajectory, vmax, amax, jmax, n)
    for d, (name, lim) in enumerate(zip(("vmax", "amax", "jmax"), lims), start=1):
        ours = spline.max_abs(d)
        if lim is not None and np.any(ours > lim):
            j = int(np.argmax(ours / lim))
            raise ControllerLimitError(f"the trajectory itself exceeds {name} on joint {j + 1} "
                                       f"({ours[j]:.6g} > {lim[j]:.6g}): no knots can help")
    t_ns = default_times(spline, rate_hz)
    for halvings in range(max_rounds + 1):
        cert = certify_controller(x, knots_at(spline, t_ns), mode, *lims, max_deviation,
                                  lower=lower, upper=upper)
        if cert.within_limits:
            return cert
        if halvings == max_rounds:
            break
        bad = np.zeros(len(t_ns) - 1, dtype=bool)
        for key, lim in zip(("velocity", "acceleration", "jerk"), lims):
            if lim is not None:
                bad |= np.any(cert.interval_maxima[key] > lim, axis=1)
        if max_deviation is not None:
            bad |= np.any(cert.interval_maxima["deviation"] > max_deviation, axis=1)
        gaps = np.diff(t_ns)
        bad &= gaps >= 2
        if not bad.any() or len(t_ns) + bad.sum() > max_knots:
            raise ControllerLimitError(
                f"the {mode.name} curve the controller executes keeps no knot spacing within the "
                f"limits ({len(t_ns)} knots): " + "; ".join(cert.violations))
        middle = t_ns[:-1][bad] + gaps[bad] // 2
        t_ns = np.sort(np.concatenate([t_ns, middle]))
    raise ControllerLimitError(
        f"the {mode.name} curve the controller executes still breaks a limit after "
        f"{max_rounds} halvings ({len(t_ns)} knots; the trajectory is too close to a limit: "
        "plan with a small margin): " + "; ".join(cert.violations))
