"""MoveIt's joint_limits.yaml, read with PyYAML, with MoveIt's scaling factors.

The file (a MoveIt config package's ``config/joint_limits.yaml``)::

    default_velocity_scaling_factor: 0.1
    default_acceleration_scaling_factor: 0.1
    joint_limits:
      panda_joint1:
        has_velocity_limits: true
        max_velocity: 2.175          # [rad/s] ([m/s] prismatic)
        has_acceleration_limits: true
        max_acceleration: 3.75       # [rad/s^2]
        has_jerk_limits: true
        max_jerk: 7500.0             # [rad/s^3]

(also nested under ``robot_description_planning:``, as a ROS 2 parameter file has it). A limit
counts only when its ``has_*_limits`` is true, as in MoveIt. Other keys MoveIt knows
(position, deceleration, effort and soft limits, angle_wraps) are accepted; position limits are
read, the rest ignored. An unknown key or an unknown joint name is a ValueError naming it and
suggesting the near miss.

Scaling as in MoveIt's time parameterisation: velocities are multiplied by the velocity scaling
factor and accelerations by the acceleration scaling factor, both in (0, 1]; a factor not
given is the file's ``default_*_scaling_factor`` (or 1). Jerk limits are not scaled (MoveIt has
no jerk scaling factor).
"""

from __future__ import annotations

import dataclasses
import math
import pathlib
from collections.abc import Sequence
from typing import Any

import numpy as np

from timejerk.errors import did_you_mean, shown
from timejerk.io.values import check_limit, number
from timejerk.io.reading import read_file
from timejerk.io.yaml_document import load_yaml

JOINT_KEYS = (
    "has_position_limits", "min_position", "max_position",
    "has_velocity_limits", "max_velocity",
    "has_acceleration_limits", "max_acceleration",
    "has_deceleration_limits", "max_deceleration",
    "has_jerk_limits", "max_jerk",
    "has_effort_limits", "max_effort",
    "angle_wraps", "has_soft_limits", "k_position", "k_velocity", "soft_lower_limit",
    "soft_upper_limit",
)
MAX_BYTES = 16 * 1024 * 1024       # [B] a joint_limits.yaml is a few kB
MAX_URDF_BYTES = 64 * 1024 * 1024  # [B] as the core's URDF reader
TOP_KEYS = ("joint_limits", "default_velocity_scaling_factor",
            "default_acceleration_scaling_factor", "cartesian_limits")


@dataclasses.dataclass(frozen=True)
class JointLimits:
    """Limits per joint, in the order of ``joint_names``, already scaled: vmax [rad/s], amax
    [rad/s^2], jmax [rad/s^3] (n,) with inf where the file gives none; position lower / upper
    (n,) [rad] (-inf / inf where none); the scaling factors applied."""

    joint_names: list[str]
    vmax: np.ndarray
    amax: np.ndarray
    jmax: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    velocity_scaling: float
    acceleration_scaling: float
    source: str = ""

    def has(self, quantity: str) -> np.ndarray:
        """(n,) bool: whether the file limits `quantity` ('vmax', 'amax', 'jmax')."""
        return np.isfinite(getattr(self, quantity))

    @property
    def jmax_or_none(self) -> np.ndarray | None:
        """jmax for a Task: None when no joint has a jerk limit."""
        return self.jmax if self.has("jmax").any() else None


def scaling(name: str, value: Any, default: float) -> float:
    """A scaling factor in (0, 1]; None -> default."""
    if value is None:
        value = default
    x = number(value, name)
    if not 0 < x <= 1:
        raise ValueError(f"{name} must be a number in (0, 1], got {shown(value)}")
    return x


def _number(where: str, value: Any, positive: bool = True) -> float:
    return number(value, where, positive=positive)


def _flag(where: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"{where} must be true or false, got {shown(value)}")
    return value


