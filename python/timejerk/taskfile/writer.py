"""Writes a Task as a task file (``dump_task``); the format is described in
``timejerk.taskfile``.

Every number is written in its shortest round-trip form (``repr``), so ``load_task`` reads
the file back to the same settings and, up to the last bits of re-normalised quaternions and
re-projected arc centres, the same geometry (the waypoints agree to ~1e-15 rad). Arcs are written
by centre, axis and angle (``angle_deg`` when that is exact), falling back to the via-point form
when only that rebuilds the arc bit for bit. Comments give each segment's size and the
orientations in degrees; TOML has no writer in the standard library, hence this small emitter.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.rotations import quaternion_to_rpy
from timejerk.taskfile.schema import OPTIMIZER_KEYS, ROBOTS


def value(x: Any) -> str:
    """A TOML value: bool, int, float (shortest round trip), str, enum member (by name), list."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(x, str):
        return json.dumps(x, ensure_ascii=False)  # JSON's escapes are TOML basic-string escapes
    if hasattr(x, "name") and hasattr(type(x), "__members__"):  # an enum option
        return json.dumps(x.name)
    if isinstance(x, (Sequence, np.ndarray)):
        return "[" + ", ".join(value(item) for item in x) + "]"
    raise TypeError(f"cannot write {x!r} as a TOML value")


def _line(key: str, x: Any, comment: str = "") -> str:
    text = f"{key} = {value(x)}"
    return f"{text}  # {comment}" if comment else text


def _limit(v: np.ndarray) -> Any:
    """One number when every joint has the same limit, else the list."""
    return float(v[0]) if np.all(v == v[0]) else [float(x) for x in v]


def _degrees(v: Sequence[float]) -> str:
    return "[" + ", ".join(f"{math.degrees(a):.6g}" for a in v) + "]"


def _rpy_comment(q: np.ndarray) -> str:
    return f"rpy_deg ~ {_degrees(quaternion_to_rpy(q))}"


def _same(a: Any, b: Any) -> bool:
    return np.array_equal(np.asarray(a), np.asarray(b))


def _arc_equal(a: Any, b: Any) -> bool:
    return all(_same(getattr(a, k), getattr(b, k))
               for k in ("start", "via", "end", "center", "axis", "radius", "angle"))


def _angle_lines(angle: float) -> list[str]:
    """angle_deg when it converts back to exactly `angle`, else angle [rad] with a comment."""
    deg = round(math.degrees(angle), 9)
    if math.radians(deg) == angle:
        return [_line("angle_deg", int(deg) if deg.is_integer() else deg)]
    return [_line("angle", angle, f"{math.degrees(angle):.9g} deg")]


def _segment_lines(seg: Any, index: int, previous: Any) -> list[str]:
    is_line = isinstance(seg, _core.Line)
    if is_line:
        title = f"[{index}] line, {seg.length:.6g} m"
    else:
        title = (f"[{index}] arc, radius {seg.radius:.6g} m, {math.degrees(seg.angle):.6g} deg, "
                 f"{seg.length:.6g} m")
    lines = ["", f"[[path.segments]]  # {title}", _line("type", "line" if is_line else "arc")]
    start = np.asarray(seg.start)
    if previous is None or not _same(start, previous.end):
        lines.append(_line("start", start))
    if is_line:
        lines.append(_line("end", np.asarray(seg.end)))
    else:
        kept = _core.Arc.from_center(seg.center, seg.axis, seg.angle, start,
                                     seg.start_orientation, seg.end_orientation)
        through = _core.Arc(start, seg.via, seg.end, seg.start_orientation, seg.end_orientation)
        if _arc_equal(kept, seg) or not _arc_equal(through, seg):
            lines += [_line("center", np.asarray(seg.center)), _line("axis", np.asarray(seg.axis))]
            lines += _angle_lines(seg.angle)
        else:
            lines += [_line("via", np.asarray(seg.via)), _line("end", np.asarray(seg.end))]
    q0, q1 = np.asarray(seg.start_orientation), np.asarray(seg.end_orientation)
    if previous is None or not _same(q0, previous.end_orientation):
        lines.append(_line("orientation", q0, _rpy_comment(q0)))
    if not _same(q1, q0):
        lines.append(_line("end_orientation", q1, _rpy_comment(q1)))
    if seg.speed is not None:
        lines.append(_line("speed", seg.speed, "[m/s] process speed (ripple <= 1 %)"))
    return lines


def _robot_lines(task: _core.Task, robot: dict[str, str] | None) -> list[str]:
    if robot is None:
        name = task.robot.name
        if not (task.robot.has_analytic_ik and name in ROBOTS):
            raise ValueError(f"robot: task.robot ({name!r}) comes from a URDF, whose file the "
                             "Task does not keep; write it with TaskFile.to_toml() or "
                             "dump_task(task, robot={'urdf': ..., 'base': ..., 'tip': ...})")
        robot = {"model": name}
    lines = ["[robot]"]
    for key in ("model", "urdf", "base", "tip"):
        if key in robot:
            lines.append(_line(key, robot[key]))
    lines.append(_line("initial_configuration", np.asarray(task.initial_configuration),
                       "[rad], picks the IK branch"))
    return lines


