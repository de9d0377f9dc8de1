"""`timejerk retime`: a joint path file to a checked, exported trajectory.

    timejerk retime PATH.csv|PATH.yaml|BAG (--robot ur10 | --urdf FILE [--base L --tip L])
                    [--joint-limits joint_limits.yaml] [--vmax V] [--amax A] [--jmax J]
                    [--velocity-scaling S] [--acceleration-scaling S] [--method sqp]
                    [--a 0.9 --b 0.1] [--topic /t] [--reduce-tolerance R] [--knot-rate HZ]
                    [--out DIR] [--export csv,json,yaml,bag,urscript] [--period S]
                    [--storage mcap|sqlite3] [--check-rate HZ]

Reads the path (timejerk.io.joint_path), builds the joint-space task (limits from the arguments,
joint_limits.yaml and the URDF, scaled like MoveIt), retimes it (timejerk.retime), prints the
result with our certified limits, the certified position range, and the certificate of what
joint_trajectory_controller executes from the exported knots, then writes DIR/<stem>.csv,
.json, .yaml (a JointTrajectory message), the bag directory DIR/<stem>_bag and, on request,
the URScript DIR/<stem>.script (its servoj certificate reported), all together or none; an
output never replaces the input. Exit code 0; 1 for an invalid input or a trajectory that
fails a check (then nothing is written), with one line on stderr whatever failed; the
trajectory is checked once per run (--check-rate [Hz], the sample count bounded first).
"""

from __future__ import annotations

import argparse
import pathlib
from typing import Any

from timejerk import _core
from timejerk.certify import controller as ctl
from timejerk.certify.check import check_samples, checked as check_trajectory, violations
from timejerk.cli.common import (add_period_and_check_rate, fail, parse_formats, peak_rows,
                                 print_rows, servoj_line, torque_row)
from timejerk.io.export import check_folder, check_rate, export_all, servo_period
from timejerk.io.ros import check_knot_rate
from timejerk.endstate import END_STATE_KEYS
from timejerk.retime import DEFAULT_METHOD, PositionLimitError, retime
from timejerk.errors import shown
from timejerk.knots import DEFAULT_PATH_TOLERANCE

FORMATS = ("csv", "json", "yaml", "bag", "urscript")
BUILTIN = tuple(_core.Robot.builtin_names())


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
    p.add_argument("--torque-max", default=None,
                   help="joint torque limit [N m]: one number, comma-separated per joint, or "
                        "'robot' (its published effort limits); needs --robot or --urdf")
    p.add_argument("--payload-mass", type=float, default=None,
                   help="payload at the flange [kg] (with --torque-max)")
    p.add_argument("--payload-com", default=None,
                   help="payload centre of mass x,y,z in the flange frame [m] (default 0,0,0)")
    p.add_argument("--gravity", default=None,
                   help="gravity x,y,z in the base frame [m/s^2] (default 0,0,-9.81)")
    p.add_argument("--viscous", default=None, help="viscous friction [N m s/rad] per joint")
    p.add_argument("--coulomb", default=None, help="Coulomb friction [N m] per joint")
    p.add_argument("--velocity-scaling", type=float, default=None,
                   help="MoveIt's velocity scaling factor in (0, 1]")
    p.add_argument("--acceleration-scaling", type=float, default=None,
                   help="MoveIt's acceleration scaling factor in (0, 1]")
    p.add_argument("--method", default=None, help=f"{DEFAULT_METHOD} (default), hpso, pso, "
                                                  "uniform")
    p.add_argument("--a", type=float, default=0.9, help="weight of T (default 0.9)")
    p.add_argument("--b", type=float, default=0.1, help="weight of J (default 0.1; 0: time alone)")
    p.add_argument("--degree", type=int, default=7, help="spline degree 3, 5 or 7 (default 7)")
    p.add_argument("--seed", type=int, default=None, help="swarm seed")
    p.add_argument("--iterations", type=int, default=None, help="swarm iterations")
    p.add_argument("--max-joint-step", type=float, default=None,
                   help="largest step between waypoints [rad] (default: no guard; pi/2 "
                        "catches a branch flip in recorded data)")
    p.add_argument("--path-tolerance", type=float, default=DEFAULT_PATH_TOLERANCE,
                   help="largest distance [rad] in joint space from the polyline of the "
                        f"waypoints (default {DEFAULT_PATH_TOLERANCE:g}; 0: stop at every corner "
                        "and stay on the polyline)")
    p.add_argument("--knots", choices=("auto", "waypoints"), default="auto",
                   help="auto (default): the planner chooses the knots; waypoints: one spline "
                        "interval per waypoint pair")
    p.add_argument("--reduce-tolerance", type=float, default=None,
                   help="first drop waypoints within this of the polyline through the rest "
                        "[rad] (dense paths)")
    p.add_argument("--knot-rate", type=float, default=None,
                   help="start the exported knots from this uniform rate [Hz] instead of the "
                        "waypoints (refined until the controller's curve keeps the limits)")
    add_period_and_check_rate(p)
    add_end_state_arguments(p)
    p.add_argument("--out", default="results", help="output directory (default results/)")
    p.add_argument("--export", default="csv,json,yaml,bag",
                   help="comma-separated: csv, json, yaml, bag, urscript, or none")
    p.add_argument("--storage", choices=("mcap", "sqlite3"), default="mcap", help="bag storage")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def add_end_state_arguments(p: Any) -> None:
    """--start-velocity .. --end-jerk: comma-separated joint values (default zero: rest)."""
    for key in END_STATE_KEYS:
        quantity = key.split("_", 1)[1]
        unit = {"velocity": "rad/s", "acceleration": "rad/s^2", "jerk": "rad/s^3"}[quantity]
        p.add_argument("--" + key.replace("_", "-"), default=None,
                       help=f"{key.replace('_', ' ')} [{unit}], comma-separated per joint "
                            "(default 0: rest)")


