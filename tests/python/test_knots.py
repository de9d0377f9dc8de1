"""Knots apart from the waypoints: rest knots in the spline, the knot layout, the certified
deviation from the polyline, and retime(knots="auto") against Ruckig and the
stop-at-each-corner optimum."""

import json
import math
import numpy as np
import pytest
import ruckig

import timejerk as tj
from timejerk import knots as kn
from timejerk.testing import line_optimum, random_move

RATE = 20_000.0  # [Hz] the samples the certified deviation is compared with
# Time alone on a rest-to-rest stretch: its knots follow the smoothed S-curve and their times
# are scaled onto the certified limits (timejerk.knots.rest_layout); measured on 1000 moves of
# benchmarks/bench_knots.py: every one within 1 % of the optimum, with jmax and without.
REST_TO_REST_RATIO = 1.01


def ruckig_duration(distance, vmax, amax, jmax):
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.target_position = [0.0], [distance]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [vmax], [amax], [jmax]
    trajectory = ruckig.Trajectory(1)
    assert ruckig.Ruckig(1).calculate(inp, trajectory) == ruckig.Result.Working
    return trajectory.duration


def sampled_deviation(result, W):
    """Max distance of 20 kHz samples from their waypoint segment [rad] (per segment)."""
    traj = result.trajectory
    idx = np.asarray(traj.task.waypoint_indices)
    t_way = traj.times[idx]
    s = traj.sample(RATE)
    seg = np.clip(np.searchsorted(t_way, s.t, side="right") - 1, 0, len(W) - 2)
    a, b = W[seg], W[seg + 1]
    d = b - a
    u = np.clip(np.einsum("ij,ij->i", s.q - a, d) / np.einsum("ij,ij->i", d, d), 0, 1)
    dist = np.linalg.norm(s.q - (a + u[:, None] * d), axis=1)
    out = np.zeros(len(W) - 1)
    np.maximum.at(out, seg, dist)
    return out


# ---- rest knots in the spline ----

def test_rest_knot_splits_the_spline_into_independent_rest_to_rest_splines():
    rng = np.random.default_rng(3)
    W = rng.normal(size=(7, 2))
    dt = rng.uniform(0.5, 1.5, 6)
    rest = np.zeros(7, dtype=bool)
    rest[3] = True
    both = tj.JointSpline(W, dt, 7, rest=rest)
    first, second = tj.JointSpline(W[:4], dt[:3]), tj.JointSpline(W[3:], dt[3:])
    t1 = np.linspace(0, first.duration, 50)
    t2 = np.linspace(0, second.duration, 50)
    for d in range(4):
        assert np.allclose(both.evaluate(t1, d), first.evaluate(t1, d), atol=1e-10)
        later = np.minimum(first.duration + t2, both.duration)
        assert np.allclose(both.evaluate(later, d), second.evaluate(later - first.duration, d),
                           atol=1e-10)
    assert np.abs(both.evaluate(np.array([first.duration]), 1)).max() < 1e-12
    assert list(both.rest) == [True, False, False, True, False, False, True]


@pytest.mark.parametrize("degree", [5, 7])
def test_objective_gradient_with_rest_knots_matches_finite_differences(degree):
    rng = np.random.default_rng(degree)
    W = np.cumsum(rng.normal(size=(9, 3)), axis=0)
    rest = np.zeros(9, dtype=bool)
    rest[[2, 5]] = True
    obj = tj.TimeJerkObjective(W, 1.0, 2.0, 5.0, a=0.9, b=0.1, degree=degree, rest=rest)
    dt = rng.uniform(0.8, 1.6, 8)
    ev = obj.evaluate(dt, gradient=True)
    h = 1e-6
    for name, grad in (("fitness", ev.fitness_gradient), ("jerk", ev.jerk_gradient)):
        fd = np.array([(getattr(obj.evaluate(dt + h * e), name)
                        - getattr(obj.evaluate(dt - h * e), name)) / (2 * h)
                       for e in np.eye(8)])
        assert np.allclose(grad, fd, rtol=1e-5, atol=1e-7), name
    for name, grad in (("max_velocity", ev.max_velocity_gradient),
                       ("max_acceleration", ev.max_acceleration_gradient)):
        fd = np.array([(getattr(obj.evaluate(dt + h * e), name)
                        - getattr(obj.evaluate(dt - h * e), name)) / (2 * h)
                       for e in np.eye(8)]).T
        assert np.allclose(grad, fd, rtol=1e-4, atol=1e-6), name


