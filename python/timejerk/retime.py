"""Joint-space retiming: time a joint path you already have (from MoveIt, OMPL, a teach pendant
or your own IK) under certified velocity, acceleration and jerk limits.

``retime(q, robot=None, ...)`` is the one call: waypoints (M, n) [rad] (an array, a
``JointPath`` or a file ``load_joint_path`` reads) -> a ``Result`` whose trajectory passes
through every waypoint, with its limits certified over continuous time, and its positions
certified to stay within the robot's (and joint_limits.yaml's) position limits between the
waypoints too (else ``PositionLimitError`` naming the joint and by how much).

Limits, per joint, resolved once by timejerk.limits.resolve (the argument, MoveIt's
joint_limits.yaml (``joint_limits=``), the URDF, scaled like MoveIt) into the Task, whose
limits the check and every export then use.
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from timejerk import _core, limits
from timejerk.endstate import END_STATE_KEYS, check_end_states, require_on_path, require_within
from timejerk.errors import PositionLimitError, leaves, shown
from timejerk.limits import check_weights
from timejerk.io.joint_limits import JointLimits
from timejerk.io.joint_path import (DEFAULT_MAX_JOINT_STEP, DUPLICATE_TOLERANCE, JointPath,
                         clean_joint_path, read_joint_path, reduce_waypoints)
from timejerk.planning import optimize
from timejerk import knots as kn
from timejerk.knots import DEFAULT_PATH_TOLERANCE
from timejerk.io.values import optional_number

DEFAULT_METHOD = _core.PlanOptions().method.name  # the core's default


class JointTask(NamedTuple):
    """What joint_task builds: the task, the joint_limits.yaml read (or None), and whether the
    path's own times shaped the baseline."""

    task: _core.Task
    limits: JointLimits | None
    timed: bool


MAX_WAYPOINTS = 100_001  # a task's N <= 100,000 intervals (Task.from_joint_path's bound)
# The planners' waypoint cap, checked before the Task is built: their time grows faster than N
# (20 gradient-planner evaluations: 0.7 s at 1,001 waypoints, 5.5 s at 4,001 on a busy 2-core
# machine, of the 1,000 it may run; a swarm runs 40,000 evaluations of O(N)), so ~1e5 would
# run for hours. method "uniform" (one evaluation) takes up to MAX_WAYPOINTS.
MAX_PLANNED_WAYPOINTS = 5_001


def load_joint_path(file: str | os.PathLike[str], topic: str | None = None,
                    max_joint_step: float | None = DEFAULT_MAX_JOINT_STEP,
                    duplicate_tolerance: float = DUPLICATE_TOLERANCE) -> JointPath:
    """Waypoints of a CSV, JointTrajectory YAML or rosbag2 (see timejerk.io.joint_path)."""
    return read_joint_path(file, topic, max_joint_step, duplicate_tolerance)


def _as_path(q: Any, joint_names: Sequence[str] | None, max_joint_step: float | None,
             topic: str | None = None) -> JointPath:
    if isinstance(q, JointPath):
        return q if joint_names is None else clean_joint_path(
            q.positions, joint_names, q.times, max_joint_step, source=q.source)
    if isinstance(q, (str, os.PathLike)):
        path = load_joint_path(q, topic, max_joint_step=max_joint_step)
        return path if joint_names is None else clean_joint_path(
            path.positions, joint_names, path.times, max_joint_step, source=path.source)
    return clean_joint_path(q, joint_names, None, max_joint_step, source="q")


