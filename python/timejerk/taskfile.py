"""Task files: a planning task in TOML (``Task.from_toml``, ``Task.to_toml``, ``load_task_file``).

A task file holds one task and, optionally, how to optimise it. Units: metres, radians
(``*_deg`` keys take degrees), seconds; positions in the robot's base frame::

    [robot]
    model = "ur10"                 # ur3 ur5 ur10 ur3e ur5e ur10e ur16e, or instead:
    # urdf = "arm.urdf"            #   a URDF (path relative to this file) with the chain
    # base = "base_link"           #   from link `base` to link `tip`
    # tip = "tool0"
    initial_configuration = [2.02, -0.85, 1.62, 0.81, 1.57, 0.45]  # [rad]: picks the IK branch

    [[path.segments]]              # the segments, in order of travel
    type = "line"
    start = [0.45, -0.56, 0.10]    # required on the first segment only
    end = [0.60, -0.56, 0.10]
    rpy_deg = [180, 0, 0]          # tool orientation at the start (required on the first)

    [[path.segments]]              # starts at the previous end, with its end orientation
    type = "arc"                   # by centre, axis and angle:
    center = [0.60, -0.31, 0.10]   #   rotates the start about the line through `center`
    axis = [0, 0, 1]               #   along `axis` (right-handed; a negative angle turns
    angle_deg = 90                 #   the other way); `angle` [rad] or `angle_deg`
    end_rpy_deg = [180, 0, 45]     # orientation at the end (slerped along the segment)

    [[path.segments]]
    type = "arc"                   # or through a via point: the circle through start, via, end
    via = [0.75, -0.21, 0.10]      #   (here a half turn of radius 0.1 m back towards -x)
    end = [0.65, -0.31, 0.10]

    [timing]                       # the S-curve time scale that samples the path
    intervals = 100                # N (N + 1 waypoints)
    duration = 20.0                # T_uniform [s]
    accel_fraction = 0.25          # acceleration phase / duration
    jerk_fraction = 0.3333333333333333   # jerk phase / acceleration phase

    [limits]                       # one number, or one per joint
    vmax = 1.0                     # [rad/s]
    amax = [2, 2, 2, 3, 3, 3]      # [rad/s^2]
    # jmax = 20.0                  # [rad/s^3]; optional (default: no jerk limit)
    max_joint_step = 0.25          # [rad] between neighbouring waypoints (branch-jump guard)

    [objective]
    a = 0.9                        # fitness = a T + b J
    b = 0.1
    degree = 7                     # joint spline degree: 3, 5 or 7

    [optimizer]                    # timejerk.optimize's settings, used by `timejerk plan`
    method = "hpso"                # uniform, pso or hpso
    seed = 0
    particles = 100
    iterations = 400
    threads = 2
    box_lo = 0.25                  # the dt search box, in uniform intervals T_uniform / N
    box_hi = 2.0
    # ... and any other SwarmOptions field: c1, c2, inertia, subgroups, initialization = "box"

Rules. ``[robot]`` and at least one ``[[path.segments]]`` are required; every other table and key
is optional with the defaults shown (those of ``timejerk.Task`` and ``timejerk.optimize``). A
segment's ``start`` defaults to the previous segment's end, its start orientation to the previous
end orientation, its end orientation to its start orientation (constant). An orientation is a
quaternion ``orientation = [x, y, z, w]`` (normalised), or roll-pitch-yaw ``rpy = [r, p, y]`` [rad]
or ``rpy_deg`` with R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z: URDF's convention); the end
orientation likewise as ``end_orientation``, ``end_rpy`` or ``end_rpy_deg``. Junctions must be
continuous (position 1e-9 m, tangent 1 deg, orientation 1e-9 rad).

Errors. Every value is checked; a malformed file raises ``ValueError`` whose message names the
key (0-based indices, as in TOML arrays) and the value, e.g. ``limits.vmax[3] must be > 0, got
-1``, ``path.segments[2].via: the three points are collinear (...)`` or ``unknown key
`timing.duraton`; did you mean `timing.duration`?``. A path the robot cannot follow raises
``timejerk.UnreachableError`` naming the segment and the waypoint.

API: ``load_task_file(path) -> TaskFile`` (the Task, the ``[optimizer]`` settings and the robot
table), ``parse_task_file(text, base_dir)``, ``load_task(path) -> Task`` (= ``Task.from_toml``),
``dump_task(task, ...) -> str`` (= ``Task.to_toml()``; every number in shortest round-trip form,
so the file reads back to the same task; a URDF robot needs its ``[robot]`` table, which
``TaskFile.to_toml()`` supplies). The segments are parsed in ``taskfile_path``, the text written
by ``taskfile_writer``.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import pathlib
import re
import tomllib
from typing import Any

import numpy as np

from . import _core
from ._files import loads_toml, read_text
from .planning import SWARM_OPTIONS, optimize, plan_method, swarm_options

ROBOTS = ("ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e")
OPTIMIZER_KEYS = ("method", "box_lo", "box_hi") + tuple(
    k for k in ("seed", "particles", "iterations", "threads") if k in SWARM_OPTIONS) + tuple(
    sorted(set(SWARM_OPTIONS) - {"seed", "particles", "iterations", "threads"}))

# Which table each Task setting lives in (also maps the core's messages back to keys).
SETTING_TABLES = {"intervals": "timing", "duration": "timing", "accel_fraction": "timing",
                  "jerk_fraction": "timing", "vmax": "limits", "amax": "limits",
                  "jmax": "limits", "max_joint_step": "limits", "a": "objective",
                  "b": "objective", "degree": "objective"}
SCHEMA: dict[str, tuple[str, ...]] = {
    "": ("robot", "path", "timing", "limits", "objective", "optimizer"),
    "robot": ("model", "urdf", "base", "tip", "initial_configuration"),
    "path": ("segments",),
    **{table: tuple(k for k, t in SETTING_TABLES.items() if t == table)
       for table in ("timing", "limits", "objective")},
    "optimizer": OPTIMIZER_KEYS,
}
_INTEGER_SETTINGS = ("intervals", "degree")


@dataclasses.dataclass(frozen=True)
class TaskFile:
    """A parsed task file: the Task, the ``[optimizer]`` settings and the ``[robot]`` table.

    optimizer: keyword arguments of ``timejerk.optimize`` (method, seed, particles, ...), only
    those the file sets. robot: the ``[robot]`` table without ``initial_configuration``, its
    ``urdf`` path made absolute. source: the file, or None for parsed text.
    """

    task: _core.Task
    optimizer: dict[str, Any]
    robot: dict[str, str]
    source: pathlib.Path | None = None

    def optimize(self, **overrides: Any) -> _core.Result:
        """``timejerk.optimize(task, **optimizer, **overrides)``."""
        return optimize(self.task, **{**self.optimizer, **overrides})

    def to_toml(self, header: str = "") -> str:
        """The task file's text, with its optimizer settings and robot table."""
        from .taskfile_writer import dump_task

        return dump_task(self.task, optimizer=self.optimizer, robot=self.robot, header=header)


