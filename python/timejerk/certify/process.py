"""The tool speed on the process segments (``Line``/``Arc`` ``speed=``), measured.

The planner holds the flange speed |J_v(q) q'| within the band (1 +- 0.008) v on every interval
that covers a process segment (sampled rows, ``tool_samples`` per interval, peaks and minima
located); the 1 % promised is then measured here on dense samples (10 kHz by default) of the
same intervals. It is a measurement, not a certificate: ``step`` is the largest change of the
speed between neighbouring samples in the window, so an excursion the samples miss is of that
order (5e-6 m/s at 10 kHz on Task.paper() at 0.08 m/s, against the 1.6e-4 m/s (0.2 %)
the band leaves).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from timejerk import _core

__all__ = ["ProcessRipple", "process_ripple", "tool_speed"]


@dataclass(frozen=True)
class ProcessRipple:
    """The measured tool speed on one process segment's intervals."""

    segment: int       #: 0-based path segment
    speed: float       #: process speed [m/s]
    minimum: float     #: lowest sampled tool speed in the window [m/s]
    maximum: float     #: highest sampled tool speed in the window [m/s]
    ripple: float      #: max |v / speed - 1| over the samples [-]
    start_time: float  #: window start (the first covering interval's knot) [s]
    end_time: float    #: window end [s]
    rate_hz: float     #: sample rate [Hz]
    step: float        #: largest speed change between neighbouring samples [m/s]


def tool_speed(robot: _core.Robot, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(M,) the flange speed |J_v(q) q'| [m/s] of M joint states q, qd (M, n)."""
    return np.array([np.linalg.norm(robot.jacobian(a)[:3] @ b) for a, b in zip(q, qd)])


def process_ripple(trajectory: _core.Trajectory, rate_hz: float = 10_000.0) -> list[ProcessRipple]:
    """One ProcessRipple per process band of the trajectory's task (empty without one), from
    samples at `rate_hz` [Hz] over the band's intervals (ends included)."""
    if not (np.isfinite(rate_hz) and rate_hz > 0):
        raise ValueError(f"rate_hz must be finite and > 0, got {rate_hz!r}")
    task = trajectory.task
    bands = task.process_bands
    if not bands:
        return []
    spline = trajectory.spline
    knots = trajectory.times
    out = []
    for segment, first, last, speed in bands:
        t0, t1 = float(knots[first]), float(knots[last + 1])
        t = np.linspace(t0, t1, max(int(np.ceil((t1 - t0) * rate_hz)) + 1, 2))
        q = np.asarray(spline.evaluate(t, 0))
        qd = np.asarray(spline.evaluate(t, 1))
        v = tool_speed(task.robot, q, qd)
        out.append(ProcessRipple(int(segment), float(speed), float(v.min()), float(v.max()),
                                 float(np.max(np.abs(v / speed - 1.0))), t0, t1, float(rate_hz),
                                 float(np.max(np.abs(np.diff(v)))) if len(v) > 1 else 0.0))
    return out
