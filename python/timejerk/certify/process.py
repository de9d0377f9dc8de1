"""The tool speed on the process segments (``Line``/``Arc`` ``speed=``), measured.

The planner holds the flange speed |J_v(q) q'| within the band (1 +- 0.008) v on every interval
that covers a process segment (sampled rows, ``tool_samples`` per interval, peaks and minima
located); the 1 % promised is then measured here on dense samples (10 kHz by default) of the
same intervals. It is a measurement, not a certificate: ``step`` is the largest change of the
speed between neighbouring samples in the window, so an excursion the samples miss is of that
order (5e-6 m/s at 10 kHz on Task.paper() at 0.08 m/s, against the 1.6e-4 m/s (0.2 %)
the band leaves).

``stream_ripple`` measures the same for a servoj stream (export_urscript: the samples at the
controller period h): the tool's speed per period, |FK(q_k+1) - FK(q_k)| / h, on the periods
that lie in a band's window.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from timejerk import _core

__all__ = ["ProcessRipple", "process_ripple", "stream_ripple", "tool_speed"]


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


def stream_ripple(trajectory: _core.Trajectory, period: float) -> list[ProcessRipple]:
    """One ProcessRipple per process band for the servoj stream at `period` [s] (the samples of
    ``trajectory.sample(1 / period)``, as export_urscript writes them): the tool speed per
    period, the chord |FK(q_k+1) - FK(q_k)| / period [m/s], over the periods within the band's
    window; rate_hz = 1 / period, step the largest change between neighbouring periods."""
    if not (np.isfinite(period) and 0 < period <= 0.1):
        raise ValueError(f"period must be in (0, 0.1] s, got {period!r}")
    task = trajectory.task
    bands = task.process_bands
    if not bands:
        return []
    samples = trajectory.sample(1.0 / period)
    t = np.asarray(samples.t)
    p = np.array([task.robot.fk(q)[:3, 3] for q in samples.q])
    chord = np.linalg.norm(np.diff(p, axis=0), axis=1) / period  # over [t_k, t_k+1]
    knots = trajectory.times
    out = []
    for segment, first, last, speed in bands:
        t0, t1 = float(knots[first]), float(knots[last + 1])
        inside = (t[:-1] >= t0) & (t[1:] <= t1)
        v = chord[inside]
        if not len(v):
            continue
        out.append(ProcessRipple(int(segment), float(speed), float(v.min()), float(v.max()),
                                 float(np.max(np.abs(v / speed - 1.0))), t0, t1, 1.0 / period,
                                 float(np.max(np.abs(np.diff(v)))) if len(v) > 1 else 0.0))
    return out
