"""The `timejerk` command: reproduce the paper's experiment, plan or validate a task file, retime
a joint path.

    timejerk reproduce [--runs R] [--out DIR] [--quiet] ...
    timejerk plan TASK.toml [--method hpso] [--seed S] [--out DIR] [--export csv,json,urscript]
    timejerk validate TASK.toml
    timejerk retime PATH.csv|PATH.yaml|BAG --robot ur10|--urdf FILE --base L --tip L
                    [--joint-limits joint_limits.yaml] [--vmax V --amax A --jmax J] ...
                    [--out DIR] [--export csv,json,yaml,bag]
    timejerk splice RUNNING.json --at T NEW_PATH [--old-start-ns NS] [--out DIR]

Each subcommand lives in its own module (paper/reproduce.py, cli/commands.py, cli/retime.py);
this file only parses. Defaults of the swarm budget are SwarmOptions()'s.
Exit codes: 0 success, 1 a failed check or an invalid task, 2 bad command-line usage, 130
interrupted (Ctrl-C).
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence
from typing import Any


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line (exit 2), the usage itself on --help."""

    def error(self, message: str) -> Any:
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} "
                     "--help)\n")


def _one_line_warning(message: Any, category: Any, filename: str, lineno: int, file: Any = None,
                      line: Any = None) -> None:
    """A warning as one line on stderr, without the source line."""
    print(f"timejerk: warning: {' '.join(str(message).split())}", file=sys.stderr)


def build_parser() -> argparse.ArgumentParser:
    """The parser of the `timejerk` command and its subcommands (defaults from the core's)."""
    from timejerk._core import PlanOptions, __version__
    from timejerk.cli.common import add_period_and_check_rate

    plan_defaults = PlanOptions()
    d = plan_defaults.swarm

    parser = _Parser(
        prog="timejerk", description="Time-jerk optimal trajectory planning for robot arms.")
    parser.add_argument("--version", action="version", version=f"timejerk {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    rep = sub.add_parser("reproduce", help="the paper's experiment on Task.paper() (Table II, "
                                           "Fig. 2-4)")
    rep.add_argument("--runs", type=int, default=1,
                     help="seeds 0..R-1 for PSO and HPSO (default 1; use >= 20 for statistics)")
    rep.add_argument("--out", default="results", help="output directory (default results/)")
    rep.add_argument("--particles", type=int, default=d.particles,
                     help=f"swarm size M (Table I: {d.particles})")
    rep.add_argument("--iterations", type=int, default=d.iterations,
                     help=f"iterations (Table I: {d.iterations})")
    rep.add_argument("--threads", type=int, default=d.threads,
                     help=f"worker threads (default {d.threads})")
    rep.add_argument("--init", default="box_with_baseline,box,around",
                     help="comma-separated swarm initialisations, all run for PSO and HPSO; the "
                          "first drives Table II and Fig. 2-4 (default box_with_baseline,box,"
                          "around; 'box' is the paper's)")
    rep.add_argument("--joint", type=int, default=2,
                     help="the joint of Fig. 4, 1-based like the paper (default 2, the shoulder)")
    rep.add_argument("--quiet", action="store_true", help="no progress bars")

    plan = sub.add_parser("plan", help="optimise a task file, check and export the trajectory")
    plan.add_argument("task", help="the task file (TOML)")
    plan.add_argument("--method", choices=tuple(type(plan_defaults.method).__members__) +
                      ("hpso+sqp",), default=None,
                      help="overrides [optimizer].method (default: the task file's, else "
                           f"{plan_defaults.method.name})")
    plan.add_argument("--seed", type=int, default=None, help="overrides [optimizer].seed")
    plan.add_argument("--particles", type=int, default=None,
                      help=f"overrides [optimizer].particles (default {d.particles})")
    plan.add_argument("--iterations", type=int, default=None,
                      help=f"overrides [optimizer].iterations (default {d.iterations})")
    plan.add_argument("--threads", type=int, default=None,
                      help=f"overrides [optimizer].threads (default {d.threads}; results do not "
                           "depend on it)")
    plan.add_argument("--out", default="results", help="output directory (default results/)")
    plan.add_argument("--export", default="csv,json,urscript",
                      help="comma-separated formats: csv, json, urscript, yaml (a ROS 2 "
                           "JointTrajectory), or none (default csv,json,urscript)")
    plan.add_argument("--rate", type=float, default=500.0, help="CSV sample rate [Hz] (500)")
    add_period_and_check_rate(plan)
    plan.add_argument("--tolerance", type=float, default=None,
                      help="certified Cartesian deviation [m]: picks the smallest N that meets it "
                           "(unless the task file sets [timing] intervals)")
    plan.add_argument("--tool-speed-max", type=float, default=None,
                      help="tool (flange) speed limit [m/s], certified over continuous time "
                           "(overrides [limits] tool_speed_max)")
    plan.add_argument("--tool-acceleration-max", type=float, default=None,
                      help="tool (flange) acceleration limit [m/s^2], certified over continuous "
                           "time (overrides [limits] tool_acceleration_max)")
    plan.add_argument("--tool-speed-figure", action="store_true",
                      help="also write DIR/<task>_tool_speed.png (tool speed along the path)")
    plan.add_argument("--quiet", action="store_true", help="no progress bar")

    par = sub.add_parser("pareto", help="the time-jerk Pareto front of a task file (beyond the "
                                        "paper): pareto.csv and fig_pareto.png")
    par.add_argument("task", help="the task file (TOML)")
    par.add_argument("--points", type=int, default=20, help="points of the front (default 20)")
    par.add_argument("--out", default="results", help="output directory (default results/)")

    val = sub.add_parser("validate", help="parse a task file, check continuity and reachability, "
                                          "summarise the uniform trajectory")
    val.add_argument("task", help="the task file (TOML)")

    from timejerk.cli.retime import add_parser as add_retime
    from timejerk.cli.splice import add_parser as add_splice

    add_retime(sub)
    add_splice(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "reproduce":
        from timejerk.paper.reproduce import run
    elif args.command == "retime":
        from timejerk.cli.retime import run
    elif args.command == "splice":
        from timejerk.cli.splice import run
    else:
        from timejerk.cli.commands import (pareto as run_pareto, plan as run_plan,
                                           validate as run_validate)

        run = {"plan": run_plan, "pareto": run_pareto}.get(args.command, run_validate)
    shown_before, warnings.showwarning = warnings.showwarning, _one_line_warning
    try:
        return run(args)
    except KeyboardInterrupt:
        print(f"timejerk {args.command}: interrupted", file=sys.stderr)
        return 130
    except (ValueError, OSError, _core_error()) as error:  # one line, never a traceback
        print(f"timejerk {args.command}: {' '.join(str(error).split())}", file=sys.stderr)
        return 1
    except (MemoryError, RecursionError) as error:
        what = "memory" if isinstance(error, MemoryError) else "stack"
        print(f"timejerk {args.command}: out of {what}: the input is too large", file=sys.stderr)
        return 1
    finally:
        warnings.showwarning = shown_before


def _core_error() -> type:
    from timejerk import _core

    return _core.Error


if __name__ == "__main__":
    sys.exit(main())
