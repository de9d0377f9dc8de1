"""Corner rounding from the factory: Task.from_joint_path(knots="auto", path_tolerance > 0)
planned by timejerk.optimize passes corners without stopping, within the certified tolerance;
retime is that task and that plan. References: the tolerance-0 plan (a stop at every corner),
the certified deviation against 20 kHz samples of the distance from the polyline, 20 kHz
samples of the limits."""

import numpy as np
import pytest

import timejerk as tj
from timejerk import knots as kn

# corners, a reversal and a collinear waypoint (row 1)
W = np.array([[0.0, 0.0, 0.0], [0.8, 0.2, -0.3], [1.2, 0.3, -0.45], [1.2, 1.0, 0.1],
              [0.2, 0.4, 0.4], [0.9, 0.5, 0.4], [0.1, 0.5, 0.4]])
LIMITS = dict(vmax=np.array([1.5, 1.0, 2.0]), amax=np.array([4.0, 3.0, 5.0]),
              jmax=np.array([40.0, 30.0, 60.0]))
TIME_ALONE = dict(a=1.0, b=0.0)
RATE = 20_000.0


def sampled_deviation(trajectory, W):
    """(M-1,) the largest distance [rad] of 20 kHz samples from each polyline segment, each
    sample against the segment of its waypoint interval (independent of the certificate)."""
    task = trajectory.task
    t_way = trajectory.times[np.asarray(task.waypoint_indices)]
    s = trajectory.sample(RATE)
    out = np.zeros(len(W) - 1)
    for i in range(len(W) - 1):
        q = s.q[(s.t >= t_way[i]) & (s.t <= t_way[i + 1])]
        d = W[i + 1] - W[i]
        u = np.clip((q - W[i]) @ d / (d @ d), 0.0, 1.0)
        out[i] = np.linalg.norm(q - (W[i] + u[:, None] * d), axis=1).max()
    return out


def plan(tolerance, **weights):
    task = tj.Task.from_joint_path(W, knots="auto", path_tolerance=tolerance,
                                   **{**TIME_ALONE, **weights}, **LIMITS)
    return task, tj.optimize(task, "sqp")


@pytest.mark.parametrize("tolerance", [0.004, 0.01, 0.05])
def test_task_rounds_corners_within_the_certified_tolerance(tolerance):
    task, result = plan(tolerance)
    assert task.flowing_corners is None  # chosen by the plan, not by the task
    assert task.corners == [2, 3, 4, 5]
    _, stop = plan(0.0)
    assert stop.trajectory.task.flowing_corners == []
    assert result.feasible
    # strictly faster: corners flow (0.994x at 0.004 rad, 0.948x at 0.01 and 0.05)
    assert result.total_time < (0.995 if tolerance < 0.01 else 0.96) * stop.total_time
    traj = result.trajectory
    assert traj.task.flowing_corners and set(traj.task.flowing_corners) <= set(task.corners)
    assert len(traj.task.corner_offsets) == len(W)
    at = traj.spline.evaluate(traj.times[np.asarray(traj.task.waypoint_indices)])
    assert np.abs(at - W).max() <= 1e-9  # every waypoint, in order
    checked = traj.check(1000.0)
    assert checked.within_limits and checked.within_path_tolerance
    assert checked.max_joint_deviation <= tolerance
    certified = tj.path_deviation(traj.spline, traj.task.waypoint_indices).per_segment
    sampled = sampled_deviation(traj, W)
    assert np.all(sampled <= certified + 1e-12)  # never below the samples
    assert sampled.max() > 0.2 * certified.max()  # and not a vacuous bound
    s = traj.sample(RATE)
    for samples, limit in ((s.qd, LIMITS["vmax"]), (s.qdd, LIMITS["amax"]),
                           (s.qddd, LIMITS["jmax"])):
        assert np.all(np.abs(samples).max(axis=0) <= limit * (1 + 1e-9))


@pytest.mark.parametrize("weights", [TIME_ALONE, dict(a=0.9, b=0.1)])
def test_retime_is_the_tasks_plan(weights):
    task, mine = plan(0.01, **weights)
    theirs = tj.retime(W, **weights, path_tolerance=0.01, **LIMITS)
    a, b = mine.trajectory, theirs.trajectory
    assert b.task.knots == "auto" and b.task.path_tolerance == 0.01
    assert b.task.flowing_corners == a.task.flowing_corners
    assert np.array_equal(b.task.corner_offsets, a.task.corner_offsets)
    assert np.array_equal(b.task.waypoints, a.task.waypoints)
    assert np.array_equal(a.dt, b.dt) and theirs.fitness == mine.fitness