def _ordered(path: JointPath, robot: _core.Robot | None) -> tuple[np.ndarray, list[str] | None]:
    """The path's columns in the robot's joint order (by name when the path names them)."""
    if robot is None or path.joint_names is None:
        if robot is not None and path.dof != robot.dof:
            raise ValueError(f"{path.source}: {path.dof} joints, but robot {robot.name} has "
                             f"{robot.dof}")
        return path.positions, path.joint_names
    names = list(robot.joint_names)
    index = {name: j for j, name in enumerate(path.joint_names)}
    missing = [name for name in names if name not in index]
    extra = [name for name in path.joint_names if name not in names]
    if missing or extra:
        import difflib

        hint = ""
        if extra and missing:
            near = difflib.get_close_matches(extra[0], missing, n=1)
            hint = f"; did you mean {near[0]!r} for {extra[0]!r}?" if near else ""
        raise ValueError(f"{path.source}: joint names {path.joint_names} do not match robot "
                         f"{robot.name}'s {names} (missing {missing}, unknown {extra}){hint}")
    return path.positions[:, [index[name] for name in names]], names


TORQUE_KEYS = ("torque_max", "payload", "gravity", "viscous", "coulomb", "torque_samples")


def torque_settings(**given: Any) -> dict[str, Any]:
    """The Task settings of the torque limits and the end states (END_STATE_KEYS) among
    `given` (None values dropped); TypeError for an unknown keyword."""
    unknown = sorted(set(given) - set(TORQUE_KEYS) - set(END_STATE_KEYS) - {"start_higher"})
    if unknown:
        raise TypeError(f"unexpected keyword argument '{unknown[0]}'")
    return {key: value for key, value in given.items() if value is not None}


def path_positions(q: Any, robot: _core.Robot | None = None, *, joint_names=None,
                   max_joint_step: float | None = None, reduce_tolerance: float | None = None,
                   topic: str | None = None, use_times: bool = True, **_: Any):
    """The joint path q read and checked as joint_task reads it, without building a task:
    (JointPath, positions (M, n) [rad] in the robot's joint order after reduce_tolerance
    (consecutive duplicates merged), joint names, times (M,) [s] or None, max_joint_step
    checked). The other keywords (joint_task's) are ignored."""
    if isinstance(max_joint_step, float) and max_joint_step == math.inf:
        max_joint_step = None  # inf, like None: no guard
    max_joint_step = optional_number(max_joint_step, "max_joint_step", positive=True, unit="rad")
    reduce_tolerance = optional_number(reduce_tolerance, "reduce_tolerance", nonnegative=True,
                                       unit="rad")
    path = _as_path(q, joint_names, max_joint_step, topic)
    positions, names = _ordered(path, robot)
    if names is None:
        names = list(robot.joint_names) if robot is not None else [
            f"joint_{j}" for j in range(1, path.dof + 1)]
    times = path.times if use_times else None
    if reduce_tolerance is not None:
        kept = reduce_waypoints(positions, reduce_tolerance, max_joint_step)
        positions = positions[kept]
        times = None if times is None else times[kept]
    return path, positions, names, times, max_joint_step


