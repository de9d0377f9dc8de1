"""Exports of a planned trajectory: CSV samples, a JSON record that rebuilds it, a URScript program.

Every writer first checks the trajectory (``Trajectory.check(rate_hz=1000)``: the certified
maxima over continuous time and dense 1 kHz samples against the task's limits, and the deviation
of the executed tool path from the task's path) and raises ``TrajectoryLimitError`` (a
``timejerk.Error``) without writing anything when it is not within the limits. Each returns the
``TrajectoryCheck``; its ``max_position_deviation`` [m] is the worst distance of FK(q(t)) from the
Cartesian path between the waypoints. Writers take a ``Result`` or a ``Trajectory``.

- ``export_csv(x, path, rate_hz=500)``: header ``t,q1..qn,qd1..qdn,qdd1..qddn,qddd1..qdddn``, one
  row per sample of ``Trajectory.sample(rate_hz)`` (t = 0, 1/rate, ..., and the end itself) [s,
  rad, rad/s, rad/s^2, rad/s^3], numbers in shortest round-trip form.
- ``export_json(x, path)``: waypoints (N+1, n), dt (N,), times, the spline degree, the limits, the
  task file's text, the result (T, J, fitness, feasible, method, seed, evaluations, ...), the
  check and the timejerk version. ``timejerk.io.record.read_trajectory_json(path).spline()``
  rebuilds the exact JointSpline; ``load_trajectory_json(path)`` the Trajectory (re-solving the
  task, checked to reproduce the stored waypoints).
- ``export_urscript(x, path, period=None)``: a UR program that ``movej``s to the start
  configuration, then plays the trajectory with one ``servoj`` per sample at the controller period
  (0.008 s on CB-series arms ur3/ur5/ur10, 0.002 s on e-series ur3e/ur5e/ur10e/ur16e; derived
  from the robot's name, or given). servoj's ``lookahead_time`` 0.1 s and ``gain`` 300 are UR's
  defaults (ranges 0.03-0.2 s and 100-2000): the planned motion is already smooth, so these
  follow it closely without amplifying the 1-sample quantisation; lower lookahead / higher gain
  track tighter. The program holds every sample inline, so very long trajectories (minutes at
  500 Hz) are better streamed over RTDE from the CSV.
- ``yaml``: the ROS 2 JointTrajectory message of ``timejerk.io.ros.export_ros_yaml`` (knots chosen
  so that what joint_trajectory_controller executes keeps the limits; ``timejerk.io.ros`` also
  writes rosbag2 bags).
- ``export_all(result, directory, stem, formats)``: one check, then each format (what
  ``timejerk plan`` calls).

Files are written all-or-nothing (``_files.atomic_write_set``: temporaries in the same folder,
fsynced, renamed together; a full disk, an exception, SIGINT or SIGTERM leaves the previous files
untouched). Rows are sampled and written CHUNK_ROWS at a time, so memory stays constant. Limits,
checked before any work: ``rate_hz`` in (0, MAX_RATE_HZ = 10 kHz], the servoj period in
[MIN_PERIOD = 1 ms, 0.1 s], at most MAX_SAMPLES = 1e8 rows per file.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify.check import check, check_rate, held, trajectory_of
from timejerk.errors import shown
from timejerk.io.files import atomic_write_set, check_folder, output_folder
from timejerk.io import ros
from timejerk.io.record import JSON_FORMAT, JSON_FORMAT_VERSION
from timejerk.taskfile import dump_task

FORMATS = {"csv": ".csv", "json": ".json", "urscript": ".script", "yaml": ".yaml", "bag": "_bag"}
CB_SERIES, E_SERIES = ("ur3", "ur5", "ur10"), ("ur3e", "ur5e", "ur10e", "ur16e", "ur20", "ur30")
LOOKAHEAD_TIME = 0.1   # [s], servoj's smoothing horizon (UR's default; range 0.03-0.2)
GAIN = 300             # servoj's proportional gain (UR's default; range 100-2000)
MOVEJ_ACCELERATION = 0.5  # [rad/s^2] of the approach to the start configuration
MOVEJ_SPEED = 0.25        # [rad/s]
MIN_PERIOD = 0.001       # [s] servoj period (UR controllers run at 0.008 or 0.002 s)
MAX_SAMPLES = 100_000_000  # rows of one export (Trajectory.sample's cap)
CHUNK_ROWS = 4096        # rows sampled and formatted at a time (memory stays constant)


def controller_period(robot_name: str) -> float:
    """servoj period [s] of a UR arm: 0.008 (CB-series, 125 Hz) or 0.002 (e-series, 500 Hz)."""
    name = robot_name.lower()
    if name in CB_SERIES:
        return 0.008
    if name in E_SERIES:
        return 0.002
    raise ValueError(f"period: robot {robot_name!r} is not a known UR arm; pass period=0.008 "
                     "(CB-series) or 0.002 (e-series) (--period on the command line)")


# ---- the files' texts, without the check ----

def _numbers(values: Iterable[float]) -> str:
    return ",".join(map(repr, values))


def sample_count(trajectory: _core.Trajectory, rate_hz: float, name: str = "rate_hz") -> int:
    """len(trajectory.sample(rate_hz)), computed without sampling; ValueError beyond
    MAX_SAMPLES (checked before any file is opened)."""
    rate_hz = check_rate(rate_hz, name)
    duration = trajectory.duration
    grid = math.floor(duration * rate_hz)
    if not grid < MAX_SAMPLES:
        raise ValueError(f"{name} {rate_hz!r} Hz over {duration!r} s gives more than "
                         f"{MAX_SAMPLES:g} samples")
    # the grid k / rate, k = 0..K, plus the end T unless K / rate is T up to 1e-6 of a period
    # (Trajectory.sample's rule, which tests compare against)
    end_on_grid = grid > 0 and duration - grid / rate_hz < 1e-6 / rate_hz
    return grid + (1 if end_on_grid else 2)


def _sample_chunks(trajectory: _core.Trajectory, rate_hz: float, derivatives: int
                   ) -> Iterator[np.ndarray]:
    """Trajectory.sample(rate_hz) as (m, 1 + n * derivatives) blocks [t, q, qd, ...] of at most
    CHUNK_ROWS rows: memory stays constant whatever the count."""
    count = sample_count(trajectory, rate_hz)
    duration, spline = trajectory.duration, trajectory.spline
    for start in range(0, count, CHUNK_ROWS):
        k = np.arange(start, min(start + CHUNK_ROWS, count), dtype=float)
        t = np.minimum(k / rate_hz, duration)
        if k[-1] == count - 1:
            t[-1] = duration
        yield np.column_stack([t] + [spline.evaluate(t, d) for d in range(derivatives)])


def _csv_chunks(trajectory: _core.Trajectory, rate_hz: float) -> Iterator[str]:
    """The CSV file's text, header first, in chunks."""
    n = trajectory.task.dof
    header = ["t"] + [f"{k}{j}" for k in ("q", "qd", "qdd", "qddd") for j in range(1, n + 1)]
    yield ",".join(header) + "\n"
    for block in _sample_chunks(trajectory, rate_hz, 4):
        yield "".join(_numbers(row) + "\n" for row in block.tolist())


