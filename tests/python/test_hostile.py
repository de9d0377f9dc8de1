"""Hostile values found by the reliability review: overflowing norms, huge seeds,
integers beyond C int, complex arrays, NaN objectives, overflowing boxes and S-curve limits,
misleading messages, and Ctrl-C during task building. Each case failed before its fix."""

import math
import pathlib
import signal
import time

import numpy as np
import pytest

import timejerk as tj
import timejerk.testing
from timejerk.taskfile import parse_task_file

TASKS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "tasks"
UR10_URDF = TASKS.parents[1] / "third_party" / "ur10" / "ur10.urdf"
PAPER_TEXT = (TASKS / "paper_ur10.toml").read_text(encoding="utf-8")


def test_huge_and_tiny_quaternions_normalise():
    for scale in (1e300, 1e154, 1e-300):
        line = tj.Line([0, 0, 0], [1, 0, 0], [scale] * 4)
        np.testing.assert_allclose(line.start_orientation, [0.5] * 4, atol=1e-15)
    with pytest.raises(ValueError, match=r"Line: end must have coordinates within \+-1e\+06 m"):
        tj.Line([0, 0, 0], [1e300, 0, 0])


def test_task_file_orientation_scale_does_not_flip_the_tool():
    # [1e200, 0, 0, 0] (tool down) was planned with the tool up: its norm overflowed
    given = "orientation = [1.0, 0.0, 0.0, 0.0]"
    assert given in PAPER_TEXT
    reference = parse_task_file(PAPER_TEXT, TASKS).task
    for q in ("[1e200, 0, 0, 0]", "[1e-300, 0, 0, 0]", "[1.7e308, 0, 0, 0]"):
        task = parse_task_file(PAPER_TEXT.replace(given, f"orientation = {q}", 1), TASKS).task
        np.testing.assert_array_equal(task.waypoints, reference.waypoints)


@pytest.mark.parametrize("arm", ["ur3", "ur10e"])
@pytest.mark.parametrize("q6", [1e15, 1e17, -1e300, 1.7e308])
def test_ik_with_a_huge_seed_reaches_the_pose(arm, q6):
    robot = getattr(tj.Robot, arm)()
    q = np.array([0.3, -1.2, 1.1, -0.7, 1.4, 0.2])
    seed = q.copy()
    seed[5] = q6
    solution = robot.ik(robot.fk(q), seed)
    np.testing.assert_allclose(robot.fk(solution), robot.fk(q), atol=1e-12)


def test_ints_beyond_c_int_are_value_errors():
    spline = tj.JointSpline(np.zeros((3, 2)), [1.0, 1.0])
    for call, name in ((lambda: tj.JointSpline(np.zeros((3, 2)), [1.0, 1.0], 2**31), "degree"),
                       (lambda: spline.evaluate(0.5, 2**31), "derivative"),
                       (lambda: spline.max_abs(2**40), "derivative"),
                       (lambda: spline.bernstein(2**31, 0, 0), "joint"),
                       (lambda: tj.TimeJerkObjective(np.zeros((3, 2)), [1.0], [2.0],
                                                     degree=2**31), "degree"),
                       (lambda: tj.testing.BenchmarkFunction(
                           tj.testing.BenchmarkFunctionKind.sphere, 2**31), "dimension")):
        with pytest.raises(ValueError, match=f"{name} is out of range, got"):
            call()


def test_complex_arrays_are_rejected_not_cut_to_real():
    robot = tj.Robot.ur10()
    with pytest.raises(ValueError, match="q must be an array of real numbers, got a complex"):
        robot.fk(np.zeros(6) + 1j)
    with pytest.raises(ValueError, match="must be an array of real numbers"):
        robot.fk([0, 0, 0, 0, 0, 1j])
    path = tj.Task.paper().path
    with pytest.raises(ValueError, match="must be an array of real numbers"):
        path.position(np.array([0.1 + 1j]))


def test_nan_objectives_are_not_feasible_and_nan_violations_are_errors():
    swarm = tj.ParticleSwarm(tj.SwarmOptions(particles=8, iterations=3, seed=1,
                                                initialization=tj.Initialization.box))
    r = swarm.minimize(lambda x: math.nan, [0.0], [1.0])
    assert r.fitness == math.inf and not r.feasible
    with pytest.raises(ValueError, match=r"violation nan \(must be >= 0\)"):
        swarm.minimize(lambda x: (float(x[0]), math.nan), [0.0], [1.0])


def test_a_box_whose_width_overflows_is_a_value_error():
    swarm = tj.ParticleSwarm(tj.SwarmOptions(particles=8, iterations=3, seed=1,
                                                initialization=tj.Initialization.box))
    with pytest.raises(ValueError, match=r"hi\[0\] - lo\[0\] must be finite"):
        swarm.minimize(lambda x: float(x[0] ** 2), [-1e308], [1e308])


def test_scurve_with_huge_limits_stays_below_vmax():
    s = tj.SCurve(1.0, 1e12, 1e300, 1e300)
    t = np.linspace(0.0, s.duration, 1001)
    assert np.abs(s.evaluate(t)[:, 1]).max() <= 1e12 * (1 + 1e-12)
    assert s.duration == pytest.approx(1e-12, rel=1e-9)


def test_messages_say_what_is_wrong():
    with pytest.raises(ValueError, match="duration 1e[+]300 s is too long for distance 1"):
        tj.SCurve.with_duration(1.0, 1e300)
    with pytest.raises(ValueError, match=r"dt\[0\] must be in \[1e-30, 1e\+30\] s, got 1e-300"):
        tj.JointSpline(np.zeros((3, 2)), [1e-300] * 2)
    objective = tj.TimeJerkObjective(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]]), [1.0], [2.0])
    for gradient in (False, True):
        with pytest.raises(ValueError, match=r"dt\[0\] must be in \[1e-30, 1e\+30\] s, got 1e-300"):
            objective.evaluate([1e-300] * 2, gradient=gradient)


def test_ctrl_c_stops_task_building():
    # 100,000 URDF waypoints take ~18 s of numeric IK, which ignored SIGINT before
    robot = tj.Robot.from_urdf(UR10_URDF, "base_link", "tool0")
    task = tj.Task.paper().replace(robot=robot)

    def interrupt(*_):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, interrupt)
    try:
        start = time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, 0.2)
        with pytest.raises(KeyboardInterrupt):
            task.replace(intervals=100_000)
        assert time.monotonic() - start < 5.0
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    with pytest.raises(ValueError, match=r"intervals must be in \[1, 100000\], got 1000000"):
        task.replace(intervals=1_000_000)
