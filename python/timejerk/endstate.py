"""Moving start and end states: their checks against the limits and the state of a trajectory
at a time.

A Task's start_state and end_state ((3, n): velocity [rad/s], acceleration [rad/s^2], jerk
[rad/s^3]) are the spline's boundary rows; the core plans and certifies with them. What is
checked here is what the core cannot word: a state already beyond a limit (``check_end_states``,
before planning) and a plan that found nothing within the limits from a moving state
(``require_within``, after), both as ``BoundaryStateError`` naming the joint, the quantity and the
excess.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from timejerk.errors import LIMIT_NAMES, UNITS, BoundaryStateError, joint_label

QUANTITIES = ("velocity", "acceleration", "jerk")
# The Task settings of the moving ends: (n,) joint values each, None for zero.
END_STATE_KEYS = tuple(f"{end}_{quantity}" for end in ("start", "end") for quantity in QUANTITIES)
# A state within this relative excess of its limit counts as on it: a state sampled from a
# certified trajectory may touch its limit up to the certificate's own rounding.
ON_LIMIT = 1e-9
CHECK_RATE = 1000.0  # [Hz] of the check that words a torque excess (its bound is certified)


def limits_of(task: Any) -> list[np.ndarray | None]:
    """(vmax, amax, jmax or None) of the task, (n,) each."""
    return [np.asarray(task.vmax), np.asarray(task.amax),
            None if task.jmax is None else np.asarray(task.jmax)]


def _error(end: str, joint: int, quantity: str, value: float, limit: float, names,
           why: str) -> BoundaryStateError:
    unit = UNITS[quantity]
    message = (f"{end} state: {joint_label(joint, names)} {quantity} {value:.6g} {unit} "
               f"{why} {LIMIT_NAMES[quantity]} {limit:.6g} by {abs(value) - limit:.3g} {unit}")
    return BoundaryStateError(message, end, joint, quantity, float(value), float(limit))


def check_end_states(task: Any) -> None:
    """BoundaryStateError for the first start or end state value beyond its limit (the largest
    relative excess of all)."""
    worst = None
    for end, state in (("start", task.start_state), ("end", task.end_state)):
        for row, (quantity, limit) in enumerate(zip(QUANTITIES, limits_of(task))):
            if limit is None:
                continue
            ratio = np.abs(state[row]) / limit
            j = int(np.argmax(ratio))
            if ratio[j] > 1 + ON_LIMIT and (worst is None or ratio[j] > worst[0]):
                worst = (ratio[j], end, j, quantity, state[row][j], limit[j])
    if worst is not None:
        _, end, j, quantity, value, limit = worst
        raise _error(end, j, quantity, value, limit, task.joint_names, "exceeds")


def require_within(result: Any) -> Any:
    """result, unless its task has a moving end and the plan is not within the limits: then
    BoundaryStateError naming the joint and quantity (velocity, acceleration, jerk or torque) of
    the largest certified excess relative to its limit (which the moving state forced: the same
    path at rest can always be slowed down)."""
    task = result.trajectory.task
    if result.feasible or not task.moving:
        return result
    e = result.evaluation
    worst = None
    for quantity, peaks, limit in zip(QUANTITIES, (e.max_velocity, e.max_acceleration,
                                                   e.max_jerk), limits_of(task)):
        if limit is None:
            continue
        ratio = np.asarray(peaks) / limit
        j = int(np.argmax(ratio))
        if worst is None or ratio[j] > worst[0]:
            worst = (ratio[j], j, quantity, peaks[j], limit[j])
    if task.torque_max is not None:  # the torques' certified bound (the evaluation has none)
        ratio = np.asarray(result.trajectory.check(CHECK_RATE).torque_bound)
        j = int(np.argmax(ratio))
        if ratio[j] > worst[0]:
            tau_max = np.asarray(task.torque_max)
            worst = (ratio[j], j, "torque", ratio[j] * tau_max[j], tau_max[j])
    _, j, quantity, value, limit = worst
    end = "start" if np.any(task.start_state) else "end"
    raise _error(end, j, quantity, value, limit, task.joint_names,
                 "cannot be followed along the path: the best plan found reaches a peak "
                 "above")


def require_on_path(result: Any, deviation: float, tolerance: float) -> Any:
    """result, unless its task has a moving end and its certified path deviation [rad] exceeds
    tolerance [rad]: a moving start not along the path leaves it, and a fast one overshoots a
    stop; then BoundaryStateError with quantity "path deviation" (joint -1: the distance is
    over all joints)."""
    task = result.trajectory.task
    if not task.moving or deviation <= tolerance:
        return result
    end = "start" if np.any(task.start_state) else "end"
    message = (f"{end} state cannot be followed along the path: the best plan found leaves it "
               f"by {deviation:.3g} rad (certified), more than the path tolerance "
               f"{tolerance:.3g} rad by {deviation - tolerance:.3g} rad; give a path that "
               "starts along the motion, a larger path_tolerance, or knots='waypoints'")
    raise BoundaryStateError(message, end, -1, "path deviation", float(deviation),
                             float(tolerance))


def state_at(trajectory: Any, t: float) -> np.ndarray:
    """(4, n) the state of `trajectory` (a Trajectory) at time t in [0, T]: position [rad],
    velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3], from its spline (exact)."""
    spline = trajectory.spline
    times = np.array([float(t)])
    return np.vstack([spline.evaluate(times, d)[0] for d in range(4)])
