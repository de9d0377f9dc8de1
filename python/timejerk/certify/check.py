"""The check every export makes first: ``Trajectory.check`` against the task's limits.

Its own module so that each writer (timejerk.io.export, timejerk.io.ros) uses it without importing the
other.
"""

from __future__ import annotations

import math
import numbers
from typing import Any

from timejerk import _core
from timejerk.io.files import shown

MAX_RATE_HZ = 10_000.0  # [Hz] export sample rates: 20x the fastest UR controller (500 Hz)
# samples of one check (~200 B each: 400 MB, a few seconds); 2000 s at the usual 1 kHz
MAX_CHECK_SAMPLES = 2_000_000

__all__ = ["TrajectoryLimitError", "check", "violations"]


class TrajectoryLimitError(_core.Error):
    """The trajectory exceeds a joint limit; nothing was written."""


def _trajectory(x: Any) -> _core.Trajectory:
    if isinstance(x, _core.Trajectory):
        return x
    if isinstance(x, _core.Result):
        return x.trajectory
    raise TypeError(f"expected a timejerk.Result or timejerk.Trajectory, got {type(x).__name__}")


def violations(check: _core.TrajectoryCheck, task: _core.Task) -> list[str]:
    """What exceeds a limit, e.g. 'joint 2 acceleration 2.13 rad/s^2 > amax 2'."""
    ev = check.certified
    rows = [("velocity", ev.max_velocity, check.sampled_max_velocity, task.vmax, "vmax", "rad/s"),
            ("acceleration", ev.max_acceleration, check.sampled_max_acceleration, task.amax,
             "amax", "rad/s^2")]
    if task.jmax is not None:
        rows.append(("jerk", ev.max_jerk, check.sampled_max_jerk, task.jmax, "jmax", "rad/s^3"))
    found = []
    for quantity, certified, sampled, lim, name, unit in rows:
        for j in range(len(lim)):
            peak = max(certified[j], sampled[j])
            if not peak <= lim[j]:
                found.append(f"joint {j + 1} {quantity} {peak:.6g} {unit} > {name} {lim[j]:.6g}")
    if task.jmax is not None:  # the robot rests outside [0, T]: a step there is unbounded jerk
        step = check.end_acceleration_step
        for j in range(len(step)):
            if step[j] > 1e-9 * task.amax[j]:
                found.append(f"joint {j + 1} acceleration steps by {step[j]:.6g} rad/s^2 from "
                             "or to rest at the start or end (unbounded jerk > jmax; degree "
                             f"{task.degree} fixes only the end velocity: plan with degree 5 or 7)")
    return found


def check(x: Any, rate_hz: float = 1000.0) -> _core.TrajectoryCheck:
    """``Trajectory.check(rate_hz)``; TrajectoryLimitError naming every violation if not within."""
    trajectory = _trajectory(x)
    check_samples(trajectory, rate_hz)
    result = trajectory.check(rate_hz)
    found = violations(result, trajectory.task)
    if not result.within_limits or found:
        raise TrajectoryLimitError("the trajectory exceeds its limits (" + (
            "; ".join(found) or "certified maxima") + "): not exported")
    return result


def check_samples(trajectory: _core.Trajectory, rate_hz: float, name: str = "rate_hz") -> int:
    """The sample count of ``trajectory.check(rate_hz)``, computed before any work; ValueError
    naming `name` beyond MAX_CHECK_SAMPLES, saying how far to lower the rate."""
    rate = check_rate(rate_hz, name)
    duration = trajectory.duration
    count = math.floor(duration * rate) + 2
    if count > MAX_CHECK_SAMPLES:
        most = (MAX_CHECK_SAMPLES - 2) / duration
        raise ValueError(f"the trajectory lasts {duration:.6g} s: its check at {rate:g} Hz needs "
                         f"{count:.3g} samples, more than the {MAX_CHECK_SAMPLES:g} allowed; lower "
                         f"the check rate ({name}) to {most:.3g} Hz or less, or raise the limits")
    return count


def checked(x: Any, rate_hz: float = 1000.0, name: str = "rate_hz") -> _core.TrajectoryCheck:
    """``Trajectory.check(rate_hz)`` with the sample count bounded first (check_samples), with
    no verdict: the caller reports it (a CLI prints the result first)."""
    trajectory = _trajectory(x)
    check_samples(trajectory, rate_hz, name)
    return trajectory.check(rate_hz)


def check_rate(rate_hz: float, name: str = "rate_hz") -> float:
    """rate_hz itself when finite and in (0, MAX_RATE_HZ] [Hz]; else ValueError naming `name`."""
    if isinstance(rate_hz, bool) or not isinstance(rate_hz, numbers.Real):
        raise ValueError(f"{name} must be a number [Hz], got {shown(rate_hz)}")
    if not (math.isfinite(rate_hz) and 0 < rate_hz <= MAX_RATE_HZ):
        raise ValueError(f"{name} must be finite and in (0, {MAX_RATE_HZ:g}] Hz, got {shown(rate_hz)}")
    return float(rate_hz)
