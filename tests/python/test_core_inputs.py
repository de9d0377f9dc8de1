"""Binding-level input handling found by the C++ review: values that used to raise RuntimeError
("Unable to cast"), be rejected although valid (NumPy scalars), or be accepted although
malformed (bools, negative weights), and results that came out wrong at the edges."""

import numpy as np
import pytest

import timejerk as tj


def test_task_settings_accept_numpy_scalars(paper):
    task = paper.replace(intervals=np.int64(50), duration=np.float32(18.0), degree=np.int32(5))
    assert (task.intervals, task.duration, task.degree) == (50, 18.0, 5)
    assert task.waypoints.shape == (51, 6)


@pytest.mark.parametrize("name, value, message", [
    ("intervals", 10**10, "intervals is out of range, got 10000000000"),
    ("intervals", True, "intervals must be an integer, got True"),
    ("intervals", 2.0, "intervals must be an integer, got 2.0"),
    ("duration", 10**400, "duration must be a number representable as a float, got 1000"),
    ("duration", True, "duration must be a number, got True"),
    ("duration", "1", "duration must be a number, got '1'"),
    ("a", [0.5], "a must be a number, got [0.5]"),
    ("a", -1.0, "a must be >= 0, got -1"),
    ("b", -0.5, "b must be >= 0, got -0.5"),
    ("robot", 5, "robot must be a timejerk.Robot, got 5"),
    ("path", "line", "path must be a timejerk.Path, got 'line'"),
])
def test_task_settings_reject_malformed_values_with_value_error(paper, name, value, message):
    with pytest.raises(ValueError) as error:
        paper.replace(**{name: value})
    assert str(error.value).startswith(message)


def test_task_constructor_rejects_negative_weights(paper):
    with pytest.raises(ValueError, match="a must be >= 0, got -1"):
        tj.Task(paper.robot, paper.path, paper.initial_configuration, a=-1.0)


def test_evaluate_batch_caps_threads(paper):
    objective = paper.objective
    rows = np.tile(paper.uniform_dt, (3, 1))
    with pytest.raises(ValueError, match="threads must be <= 256, got 257"):
        objective.evaluate_batch(rows, threads=257)
    batch = objective.evaluate_batch(rows, threads=256)
    np.testing.assert_array_equal(batch.fitness, objective.evaluate_batch(rows).fitness)


def test_overflowing_spline_is_an_error_not_a_feasible_point():
    # Before: jerk and fitness NaN, max_velocity 0 and feasible=True.
    waypoints = np.array([[0.0], [1e306], [0.0]])
    objective = tj.TimeJerkObjective(waypoints, 1.0, 2.0)
    with pytest.raises(tj.Error, match="the spline of joint 0 is not finite"):
        objective.evaluate([1.0, 1.0])
    with pytest.raises(tj.Error, match="not finite"):
        tj.JointSpline(waypoints, [1.0, 1.0])
    with pytest.raises(ValueError, match=r"waypoints\[1, 0\] - waypoints\[0, 0\] must be finite"):
        tj.JointSpline(np.array([[-1e308], [1e308]]), [1.0])


def test_far_seed_still_solves():
    robot = tj.Robot.ur10()
    pose = robot.fk([0.3, -1.2, 1.1, -0.4, 1.0, 0.2])
    q = robot.ik(pose, seed=[1e300] * 6)
    np.testing.assert_allclose(robot.fk(q), pose, atol=1e-9)


@pytest.mark.parametrize("name, value, message", [
    ("particles", True, "SwarmOptions.particles must be an integer, got True"),
    ("particles", 1.5, "SwarmOptions.particles must be an integer, got 1.5"),
    ("iterations", 10**12, "SwarmOptions.iterations is out of range, got 1000000000000"),
    ("c1", True, "SwarmOptions.c1 must be a number, got True"),
    ("c2", "fast", "SwarmOptions.c2 must be a number, got 'fast'"),
])
def test_swarm_options_reject_bools_strings_and_huge_ints_with_value_error(name, value, message):
    # Before: True was taken as 1 (1.0) and the others raised TypeError.
    with pytest.raises(ValueError) as error:
        tj.SwarmOptions(**{name: value})
    assert str(error.value) == message
    options = tj.SwarmOptions()
    with pytest.raises(ValueError) as error:
        setattr(options, name, value)
    assert str(error.value) == message


def test_swarm_options_accept_numpy_scalars():
    options = tj.SwarmOptions(particles=np.int64(7), c1=np.float32(1.5))
    options.iterations = np.int32(9)
    assert (options.particles, options.c1, options.iterations) == (7, 1.5, 9)


def test_evaluate_batch_threads_out_of_range_is_a_value_error(paper):
    with pytest.raises(ValueError, match="threads is out of range"):
        paper.objective.evaluate_batch([paper.uniform_dt], threads=2**40)
