"""`timejerk splice`: replan a running trajectory from its state at a time onto a new joint path.

    timejerk splice RUNNING.json --at T NEW_PATH [--old-start-ns NS] [--knots waypoints|auto]
                    [--method sqp] [--out DIR] [--export json,yaml]

RUNNING.json is a JSON export (timejerk retime/plan); NEW_PATH a joint path file (CSV,
JointTrajectory YAML, rosbag2) in the running task's joint order, from the running position on
(that position is prepended unless it is the first row). The new plan starts in the exact
state at T (timejerk.splice) with the running task's limits; printed: the junction, the new
part's certified peaks and the certificate of what joint_trajectory_controller executes across
the replacement. Written, each file all or nothing: DIR/<stem>_spliced.json (the new part, its start
state kept) and DIR/<stem>_replace.yaml, the JointTrajectory to send before the splice time
(header.stamp = --old-start-ns + T: when the running goal started, in the controller's clock).
Exit code 0; 1 for an invalid input, a start state that cannot be followed or a failed
certificate (nothing written).
"""

from __future__ import annotations

import argparse
import pathlib
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.cli.common import fail, parse_formats, peak_rows, print_rows
from timejerk.endstate import state_at
from timejerk.io.export import check_folder, export_json
from timejerk.io.record import load_trajectory_json
from timejerk.io.files import atomic_write_set, output_folder
from timejerk.io.replacement import replacement_yaml_text
from timejerk.retime import load_joint_path
from timejerk.splice import splice

FORMATS = ("json", "yaml")


def add_parser(sub: Any) -> None:
    """The `splice` subcommand's arguments."""
    p = sub.add_parser("splice", help="replan a running trajectory from its state at a time "
                                      "onto a new joint path")
    p.add_argument("running", help="the running trajectory (a timejerk JSON export)")
    p.add_argument("--at", type=float, required=True, help="the splice time T on it [s]")
    p.add_argument("path", help="the new joint path: .csv, .yaml, .mcap/.db3 or a rosbag2 folder")
    p.add_argument("--old-start-ns", type=int, default=0,
                   help="when the running goal started, in the controller's clock [ns] "
                        "(header.stamp of the replacement = this + T; default 0)")
    p.add_argument("--knots", choices=("auto", "waypoints"), default="waypoints",
                   help="waypoints (default): one spline interval per waypoint pair; auto: the "
                        "planner's knots")
    p.add_argument("--method", default=None, help="the planner (default: retime's)")
    p.add_argument("--out", default="results", help="output directory (default results/)")
    p.add_argument("--export", default="json,yaml", help="comma-separated: json, yaml, or none")


def run(args: argparse.Namespace) -> int:
    """0 on success, else 1 (one line on stderr)."""
    try:
        return _run(args)
    except (ValueError, OSError, _core.Error) as error:
        return fail("splice", str(error))


def _run(args: argparse.Namespace) -> int:
    formats = parse_formats(args.export, FORMATS)
    if formats:
        check_folder(args.out, "--out")
    old = load_trajectory_json(args.running)
    path = load_joint_path(args.path)
    q = path.positions
    if path.joint_names is not None and list(path.joint_names) != list(old.task.joint_names):
        index = {name: j for j, name in enumerate(path.joint_names)}
        missing = [name for name in old.task.joint_names if name not in index]
        if missing:
            raise ValueError(f"{args.path}: joints {missing} of the running trajectory missing")
        q = q[:, [index[name] for name in old.task.joint_names]]
    joined = splice(old, at=args.at, path=q, method=args.method, knots=args.knots)
    new = joined.results[-1]
    state = state_at(old, args.at)
    gap = max(float(np.abs(state[d] - state_at(new.trajectory, 0.0)[d]).max()) for d in range(4))
    text, certificate = replacement_yaml_text(joined, args.old_start_ns)
    ev = new.evaluation
    print(f"{args.running}: spliced at {args.at:g} s onto {args.path}")
    rows = [("junction", f"q, qd, qdd, qddd continuous to {gap:.2g} (running state at T)"),
            ("new part", f"{ev.total_time:.6g} s, {new.trajectory.task.intervals + 1} knots, "
                         f"{new.method.name}, {new.wall_time * 1e3:.3g} ms"),
            ("whole", f"{joined.duration:.6g} s, "
                      f"{'certified within limits' if joined.within_limits else 'NOT within'}")]
    rows += peak_rows(ev, new.trajectory.task)
    rows.append(("controller", "across the replacement: " + certificate.summary()))
    print_rows(rows)
    if not formats:
        return 0
    stem = pathlib.Path(args.running).stem or "trajectory"
    out = output_folder(args.out, "--out")
    written = []
    if "yaml" in formats:
        target = out / f"{stem}_replace.yaml"
        with atomic_write_set([target]) as (stream,):
            stream.write(text)
        written.append(target)
    if "json" in formats:
        target = out / f"{stem}_spliced.json"
        export_json(new, target)
        written.append(target)
    for file in written:
        print(f"  wrote {file}")
    return 0
