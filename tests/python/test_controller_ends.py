"""Steps at the start and end of a trajectory (the controller holds still before and after), the
position limits the controller certificate checks, and joint-space waypoints held still."""

import math

import numpy as np
import pytest

import timejerk as tj
from timejerk.certify import check as checking
from timejerk.certify import controller as ctl
from timejerk.io.joint_limits import parse_joint_limits
from timejerk.limits import resolve


def position_limits(names, robot, file):
    limits = resolve(names, robot, vmax=1.0, amax=1.0, joint_limits=file).position_limits
    return limits[:, 0], limits[:, 1]
from timejerk.io.joint_path import DEFAULT_MAX_JOINT_STEP

Q = np.array([[0.0, 0.0], [0.2, -0.1], [0.5, -0.3], [0.6, -0.2], [0.9, 0.1]])


def _uniform(degree, jmax=None):
    task = tj.Task.from_joint_path(Q, vmax=1.0, amax=2.0, jmax=jmax, degree=degree)
    return tj.optimize(task, "uniform").trajectory


def _end_acceleration(trajectory):
    """|q''| at t = 0 and T from the spline itself (the reference for the steps from rest)."""
    spline = trajectory.spline
    ends = np.asarray(spline.evaluate(np.array([0.0, spline.duration]), 2))
    return np.abs(ends).max(axis=0)


def test_a_degree_3_acceleration_step_at_the_ends_breaks_a_jerk_limit():
    """Degree 3 clamps the velocity at the ends, not the acceleration: the robot at rest before
    0 and after T sees an acceleration step there (an unbounded jerk), which a jmax forbids."""
    trajectory = _uniform(3, jmax=50.0)
    steps = _end_acceleration(trajectory)
    assert np.all(steps > 1e-2)  # the closed form of a clamped cubic: q''(0) != 0
    assert np.all(np.abs(trajectory.spline.evaluate(np.array([0.0]), 1)) < 1e-12)
    cert = ctl.certify_controller(trajectory)  # quintic knots carry q''(0) exactly
    assert np.allclose(cert.acceleration_jump, steps, rtol=1e-9)
    assert not cert.within_limits
    assert any("acceleration jumps" in v and ("at the start" in v or "at the end" in v)
               for v in cert.violations)
    with pytest.raises(ctl.ControllerLimitError, match="acceleration jumps"):
        ctl.controller_knots(trajectory)
    checked = trajectory.check(1000.0)
    assert np.allclose(checked.end_acceleration_step, steps, rtol=1e-12)
    assert checked.certified.feasible and not checked.within_limits
    with pytest.raises(checking.TrajectoryLimitError, match="joint 1 acceleration steps by"):
        checking.check(trajectory)  # what every export runs first
    # without a jerk limit the step is reported but breaks nothing
    free = _uniform(3)
    assert np.allclose(free.check(1000.0).end_acceleration_step, _end_acceleration(free))
    assert free.check(1000.0).within_limits and ctl.certify_controller(free).within_limits


@pytest.mark.parametrize("degree", [5, 7])
def test_degrees_5_and_7_start_and_end_at_rest(degree):
    trajectory = _uniform(degree, jmax=50.0)
    checked = trajectory.check(1000.0)
    assert np.all(checked.end_acceleration_step < 1e-9) and checked.within_limits
    cert = ctl.controller_knots(trajectory)  # (waypoint knots alone overshoot amax slightly)
    assert np.all(cert.acceleration_jump < 1e-9) and cert.within_limits


def test_linear_knots_step_in_velocity_at_the_start_even_with_two_knots():
    trajectory = _uniform(7)
    knots = ctl.knots_at(trajectory, [0, math.ceil(trajectory.duration * 1e9)])
    cert = ctl.certify_controller(trajectory, knots, "linear")
    slope = np.abs(Q[-1] - Q[0]) / (knots.t_ns[-1] * 1e-9)  # the one straight line's velocity
    assert np.allclose(cert.velocity_jump, slope, rtol=1e-9)
    assert any("velocity jumps" in v and "at the start" in v for v in cert.violations)


