"""A Cartesian task with a moving start: its time scale starts at the path speed the running
state implies, so that a splice along the running motion follows the new path within the
tolerance; a start across the path is refused before planning; tasks at rest are unchanged."""

import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import timejerk as tj
from timejerk.endstate import state_at

SEED = np.array([2.02, -0.85, 1.62, 0.81, 1.57, 0.45])


@pytest.fixture(scope="module")
def running():
    robot = tj.Robot.ur10()
    T0 = np.asarray(robot.fk(SEED))
    p, R = T0[:3, 3], T0[:3, :3]
    old = tj.optimize(tj.Task(robot, tj.Path([tj.Line(p, p + [0.0, 0.15, 0.0], R, R)]), SEED,
                              intervals=20, duration=3.0, vmax=3.0, amax=10.0), "sqp")
    at = 0.5 * old.total_time
    return robot, old, at, state_at(old.trajectory, at)


def _new_task(robot, state, direction, length=0.2, **settings):
    T = np.asarray(robot.fk(state[0]))
    p, R = T[:3, 3], T[:3, :3]
    path = tj.Path([tj.Line(p, p + length * np.asarray(direction, float), R, R)])
    return tj.Task(robot, path, state[0], duration=2.0, vmax=3.0, amax=10.0, **settings), p


def _tool_speed(robot, old, at, h=1e-6):
    # the tool's velocity from the running spline's FK by a central difference (independent of
    # the Jacobian the task uses)
    q = old.trajectory.spline.evaluate(np.array([at - h, at + h]), 0)
    return (np.asarray(robot.fk(q[1]))[:3, 3] - np.asarray(robot.fk(q[0]))[:3, 3]) / (2 * h)


def test_the_time_scale_starts_at_the_running_path_speed(running):
    robot, old, at, state = running
    task, _ = _new_task(robot, state, [0, 1, 0], intervals=40)
    moving = task.replace(start_velocity=state[1], start_acceleration=state[2],
                          start_jerk=state[3])
    v = _tool_speed(robot, old, at)
    speed, _, across, _, _ = moving.start_path_motion
    assert abs(speed - v[1]) < 1e-7 and across == pytest.approx(np.hypot(v[0], v[2]), abs=1e-7)
    assert speed > 0.15
    # the first waypoints are spaced as the motion runs: s(t) ~ s'(0) t, not ~ t^3 from rest
    s, dt = np.asarray(moving.arc_lengths), moving.duration / 40
    assert s[1] / dt == pytest.approx(speed, rel=0.02)
    assert np.all(np.diff(s) > 0) and s[-1] == pytest.approx(0.2, abs=1e-15)
    rest = np.asarray(task.arc_lengths)
    assert rest[1] / dt < 0.05 * speed  # the paper's S-curve from rest, for comparison


def _segment_distance(points, a, b):
    d = b - a
    u = np.clip((points - a) @ d / (d @ d), 0.0, 1.0)
    return np.linalg.norm(points - (a + u[:, None] * d), axis=1)


def test_a_splice_along_the_running_motion_follows_the_new_line_within_the_tolerance(running):
    robot, old, at, state = running
    task, p = _new_task(robot, state, [0, 1, 0], tolerance=1e-4)
    t0, c0 = time.perf_counter(), time.process_time()
    joined = tj.splice(old, at=at, task=task)
    print(f"splice: {time.perf_counter() - t0:.2f} s wall, {time.process_time() - c0:.2f} s CPU")
    new = joined.results[1]
    assert new.deviation.position <= 1e-4 and new.feasible and joined.within_limits
    # the junction: the running state exactly, in every derivative the degree fixes
    for d in range(4):
        np.testing.assert_allclose(new.trajectory.spline.evaluate([0.0], d)[0], state[d],
                                   atol=1e-9)
    np.testing.assert_allclose(joined.evaluate([at - 1e-12], 1)[0],
                               joined.evaluate([at], 1)[0], atol=1e-9)
    # the executed tool path sampled at 20 kHz never leaves the line by more than certified
    t = np.arange(0.0, new.trajectory.duration, 1.0 / 20000.0)
    q = new.trajectory.spline.evaluate(t, 0)
    tool = np.array([np.asarray(robot.fk(x))[:3, 3] for x in q])
    sampled = _segment_distance(tool, p, p + [0.0, 0.2, 0.0]).max()
    print(f"certified {new.deviation.position:.3g} m, sampled {sampled:.3g} m, "
          f"N = {new.trajectory.task.intervals}")
    assert sampled <= new.deviation.position
    # the tool ends on the line's end, and the limits are certified on both parts
    np.testing.assert_allclose(tool[-1], p + [0.0, 0.2, 0.0], atol=1e-4)
    for peaks, limit in ((joined.max_abs(1), 3.0), (joined.max_abs(2), 10.0)):
        assert np.all(peaks <= limit * (1 + 1e-6))


