"""Reading a JSON export back (``timejerk.io.export.export_json`` writes it).

``read_trajectory_json(path)`` gives the TrajectoryRecord: the stored waypoints, dt, degree, the
task file's text and the whole record; ``.spline()`` rebuilds the exact JointSpline (rest knots
and end states included). ``load_trajectory_json(path)`` rebuilds the Trajectory: the task
re-solved from the stored task file (checked to reproduce the stored waypoints), or for a retime
export the joint-space task of the stored waypoints, limits, knots and end states. Every number
goes through the one reader (``timejerk.io.values``); a malformed field is a ValueError naming it.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.endstate import QUANTITIES
from timejerk.errors import shown
from timejerk.io.files import loads_json, read_text
from timejerk.io.values import integer, limit_array, number, real_array
from timejerk.taskfile import parse_task_file

MAX_JSON_BYTES = 256 * 1024 * 1024  # [B] read back: a 1e5-interval export is ~20 MB
JSON_FORMAT = "timejerk.trajectory"
JSON_FORMAT_VERSION = 1

def _position_limits(value: Any, where: str, n: int) -> np.ndarray:
    """(n, 2) [rad] from rows [lower, upper], None for no limit on that side."""
    if not isinstance(value, list) or len(value) != n or not all(
            isinstance(row, list) and len(row) == 2 for row in value):
        raise ValueError(f"{where} must be {n} rows [lower, upper] [rad], got {shown(value)}")
    return np.array([[-math.inf if lo is None else number(lo, f"{where}[{j}][0]", unit="rad"),
                      math.inf if hi is None else number(hi, f"{where}[{j}][1]", unit="rad")]
                     for j, (lo, hi) in enumerate(value)])


def _indices(value: Any, where: str, count: int) -> list[int]:
    """A list of knot indices in [0, count); ValueError naming `where` otherwise."""
    if not isinstance(value, list):
        raise ValueError(f"{where} must be a list of knot indices, got {shown(value)}")
    return [integer(v, f"{where}[{k}]", 0, count - 1) for k, v in enumerate(value)]


def end_states(record: TrajectoryRecord, n: int) -> dict[str, np.ndarray]:
    """The Task settings of the record's "ends" (none at rest), each number read by the one
    reader."""
    ends = record.metadata.get("ends")
    if ends is None:
        return {}
    where = f"{record.source}: ends"
    if not isinstance(ends, dict):
        raise ValueError(f"{where} must be a table of start_state and end_state, got "
                         f"{shown(ends)}")
    out = {}
    for end in ("start", "end"):
        state = real_array(ends.get(f"{end}_state"), f"{where}.{end}_state")
        if state.shape != (3, n):
            raise ValueError(f"{where}.{end}_state must be (3, {n}) (velocity, acceleration, "
                             f"jerk rows), got shape {state.shape}")
        for quantity, row in zip(QUANTITIES, state):
            if np.any(row):
                out[f"{end}_{quantity}"] = row
    return out


def _joint_space_trajectory(record: TrajectoryRecord) -> _core.Trajectory:
    """The Trajectory of a retime export: Task.from_joint_path of the stored waypoints and
    limits (the built-in robot's position limits included), at the stored dt."""
    meta, where = record.metadata, record.source
    try:
        space, limits = meta["joint_space"], meta["limits"]
        name = meta.get("robot")
        robot = _core.Robot.named(name) if name in _core.Robot.builtin_names() else None
        if not isinstance(limits, dict):
            raise TypeError("'limits'")
        n = record.waypoints.shape[1]
        # every number through the one reader (key path in the message), as retime reads them
        bounds = {key: None if key == "jmax" and limits[key] is None else
                  limit_array(limits[key], f"{where}: limits.{key}", n)
                  for key in ("vmax", "amax", "jmax")}
        weights = {key: number(space[key], f"{where}: joint_space.{key}", nonnegative=True)
                   for key in ("a", "b")}
        step = math.inf if space["max_joint_step"] is None else number(
            space["max_joint_step"], f"{where}: joint_space.max_joint_step", positive=True,
            unit="rad")
        knots = len(record.waypoints)
        rest = None
        if "rest" in space:  # the stop knots, as indices
            rest = np.zeros(knots, dtype=bool)
            rest[_indices(space["rest"], f"{where}: joint_space.rest", knots)] = True
        indices = space.get("waypoint_indices")
        if indices is not None:
            indices = _indices(indices, f"{where}: joint_space.waypoint_indices", knots)
        position = space.get("position_limits")  # older records: the robot's alone
        if position is not None:
            position = _position_limits(position, f"{where}: joint_space.position_limits", n)
        tolerance = space.get("path_tolerance")  # older records: none
        if tolerance is not None:
            tolerance = number(tolerance, f"{where}: joint_space.path_tolerance",
                               nonnegative=True, unit="rad")
        task = _core.Task.from_joint_path(
            record.waypoints, robot, list(meta["joint_names"]), rest=rest,
            waypoint_indices=indices, **bounds, **weights, degree=record.degree,
            max_joint_step=step, position_limits=position, path_tolerance=tolerance,
            **end_states(record, n))
        return _core.Trajectory(task, record.dt)
    except (KeyError, TypeError) as error:
        raise ValueError(f"{where}: missing or malformed field {error}") from None


@dataclasses.dataclass(frozen=True)
class TrajectoryRecord:
    """A JSON export read back: the stored waypoints (N+1, n) [rad], dt (N,) [s], degree, the
    task file's text (or None) and the whole record as a dict (metadata)."""

    waypoints: np.ndarray
    dt: np.ndarray
    degree: int
    task_toml: str | None
    metadata: dict[str, Any]
    source: pathlib.Path | None = None

    def spline(self) -> _core.JointSpline:
        """The exact JointSpline of the export (with its rest knots and end states)."""
        n, knots = self.waypoints.shape[1], len(self.waypoints)
        rest = None
        space = self.metadata.get("joint_space")
        if isinstance(space, dict) and "rest" in space:
            rest = np.zeros(knots, dtype=bool)
            rest[_indices(space["rest"], f"{self.source}: joint_space.rest", knots)] = True
        states = end_states(self, n)
        ends = {}
        for end in ("start", "end"):
            if any(key.startswith(end) for key in states):
                ends[f"{end}_state"] = np.array([states.get(f"{end}_{q}", np.zeros(n))
                                                 for q in QUANTITIES])
        return _core.JointSpline(self.waypoints, self.dt, self.degree, rest, **ends)


def read_trajectory_json(path: str | pathlib.Path) -> TrajectoryRecord:
    """Reads an export_json file; ValueError naming the field for a malformed one."""
    path = pathlib.Path(path)
    text = read_text(path, "path", max_bytes=MAX_JSON_BYTES)
    try:
        record = loads_json(text, f"{path}")
    except json.JSONDecodeError as error:
        raise ValueError(f"{path}: not valid JSON: {error}") from None
    if not isinstance(record, dict) or record.get("format") != JSON_FORMAT:
        raise ValueError(f"{path}: not a timejerk trajectory (format must be {JSON_FORMAT!r})")
    if record.get("format_version") != JSON_FORMAT_VERSION:
        raise ValueError(f"{path}: format_version must be {JSON_FORMAT_VERSION}, got "
                         f"{record.get('format_version')!r}")
    missing = [key for key in ("waypoints", "dt", "degree") if key not in record]
    if missing:
        raise ValueError(f"{path}: missing or malformed field {missing[0]!r}")
    # every number through the one reader: finite, within float range, no booleans
    waypoints = real_array(record["waypoints"], f"{path}: waypoints")
    dt = real_array(record["dt"], f"{path}: dt")
    degree = record["degree"]
    if isinstance(degree, bool) or not isinstance(degree, int):
        raise ValueError(f"{path}: degree must be an integer (3, 5 or 7), got {degree!r}")
    if waypoints.ndim != 2 or dt.ndim != 1 or len(waypoints) != len(dt) + 1:
        raise ValueError(f"{path}: waypoints must be (N+1, n) and dt (N,), got shapes "
                         f"{waypoints.shape} and {dt.shape}")
    task = record.get("task")
    if task is not None and not isinstance(task, str):
        raise ValueError(f"{path}: task must be the task file's text or null")
    return TrajectoryRecord(waypoints, dt, degree, task, record, path)


def load_trajectory_json(path: str | pathlib.Path) -> _core.Trajectory:
    """The Trajectory of an export_json file: its task re-solved from the stored task file, at
    the stored dt. timejerk.Error when the re-solved waypoints differ from the stored ones by
    more than 1e-12 rad (another timejerk version?): ``read_trajectory_json(path).spline()``
    is then the exact stored trajectory."""

    record = read_trajectory_json(path)
    if record.task_toml is None and isinstance(record.metadata.get("joint_space"), dict):
        return _joint_space_trajectory(record)
    if record.task_toml is None:
        raise ValueError(f"{path}: holds no task (a URDF task exported without its task file); "
                         "read_trajectory_json(path).spline() rebuilds the trajectory")
    task = parse_task_file(record.task_toml, pathlib.Path(path).resolve().parent).task
    degree = task.degree
    if record.degree != degree:
        raise ValueError(f"{path}: degree {record.degree} but its task's objective.degree is "
                         f"{degree}; read_trajectory_json(path).spline() is the stored trajectory")
    gap = (np.abs(task.waypoints - record.waypoints).max()
           if task.waypoints.shape == record.waypoints.shape else math.inf)
    if not gap <= 1e-12:
        raise _core.Error(f"{path}: the stored task re-solves to waypoints {gap:.3g} rad from the "
                          "stored ones; read_trajectory_json(path).spline() is the stored "
                          "trajectory")
    return _core.Trajectory(task, record.dt)
