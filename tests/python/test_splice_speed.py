"""What makes a splice fast, held to the plan it must stay as good as: the lagrangian engine's
gap test (SqpOptions.gap_rel, splice's SPLICE_GAP) against its full convergence, splices
against the best of 10 perturbed starts, and the warm start from the running plan's own timing when the new path runs
along its knots (splice.shared_timing)."""

import numpy as np
import pytest

import timejerk as tj
from timejerk import _core
from timejerk.endstate import state_at
from timejerk.splice import SPLICE_GAP, shared_timing, splice, split_first

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)
LAGRANGIAN = _core.SqpAlgorithm.lagrangian


def _walk(rng, M, n, start=None, step=0.15):
    q = np.cumsum(rng.uniform(-step, step, (M, n)), axis=0)
    return q if start is None else q - q[0] + start


def _best_of_ten(task):
    base = np.asarray(task.uniform_dt)
    best = None
    for s in range(10):
        start = base * np.exp(np.random.default_rng(1000 + s).normal(0, 0.3, base.size))
        r = tj.optimize(task, "sqp", start=start, sqp=tj.SqpOptions(algorithm=LAGRANGIAN))
        if r.feasible and (best is None or r.fitness < best.fitness):
            best = r
    return best


def test_gap_rel_is_validated_by_name():
    task = _core.Task.from_joint_path(np.array([[0.0], [0.5], [0.2]]), vmax=1.0, amax=2.0)
    for bad in (-1e-3, 1.0, float("nan")):
        with pytest.raises(ValueError, match="gap_rel"):
            tj.optimize(task, "sqp", sqp=tj.SqpOptions(algorithm=LAGRANGIAN, gap_rel=bad))
    assert tj.SqpOptions().gap_rel == 0.0  # the default keeps ftol_rel's test alone


@pytest.mark.parametrize("M", [20, 200])
def test_the_gap_test_saves_evaluations_and_keeps_the_plan(M):
    # against the fully converged engine from the same start: every plan certified and within
    # 1e-3 of its fitness (measured: 2e-5 at 20 waypoints, 1e-4 at 200), fewer evaluations
    # in all (measured: 27-30 %)
    rng = np.random.default_rng(5)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    saved = total = 0
    for _ in range(6 if M == 20 else 2):
        at = rng.uniform(0.05, 0.95) * old.trajectory.duration
        state = state_at(old.trajectory, at)
        task = _core.Task.from_joint_path(_walk(rng, M, 6, state[0]), **LIMITS,
                                          start_velocity=state[1], start_acceleration=state[2],
                                          start_jerk=state[3])
        full = tj.optimize(task, "sqp", sqp=tj.SqpOptions(algorithm=LAGRANGIAN))
        fast = tj.optimize(task, "sqp", sqp=tj.SqpOptions(algorithm=LAGRANGIAN,
                                                          gap_rel=SPLICE_GAP))
        assert full.feasible and fast.feasible and fast.evaluations <= full.evaluations
        assert fast.fitness <= full.fitness * (1 + 1e-3)
        saved += full.evaluations - fast.evaluations
        total += full.evaluations
    assert saved >= 0.15 * total


def test_splices_stay_within_two_percent_of_ten_starts():
    rng = np.random.default_rng(6)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    for _ in range(8):
        at = rng.uniform(0.0, 1.0) * old.trajectory.duration
        new = splice(old, at=at, path=_walk(rng, 20, 6, state_at(old.trajectory, at)[0]))
        r = new.results[-1]
        assert new.within_limits
        assert r.total_time <= 1.02 * _best_of_ten(r.trajectory.task).total_time


def test_shared_timing_is_the_running_plans_own_from_the_splice_on():
    rng = np.random.default_rng(7)
    old = tj.retime(_walk(rng, 8, 3), **LIMITS, knots="waypoints").trajectory
    times, knots = np.asarray(old.spline.times), np.asarray(old.waypoints)
    at = 0.3 * times[2] + 0.7 * times[3]  # inside the knot interval [t_2, t_3]
    q = np.vstack([state_at(old, at)[0], knots[3:]])
    np.testing.assert_allclose(shared_timing(old, at, q),
                               np.r_[times[3] - at, np.diff(times)[3:]], rtol=0, atol=1e-15)
    moved = q.copy()
    moved[3] += 0.1  # the path leaves the running knots after its second interval
    assert shared_timing(old, at, moved).size == 2
    moved[1] += 0.1
    assert shared_timing(old, at, moved).size == 0  # not along the running plan
    # at a knot time: the next interval whole
    np.testing.assert_allclose(shared_timing(old, times[3], knots[3:]),
                               np.diff(times)[3:], rtol=0, atol=1e-15)


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9])
def test_a_splice_onto_the_running_path_is_no_worse_than_the_running_plan(fraction):
    # The running plan cut at `at` is the spline of its remaining knots from its state there
    # (one polynomial across the junction): the splice starts from it, so its certified
    # fitness is at most that of the running plan's remainder, and it is certified.
    rng = np.random.default_rng(8)
    old = tj.retime(_walk(rng, 12, 6), **LIMITS, knots="waypoints")
    tr = old.trajectory
    times, knots = np.asarray(tr.spline.times), np.asarray(tr.waypoints)
    at = times[1] + fraction * (times[2] - times[1])
    state = state_at(tr, at)
    path = np.vstack([state[0], knots[2:]])
    joined = splice(old, at=at, path=path)
    new = joined.results[-1]
    assert joined.within_limits
    # (the new task has 3 free knots in its first interval: the timing split as splice does)
    remainder = new.trajectory.task.objective.evaluate(split_first(shared_timing(tr, at, path), 3))
    assert remainder.feasible
    # (1e-9: the kept timing's intervals come back from its cumulative times)
    assert new.fitness <= remainder.fitness * (1 + 1e-9)
    # the remainder at the running plan's timing is the running curve itself
    spline = _core.JointSpline(path, shared_timing(tr, at, path), 7, start_state=state[1:])
    t = np.linspace(0.0, spline.duration, 50)
    for d in range(4):
        running = tr.spline.evaluate(np.minimum(t + at, tr.duration), d)
        np.testing.assert_allclose(spline.evaluate(t, d), running, rtol=0,
                                   atol=1e-8 * max(1.0, np.abs(running).max()))
    for d in range(4):
        before = tr.spline.evaluate([at], d)[0]
        after = new.trajectory.spline.evaluate([0.0], d)[0]
        assert np.abs(before - after).max() <= 1e-9 * max(1.0, np.abs(before).max())