def test_the_corner_rounds_are_deterministic_and_replayable():
    task, first = plan(0.01)
    _, again = plan(0.01)
    assert np.array_equal(first.dt, again.dt)
    chosen = first.trajectory.task
    replay = task.with_corners(chosen.flowing_corners, chosen.corner_offsets)
    assert replay.flowing_corners == chosen.flowing_corners
    assert np.array_equal(replay.waypoints, chosen.waypoints)
    # the choice is made: optimize plans it as it is, the same plan as the round's
    replayed = tj.optimize(replay, "sqp")
    assert replayed.trajectory.task.flowing_corners == chosen.flowing_corners
    assert np.array_equal(replayed.dt, first.dt)
    assert np.array_equal(tj.optimize(chosen, "sqp").dt, first.dt)


def test_tolerance_zero_rests_at_every_corner_and_uniform_rounds_too():
    task, _ = plan(0.01)
    _, stop = plan(0.0)
    assert stop.trajectory.check(1000.0).max_joint_deviation <= kn.ON_POLYLINE
    rest = np.asarray(stop.trajectory.task.rest)
    idx = np.asarray(stop.trajectory.task.waypoint_indices)
    assert rest[idx[task.corners]].all()
    # "uniform" chooses the corners too (each round's layout at its baseline), as retime's
    baseline = tj.optimize(task, "uniform")
    assert baseline.trajectory.task.flowing_corners is not None
    assert baseline.trajectory.check(1000.0).max_joint_deviation <= 0.01
    theirs = tj.retime(W, method="uniform", a=1.0, b=0.0, path_tolerance=0.01, **LIMITS)
    assert np.array_equal(theirs.dt, baseline.dt)


@pytest.mark.parametrize("flowing, offset, match", [
    ([1], None, r"flowing\[0\] must be a corner of the path .* got 1"),
    ([4, 3], None, r"flowing\[1\] must be greater than flowing\[0\] = 4, got 3"),
    ([3], np.zeros(3), r"corner_offset must have one entry per waypoint \(7\), got 3"),
    ([3], np.full(7, -1.0), r"corner_offset\[0\] must be finite and >= 0"),
])
def test_with_corners_names_a_bad_choice(flowing, offset, match):
    task, _ = plan(0.01)
    with pytest.raises(tj.ArgumentError, match=match):
        task.with_corners(flowing, offset)


def test_with_corners_needs_knots_auto():
    with pytest.raises(tj.ArgumentError, match="knots 'auto'"):
        tj.Task.from_joint_path(W, **LIMITS).with_corners([])


def test_a_plan_timed_by_its_knots_reports_method_knots():
    # Time alone at tolerance 0: every corner rests and the default SQP times the layout by its
    # knots (no optimiser). It reports Method.knots; its dt are the layout's baseline times,
    # which method uniform gives on the same layout; nobody can ask for knots.
    _, stop = plan(0.0)
    assert stop.method is tj.Method.knots and stop.feasible
    assert stop.sqp.evaluations == 0
    chosen = stop.trajectory.task
    baseline = tj.optimize(chosen, "uniform")
    assert baseline.method is tj.Method.uniform
    assert np.array_equal(baseline.dt, stop.dt) and np.array_equal(chosen.uniform_dt, stop.dt)
    assert tj.optimize(chosen, "sqp").method is tj.Method.knots  # planned again: the same
    with pytest.raises(ValueError, match="method must be 'uniform', 'pso', 'hpso', 'sqp' or "
                                         "'hpso\\+sqp', got 'knots'"):
        tj.optimize(chosen, "knots")
    with pytest.raises(tj.ArgumentError, match="knots is what a plan timed by its knots reports"):
        tj.optimize(chosen, tj.Method.knots)
    # with the jerk weighed the SQP runs
    weighed = tj.optimize(tj.Task.from_joint_path(W, knots="auto", path_tolerance=0.0, **LIMITS),
                          "sqp")
    assert weighed.method is tj.Method.sqp and weighed.sqp.evaluations > 0