def test_at_fixed_intervals_the_splice_stays_on_the_line(running):
    robot, old, at, state = running
    task, _ = _new_task(robot, state, [0, 1, 0], intervals=40)
    new = tj.splice(old, at=at, task=task).results[1]
    assert new.feasible
    check = new.trajectory.check(1000.0)
    t = np.arange(0.0, new.trajectory.duration, 1.0 / 2000.0)
    tool = np.array([np.asarray(robot.fk(x))[:3, 3]
                     for x in new.trajectory.spline.evaluate(t, 0)])
    p = np.asarray(task.path.position(0.0))
    sampled = _segment_distance(tool, p, p + [0.0, 0.2, 0.0]).max()
    print(f"fixed N = 40: certified deviation {check.certified_deviation.position:.3g} m, "
          f"sampled {sampled:.3g} m")
    # from rest-spaced waypoints it left the line by 8 mm (sampled)
    assert sampled <= check.certified_deviation.position < 1e-6


def test_a_start_across_the_path_is_refused_before_planning(running):
    robot, old, at, state = running
    task, _ = _new_task(robot, state, [1, 0, 0], tolerance=1e-4)  # the motion is along +y
    v = _tool_speed(robot, old, at)
    t0 = time.perf_counter()
    with pytest.raises(tj.BoundaryStateError, match="across the path") as caught:
        tj.splice(old, at=at, task=task)
    assert time.perf_counter() - t0 < 5.0  # no tolerance search ran
    e = caught.value
    assert e.end == "start" and e.quantity == "path deviation" and e.joint == -1
    assert e.value == pytest.approx(np.hypot(v[1], v[2]), rel=1e-6) and e.excess > 0.1
    # backwards along the path is refused too
    with pytest.raises(tj.BoundaryStateError, match="along it"):
        tj.splice(old, at=at, task=_new_task(robot, state, [0, -1, 0])[0])
    # a start that turns the tool while the path holds its orientation
    turn = np.linalg.pinv(np.asarray(robot.jacobian(state[0]))) @ [0, 0, 0, 0, 0, 0.5]
    with pytest.raises(tj.BoundaryStateError) as turned:
        task.replace(start_velocity=turn)
    assert turned.value.quantity == "orientation deviation"


def test_an_along_path_state_of_an_arc_with_a_turning_tool_is_accepted():
    # an arc whose tool yaws along it: the state moving along it at 0.1 m/s with the matching
    # angular rate (from SciPy's rotations, apart from the core's slerp) is taken, and its
    # time scale starts at 0.1 m/s
    robot = tj.Robot.ur10()
    T0 = np.asarray(robot.fk(SEED))
    p, R = T0[:3, 3], T0[:3, :3]
    end_R = Rotation.from_rotvec([0, 0, 0.3]).as_matrix() @ R
    arc = tj.Arc.from_center(p + [0.0, 0.1, 0.0], [0, 0, 1], 0.8, p, R, end_R)
    path = tj.Path([arc])
    turn = Rotation.from_matrix(end_R @ R.T).as_rotvec() / path.length  # [rad/m], base frame
    twist = np.r_[0.1 * np.asarray(path.tangent(0.0)), 0.1 * turn]
    J = np.asarray(robot.jacobian(SEED))
    qd = np.linalg.solve(J, twist)
    # with the arc's centripetal acceleration 0.1^2 / 0.1 towards its centre (q'' = 0 would
    # accelerate the tool by dJ/dt q' alone, off the arc): J q'' = a - dJ/dt q'
    h = 1e-6
    dJ = (np.asarray(robot.jacobian(SEED + h * qd)) - np.asarray(robot.jacobian(SEED - h * qd)))
    inward = (p + [0.0, 0.1, 0.0] - p) / 0.1
    qdd = np.linalg.solve(J, np.r_[0.1 ** 2 / 0.1 * inward, 0, 0, 0] - dJ @ qd / (2 * h))
    task = tj.Task(robot, path, SEED, intervals=50, duration=2.0, vmax=3.0, amax=10.0,
                   start_velocity=qd, start_acceleration=qdd)
    speed, _, across, turn_across, _ = task.start_path_motion
    assert speed == pytest.approx(0.1, rel=1e-12) and across < 1e-12 and turn_across < 1e-8
    assert task.arc_lengths[1] / (2.0 / 50) == pytest.approx(0.1, rel=0.02)


def test_a_task_at_rest_keeps_the_papers_s_curve_bit_for_bit(running):
    robot, _, _, state = running
    task, _ = _new_task(robot, state, [0, 1, 0], intervals=40)
    s = np.asarray(task.arc_lengths)
    np.testing.assert_array_equal(s[:-1], task.time_scale.evaluate(task.times[:-1])[:, 0])
    moved = task.replace(start_velocity=state[1], start_acceleration=state[2])
    assert not np.array_equal(moved.arc_lengths, s)
    back = moved.replace(start_velocity=np.zeros(6), start_acceleration=np.zeros(6))
    np.testing.assert_array_equal(back.arc_lengths, s)
    np.testing.assert_array_equal(back.waypoints, task.waypoints)
    assert not back.moving and np.all(np.asarray(back.start_path_motion) == 0.0)