def parse_joint_limits(data: Any, joint_names: Sequence[str], *,
                       other_joints: Sequence[str] = (), velocity_scaling: float | None = None,
                       acceleration_scaling: float | None = None,
                       source: str = "joint_limits") -> JointLimits:
    """JointLimits for joint_names from the parsed YAML `data`. Joints of the file in
    `other_joints` (e.g. a gripper's, in the URDF but not in the chain) are ignored; any other
    joint name of the file is an error. Joints the file does not list get no limits (inf)."""
    if isinstance(data, dict) and "robot_description_planning" in data \
            and "joint_limits" not in data:
        data = data["robot_description_planning"]
        source = f"{source}: robot_description_planning"
    if not isinstance(data, dict):
        raise ValueError(f"{source}: must be a mapping with a 'joint_limits' key")
    for key in data:
        if key not in TOP_KEYS:
            raise ValueError(f"{source}: unknown key {shown(key)}{did_you_mean(key, TOP_KEYS)}")
    v_scale = scaling("velocity_scaling", velocity_scaling,
                      scaling(f"{source}: default_velocity_scaling_factor",
                              data.get("default_velocity_scaling_factor", 1.0), 1.0))
    a_scale = scaling("acceleration_scaling", acceleration_scaling,
                      scaling(f"{source}: default_acceleration_scaling_factor",
                              data.get("default_acceleration_scaling_factor", 1.0), 1.0))
    joints = data.get("joint_limits", {})
    if not isinstance(joints, dict):
        raise ValueError(f"{source}: joint_limits must map joint names to their limits")
    names = list(joint_names)
    index = {name: j for j, name in enumerate(names)}
    n = len(names)
    out = {key: np.full(n, math.inf) for key in ("vmax", "amax", "jmax", "upper")}
    out["lower"] = np.full(n, -math.inf)
    for name, entry in joints.items():
        where = f"{source}: joint_limits.{str(name)[:100]}"
        if name not in index:
            if name in other_joints:
                continue
            raise ValueError(f"{source}: joint_limits has unknown joint {shown(name)}"
                             f"{did_you_mean(name, names)} (joints: {', '.join(names)})")
        if not isinstance(entry, dict):
            raise ValueError(f"{where} must be a mapping of limits, got {shown(entry)}")
        for key in entry:
            if key not in JOINT_KEYS:
                raise ValueError(f"{where}: unknown key {shown(key)}"
                                 f"{did_you_mean(key, JOINT_KEYS)}")
        j = index[name]
        for flag, key, target, scale in (("has_velocity_limits", "max_velocity", "vmax", v_scale),
                                         ("has_acceleration_limits", "max_acceleration", "amax",
                                          a_scale),
                                         ("has_jerk_limits", "max_jerk", "jmax", 1.0)):
            if _flag(f"{where}.{flag}", entry.get(flag, False)):
                if key not in entry:
                    raise ValueError(f"{where}: {flag} is true but {key} is missing")
                given = check_limit(_number(f"{where}.{key}", entry[key]), f"{where}.{key}", target)
                out[target][j] = scale * given
        if _flag(f"{where}.has_position_limits", entry.get("has_position_limits", False)):
            for key in ("min_position", "max_position"):
                if key not in entry:
                    raise ValueError(f"{where}: has_position_limits is true but {key} is missing")
            lo = _number(f"{where}.min_position", entry["min_position"], positive=False)
            hi = _number(f"{where}.max_position", entry["max_position"], positive=False)
            if not lo < hi:
                raise ValueError(f"{where}: min_position {lo!r} must be below max_position "
                                 f"{hi!r}")
            out["lower"][j], out["upper"][j] = lo, hi
    return JointLimits(names, out["vmax"], out["amax"], out["jmax"], out["lower"], out["upper"],
                       v_scale, a_scale, source)


def read_joint_limits(path: str | pathlib.Path, joint_names: Sequence[str], **kwargs: Any
                      ) -> JointLimits:
    """parse_joint_limits of a YAML file; ValueError naming the file for invalid YAML."""

    path = pathlib.Path(path)

    text = read_file(path, "joint_limits", MAX_BYTES)
    data = load_yaml(text, str(path))
    return parse_joint_limits(data, joint_names, source=str(path), **kwargs)


def joint_limits_of(joint_limits: Any, joint_names: Sequence[str], urdf: str | None = None,
                    **kwargs: Any) -> JointLimits | None:
    """The JointLimits of a joint_limits.yaml path, its parsed dict or a JointLimits (None for
    None); urdf: the robot's URDF, whose other joints (a gripper's) the file may list."""
    if joint_limits is None or isinstance(joint_limits, JointLimits):
        return joint_limits
    other = urdf_joint_names(urdf) if urdf is not None else ()
    if isinstance(joint_limits, dict):
        return parse_joint_limits(joint_limits, joint_names, other_joints=other, **kwargs)
    return read_joint_limits(joint_limits, joint_names, other_joints=other, **kwargs)


def urdf_joint_names(urdf: str | pathlib.Path) -> list[str]:
    """Every joint name of a URDF file or XML text (for ``other_joints``)."""
    import xml.etree.ElementTree as ET


    text = str(urdf)
    if not text.lstrip().startswith("<"):  # a file: regular (a FIFO would block), bounded
        text = read_file(urdf, "urdf", MAX_URDF_BYTES)
    try:
        root = ET.fromstring(text)
    except ET.ParseError as error:
        raise ValueError(f"urdf: {shown(str(urdf))}: cannot read joints: {error}") from None
    return [j.get("name") for j in root.iter("joint") if j.get("name")]