def load_task_file(path: str | pathlib.Path) -> TaskFile:
    """Reads a task file; ValueError naming the key, UnreachableError for an unreachable path.

    OSError when the file cannot be read; ValueError when it is not a regular file of at most
    16 MiB (``_files.read_text``).
    """
    path = pathlib.Path(path)
    text = read_text(path, "task file")
    return dataclasses.replace(parse_task_file(text, path.resolve().parent), source=path)


def load_task(path: str | pathlib.Path) -> _core.Task:
    """The Task of a task file (what ``Task.from_toml`` returns)."""
    return load_task_file(path).task


def dump_task(task: _core.Task, **kwargs: Any) -> str:
    """The text of a task file for `task` (what ``Task.to_toml()`` returns); see taskfile_writer."""
    from .taskfile_writer import dump_task as dump

    return dump(task, **kwargs)


def parse_task_file(text: str, base_dir: str | pathlib.Path = ".") -> TaskFile:
    """A task file's text; a relative ``robot.urdf`` is resolved against `base_dir`."""
    try:
        doc = loads_toml(text, "task file")
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"not valid TOML: {error}") from None
    check_keys(doc, "")
    for table in SCHEMA[""]:
        if table in doc and not isinstance(doc[table], dict):
            raise ValueError(f"`{table}` must be a table ([{table}]), got {doc[table]!r}")
    if "robot" not in doc:
        raise ValueError("[robot] is required (model = \"ur10\", or urdf, base and tip)")
    robot, robot_table = _robot(doc["robot"], pathlib.Path(base_dir))
    q0 = _initial_configuration(doc["robot"], robot.dof)
    from .taskfile_path import parse_path  # here: taskfile_path imports this module's helpers

    path = parse_path(doc.get("path"))
    settings = _settings(doc, robot.dof)
    optimizer = _optimizer(doc.get("optimizer", {}))
    task = _task(robot, path, q0, settings)
    return TaskFile(task, optimizer, robot_table)