# ---- the certified deviation ----

def test_path_deviation_bounds_dense_samples_from_above_and_tightly():
    rng = np.random.default_rng(11)
    W = np.cumsum(rng.normal(size=(6, 3)), axis=0)
    task = tj.Task.from_joint_path(W, vmax=1.0, amax=2.0)
    result = tj.optimize(task, "uniform")
    dev = tj.path_deviation(result.trajectory.spline, list(range(6)))
    sampled = sampled_deviation(result, W)
    assert np.all(dev.per_segment >= sampled)
    assert np.all(dev.per_segment <= sampled * (1 + 1e-4) + 1e-9)
    assert dev.max_deviation == pytest.approx(dev.per_segment.max())
    assert result.trajectory.check(1000.0).max_joint_deviation == pytest.approx(
        dev.max_deviation)


# ---- the layout ----

def test_layout_puts_every_waypoint_on_a_knot_and_rests_at_corners():
    W = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.5], [0.5, 1.5]])
    lay = kn.layout(W, np.array([1.0, 2.0]), np.array([3.0, 3.0]), None)
    assert np.array_equal(lay.knots[lay.waypoint_indices], W)
    assert np.all(np.diff(lay.times) > 0)
    rest_at = set(np.flatnonzero(lay.rest))
    assert rest_at == {0, lay.waypoint_indices[2], lay.waypoint_indices[3], len(lay.knots) - 1}


# ---- 2-waypoint rest-to-rest moves against Ruckig ----

def test_rest_to_rest_moves_against_ruckig():
    rng = np.random.default_rng(2026)
    ratios = []
    for _ in range(200):
        W, vmax, amax, jmax = random_move(rng)
        optimum, (v, a, j) = line_optimum(W, vmax, amax, jmax)
        assert optimum == pytest.approx(ruckig_duration(1.0, v, a, j), rel=1e-9)
        result = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0)
        assert result.feasible
        ratios.append(result.total_time / optimum)
        end = result.trajectory.spline.evaluate(np.array([0.0, result.total_time]))
        assert np.abs(end - W).max() <= 1e-9
    ratios = np.array(ratios)
    assert ratios.min() >= 1 - 1e-6  # certified limits: never faster than the optimum
    assert ratios.max() <= REST_TO_REST_RATIO, (ratios.max(), np.argmax(ratios))


@pytest.mark.parametrize("step", [1.3e-3, 5.6e-4, 1e-4])
def test_a_tiny_move_keeps_its_end_ramps_and_its_optimum(step, tmp_path):
    # The end ramps of a short move are ~1e-13 rad apart, closer than a joint path's duplicate
    # tolerance (1e-12): the layout keeps them (they are distinct rows), and each knot sits on
    # the profile at the line parameter its rounded row holds (bench_knots.py's worst moves
    # were 1.077x and 1.024x before). Below ~0.1 mrad the rows' rounding (an ulp of the joint
    # angle against the ramps' 1e-13 of the step) costs more: a 10 urad move of two joints
    # 1.19x.
    W = np.array([[0.5100382], [0.5100382 + step]]) * np.array([1.0, -2.8])
    vmax, amax, jmax = np.array([1.919, 3.7]), np.array([13.9, 15.0]), np.array([47.8, 238.0])
    optimum, (v, a, j) = line_optimum(W, vmax, amax, jmax)
    assert optimum == pytest.approx(ruckig_duration(1.0, v, a, j), rel=1e-9)
    result = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0)
    assert result.feasible
    assert 1 - 1e-6 <= result.total_time / optimum <= REST_TO_REST_RATIO
    knots = result.trajectory.task.waypoints
    assert np.abs(np.diff(knots, axis=0)).max(axis=1).min() < 1e-12  # the ramps are kept
    file = tmp_path / "tiny.json"  # and a record of them reads back
    tj.export_json(result, file)
    back = tj.load_trajectory_json(file)
    t = np.linspace(0, result.total_time, 101)
    assert np.array_equal(back.spline.evaluate(t), result.trajectory.spline.evaluate(t))


