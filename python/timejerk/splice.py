"""Replanning while moving: splice a new plan into a running trajectory, and chain plans that
meet at speed.

``splice(result, at=t, path=q_new)`` plans the new path from the running trajectory's exact
state at t (position, velocity, acceleration and, at degree 7, jerk: the new spline's boundary
rows), and returns the ``JoinedTrajectory``: the old trajectory on [0, t], then the new one.
The new spline also takes the running plan's derivatives m+1..2m there (degree k = 2m+1:
Task.start_higher, its knots 1..m then free knots, solved rather than interpolated), so the
junction is C^(k-1): q to q^(6) at degree 7, q to q^(4) at degree 5, q to q'' at degree 3
(the new spline's first segment is kept in Taylor form at the junction, so every order
matches the running state to rounding, tests/python/test_splice_junction.py). A path splice,
and a joint-space task, insert those m knots into its first interval; a Cartesian task's first
m samples become them; a free motion (path_tolerance=None) starts from the full state too,
but for one with torque limits (C^m).
Where no plan within the limits starts with the full state, the splice keeps q..q^(m) (C^m).
``chain([a, b, ...])`` joins plans whose end and start states match.

The joined trajectory is certified part by part: each part's certified maxima (its own spline,
over its whole duration, so an upper bound over the piece used) against its task's limits.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from timejerk import _core
from timejerk.endstate import QUANTITIES, check_end_states, limits_of, require_within, state_at
from timejerk.errors import BoundaryStateError
from timejerk.freemotion import FREE_MARGIN, FREE_SMOOTHING, free_layout
from timejerk.io.joint_path import JointPath
from timejerk.planning import optimize
from timejerk.retime import (DEFAULT_METHOD, TORQUE_KEYS, check_position_limits, joint_task,
                             retime)

# [rad] how far a new path's first waypoint may be from the running position and still be
# taken as that position (it is replaced by it); farther, the running position is prepended.
SAME_POSITION = 1e-9
# Relative mismatch of two chained states (per quantity, against its limit) taken as equal.
CHAIN_TOLERANCE = 1e-9
# Layouts tried for a free motion, each with the room its predecessor's certified peaks asked.
FREE_ATTEMPTS = 6
# A certified peak above this multiple of its limit re-lays the free motion with another
# kernel width (in the first half of the attempts), a smaller one with a smaller margin.
FREE_REKNOT = 1.002
# SqpOptions.gap_rel of a splice's lagrangian engine: its polish ends at a settled subproblem
# whose end certifies within 1e-4 of its own fitness (bench_splice.py: 27-30 % fewer
# evaluations than full convergence, within 1e-4 of its fitness). (A stall test on the best
# certified fitness, tried before, ended 4 of 1000 random splices 1-37 % long: two subproblems
# in a row may certify nothing before later ones do; this test asks the end itself to certify.)
SPLICE_GAP = 1e-4
# The options with which a splice onto the running plan's own knots starts from its timing
# (every other retime option plans from the task's baseline, as retime does).
WARM_OPTIONS = frozenset({"a", "b", "vmax", "amax", "jmax", "sqp", "method"})


class Part(NamedTuple):
    """A piece of a joined trajectory: `trajectory` on its own times [start, stop] [s], shown
    from `offset` [s] on the joined time axis."""

    trajectory: Any
    start: float
    stop: float
    offset: float


class Samples(NamedTuple):
    """A joined trajectory sampled: t (m,) [s], q, qd, qdd, qddd (m, n)."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    qddd: np.ndarray


