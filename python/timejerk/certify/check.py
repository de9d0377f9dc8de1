"""The check every export makes first: ``Trajectory.check`` against the task's limits.

Its own module so that each writer (timejerk.io.export, timejerk.io.ros) uses it without importing
the other. The verdict is the core's ``TrajectoryCheck.within_limits`` (every limit of the task,
position limits included); ``violations`` only words it (timejerk.errors).
"""

from __future__ import annotations

import math
from typing import Any

from timejerk import _core
from timejerk.errors import TrajectoryLimitError, exceeds, joint_label, leaves
from timejerk.io.values import check_rate

# samples of one check (~200 B each: 400 MB, a few seconds); 2000 s at the usual 1 kHz
MAX_CHECK_SAMPLES = 2_000_000

__all__ = ["TrajectoryLimitError", "check", "check_rate", "held", "trajectory_of", "violations"]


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
    if task.robot is not None and task.tool_speed_max is not None \
            and check.tool_speed.certified > task.tool_speed_max:
        found.append(f"certified tool speed {check.tool_speed.certified:.6g} m/s > "
                     f"tool_speed_max {task.tool_speed_max:g} m/s "
                     f"(t = {check.tool_speed.time:.4g} s)")
    if task.robot is not None and task.tool_acceleration_max is not None \
            and check.tool_acceleration.certified > task.tool_acceleration_max:
        found.append(f"certified tool acceleration {check.tool_acceleration.certified:.6g} m/s^2 "
                     f"> tool_acceleration_max {task.tool_acceleration_max:g} m/s^2 "
                     f"(t = {check.tool_acceleration.time:.4g} s)")
    for band in check.process:
        if band.ripple > 0.01:
            found.append(f"certified ripple {100 * band.ripple:.4g} % > 1 % on the process "
                         f"segment path.segments[{band.segment}] at {band.speed:g} m/s (tool "
                         f"speed {band.minimum:.6g}..{band.maximum:.6g} m/s)")
    deviation = check.certified_deviation
    if task.tolerance is not None and deviation.position > task.tolerance:
        found.append(f"certified Cartesian deviation {1e3 * deviation.position:.4g} mm > "
                     f"tolerance {1e3 * task.tolerance:.4g} mm")
    if (task.orientation_tolerance is not None
            and deviation.orientation > task.orientation_tolerance):
        found.append(f"certified orientation deviation {deviation.orientation:.4g} rad > "
                     f"orientation_tolerance {task.orientation_tolerance:.4g} rad")
    return found or ["certified maxima"]


END_STEP_TOLERANCE = _core.END_STEP_TOLERANCE


def check(x: Any, rate_hz: float = 1000.0) -> _core.TrajectoryCheck:
    """``Trajectory.check(rate_hz)``; TrajectoryLimitError naming every violation if not within."""
    trajectory = trajectory_of(x)
    check_samples(trajectory, rate_hz)
    return held(trajectory, trajectory.check(rate_hz))


def held(trajectory: _core.Trajectory, result: _core.TrajectoryCheck) -> _core.TrajectoryCheck:
    """`result` (a check of `trajectory` already made: one per run) when within its limits;
    TrajectoryLimitError naming every violation otherwise (the verdict of check())."""
    if not result.within_limits:
        raise TrajectoryLimitError("the trajectory exceeds its limits (" +
                                   "; ".join(violations(result, trajectory.task)) +
                                   "): not exported")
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
    trajectory = trajectory_of(x)
    check_samples(trajectory, rate_hz, name)
    return trajectory.check(rate_hz)
