"""Task.from_joint_path(knots="auto", path_tolerance=...): the core's knot layout (a rest at
every corner, each straight stretch timed alone) on the task itself, against the straight
lines' time optimum (closed form / S-curve, checked against Ruckig in test_knots.py), 20 kHz
samples of the limits, and retime's own plan."""

import inspect

import numpy as np
import pytest

import timejerk as tj
from timejerk import knots as kn
from timejerk.testing import line_optimum, random_move

# corners, a reversal, a collinear waypoint (row 2) and a held one (row 4 repeats row 3)
W = np.array([[0.0, 0.0, 0.0], [0.8, 0.2, -0.3], [1.2, 0.3, -0.45], [1.2, 1.0, 0.1],
              [1.2, 1.0, 0.1], [0.2, 0.4, 0.4], [0.9, 0.5, 0.4], [0.1, 0.5, 0.4]])
DISTINCT = np.delete(W, 4, axis=0)
LIMITS = dict(vmax=np.array([1.5, 1.0, 2.0]), amax=np.array([4.0, 3.0, 5.0]),
              jmax=np.array([40.0, 30.0, 60.0]))
RATE = 20_000.0


def stop_at_each_corner_optimum(P, vmax, amax, jmax):
    corners = [0] + kn.corners(P) + [len(P) - 1]
    return sum(line_optimum(P[[i, k]], vmax, amax, jmax)[0] for i, k in zip(corners, corners[1:]))


def test_auto_knots_pass_every_waypoint_and_are_near_the_stop_at_each_corner_optimum():
    task = tj.Task.from_joint_path(W, knots="auto", a=1.0, b=0.0, **LIMITS)
    assert task.knots == "auto"
    assert task.path_tolerance == kn.DEFAULT_PATH_TOLERANCE == 0.01
    idx = np.asarray(task.waypoint_indices)
    assert len(idx) == len(DISTINCT) and task.intervals + 1 > 100 * (len(DISTINCT) - 1)
    assert np.array_equal(task.waypoints[idx], DISTINCT)
    rest = np.flatnonzero(task.rest)
    assert set(rest) == set(idx[[0] + kn.corners(DISTINCT) + [len(DISTINCT) - 1]])
    result = tj.optimize(task, "uniform")
    assert result.feasible
    traj = result.trajectory
    at = traj.spline.evaluate(traj.times[idx])
    assert np.abs(at - DISTINCT).max() <= 1e-9
    optimum = stop_at_each_corner_optimum(DISTINCT, **LIMITS)
    assert 1 - 1e-6 <= result.total_time / optimum <= 1.02
    checked = traj.check(1000.0)
    assert checked.within_limits
    assert checked.max_joint_deviation <= kn.ON_POLYLINE
    s = traj.sample(RATE)  # the certified limits against dense samples
    for samples, limit in ((s.qd, LIMITS["vmax"]), (s.qdd, LIMITS["amax"]),
                           (s.qddd, LIMITS["jmax"])):
        assert np.all(np.abs(samples).max(axis=0) <= limit * (1 + 1e-9))
        assert np.abs(samples).max(axis=0).max() > 0.5 * limit.min()


def test_auto_task_is_retimes_time_alone_plan():
    task = tj.Task.from_joint_path(DISTINCT, knots="auto", path_tolerance=0.0, a=1.0, b=0.0,
                                   **LIMITS)
    mine = tj.optimize(task, "uniform")
    theirs = tj.retime(DISTINCT, a=1.0, b=0.0, path_tolerance=0.0, **LIMITS)
    assert theirs.trajectory.task.knots == "auto"
    assert theirs.trajectory.task.path_tolerance == 0.0
    assert np.array_equal(theirs.trajectory.task.waypoints, task.waypoints)
    assert theirs.total_time == pytest.approx(mine.total_time, rel=1e-12)


