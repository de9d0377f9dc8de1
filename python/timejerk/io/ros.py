"""ROS 2 interfaces without a ROS install: trajectory_msgs/msg/JointTrajectory as YAML and as a
rosbag2 (MCAP or sqlite3, written and read with the pure-Python ``rosbags`` package).

Exports: ``export_ros_yaml(result, path)`` writes the message in the form ``ros2 topic pub
/joint_trajectory_controller/joint_trajectory trajectory_msgs/msg/JointTrajectory "$(cat
path)"`` and action-goal files take; ``export_bag(result, path, topic=..., storage="mcap")``
writes a bag directory (rosbag2 format version 9) holding that one message. Both first check the
trajectory (``timejerk.io.export.check``) and then choose the knots with
``timejerk.certify.controller.controller_knots``: our waypoints, or a uniform ``rate_hz`` grid,
refined until the curve joint_trajectory_controller rebuilds from them (quintic from positions,
velocities and accelerations) keeps every limit. Each point holds our trajectory's exact
position [rad], velocity [rad/s] and acceleration [rad/s^2] at its ``time_from_start`` (whole
nanoseconds, as builtin_interfaces/Duration stores them); header.stamp is zero (start on
receipt). Files are all-or-nothing (a temporary name in the same folder, fsync, rename; a bag is
built in a temporary directory and renamed into place).

Readers (used by ``timejerk.io.joint_path``): ``read_ros_yaml(path)`` and ``read_bag(path, topic)``
return a ``RosJointPath`` (joint names, positions (M, n) [rad], times (M,) [s] or None).
"""

from __future__ import annotations

import dataclasses
import math
import os
import pathlib
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import yaml

from timejerk import _core
from timejerk.certify import controller as ctl
from timejerk.certify.check import check, held, trajectory_of
from timejerk.errors import did_you_mean, shown
from timejerk.io.files import atomic_write_set, output_folder
from timejerk.io.values import integer, number
from timejerk.io.reading import read_file
from timejerk.io.yaml_document import load_yaml

TRAJECTORY = "trajectory_msgs/msg/JointTrajectory"
JOINT_STATE = "sensor_msgs/msg/JointState"
DEFAULT_TOPIC = "/joint_trajectory_controller/joint_trajectory"
STORAGES = ("mcap", "sqlite3")
BAG_VERSION = 9
MAX_KNOTS = 100_000  # controller_knots' default max_knots: a longer --knot-rate grid is refused
MAX_POINTS = 100_001  # waypoints read from one message or topic (a task's N <= 100,000)
MAX_JOINTS = 512
MAX_DURATION_SEC = 2**31 - 1  # builtin_interfaces/Duration.sec is an int32 [s]
_POINT_KEYS = ("positions", "velocities", "accelerations", "effort", "time_from_start")
_MESSAGE_KEYS = ("header", "joint_names", "points")


# ---- all-or-nothing writes ----

def _atomic_write(path: pathlib.Path, text: str) -> None:
    """Writes text to path all-or-nothing (timejerk.io.files.atomic_write_set); the folder is
    made when missing."""
    output_folder(path.parent, "path")
    with atomic_write_set([path]) as (stream,):
        stream.write(text)


def _atomic_directory(path: pathlib.Path, build: Callable[[pathlib.Path], None]) -> None:
    """Creates directory `path` (which must not exist) whole (timejerk.io.files.atomic_write_set
    with a directory): build(tmp) fills a fresh path beside it; the folder is made if missing."""
    path = pathlib.Path(path)
    if os.path.lexists(path):
        raise FileExistsError(f"path: {path} exists already (a bag is never overwritten)")
    output_folder(path.parent, "path")
    with atomic_write_set([path], directories=[path]) as (target,):
        build(target)


# ---- exports ----

@dataclasses.dataclass(frozen=True)
class RosExport:
    """What an export wrote: our trajectory's check and the controller certificate of the
    exported knots (``controller.knots``)."""

    check: _core.TrajectoryCheck
    controller: ctl.ControllerCertificate


def _names(trajectory: _core.Trajectory, joint_names: Sequence[str] | None) -> list[str]:
    names = list(trajectory.task.joint_names if joint_names is None else joint_names)
    if len(names) != trajectory.task.dof or not all(isinstance(s, str) and s for s in names):
        raise ValueError(f"joint_names must be {trajectory.task.dof} non-empty strings, got "
                         f"{shown(joint_names)}")
    if len(set(names)) != len(names):
        raise ValueError(f"joint_names must be distinct, got {shown(names)}")
    return names


