"""Joint paths in: waypoints from NumPy, CSV, a ROS 2 JointTrajectory YAML or a rosbag2.

``read_joint_path(file)`` returns a ``JointPath``: positions (M, n) [rad], joint names (or None
for a CSV without header) and the file's times (M,) [s] or None. Given times are only a start
for retiming; the geometry is what is kept.

``clean_joint_path(q, ...)`` (applied by the reader) checks and tidies any waypoints:
finite, at least two distinct; consecutive duplicates (every joint within
``duplicate_tolerance`` [rad] of the previous kept waypoint) merged; a step larger than
``max_joint_step`` [rad] between neighbours is a ValueError naming the waypoint (0-based, in
the input) and the joint.

Dense inputs (hundreds to thousands of points from a sampling planner) work as they are; to
plan faster ``reduce_waypoints(q, tolerance)`` keeps a subset such that every dropped waypoint
lies within ``tolerance`` [rad] (per joint) of the straight joint-space segment between the
kept waypoints around it (Ramer-Douglas-Peucker in the max-norm): the polyline through the kept
waypoints stays within ``tolerance`` of every input waypoint. It never drops the first or the
last and never makes a segment longer than ``max_joint_step``.

CSV: comma-separated numbers, one waypoint per row; an optional header row of joint names, and
optionally a first column named ``t`` / ``time`` [s] (a timejerk CSV export's ``t,q1..qn,...``
columns are read as times and positions, its derivatives ignored).
"""

from __future__ import annotations

import dataclasses
import pathlib
import stat
from collections.abc import Sequence

import numpy as np

from timejerk import _core
from timejerk.errors import shown
from timejerk.io.values import number, real_array
from timejerk.io import ros
from timejerk.io.joint_csv import read_csv

# [rad]: no guard by default (a joint path's steps are the user's: a base turning 180 deg in
# one step is a valid sparse path); JOINT_PATH_MAX_JOINT_STEP (pi/2) given explicitly catches
# a 2 pi wrap-around or a pi branch flip in recorded data
DEFAULT_MAX_JOINT_STEP: float | None = None
DUPLICATE_TOLERANCE = _core.DUPLICATE_TOLERANCE  # [rad]


@dataclasses.dataclass(frozen=True)
class JointPath:
    """Waypoints (M, n) [rad], joint names (n,) or None, times (M,) [s] or None, and for each
    waypoint its row in the source (``source_index`` (M,): duplicates merged away)."""

    positions: np.ndarray
    joint_names: list[str] | None
    times: np.ndarray | None
    source_index: np.ndarray
    source: str = "array"

    @property
    def dof(self) -> int:
        return self.positions.shape[1]

    def __len__(self) -> int:
        return len(self.positions)


