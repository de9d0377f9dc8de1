"""The ``[[path.segments]]`` of a task file (format in ``timejerk.taskfile``): lines, arcs
through a via point, arcs by centre-axis-angle, orientations as quaternions or roll-pitch-yaw.

The core's segment and junction errors (``timejerk.ArgumentError``: the argument, e.g. ``via``,
and for junctions the 0-based segment) are re-raised in terms of the file's keys.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.rotations import rpy_to_quaternion
from timejerk.planning import rekeyed
from timejerk.taskfile.schema import SEGMENT_KEYS, check_keys, number, vector


def parse_path(table: Any) -> _core.Path:
    """The Path of the [path] table; ValueError naming path.segments[i].<key>."""
    if table is None or "segments" not in table:
        raise ValueError("path.segments is required: at least one [[path.segments]] table")
    check_keys(table, "path")
    segments = table["segments"]
    if not isinstance(segments, list) or not segments:
        raise ValueError(f"path.segments must be a non-empty array of tables "
                         f"([[path.segments]]), got {segments!r}")
    built: list[Any] = []
    for i, seg in enumerate(segments):
        built.append(_segment(seg, i, built[-1] if built else None))
    try:
        return _core.Path(built)
    except _core.ArgumentError as error:
        raise _junction_error(error) from None


def _orientation(seg: dict[str, Any], prefix: str, where: str) -> np.ndarray | None:
    keys = [prefix + k for k in ("orientation", "rpy", "rpy_deg")]
    given = [k for k in keys if k in seg]
    if len(given) > 1:
        raise ValueError(f"{where}: give one of `{'`, `'.join(given)}`, not several")
    if not given:
        return None
    key = given[0]
    if key.endswith("orientation"):
        q = vector(seg[key], f"{where}.{key}", 4)
        if not np.any(q):  # any scale is fine: the core normalises with scaling
            raise ValueError(f"{where}.{key} must be a quaternion [x, y, z, w] with non-zero norm, "
                             f"got {seg[key]!r}")
        return q
    rpy = vector(seg[key], f"{where}.{key}", 3)
    return rpy_to_quaternion(np.radians(rpy) if key.endswith("_deg") else rpy)


_GEOMETRY = ("end", "via", "center", "axis", "angle", "angle_deg")


def _segment(seg: Any, i: int, previous: Any) -> Any:
    where = f"path.segments[{i}]"
    if not isinstance(seg, dict):
        raise ValueError(f"{where} must be a table, got {seg!r}")
    check_keys(seg, where, SEGMENT_KEYS)
    kind = seg.get("type")
    if kind not in ("line", "arc"):
        raise ValueError(f"{where}.type must be \"line\" or \"arc\", got {kind!r}"
                         if "type" in seg else f"{where}.type is required (\"line\" or \"arc\")")
    if "start" in seg:
        start = vector(seg["start"], f"{where}.start", 3)
    elif previous is None:
        raise ValueError(f"{where}.start is required on the first segment")
    else:
        start = np.asarray(previous.end)
    start_q = _orientation(seg, "", where)
    if start_q is None:
        if previous is None:
            raise ValueError(f"{where}.orientation is required on the first segment "
                             "(or `rpy` / `rpy_deg`)")
        start_q = np.asarray(previous.end_orientation)
    end_q = _orientation(seg, "end_", where)
    geometry = {k for k in _GEOMETRY if k in seg}

    speed = None
    if "speed" in seg:
        speed = number(seg["speed"], f"{where}.speed")
        if not (math.isfinite(speed) and speed > 0):
            raise ValueError(f"{where}.speed must be a finite process speed > 0 [m/s], "
                             f"got {seg['speed']!r}")
    try:
        return _geometry(seg, kind, start, start_q, end_q, geometry, where, _point_of(seg, where),
                         speed)
    except _core.ArgumentError as error:  # the core's, about one of Line's or Arc's arguments
        key = _CORE_KEYS.get(error.argument, error.argument)
        if key == "angle" and "angle_deg" in seg:
            key = "angle_deg"
        raise rekeyed(error, f"{where}.{key}") from None


def _point_of(seg: dict[str, Any], where: str) -> Any:
    """point(key, form): the (3,) vector seg[key], required for `form`."""
    def point(key: str, form: str) -> np.ndarray:
        if key not in seg:
            raise ValueError(f"{where}.{key} is required for {form}")
        return vector(seg[key], f"{where}.{key}", 3)
    return point


def _geometry(seg: dict[str, Any], kind: str, start: np.ndarray, start_q: Any, end_q: Any,
              geometry: set[str], where: str, point_at: Any, speed: float | None) -> Any:
    def point(key: str) -> np.ndarray:
        return point_at(key, form)

    def refuse(allowed: set[str]) -> None:
        extra = sorted(geometry - allowed)
        if extra:
            raise ValueError(f"{where}.{extra[0]} is not used by {form}")

    if kind == "line":
        form = "a line (start, end)"
        refuse({"end"})
        return _core.Line(start, point("end"), start_q, end_q, speed)
    if "via" in seg or "center" not in seg:
        form = "an arc through a via point (start, via, end)"
        refuse({"via", "end"})
        if "via" not in seg and geometry & {"axis", "angle", "angle_deg"}:
            raise ValueError(f"{where}.center is required for an arc by centre, axis and "
                             "angle")
        return _core.Arc(start, point("via"), point("end"), start_q, end_q, speed)
    form = "an arc by centre, axis and angle (its end follows from the angle)"
    refuse({"center", "axis", "angle", "angle_deg"})
    if ("angle" in seg) == ("angle_deg" in seg):
        raise ValueError(f"{where}: give `angle` [rad] or `angle_deg`"
                         + (", not both" if "angle" in seg else ""))
    key, full_turn = ("angle", 2 * math.pi) if "angle" in seg else ("angle_deg", 360.0)
    angle = number(seg[key], f"{where}.{key}")
    if not 0 < abs(angle) < full_turn:
        raise ValueError(f"{where}.{key} must satisfy 0 < |{key}| < "
                         f"{'2 pi' if key == 'angle' else '360'}, got {seg[key]!r}")
    angle = angle if key == "angle" else math.radians(angle)
    return _core.Arc.from_center(point("center"), point("axis"), angle, start, start_q, end_q,
                                 speed)


# The core's argument names that differ from the segment's keys.
_CORE_KEYS = {"start_orientation": "orientation"}


def _junction_error(error: Any) -> Any:
    """Path's junction error (its 0-based `segment` k, `argument` start / tangent / orientation)
    as path.segments[k-1] -> path.segments[k]."""
    k = error.segment
    if k is None:
        return rekeyed(error, "path.segments", f"path.segments: {error}")
    hint = "; omit its `start` to continue from the previous end" if error.argument == "start" \
        else ""
    return rekeyed(error, f"path.segments[{k}].{error.argument}",
                   f"path.segments[{k - 1}] -> path.segments[{k}]: {error.argument} "
                   f"{error.reason}{hint}")