def _held(trajectory: _core.Trajectory, certificate: ctl.ControllerCertificate,
          mode: ctl.Interpolation) -> ctl.ControllerCertificate:
    """A controller certificate the caller already made (one refinement per run), held to what
    controller_knots would have returned: within limits, the same interpolation, knots from 0
    to the trajectory's end."""
    if not isinstance(certificate, ctl.ControllerCertificate):
        raise ValueError(f"certificate must be a ControllerCertificate (controller_knots), got "
                         f"{shown(certificate)}")
    if certificate.interpolation != mode:
        raise ValueError(f"certificate: its knots are {certificate.interpolation.name}, the "
                         f"export {mode.name}")
    t_ns = certificate.knots.t_ns
    end = int(round(trajectory.duration * 1e9))
    if len(t_ns) < 2 or int(t_ns[0]) != 0 or abs(int(t_ns[-1]) - end) > 1:
        raise ValueError("certificate: its knots do not span this trajectory "
                         f"(0 to {end} ns)")
    if not certificate.within_limits:
        raise ctl.ControllerLimitError("the controller certificate of the knots fails (" +
                                       "; ".join(certificate.violations) + "): not exported")
    return certificate


def _prepare(x: Any, rate_hz: float | None, interpolation: str | ctl.Interpolation,
             max_deviation: float | None, checked: _core.TrajectoryCheck | None = None,
             certificate: ctl.ControllerCertificate | None = None
             ) -> tuple[_core.Trajectory, RosExport]:
    trajectory = trajectory_of(x)
    mode = ctl.as_interpolation(interpolation)
    check_knot_rate(trajectory, rate_hz)
    if max_deviation is not None:  # before any work (a negative one refined without end)
        number(max_deviation, "max_deviation", positive=True, unit="rad")
    checked = check(trajectory) if checked is None else held(trajectory, checked)
    if certificate is None:
        certificate = ctl.controller_knots(trajectory, rate_hz, mode, max_deviation=max_deviation)
    else:
        certificate = _held(trajectory, certificate, mode)
    return trajectory, RosExport(checked, certificate)


def check_knot_rate(trajectory: _core.Trajectory, rate_hz: float | None,
                    name: str = "rate_hz") -> None:
    """ValueError naming `name` unless rate_hz is None or a rate in (0, MAX_RATE_HZ] [Hz] whose
    uniform grid over the trajectory has at most MAX_KNOTS knots (checked before any work)."""
    if rate_hz is None:
        return
    rate = ctl.knot_rate(rate_hz, name)
    count = math.floor(trajectory.duration * rate) + 2
    if count > MAX_KNOTS:
        raise ValueError(f"{name} {rate:g} Hz over {trajectory.duration:.6g} s gives {count} "
                         f"knots, more than the {MAX_KNOTS} allowed")


def joint_trajectory_message(names: Sequence[str], knots: ctl.Knots,
                             mode: ctl.Interpolation = ctl.Interpolation.quintic
                             ) -> dict[str, Any]:
    """The JointTrajectory message as plain data (the fields the interpolation mode uses)."""
    points = []
    for k in range(len(knots)):
        t = int(knots.t_ns[k])
        point: dict[str, Any] = {"positions": knots.q[k].tolist()}
        point["velocities"] = knots.qd[k].tolist() if mode.value >= 1 else []
        point["accelerations"] = knots.qdd[k].tolist() if mode.value >= 2 else []
        point["effort"] = []
        point["time_from_start"] = {"sec": t // ctl.NS, "nanosec": t % ctl.NS}
        points.append(point)
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""},
            "joint_names": list(names), "points": points}


def export_ros_yaml(x: Any, path: str | pathlib.Path, rate_hz: float | None = None,
                    interpolation: str | ctl.Interpolation = "quintic",
                    joint_names: Sequence[str] | None = None,
                    max_deviation: float | None = None) -> RosExport:
    """Checks, chooses the knots and writes the JointTrajectory message as YAML.

    rate_hz: None starts from our waypoints, else from a uniform grid [Hz]; interpolation:
    which fields the points carry (quintic: positions, velocities, accelerations; cubic: no
    accelerations; linear: positions only); joint_names: default the robot's; max_deviation
    [rad]: also keep the executed curve this close to ours. Raises TrajectoryLimitError or
    ControllerLimitError without writing anything."""
    text, report = yaml_text(x, rate_hz, interpolation, joint_names, max_deviation)
    _atomic_write(pathlib.Path(path), text)
    return report