def test_knots_waypoints_is_the_default_and_unchanged():
    default = tj.Task.from_joint_path(W, **LIMITS)
    given = tj.Task.from_joint_path(W, knots="waypoints", **LIMITS)
    assert default.knots == given.knots == "waypoints"
    assert default.path_tolerance is None
    assert np.array_equal(default.waypoints, DISTINCT)
    assert list(default.waypoint_indices) == list(range(len(DISTINCT)))
    assert np.array_equal(default.uniform_dt, given.uniform_dt)
    assert default.intervals == len(DISTINCT) - 1
    bounded = tj.Task.from_joint_path(W, path_tolerance=0.05, **LIMITS)
    assert bounded.path_tolerance == 0.05 and np.array_equal(bounded.waypoints, DISTINCT)


def test_replace_lays_the_knots_out_again_for_new_limits():
    task = tj.Task.from_joint_path(DISTINCT, knots="auto", a=1.0, b=0.0, **LIMITS)
    slower = task.replace(vmax=LIMITS["vmax"] / 2, jmax=None, path_tolerance=0.03)
    assert slower.knots == "auto" and slower.path_tolerance == 0.03
    assert slower.jmax is None
    assert not np.array_equal(slower.waypoints, task.waypoints) or slower.intervals != task.intervals
    idx = np.asarray(slower.waypoint_indices)
    assert np.array_equal(slower.waypoints[idx], DISTINCT)
    result = tj.optimize(slower, "uniform")
    assert result.feasible
    limits = dict(LIMITS, vmax=LIMITS["vmax"] / 2, jmax=None)
    optimum = stop_at_each_corner_optimum(DISTINCT, **limits)
    assert 1 - 1e-6 <= result.total_time / optimum <= 1.02
    assert tj.optimize(slower.replace(degree=5), "uniform").feasible


@pytest.mark.parametrize("kwargs, match", [
    (dict(knots="dense"), r"knots must be 'auto' or 'waypoints', got 'dense'"),
    (dict(knots=3), r"knots must be 'auto' or 'waypoints', got 3"),
    (dict(knots=None), r"knots must be 'auto' or 'waypoints', got None"),
    (dict(knots="auto", path_tolerance=-1.0), r"path_tolerance must be finite and >= 0 .*-1"),
    (dict(path_tolerance=float("nan")), r"path_tolerance must be finite and >= 0 .*nan"),
    (dict(knots="auto", path_tolerance="wide"), r"path_tolerance"),
    (dict(knots="auto", times=np.arange(8.0)), r"times cannot be given with knots 'auto'"),
    (dict(knots="auto", rest=[True] * 8), r"rest cannot be given with knots 'auto'"),
    (dict(knots="auto", waypoint_indices=list(range(8))), r"waypoint_indices cannot be given"),
])
def test_invalid_knots_and_path_tolerance_name_the_argument(kwargs, match):
    with pytest.raises(tj.ArgumentError, match=match):
        tj.Task.from_joint_path(W, **LIMITS, **kwargs)


def test_path_tolerance_is_no_setting_of_a_cartesian_task():
    with pytest.raises(tj.ArgumentError, match="path_tolerance is a setting of a joint-space"):
        tj.Task.paper().replace(path_tolerance=0.01)
    task = tj.Task.from_joint_path(W, knots="auto", **LIMITS)
    with pytest.raises(tj.ArgumentError, match="path_tolerance must be finite"):
        task.replace(path_tolerance=-0.5)


def test_the_default_path_tolerance_is_the_cores():
    assert kn.DEFAULT_PATH_TOLERANCE == tj._core.DEFAULT_PATH_TOLERANCE
    assert inspect.signature(tj.retime).parameters["path_tolerance"].default == \
        tj._core.DEFAULT_PATH_TOLERANCE


