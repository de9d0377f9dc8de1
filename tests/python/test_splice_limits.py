"""What a splice keeps of the running plan beyond v/a/j, and how a Cartesian task meets a moving
start: the torque limits and the dynamics they were planned with (payload, gravity) carry over
to the new part, and a tolerance that a state moving across the path cannot meet is refused at
once instead of doubling N up to the interval cap."""

import numpy as np
import pytest

import timejerk as tj
from timejerk.splice import state_at

PAYLOAD = {"mass": 5.0, "center_of_mass": [0.0, 0.0, 0.05]}


def _torque_ratio(joined, robot):
    s = joined.sample(10_000.0)
    tau = tj.Dynamics(robot, payload=PAYLOAD).inverse_dynamics(s.q, s.qd, s.qdd)
    return np.max(np.abs(tau) / robot.effort_limits, axis=0)


@pytest.fixture(scope="module")
def running():
    robot = tj.Robot.ur5()
    s = np.linspace(0.0, 1.0, 11)[:, None]
    q = np.array([0.0, -1.6, 1.4, -1.2, -1.6, 0.0]) + np.array([1.5, 0.6, -0.8, 0.5, 0.6, 0.9]) * s
    old = tj.retime(q, robot, amax=200.0, a=1.0, b=0.0, torque_max="robot", payload=PAYLOAD,
                    knots="waypoints")
    assert old.feasible
    at = 0.4 * old.total_time
    state = state_at(old.trajectory, at)
    new_path = state[0] + np.linspace(0.0, 1.0, 6)[:, None] * [-0.9, -0.7, 0.8, 0.5, -0.5, 0.7]
    return robot, old, at, state, new_path


def test_a_splice_keeps_the_running_torque_limits_and_dynamics(running):
    robot, old, at, state, new_path = running
    joined = tj.splice(old, at=at, path=new_path)
    task = joined.results[-1].trajectory.task
    np.testing.assert_array_equal(task.torque_max, old.trajectory.task.torque_max)
    assert task.payload.mass == PAYLOAD["mass"]
    np.testing.assert_array_equal(task.gravity, old.trajectory.task.gravity)
    assert joined.within_limits
    bound = np.asarray(joined.results[-1].trajectory.check(1000.0).torque_bound)
    assert np.all(bound <= 1.0)
    ratio = _torque_ratio(joined, robot)
    assert ratio.max() <= 1.0 + 1e-6 and ratio.max() > 0.99  # the limit binds, and holds
    np.testing.assert_allclose(state_at(joined.results[-1].trajectory, 0.0), state, atol=1e-9)
    # planned without them (what a splice did before), the same path exceeds the torques
    plain = tj.splice(old, at=at, path=new_path, torque_max=None)
    assert plain.results[-1].trajectory.task.torque_max is None
    assert _torque_ratio(plain, robot).max() > 1.02


def _cartesian_running():
    robot = tj.Robot.ur10()
    seed = np.array([2.02, -0.85, 1.62, 0.81, 1.57, 0.45])
    pose = np.asarray(robot.fk(seed))
    p, R = pose[:3, 3], pose[:3, :3]
    old = tj.optimize(tj.Task(robot, tj.Path([tj.Line(p, p + [0.0, 0.15, 0.0], R, R)]), seed,
                              intervals=20, duration=3.0, vmax=3.0, amax=10.0), "sqp")
    at = 0.5 * old.total_time
    return robot, old, at, state_at(old.trajectory, at)


def test_a_tolerance_a_state_across_the_path_cannot_meet_is_refused_at_once():
    robot, old, at, state = _cartesian_running()
    pose = np.asarray(robot.fk(state[0]))
    p, R = pose[:3, 3], pose[:3, :3]
    tool_velocity = robot.jacobian(state[0])[:3] @ state[1]
    assert abs(tool_velocity[1]) > 0.1  # moving along y, the new line goes up z
    across = tj.Task(robot, tj.Path([tj.Line(p, p + [0.0, 0.0, 0.1], R, R)]), state[0],
                     tolerance=1e-4, duration=2.0, vmax=3.0, amax=10.0)
    # refused before any planning (the tolerance search once doubled N up to the 100,000
    # intervals cap on it, which took minutes)
    with pytest.raises(tj.BoundaryStateError, match="across the path") as info:
        tj.splice(old, at=at, task=across)
    assert info.value.quantity == "path deviation" and info.value.end == "start"
    assert info.value.value == pytest.approx(np.hypot(tool_velocity[0], tool_velocity[1]),
                                             rel=1e-9)


def test_a_free_splice_keeps_the_torque_limits(running):
    # path_tolerance=None: the limits' free motion knows v/a/j only; the dt optimiser then
    # times it within the running plan's torques
    robot, old, at, state, new_path = running
    joined = tj.splice(old, at=at, path=new_path[-1], path_tolerance=None)
    task = joined.results[-1].trajectory.task
    np.testing.assert_array_equal(task.torque_max, old.trajectory.task.torque_max)
    assert joined.within_limits
    assert _torque_ratio(joined, robot).max() <= 1.0 + 1e-6
    end = joined.evaluate(np.array([joined.duration]))
    np.testing.assert_allclose(end[0], new_path[-1], atol=1e-9)