def yaml_text(x: Any, rate_hz: float | None = None,
              interpolation: str | ctl.Interpolation = "quintic",
              joint_names: Sequence[str] | None = None, max_deviation: float | None = None,
              checked: _core.TrajectoryCheck | None = None,
              certificate: ctl.ControllerCertificate | None = None) -> tuple[str, RosExport]:
    """The checked JointTrajectory YAML text (as export_ros_yaml writes it) and its report
    (checked: the trajectory's check when the caller made it already; certificate: likewise
    its ``controller_knots``, whose knots are then exported as they are)."""
    trajectory, report = _prepare(x, rate_hz, interpolation, max_deviation, checked, certificate)
    msg = joint_trajectory_message(_names(trajectory, joint_names), report.controller.knots,
                                   report.controller.interpolation)
    return yaml.safe_dump(msg, default_flow_style=None, sort_keys=False, width=1 << 16), report


def _typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_HUMBLE)


def _ros_message(store, msg: dict[str, Any]):
    types = store.types
    Duration, Time = types["builtin_interfaces/msg/Duration"], types["builtin_interfaces/msg/Time"]
    Header = types["std_msgs/msg/Header"]
    Point = types["trajectory_msgs/msg/JointTrajectoryPoint"]

    def arr(values):
        return np.asarray(values, dtype=np.float64)

    points = [Point(positions=arr(p["positions"]), velocities=arr(p["velocities"]),
                    accelerations=arr(p["accelerations"]), effort=arr(p["effort"]),
                    time_from_start=Duration(sec=p["time_from_start"]["sec"],
                                             nanosec=p["time_from_start"]["nanosec"]))
              for p in msg["points"]]
    return types[TRAJECTORY](header=Header(stamp=Time(sec=0, nanosec=0), frame_id=""),
                             joint_names=msg["joint_names"], points=points)


def export_bag(x: Any, path: str | pathlib.Path, topic: str = DEFAULT_TOPIC,
               storage: str = "mcap", rate_hz: float | None = None,
               interpolation: str | ctl.Interpolation = "quintic",
               joint_names: Sequence[str] | None = None, max_deviation: float | None = None,
               timestamp_ns: int = 0) -> RosExport:
    """Checks, chooses the knots (as export_ros_yaml) and writes a rosbag2 directory `path`
    (which must not exist) with one JointTrajectory message on `topic` at bag time
    timestamp_ns [ns]; storage "mcap" or "sqlite3"."""
    if storage not in STORAGES:
        raise ValueError(f"storage must be one of {', '.join(STORAGES)}, got {shown(storage)}")
    if not (isinstance(topic, str) and topic.startswith("/") and len(topic) > 1):
        raise ValueError(f"topic must be an absolute ROS name like {DEFAULT_TOPIC!r}, got "
                         f"{shown(topic)}")
    integer(timestamp_ns, "timestamp_ns", 0, 2**63 - 1)  # rosbag2 stores an int64 [ns]
    trajectory, report = _prepare(x, rate_hz, interpolation, max_deviation)
    msg = joint_trajectory_message(_names(trajectory, joint_names), report.controller.knots,
                                   report.controller.interpolation)
    _atomic_directory(pathlib.Path(path), bag_builder(msg, topic, storage, timestamp_ns))
    return report


