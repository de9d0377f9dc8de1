"""The check every export makes first: ``Trajectory.check`` against the task's limits.

Its own module so that each writer (timejerk.io.export, timejerk.io.ros) uses it without importing
the other. The verdict is the core's ``TrajectoryCheck.within_limits`` (every limit of the task,
position limits included); ``violations`` only words it (timejerk.errors).
"""

from __future__ import annotations

import math
import numbers
from typing import Any

from timejerk import _core
from timejerk.errors import TrajectoryLimitError, exceeds, joint_label, leaves
from timejerk.errors import shown

MAX_RATE_HZ = 10_000.0  # [Hz] export sample rates: 20x the fastest UR controller (500 Hz)

__all__ = ["TrajectoryLimitError", "check", "check_rate", "trajectory_of", "violations"]


def trajectory_of(x: Any) -> _core.Trajectory:
    """The Trajectory of a Result or Trajectory; TypeError otherwise."""
    if isinstance(x, _core.Trajectory):
        return x
    if isinstance(x, _core.Result):
        return x.trajectory
    raise TypeError(f"expected a timejerk.Result or timejerk.Trajectory, got {type(x).__name__}")


def violations(check: _core.TrajectoryCheck, task: _core.Task) -> list[str]:
    """The words of what exceeds a limit, e.g. 'joint 2 acceleration 2.13 rad/s^2 > amax 2'
    (empty when check.within_limits)."""
    if check.within_limits:
        return []
    ev = check.certified
    found = []
    for quantity, certified, sampled, lim in (
            ("velocity", ev.max_velocity, check.sampled_max_velocity, task.vmax),
            ("acceleration", ev.max_acceleration, check.sampled_max_acceleration, task.amax),
            ("jerk", ev.max_jerk, check.sampled_max_jerk, task.jmax)):
        found += exceeds(quantity, [max(c, s) for c, s in zip(certified, sampled)], lim)
    lohi, limits = check.position_range, check.position_limits
    found += leaves(lohi[:, 0], lohi[:, 1], limits[:, 0], limits[:, 1], task.joint_names)
    if task.jmax is not None:  # the robot rests outside [0, T]: a step there is unbounded jerk
        step = check.end_acceleration_step
        for j in range(len(step)):
            if step[j] > END_STEP_TOLERANCE * task.amax[j]:
                found.append(f"{joint_label(j)} acceleration steps by {step[j]:.6g} rad/s^2 from "
                             "or to rest at the start or end (unbounded jerk > jmax; degree "
                             f"{task.degree} fixes only the end velocity: plan with degree 5 or 7)")
    return found or ["certified maxima"]


END_STEP_TOLERANCE = _core.END_STEP_TOLERANCE


def check(x: Any, rate_hz: float = 1000.0) -> _core.TrajectoryCheck:
    """``Trajectory.check(rate_hz)``; TrajectoryLimitError naming every violation if not within."""
    trajectory = trajectory_of(x)
    result = trajectory.check(rate_hz)
    if not result.within_limits:
        raise TrajectoryLimitError("the trajectory exceeds its limits (" +
                                   "; ".join(violations(result, trajectory.task)) +
                                   "): not exported")
    return result


def check_rate(rate_hz: float, name: str = "rate_hz") -> float:
    """rate_hz itself when finite and in (0, MAX_RATE_HZ] [Hz]; else ValueError naming `name`."""
    if isinstance(rate_hz, bool) or not isinstance(rate_hz, numbers.Real):
        raise ValueError(f"{name} must be a number [Hz], got {shown(rate_hz)}")
    if not (math.isfinite(rate_hz) and 0 < rate_hz <= MAX_RATE_HZ):
        raise ValueError(f"{name} must be finite and in (0, {MAX_RATE_HZ:g}] Hz, got {shown(rate_hz)}")
    return float(rate_hz)
