"""The task file's schema, the leaf of ``timejerk.taskfile``: the known tables and keys, the robot
names, the readers of numbers, vectors and limits (each ValueError names the key; every number
goes through ``timejerk.io.values``, the one reader of numbers of every file format), and the
mapping of the core's structured errors (``timejerk.ArgumentError`` fields) to keys.

It imports nothing of the subpackage (only ``timejerk.io.values`` / ``timejerk.io.files``,
which import nothing of timejerk); ``path``, ``reader`` and ``writer`` import it.
"""

from __future__ import annotations


import difflib
import math
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.errors import shown
from timejerk.io import values
from timejerk.endstate import END_STATE_KEYS
from timejerk.planning import PLAN_OPTIONS, SWARM_OPTIONS

ROBOTS = tuple(_core.Robot.builtin_names())  # the core's built-in arms
_FIRST = ("seed", "particles", "iterations", "threads")
OPTIMIZER_KEYS = ("method",) + PLAN_OPTIONS + tuple(k for k in _FIRST if k in SWARM_OPTIONS) + \
    tuple(sorted(set(SWARM_OPTIONS) - set(_FIRST)))

# Which table each Task setting lives in (also maps the core's argument names to keys).
SETTING_TABLES = {"intervals": "timing", "duration": "timing", "accel_fraction": "timing",
                  "jerk_fraction": "timing", "vmax": "limits", "amax": "limits",
                  "jmax": "limits", "max_joint_step": "limits", "a": "objective",
                  "b": "objective", "degree": "objective",
                  # the torque limits (beyond the paper): inverse dynamics of the robot
                  "torque_max": "limits", "payload": "limits", "gravity": "limits",
                  "viscous": "limits", "coulomb": "limits", "torque_samples": "limits",
                  # a Cartesian tolerance that chooses N (beyond the paper)
                  "tolerance": "timing", "orientation_tolerance": "timing",
                  # a tool (flange) speed limit [m/s] (beyond the paper)
                  "tool_speed_max": "limits", "tool_samples": "limits",
                  # a tool (flange) acceleration limit [m/s^2] (beyond the paper)
                  "tool_acceleration_max": "limits",
                  # moving ends (beyond the paper's rest to rest): joint values [rad/s^r]
                  **{key: "ends" for key in END_STATE_KEYS}}
# The tables of Task settings, in file order.
SETTING_TABLE_NAMES = ("timing", "limits", "objective", "ends")
# [limits] keys that are not Task settings: MoveIt's joint_limits.yaml and scaling factors
LIMIT_FILE_KEYS = ("joint_limits", "velocity_scaling", "acceleration_scaling")
SCHEMA: dict[str, tuple[str, ...]] = {
    "": ("robot", "path", "timing", "limits", "objective", "ends", "optimizer"),
    "robot": ("model", "urdf", "base", "tip", "initial_configuration"),
    "path": ("segments",),
    **{table: tuple(k for k, t in SETTING_TABLES.items() if t == table)
       + (LIMIT_FILE_KEYS if table == "limits" else ())
       for table in SETTING_TABLE_NAMES},
    "optimizer": OPTIMIZER_KEYS,
}
INTEGER_SETTINGS = ("intervals", "degree", "torque_samples", "tool_samples")
PAYLOAD_KEYS = ("mass", "center_of_mass", "inertia")
SEGMENT_KEYS = ("type", "start", "end", "via", "center", "axis", "angle", "angle_deg",
                "orientation", "rpy", "rpy_deg", "end_orientation", "end_rpy", "end_rpy_deg",
                "speed")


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
    """A finite number (TOML integer or float) within float range, as float; bool refused
    (``timejerk.io.values.number``, the reader of every number of every file)."""
    return values.number(value, where)


def integer(value: Any, where: str) -> int:
    """A TOML integer (not a bool) within the core's int range (the core checks the setting's
    own range)."""
    return values.integer(value, where, lo=-2**31, hi=2**31 - 1)


