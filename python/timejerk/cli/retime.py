"""`timejerk retime`: a joint path file to a checked, exported trajectory.

    timejerk retime PATH.csv|PATH.yaml|BAG (--robot ur10 | --urdf FILE [--base L --tip L])
                    [--joint-limits joint_limits.yaml] [--vmax V] [--amax A] [--jmax J]
                    [--velocity-scaling S] [--acceleration-scaling S] [--method sqp]
                    [--a 0.9 --b 0.1] [--topic /t] [--reduce-tolerance R] [--knot-rate HZ]
                    [--out DIR] [--export csv,json,yaml,bag,urscript] [--period S]
                    [--storage mcap|sqlite3]

Reads the path (timejerk.io.joint_path), builds the joint-space task (limits from the arguments,
joint_limits.yaml and the URDF, scaled like MoveIt), retimes it (timejerk.retime), prints the
result with our certified limits, the certified position range, and the certificate of what
joint_trajectory_controller executes from the exported knots, then writes DIR/<stem>.csv,
.json, .yaml (a JointTrajectory message), the bag directory DIR/<stem>_bag and, on request,
the URScript DIR/<stem>.script (its servoj certificate reported), all together or none; an
output never replaces the input. Exit code 0; 1 for an invalid input or a trajectory that
fails a check (then nothing is written).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify import controller as ctl

FORMATS = ("csv", "json", "yaml", "bag", "urscript")
BUILTIN = ("ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e")


def add_parser(sub: Any) -> None:
    """The `retime` subcommand's arguments."""
    p = sub.add_parser("retime", help="time a joint path (CSV, JointTrajectory YAML, rosbag2) "
                                      "under certified limits and export it")
    p.add_argument("path", help="the joint path: .csv, .yaml, .mcap/.db3 or a rosbag2 folder")
    p.add_argument("--robot", choices=BUILTIN, default=None, help="a built-in UR arm")
    p.add_argument("--urdf", default=None, help="a URDF file (with --base and --tip)")
    p.add_argument("--base", default=None, help="the URDF chain's base link")
    p.add_argument("--tip", default=None, help="the URDF chain's tip link")
    p.add_argument("--topic", default=None, help="the bag topic (JointTrajectory or JointState)")
    p.add_argument("--joint-limits", default=None, help="MoveIt's joint_limits.yaml")
    for name, unit in (("vmax", "rad/s"), ("amax", "rad/s^2"), ("jmax", "rad/s^3")):
        p.add_argument(f"--{name}", default=None,
                       help=f"{name} [{unit}]: one number or a comma-separated one per joint")
    p.add_argument("--velocity-scaling", type=float, default=None,
                   help="MoveIt's velocity scaling factor in (0, 1]")
    p.add_argument("--acceleration-scaling", type=float, default=None,
                   help="MoveIt's acceleration scaling factor in (0, 1]")
    p.add_argument("--method", default=None, help="sqp (default where available), hpso, pso, "
                                                  "uniform")
    p.add_argument("--a", type=float, default=0.9, help="weight of T (default 0.9)")
    p.add_argument("--b", type=float, default=0.1, help="weight of J (default 0.1; 0: time alone)")
    p.add_argument("--degree", type=int, default=7, help="spline degree 3, 5 or 7 (default 7)")
    p.add_argument("--seed", type=int, default=None, help="swarm seed")
    p.add_argument("--iterations", type=int, default=None, help="swarm iterations")
    p.add_argument("--max-joint-step", type=float, default=None,
                   help="largest step between waypoints [rad] (default: no guard; pi/2 "
                        "catches a branch flip in recorded data)")
    p.add_argument("--path-tolerance", type=float, default=0.0,
                   help="largest distance [rad] in joint space from the polyline of the "
                        "waypoints (default 0: stop at every corner, stay on the polyline)")
    p.add_argument("--knots", choices=("auto", "waypoints"), default="auto",
                   help="auto (default): the planner chooses the knots; waypoints: one spline "
                        "interval per waypoint pair")
    p.add_argument("--reduce-tolerance", type=float, default=None,
                   help="first drop waypoints within this of the polyline through the rest "
                        "[rad] (dense paths)")
    p.add_argument("--period", type=float, default=None,
                   help="URScript servoj period [s] (default from the robot: 0.008 CB-series, "
                        "0.002 e-series)")
    p.add_argument("--knot-rate", type=float, default=None,
                   help="start the exported knots from this uniform rate [Hz] instead of the "
                        "waypoints (refined until the controller's curve keeps the limits)")
    p.add_argument("--out", default="results", help="output directory (default results/)")
    p.add_argument("--export", default="csv,json,yaml,bag",
                   help="comma-separated: csv, json, yaml, bag, urscript, or none")
    p.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap", help="bag storage")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _fail(message: str) -> int:
    print(f"timejerk retime: {message}", file=sys.stderr)
    return 1


def _limit(text: str | None, name: str) -> Any:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise ValueError(f"--{name} must be a number or comma-separated numbers, got {text!r}") \
            from None
    return values[0] if len(values) == 1 else values


def _robot(args: argparse.Namespace) -> _core.Robot | None:
    if args.robot and args.urdf:
        raise ValueError("give --robot or --urdf, not both")
    if args.robot:
        return getattr(_core.Robot, args.robot)()
    if args.urdf:
        if not (args.base and args.tip):
            raise ValueError("--urdf needs --base and --tip (the chain's links)")
        return _core.Robot.from_urdf(args.urdf, args.base, args.tip)
    return None