class JoinedTrajectory:
    """Trajectories played one after the other (see the module). results: the plans joined
    (for a splice, the running one and the new one)."""

    def __init__(self, parts: Sequence[Part], results: Sequence[Any]):
        self.parts = tuple(parts)
        self.results = tuple(results)

    @property
    def duration(self) -> float:
        """T [s] of the whole."""
        last = self.parts[-1]
        return last.offset + last.stop - last.start

    @property
    def junctions(self) -> np.ndarray:
        """(len(parts) - 1,) the joined times where one part hands over to the next [s]."""
        return np.array([p.offset for p in self.parts[1:]])

    def evaluate(self, t: Any, derivative: int = 0) -> np.ndarray:
        """d^derivative q / dt^derivative at the joined times t (m,) in [0, T]: (m, n). At a
        junction the later part is used."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if not np.all((t >= 0) & (t <= self.duration * (1 + 1e-15))):
            raise ValueError(f"t must be in [0, T = {self.duration!r}]")
        out = np.empty((t.size, self.parts[0].trajectory.task.dof))
        which = np.searchsorted(self.junctions, t, side="right")
        for i, part in enumerate(self.parts):
            mask = which == i
            if mask.any():
                local = np.clip(t[mask] - part.offset + part.start, part.start, part.stop)
                out[mask] = part.trajectory.spline.evaluate(local, derivative)
        return out

    def sample(self, rate: float) -> Samples:
        """Samples at k / rate and at T [s] (rate > 0 [Hz])."""
        if not rate > 0:
            raise ValueError(f"rate must be > 0 [Hz], got {rate!r}")
        t = np.arange(0.0, self.duration, 1.0 / rate)
        t = np.append(t[t < self.duration - 1e-6 / rate], self.duration)
        return Samples(t, *(self.evaluate(t, d) for d in range(4)))

    def max_abs(self, derivative: int) -> np.ndarray:
        """(n,) certified upper bounds of |q^(derivative)| (1..3) over the whole: per part its
        spline's certified maximum (over the part's whole spline)."""
        return np.max([p.trajectory.spline.max_abs(derivative) for p in self.parts], axis=0)

    @property
    def within_limits(self) -> bool:
        """Every plan joined is feasible: the objective's certified verdict over its whole
        spline (which decides a maximum straddling its limit by refining, where max_abs
        keeps its 1e-6 relative tolerance), so over the piece of it played too."""
        return all(feasible(r) for r in self.results)


def feasible(x: Any) -> bool:
    """The certified verdict of a Result, or of a Trajectory (its task's objective at its dt)."""
    if isinstance(x, _core.Result):
        return bool(x.feasible)
    return bool(x.task.objective.evaluate(x.dt).feasible)


def _new_start(old_task: Any, state: np.ndarray) -> dict[str, Any]:
    degree = old_task.degree
    start = {"start_velocity": state[1]}
    if degree >= 5:
        start["start_acceleration"] = state[2]
    if degree == 7:
        start["start_jerk"] = state[3]
    return start


def higher_state(trajectory: Any, t: float) -> np.ndarray:
    """(m, n) the derivatives m+1..2m of `trajectory` (degree 2m+1) at time t [rad/s^r], from
    its spline's pieces: with state_at's four rows the full state a C^(k-1) splice continues."""
    m = (trajectory.task.degree - 1) // 2
    times = np.array([float(t)])
    return np.vstack([trajectory.spline.evaluate(times, d)[0] for d in range(m + 1, 2 * m + 1)])


# Where with_free_knots puts the free knots in the first interval (fractions of it): the
# first sub-interval long, the rest short, next to the first waypoint. (The junction is exact
# whatever its length, the first segment held in Taylor form; its remainder, and so the
# continuity at knot 1, keeps ~eps |dq| k! / h^k, h that sub-interval.)
FREE_FRACTIONS = {1: (0.75,), 2: (0.7, 0.85), 3: (0.7, 0.8, 0.9)}


def with_free_knots(q: np.ndarray, m: int) -> np.ndarray:
    """q (M, n) with m knots inserted between its first two rows (at FREE_FRACTIONS): the
    free knots of a full start state (Task.start_higher), a first guess of their positions,
    which the spline solves and does not pass through."""
    inner = [q[0] + (q[1] - q[0]) * f for f in FREE_FRACTIONS.get(m, ())]
    return np.vstack([q[:1], *inner, q[1:]]) if inner else q


def split_first(dt: np.ndarray, m: int) -> np.ndarray:
    """dt (k,) with its first interval split as with_free_knots splits it."""
    if dt.size == 0 or m == 0:
        return dt
    edges = np.r_[0.0, FREE_FRACTIONS[m], 1.0]
    return np.r_[np.diff(edges) * dt[0], dt[1:]]


def splice(result: Any, at: float, path: Any = None, task: Any = None,
           method: str | None = None, **options: Any) -> JoinedTrajectory:
    """The running plan `result` (a Result, or a Trajectory such as load_trajectory_json
    returns) up to time `at` [s], then a new plan from its exact state there.

    path: the new joint path (M, n) [rad] from the running position on (its first row is that
    position when within SAME_POSITION, else the position is prepended), planned by
    timejerk.retime with the running task's limits (its torque limits and dynamics too),
    weights, degree and robot, one spline interval per waypoint pair (knots="auto" with a
    path_tolerance certifies the deviation from the new polyline, which a motion across it
    rarely keeps) and the O(N) lagrangian engine (without torque limits); **options go to
    retime (knots, path_tolerance, sqp, ...). Where the path runs along the running plan's own
    knots (shared_timing) and options set at most a, b, the limits and sqp, the plan starts
    from the running plan's timing there; along all of them under the running limits and
    weights that timing is the plan (method "uniform").
    path_tolerance=None: no path, one target at rest (path (n,), or (M, n) whose last row is
    the target): nothing but the limits constrains the motion; the new spline is the limits'
    time-optimal free motion (the core's free_motion, timejerk.freemotion), its knot times
    then optimised when the objective weights jerk (b > 0).
    task: instead, a Task (joint or Cartesian)
    whose first waypoint is the running position; it is planned with its own limits from the
    running state. Raises BoundaryStateError when the state at `at` is beyond the new limits or
    cannot be followed along the new path within them.
    """
    if (path is None) == (task is None):
        raise ValueError("splice needs exactly one of path= or task=")
    old = result.trajectory if isinstance(result, _core.Result) else result
    at = float(at)
    if not 0.0 <= at <= old.duration:
        raise ValueError(f"at must be in [0, T = {old.duration!r}] s, got {at!r}")
    state = state_at(old, at)
    start = _new_start(old.task, state)
    m = (old.task.degree - 1) // 2
    # the rest of the running state, q^(m+1..2m): the new spline starts with all of q..q^(k-1)
    # (its knots 1..m free), so that the junction is C^(k-1)
    full = dict(start, start_higher=higher_state(old, at))
    free = "path_tolerance" in options and options["path_tolerance"] is None
    if free and path is not None:
        options.pop("path_tolerance")
        path = np.atleast_2d(np.asarray(path, dtype=float))[-1:]
    if path is not None:
        q = np.asarray(path, dtype=float)
        if q.ndim != 2 or q.shape[1] != old.task.dof:
            raise ValueError(f"path must be (M, {old.task.dof}) [rad], got shape {q.shape}")
        if np.max(np.abs(q[0] - state[0])) <= SAME_POSITION:
            q = np.vstack([state[0], q[1:]])
        else:
            q = np.vstack([state[0], q])
        t = old.task
        kwargs = dict(joint_names=list(t.joint_names), vmax=t.vmax, amax=t.amax, jmax=t.jmax,
                      a=t.a, b=t.b, degree=t.degree, **running_dynamics(t))
        if method is not None:
            kwargs["method"] = method
        kwargs["knots"] = "waypoints"  # the new path is rarely along the running motion
        if "sqp" not in options and t.torque_max is None:
            # the O(N) engine, measured in bench_splice.py: on 30 splices onto 20 waypoints it
            # found every best fitness where SLSQP (25 % faster) ended 18 % worse on one, and
            # from 200 waypoints on it is 10 to 40 times faster than the NLopt engines
            kwargs["sqp"] = _core.SqpOptions(algorithm=_core.SqpAlgorithm.lagrangian,
                                             gap_rel=SPLICE_GAP)
        kwargs.update(options)
        shared = shared_timing(old, at, q)
        if free and t.torque_max is None:
            # the free motion from the full running state (the core smooths it from all of
            # q..q^(k-1)); the end rows only when no plan within the limits starts with it
            new = _full_or_not(lambda: _free(q[-1], _full_rows(state, full), t.robot, kwargs,
                                             full),
                               lambda: _free(q[-1], state, t.robot, kwargs, start))
        elif free:
            # (with torque limits the dt optimiser times the free motion's ~1e-5 s knots, and
            # from the full state it has been seen to leave the interval box: the end rows, C^m)
            new = _free(q[-1], state, t.robot, kwargs, start)
        elif kwargs["knots"] != "waypoints":
            # (a layout of the core's own knots has no free knots to give: C^m at the junction)
            new = retime(q, t.robot, **kwargs, **start)
        elif shared.size and set(options) <= WARM_OPTIONS and t.torque_max is None:
            new = _full_or_not(
                lambda: _warm(with_free_knots(q, m), t.robot, kwargs, full,
                              split_first(shared, m), t),
                lambda: _warm(q, t.robot, kwargs, start, shared, t),
                lambda dt: _warm(with_free_knots(q, m), t.robot, kwargs, full,
                                 split_first(dt, m), t))
        else:
            new = _full_or_not(lambda: retime(with_free_knots(q, m), t.robot, **kwargs, **full),
                               lambda: retime(q, t.robot, **kwargs, **start),
                               lambda dt: _warm(with_free_knots(q, m), t.robot, kwargs, full,
                                                split_first(dt, m), t))
    else:
        first = np.asarray(task.waypoints)[0]
        if np.max(np.abs(first - state[0])) > 1e-6:
            raise ValueError(f"task must start at the running position {state[0].tolist()} "
                             f"[rad], its first waypoint is {first.tolist()}")
        # a Cartesian task's first m samples become the free knots, given enough of them; a
        # joint-space task's rows are the user's waypoints: m knots are inserted into its first
        # interval instead (Task.with_start_knots, as a path splice does)
        joint = task.path is None and task.knots == "waypoints" and m > 0
        enough = joint or (task.path is not None and (task.tolerance is not None or
                                                      task.intervals >= m + 1))

        def plan(state_rows: dict[str, Any], base: Any = task) -> Any:
            moving = base.replace(**state_rows)
            check_end_states(moving)
            return require_within(optimize(moving, method, **options))
        spliced = task.with_start_knots(list(FREE_FRACTIONS[m])) if joint else task
        new = (_full_or_not(lambda: plan(full, spliced), lambda: plan(start)) if enough
               else plan(start))
    return JoinedTrajectory([Part(old, 0.0, at, 0.0),
                             Part(new.trajectory, 0.0, new.trajectory.duration, at)],
                            [result, new])


def _full_or_not(full: Any, ends: Any, warm: Any = None) -> Any:
    """full(): the plan from the full running state (C^(k-1) at the junction); when no plan
    within the limits starts with it (its free knots bend the first interval too hard), ends():
    the plan from the end rows only (C^m), as a splice planned before the full state; given
    `warm`, the full state is first tried once more from that plan's timing, warm(dt): the
    optimiser's own start can miss a full-state plan that the end-row plan's timing leads to
    (one of 150 seeded splices onto 3-waypoint paths at degree 7, tests/python/
    test_splice_junction.py)."""
    try:
        return full()
    except BoundaryStateError:
        planned = ends()
    if warm is not None:
        try:
            return warm(np.diff(np.asarray(planned.trajectory.spline.times)))
        except BoundaryStateError:
            pass
    return planned


def running_dynamics(task: Any) -> dict[str, Any]:
    """The torque limits of the running `task` and the dynamics they were planned with (payload,
    gravity, friction; retime's keywords, so the samples per interval are retime's default):
    a splice keeps them, as it keeps v/a/j; {} when the running plan has none."""
    if task.torque_max is None:
        return {}
    settings = {key: getattr(task, key) for key in TORQUE_KEYS if key != "torque_samples"}
    return {key: value for key, value in settings.items() if value is not None}


def shared_timing(old: Any, at: float, q: np.ndarray) -> np.ndarray:
    """(k,) [s] the running trajectory `old`'s interval lengths for the first k intervals of the
    new path q (q[0] its position at `at`) that run along its own knots: the rest of the knot
    interval holding `at`, then the intervals after it, while q's rows are old's next knots
    (within SAME_POSITION). k = 0 when q[1] is not old's next knot. A replan usually keeps the
    path ahead (a new goal further on, new limits): there the running plan's timing, cut at
    `at`, is the plan's own, and the new spline from the running state with it is the old one
    (one polynomial across the junction)."""
    times = np.asarray(old.spline.times)
    knots = np.asarray(old.waypoints)
    i = int(np.searchsorted(times, at, side="right"))
    out: list[float] = []
    while (len(out) < len(q) - 1 and i < len(knots)
           and np.max(np.abs(q[len(out) + 1] - knots[i])) <= SAME_POSITION):
        out.append(times[i] - (at if not out else times[i - 1]))
        i += 1
    return np.array(out)


def _same_limits(kwargs: dict[str, Any], running: Any) -> bool:
    """Whether the task settings `kwargs` (vmax, amax, jmax, a, b, degree) are the running
    task's."""
    for key in ("vmax", "amax", "jmax", "a", "b", "degree"):
        mine, theirs = kwargs.get(key), getattr(running, key)
        if (mine is None) != (theirs is None):
            return False
        if mine is not None and not np.array_equal(
                np.broadcast_to(np.asarray(mine, dtype=float), np.shape(theirs)),
                np.asarray(theirs, dtype=float)):
            return False
    return True


def _kept(timed: Any, shared: np.ndarray) -> Any:
    """The Result of method "uniform" on `timed` (the new task with the running plan's timing
    `shared` as its baseline) when it is certified within the limits at exactly that timing,
    else None."""
    result = optimize(timed, "uniform")
    dt = np.asarray(result.trajectory.dt)
    if not (result.feasible and dt.shape == shared.shape
            and np.allclose(dt, shared, rtol=1e-12, atol=0)):
        return None  # (a baseline interval below its floor, 1e-3 of the mean: not the timing)
    return result


def _warm(q: np.ndarray, robot: Any, kwargs: dict[str, Any], start: dict[str, Any],
          shared: np.ndarray, running: Any) -> Any:
    """The plan of q from the running state, started from the running plan's timing on its
    first shared.size intervals (shared_timing) and, at its pace, the task's baseline after
    them. When every interval is shared and the limits and weights are the running plan's,
    that timing itself is the plan (one certified evaluation, no optimiser): the running plan
    cut at the splice is optimal for what remains of it but for the derivatives beyond the
    spline's start rows, which the polish measured to gain at most 0.7 % on (bench_splice.py)."""
    kwargs = dict(kwargs)
    method = kwargs.pop("method", DEFAULT_METHOD)
    sqp = kwargs.pop("sqp", None)
    kwargs.pop("knots")
    if shared.size == len(q) - 1 and _same_limits(kwargs, running):
        # (the task at that timing only: its given duration spares the baseline's scan)
        times = np.r_[0.0, np.cumsum(shared)]
        timed = joint_task(JointPath(q, None, times, np.arange(len(q))), robot,
                           knots="waypoints", duration=float(times[-1]), **kwargs,
                           **start).task
        kept = _kept(timed, shared)
        if kept is not None:
            check_position_limits(kept)
            return kept
    task = joint_task(q, robot, knots="waypoints", use_times=False, **kwargs, **start).task
    dt = np.array(task.uniform_dt)
    # the intervals after the shared ones at the running plan's pace (the baseline's own pace
    # is the slowest uniform scale's, often several times slower)
    dt[shared.size:] *= shared.sum() / dt[:shared.size].sum()
    dt[:shared.size] = shared
    optimizer: dict[str, Any] = {"start": dt}
    if sqp is not None:
        # the box (in the baseline's longest interval) must hold the start's shortest, the rest
        # of the running interval, which may be short: else it is clamped off the old timing
        sqp = _core.SqpOptions(**{f: getattr(sqp, f) for f in SQP_FIELDS})
        reference = float(np.max(task.uniform_dt))  # the planner's box reference
        sqp.box_lo = min(sqp.box_lo, 0.5 * float(dt.min()) / reference)
        sqp.box_hi = max(sqp.box_hi, 2.0 * float(dt.max()) / reference)
        optimizer["sqp"] = sqp
    result = require_within(optimize(task, method, **optimizer))
    check_position_limits(result)
    return result


SQP_FIELDS = ("algorithm", "reference_interval", "box_lo", "box_hi", "ftol_rel", "xtol_rel",
              "gap_rel", "max_evaluations", "max_time", "margin", "gradient_fraction",
              "per_joint")


def usage(evaluation: Any, task: Any) -> float:
    """The largest certified max / limit over the joints and the limited quantities."""
    pairs = [(evaluation.max_velocity, task.vmax), (evaluation.max_acceleration, task.amax)]
    if task.jmax is not None:
        pairs.append((evaluation.max_jerk, task.jmax))
    return float(max(np.max(np.asarray(m) / np.asarray(lim)) for m, lim in pairs))


def _free(target: np.ndarray, state: np.ndarray, robot: Any, kwargs: dict[str, Any],
          start: dict[str, Any]) -> Any:
    """The plan from state (4, n) to target (n,) [rad] at rest with no path between: the knots
    of the limits' free motion, their times from its layout on (the dt optimiser's start)."""
    kwargs = dict(kwargs)
    method, sqp = kwargs.pop("method", "sqp"), kwargs.pop("sqp", None)
    kwargs.pop("knots")
    names = kwargs.pop("joint_names")
    task_args = {k: kwargs.pop(k) for k in ("vmax", "amax", "jmax", "a", "b", "degree",
                                            *TORQUE_KEYS) if k in kwargs}
    margin, smoothing = FREE_MARGIN, FREE_SMOOTHING
    for attempt in range(FREE_ATTEMPTS):
        lay = free_layout(state, target, task_args["vmax"], task_args["amax"],
                          task_args["jmax"], task_args["degree"], margin=margin,
                          smoothing=smoothing)
        times = np.r_[0.0, np.cumsum(lay.dt)]  # the task's baseline is the layout's dt
        task = _core.Task.from_joint_path(lay.knots, robot, names, float(times[-1]), times,
                                          **task_args, **start)
        check_end_states(task)
        peak = usage(task.objective.evaluate(lay.dt), task)
        if peak <= 1.0:
            break  # the optimiser starts within the limits (certified)
        if peak > FREE_REKNOT and attempt < FREE_ATTEMPTS // 2:
            # knots so close that the task merged them (the spline misses a breakpoint):
            # another kernel width moves the breakpoints apart
            smoothing *= 1.37
        else:
            margin *= 0.9999 / peak  # the spline's rounding: a little more room
    # the layout itself (its dt is the task's baseline): the limits' time-optimal motion; with
    # jerk in the objective (b > 0) or torque limits (which the layout does not know) also the
    # dt optimiser from it (its box in multiples of that dt), the better certified one
    runs = [optimize(task, "uniform")]
    if task_args["b"] > 0 or task.torque_max is not None:
        runs.append(optimize(task, method, sqp=sqp, **kwargs))
    result = require_within(min(runs, key=lambda r: (not r.feasible, r.fitness)))
    check_position_limits(result)
    return result


def _full_rows(state: np.ndarray, full: dict[str, Any]) -> np.ndarray:
    """(max(k, 4), n) q..q^(k-1) at the junction [rad/s^r]: state_at's rows q..q^(m) and
    full's start_higher (q^(m+1..2m)), for the free motion of a degree k = 2m+1 >= 5; at
    degree 3 the four rows of state."""
    higher = np.asarray(full["start_higher"])
    m = higher.shape[0]
    return state if 2 * m + 1 < 4 else np.vstack([state[:m + 1], higher])


def _end(result: Any) -> tuple[np.ndarray, np.ndarray]:
    trajectory = result.trajectory
    return np.asarray(trajectory.waypoints)[-1], np.asarray(trajectory.task.end_state)


def chain(results: Sequence[Any]) -> JoinedTrajectory:
    """The plans played one after the other. Each must start where the one before ends: the
    same position and the same end/start state (velocity, acceleration, jerk; within
    CHAIN_TOLERANCE of the limits), else ValueError naming the pair and the joint."""
    results = list(results)
    if not results:
        raise ValueError("chain needs at least one result")
    parts, offset = [], 0.0
    for i, r in enumerate(results):
        if i > 0:
            q_end, end_state = _end(results[i - 1])
            q_start = np.asarray(r.trajectory.waypoints)[0]
            start_state = np.asarray(r.trajectory.task.start_state)
            scale = [1.0] + [1.0 if lim is None else lim for lim in
                             limits_of(r.trajectory.task)]
            gaps = np.vstack([q_start - q_end, start_state - end_state]) / \
                np.vstack([np.broadcast_to(s, q_start.shape) for s in scale])
            row, joint = np.unravel_index(np.argmax(np.abs(gaps)), gaps.shape)
            if abs(gaps[row, joint]) > CHAIN_TOLERANCE:
                what = ("position",) + QUANTITIES
                raise ValueError(f"results[{i}] does not start where results[{i - 1}] ends: "
                                 f"joint {joint + 1} {what[row]} differs by "
                                 f"{abs(gaps[row, joint] * np.atleast_1d(scale[row]).max()):.3g}")
        T = r.trajectory.duration
        parts.append(Part(r.trajectory, 0.0, T, offset))
        offset += T
    return JoinedTrajectory(parts, results)