def joint_task(q: Any, robot: _core.Robot | None = None, *, joint_names=None, vmax=None,
               amax=None, jmax=None, a: float = 0.9, b: float = 0.1, degree: int = 7,
               joint_limits: Any = None, velocity_scaling: float | None = None,
               acceleration_scaling: float | None = None, urdf: str | None = None,
               max_joint_step: float | None = None,
               reduce_tolerance: float | None = None, duration: float | None = None,
               use_times: bool = True, topic: str | None = None,
               max_waypoints: int = MAX_WAYPOINTS, knots: str = "waypoints",
               path_tolerance: float | None = None, **torque: Any) -> JointTask:
    """The joint-space Task of q (see retime), the joint_limits.yaml it read (or None) and
    whether the path's own times shaped its baseline. max_waypoints: the most waypoints (after
    reduce_tolerance) the task may have, else a ValueError before any work on them. knots
    "waypoints": one spline interval per waypoint pair; "auto": the task of
    Task.from_joint_path(knots="auto"), whose knots the core lays out (a rest at every corner
    until timejerk.optimize chooses the corners). path_tolerance [rad]: recorded on the task
    (Task.path_tolerance), None for its default (knots "auto": DEFAULT_PATH_TOLERANCE;
    "waypoints": no bound)."""

    a, b = check_weights(a, b)
    check_knots(knots)
    path, positions, names, times, max_joint_step = path_positions(
        q, robot, joint_names=joint_names, max_joint_step=max_joint_step,
        reduce_tolerance=reduce_tolerance, topic=topic, use_times=use_times)
    if len(positions) > min(max_waypoints, MAX_WAYPOINTS):
        kept = "" if reduce_tolerance is None else f" (after reduce_tolerance {reduce_tolerance:g})"
        if max_waypoints < MAX_WAYPOINTS:
            cap = (f"the {max_waypoints} the planners take (their time grows faster than the "
                   "waypoint count)")
            other = f"; method 'uniform' times up to {MAX_WAYPOINTS}"
        else:
            cap, other = f"the {MAX_WAYPOINTS} a task takes", ""
        raise ValueError(f"{path.source}: {len(positions)} waypoints{kept}, more than {cap}; "
                         "drop nearly collinear ones with a larger reduce_tolerance= "
                         "(--reduce-tolerance [rad] on the command line, e.g. 1e-4) or give a "
                         f"coarser path{other}")
    if times is not None and not np.all(np.diff(times) > 0):
        times = None  # repeated stamps (a JointState stream): the S-curve shape instead
    resolved = limits.resolve(
        names, robot, vmax=vmax, amax=amax, jmax=jmax, joint_limits=joint_limits,
        velocity_scaling=velocity_scaling, acceleration_scaling=acceleration_scaling, urdf=urdf)
    step = max_joint_step if max_joint_step is not None else sys.float_info.max  # no bound
    settings = dict(**resolved.task_settings(), a=a, b=b, degree=degree, max_joint_step=step,
                    **torque_settings(**torque))
    if path_tolerance is not None:
        settings["path_tolerance"] = path_tolerance
    if knots == "auto":
        task = _core.Task.from_joint_path(positions, robot, names, duration, knots="auto",
                                          **settings)
        check_end_states(task)
        return JointTask(task, resolved.file, False)
    task = _core.Task.from_joint_path(positions, robot, names, duration, times, **settings)
    check_end_states(task)
    return JointTask(task, resolved.file, times is not None)


KNOTS = ("auto", "waypoints")


def check_knots(knots: Any) -> str:
    """knots itself when "auto" or "waypoints"; else ValueError naming it."""
    if knots not in KNOTS:
        raise ValueError(f"knots must be 'auto' or 'waypoints', got {shown(knots)}")
    return knots


def check_path_tolerance(path_tolerance: Any) -> float:
    """path_tolerance [rad] as a float when finite and >= 0; else ValueError naming it."""
    try:
        value = float(path_tolerance)
    except (TypeError, ValueError):
        raise ValueError(f"path_tolerance must be a number >= 0 [rad], got "
                         f"{shown(path_tolerance)}") from None
    if isinstance(path_tolerance, bool) or not (math.isfinite(value) and value >= 0):
        raise ValueError(f"path_tolerance must be finite and >= 0 [rad], got "
                         f"{shown(path_tolerance)}")
    return value


def _is_uniform(method: Any) -> bool:
    name = method.name if isinstance(method, _core.Method) else str(method).lower()
    return name == "uniform"  # one evaluation, no optimiser


def check_position_limits(result: Any) -> None:
    """PositionLimitError naming every joint whose certified position range (the spline's own,
    over continuous time; no sampling) leaves the task's position limits, and by how much."""
    trajectory = result.trajectory
    lohi, limits_ = trajectory.spline.position_range(), trajectory.task.position_limits
    found = leaves(lohi[:, 0], lohi[:, 1], limits_[:, 0], limits_[:, 1],
                   trajectory.task.joint_names)
    if found:
        raise PositionLimitError("the retimed trajectory leaves its position limits between "
                                 "waypoints: " + "; ".join(found))