def string(value: Any, where: str) -> str:
    if not isinstance(value, str) or not value:
        raise ValueError(f"{where} must be a non-empty string, got {shown(value)}")
    return value


def vector(value: Any, where: str, size: int | None = None) -> np.ndarray:
    """A list of finite numbers (exactly `size` of them when given), each read by ``number``."""
    if not isinstance(value, list):
        expected = f"a list of {size} numbers" if size else "a list of numbers"
        raise ValueError(f"{where} must be {expected}, got {shown(value)}")
    items = [number(item, f"{where}[{i}]") for i, item in enumerate(value)]
    if size is not None and len(items) != size:
        raise ValueError(f"{where} must have {size} entries, got {len(items)}")
    return np.asarray(items, dtype=float)


def limit(value: Any, where: str, dof: int) -> np.ndarray:
    """A joint limit: one number or `dof`, each finite and > 0."""
    if not isinstance(value, list):
        if isinstance(value, (dict, str)) or value is None:
            raise ValueError(f"{where} must be a number or a list of {dof} numbers, got "
                             f"{shown(value)}")
        return np.array([values.number(value, where, positive=True)])
    v = vector(value, where)
    if v.size != dof:
        raise ValueError(f"{where} must be one number or {dof} (one per joint), got {v.size}")
    for i, item in enumerate(value):
        values.number(item, f"{where}[{i}]", positive=True)
    return v


def argument_error(key: str, reason: str) -> Exception:
    """A timejerk.ArgumentError about `key`: ``<key> <reason>``."""

    error = _core.ArgumentError(f"{key} {reason}")
    error.argument, error.reason = key, reason
    return error


def torque_max(value: Any, where: str, dof: int) -> Any:
    """`torque_max`: "robot" (the robot's effort limits) or a joint limit [N m]."""
    if value == "robot":
        return value
    return limit(value, where, dof)


def friction(value: Any, where: str, dof: int) -> np.ndarray:
    """Viscous or Coulomb friction: one number or `dof`, each finite and >= 0."""
    v = np.atleast_1d(np.asarray(number(value, where) if _is_number(value)
                                 else vector(value, where), dtype=float))
    if v.size not in (1, dof):
        raise argument_error(where, f"must be one number or {dof} (one per joint), got {v.size}")
    for i, item in enumerate(v):
        if not item >= 0:
            raise argument_error(f"{where}[{i}]" if v.size > 1 else where,
                                 f"must be >= 0, got {item!r}")
    return v


def payload(value: Any, where: str) -> dict[str, Any]:
    """The payload table {mass [kg] >= 0, center_of_mass [m] (3 finite numbers, flange frame),
    inertia (optional: 3 rows of 3, about the centre of mass [kg m^2])}; ArgumentError naming
    the key."""
    if not isinstance(value, dict):
        raise argument_error(where, f"must be a table {{mass, center_of_mass}}, got {value!r}")
    check_keys(value, where, PAYLOAD_KEYS)
    if "mass" not in value:
        raise argument_error(f"{where}.mass", "is required [kg]")
    mass = value["mass"]
    if not _is_number(mass) or not math.isfinite(mass) or mass < 0:
        raise argument_error(f"{where}.mass", f"must be a finite number >= 0 [kg], got {mass!r}")
    out: dict[str, Any] = {"mass": float(mass)}
    com = value.get("center_of_mass", [0.0, 0.0, 0.0])
    if not isinstance(com, list) or len(com) != 3 or not all(
            _is_number(x) and math.isfinite(x) for x in com):
        raise argument_error(f"{where}.center_of_mass",
                             f"must be 3 finite numbers [m] (flange frame), got {com!r}")
    out["center_of_mass"] = np.asarray(com, dtype=float)
    if "inertia" in value:
        rows = value["inertia"]
        if not isinstance(rows, list) or len(rows) != 3:
            raise argument_error(f"{where}.inertia", f"must be 3 rows of 3 numbers, got {rows!r}")
        out["inertia"] = np.array([vector(r, f"{where}.inertia[{i}]", 3)
                                   for i, r in enumerate(rows)])
    return out
