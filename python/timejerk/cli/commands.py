"""`timejerk plan` and `timejerk validate`: a task file to a checked, exported trajectory.

    timejerk validate TASK.toml
    timejerk plan TASK.toml [--method hpso] [--seed S] [--particles M] [--iterations K]
                  [--out DIR] [--export csv,json,urscript] [--rate HZ] [--period S] [--quiet]

validate parses the file, builds the Task (which checks the path's continuity and solves every
waypoint by IK: reachability, joint limits, no branch jumps) and prints a summary with the
uniform trajectory's peaks against the limits. plan optimises with the file's [optimizer]
settings (command-line values override them), prints the result, checks the trajectory (certified
limits, 1 kHz samples, Cartesian deviation) and writes the exports to DIR/<task name>.csv,
.json, .script. Exit code 0; 1 for an invalid task file or a trajectory that fails the check
(then nothing is written); messages go to stderr, without a traceback.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import pathlib
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify.controller import certify_controller
from timejerk.certify.process import process_ripple
from timejerk.cli.common import fail, parse_formats, peak_rows, print_rows, servoj_line, torque_row
from timejerk.certify.check import violations
from timejerk.io.export import FORMATS, check_folder, check_rate, export_all, servo_period
from timejerk.planning import optimize, plan_options
from timejerk.taskfile import TaskFile, load_task_file
from timejerk.certify.check import checked as check_trajectory


def _load(command: str, path: str) -> TaskFile | str:
    """The task file, or the message to print."""
    try:
        return load_task_file(path)
    except OSError as error:
        return f"cannot read {path}: {error.strerror or error}"
    except (ValueError, _core.Error) as error:
        return f"{path}: {error}"


def _describe(task: _core.Task) -> list[tuple[str, str]]:
    kinds = [type(seg).__name__.lower() for seg in task.path.segments]
    counts = ", ".join(f"{kinds.count(k)} {k}{'s' if kinds.count(k) > 1 else ''}"
                       for k in ("line", "arc") if k in kinds)
    return [("robot", f"{task.robot.name} ({task.dof} joints)"),
            ("path", f"{len(kinds)} segments ({counts}), {task.path.length:.4g} m"),
            ("timing", f"N = {task.intervals} ({task.intervals + 1} waypoints), "
                       f"T_uniform = {task.duration:g} s, S-curve accel_fraction "
                       f"{task.accel_fraction:g}, jerk_fraction {task.jerk_fraction:.4g}"),
            ("objective", f"fitness = {task.a:g} T + {task.b:g} J, spline degree {task.degree}")]


def validate(args: argparse.Namespace) -> int:
    """`timejerk validate TASK.toml`: 0 when the task is valid and reachable, else 1."""
    loaded = _load("validate", args.task)
    if isinstance(loaded, str):
        return fail("validate", loaded)
    task = loaded.task
    uniform = task.objective.evaluate(task.uniform_dt)
    rows = _describe(task)
    rows.append(("uniform", f"{'feasible' if uniform.feasible else 'NOT feasible'}: "
                            f"T = {uniform.total_time:g} s, J = {uniform.jerk:.6g} rad/s^3, "
                            f"fitness {uniform.fitness:.6g}"))
    rows += [(f"  {key}", text) for key, text in peak_rows(uniform, task)]
    settings = ", ".join(f"{k} = {v}" for k, v in loaded.optimizer.items()) or "defaults"
    rows.append(("optimizer", settings))
    print(f"{args.task}: valid")
    print_rows(rows)
    if not uniform.feasible:
        print("  note: the uniform trajectory exceeds a limit; the optimiser may still find a "
              "feasible timing (up to box_hi x the uniform interval)")
    return 0


# `timejerk plan`'s method when neither the task file nor --method names one: the core's.
PLAN_DEFAULT_METHOD = _core.PlanOptions().method.name


def _overrides(args: argparse.Namespace) -> dict[str, Any]:
    names = ("method", "seed", "particles", "iterations", "threads")
    return {name: getattr(args, name) for name in names if getattr(args, name, None) is not None}


def plan(args: argparse.Namespace) -> int:
    """`timejerk plan TASK.toml`: optimise, check, export; 0 on success, else 1."""
    try:
        formats = parse_formats(args.export, tuple(FORMATS))
    except ValueError as error:
        return fail("plan", str(error))
    loaded = _load("plan", args.task)
    if isinstance(loaded, str):
        return fail("plan", loaded)
    task = loaded.task
    for flag, key in (("tolerance", "tolerance"), ("tool_speed_max", "tool_speed_max"),
                      ("tool_acceleration_max", "tool_acceleration_max")):
        if getattr(args, flag, None) is not None:  # a tolerance picks N unless the file fixes it
            try:
                task = task.replace(**{key: getattr(args, flag)})
            except ValueError as error:
                return fail("plan", f"--{flag.replace('_', '-')}: {error}")
            loaded = dataclasses.replace(loaded, task=task)
    try:  # the export settings, before the optimiser runs
        check_rate(getattr(args, "check_rate", 1000.0), "--check-rate")
        if "csv" in formats:
            check_rate(args.rate, "--rate")
        if formats:
            check_folder(args.out, "--out")
        if "urscript" in formats:
            servo_period(task, args.period)
    except ValueError as error:
        return fail("plan", f"export: {error}")
    # A task file that names no method is planned with the gradient planner (beyond the paper).
    settings = {"method": PLAN_DEFAULT_METHOD, **loaded.optimizer, **_overrides(args)}
    try:
        result = optimize(task, progress=not args.quiet, **settings)
    except ValueError as error:
        return fail("plan", f"optimizer: {error}")
    task = result.trajectory.task  # a tolerance may have chosen another N
    uniform = task.objective.evaluate(task.uniform_dt)
    ev = result.evaluation
    particles = plan_options(**settings).swarm.particles
    budget = ("" if result.method in (_core.Method.uniform, _core.Method.sqp,
                                      _core.Method.knots) else
              f", {particles} particles x {plan_options(**settings).swarm.iterations} "
              "iterations")
    if result.method in (_core.Method.sqp, _core.Method.hpso_sqp):
        budget += f", SQP {result.sqp.status.name} in {result.sqp.evaluations} evaluations"
    rows = [("task", f"{task.robot.name}, {len(task.path.segments)} segments, "
                     f"{task.path.length:.4g} m, N = {task.intervals}"),
            ("method", f"{result.method.name}, seed {result.seed}{budget}, "
                       f"{result.evaluations} evaluations, {result.wall_time:.3g} s"),
            ("T", f"{ev.total_time:.6g} s ({_change(ev.total_time, uniform.total_time)} vs "
                  f"uniform {uniform.total_time:g} s)"),
            ("J", f"{ev.jerk:.6g} rad/s^3 ({_change(ev.jerk, uniform.jerk)})"),
            ("fitness", f"{ev.fitness:.7g} ({_change(ev.fitness, uniform.fitness)})"),
            ("feasible", "yes" if ev.feasible else "NO")]
    rows += peak_rows(ev, task)

    rate = getattr(args, "check_rate", 1000.0)
    checked = check_trajectory(result, rate, "--check-rate")  # bounded, once per run
    if checked.torque_ratio.size:
        rows.append(torque_row(checked, task))
    rate_text = "1 kHz" if rate == 1000 else f"{rate:g} Hz"
    verdict = "within limits" if checked.within_limits else "FAILED"
    rows.append(("check", f"{rate_text}: {verdict}; "
                          f"Cartesian deviation max {1e3 * checked.max_position_deviation:.4g} mm "
                          f"(t = {checked.worst_time:.4g} s), orientation "
                          f"{math.degrees(checked.max_orientation_deviation):.3g} deg"))
    rows.append(("executed", certify_controller(result).summary() + " (waypoints as "
                               "joint_trajectory_controller knots)"))
    rows.append(("path", _deviation_text(result, checked, task)))
    speed = checked.tool_speed
    limit = "" if task.tool_speed_max is None else f" (limit {task.tool_speed_max:g} m/s)"
    rows.append(("tool", f"speed <= {speed.certified:.4g} m/s certified{limit}, attained "
                               f"{speed.attained:.4g} m/s at t = {speed.time:.4g} s"))
    accel = checked.tool_acceleration
    limit = "" if task.tool_acceleration_max is None \
        else f" (limit {task.tool_acceleration_max:g} m/s^2)"
    rows.append(("", f"acceleration <= {accel.certified:.4g} m/s^2 certified{limit}, attained "
                     f"{accel.attained:.4g} m/s^2 at t = {accel.time:.4g} s"))
    for band, measured in zip(checked.process, process_ripple(result.trajectory)):
        rows.append(("process", f"segments[{band.segment}] at {band.speed:g} m/s: "
                                f"{band.minimum:.6g}..{band.maximum:.6g} m/s certified, ripple "
                                f"{100 * band.ripple:.3g} % (limit 1 %; measured "
                                f"{100 * measured.ripple:.3g} % at "
                                f"{measured.rate_hz / 1000:g} kHz; "
                                f"t = {band.start_time:.4g}..{band.end_time:.4g} s)"))
    if "urscript" in formats:
        rows.append(("servoj", servoj_line(result, args.period)))
    print(f"{args.task}: planned")
    print_rows(rows)
    if not checked.within_limits:
        return fail("plan", "the trajectory exceeds its limits (" +
                     "; ".join(violations(checked, task)) + "); nothing written")
    stem = pathlib.Path(args.task).stem
    if getattr(args, "tool_speed_figure", False):
        from timejerk import plots
        from timejerk.io.files import atomic_write_set

        figure = pathlib.Path(args.out) / f"{stem}_tool_speed.png"
        try:
            check_folder(args.out, "--out")
            figure.parent.mkdir(parents=True, exist_ok=True)
            fig = plots.tool_speed_figure({result.method.name: result.trajectory})
            with atomic_write_set([figure], binary=[figure]) as (png,):
                fig.savefig(png, format="png", dpi=150)
        except (ValueError, OSError) as error:
            return fail("plan", f"--tool-speed-figure: {error}")
        print(f"  wrote {figure} (tool speed along the path)")
    if not formats:
        return 0
    ran = dataclasses.replace(loaded, optimizer=settings)  # the JSON's task file reruns this plan
    try:
        report = export_all(result, args.out, stem, formats, rate_hz=args.rate,
                            period=args.period, task_toml=ran.to_toml(), checked=checked)
    except (ValueError, OSError, _core.Error) as error:
        return fail("plan", f"export: {error}")
    for fmt, file in report.files.items():
        count = report.samples[fmt]
        detail = {"csv": f"{count} samples at {args.rate:g} Hz",
                  "urscript": f"{count} servoj targets",
                  "json": "waypoints, dt, task and metadata",
                  "yaml": f"ROS 2 JointTrajectory, {count} knots",
                  "bag": f"rosbag2, mcap, {count} knots"}[fmt]
        print(f"  wrote {file} ({detail})")
    return 0


def _deviation_text(result: _core.Result, checked: _core.TrajectoryCheck,
                    task: _core.Task) -> str:
    """The certified Cartesian deviation line (and how a tolerance chose N)."""
    d = checked.certified_deviation
    text = (f"Cartesian deviation <= {1e3 * d.position:.4g} mm, orientation <= "
            f"{math.degrees(d.orientation):.3g} deg over continuous time")
    if task.tolerance is not None:
        text += f" (tolerance {1e3 * task.tolerance:.4g} mm"
        if result.interval_search.size:
            tried = ", ".join(str(int(n)) for n in result.interval_search[:, 0])
            text += f"; N = {task.intervals} chosen, tried {tried}"
        text += ")"
    return text


def _change(value: float, reference: float) -> str:
    if reference == 0:
        return "n/a"
    return f"{100 * (value - reference) / reference:+.1f}%"


def _topp_time(task: _core.Task) -> float | None:
    """TOPP-RA's time-optimal duration of the task's joint path (cubic spline over the arc
    length, same velocity and acceleration limits, 4000 grid intervals), or None without
    toppra."""
    try:
        import logging

        import toppra
        import toppra.algorithm
        import toppra.constraint
    except ImportError:
        return None
    logging.getLogger("toppra").setLevel(logging.ERROR)
    geometric = toppra.SplineInterpolator(task.arc_lengths / task.path.length, task.waypoints)
    instance = toppra.algorithm.TOPPRA(
        [toppra.constraint.JointVelocityConstraint(np.column_stack([-task.vmax, task.vmax])),
         toppra.constraint.JointAccelerationConstraint(np.column_stack([-task.amax, task.amax]))],
        geometric, parametrizer="ParametrizeConstAccel", gridpoints=np.linspace(0.0, 1.0, 4001))
    trajectory = instance.compute_trajectory()
    return None if trajectory is None else float(trajectory.duration)


def pareto(args: argparse.Namespace) -> int:
    """`timejerk pareto TASK.toml`: the time-jerk front (beyond the paper) into pareto.csv and
    fig_pareto.png, both written all-or-nothing; 0 on success, else 1."""
    from timejerk import plots
    from timejerk.io.files import atomic_write_set
    from timejerk.pareto import pareto as sweep

    loaded = _load("pareto", args.task)
    if isinstance(loaded, str):
        return fail("pareto", loaded)
    try:
        check_folder(args.out, "--out")
        front = sweep(loaded.task, points=args.points)
    except ValueError as error:
        return fail("pareto", str(error))
    task = loaded.task
    uniform = task.objective.evaluate(task.uniform_dt)
    marks = {"uniform": (uniform.total_time, uniform.jerk)}
    swarm = {k: v for k, v in loaded.optimizer.items() if k != "method"}
    for method in ("pso", "hpso"):
        result = optimize(task, method, **swarm)
        marks[method] = (result.total_time, result.jerk)
    topp = _topp_time(task)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig = plots.pareto_figure([(p.total_time, p.jerk) for p in front], marks, topp,
                              f"{pathlib.Path(args.task).stem}: time-jerk Pareto front "
                              "(beyond the paper)")
    try:
        with atomic_write_set([out / "pareto.csv", out / "fig_pareto.png"],
                              binary=[out / "fig_pareto.png"]) as (csv, png):
            fig.savefig(png, format="png", dpi=150)
            csv.write("a,b,total_time_s,jerk,fitness,feasible,evaluations,status\n")
            for p in front:
                r = p.result
                csv.write(f"{p.a:.17g},{p.b:.17g},{r.total_time:.17g},{r.jerk:.17g},"
                          f"{r.fitness:.17g},{int(r.feasible)},{r.evaluations},"
                          f"{r.status.name}\n")
    except OSError as error:
        return fail("pareto", str(error))
    print(f"{args.task}: {len(front)} Pareto points, T {front[0].total_time:.4g} .. "
          f"{front[-1].total_time:.4g} s, J {front[0].jerk:.4g} .. {front[-1].jerk:.4g}"
          + (f"; TOPP-RA time alone {topp:.4g} s" if topp is not None else "")
          + f" -> {out / 'pareto.csv'}, {out / 'fig_pareto.png'}")
    return 0