def _evaluation(ev: _core.Evaluation) -> dict[str, Any]:
    out = {"total_time": ev.total_time, "jerk": ev.jerk, "fitness": ev.fitness,
           "feasible": ev.feasible}
    for key in ("max_velocity", "max_acceleration", "max_jerk"):
        out[key] = getattr(ev, key).tolist()
    return out


def _result(x: Any, checked: _core.TrajectoryCheck) -> dict[str, Any]:
    out = _evaluation(checked.certified)
    if isinstance(x, _core.Result):
        out.update(method=x.method.name, seed=x.seed, evaluations=x.evaluations,
                   iterations=x.iterations, status=x.status.name, wall_time=x.wall_time)
    return out


def _task_text(task: _core.Task, task_toml: str | None) -> str | None:
    if task_toml is not None:
        return task_toml
    if task.path is None:  # a joint-space task has no task file: the spline is rebuildable
        return None
    try:
        return dump_task(task)
    except ValueError:  # a URDF robot without its table: the spline is still rebuildable
        return None


def dynamics_record(task: _core.Task) -> dict[str, Any]:
    """The torque limits' parameters of `task`: torque_max [N m], gravity [m/s^2], payload
    (mass [kg], center_of_mass [m], inertia [kg m^2]), viscous [N m s/rad] and coulomb [N m]
    friction (empty: none), samples per interval, and the model they enter."""
    p = task.payload
    return {"model": "tau = M(q) qdd + C(q, qd) qd + g(q) + viscous qd + coulomb sign(qd) "
                     "(KDL recursive Newton-Euler)",
            "torque_max": task.torque_max.tolist(), "gravity": list(map(float, task.gravity)),
            "payload": {"mass": float(p.mass), "center_of_mass": list(map(float, p.center_of_mass)),
                        "inertia": np.asarray(p.inertia).tolist()},
            "viscous": list(map(float, task.viscous)), "coulomb": list(map(float, task.coulomb)),
            "torque_samples": task.torque_samples}


