"""One limit resolution: arguments -> MoveIt's joint_limits.yaml -> the URDF, resolved once.

``resolve`` gives the one ``Limits`` value a run uses: the planner (its Task's vmax, amax, jmax
and position_limits settings), the trajectory's check and every export read the limits from that
Task, so a run cannot certify with one set of limits and export with another.

Per joint, from the first source that has one: the argument (one number or one per joint), the
joint_limits.yaml (``joint_limits=``), the URDF's ``<limit velocity>`` (velocity only). The
velocity and acceleration scaling factors (MoveIt's; default the file's
``default_*_scaling_factor``, else 1) multiply the velocity and acceleration limits whatever
their source; jerk limits are not scaled. Position limits: the tighter of the robot's (URDF) and
the file's.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.io.joint_limits import JointLimits, joint_limits_of, scaling
from timejerk.io.values import check_limit, limit_array, number

NO_JERK_LIMIT = 1e15  # [rad/s^3] for a joint without a jerk limit when others have one

__all__ = ["Limits", "NO_JERK_LIMIT", "resolve"]


@dataclasses.dataclass(frozen=True)
class Limits:
    """The resolved limits of n joints: vmax [rad/s], amax [rad/s^2] (n,), jmax [rad/s^3] (n,)
    or None, position_limits (n, 2) lower, upper [rad] (+-inf where no source has one), and the
    joint_limits.yaml read (or None)."""

    vmax: np.ndarray
    amax: np.ndarray
    jmax: np.ndarray | None
    position_limits: np.ndarray
    file: JointLimits | None

    def task_settings(self) -> dict[str, Any]:
        """The Task settings that carry these limits (vmax, amax, jmax, position_limits)."""
        return {"vmax": self.vmax, "amax": self.amax, "jmax": self.jmax,
                "position_limits": self.position_limits}


def _per_joint(name: str, value: Any, n: int) -> np.ndarray | None:
    return None if value is None else limit_array(value, name, n)


def _in_range(quantity: str, limit: np.ndarray, names: Sequence[str], scale: float) -> None:
    """ValueError naming the joint whose (scaled) limit is outside values.LIMIT_RANGE."""
    detail = f" (after the scaling factor {scale:g})" if scale != 1 else ""
    for j, value in enumerate(limit.tolist()):
        check_limit(value, f"{quantity} of joint {j + 1} ({names[j]})", quantity, detail)


def check_weights(a: Any, b: Any) -> tuple[float, float]:
    """(a, b) as floats: finite, >= 0, not both 0 (the fitness a T + b J would be 0 for every
    timing); ValueError naming them."""
    a, b = number(a, "a", nonnegative=True), number(b, "b", nonnegative=True)
    if a == 0 and b == 0:
        raise ValueError("a and b are both 0: the fitness a T + b J is 0 for every timing; "
                         "give a > 0 (time) or b > 0 (jerk)")
    return a, b


def resolve(names: Sequence[str], robot: _core.Robot | None = None, *, vmax=None, amax=None,
            jmax=None, joint_limits: Any = None, velocity_scaling: float | None = None,
            acceleration_scaling: float | None = None, urdf: str | None = None) -> Limits:
    """The Limits of the joints `names` from the sources in the module docstring's order;
    ValueError naming the joint that has no velocity or acceleration limit from any of them.
    joint_limits: a joint_limits.yaml path, its parsed dict or a JointLimits; urdf: the robot's
    URDF, whose other joints (a gripper's) the file may list."""
    n = len(names)
    file = joint_limits_of(joint_limits, names, urdf, velocity_scaling=velocity_scaling,
                           acceleration_scaling=acceleration_scaling)
    v_scale = file.velocity_scaling if file else scaling("velocity_scaling", velocity_scaling, 1)
    a_scale = file.acceleration_scaling if file else scaling("acceleration_scaling",
                                                             acceleration_scaling, 1)
    out = []
    for quantity, given, scale, from_file, fallback in (
            ("vmax", vmax, v_scale, None if file is None else file.vmax / v_scale,
             None if robot is None else robot.velocity_limits),
            ("amax", amax, a_scale, None if file is None else file.amax / a_scale, None),
            ("jmax", jmax, 1.0, None if file is None else file.jmax, None)):
        limit = np.full(n, math.inf)
        given = _per_joint(quantity, given, n)
        for source in (fallback, from_file, given):  # later sources win
            if source is not None:
                limit = np.where(np.isfinite(source), source, limit)
        limit = limit * scale
        _in_range(quantity, limit, names, scale)
        if quantity != "jmax":
            missing = np.flatnonzero(~np.isfinite(limit))
            if len(missing):
                j = missing[0]
                kind = "velocity" if quantity == "vmax" else "acceleration"
                raise ValueError(f"{quantity}: no {kind} limit for joint {j + 1} ({names[j]}): "
                                 f"give {quantity} or has_{kind}_limits in joint_limits.yaml")
        out.append(limit)
    jerk = out[2] if np.isfinite(out[2]).any() else None
    if jerk is not None:
        jerk = np.where(np.isfinite(jerk), jerk, NO_JERK_LIMIT)
    position = np.column_stack([np.full(n, -math.inf), np.full(n, math.inf)])
    if robot is not None:
        position = np.array(robot.position_limits, dtype=float)
    if file is not None:
        position[:, 0] = np.maximum(position[:, 0], file.lower)
        position[:, 1] = np.minimum(position[:, 1], file.upper)
    return Limits(out[0], out[1], jerk, position, file)