def test_rest_to_rest_moves_without_jerk_limit_against_bang_bang():
    rng = np.random.default_rng(7)
    for _ in range(60):
        W, vmax, amax, _ = random_move(rng, jerk=False)
        optimum, _ = line_optimum(W, vmax, amax, None)
        result = tj.retime(W, vmax=vmax, amax=amax, a=1.0, b=0.0)
        assert result.feasible
        assert 1 - 1e-6 <= result.total_time / optimum <= REST_TO_REST_RATIO


def test_collinear_waypoints_are_knots_of_one_stretch_near_its_optimum():
    W = np.array([[0.0, 0.0, 0.0], [0.1, -0.05, 0.2], [0.45, -0.225, 0.9], [1.0, -0.5, 2.0]])
    vmax, amax, jmax = np.array([1.0, 2.0, 1.5]), np.array([3.0, 4.0, 5.0]), np.array([30.0] * 3)
    lay = kn.rest_layout(W, vmax, amax, jmax)
    assert list(lay.rest[lay.waypoint_indices]) == [True, False, False, True]
    result = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0, path_tolerance=0.0)
    assert result.feasible
    optimum, _ = line_optimum(W[[0, -1]], vmax, amax, jmax)
    assert 1 - 1e-6 <= result.total_time / optimum <= REST_TO_REST_RATIO
    task = result.trajectory.task
    at = result.trajectory.spline.evaluate(result.trajectory.times[task.waypoint_indices])
    assert np.abs(at - W).max() <= 1e-9
    assert result.trajectory.check(1000.0).max_joint_deviation <= kn.ON_POLYLINE


def test_rest_layout_times_are_within_the_limits_and_deterministic():
    rng = np.random.default_rng(99)
    for _ in range(50):
        W, vmax, amax, jmax = random_move(rng, jerk=bool(rng.integers(2)))
        lay = kn.rest_layout(W, vmax, amax, jmax)
        again = kn.rest_layout(W, vmax, amax, jmax)
        assert np.array_equal(lay.times, again.times) and np.array_equal(lay.knots, again.knots)
        spline = tj.JointSpline(lay.knots, np.diff(lay.times), 7, lay.rest)
        limits = (vmax, amax) if jmax is None else (vmax, amax, jmax)
        # (the n-joint spline's certified bounds against the 1-DoF spline's that scaled the
        # times: both round on intervals down to ~1e-5 of the duration; the task's own scale
        # onto its limits, certified, follows)
        for r, limit in enumerate(limits, 1):
            assert np.all(spline.max_abs(r) <= limit * (1 + 1e-4))
        assert np.max([np.max(spline.max_abs(r) / lim) for r, lim in enumerate(limits, 1)]) >= 0.999


def test_the_controllers_quintic_holds_on_stretches_timed_alone():
    # ~150 knots per stretch, some 1e-4 s apart: the executed quintic's acceleration steps at
    # its knots are rounding only (the quintic carries q''), so controller_knots certifies
    from timejerk.certify.controller import controller_knots

    rng = np.random.default_rng(5)
    for _ in range(15):
        W, vmax, amax, jmax = random_move(rng)
        result = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0)
        certificate = controller_knots(result)
        assert certificate.within_limits, certificate.summary()
        assert np.all(certificate.max_jerk <= jmax * (1 + 1e-6))


def test_a_large_joint_step_is_not_refused_on_a_joint_path():
    W = np.array([[0.0, 0.0], [math.pi, 0.5]])  # the base turns 180 deg
    result = tj.retime(W, vmax=2.0, amax=5.0, a=1.0, b=0.0)
    assert result.feasible
    with pytest.raises(ValueError, match="max_joint_step"):
        tj.retime(W, vmax=2.0, amax=5.0, max_joint_step=math.pi / 2)


# ---- polylines with corners and reversals ----

POLYLINE = np.array([[0.0, 0.0, 0.0], [0.8, 0.2, -0.3], [0.8, 1.0, 0.1], [0.2, 0.4, 0.4],
                     [0.9, 0.5, 0.4], [0.1, 0.5, 0.4]])  # corners and a reversal
