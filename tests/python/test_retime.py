"""Joint-space tasks (Task.from_joint_path) and timejerk.retime, end to end on real robots."""

import importlib.metadata
import json
import math

import numpy as np
import pytest

import timejerk as tj
from timejerk.certify import controller as ctl
from timejerk.limits import resolve
from timejerk.retime import joint_task


def resolve_limits(*args, **kwargs):
    r = resolve(*args, **kwargs)
    return r.vmax, r.amax, r.jmax, r.file


def retime_at_waypoints(*args, **kwargs):
    """retime with one spline interval per waypoint pair (what these tests are about)."""
    return tj.retime(*args, knots="waypoints", **kwargs)

ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")
PANDA_URDF = str(ROBOTS / "panda_description/urdf/panda.urdf")
PANDA_HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def panda_path(m):
    s = np.linspace(0.0, 1.0, m)[:, None]
    amplitude = np.array([1.2, 0.5, 0.8, 0.7, 1.0, 0.6, 1.5])
    return PANDA_HOME + amplitude * np.sin(np.pi * s) * (0.8 * np.sin(2 * np.pi * s
                                                                      + np.arange(7) * 0.7) + 0.2)


@pytest.fixture(scope="module")
def panda():
    return tj.Robot.from_urdf(PANDA_URDF, "panda_link0", "panda_link8")


@pytest.fixture(scope="module")
def paper():
    return tj.Task.paper()


def test_a_joint_space_task_has_no_path_and_a_feasible_shortest_baseline(paper):
    task = tj.Task.from_joint_path(paper.waypoints, tj.Robot.ur10(), vmax=1.0, amax=2.0)
    assert task.path is None and task.time_scale is None and task.arc_lengths is None
    assert task.joint_names == tj.Robot.ur10().joint_names and task.dof == 6
    assert task.intervals == 100 and np.isclose(task.uniform_dt.sum(), task.duration)
    assert np.allclose(task.times, np.concatenate([[0], np.cumsum(task.uniform_dt)]))
    baseline = tj.optimize(task, "uniform")
    ev = baseline.evaluation
    ratio = max((ev.max_velocity / 1.0).max(), (ev.max_acceleration / 2.0).max())
    assert baseline.feasible and 1 - 1e-3 < ratio <= 1  # the shortest: some limit is reached
    check = baseline.trajectory.check()
    assert check.within_limits and check.max_position_deviation == 0.0
    # at the limit, the quintics through the waypoints overshoot it a little; halving the
    # intervals where they do brings the executed curve within
    assert tj.certify_controller(baseline).max_acceleration.max() > 2.0
    refined = ctl.controller_knots(baseline)
    assert refined.within_limits and len(refined.knots) > 101
    assert "joint path of 101 waypoints" in repr(task)


def test_the_baseline_scales_in_closed_form_with_the_limits(paper):
    # only the velocity binding (amax huge): T scales as 1 / vmax; only amax: as 1 / sqrt(amax)
    fast = tj.Task.from_joint_path(paper.waypoints, vmax=1.0, amax=1e6)
    slow = fast.replace(vmax=0.5)
    assert np.isclose(slow.duration, 2 * fast.duration, rtol=1e-4)
    acc = tj.Task.from_joint_path(paper.waypoints, vmax=1e6, amax=2.0)
    assert np.isclose(acc.replace(amax=0.5).duration, 2 * acc.duration, rtol=1e-4)
    jerk = tj.Task.from_joint_path(paper.waypoints, vmax=1e6, amax=1e6, jmax=8.0)
    assert np.isclose(jerk.replace(jmax=1.0).duration, 2 * jerk.duration, rtol=1e-4)
    fixed = fast.replace(duration=50.0)  # a given duration is kept when the limits change
    assert fixed.replace(vmax=0.1).duration == 50.0


def test_urdf_velocity_limits_are_the_default(panda):
    task = tj.Task.from_joint_path(panda_path(50), panda, amax=5.0)
    assert np.array_equal(task.vmax, panda.velocity_limits)
    assert task.joint_names == panda.joint_names