def _json_text(x: Any, trajectory: _core.Trajectory, checked: _core.TrajectoryCheck,
               task_toml: str | None) -> str:
    task = trajectory.task
    record = {
        "format": JSON_FORMAT, "format_version": JSON_FORMAT_VERSION,
        "version": _core.__version__,
        "robot": None if task.robot is None else task.robot.name,
        "joint_names": list(task.joint_names),
        "degree": trajectory.degree, "duration": trajectory.duration,
        "dt": trajectory.dt.tolist(), "times": trajectory.times.tolist(),
        "waypoints": trajectory.waypoints.tolist(),
        "limits": {"vmax": task.vmax.tolist(), "amax": task.amax.tolist(),
                   "jmax": None if task.jmax is None else task.jmax.tolist()},
        "result": _result(x, checked),
        "check": {"rate_hz": checked.rate_hz, "within_limits": checked.within_limits,
                  "max_position_deviation_mm": 1e3 * checked.max_position_deviation,
                  "max_orientation_deviation_deg": math.degrees(
                      checked.max_orientation_deviation),
                  "worst_time": checked.worst_time,
                  # over continuous time (a Cartesian task; 0 for a joint-space one)
                  "certified_position_deviation_mm": 1e3 * checked.certified_deviation.position,
                  "certified_orientation_deviation_deg": math.degrees(
                      checked.certified_deviation.orientation),
                  "tool_speed_certified": checked.tool_speed.certified,
                  "tool_speed_peak_time": checked.tool_speed.time,
                  "tool_speed_max": None if task.robot is None or task.tool_speed_max is None
                  else task.tool_speed_max,
                  "tool_acceleration_certified": checked.tool_acceleration.certified,
                  "tool_acceleration_peak_time": checked.tool_acceleration.time,
                  "tool_acceleration_max": None if task.robot is None
                  or task.tool_acceleration_max is None else task.tool_acceleration_max,
                  # the process segments' tool speed, certified over continuous time
                  "process": [{"segment": b.segment, "speed": b.speed, "minimum": b.minimum,
                               "maximum": b.maximum, "ripple": b.ripple, "spread": b.spread,
                               "start_time": b.start_time, "end_time": b.end_time}
                              for b in checked.process],
                  "tolerance_mm": None if task.path is None or task.tolerance is None
                  else 1e3 * task.tolerance,
                  "orientation_tolerance_deg": None if task.path is None
                  or task.orientation_tolerance is None
                  else math.degrees(task.orientation_tolerance),
                  "sampled_max_velocity": checked.sampled_max_velocity.tolist(),
                  "sampled_max_acceleration": checked.sampled_max_acceleration.tolist(),
                  "sampled_max_jerk": checked.sampled_max_jerk.tolist()},
        "task": _task_text(task, task_toml),
    }
    if task.moving:  # the end states (3, n): velocity, acceleration, jerk rows
        record["ends"] = {"start_state": np.asarray(task.start_state).tolist(),
                          "end_state": np.asarray(task.end_state).tolist()}
    if task.torque_max is not None:  # the dynamics the torque limits were planned with
        record["limits"]["dynamics"] = dynamics_record(task)
        record["check"].update(torque_ratio=checked.torque_ratio.tolist(),
                               torque_time=checked.torque_time.tolist(),
                               torque_peak=checked.torque_peak.tolist())
    if task.path is None:  # a joint-space task (timejerk.retime): rebuilt from these fields
        step = task.max_joint_step
        # the position limits that applied (joint_limits.yaml's among them), None for +-inf
        position = [[v if math.isfinite(v) else None for v in row]
                    for row in task.position_limits.tolist()]
        record["joint_space"] = {"a": task.a, "b": task.b,
                                 "max_joint_step": step if math.isfinite(step) else None,
                                 "position_limits": position}
        rest = np.asarray(task.rest, dtype=bool)
        if rest[1:-1].any() or len(task.waypoint_indices) != len(rest):  # knots of the planner
            record["joint_space"]["rest"] = np.flatnonzero(rest).tolist()
            record["joint_space"]["waypoint_indices"] = list(task.waypoint_indices)
        if task.path_tolerance is not None:  # the bound the deviation is checked against
            record["joint_space"]["path_tolerance"] = task.path_tolerance
        if task.knots == "auto":  # the task's own layout: rebuilt from the user's polyline
            record["joint_space"]["knots"] = "auto"
            record["joint_space"]["joint_path"] = task.joint_path.tolist()
            if task.flowing_corners is not None:  # the corners its plan passes without stopping
                record["joint_space"]["flowing_corners"] = list(task.flowing_corners)
                record["joint_space"]["corner_offsets"] = task.corner_offsets.tolist()
        record["check"]["max_joint_deviation"] = checked.max_joint_deviation
    return json.dumps(record, indent=1) + "\n"