def test_a_moved_goal_on_the_running_path_is_certified_and_within_two_percent():
    rng = np.random.default_rng(9)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    tr = old.trajectory
    times, knots = np.asarray(tr.spline.times), np.asarray(tr.waypoints)
    for k in range(3):
        at = rng.uniform(0.05, 0.95) * times[1]
        path = np.vstack([state_at(tr, at)[0], knots[1:]])
        path[-3:] += rng.uniform(-0.15, 0.15, (3, 6))
        assert shared_timing(tr, at, path).size == len(path) - 4
        joined = splice(old, at=at, path=path)
        new = joined.results[-1]
        assert joined.within_limits
        assert new.total_time <= 1.02 * _best_of_ten(new.trajectory.task).total_time


def test_the_moving_baseline_is_the_shortest_feasible_uniform_scale():
    # The moving Task's baseline (its scale bracketed by a walk from the rest scale) against a
    # scan of every quarter octave below it down to 2^-10 and a step of 1e-7 below: the
    # baseline certifies, nothing below it does.
    rng = np.random.default_rng(10)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    for _ in range(8):
        at = rng.uniform(0.0, 1.0) * old.trajectory.duration
        state = state_at(old.trajectory, at)
        task = _core.Task.from_joint_path(_walk(rng, 20, 6, state[0]), **LIMITS,
                                          start_velocity=state[1], start_acceleration=state[2],
                                          start_jerk=state[3])
        dt, objective = np.asarray(task.uniform_dt), task.objective
        assert objective.evaluate(dt).feasible
        assert not objective.evaluate(dt * (1 - 1e-7)).feasible
        for k in range(-40, 0):
            assert not objective.evaluate(dt * 2.0 ** (k / 4)).feasible


@pytest.mark.parametrize("M, count, bound", [(20, 6, 1.75), (200, 2, 1.35)])
def test_a_full_state_splice_costs_little_more_than_one_from_the_end_rows(M, count, bound):
    # The full running state (free knots 1..3 in the first interval) against the same path
    # from q, q', q'', q''' alone, both with the splice's engine: evaluations summed over the
    # splices (measured 1.56x at 20 waypoints and 1.13x at 200; 2.8x and 1.7x when the
    # engine started the free-knot intervals as the path's first interval split at 0.7, 0.8,
    # 0.9), and the full-state plan no longer than the end-row one by more than 1 %.
    rng = np.random.default_rng(9)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    sqp = tj.SqpOptions(algorithm=LAGRANGIAN, gap_rel=SPLICE_GAP)
    full = ends = 0
    for _ in range(count):
        at = rng.uniform(0.05, 0.95) * old.trajectory.duration
        state = state_at(old.trajectory, at)
        q = _walk(rng, M, 6, state[0])
        joined = splice(old, at=at, path=q)
        new = joined.results[-1]
        assert joined.within_limits and new.trajectory.task.start_higher is not None
        task = _core.Task.from_joint_path(q, **LIMITS, start_velocity=state[1],
                                          start_acceleration=state[2], start_jerk=state[3])
        rows = tj.optimize(task, "sqp", sqp=sqp)
        assert rows.feasible
        assert new.total_time <= 1.01 * rows.total_time
        full += new.sqp.evaluations
        ends += rows.sqp.evaluations
    assert full <= bound * ends


def test_the_engine_lays_the_free_knot_intervals_out_itself():
    # With a full start state the engine re-lays a start's first m + 1 intervals (the path's
    # first interval) as m short ones and the rest: two starts that split the same first
    # interval differently (dyadic fractions: the same sum to the bit) plan the same dt, bit
    # for bit; a start with another first interval does not.
    rng = np.random.default_rng(11)
    old = tj.retime(_walk(rng, 20, 6), **LIMITS, knots="waypoints")
    at = 0.4 * old.trajectory.duration
    joined = splice(old, at=at, path=_walk(rng, 12, 6, state_at(old.trajectory, at)[0]))
    task = joined.results[-1].trajectory.task
    dt = np.asarray(joined.results[-1].trajectory.dt)
    first, rest = dt[:4].sum(), dt[4:]
    sqp = tj.SqpOptions(algorithm=LAGRANGIAN, gap_rel=SPLICE_GAP)
    plans = [tj.optimize(task, "sqp", sqp=sqp, start=np.r_[np.array(f) * first, rest])
             for f in ((0.5, 0.25, 0.125, 0.125), (0.25, 0.25, 0.25, 0.25),
                       (0.5, 0.25, 0.125, 0.25))]
    assert all(p.feasible for p in plans)
    np.testing.assert_array_equal(np.asarray(plans[0].dt), np.asarray(plans[1].dt))
    assert not np.array_equal(np.asarray(plans[0].dt), np.asarray(plans[2].dt))