@pytest.mark.parametrize("kwargs, match", [
    ({"vmax": 1.0}, "amax is required"),
    ({"amax": 1.0, "intervals": 5}, "intervals is not a setting"),
    ({"amax": 1.0, "joint_names": ["a"]}, "joint_names must name the 6 joints"),
    ({"amax": 1.0, "joint_names": "abc"}, "joint_names must be a list"),
    ({"amax": 1.0, "robot": 5}, "robot must be a timejerk.Robot"),
])
def test_joint_task_arguments_are_checked(paper, kwargs, match):
    kwargs.setdefault("vmax", 1.0)
    with pytest.raises(ValueError, match=match):
        tj.Task.from_joint_path(paper.waypoints, **kwargs)


def test_waypoints_outside_limits_or_jumping_name_the_joint(paper):
    q = paper.waypoints.copy()
    q[7, 2] = 3.3
    with pytest.raises(ValueError, match=r"waypoints\[7, 2\] \(waypoint 7, joint 3 elbow_joint\) "
                                         r"at 3.3 rad is outside its position limits .* by 0.158"):
        tj.Task.from_joint_path(q, tj.Robot.ur10(), amax=2.0)
    with pytest.raises(ValueError, match=r"\(waypoint 7, joint 3 joint_3\) jumps"):
        tj.Task.from_joint_path(q, vmax=1.0, amax=2.0, max_joint_step=math.pi / 2)
    assert tj.Task.from_joint_path(q, vmax=1.0, amax=2.0).max_joint_step == math.inf  # no guard
    task = tj.Task.from_joint_path(paper.waypoints, vmax=1.0, amax=2.0)
    with pytest.raises(ValueError, match="path cannot be replaced in a joint-space task"):
        task.replace(path=paper.path)
    with pytest.raises(ValueError, match="intervals of a joint-space task"):
        task.replace(intervals=50)


def test_limits_come_from_arguments_then_joint_limits_yaml_then_the_urdf(panda):
    names = panda.joint_names
    file = {"default_velocity_scaling_factor": 0.5, "joint_limits": {
        "panda_joint1": {"has_velocity_limits": True, "max_velocity": 1.0,
                         "has_acceleration_limits": True, "max_acceleration": 4.0,
                         "has_jerk_limits": True, "max_jerk": 100.0},
        "panda_finger_joint1": {"has_velocity_limits": True, "max_velocity": 0.2}}}
    vmax, amax, jmax, read = resolve_limits(names, panda, amax=[8.0] + [10.0] * 6,
                                            joint_limits=file, urdf=PANDA_URDF,
                                            acceleration_scaling=0.25)
    assert np.allclose(vmax, 0.5 * np.array([1.0] + list(panda.velocity_limits[1:])))
    assert np.allclose(amax, 0.25 * np.array([8.0] + [10.0] * 6))  # the argument wins
    assert jmax[0] == 100.0 and np.all(jmax[1:] >= 1e15)
    assert read.velocity_scaling == 0.5
    with pytest.raises(ValueError, match=r"amax: no acceleration limit for joint 2 "
                                         r"\(panda_joint2\)"):
        resolve_limits(names, panda, joint_limits=file, urdf=PANDA_URDF)
    with pytest.raises(ValueError, match="unknown joint 'panda_finger_joint1'"):
        resolve_limits(names, panda, amax=1.0, joint_limits=file)  # no URDF: fingers unknown


def test_panda_retime_end_to_end(panda, tmp_path):
    q = panda_path(60)
    result = retime_at_waypoints(q, panda, amax=[15, 7.5, 10, 12.5, 15, 20, 20],
                       jmax=[7500, 3750, 5000, 6250, 7500, 10000, 10000], a=1.0, b=0.0,
                       method="hpso", iterations=60, seed=1)
    task = result.trajectory.task
    assert result.feasible and task.dof == 7 and task.robot.name == panda.name
    spline = result.trajectory.spline
    assert np.allclose(spline.evaluate(result.trajectory.times, 0), q, atol=1e-9)
    t = np.linspace(0, spline.duration, 100_001)
    for d, lim in ((1, task.vmax), (2, task.amax), (3, task.jmax)):
        assert np.all(np.abs(spline.evaluate(t, d)).max(0) <= lim)
    lo, hi = ctl.position_range(result)
    assert np.all(lo >= panda.position_limits[:, 0]) and np.all(hi <= panda.position_limits[:, 1])
    baseline = tj.optimize(task, "uniform")
    assert result.total_time < baseline.total_time
    report = tj.export_bag(result, tmp_path / "bag")
    assert report.controller.within_limits
    back = tj.load_joint_path(tmp_path / "bag")
    assert back.joint_names == panda.joint_names