def servo_period(task: _core.Task, period: float | None = None,
                 lookahead_time: float = LOOKAHEAD_TIME, gain: float = GAIN) -> float:
    """The servoj period [s] (default from the robot's name); ValueError for bad settings."""
    if task.dof != 6:
        raise ValueError(f"URScript needs a 6-joint arm, got {task.dof} joints")
    if period is None and task.robot is None:
        raise ValueError("period: the task has no robot to read the controller period from; "
                         "pass period=0.008 (CB-series) or 0.002 (e-series) (--period on the "
                         "command line)")
    if period is None:
        period = controller_period(task.robot.name)
    if not (math.isfinite(period) and MIN_PERIOD <= period <= 0.1):
        raise ValueError(f"period must be in [{MIN_PERIOD:g}, 0.1] s, got {shown(period)}")
    if not 0.03 <= lookahead_time <= 0.2:
        raise ValueError(f"lookahead_time must be in [0.03, 0.2] s, got {lookahead_time!r}")
    if not 100 <= gain <= 2000:
        raise ValueError(f"gain must be in [100, 2000], got {gain!r}")
    return period


def _urscript_chunks(trajectory: _core.Trajectory, period: float, lookahead_time: float,
                     gain: float) -> Iterator[str]:
    """The URScript program in chunks (period already checked by servo_period)."""
    task = trajectory.task
    count = sample_count(trajectory, 1.0 / period, "1 / period")
    q0 = trajectory.spline.evaluate(0.0, 0).tolist()
    servo = f"], 0, 0, {period!r}, {lookahead_time!r}, {gain!r})\n"
    yield "\n".join([
        f"# timejerk {_core.__version__}: a planned trajectory for the "
        f"{task.robot.name if task.robot is not None else 'robot'}",
        f"# duration {trajectory.duration:.6g} s; {count} servoj targets, one per controller "
        f"period {period!r} s ({1 / period:.6g} Hz), the last one at the end (at rest).",
        "# servoj(q, a, v, t, lookahead_time, gain): a and v are unused; t = the period; "
        f"lookahead_time {lookahead_time!r} s, gain {gain!r}.",
        "def timejerk_trajectory():",
        '  textmsg("timejerk: moving to the start configuration")',
        f"  movej([{_numbers(q0)}], a={MOVEJ_ACCELERATION!r}, v={MOVEJ_SPEED!r})",
        f'  textmsg("timejerk: playing {count} samples")', ""])
    for block in _sample_chunks(trajectory, 1.0 / period, 1):
        yield "".join(f"  servoj([{_numbers(row)}{servo}" for row in block[:, 1:].tolist())
    yield "\n".join(["  stopj(2.0)", '  textmsg("timejerk: done")', "end",
                     "timejerk_trajectory()", ""])


