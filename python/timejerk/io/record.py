"""Reading a JSON export back (``timejerk.io.export.export_json`` writes it).

``read_trajectory_json(path)`` gives the TrajectoryRecord: the stored waypoints, dt, degree, the
task file's text and the whole record; ``.spline()`` rebuilds the exact JointSpline (rest knots
and end states included). ``load_trajectory_json(path)`` rebuilds the Trajectory: the task
re-solved from the stored task file (checked to reproduce the stored waypoints), or for a retime
export the joint-space task of the stored waypoints, limits, knots and end states (with knots
"auto": of the stored polyline, laid out again with its stored flowing corners). Every number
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


def _indices(value: Any, where: str, count: int, what: str = "knot indices") -> list[int]:
    """A list of indices in [0, count); ValueError naming `where` otherwise."""
    if not isinstance(value, list):
        raise ValueError(f"{where} must be a list of {what}, got {shown(value)}")
    return [integer(v, f"{where}[{k}]", 0, count - 1) for k, v in enumerate(value)]


def check_waypoints(task: _core.Task, record: TrajectoryRecord, what: str) -> None:
    """timejerk.Error "<what> <gap> rad from the stored waypoints" when the rebuilt task's
    waypoints (N+1, n) [rad] are not the record's to 1e-12 rad (another timejerk version?): the
    record's spline() is then the exact stored trajectory."""
    gap = (np.abs(task.waypoints - record.waypoints).max()
           if task.waypoints.shape == record.waypoints.shape else math.inf)
    if not gap <= 1e-12:
        raise _core.Error(f"{what} {gap:.3g} rad from the stored waypoints; "
                          "read_trajectory_json(path).spline() is the stored trajectory")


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


def torque_settings(limits: dict[str, Any], where: str, n: int) -> dict[str, Any]:
    """The Task settings of the record's torque limits (limits.dynamics, as
    ``timejerk.io.export.dynamics_record`` writes them): torque_max (n,) [N m], payload (mass
    [kg], center_of_mass (3,) [m], inertia (3, 3) [kg m^2]), gravity (3,) [m/s^2], viscous
    [N m s/rad] and coulomb [N m] friction (n,) where given, torque_samples; {} without torque
    limits. Each number through the one reader; ValueError naming the field."""
    dynamics = limits.get("dynamics")
    if dynamics is None:
        return {}
    where = f"{where}: limits.dynamics"
    if not isinstance(dynamics, dict) or not isinstance(dynamics.get("payload"), dict):
        raise ValueError(f"{where} must be a table with a payload table, got {shown(dynamics)}")
    payload = dynamics["payload"]
    out = {"torque_max": real_array(dynamics["torque_max"], f"{where}.torque_max", 1),
           "gravity": real_array(dynamics["gravity"], f"{where}.gravity", 1),
           "payload": {"mass": number(payload["mass"], f"{where}.payload.mass",
                                      nonnegative=True, unit="kg"),
                       "center_of_mass": real_array(payload["center_of_mass"],
                                                    f"{where}.payload.center_of_mass", 1),
                       "inertia": real_array(payload["inertia"], f"{where}.payload.inertia", 2)},
           "torque_samples": integer(dynamics["torque_samples"], f"{where}.torque_samples", 1)}
    for key in ("viscous", "coulomb"):  # [] where the task had none
        friction = real_array(dynamics[key], f"{where}.{key}", 1)
        if friction.size:
            out[key] = friction
    return out


def _joint_space_trajectory(record: TrajectoryRecord) -> _core.Trajectory:
    """The Trajectory of a retime export: Task.from_joint_path of the stored waypoints and
    limits (the built-in robot's position limits and the torque limits included), at the stored
    dt."""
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
        settings = dict(**bounds, **weights, degree=record.degree, max_joint_step=step,
                        position_limits=position, path_tolerance=tolerance,
                        **end_states(record, n),
                        # a URDF robot is not rebuilt, nor then its torque limits
                        **(torque_settings(limits, where, n) if robot else {}))
        names = list(meta["joint_names"])
        placement = space.get("knots", "waypoints")  # older records: the stored knots
        if placement == "auto":
            task = _auto_knots_task(record, robot, names, settings)
        elif placement == "waypoints":
            task = _core.Task.from_joint_path(record.waypoints, robot, names, rest=rest,
                                              waypoint_indices=indices, **settings)
        else:
            raise ValueError(f"{where}: joint_space.knots must be 'auto' or 'waypoints', got "
                             f"{shown(placement)}")
        return _core.Trajectory(task, record.dt)
    except (KeyError, TypeError) as error:
        raise ValueError(f"{where}: missing or malformed field {error}") from None


def _auto_knots_task(record: TrajectoryRecord, robot: _core.Robot | None, names: list[str],
                     settings: dict[str, Any]) -> _core.Task:
    """The task of a knots "auto" export: Task.from_joint_path(knots="auto") of the stored
    polyline joint_path (M, n) [rad] with its stored corner choice (flowing_corners, indices of
    joint_path; corner_offsets (M,) [rad]), so that the task keeps its layout and corners.
    timejerk.Error when it lays out knots other than the stored waypoints (by more than 1e-12
    rad): ``read_trajectory_json(path).spline()`` is then the exact stored trajectory."""
    space, where = record.metadata["joint_space"], f"{record.source}: joint_space"
    n = record.waypoints.shape[1]
    polyline = real_array(space["joint_path"], f"{where}.joint_path")
    if polyline.ndim != 2 or polyline.shape[1] != n:
        raise ValueError(f"{where}.joint_path must be (M, {n}) [rad], got shape "
                         f"{polyline.shape}")
    task = _core.Task.from_joint_path(polyline, robot, names, knots="auto", **settings)
    if "flowing_corners" in space:  # chosen by the plan's corner rounds (None: not yet)
        flowing = _indices(space["flowing_corners"], f"{where}.flowing_corners", len(polyline),
                           "joint_path indices")
        offsets = real_array(space["corner_offsets"], f"{where}.corner_offsets", 1)
        task = task.with_corners(flowing, offsets)
    check_waypoints(task, record, f"{where}: the stored joint path lays out knots")
    return task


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
    check_waypoints(task, record, f"{path}: the stored task re-solves to waypoints")
    return _core.Trajectory(task, record.dt)
