"""Reads a task file (the format is the docstring of ``timejerk.taskfile``): the tables, checked
key by key, into a Task; the core's structured errors re-keyed to the file's keys."""
from __future__ import annotations

import dataclasses
import pathlib
import tomllib
from typing import Any

import numpy as np

from timejerk import _core, limits
from timejerk.errors import did_you_mean
from timejerk.io.files import loads_toml, read_text
from timejerk.planning import method_names, optimize, plan_method, plan_options, rekeyed
from timejerk.taskfile.path import parse_path
from timejerk.taskfile.schema import (INTEGER_SETTINGS, LIMIT_FILE_KEYS, ROBOTS, SCHEMA,
                                      SETTING_TABLE_NAMES, SETTING_TABLES, check_keys, friction,
                                      integer, limit, number, payload, string, torque_max, vector)
from timejerk.taskfile.writer import dump_task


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
    """The Task of a task file (what ``load_task`` returns)."""
    return load_task_file(path).task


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
    path = parse_path(doc.get("path"))
    settings = _settings(doc, robot.dof)
    settings.update(_limit_file(doc.get("limits", {}), settings, robot, robot_table,
                                pathlib.Path(base_dir)))
    optimizer = _optimizer(doc.get("optimizer", {}))
    task = _task(robot, path, q0, settings)
    return TaskFile(task, optimizer, robot_table)


# ---- tables ----

def _robot(table: dict[str, Any], base_dir: pathlib.Path) -> tuple[_core.Robot, dict[str, str]]:
    check_keys(table, "robot")
    if ("model" in table) == ("urdf" in table):
        raise ValueError("[robot] needs either `model` (a built-in arm) or `urdf`, `base` and "
                         "`tip`" + (", not both" if "model" in table else ""))
    if "model" in table:
        model = string(table["model"], "robot.model")
        if model not in ROBOTS:
            raise ValueError(f"robot.model must be one of {', '.join(ROBOTS)} (or give `urdf`), "
                             f"got {model!r}{did_you_mean(model.lower(), ROBOTS)}")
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
    for table in SETTING_TABLE_NAMES:
        values = doc.get(table, {})
        check_keys(values, table)
        for key, value in values.items():
            where = f"{table}.{key}"
            if key in LIMIT_FILE_KEYS:
                continue
            if key in ("vmax", "amax", "jmax"):
                settings[key] = limit(value, where, dof)
            elif key == "torque_max":
                settings[key] = torque_max(value, where, dof)
            elif key == "payload":
                settings[key] = payload(value, where)
            elif key == "gravity":
                settings[key] = vector(value, where, 3)
            elif table == "ends":
                settings[key] = vector(value, where, dof)
            elif key in ("viscous", "coulomb"):
                settings[key] = friction(value, where, dof)
            elif key in INTEGER_SETTINGS:
                settings[key] = integer(value, where)
            else:
                settings[key] = number(value, where)
    return settings


def _limit_file(table: dict[str, Any], settings: dict[str, Any], robot: _core.Robot,
                robot_table: dict[str, str], base_dir: pathlib.Path) -> dict[str, Any]:
    """vmax, amax, jmax (and the file's position limits) from `limits.joint_limits` (MoveIt's
    joint_limits.yaml, relative to the task file) and the scaling factors, resolved by
    timejerk.limits: [limits]' own vmax / amax / jmax first, then the file, then the URDF's
    velocities; both factors multiply."""
    if not any(key in table for key in LIMIT_FILE_KEYS):
        return {}
    file = None
    if "joint_limits" in table:
        file = base_dir / string(table["joint_limits"], "limits.joint_limits")
    scales = {}
    for key in ("velocity_scaling", "acceleration_scaling"):
        if key in table:
            scales[key] = number(table[key], f"limits.{key}")
    given = {key: settings[key] for key in ("vmax", "amax", "jmax") if key in settings}
    try:
        resolved = limits.resolve(robot.joint_names, robot, joint_limits=file,
                                  urdf=robot_table.get("urdf"), **given, **scales)
    except ValueError as error:
        raise ValueError(f"limits: {error}") from None
    out = {"vmax": resolved.vmax, "amax": resolved.amax, "jmax": resolved.jmax}
    if resolved.file is not None and (np.isfinite(resolved.file.lower).any()
                                      or np.isfinite(resolved.file.upper).any()):
        out["position_limits"] = resolved.position_limits  # the file's, beside the robot's
    return out


def _optimizer(table: dict[str, Any]) -> dict[str, Any]:
    """The [optimizer] table as timejerk.optimize keywords, each value checked by the options'
    own validation (the core's ArgumentError, re-keyed as optimizer.<key>)."""
    check_keys(table, "optimizer")
    result: dict[str, Any] = {}
    for key, value in table.items():
        where = f"optimizer.{key}"
        if key == "method":
            try:
                plan_method(string(value, where))
            except ValueError:
                names = method_names('"')
                raise ValueError(f"{where} must be {names}, got {value!r}") from None
            value = value.lower()
        elif key in ("box_lo", "box_hi"):
            value = number(value, where)
        result[key] = value
    try:  # types, ranges and the options that depend on each other (subgroups vs particles)
        plan_options(**result).validate()
    except _core.ArgumentError as error:
        raise rekeyed(error, f"optimizer.{error.argument}") from None
    return result


# ---- the task ----

def _task(robot: _core.Robot, path: _core.Path, q0: np.ndarray,
          settings: dict[str, Any]) -> _core.Task:
    try:
        return _core.Task(robot, path, q0, **settings)
    except _core.UnreachableError as error:
        if error.segment is None:
            raise
        located = _core.UnreachableError(f"path.segments[{error.segment}]: {error}")
        located.waypoint, located.joint, located.segment = error.waypoint, error.joint, \
            error.segment
        raise located from None
    except _core.ArgumentError as error:
        if error.argument in SETTING_TABLES:
            raise rekeyed(error, f"{SETTING_TABLES[error.argument]}.{error.argument}") from None
        if error.argument.startswith("payload."):
            raise rekeyed(error, f"limits.{error.argument}") from None
        if error.argument == "initial_configuration":
            raise rekeyed(error, "robot.initial_configuration") from None
        raise