def test_positions_between_waypoints_are_certified_against_the_limits(panda):
    q = panda_path(12)
    result = retime_at_waypoints(q, panda, amax=10.0, method="uniform")
    lo, hi = ctl.position_range(result)
    j = int(np.argmax(hi - q.max(0)))
    overshoot = hi[j] - q[:, j].max()
    assert overshoot > 1e-6  # the spline rises above its highest waypoint on this joint
    upper = q[:, j].max() + overshoot / 2
    limits = {"joint_limits": {panda.joint_names[j]: {
        "has_position_limits": True, "min_position": -10.0, "max_position": upper}}}
    with pytest.raises(tj.PositionLimitError,
                       match=rf"joint {j + 1} \({panda.joint_names[j]}\) reaches .* rad above"):
        retime_at_waypoints(q, panda, amax=10.0, method="uniform", joint_limits=limits, urdf=PANDA_URDF)


def test_a_joint_limits_yaml_position_limit_stops_export_bag(panda, tmp_path):
    # The URDF does not have this limit: the file's, resolved once into the task, is what the
    # check and the export see (no second resolution that would miss it).
    q = panda_path(12)
    free = tj.retime(q, panda, amax=10.0, method="uniform", knots="waypoints")
    lo, hi = ctl.position_range(free)
    j = int(np.argmax(hi - q.max(0)))
    upper = q[:, j].max() + (hi[j] - q[:, j].max()) / 2
    assert upper < panda.position_limits[j, 1]
    limits = {"joint_limits": {panda.joint_names[j]: {
        "has_position_limits": True, "min_position": -10.0, "max_position": upper}}}
    task = joint_task(q, panda, amax=10.0, joint_limits=limits, urdf=PANDA_URDF).task
    assert task.position_limits[j, 1] == upper and free.trajectory.task.position_limits[j, 1] > upper
    planned = tj.optimize(task, "uniform")  # the planner does not bound positions: the check does
    check = planned.trajectory.check()
    assert not check.within_limits and not check.within_position_limits
    assert check.position_range[j, 1] == hi[j] and check.position_limits[j, 1] == upper
    with pytest.raises(tj.TrajectoryLimitError, match=rf"joint {j + 1} \({panda.joint_names[j]}\) "
                                                      r"reaches .* rad above its upper limit"):
        tj.export_bag(planned, tmp_path / "bag")
    assert not (tmp_path / "bag").exists()
    with pytest.raises(tj.TrajectoryLimitError, match="above its upper limit"):
        tj.export_ros_yaml(planned, tmp_path / "t.yaml")
    assert tj.export_bag(free, tmp_path / "free").controller.within_limits  # the same, without
    # the JSON record keeps the limits that applied: read back, it is held to them again
    roomy = {"joint_limits": {panda.joint_names[j]: {
        "has_position_limits": True, "min_position": -10.0, "max_position": hi[j] + 1e-3}}}
    held = tj.optimize(joint_task(q, panda, amax=10.0, joint_limits=roomy, urdf=PANDA_URDF).task,
                       "uniform")
    tj.export_json(held, tmp_path / "held.json")
    again = tj.load_trajectory_json(tmp_path / "held.json")
    assert again.task.position_limits[j, 1] == hi[j] + 1e-3
    assert np.array_equal(again.task.position_limits, held.trajectory.task.position_limits)
    assert np.array_equal(again.dt, held.trajectory.dt) and again.check().within_limits
    record = json.loads((tmp_path / "held.json").read_text())
    record["joint_space"]["position_limits"][j][1] = upper  # below the range: the check sees it
    (tmp_path / "tampered.json").write_text(json.dumps(record))
    assert not tj.load_trajectory_json(tmp_path / "tampered.json").check().within_position_limits