# ---- the public writers ----

def _write(files: dict[str, pathlib.Path], chunks: dict[str, Any]) -> None:
    """All files or none (see _files.atomic_write_set); the previous ones stay on failure. A
    callable chunk builds a directory (the bag) at the path it is given."""
    folders = [files[fmt] for fmt in files if callable(chunks[fmt])]
    with atomic_write_set(list(files.values()), directories=folders) as streams:
        for stream, fmt in zip(streams, files):
            if callable(chunks[fmt]):
                chunks[fmt](stream)
                continue
            for chunk in chunks[fmt]:
                stream.write(chunk)


def _single(path: str | pathlib.Path, chunks: Iterable[str]) -> None:
    path = pathlib.Path(path)
    output_folder(path.parent, "path")
    _write({"file": path}, {"file": chunks})


def export_csv(x: Any, path: str | pathlib.Path, rate_hz: float = 500.0) -> _core.TrajectoryCheck:
    """Checks, then writes the samples at rate_hz [Hz] (at most MAX_RATE_HZ) as CSV; returns
    the check."""
    trajectory = trajectory_of(x)
    sample_count(trajectory, rate_hz)
    checked = check(trajectory)
    _single(path, _csv_chunks(trajectory, rate_hz))
    return checked


def export_json(x: Any, path: str | pathlib.Path, task_toml: str | None = None
                ) -> _core.TrajectoryCheck:
    """Checks, then writes the JSON record. task_toml: the task file's text (default
    ``task.to_toml()``; a URDF task needs its TaskFile's ``to_toml()``, else ``task`` is null)."""
    trajectory = trajectory_of(x)
    checked = check(trajectory)
    _single(path, [_json_text(x, trajectory, checked, task_toml)])
    return checked


def export_urscript(x: Any, path: str | pathlib.Path, period: float | None = None,
                    lookahead_time: float = LOOKAHEAD_TIME, gain: float = GAIN
                    ) -> _core.TrajectoryCheck:
    """Checks, then writes the URScript program (period [s]: default from the robot's name)."""
    trajectory = trajectory_of(x)
    period = servo_period(trajectory.task, period, lookahead_time, gain)
    sample_count(trajectory, 1.0 / period, "1 / period")
    checked = check(trajectory)
    _single(path, _urscript_chunks(trajectory, period, lookahead_time, gain))
    return checked


@dataclasses.dataclass(frozen=True)
class ExportReport:
    """What export_all did: the check, and per format the file and its sample count (or None)."""

    check: _core.TrajectoryCheck
    files: dict[str, pathlib.Path]
    samples: dict[str, int | None]