# ---- keys and values ----

def check_keys(table: dict[str, Any], where: str, allowed: tuple[str, ...] | None = None) -> None:
    """ValueError for the first key of `table` not in `allowed` (default SCHEMA[where])."""
    allowed = SCHEMA[where] if allowed is None else allowed
    for key in table:
        if key in allowed:
            continue
        near = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
        if near:
            hint = f"; did you mean `{_join(where, near[0])}`?"
        else:
            elsewhere = [t for t, keys in SCHEMA.items() if t and key in keys]
            hint = (f"; it belongs in [{elsewhere[0]}]" if elsewhere else
                    f"; valid keys: {', '.join(allowed)}")
        raise ValueError(f"unknown key `{_join(where, key)}`{hint}")


def _join(where: str, key: str) -> str:
    return f"{where}.{key}" if where else key


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def number(value: Any, where: str) -> float:
    """A finite number (TOML integer or float) as float."""
    if not _is_number(value) or not math.isfinite(value):
        raise ValueError(f"{where} must be a finite number, got {value!r}")
    return float(value)


def integer(value: Any, where: str) -> int:
    if not isinstance(value, int) or isinstance(value, bool):
        raise ValueError(f"{where} must be an integer, got {value!r}")
    return value


def string(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value:
        raise ValueError(f"{where} must be a non-empty string, got {value!r}")
    return value


def vector(value: Any, where: str, size: int | None = None) -> np.ndarray:
    """A list of finite numbers (exactly `size` of them when given)."""
    if not isinstance(value, list):
        expected = f"a list of {size} numbers" if size else "a list of numbers"
        raise ValueError(f"{where} must be {expected}, got {value!r}")
    for i, item in enumerate(value):
        if not _is_number(item) or not math.isfinite(item):
            raise ValueError(f"{where}[{i}] must be a finite number, got {item!r}")
    if size is not None and len(value) != size:
        raise ValueError(f"{where} must have {size} entries, got {len(value)}")
    return np.asarray(value, dtype=float)


def limit(value: Any, where: str, dof: int) -> np.ndarray:
    """A joint limit: one number or `dof`, each > 0."""
    if _is_number(value):
        if not number(value, where) > 0:
            raise ValueError(f"{where} must be > 0, got {value!r}")
        return np.array([float(value)])
    if not isinstance(value, list):
        raise ValueError(f"{where} must be a number or a list of {dof} numbers, got {value!r}")
    v = vector(value, where)
    if v.size != dof:
        raise ValueError(f"{where} must be one number or {dof} (one per joint), got {v.size}")
    for i, item in enumerate(value):
        if not item > 0:
            raise ValueError(f"{where}[{i}] must be > 0, got {item!r}")
    return v


# ---- tables ----

def _robot(table: dict[str, Any], base_dir: pathlib.Path) -> tuple[_core.Robot, dict[str, str]]:
    check_keys(table, "robot")
    if ("model" in table) == ("urdf" in table):
        raise ValueError("[robot] needs either `model` (a built-in arm) or `urdf`, `base` and "
                         "`tip`" + (", not both" if "model" in table else ""))
    if "model" in table:
        model = string(table["model"], "robot.model")
        if model not in ROBOTS:
            near = difflib.get_close_matches(model.lower(), ROBOTS, n=1)
            hint = f"; did you mean '{near[0]}'?" if near else ""
            raise ValueError(f"robot.model must be one of {', '.join(ROBOTS)} (or give `urdf`), "
                             f"got {model!r}{hint}")
        for key in ("base", "tip"):
            if key in table:
                raise ValueError(f"robot.{key} is only used with `urdf`")
        return getattr(_core.Robot, model)(), {"model": model}
    urdf = string(table["urdf"], "robot.urdf")
    for key in ("base", "tip"):
        if key not in table:
            raise ValueError(f"robot.{key} is required with `urdf` (the chain's "
                             f"{'first' if key == 'base' else 'last'} link)")
    base, tip = string(table["base"], "robot.base"), string(table["tip"], "robot.tip")
    file = (base_dir / urdf).resolve()
    if not file.exists():  # other than a regular file: the core says what it is
        raise ValueError(f"robot.urdf: no such file {urdf!r} (looked for {file})")
    try:
        robot = _core.Robot.from_urdf(str(file), base, tip)
    except ValueError as error:
        raise ValueError(f"robot.urdf: {error}") from None
    return robot, {"urdf": str(file), "base": base, "tip": tip}


def _initial_configuration(table: dict[str, Any], dof: int) -> np.ndarray:
    if "initial_configuration" not in table:
        raise ValueError(f"robot.initial_configuration is required ({dof} joint values [rad] "
                         "that pick the IK branch of the first waypoint)")
    return vector(table["initial_configuration"], "robot.initial_configuration", dof)


def _settings(doc: dict[str, Any], dof: int) -> dict[str, Any]:
    """Task keyword settings from [timing], [limits], [objective]."""
    settings: dict[str, Any] = {}
    for table in ("timing", "limits", "objective"):
        values = doc.get(table, {})
        check_keys(values, table)
        for key, value in values.items():
            where = f"{table}.{key}"
            if key in ("vmax", "amax", "jmax"):
                settings[key] = limit(value, where, dof)
            elif key in _INTEGER_SETTINGS:
                settings[key] = integer(value, where)
            else:
                settings[key] = number(value, where)
    return settings


def _optimizer(table: dict[str, Any]) -> dict[str, Any]:
    """The [optimizer] table as timejerk.optimize keywords, each value checked."""
    check_keys(table, "optimizer")
    result: dict[str, Any] = {}
    for key, value in table.items():
        where = f"optimizer.{key}"
        if key == "method":
            try:
                plan_method(string(value, where))
            except ValueError:
                raise ValueError(f"{where} must be \"uniform\", \"pso\" or \"hpso\", got "
                                 f"{value!r}") from None
            result[key] = value.lower()
        elif key in ("box_lo", "box_hi"):
            result[key] = number(value, where)
        else:
            _swarm_option(key, value, where)
            result[key] = value
    lo, hi = result.get("box_lo", 0.25), result.get("box_hi", 2.0)
    if not 0 < lo < hi:
        raise ValueError(f"optimizer.box_lo and box_hi must satisfy 0 < box_lo < box_hi, got "
                         f"{lo!r} and {hi!r}")
    swarm = swarm_options(**{k: v for k, v in result.items() if k in SWARM_OPTIONS})
    method = plan_method(result.get("method", "hpso"))
    if method is not _core.PlanMethod.uniform:  # what optimize() runs: hpso's rules or pso's
        swarm.method = _core.Method[method.name]
    try:  # options that depend on each other (subgroups vs particles, ...)
        _core.ParticleSwarm(swarm)
    except ValueError as error:
        message = re.sub(r"^SwarmOptions\.", "", str(error))
        raise ValueError(f"optimizer.{message}" if message.split(" ")[0] in SWARM_OPTIONS
                         else f"optimizer: {message}") from None
    return result


def _swarm_option(key: str, value: Any, where: str) -> None:
    """Checks one SwarmOptions field (type and range); the message names optimizer.<key>."""
    try:
        swarm_options(**{key: value})
    except ValueError as error:
        message = re.sub(r"^(SwarmOptions\.)?", "", str(error))
        raise ValueError(f"optimizer.{message}" if message.startswith(key)
                         else f"{where}: {message}") from None


# ---- the task ----

def _task(robot: _core.Robot, path: _core.Path, q0: np.ndarray,
          settings: dict[str, Any]) -> _core.Task:
    try:
        return _core.Task(robot, path, q0, **settings)
    except _core.UnreachableError as error:
        raise _core.UnreachableError(_unreachable_message(str(error), path, settings)) from None
    except ValueError as error:
        message = str(error)
        name = re.match(r"\w+", message)
        key = name.group(0) if name else ""
        if key in SETTING_TABLES:
            raise ValueError(f"{SETTING_TABLES[key]}.{message}") from None
        if key == "initial_configuration":
            raise ValueError(f"robot.{message}") from None
        raise


def _unreachable_message(message: str, path: _core.Path, settings: dict[str, Any]) -> str:
    """Prefixes the segment of the waypoint the core names ("waypoint 57 of 0..100 ...")."""
    match = re.match(r"waypoint (\d+) of 0\.\.(\d+)", message)
    if not match:
        return message
    i, n = int(match.group(1)), int(match.group(2))
    scale = _core.SCurve.with_duration(
        path.length, settings.get("duration", 20.0), settings.get("accel_fraction", 0.25),
        settings.get("jerk_fraction", 1.0 / 3.0))
    s = path.length if i == n else scale.evaluate(settings.get("duration", 20.0) * i / n).position
    ends = np.cumsum([seg.length for seg in path.segments])
    k = min(int(np.searchsorted(ends, s, side="right")), len(ends) - 1)
    return f"path.segments[{k}]: {message}"