def test_the_certificate_checks_the_given_position_limits_beside_the_robots():
    paper = tj.optimize(tj.Task.paper(), "uniform").trajectory
    lowest, highest = ctl.position_range(paper)
    upper = highest.copy()
    upper[2] -= 1e-3
    cert = ctl.certify_controller(paper, lower=lowest - 1.0, upper=upper)
    assert any("joint 3 reaches" in v and "above its upper limit" in v for v in cert.violations)
    assert ctl.certify_controller(paper, lower=lowest - 1.0, upper=highest + 1.0).within_limits
    with pytest.raises(ctl.ControllerLimitError, match="above its upper limit"):
        ctl.controller_knots(paper, lower=lowest - 1.0, upper=upper)
    with pytest.raises(ValueError, match="upper must be numbers"):
        ctl.certify_controller(paper, upper=np.full(6, np.nan))


def test_position_limits_take_the_tighter_of_the_robot_and_joint_limits_yaml():
    robot = tj.Robot.ur10()
    names = list(robot.joint_names)
    file = {"joint_limits": {names[1]: {"has_position_limits": True, "min_position": -1.0,
                                        "max_position": 0.5},
                             names[2]: {"has_position_limits": True, "min_position": -20.0,
                                        "max_position": 20.0}}}
    lower, upper = position_limits(names, robot, file)
    reference = robot.position_limits
    assert (lower[1], upper[1]) == (-1.0, 0.5)
    assert (lower[2], upper[2]) == tuple(reference[2])  # the URDF's are tighter there
    assert np.array_equal(lower[3:], reference[3:, 0])
    free_lower, free_upper = position_limits(names, None, parse_joint_limits(file, names))
    assert free_lower[1] == -1.0 and free_upper[0] == math.inf


def test_from_joint_path_merges_held_waypoints_and_needs_two_distinct():
    with pytest.raises(ValueError, match="at least 2 distinct waypoints, all 3 are the same"):
        tj.Task.from_joint_path(np.zeros((3, 2)), vmax=1.0, amax=1.0)
    held = np.repeat(Q, [2, 1, 3, 1, 2], axis=0)
    times = np.arange(len(held), dtype=float)
    task = tj.Task.from_joint_path(held, vmax=1.0, amax=2.0, times=times)
    assert task.intervals == len(Q) - 1 and np.array_equal(task.waypoints, Q)
    same = tj.Task.from_joint_path(Q, vmax=1.0, amax=2.0, times=[0.0, 2.0, 3.0, 6.0, 7.0])
    assert np.array_equal(task.uniform_dt, same.uniform_dt)  # the first time of each run kept
    plain = tj.Task.from_joint_path(Q, vmax=1.0, amax=2.0)
    result = tj.optimize(tj.Task.from_joint_path(held, vmax=1.0, amax=2.0), "sqp")
    reference = tj.optimize(plain, "sqp")
    assert result.feasible and result.total_time == pytest.approx(reference.total_time, 1e-9)


def test_from_joint_path_has_no_default_max_joint_step():
    assert DEFAULT_MAX_JOINT_STEP is None  # a joint path's steps are the user's
    turn = np.array([[0.0], [math.pi]])  # a base turning 180 deg in one step
    assert tj.Task.from_joint_path(turn, vmax=1.0, amax=1.0).intervals == 1
    with pytest.raises(ValueError, match=r"jumps 1.6 rad .*max_joint_step 1.5707963"):
        tj.Task.from_joint_path(np.array([[0.0], [1.6]]), vmax=1.0, amax=1.0,
                                max_joint_step=math.pi / 2)


def test_retime_cli_certifies_the_controller_against_joint_limits_yaml(tmp_path, monkeypatch,
                                                                      capsys):
    from timejerk.cli import main

    robot = tj.Robot.ur10()
    q = tj.Task.paper().waypoints
    path = tmp_path / "seam.csv"
    np.savetxt(path, q, delimiter=",", header=",".join(robot.joint_names), comments="")
    upper = float(q[:, 0].max()) + 0.5
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text(f"joint_limits:\n  {robot.joint_names[0]}:\n    has_position_limits: true\n"
                      f"    min_position: -6.0\n    max_position: {upper!r}\n")
    seen = {}
    original = ctl.controller_knots

    def spy(result, *args, **kwargs):
        seen["limits"] = result.trajectory.task.position_limits  # what the certificate uses
        return original(result, *args, **kwargs)

    monkeypatch.setattr(ctl, "controller_knots", spy)
    code = main(["retime", str(path), "--robot", "ur10", "--vmax", "1", "--amax", "2",
                 "--joint-limits", str(limits), "--method", "uniform", "--export", "none"])
    assert code == 0, capsys.readouterr()
    assert seen["limits"][0, 1] == upper and seen["limits"][0, 0] == -6.0
    assert np.array_equal(seen["limits"][1:, 1], robot.position_limits[1:, 1])
