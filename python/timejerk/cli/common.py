"""What the commands share: the error line, the --export list, the --period and --check-rate
options, the report rows (peaks against the limits) and the servoj line."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify.servoj import servoj_certificate
from timejerk.certify.process import stream_ripple
from timejerk.io.export import servo_period


def fail(command: str, message: str) -> int:
    """Prints 'timejerk COMMAND: message' to stderr; the exit code 1."""
    print(f"timejerk {command}: {message}", file=sys.stderr)
    return 1


def add_period_and_check_rate(p: Any) -> None:
    """--period (the URScript servoj period [s]) and --check-rate (the sample rate [Hz] of the
    check beside the certified maxima) on the argparse parser p: plan's and retime's alike."""
    p.add_argument("--period", type=float, default=None,
                   help="URScript servoj period [s] (default from the robot: 0.008 CB-series, "
                        "0.002 e-series)")
    p.add_argument("--check-rate", type=float, default=1000.0,
                   help="sample rate of the check beside the certified maxima [Hz] (default "
                        "1000; lower it for very long trajectories)")


def parse_formats(text: str, allowed: Sequence[str]) -> list[str]:
    """The comma-separated --export list (none: []), each once; ValueError naming an unknown
    format."""
    formats = [f.strip().lower() for f in text.split(",") if f.strip()]
    if formats == ["none"]:
        return []
    unknown = [f for f in formats if f not in allowed]
    if unknown:
        raise ValueError(f"--export: unknown format {unknown[0]!r} ({', '.join(allowed)} or none)")
    return list(dict.fromkeys(formats))


def peak(values: np.ndarray, limits: np.ndarray | None, unit: str) -> str:
    """'0.98 rad/s (98.0% of the limit, joint 1)' for the joint nearest its limit."""
    if limits is None:
        j = int(np.argmax(values))
        return f"{values[j]:.4g} {unit} (joint {j + 1}; no limit)"
    ratio = values / limits
    j = int(np.argmax(ratio))
    return f"{values[j]:.4g} {unit} ({100 * ratio[j]:.1f}% of the limit, joint {j + 1})"


def peak_rows(ev: _core.Evaluation, task: _core.Task) -> list[tuple[str, str]]:
    """The certified peaks of ev against the task's limits (jerk only with a jmax)."""
    rows = [("max |qd|", peak(ev.max_velocity, task.vmax, "rad/s")),
            ("max |qdd|", peak(ev.max_acceleration, task.amax, "rad/s^2"))]
    if task.jmax is not None:
        rows.append(("max |qddd|", peak(ev.max_jerk, task.jmax, "rad/s^3")))
    return rows


def print_rows(rows: list[tuple[str, str]]) -> None:
    """The report rows, keys aligned."""
    width = max(len(key) for key, _ in rows)
    for key, text in rows:
        print(f"  {key:<{width}}  {text}")


def servoj_line(result: Any, period: float | None) -> str:
    """The servoj certificate of the URScript export (timejerk.certify.controller) as one
    report line."""
    task = result.trajectory.task
    try:
        h = servo_period(task, period)
        line = servoj_certificate(result, h).summary()
        for band in stream_ripple(result.trajectory, h):
            line += (f"; process segments[{band.segment}] per period {band.minimum:.5g}.."
                     f"{band.maximum:.5g} m/s, ripple {100 * band.ripple:.3g} %")
        return line
    except (ValueError, _core.Error) as error:
        return f"FAILED: {error}"


def torque_row(checked: _core.TrajectoryCheck, task: _core.Task) -> tuple[str, str]:
    """The printed row of the torque peak: the joint nearest its limit, where, and the
    certified bound over continuous time."""
    ratio = np.asarray(checked.torque_ratio)
    j = int(np.argmax(ratio))
    bound = float(np.max(checked.torque_bound))
    return ("max |tau|", f"{abs(checked.torque_peak[j]):.4g} N m ({100 * ratio[j]:.2f}% of the "
                         f"limit {task.torque_max[j]:.4g}, joint {j + 1}, at t = "
                         f"{checked.torque_time[j]:.4g} s; certified <= {100 * bound:.2f}% "
                         f"over continuous time)")