def clean_joint_path(q, joint_names: Sequence[str] | None = None, times=None,
                     max_joint_step: float | None = DEFAULT_MAX_JOINT_STEP,
                     duplicate_tolerance: float = DUPLICATE_TOLERANCE,
                     source: str = "q") -> JointPath:
    """Checked waypoints with consecutive duplicates merged (see the module docstring)."""
    q = _waypoints(q, source)
    if q.ndim != 2 or q.shape[0] < 2 or q.shape[1] < 1:
        raise ValueError(f"{source}: waypoints must be (M, n) with M >= 2, n >= 1, got shape "
                         f"{q.shape}")
    bad = np.argwhere(~np.isfinite(q))
    if len(bad):
        i, j = bad[0]
        raise ValueError(f"{source}: waypoint {i} joint {_joint(joint_names, j)} is "
                         f"{float(q[i, j])!r}")
    if joint_names is not None:
        joint_names = _joint_names(joint_names, q.shape[1], source)
    if max_joint_step is not None:
        max_joint_step = number(max_joint_step, "max_joint_step", positive=True, unit="rad")
    duplicate_tolerance = number(duplicate_tolerance, "duplicate_tolerance", nonnegative=True,
                                 unit="rad")
    if times is not None:
        times = real_array(times, f"{source}: times")
        if times.shape != (len(q),):
            raise ValueError(f"{source}: times must be ({len(q)},) finite numbers, got shape "
                             f"{times.shape}")
        if np.any(np.diff(times) < 0):
            k = int(np.flatnonzero(np.diff(times) < 0)[0]) + 1
            raise ValueError(f"{source}: times decrease at waypoint {k} ({shown(times[k - 1])} -> "
                             f"{shown(times[k])})")
    keep_index = np.asarray(_core.distinct_waypoints(q, duplicate_tolerance), dtype=np.intp)
    if len(keep_index) < 2:
        raise ValueError(f"{source}: needs at least 2 distinct waypoints, all {len(q)} are the "
                         "same")
    kept = q[keep_index]
    if max_joint_step is not None:
        steps = np.abs(np.diff(kept, axis=0))
        if steps.max() > max_joint_step:
            k, j = np.unravel_index(int(np.argmax(steps > max_joint_step)), steps.shape)
            raise ValueError(
                f"{source}: waypoint {keep_index[k + 1]} jumps {steps[k, j]:.6g} rad on joint "
                f"{_joint(joint_names, j)} from waypoint {keep_index[k]} (max_joint_step "
                f"{max_joint_step:g} rad); insert waypoints in between or raise max_joint_step")
    return JointPath(kept, joint_names, None if times is None else times[keep_index],
                     keep_index, source)


def _waypoints(q, source: str) -> np.ndarray:
    """q as a float array; bool, complex, string and ragged inputs are a ValueError (never cast
    to 0/1 rad or to their real part)."""
    if isinstance(q, np.ndarray) and q.dtype.kind in "iuf":
        return np.array(q, dtype=float)
    try:
        kind = np.asarray(q).dtype.kind if not isinstance(q, (str, bytes)) else "U"
        if kind in "iuf" and not isinstance(q, np.ndarray):  # a list: True among floats?
            if any(isinstance(x, (bool, np.bool_)) for x in np.asarray(q, dtype=object).flat):
                kind = "b"
    except ValueError:  # ragged
        kind = "O"
    if kind not in "iufO":
        what = {"b": "booleans", "c": "complex numbers"}.get(kind, "no numbers")
        raise ValueError(f"{source}: waypoints must be an (M, n) array of real numbers, got "
                         f"{what} {shown(q)}")
    try:
        return real_array(q, f"{source}: waypoints")
    except ValueError:
        raise ValueError(f"{source}: waypoints must be an (M, n) array of numbers, got "
                         f"{shown(q)}") from None


def _joint_names(names: Sequence[str], n: int, source: str) -> list[str]:
    """The names as a list: n distinct non-empty strings, else a ValueError naming them."""
    if isinstance(names, str):
        raise ValueError(f"{source}: joint_names must be a list of {n} names, got {shown(names)}")
    names = list(names)
    if len(names) != n:
        raise ValueError(f"{source}: {len(names)} joint names for {n} columns")
    if not all(isinstance(name, str) and name for name in names):
        raise ValueError(f"{source}: joint_names must be non-empty strings, got {shown(names)}")
    twice = [name for k, name in enumerate(names) if name in names[:k]]
    if twice:
        raise ValueError(f"{source}: joint_names must be distinct; {shown(twice[0])} appears "
                         "twice")
    return names


def _joint(names: Sequence[str] | None, j: int) -> str:
    return f"{j + 1} ({names[j]})" if names is not None else f"{j + 1}"


