"""What a robot controller executes from exported knots, certified over continuous time.

``certify_controller`` takes the curve ros2_controllers' joint_trajectory_controller (JTC)
rebuilds from the knots (``timejerk.certify.executed``: quintic, cubic or linear pieces between
whole-nanosecond knots, in exact Bernstein form) and bounds |q'|, |q''|, |q'''| and its
deviation from our trajectory with the core's certified-range kernel
(``_core.certified_max_abs`` and ``certified_range``, the branch and bound of the planner's
splines, with its one tolerance ``CERTIFIED_RELATIVE_TOLERANCE``; upper bounds never below the
true maxima). ``controller_knots`` chooses the knots: our own waypoints, or a uniform
``rate_hz`` grid, refined by halving every interval whose executed curve breaks a limit (or
``max_deviation``) until every limit holds.

The executed curve's names (``Knots``, ``Interpolation``, ``jtc_sample``, ...) are re-exported
here, where the exporters import them. ``timejerk.certify.servoj`` does the same for a URScript
``servoj`` stream (one setpoint per controller period h).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify.executed import (NS, ROUNDING_STEP, Interpolation, Knots, as_interpolation,
                                       bernstein_derivative, evaluate_spline, executed_bernstein,
                                       jtc_sample, jump_findings, jump_place, knot_deviation,
                                       knot_jumps, knots_at, max_abs_pieces, spline_of)
from timejerk.errors import ControllerLimitError, exceeds, joint_label, leaves, shown
from timejerk.io.values import check_rate, integer, optional_number

__all__ = [
    # the executed curve (timejerk.certify.executed), where the exporters import it
    "NS", "ROUNDING_STEP", "Interpolation", "Knots", "as_interpolation", "bernstein_derivative",
    "evaluate_spline", "executed_bernstein", "jtc_sample", "jump_findings", "jump_place",
    "knot_deviation", "knot_jumps", "knots_at", "max_abs_pieces", "spline_of",
    # the knots and their certificate
    "MIN_KNOT_RATE_HZ", "knot_rate", "default_times", "position_range", "Verdict",
    "ControllerCertificate", "ControllerLimitError", "limits_of", "certify_controller",
    "controller_knots",
]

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


def position_range(x: Any) -> tuple[np.ndarray, np.ndarray]:
    """Certified (lowest, highest) position (n,) [rad] of trajectory x over continuous time
    (``JointSpline.position_range``: the core's kernel over the spline's own pieces)."""
    spline, _ = spline_of(x)
    lohi = np.asarray(spline.position_range())
    return lohi[:, 0].copy(), lohi[:, 1].copy()


class Verdict:
    """within_limits and its words, for the certificates below."""

    violations: list[str]

    @property
    def within_limits(self) -> bool:
        """True when no limit is broken (no violations)."""
        return not self.violations

    def verdict(self) -> str:
        """'within limits', or 'EXCEEDS ' and the violations."""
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
    """(vmax, amax, jmax), each (n,) [rad/s^r] or None: the given value (one number or one per
    joint) or else the trajectory's task's; ValueError naming a limit that is not > 0."""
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