def export_all(x: Any, directory: str | pathlib.Path, stem: str,
               formats: Iterable[str] = ("csv", "json", "urscript"), rate_hz: float = 500.0,
               period: float | None = None, task_toml: str | None = None,
               knot_rate: float | None = None, storage: str = "mcap",
               inputs: Iterable[str | pathlib.Path] = (),
               checked: _core.TrajectoryCheck | None = None,
               certificate: Any = None) -> ExportReport:
    """One check, then ``directory/stem.csv``, ``.json``, ``.script``, ``.yaml`` and the rosbag2
    directory ``stem_bag`` (storage "mcap" or "sqlite3") for the given formats; the YAML and
    the bag carry the same controller knots (from knot_rate [Hz] when given). Every setting is
    checked before the first byte is written, and the files appear together or not at all (a
    failed run leaves the previous ones untouched). ValueError when an output would replace
    one of `inputs` (the files the run read). checked: the trajectory's check when the caller
    made it already (checked once per run; held to the same verdict). certificate: likewise
    the ``controller.controller_knots`` certificate of the YAML's and bag's knots (refined once
    per run; held to within limits, quintic knots spanning the trajectory)."""
    formats = list(dict.fromkeys(formats))
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise ValueError(f"export format must be one of {', '.join(FORMATS)}, got {unknown[0]!r}")
    trajectory = trajectory_of(x)
    samples: dict[str, int | None] = {"json": None}
    if "csv" in formats:
        samples["csv"] = sample_count(trajectory, rate_hz)
    if "urscript" in formats:  # fail before writing anything
        period = servo_period(trajectory.task, period, LOOKAHEAD_TIME, GAIN)
        samples["urscript"] = sample_count(trajectory, 1.0 / period, "1 / period")
    ros_formats = [f for f in formats if f in ("yaml", "bag")]
    if ros_formats:

        if storage not in ros.STORAGES:
            raise ValueError(f"storage must be one of {', '.join(ros.STORAGES)}, got {storage!r}")
        ros.check_knot_rate(trajectory, knot_rate, "knot_rate")
    files = {fmt: check_folder(directory) / f"{stem}{FORMATS[fmt]}" for fmt in formats}
    _not_inputs(files.values(), inputs)
    checked = check(trajectory) if checked is None else held(trajectory, checked)
    chunks: dict[str, Any] = {}
    for fmt in formats:
        if fmt == "csv":
            chunks[fmt] = _csv_chunks(trajectory, rate_hz)
        elif fmt == "json":
            chunks[fmt] = [_json_text(x, trajectory, checked, task_toml)]
        elif fmt == "urscript":
            chunks[fmt] = _urscript_chunks(trajectory, period, LOOKAHEAD_TIME, GAIN)
    if ros_formats:  # a ROS 2 JointTrajectory, knots for the controller (one set for both)
        text, ros_report = ros.yaml_text(trajectory, knot_rate, checked=checked,
                                         certificate=certificate)
        for fmt in ros_formats:
            samples[fmt] = len(ros_report.controller.knots)
        chunks["yaml"] = [text]
        chunks["bag"] = ros.bag_builder(ros.joint_trajectory_message(
            list(trajectory.task.joint_names), ros_report.controller.knots,
            ros_report.controller.interpolation), storage=storage)
    output_folder(directory)
    _write(files, chunks)
    return ExportReport(checked, files, {fmt: samples[fmt] for fmt in formats})


def _not_inputs(outputs: Iterable[pathlib.Path], inputs: Iterable[str | pathlib.Path]) -> None:
    """ValueError when an output is, or lies inside, or contains one of the inputs."""
    for given in inputs:
        source = pathlib.Path(given).resolve()
        for out in outputs:
            target = out.resolve()
            if target == source or source.is_relative_to(target) or \
                    target.is_relative_to(source) and source.is_dir():
                raise ValueError(f"--out: {str(out)!r} would overwrite the input {str(given)!r}; "
                                 "choose another --out")