def bag_builder(msg: dict[str, Any], topic: str = DEFAULT_TOPIC, storage: str = "mcap",
                timestamp_ns: int = 0) -> Callable[[pathlib.Path], None]:
    """A function writing the rosbag2 directory (given its path) of the one message `msg`."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    store = _typestore()
    data = store.serialize_cdr(_ros_message(store, msg), TRAJECTORY)
    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3

    def build(target: pathlib.Path) -> None:
        with Writer(target, version=BAG_VERSION, storage_plugin=plugin) as writer:
            connection = writer.add_connection(topic, TRAJECTORY, typestore=store)
            writer.write(connection, timestamp_ns, data)

    return build


# ---- readers ----

@dataclasses.dataclass(frozen=True)
class RosJointPath:
    """Joint positions read from a ROS file: names (n,), positions (M, n) [rad], times (M,)
    [s] from time_from_start or the stamps (None when all are zero)."""

    joint_names: list[str]
    positions: np.ndarray
    times: np.ndarray | None


def _unknown(where: str, key: str, allowed: Sequence[str]) -> ValueError:
    """ValueError "<where>: unknown key 'x'" and the closest allowed key, or all of them."""
    hint = did_you_mean(key, allowed) or f" (allowed: {', '.join(allowed)})"
    return ValueError(f"{where}: unknown key {shown(key)}{hint}")


def _duration(where: str, value: Any) -> float:
    if isinstance(value, dict):
        for key in value:
            if key not in ("sec", "nanosec"):
                raise _unknown(where, key, ("sec", "nanosec"))
        # builtin_interfaces/Duration: int32 sec, uint32 nanosec; a path starts at >= 0
        sec = integer(value.get("sec", 0), f"{where}.sec", 0, MAX_DURATION_SEC)
        nsec = integer(value.get("nanosec", 0), f"{where}.nanosec", 0, ctl.NS - 1)
        return sec + nsec * 1e-9
    raise ValueError(f"{where}: must be {{sec: ..., nanosec: ...}}, got {shown(value)}")


def _vector(where: str, value: Any, n: int) -> list[float]:
    if not isinstance(value, list) or len(value) != n:
        raise ValueError(f"{where}: must be a list of {n} finite numbers, got {shown(value)}")
    return [number(v, f"{where}[{k}]") for k, v in enumerate(value)]


def _type(value: Any) -> str:
    return "a list" if isinstance(value, list) else type(value).__name__


def joint_path_from_message(msg: Any, where: str) -> RosJointPath:
    """Positions of a JointTrajectory given as plain data (YAML); ValueError naming the key."""
    if not isinstance(msg, dict):
        raise ValueError(f"{where}: must be a JointTrajectory mapping, got {_type(msg)}")
    for wrapper in ("trajectory", "joint_trajectory"):  # action goal, moveit RobotTrajectory
        if wrapper in msg and "points" not in msg:
            return joint_path_from_message(msg[wrapper], f"{where}: {wrapper}")
    for key in msg:
        if key not in _MESSAGE_KEYS:
            raise _unknown(where, str(key), _MESSAGE_KEYS)
    names = msg.get("joint_names")
    if not isinstance(names, list) or not names or not all(isinstance(s, str) and s
                                                           for s in names):
        raise ValueError(f"{where}: joint_names must be a non-empty list of names, got "
                         f"{shown(names)}")
    if len(names) > MAX_JOINTS:
        raise ValueError(f"{where}: joint_names has {len(names)} names, more than the "
                         f"{MAX_JOINTS} allowed")
    if len(set(names)) != len(names):
        twice = [name for k, name in enumerate(names) if name in names[:k]]
        raise ValueError(f"{where}: joint_names has duplicates: {shown(twice[0])} appears twice")
    points = msg.get("points")
    if not isinstance(points, list) or not points:
        raise ValueError(f"{where}: points must be a non-empty list, got {shown(points)}")
    if len(points) > MAX_POINTS:
        raise ValueError(f"{where}: points has {len(points)} entries, more than the {MAX_POINTS} "
                         "waypoints a task takes")
    positions, times = [], []
    for i, point in enumerate(points):
        at = f"{where}: points[{i}]"
        if not isinstance(point, dict):
            raise ValueError(f"{at}: must be a mapping, got {shown(point)}")
        for key in point:
            if key not in _POINT_KEYS:
                raise _unknown(at, str(key), _POINT_KEYS)
        if "positions" not in point:
            raise ValueError(f"{at}: has no positions")
        positions.append(_vector(f"{at}.positions", point["positions"], len(names)))
        times.append(_duration(f"{at}.time_from_start", point.get("time_from_start", {})))
    t = np.array(times)
    return RosJointPath(names, np.array(positions), t if np.any(t != 0) else None)


def read_ros_yaml(path: str | pathlib.Path) -> RosJointPath:
    """A JointTrajectory YAML file (also wrapped as a FollowJointTrajectory goal's
    ``trajectory:`` or a RobotTrajectory's ``joint_trajectory:``)."""
    path = pathlib.Path(path)


    text = read_file(path, "joint path")
    return joint_path_from_message(load_yaml(text, str(path)), str(path))


def read_bag(path: str | pathlib.Path, topic: str | None = None) -> RosJointPath:
    """A rosbag2 (directory, or a bare .mcap / .db3 file): the JointTrajectory message on
    `topic`, or the stream of JointState messages on it (times from the header stamps, else
    the bag's). Without `topic`, the bag must have exactly one such topic. At most MAX_POINTS
    JointState messages are read (refused at the first one past the cap); undecodable CDR is a
    ValueError naming the topic and the message."""
    from rosbags.rosbag2 import Reader

    path = pathlib.Path(path)
    try:
        reader = Reader(path)
        reader.open()
    except Exception as error:  # rosbags raises its own errors and FileNotFoundError
        raise ValueError(f"{path}: not a readable rosbag2: {_short(error)}") from None
    try:
        connections = list(reader.connections)
        usable = [c for c in connections if c.msgtype in (TRAJECTORY, JOINT_STATE)]
        if not usable:
            found = ", ".join(sorted({f"{c.topic} ({c.msgtype})" for c in connections})[:20])
            raise ValueError(f"{path}: no {TRAJECTORY} or {JOINT_STATE} topic; the bag has "
                             f"{found or 'no topics'}")
        if topic is not None:
            chosen = [c for c in usable if c.topic == topic]
            if not chosen:
                raise ValueError(f"{path}: topic {shown(topic)} has no JointTrajectory or "
                                 f"JointState messages; topics: "
                                 f"{sorted({c.topic for c in usable})}")
        else:
            if len({c.topic for c in usable}) != 1:
                raise ValueError(f"{path}: choose the topic (topic=, --topic) from "
                                 f"{sorted({c.topic for c in usable})} (JointTrajectory or "
                                 "JointState topics)")
            chosen = usable
        if len({c.msgtype for c in chosen}) != 1:
            raise ValueError(f"{path}: topic {chosen[0].topic} mixes JointTrajectory and "
                             "JointState messages")
        where = f"{path}: {chosen[0].topic}"
        cap = 1 if chosen[0].msgtype == TRAJECTORY else MAX_POINTS
        messages = _messages(reader, chosen, where, cap)
    finally:
        reader.close()
    if not messages:
        raise ValueError(f"{where}: the topic holds no messages")
    if chosen[0].msgtype == TRAJECTORY:
        m = messages[0][2]
        plain = {"joint_names": list(m.joint_names), "points": [
            {"positions": p.positions.tolist(),
             "time_from_start": {"sec": int(p.time_from_start.sec),
                                 "nanosec": int(p.time_from_start.nanosec)}}
            for p in m.points[:MAX_POINTS + 1]]}
        return joint_path_from_message(plain, where)
    return _joint_states(messages, where)


def _short(error: BaseException, limit: int = 200) -> str:
    text = " ".join(str(error).split()) or type(error).__name__
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _messages(reader: Any, chosen: list, where: str, cap: int) -> list:
    """(msgtype, bag time [ns], message) of the chosen connections, at most `cap` (ValueError
    at the first past it); undecodable CDR is a ValueError naming the message."""
    store = _typestore()
    out: list = []
    try:
        for k, (c, stamp, raw) in enumerate(reader.messages(connections=chosen)):
            if len(out) == cap:
                kind = "JointTrajectory message; expected one" if cap == 1 else \
                    f"JointState messages, more than the {cap} waypoints a task takes"
                raise ValueError(f"{where}: holds more than {cap} {kind}")
            try:
                out.append((c.msgtype, stamp, store.deserialize_cdr(raw, c.msgtype)))
            except Exception as error:  # rosbags' SerdeError, struct.error, MemoryError, ...
                raise ValueError(f"{where}: message {k} is not a valid {c.msgtype} "
                                 f"({_short(error)})") from None
    except ValueError:
        raise
    except Exception as error:  # a corrupt storage file
        raise ValueError(f"{where}: cannot read the messages ({_short(error)})") from None
    return out


def _joint_states(messages: list, where: str) -> RosJointPath:
    names = list(messages[0][2].name)
    if not names or len(names) > MAX_JOINTS or len(set(names)) != len(names):
        raise ValueError(f"{where}: message 0 must name 1 to {MAX_JOINTS} distinct joints, got "
                         f"{shown(names)}")
    rows, stamps, bag_times = [], [], []
    for k, (_, stamp, m) in enumerate(messages):
        index = {name: i for i, name in enumerate(m.name)}
        missing = [name for name in names if name not in index]
        if missing or len(m.position) != len(m.name):
            raise ValueError(f"{where}: message {k} lacks positions of "
                             f"{shown(missing or list(m.name))}")
        rows.append([number(float(m.position[index[name]]), f"{where}: message {k} position of "
                            f"{name}") for name in names])
        stamps.append(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9)
        bag_times.append(stamp * 1e-9)
    t = np.array(stamps if any(stamps) else bag_times)
    return RosJointPath(names, np.array(rows), t - t[0])