def end_state_arguments(args: argparse.Namespace) -> dict[str, Any]:
    """timejerk.retime's end-state keywords from --start-velocity .. --end-jerk."""
    out = {}
    for key in END_STATE_KEYS:
        text = getattr(args, key)
        if text is not None:
            value = _limit(text, key.replace("_", "-"))
            out[key] = value if isinstance(value, list) else [value]
    return out


def _limit(text: str | None, name: str) -> Any:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise ValueError(f"--{name} must be a number or comma-separated numbers, got "
                         f"{shown(text)}") from None
    return values[0] if len(values) == 1 else values


def _vector3(text: str | None, name: str) -> list[float] | None:
    if text is None:
        return None
    values = _limit(text, name)
    if not isinstance(values, list) or len(values) != 3:
        raise ValueError(f"--{name} must be three comma-separated numbers x,y,z, got {text!r}")
    return values


def torque_arguments(args: argparse.Namespace) -> dict[str, Any]:
    """timejerk.retime's torque keywords from --torque-max, --payload-mass, --payload-com,
    --gravity, --viscous and --coulomb."""
    out: dict[str, Any] = {}
    if args.torque_max is not None:
        out["torque_max"] = "robot" if args.torque_max.strip() == "robot" else \
            _limit(args.torque_max, "torque-max")
    if args.payload_mass is not None or args.payload_com is not None:
        com = _vector3(args.payload_com, "payload-com") or [0.0, 0.0, 0.0]
        out["payload"] = {"mass": args.payload_mass if args.payload_mass is not None else 0.0,
                          "center_of_mass": com}
    if args.gravity is not None:
        out["gravity"] = _vector3(args.gravity, "gravity")
    for key in ("viscous", "coulomb"):
        if getattr(args, key) is not None:
            out[key] = _limit(getattr(args, key), key)
    if out and "torque_max" not in out:
        raise ValueError("--payload-mass, --payload-com, --gravity, --viscous and --coulomb "
                         "shape the torque limits: give --torque-max too")
    return out


def _robot(args: argparse.Namespace) -> _core.Robot | None:
    if args.robot and args.urdf:
        raise ValueError("give --robot or --urdf, not both")
    if args.robot:
        return _core.Robot.named(args.robot)
    if args.urdf:
        if not (args.base and args.tip):
            raise ValueError("--urdf needs --base and --tip (the chain's links)")
        try:
            return _core.Robot.from_urdf(args.urdf, args.base, args.tip)
        except ValueError as error:  # the core names its argument "source"
            message = str(error)
            for prefix in ("source: ", "source "):
                if message.startswith(prefix):
                    message = message[len(prefix):]
                    break
            raise ValueError(f"--urdf {args.urdf!r}: {message}") from None
    return None


def _inputs(args: argparse.Namespace) -> list[str]:
    return [f for f in (args.path, args.joint_limits, args.urdf) if f]


def _plan(args: argparse.Namespace, formats: list[str]) -> Any:
    """Checks every setting, then retimes the path (the Result); raises what the caller reports."""
    if args.knot_rate is not None:
        ctl.knot_rate(args.knot_rate, "--knot-rate")
    check_rate(args.check_rate, "--check-rate")
    if formats:
        check_folder(args.out, "--out")
    robot = _robot(args)
    if "urscript" in formats and (args.period is not None or robot is not None):
        servo_period(robot_task(robot), args.period)
    limits = {name: _limit(getattr(args, name), name) for name in ("vmax", "amax", "jmax")}
    optimizer = {k: getattr(args, k) for k in ("seed", "iterations")
                 if getattr(args, k) is not None}
    result = retime(args.path, robot, method=args.method or DEFAULT_METHOD, **limits,
                    **torque_arguments(args), a=args.a, b=args.b, degree=args.degree,
                    joint_limits=args.joint_limits,
                    velocity_scaling=args.velocity_scaling,
                    acceleration_scaling=args.acceleration_scaling, urdf=args.urdf,
                    max_joint_step=args.max_joint_step, topic=args.topic,
                    reduce_tolerance=args.reduce_tolerance, path_tolerance=args.path_tolerance,
                    knots=args.knots, progress=not args.quiet, **end_state_arguments(args),
                    **optimizer)
    check_knot_rate(result.trajectory, args.knot_rate, "--knot-rate")
    check_samples(result.trajectory, args.check_rate, "--check-rate")
    if "urscript" in formats:
        servo_period(result.trajectory.task, args.period)
    return result