def torque_lines(task: _core.Task) -> list[str]:
    """The [limits] lines of the task's torque limits (none without them)."""
    if task.torque_max is None:
        return []
    lines = [_line("torque_max", _limit(task.torque_max), "[N m]"),
             _line("torque_samples", task.torque_samples, "torque samples per interval")]
    if not np.array_equal(task.gravity, [0.0, 0.0, -9.81]):
        lines.append(_line("gravity", np.asarray(task.gravity), "[m/s^2] base frame"))
    p = task.payload
    if p.mass > 0:
        com = ", ".join(repr(float(x)) for x in p.center_of_mass)
        text = f"payload = {{ mass = {float(p.mass)!r}, center_of_mass = [{com}]"
        if np.any(p.inertia):
            rows = ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]"
                             for row in np.asarray(p.inertia))
            text += f", inertia = [{rows}]"
        lines.append(text + " }  # [kg], [m] flange frame")
    for key, unit in (("viscous", "[N m s/rad]"), ("coulomb", "[N m]")):
        value = getattr(task, key)
        if value is not None and len(value):
            lines.append(_line(key, _limit(np.asarray(value)), unit))
    return lines


def end_state_lines(task: _core.Task) -> list[str]:
    """The [ends] table of a task with moving ends (none at rest): the nonzero quantities."""
    if not task.moving:
        return []
    units = ("[rad/s]", "[rad/s^2]", "[rad/s^3]")
    lines = ["", "[ends]"]
    for end, state in (("start", task.start_state), ("end", task.end_state)):
        for quantity, row, unit in zip(("velocity", "acceleration", "jerk"), state, units):
            if np.any(row):
                lines.append(_line(f"{end}_{quantity}", np.asarray(row), unit))
    return lines


def dump_task(task: _core.Task, *, optimizer: dict[str, Any] | None = None,
              robot: dict[str, str] | None = None, header: str = "") -> str:
    """The task file text of `task`.

    optimizer: an ``[optimizer]`` table (timejerk.optimize keywords; None: no table, the
    defaults apply). robot: the ``[robot]`` table without initial_configuration (required for a
    URDF robot: ``{"urdf": path, "base": link, "tip": link}``; default ``{"model": name}``).
    header: text written first as ``#`` comments.
    """
    robot_limits = task.robot.position_limits
    if not np.array_equal(task.position_limits, robot_limits):
        raise ValueError("limits: the task's position limits are tighter than its robot's (a "
                         "joint_limits.yaml or position_limits=), which a task file keeps only "
                         "as the joint_limits file the Task does not keep; write it with "
                         "TaskFile.to_toml()")
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    if lines:
        lines.append("")
    lines += _robot_lines(task, robot)
    previous = None
    for index, seg in enumerate(task.path.segments):
        lines += _segment_lines(seg, index, previous)
        previous = seg
    lines += ["", "[timing]"]
    if task.tolerance is None and task.orientation_tolerance is None or task.intervals_fixed:
        lines.append(_line("intervals", task.intervals, "N: N + 1 waypoints"))
    if task.tolerance is not None:
        lines.append(_line("tolerance", task.tolerance, "[m] certified; picks N"))
    if task.orientation_tolerance is not None:
        lines.append(_line("orientation_tolerance", task.orientation_tolerance, "[rad] certified"))
    lines += [_line("duration", task.duration, "T_uniform [s]"),
              _line("accel_fraction", task.accel_fraction, "S-curve acceleration phase / T"),
              _line("jerk_fraction", task.jerk_fraction, "jerk phase / acceleration phase"),
              "", "[limits]",
              _line("vmax", _limit(task.vmax), "[rad/s]"),
              _line("amax", _limit(task.amax), "[rad/s^2]")]
    if task.jmax is not None:
        lines.append(_line("jmax", _limit(task.jmax), "[rad/s^3]"))
    lines.append(_line("max_joint_step", task.max_joint_step, "[rad] between waypoints"))
    lines += torque_lines(task)
    if task.tool_speed_max is not None:
        lines.append(_line("tool_speed_max", task.tool_speed_max, "[m/s] tool (flange) speed"))
    if task.tool_acceleration_max is not None:
        lines.append(_line("tool_acceleration_max", task.tool_acceleration_max,
                           "[m/s^2] tool (flange) acceleration"))
    if (task.tool_speed_max is not None or task.tool_acceleration_max is not None) \
            and task.tool_samples != 16:
        lines.append(_line("tool_samples", task.tool_samples, "per interval"))
    lines += ["", "[objective]",
              _line("a", task.a, "fitness = a T + b J"),
              _line("b", task.b),
              _line("degree", task.degree, "joint spline degree")]
    lines += end_state_lines(task)
    if optimizer:
        unknown = sorted(set(optimizer) - set(OPTIMIZER_KEYS))
        if unknown:
            raise ValueError(f"optimizer: unknown option '{unknown[0]}'")
        lines += ["", "[optimizer]"]
        lines += [_line(key, optimizer[key]) for key in OPTIMIZER_KEYS if key in optimizer]
    return "\n".join(lines) + "\n"