def reduce_waypoints(q, tolerance: float, max_joint_step: float | None = None) -> np.ndarray:
    """Indices of the waypoints (M, n) to keep so that every dropped one is within tolerance
    [rad] per joint of the chord between its kept neighbours (see the module docstring)."""
    q = _waypoints(q, "reduce_waypoints: q")
    if q.ndim != 2 or q.shape[0] < 1 or q.shape[1] < 1:
        raise ValueError(f"reduce_waypoints: q must be (M, n) waypoints with M >= 1, n >= 1, got "
                         f"shape {q.shape}")
    bad = np.argwhere(~np.isfinite(q))
    if len(bad):
        raise ValueError(f"reduce_waypoints: q waypoint {bad[0][0]} joint {bad[0][1] + 1} is "
                         f"{float(q[tuple(bad[0])])!r}")
    tolerance = number(tolerance, "tolerance", nonnegative=True, unit="rad")
    if max_joint_step is not None:
        max_joint_step = number(max_joint_step, "max_joint_step", positive=True, unit="rad")
    keep = np.zeros(len(q), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(q) - 1)]
    while stack:
        lo, hi = stack.pop()
        if hi - lo < 2:
            continue
        s = np.linspace(0.0, 1.0, hi - lo + 1)[1:-1, None]
        chord = q[lo] + s * (q[hi] - q[lo])
        gap = np.abs(q[lo + 1:hi] - chord).max(axis=1)
        worst = int(np.argmax(gap))
        too_long = max_joint_step is not None and np.abs(q[hi] - q[lo]).max() > max_joint_step
        if gap[worst] > tolerance or too_long:
            mid = lo + 1 + worst
            keep[mid] = True
            stack += [(lo, mid), (mid, hi)]
    return np.flatnonzero(keep)


def reduction_error(q, kept: np.ndarray) -> float:
    """Max over the input waypoints of their max-norm distance [rad] from the chord of kept
    waypoints, at the same parameter as reduce_waypoints uses (index fraction)."""
    q = np.asarray(q, dtype=float)
    worst = 0.0
    for lo, hi in zip(kept[:-1], kept[1:]):
        s = np.linspace(0.0, 1.0, hi - lo + 1)[:, None]
        worst = max(worst, float(np.abs(q[lo:hi + 1] - (q[lo] + s * (q[hi] - q[lo]))).max()))
    return worst


# ---- files ----

def _read_csv(path: pathlib.Path) -> tuple[np.ndarray, list[str] | None, np.ndarray | None]:

    return read_csv(path)


def _regular(path: pathlib.Path) -> None:
    """ValueError unless `path` is a regular file, or a folder of regular files and folders
    (a rosbag2): a FIFO or device would block or never end when opened."""
    entries = [path]
    if path.is_dir():
        entries += list(path.iterdir())[:10_000]
    for entry in entries:
        mode = entry.stat().st_mode
        if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):
            raise ValueError(f"joint path: {str(entry)!r} is not a regular file")


def read_joint_path(file: str | pathlib.Path, topic: str | None = None,
                    max_joint_step: float | None = DEFAULT_MAX_JOINT_STEP,
                    duplicate_tolerance: float = DUPLICATE_TOLERANCE) -> JointPath:
    """Waypoints of a CSV (``.csv``), JointTrajectory YAML (``.yaml``/``.yml``) or rosbag2 (a
    directory with metadata.yaml, or a ``.mcap`` / ``.db3`` file; `topic` picks the
    JointTrajectory or JointState topic), cleaned by clean_joint_path. ValueError naming the
    file and the key, line or value for a malformed file."""

    path = pathlib.Path(file)
    if not path.exists():
        raise ValueError(f"file: {path} does not exist")
    suffix = path.suffix.lower() or (path.name.lower() if path.name.startswith(".") else "")
    _regular(path)
    if path.is_dir() or suffix in (".mcap", ".db3"):
        found = ros.read_bag(path, topic)
        q, names, times = found.positions, found.joint_names, found.times
    elif suffix in (".yaml", ".yml"):
        found = ros.read_ros_yaml(path)
        q, names, times = found.positions, found.joint_names, found.times
    elif suffix in (".csv", ".txt"):
        q, names, times = _read_csv(path)
    else:
        raise ValueError(f"file: {path} is not a .csv, .yaml/.yml, .mcap, .db3 or rosbag2 "
                         "directory")
    return clean_joint_path(q, names, times, max_joint_step, duplicate_tolerance, str(path))
