"""The certified Cartesian deviation of FK(q(t)) from the path (beyond the paper): never below
the deviation sampled densely, at most 2x above it, on random tangent-continuous paths; a
tolerance picks N; the task file and CLI keys."""

import math

import numpy as np
import pytest

import timejerk as tj

DOWN = np.diag([1.0, -1.0, -1.0])  # tool z pointing down


def _rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def random_task(rng, intervals=20):
    """A random line/arc chain (tangent-continuous, orientation slerped) in the UR10's reach."""
    p = np.array([0.55, -0.35, 0.15]) + rng.uniform(-0.05, 0.05, 3)
    heading = rng.normal(size=3)
    heading[2] *= 0.3
    heading /= np.linalg.norm(heading)
    orientation = DOWN
    segments = []
    for k in range(int(rng.integers(1, 4))):
        end_orientation = _rotation(rng.normal(size=3), rng.uniform(0.0, 0.3)) @ orientation
        if rng.random() < 0.5:
            end = p + rng.uniform(0.08, 0.2) * heading
            seg = tj.Line(p, end, orientation, end_orientation)
        else:
            normal = np.cross(heading, rng.normal(size=3))
            normal /= np.linalg.norm(normal)
            radius = rng.uniform(0.08, 0.3)
            center = p + radius * normal
            axis = np.cross(normal, heading)  # travel starts along heading
            seg = tj.Arc.from_center(center, axis, rng.uniform(0.4, 1.4), p, orientation,
                                     end_orientation)
        segments.append(seg)
        p = np.asarray(seg.end)
        heading = np.asarray(seg.tangent(seg.length))
        orientation = end_orientation
    seed = np.array([2.02, -0.85, 1.62, 0.81, 1.57, 0.45])
    duration = float(rng.uniform(2.0, 6.0))
    return tj.Task(tj.Robot.ur10(), tj.Path(segments), seed, intervals=intervals,
                   duration=duration, vmax=3.0, amax=10.0, max_joint_step=0.6)


def test_reach_bounds_bound_the_jacobian_columns():
    robot = tj.Robot.ur10()
    C = tj.reach_bounds(robot)
    rng = np.random.default_rng(3)
    assert C[-1] == 0.0  # the flange lies on the last axis of a UR arm
    worst = 0.0
    for _ in range(2000):
        columns = np.linalg.norm(robot.jacobian(rng.uniform(-math.pi, math.pi, 6))[:3], axis=0)
        assert np.all(columns <= C + 1e-12)
        worst = max(worst, float(np.max(columns[:-1] / C[:-1])))
    assert 0.5 < worst <= 1.0 + 1e-12  # a bound (to rounding), and not a loose one


def test_certified_deviation_brackets_the_dense_samples_on_random_paths():
    rng = np.random.default_rng(17)
    checked_cases = 0
    while checked_cases < 8:
        try:
            task = random_task(rng, intervals=int(rng.integers(6, 30)))
        except (tj.Error, ValueError):
            continue  # unreachable or a branch jump: draw another path
        dt = task.uniform_dt * rng.uniform(0.6, 1.4, task.intervals)
        trajectory = tj.Trajectory(task, dt)
        certified = tj.cartesian_deviation(task, trajectory.spline)
        # the position is refined apart from the orientation: the same bound without it
        assert tj.cartesian_deviation(task, trajectory.spline,
                                      orientation=False).position == certified.position
        dense = trajectory.check(20000.0)  # 20 kHz, closest points by golden section
        assert dense.max_position_deviation <= certified.position * (1 + 1e-9) + 1e-12
        assert certified.position <= 2.0 * dense.max_position_deviation + 1e-9
        assert certified.position_attained <= dense.max_position_deviation * 1.001 + 1e-12
        assert dense.max_orientation_deviation <= certified.orientation * (1 + 1e-9) + 1e-9
        assert certified.orientation <= 2.0 * dense.max_orientation_deviation + 1e-8
        checked_cases += 1


def test_check_reports_the_certificate(paper_uniform):
    checked = paper_uniform.trajectory.check()
    d = checked.certified_deviation
    assert checked.max_position_deviation <= d.position <= 2 * checked.max_position_deviation
    assert checked.max_orientation_deviation <= d.orientation
    assert checked.within_tolerance


def test_tolerance_picks_the_smallest_n(paper):
    task = paper.replace(tolerance=1e-4)
    assert task.tolerance == 1e-4 and not task.intervals_fixed
    result = tj.optimize(task, "uniform")
    chosen = result.trajectory.task.intervals
    assert result.deviation.position <= 1e-4
    search = result.interval_search
    assert search.shape[1] == 3 and chosen in search[:, 0]
    # the N just below the chosen one, if tried, failed; brute force over the neighbours
    below = paper.replace(intervals=int(chosen * 0.9))
    d = tj.cartesian_deviation(below, tj.optimize(below, "uniform").trajectory.spline)
    assert d.position > 1e-4
    assert result.trajectory.check().within_limits


def test_explicit_intervals_override_the_tolerance(paper):
    task = paper.replace(intervals=40, tolerance=1e-9)
    assert task.intervals_fixed
    result = tj.optimize(task, "uniform")
    assert result.trajectory.task.intervals == 40 and result.interval_search.size == 0
    assert not result.trajectory.check().within_tolerance
    from timejerk.certify.check import check
    with pytest.raises(tj.TrajectoryLimitError, match="tolerance"):
        check(result)


@pytest.mark.parametrize("value", [0.0, -1e-4, float("nan")])
def test_bad_tolerances_name_the_key(paper, value):
    with pytest.raises(ValueError, match="tolerance"):
        paper.replace(tolerance=value)


def test_task_file_round_trips_the_tolerances(paper, tmp_path):
    task = paper.replace(tolerance=5e-5, orientation_tolerance=1e-3)
    text = tj.dump_task(task)
    assert "tolerance = 5e-05" in text and "intervals" not in text.split("[timing]")[1].split("[")[0]
    from timejerk.taskfile import parse_task_file
    back = parse_task_file(text).task
    assert back.tolerance == 5e-5 and back.orientation_tolerance == 1e-3
    assert not back.intervals_fixed
    fixed = paper.replace(intervals=50, tolerance=5e-5)
    again = parse_task_file(tj.dump_task(fixed)).task
    assert again.intervals == 50 and again.intervals_fixed and again.tolerance == 5e-5