LIMITS = dict(vmax=np.array([1.5, 1.0, 2.0]), amax=np.array([4.0, 3.0, 5.0]),
              jmax=np.array([40.0, 30.0, 60.0]))


def stop_at_each_corner_optimum(W, vmax, amax, jmax):
    return sum(line_optimum(W[i:i + 2], vmax, amax, jmax)[0] for i in range(len(W) - 1))


def test_polyline_at_tolerance_zero_is_within_two_percent_of_stopping_at_each_corner():
    result = tj.retime(POLYLINE, **LIMITS, a=1.0, b=0.0, path_tolerance=0.0)
    optimum = stop_at_each_corner_optimum(POLYLINE, **LIMITS)
    assert result.feasible
    assert 1 - 1e-6 <= result.total_time / optimum <= 1.02
    task = result.trajectory.task
    at = result.trajectory.spline.evaluate(result.trajectory.times[task.waypoint_indices])
    assert np.abs(at - POLYLINE).max() <= 1e-9
    checked = result.trajectory.check(1000.0)
    assert checked.max_joint_deviation <= kn.ON_POLYLINE
    assert np.all(sampled_deviation(result, POLYLINE) <= checked.max_joint_deviation)


def test_polyline_with_tolerance_is_strictly_faster_and_within_it():
    tolerance = 0.02
    exact = tj.retime(POLYLINE, **LIMITS, a=1.0, b=0.0, path_tolerance=0.0)
    loose = tj.retime(POLYLINE, **LIMITS, a=1.0, b=0.0, path_tolerance=tolerance)
    assert loose.feasible
    assert loose.total_time < exact.total_time
    task = loose.trajectory.task
    dev = tj.path_deviation(loose.trajectory.spline, task.waypoint_indices)
    assert dev.max_deviation <= tolerance
    assert np.all(sampled_deviation(loose, POLYLINE) <= dev.per_segment)
    at = loose.trajectory.spline.evaluate(loose.trajectory.times[task.waypoint_indices])
    assert np.abs(at - POLYLINE).max() <= 1e-9


def test_knots_waypoints_reproduces_one_interval_per_waypoint_pair():
    old = tj.retime(POLYLINE, **LIMITS, knots="waypoints")
    assert old.trajectory.task.intervals == len(POLYLINE) - 1
    with pytest.raises(ValueError, match="knots"):
        tj.retime(POLYLINE, **LIMITS, knots="dense")
    with pytest.raises(ValueError, match="path_tolerance"):
        tj.retime(POLYLINE, **LIMITS, path_tolerance=-1.0)


# ---- records and the command line ----

def test_json_record_rebuilds_the_exact_knot_trajectory(tmp_path):
    result = tj.retime(POLYLINE, **LIMITS, a=1.0, b=0.0, path_tolerance=0.0)
    file = tmp_path / "t.json"
    tj.export_json(result, file)
    back = tj.load_trajectory_json(file)
    t = np.linspace(0, result.total_time, 777)
    assert np.array_equal(back.spline.evaluate(t), result.trajectory.spline.evaluate(t))
    assert list(back.task.waypoint_indices) == list(result.trajectory.task.waypoint_indices)
    record = json.loads(file.read_text())
    assert record["check"]["max_joint_deviation"] <= kn.ON_POLYLINE


def test_cli_path_tolerance_and_knots(tmp_path, capsys):
    from timejerk.cli import main

    csv = tmp_path / "path.csv"
    np.savetxt(csv, POLYLINE, delimiter=",", header="j1,j2,j3", comments="")
    code = main(["retime", str(csv), "--vmax", "1.5", "--amax", "4", "--path-tolerance", "0.02",
                 "--knots", "auto", "--export", "json", "--out", str(tmp_path / "out"),
                 "--quiet"])
    out = capsys.readouterr()
    assert code == 0, out.err
    line = next(row for row in out.out.splitlines() if "deviation" in row)
    assert "within path tolerance 0.02 rad" in line
    assert float(line.split("deviation")[1].split()[0]) <= 0.02