def _formats(text: str) -> list[str]:
    formats = [f.strip().lower() for f in text.split(",") if f.strip()]
    if formats == ["none"]:
        return []
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise ValueError(f"--export: unknown format {unknown[0]!r} ({', '.join(FORMATS)} or none)")
    return list(dict.fromkeys(formats))


def _inputs(args: argparse.Namespace) -> list[str]:
    return [f for f in (args.path, args.joint_limits, args.urdf) if f]


def run(args: argparse.Namespace) -> int:
    """`timejerk retime`: 0 on success, else 1."""
    from timejerk.cli.commands import servoj_line
    from timejerk.io.export import check_folder, check_rate, export_all, servo_period, violations
    from timejerk.io.joint_limits import position_limits
    from timejerk.retime import DEFAULT_METHOD, PositionLimitError, retime
    from timejerk.io.ros import check_knot_rate

    try:  # every setting before the optimiser runs
        formats = _formats(args.export)
        if args.knot_rate is not None:
            check_rate(args.knot_rate, "--knot-rate")
        if formats:
            check_folder(args.out, "--out")
        robot = _robot(args)
        if "urscript" in formats and (args.period is not None or robot is not None):
            servo_period(robot_task(robot), args.period)
        limits = {name: _limit(getattr(args, name), name) for name in ("vmax", "amax", "jmax")}
        optimizer = {k: getattr(args, k) for k in ("seed", "iterations")
                     if getattr(args, k) is not None}
        method = args.method or DEFAULT_METHOD
        result = retime(args.path, robot, method=method, **limits, a=args.a, b=args.b,
                        degree=args.degree, joint_limits=args.joint_limits,
                        velocity_scaling=args.velocity_scaling,
                        acceleration_scaling=args.acceleration_scaling, urdf=args.urdf,
                        max_joint_step=args.max_joint_step, topic=args.topic,
                        reduce_tolerance=args.reduce_tolerance,
                        path_tolerance=args.path_tolerance, knots=args.knots,
                        progress=not args.quiet, **optimizer)
        check_knot_rate(result.trajectory, args.knot_rate, "--knot-rate")
        if "urscript" in formats:
            servo_period(result.trajectory.task, args.period)
    except PositionLimitError as error:
        return _fail(str(error) + "; nothing written")
    except (ValueError, OSError, _core.Error) as error:
        return _fail(str(error))
    task = result.trajectory.task
    ev = result.evaluation
    checked = result.trajectory.check(1000.0)
    lowest, highest = ctl.position_range(result)
    try:
        lower, upper = position_limits(task.joint_names, task.robot, args.joint_limits, args.urdf)
        certificate = ctl.controller_knots(result, args.knot_rate, lower=lower, upper=upper)
    except (ValueError, _core.Error) as error:
        certificate = None
        controller_line = f"FAILED: {error}"
    else:
        controller_line = certificate.summary()
    rows = [("path", f"{args.path}: {len(task.waypoint_indices)} waypoints x {task.dof} joints"
                     f" ({', '.join(task.joint_names)}), {task.intervals + 1} knots "
                     f"({args.knots})"),
            ("deviation", f"{checked.max_joint_deviation:.3g} rad from the polyline (certified;"
                          f" path tolerance {args.path_tolerance:g} rad)"),
            ("robot", task.robot.name if task.robot is not None else "none (no position limits)"),
            ("method", f"{result.method.name}, {result.evaluations} evaluations, "
                       f"{result.wall_time:.3g} s"),
            ("T", f"{ev.total_time:.6g} s (baseline {task.duration:.6g} s)"),
            ("J", f"{ev.jerk:.6g} rad/s^3"), ("feasible", "yes" if ev.feasible else "NO")]
    for label, values, lim, unit in (("max |qd|", ev.max_velocity, task.vmax, "rad/s"),
                                     ("max |qdd|", ev.max_acceleration, task.amax, "rad/s^2"),
                                     ("max |qddd|", ev.max_jerk, task.jmax, "rad/s^3")):
        if lim is None:
            continue
        j = int(np.argmax(values / lim))
        rows.append((label, f"{values[j]:.4g} {unit} ({100 * values[j] / lim[j]:.1f}% of the "
                            f"limit, joint {j + 1})"))
    rows.append(("positions", "certified range " + ", ".join(
        f"[{lo:.4g}, {hi:.4g}]" for lo, hi in zip(lowest, highest)) + " rad"))
    rows.append(("controller", controller_line))
    if "urscript" in formats:
        rows.append(("servoj", servoj_line(result, args.period)))
    width = max(len(key) for key, _ in rows)
    print(f"{args.path}: retimed")
    for key, text in rows:
        print(f"  {key:<{width}}  {text}")
    found = violations(checked, task)
    if not checked.within_limits or found or certificate is None:
        return _fail("the trajectory fails a check (" + ("; ".join(found) or
                     "controller certificate") + "); nothing written")
    if not formats:
        return 0
    stem = pathlib.Path(args.path).stem or "path"
    try:
        report = export_all(result, args.out, stem, formats, period=args.period,
                            knot_rate=args.knot_rate, storage=args.storage,
                            inputs=_inputs(args))
    except (ValueError, OSError, _core.Error) as error:
        return _fail(f"export: {error}")
    unit = {"yaml": "knots", "bag": f"knots, rosbag2, {args.storage}", "csv": "samples",
            "urscript": "servoj targets"}
    for fmt, file in report.files.items():
        count = report.samples[fmt]
        print(f"  wrote {file}" + (f" ({count} {unit[fmt]})" if count is not None else ""))
    return 0


def robot_task(robot: _core.Robot | None) -> Any:
    """A stand-in with the fields servo_period reads (dof, robot), before the task exists."""
    return argparse.Namespace(dof=6 if robot is None else robot.dof, robot=robot)
