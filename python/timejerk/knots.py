"""Knots apart from the user's waypoints: the knot layout of a joint path (beyond the paper).

A joint path's geometry is the user's polyline through the waypoints W (M, n) [rad]. The
trajectory passes through every waypoint, in order; the planner chooses the spline's knots:

- On a straight stretch between two rest knots, with every knot on the line and zero end
  derivatives, the interpolating spline is exactly q(t) = w + d s(t), s the scalar spline
  through the knots' line parameters (interpolation is linear in the data): it stays on the
  line. So each stretch is a rest-to-rest 1-DoF move along the line, with each joint's limits
  scaled onto it (``line_limits``). Its knots are placed where the stretch's time-optimal
  profile (the S-curve, or bang-bang without jmax) is at evenly spaced times, so that the knots
  crowd where the motion needs them; the user's waypoints on the stretch are knots too.
- A corner (a change of direction) is a rest knot at path tolerance 0: a C^1 curve through a
  corner of the polyline stays on it only if it stops there.
- At path tolerance > 0 a corner may be passed without stopping: two extra knots on the
  neighbouring segments, within the tolerance of the corner, confine the curve near it; the
  certified deviation (``timejerk.certify.deviation``) decides, and a corner whose neighbourhood
  leaves the tolerance stops after all.

``layout`` returns the KnotLayout: knots (K+1, n) [rad], the knots' baseline times (K+1,) [s],
the rest flags (K+1,) and the indices of the waypoints among the knots (the layout the optimiser
times, with flowing corners: the core's corner rounds, which timejerk.optimize runs on a
``Task.from_joint_path(knots="auto")`` task and timejerk.retime with it). ``rest_layout`` is the
layout with a rest at every corner whose times are already near each stretch's time optimum
(time alone): the rest knots make the stretches independent 1-DoF moves, each timed alone. It is the
core's (cpp/include/timejerk/task/knot_layout.hpp), as are the stretches, the line limits and
the 1-DoF optimum; ``Task.from_joint_path(knots="auto")`` builds its task on it.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from timejerk import _core

#: Intervals per straight rest-to-rest stretch of a sparse path in the layouts the optimiser
#: times (flowing corners, b > 0, torques): with them the SQP came within 2-5 % of a stretch's
#: time optimum (benchmarks/bench_knots.py); time alone at rest corners uses rest_layout. The
#: core's.
KNOTS_PER_STRETCH = _core.KNOTS_PER_STRETCH
#: Rounds of corner choice at path tolerance > 0 (the core's corner rounds, which
#: timejerk.optimize runs on a Task.from_joint_path(knots="auto") task; each plans once).
CORNER_ROUNDS = _core.CORNER_ROUNDS
#: Up to this many corners, time alone at rest corners is laid out by rest_layout, and a path
#: tolerance > 0 also plans the stop-at-every-corner layout and keeps it if it is better (a
#: dense path's corners at every waypoint would make it slow; the core's).
COMPARE_CORNERS = _core.REST_LAYOUT_CORNERS
#: The default path tolerance of a joint path [rad] (the core's, 0.01 rad: about 1 cm at 1 m
#: from the axis): corners are passed without stopping where the certified deviation stays
#: within it. 0 stops at every corner (the only way a smooth motion turns a corner exactly),
#: which a densely sampled curve, a corner at every waypoint, would pay for at every waypoint.
DEFAULT_PATH_TOLERANCE = _core.DEFAULT_PATH_TOLERANCE


class KnotLayout(NamedTuple):
    """A joint path's knots: knots (K+1, n) [rad], times (K+1,) [s] (a baseline timing, the
    time-optimal profile of each stretch), rest (K+1,) bools (True where the trajectory stops;
    the ends always), waypoint_indices (M,) ints (the knot index of every input waypoint)."""

    knots: np.ndarray
    times: np.ndarray
    rest: np.ndarray
    waypoint_indices: np.ndarray


def line_limits(direction: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
                jmax: np.ndarray | None) -> tuple[float, float, float | None]:
    """Limits of the line parameter s of q = w + direction s, s in [0, 1]: (v, a, j or None)
    [1/s, 1/s^2, 1/s^3], the largest with |direction_j| s^(r) within every joint's limit
    (min over the moving joints of limit_j / |direction_j|; the core's line_limits)."""
    return _core.line_limits(direction, vmax, amax, jmax)


def optimal_duration(distance: float, v: float, a: float, j: float | None) -> float:
    """The minimum rest-to-rest duration [s] of a 1-DoF move over `distance` under v, a and j
    (None: bang-bang in the acceleration, the limit of the S-curve as j grows)."""
    return _core.optimal_duration(distance, v, a, j)


def _stretches(W: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) waypoint indices of the maximal straight runs of segments that keep their
    direction (a reversal or a corner ends a run; the core's straight_stretches)."""
    return [tuple(pair) for pair in _core.straight_stretches(np.asarray(W, dtype=float))]


def layout(W: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray | None,
           knots_per_stretch: int = KNOTS_PER_STRETCH,
           flowing: set[int] | None = None,
           corner_offset: dict[int, float] | None = None) -> KnotLayout:
    """The knot layout of the polyline W (M, n) [rad] (no consecutive duplicates) under the
    joint limits (n,) [rad/s, rad/s^2, rad/s^3 or None] that the optimiser times (the core's
    stretch_layout).

    Every straight stretch gets `knots_per_stretch` intervals placed evenly in time along its
    time-optimal rest-to-rest profile (the waypoints on it are knots as well; a stretch of more
    waypoints than that keeps them as its knots). Corners are rest knots, except the waypoint
    indices in `flowing`: there the trajectory may pass without stopping, and knots at
    corner_offset[i] [rad] from corner i on both neighbouring segments (if that is less than a
    third of the gap to the next knot) confine it."""
    W = np.asarray(W, dtype=float)
    offset = None
    if corner_offset:
        offset = np.zeros(len(W))
        for i, value in corner_offset.items():
            if 0 <= i < len(W):
                offset[i] = value
    knots, times, rest, index = _core.stretch_layout(W, vmax, amax, jmax, knots_per_stretch,
                                                     sorted(flowing or ()), offset)
    return KnotLayout(knots, times, np.asarray(rest, dtype=bool), np.asarray(index, dtype=int))


def rest_layout(W: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray | None,
                degree: int = 7) -> KnotLayout:
    """The knot layout of the polyline W (M, n) [rad] (no consecutive duplicates) with a rest
    knot at every corner, each straight stretch timed alone (the core's rest_layout: the knots
    follow the stretch's smoothed S-curve, ~200 per stretch): rest knots make the stretches
    independent rest-to-rest splines, and on a stretch the spline is the line's 1-DoF spline
    with each joint's limits scaled onto the line, so the times (K+1,) [s] are already within
    the limits and near each stretch's time optimum (time alone). Measured on 1000 random
    moves (degree 7, no optimiser): 1.0028x the S-curve in median, at most 1.0057x; without
    jmax 1.0062x, at most 1.0076x (benchmarks/bench_knots.py)."""
    knots, times, rest, index = _core.rest_layout(W, vmax, amax, jmax, degree)
    return KnotLayout(knots, times, np.asarray(rest, dtype=bool), np.asarray(index, dtype=int))


def corners(W: np.ndarray) -> list[int]:
    """The interior waypoints of W (M, n) where the direction changes (rest knots at path
    tolerance 0)."""
    return [first for first, _ in _stretches(np.asarray(W, dtype=float))[1:]]


#: Path tolerance 0 holds up to this rounding [rad] (the core's, which
#: TrajectoryCheck.within_path_tolerance uses; the certificate's atol is 1e-12).
ON_POLYLINE = _core.PATH_TOLERANCE_ROUNDING