def _tolerance(task: _core.Task, checked: _core.TrajectoryCheck) -> str:
    """The deviation's verdict against the task's path tolerance (none with knots waypoints)."""
    if task.path_tolerance is None:
        return "no path tolerance with --knots waypoints"
    within = "within" if checked.within_path_tolerance else "BEYOND"
    return f"{within} path tolerance {task.path_tolerance:g} rad"


def _rows(args: argparse.Namespace, result: Any, checked: _core.TrajectoryCheck,
          controller_line: str, formats: list[str]) -> list[tuple[str, str]]:
    """The report of a retimed path."""
    task, ev = result.trajectory.task, result.evaluation
    rows = [("path", f"{args.path}: {len(task.waypoint_indices)} waypoints x {task.dof} joints"
                     f" ({', '.join(task.joint_names)}), {task.intervals + 1} knots "
                     f"({args.knots})"),
            ("deviation", f"{checked.max_joint_deviation:.3g} rad from the polyline (certified;"
                          f" {_tolerance(task, checked)})"),
            ("robot", task.robot.name if task.robot is not None else "none (no position limits)"),
            ("method", f"{result.method.name}, {result.evaluations} evaluations, "
                       f"{result.wall_time:.3g} s"),
            ("T", f"{ev.total_time:.6g} s (baseline {task.duration:.6g} s)"),
            ("J", f"{ev.jerk:.6g} rad/s^3"), ("feasible", "yes" if ev.feasible else "NO")]
    rows += peak_rows(ev, task)
    if checked.torque_ratio.size:
        rows.append(torque_row(checked, task))
    rows.append(("positions", "certified range " + ", ".join(
        f"[{lo:.4g}, {hi:.4g}]" for lo, hi in checked.position_range) + " rad"))
    rows.append(("controller", controller_line))
    if "urscript" in formats:
        rows.append(("servoj", servoj_line(result, args.period)))
    return rows


def _export(args: argparse.Namespace, result: Any, formats: list[str],
            checked: _core.TrajectoryCheck, certificate: Any) -> int:
    """Writes the exports and lists them; 0, or 1 when an export fails."""
    stem = pathlib.Path(args.path).stem or "path"
    try:
        report = export_all(result, args.out, stem, formats, period=args.period,
                            knot_rate=args.knot_rate, storage=args.storage,
                            inputs=_inputs(args), checked=checked,
                            certificate=certificate)  # the knots refined once, above
    except (ValueError, OSError, _core.Error) as error:
        return fail("retime", f"export: {error}")
    unit = {"yaml": "knots", "bag": f"knots, rosbag2, {args.storage}", "csv": "samples",
            "urscript": "servoj targets"}
    for fmt, file in report.files.items():
        count = report.samples[fmt]
        print(f"  wrote {file}" + (f" ({count} {unit[fmt]})" if count is not None else ""))
    return 0


def run(args: argparse.Namespace) -> int:
    """`timejerk retime`: 0 on success, else 1 (one line on stderr, whatever failed)."""
    try:
        return _run(args)
    except (ValueError, OSError, _core.Error) as error:
        return fail("retime", str(error))


def _run(args: argparse.Namespace) -> int:
    try:  # every setting before the optimiser runs
        formats = parse_formats(args.export, FORMATS)
        result = _plan(args, formats)
    except PositionLimitError as error:
        return fail("retime", str(error) + "; nothing written")
    except (ValueError, OSError, _core.Error) as error:
        return fail("retime", str(error))
    checked = check_trajectory(result, args.check_rate, "--check-rate")  # the run's one check
    try:  # against the task's limits: those of the run (timejerk.limits resolved them once)
        certificate = ctl.controller_knots(result, args.knot_rate)
    except (ValueError, _core.Error) as error:
        certificate, controller_line = None, f"FAILED: {error}"
    else:
        controller_line = certificate.summary()
    print(f"{args.path}: retimed")
    print_rows(_rows(args, result, checked, controller_line, formats))
    if not checked.within_limits or certificate is None:
        found = violations(checked, result.trajectory.task) or ["controller certificate"]
        return fail("retime", f"the trajectory fails a check ({'; '.join(found)}); nothing written")
    return _export(args, result, formats, checked, certificate) if formats else 0


def robot_task(robot: _core.Robot | None) -> Any:
    """A stand-in with the fields servo_period reads (dof, robot), before the task exists."""
    return argparse.Namespace(dof=6 if robot is None else robot.dof, robot=robot)