def test_named_columns_are_matched_to_the_robot(panda, tmp_path):
    q = panda_path(20)
    order = [3, 0, 6, 1, 5, 2, 4]
    path = tmp_path / "path.csv"
    names = [panda.joint_names[k] for k in order]
    path.write_text(",".join(names) + "\n" + "\n".join(
        ",".join(map(repr, row)) for row in q[:, order].tolist()) + "\n")
    result = retime_at_waypoints(path, panda, amax=10.0, method="uniform")
    assert np.allclose(result.trajectory.waypoints, q, atol=1e-15)
    bad = tmp_path / "bad.csv"
    bad.write_text(",".join(["panda_joint_1"] + names[1:]) + "\n" + ",".join(["0.1"] * 7) + "\n"
                   + ",".join(["0.2"] * 7) + "\n")
    with pytest.raises(ValueError, match="did you mean 'panda_joint4' for 'panda_joint_1'"):
        tj.retime(bad, panda, amax=10.0, method="uniform")


def test_dense_paths_retime_and_can_be_reduced_first():
    q = panda_path(1000)
    result = tj.retime(q, vmax=2.0, amax=10.0, method="uniform")
    assert result.feasible and len(result.dt) == 999
    reduced = tj.retime(q, vmax=2.0, amax=10.0, method="uniform", reduce_tolerance=1e-4)
    assert len(reduced.dt) < 500 and reduced.feasible


def test_given_times_shape_the_baseline_and_are_checked(paper):
    q = paper.waypoints
    times = np.cumsum(np.r_[0.0, np.linspace(1.0, 3.0, 100)])
    task = tj.Task.from_joint_path(q, vmax=1.0, amax=2.0, times=times)
    dt = task.uniform_dt
    assert np.allclose(dt / dt.sum(), np.diff(times) / times[-1], rtol=1e-12)
    assert tj.optimize(task, "uniform").feasible
    with pytest.raises(ValueError, match=r"times\[5\] must be greater than times\[4\]"):
        tj.Task.from_joint_path(q, vmax=1.0, amax=2.0, times=np.r_[times[:5], times[4:-1]])
    with pytest.raises(ValueError, match="times"):
        tj.Task.from_joint_path(q, vmax=1.0, amax=2.0, times=times[:-1])
    # a file's times reach the task through retime (a timejerk CSV export has a t column)
    path = tj.io.joint_path.clean_joint_path(q, None, times)
    result = retime_at_waypoints(path, vmax=1.0, amax=2.0, method="uniform")
    got = result.trajectory.dt
    assert np.allclose(got / got.sum(), np.diff(times) / times[-1], rtol=1e-12)
    plain = retime_at_waypoints(path, vmax=1.0, amax=2.0, method="uniform", use_times=False)
    assert not np.allclose(plain.trajectory.dt / plain.total_time, got / got.sum())


def test_the_default_method_is_the_gradient_planner_and_beats_the_swarm(panda):
    assert tj.retime.__kwdefaults__["method"] == "sqp"
    q = panda_path(40)
    limits = dict(amax=[15, 7.5, 10, 12.5, 15, 20, 20], a=1.0, b=0.0)
    sqp = retime_at_waypoints(q, panda, **limits)
    swarm = retime_at_waypoints(q, panda, method="hpso", iterations=50, **limits)
    baseline = retime_at_waypoints(q, panda, method="uniform", **limits)
    assert sqp.feasible and sqp.method is tj.Method.sqp
    assert sqp.total_time < swarm.total_time < baseline.total_time
    # time alone: some limit is reached (within the planner's margin)
    ev, task = sqp.evaluation, sqp.trajectory.task
    assert max((ev.max_velocity / task.vmax).max(), (ev.max_acceleration / task.amax).max()) > 0.99


@pytest.mark.parametrize("rows", [5, 8])
@pytest.mark.parametrize("weights", [(0.9, 0.1), (1.0, 0.0)])
def test_sqp_from_a_non_uniform_baseline_is_feasible_and_no_worse(rows, weights):
    # A joint-space baseline is not uniform (its S-curve shape, here 0.010 .. 0.058 s): the SQP
    # box once sat around its first interval, clamped the last one and lost the feasible start.
    q = tj.Task.paper().waypoints[:rows]
    a, b = weights
    task = tj.Task.from_joint_path(q, tj.Robot.ur10(), vmax=tj.Robot.ur10().velocity_limits,
                                   amax=2.0, a=a, b=b)
    baseline = task.objective.evaluate(task.uniform_dt)
    assert baseline.feasible and task.uniform_dt.max() > 4 * task.uniform_dt.min()
    result = tj.optimize(task, "sqp")
    assert result.feasible and result.status == tj.SqpStatus.converged
    assert result.fitness <= baseline.fitness
