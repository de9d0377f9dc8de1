"""Free motion from a moving state to one target at rest (beyond the paper): nothing but the
joint limits constrains the motion between them (``splice(..., path_tolerance=None)``).

The core computes it (``_core.free_motion``): per joint the jerk-limited time-optimal profile
(Ruckig's problem, each joint's own optimum; a faster joint arrives early and rests), smoothed
by a B-spline kernel that keeps every limit and makes the motion a spline of the task's degree
through its values at the returned knots, starting at the running state's derivatives exactly
(all of q..q^(k-1) when given them).
This module hands its knots and intervals to the splice, which certifies the spline.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from timejerk import _core

# Fraction of each limit the profiles use (room for the certificate's rounding).
FREE_MARGIN = _core.FreeMotionOptions().margin
# Kernel width / the slowest joint's duration.
FREE_SMOOTHING = _core.FreeMotionOptions().smoothing


class FreeLayout(NamedTuple):
    """knots (N + 1, n) [rad] from the start position to the target; dt (N,) [s]."""

    knots: np.ndarray
    dt: np.ndarray


def free_layout(state: np.ndarray, target: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
                jmax: np.ndarray | None, degree: int, margin: float = FREE_MARGIN,
                smoothing: float = FREE_SMOOTHING) -> FreeLayout:
    """The layout from state (4..7, n): q [rad], q' [rad/s], q'' [rad/s^2], q''' [rad/s^3]
    and optionally q^(4..6) [rad/s^r] (a splice's full running state: the motion then starts
    with every row given), to
    target (n,) [rad] at rest, under per-joint vmax, amax, jmax (None: no jerk limit) for a
    spline of `degree`; margin: the fraction of each limit the profiles use; smoothing: the
    kernel's width over the slowest joint's duration."""
    options = _core.FreeMotionOptions(smoothing=smoothing, margin=margin)
    motion = _core.free_motion(np.asarray(state, dtype=float), np.asarray(target, dtype=float),
                               vmax, amax, jmax, degree, options)
    return FreeLayout(np.asarray(motion.knots), np.diff(np.asarray(motion.times)))