def retime(q: Any, robot: _core.Robot | None = None, *, method: str = DEFAULT_METHOD,
           joint_names=None, vmax=None, amax=None, jmax=None, a: float = 0.9, b: float = 0.1,
           degree: int = 7, joint_limits: Any = None, velocity_scaling: float | None = None,
           acceleration_scaling: float | None = None, urdf: str | None = None,
           max_joint_step: float | None = None,
           reduce_tolerance: float | None = None, use_times: bool = True,
           topic: str | None = None, torque_max: Any = None, payload: Any = None,
           gravity: Any = None, viscous: Any = None, coulomb: Any = None,
           path_tolerance: float = DEFAULT_PATH_TOLERANCE, knots: str = "auto",
           start_velocity: Any = None, start_acceleration: Any = None, start_jerk: Any = None,
           end_velocity: Any = None, end_acceleration: Any = None, end_jerk: Any = None,
           start_higher: Any = None, **optimizer: Any) -> _core.Result:
    """Times the joint path q under the limits; returns the optimiser's Result.

    q: (M, n) [rad] waypoints, a JointPath, or a file (CSV, JointTrajectory YAML, rosbag2);
    with joint names and a robot the columns are matched by name. robot: its joint names,
    position limits (certified over continuous time) and URDF velocity limits (the default
    vmax). vmax [rad/s], amax [rad/s^2], jmax [rad/s^3] (None: no jerk limit): one number or
    one per joint; joint_limits: a MoveIt joint_limits.yaml (path, parsed dict or JointLimits);
    velocity_scaling, acceleration_scaling: MoveIt's factors in (0, 1]; urdf: the robot's URDF
    file, whose other joints (a gripper's) joint_limits.yaml may list. a, b: fitness = a T + b J
    (a = 1, b = 0: time alone); degree 3, 5 or 7; method: "sqp" (default where available),
    "hpso", "pso" or "uniform", and **optimizer: timejerk.optimize's other arguments (seed,
    iterations, ...). max_joint_step [rad]: the largest step allowed between neighbouring
    waypoints; reduce_tolerance [rad]: first drop waypoints within this of the polyline through
    the rest (see timejerk.io.joint_path.reduce_waypoints). use_times: the file's own times
    (strictly increasing) shape the baseline timing the optimiser starts from, instead of the
    S-curve; only the geometry is kept either way. topic: the bag's JointTrajectory or
    JointState topic (needed when a bag has several). torque_max [N m]: joint torque limits
    (one number, one per joint, or "robot" for the robot's published effort limits; needs a
    robot), with payload (a Payload or {"mass": kg, "center_of_mass": [m] in the flange frame}),
    gravity (3,) [m/s^2] in the base frame (default (0, 0, -9.81)), viscous [N m s/rad] and
    coulomb [N m] friction per joint (tau += viscous qd + coulomb sign(qd)); the torques come
    from the robot's inverse dynamics, planned at the task's torque_samples points per
    interval, and the result's check() certifies them over continuous time. At most
    MAX_PLANNED_WAYPOINTS (5,001) waypoints after reduce_tolerance reach an optimising method
    (MAX_WAYPOINTS for "uniform"), checked before the task is built: a ValueError saying how to
    lower the count otherwise.

    knots: "auto" (default): the planner chooses the spline's knots apart from the waypoints
    (timejerk.knots): the trajectory passes through every waypoint and between waypoints i and
    i+1 stays within path_tolerance [rad] (Euclidean distance in joint space from the segment
    [w_i, w_{i+1}], certified over continuous time: check().max_joint_deviation). The default
    path_tolerance is timejerk.knots.DEFAULT_PATH_TOLERANCE, 0.01 rad: corners are passed
    without stopping where the certified deviation stays within it; 0 stops at every corner
    and stays on the polyline (up to 1e-9 rad of rounding). The path's own times are not used.
    Time alone (b = 0) with method "sqp" and no torque limits: a plan that rests at every corner
    (path_tolerance 0, a straight path, or the stop-at-every-corner candidate) is timed by its
    knots alone, each straight stretch on its own near its time optimum (the Result's method
    is then "uniform": no optimiser runs). Corner rounding at path_tolerance > 0 plans in rounds
    in the core, each certifying the deviation (timejerk.optimize on the task of
    Task.from_joint_path(knots="auto", path_tolerance=...): retime is that task and that plan).
    The result's task records path_tolerance (Task.path_tolerance) and the corners passed
    without stopping (Task.flowing_corners, Task.corner_offsets).
    "waypoints": one spline interval per waypoint pair (the behaviour before the planner chose
    knots; path_tolerance is not used), for reproducing.

    Moving ends (beyond the paper's rest to rest): start_velocity [rad/s], start_acceleration
    [rad/s^2], start_jerk [rad/s^3] and the same for the end: (n,) joint values in the order of
    the task's joints, None for zero (degree 5 takes no jerk, degree 3 only velocities). A
    start or end state beyond a limit, or one from which the planner finds no trajectory
    within the limits, raises timejerk.BoundaryStateError naming the joint, the quantity and
    the excess (timejerk.endstate); with knots="auto" also one whose plan leaves the path by
    more than path_tolerance (certified): a start velocity across the path, or too fast to stop
    at a reversal. start_higher: None or (m, n) the start's derivatives m+1..2m [rad/s^r]
    (degree 2m+1; a splice's full running state, Task.start_higher): rows 1..m of q are then
    free knots, a first guess the spline does not pass through.
    """
    check_knots(knots)
    path_tolerance = check_path_tolerance(path_tolerance)
    torque = dict(torque_max=torque_max, payload=payload, gravity=gravity, viscous=viscous,
                  coulomb=coulomb, start_velocity=start_velocity,
                  start_acceleration=start_acceleration, start_jerk=start_jerk,
                  end_velocity=end_velocity, end_acceleration=end_acceleration,
                  end_jerk=end_jerk, start_higher=start_higher)
    cap = MAX_WAYPOINTS if _is_uniform(method) else MAX_PLANNED_WAYPOINTS
    if knots == "auto":
        return _retime_auto(q, robot, method=method, joint_names=joint_names, vmax=vmax,
                            amax=amax, jmax=jmax, a=a, b=b, degree=degree,
                            joint_limits=joint_limits, velocity_scaling=velocity_scaling,
                            acceleration_scaling=acceleration_scaling, urdf=urdf,
                            max_joint_step=max_joint_step, reduce_tolerance=reduce_tolerance,
                            topic=topic, path_tolerance=path_tolerance, optimizer=optimizer,
                            max_waypoints=cap, **torque)
    task, _, _ = joint_task(q, robot, joint_names=joint_names, vmax=vmax, amax=amax,
                               jmax=jmax, a=a, b=b, degree=degree, joint_limits=joint_limits,
                               velocity_scaling=velocity_scaling,
                               acceleration_scaling=acceleration_scaling, urdf=urdf,
                               max_joint_step=max_joint_step, reduce_tolerance=reduce_tolerance,
                               use_times=use_times, topic=topic, max_waypoints=cap, **torque)
    result = require_within(optimize(task, method, **optimizer))
    check_position_limits(result)
    return result


def _retime_auto(q, robot, *, method, optimizer, path_tolerance: float, **task_args):
    """retime with knots="auto" (see there): the task of Task.from_joint_path(knots="auto",
    path_tolerance=...) planned by timejerk.optimize, whose core chooses the corners (rounds at
    path_tolerance > 0, each certifying the deviation: cpp/include/timejerk/plan/
    corner_rounding.hpp)."""
    jt = joint_task(q, robot, knots="auto", use_times=False, path_tolerance=path_tolerance,
                    **task_args)
    best = require_within(optimize(jt.task, method, **optimizer))
    if jt.task.moving:  # a moving end may leave the polyline where rest could not
        deviation = _core.path_deviation(best.trajectory.spline,
                                         best.trajectory.task.waypoint_indices)
        require_on_path(best, float(deviation.max_deviation), max(path_tolerance,
                                                                   kn.ON_POLYLINE))
    check_position_limits(best)
    return best