def test_check_reports_the_deviation_against_the_tasks_path_tolerance():
    loose = tj.optimize(tj.Task.from_joint_path(W, path_tolerance=1e-3, **LIMITS), "uniform")
    checked = loose.trajectory.check(1000.0)
    dev = tj.path_deviation(loose.trajectory.spline, loose.trajectory.task.waypoint_indices)
    assert checked.max_joint_deviation == pytest.approx(dev.max_deviation)
    assert dev.max_deviation > 1e-2  # one interval per pair cuts the corners
    assert not checked.within_path_tolerance
    unbounded = tj.optimize(tj.Task.from_joint_path(W, **LIMITS), "uniform").trajectory.check()
    assert unbounded.within_path_tolerance  # no tolerance recorded: nothing to hold
    exact = tj.Task.from_joint_path(W, knots="auto", path_tolerance=0.0, **LIMITS)
    assert tj.optimize(exact, "uniform").trajectory.check(1000.0).within_path_tolerance


@pytest.mark.parametrize("jerk", [True, False])
def test_collinear_waypoints_keep_the_stretch_near_its_optimum(jerk):
    # a waypoint's knot may land next to a profile knot; the profile knot gives way, else the
    # spline swings across the short interval (up to 9.3x the optimum with jmax, 1.037x without, on these)
    rng = np.random.default_rng(0)
    ratios = []
    for _ in range(60):
        ends, vmax, amax, jmax = random_move(rng, jerk=jerk)
        fractions = np.sort(rng.uniform(0.02, 0.98, rng.integers(1, 4)))
        P = np.vstack([ends[0]] + [ends[0] + f * (ends[1] - ends[0]) for f in fractions]
                      + [ends[1]])
        lay = kn.rest_layout(P, vmax, amax, jmax)
        spline = tj.JointSpline(lay.knots, np.diff(lay.times), 7, lay.rest)
        limits = (vmax, amax) if jmax is None else (vmax, amax, jmax)
        for r, limit in enumerate(limits, 1):
            assert np.all(spline.max_abs(r) <= limit * (1 + 1e-4))
        task = tj.Task.from_joint_path(P, knots="auto", vmax=vmax, amax=amax, jmax=jmax, a=1.0,
                                       b=0.0)
        result = tj.optimize(task, "uniform")
        assert result.feasible
        at = result.trajectory.spline.evaluate(result.trajectory.times[task.waypoint_indices])
        assert np.abs(at - P).max() <= 1e-9
        ratios.append(result.total_time / line_optimum(ends, vmax, amax, jmax)[0])
    assert 1 - 1e-6 <= min(ratios) and max(ratios) <= 1.015, max(ratios)


def test_a_json_record_keeps_the_path_tolerance(tmp_path):
    task = tj.Task.from_joint_path(DISTINCT, knots="auto", path_tolerance=0.004, a=1.0, b=0.0,
                                   **LIMITS)
    result = tj.optimize(task, "uniform")
    file = tmp_path / "t.json"
    tj.export_json(result, file)
    back = tj.load_trajectory_json(file)
    assert back.task.path_tolerance == 0.004
    assert list(back.task.waypoint_indices) == list(task.waypoint_indices)
    t = np.linspace(0, result.total_time, 333)
    assert np.array_equal(back.spline.evaluate(t), result.trajectory.spline.evaluate(t))
    assert back.check(1000.0).within_path_tolerance


def test_with_the_jerk_term_the_auto_task_is_the_layout_retime_optimises():
    task = tj.Task.from_joint_path(DISTINCT, knots="auto", path_tolerance=0.0, **LIMITS)
    assert task.b > 0 and task.intervals == 5 * kn.KNOTS_PER_STRETCH + 1  # 5 stretches
    mine = tj.optimize(task)
    theirs = tj.retime(DISTINCT, path_tolerance=0.0, **LIMITS)
    assert np.array_equal(theirs.trajectory.task.waypoints, task.waypoints)
    assert mine.feasible and theirs.fitness == pytest.approx(mine.fitness, rel=1e-9)
    assert mine.fitness < tj.optimize(task, "uniform").fitness  # the optimiser improves on it
    timed = task.replace(b=0.0, a=1.0)  # time alone: each stretch timed alone
    assert timed.intervals > 100 * 5
    assert np.array_equal(timed.waypoints[timed.waypoint_indices], DISTINCT)
