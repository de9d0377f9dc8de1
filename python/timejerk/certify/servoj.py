"""What a URScript servoj stream asks of UR's controller, certified (export_urscript's stream).

The stream is one ``servoj(q, t=period)`` per controller period h: the samples of
``Trajectory.sample(1 / h)``; ``servoj_certificate`` bounds what the controller's straight-line
reference between them asks (see ServojCertificate). The knots, the spline evaluation and the
certified deviation are the controller model's (``timejerk.certify.executed``).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from timejerk.certify.controller import Verdict, limits_of
from timejerk.certify.executed import (NS, Interpolation, evaluate_spline, knot_deviation,
                                       knots_at, spline_of)
from timejerk.errors import exceeds


@dataclasses.dataclass(frozen=True)
class ServojCertificate(Verdict):
    """What a URScript servoj stream (export_urscript: one ``servoj(q, t=period)`` per
    controller period h, the samples of ``Trajectory.sample(1 / h)``) asks of the controller.

    UR's controller takes each servoj target as the position to reach at the end of the current
    period (``t`` = h: the reference is the straight line from the previous target, "linear in
    joint-space"), then smooths that reference with its lookahead filter (``lookahead_time``,
    ``gain``; UR publishes no model of it, so it is not certified here). The reference itself is
    exact: its velocity is constant per period, so its acceleration is a train of impulses and
    what the controller sees are the divided differences of the samples. For samples of a smooth
    q these lie within the range of q', q'', q''' (mean value theorem): ``max_velocity``,
    ``max_acceleration``, ``max_jerk`` (n,) are the stream's exact first, second and third
    differences over h, h^2, h^3. Costs: ``max_deviation`` (n,) [rad], the certified distance
    of the straight-line reference from our trajectory (<= h^2 / 8 max |q''|), and
    ``end_delay`` [s]: the last, shorter step is still played over a whole period, so the
    stream ends up to one period after our duration."""

    period: float
    samples: int
    max_velocity: np.ndarray
    max_acceleration: np.ndarray
    max_jerk: np.ndarray
    max_deviation: np.ndarray
    end_delay: float
    violations: list[str]

    def summary(self) -> str:
        """One line for a report."""
        state = self.verdict()
        return (f"servoj ({self.samples} targets every {self.period * 1e3:g} ms): straight-line "
                f"reference deviates {self.max_deviation.max():.3g} rad, ends "
                f"{self.end_delay * 1e3:.3g} ms late, {state}")


def servoj_certificate(x: Any, period: float, vmax=None, amax=None, jmax=None
                       ) -> ServojCertificate:
    """Certificate of the servoj stream of x at the controller period [s] (0.008 CB-series,
    0.002 e-series), against vmax, amax, jmax (default: the task's)."""
    spline, trajectory = spline_of(x)
    if not (isinstance(period, (int, float)) and math.isfinite(period) and 0 < period <= 0.1):
        raise ValueError(f"period must be in (0, 0.1] s, got {period!r}")
    n = spline.dof
    vmax, amax, jmax = limits_of(trajectory, vmax, amax, jmax, n)
    samples = (trajectory.sample(1.0 / period) if trajectory is not None else None)
    q = samples.q if samples is not None else evaluate_spline(
        spline, np.append(np.arange(0, spline.duration, period), spline.duration), 0)
    count = len(q)
    diffs = [np.diff(q, k, axis=0) / period**k for k in (1, 2, 3)]
    peaks = [np.abs(d).max(axis=0) if len(d) else np.zeros(n) for d in diffs]
    # the straight-line reference between the samples at their planned times, vs ours
    t = samples.t if samples is not None else np.append(
        np.arange(0, spline.duration, period), spline.duration)
    t_ns = np.round(t * NS).astype(np.int64)
    t_ns = np.unique(np.append(t_ns[t_ns < math.ceil(spline.duration * NS)],
                               math.ceil(spline.duration * NS)))
    line = knots_at(spline, t_ns)
    deviation = knot_deviation(spline, line, Interpolation.linear).max(axis=0)
    end_delay = max(0.0, (count - 1) * period - spline.duration)
    found = []
    for quantity, peak, lim in (("velocity", peaks[0], vmax), ("acceleration", peaks[1], amax),
                                ("jerk", peaks[2], jmax)):
        found += exceeds(quantity, peak, lim, what=" servoj")
    return ServojCertificate(float(period), count, peaks[0], peaks[1], peaks[2], deviation,
                             end_delay, found)
