"""Task: waypoints by IK with branch continuity, Task.paper()'s design criteria, replace(), errors."""

import numpy as np
import pytest

import timejerk as tj


def wrap(x):
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


def test_paper_settings_are_table_one(paper):
    assert paper.robot.name == "ur10"
    assert paper.intervals == 100 and paper.duration == 20.0 and paper.degree == 7
    np.testing.assert_array_equal(paper.vmax, np.ones(6))
    np.testing.assert_array_equal(paper.amax, np.full(6, 2.0))
    assert paper.jmax is None
    assert (paper.a, paper.b) == (0.9, 0.1)
    np.testing.assert_allclose(paper.uniform_dt, np.full(100, 0.2), rtol=0, atol=1e-15)
    np.testing.assert_allclose(paper.times, np.linspace(0, 20, 101), rtol=0, atol=1e-14)
    # The weights of the paper's Table II: 0.9 * 20 + 0.1 * 19.3154 = 19.93154.
    e = paper.objective.evaluate(paper.uniform_dt)
    assert e.fitness == pytest.approx(0.9 * 20 + 0.1 * e.jerk, rel=1e-14)


def test_paper_path_is_four_spatial_arcs_and_two_lines(paper):
    segments = paper.path.segments
    kinds = [type(s).__name__ for s in segments]
    assert sorted(kinds) == ["Arc"] * 4 + ["Line"] * 2
    axes = np.array([s.axis for s in segments if isinstance(s, tj.Arc)])
    # Not all in one plane: the arcs' normals are not all parallel.
    assert np.linalg.matrix_rank(axes, tol=1e-6) >= 2
    # Tool orientation varies along the path.
    q = np.array([s.start_orientation for s in segments] + [segments[-1].end_orientation])
    assert np.min(np.abs(q @ q[0])) < np.cos(np.radians(10) / 2)


def test_waypoints_follow_the_time_scale_and_the_path(paper):
    s = paper.arc_lengths
    expected = paper.time_scale.evaluate(paper.times)[:, 0]
    expected[-1] = paper.path.length
    np.testing.assert_allclose(s, expected, rtol=0, atol=1e-12)
    assert s[0] == 0.0 and s[-1] == paper.path.length and np.all(np.diff(s) > 0)
    robot, Q = paper.robot, paper.waypoints
    assert Q.shape == (101, 6)
    poses = paper.path.pose(s)
    fk = robot.fk(Q)
    np.testing.assert_allclose(fk, poses, rtol=0, atol=1e-9)


def test_waypoints_stay_on_one_branch_with_margin(paper):
    robot, Q, s = paper.robot, paper.waypoints, paper.arc_lengths
    assert np.abs(np.diff(Q, axis=0)).max() < paper.max_joint_step
    branches = []
    for q, si in zip(Q, s):
        solutions = robot.ik(paper.path.pose(si))
        match = np.flatnonzero(np.abs(wrap(solutions - q)).max(axis=1) < 1e-7)
        assert match.size == 1
        branches.append(int(match[0]))
    assert len(set(branches)) == 1
    # Margins from the singularities: wrist (q5), elbow (q3), and the arm's manipulability.
    assert np.abs(np.sin(Q[:, 4])).min() > 0.5
    assert np.abs(np.sin(Q[:, 2])).min() > 0.5
    assert min(robot.manipulability(q) for q in Q) > 0.1
    limits = robot.position_limits
    assert np.all(Q >= limits[:, 0]) and np.all(Q <= limits[:, 1])


def test_uniform_trajectory_leaves_the_optimiser_room(paper):
    """Feasible at 20 s with the peak acceleration at 40-80% of amax; the limit binds before 15 s."""
    obj = paper.objective
    e = obj.evaluate(paper.uniform_dt)
    assert e.feasible
    ratio = e.max_acceleration.max() / 2.0
    assert 0.4 <= ratio <= 0.8, ratio
    assert e.max_velocity.max() < 0.5
    assert not obj.evaluate(paper.uniform_dt * 15 / 20).feasible


def test_replace_reuses_waypoints_unless_the_sampling_changes(paper):
    weights = paper.replace(a=1.0, b=0.0)
    assert (weights.a, weights.b) == (1.0, 0.0)
    np.testing.assert_array_equal(weights.waypoints, paper.waypoints)
    e = weights.objective.evaluate(paper.uniform_dt)
    assert e.fitness == pytest.approx(e.total_time, rel=1e-15)
    limits = paper.replace(vmax=[1, 1, 1, 2, 2, 2], jmax=50.0, degree=5)
    np.testing.assert_array_equal(limits.vmax, [1, 1, 1, 2, 2, 2])
    np.testing.assert_array_equal(limits.jmax, np.full(6, 50.0))
    assert limits.degree == 5 and limits.objective.degree == 5
    coarse = paper.replace(intervals=50)
    assert coarse.waypoints.shape == (51, 6)
    np.testing.assert_allclose(coarse.robot.fk(coarse.waypoints), coarse.path.pose(coarse.arc_lengths),
                               atol=1e-9)
    # Re-solving with a new seed on another branch changes the waypoints but not the poses.
    other = paper.robot.ik(paper.path.pose(0.0))
    flipped = paper.replace(initial_configuration=other[0])
    np.testing.assert_allclose(paper.robot.fk(flipped.waypoints), paper.robot.fk(paper.waypoints),
                               atol=1e-9)
    # The original is unchanged (immutability).
    assert paper.a == 0.9 and paper.intervals == 100


def test_replace_and_constructor_reject_bad_values(paper):
    with pytest.raises(ValueError, match="unknown Task setting 'intervalls'"):
        paper.replace(intervalls=10)
    with pytest.raises(ValueError, match=r"vmax\[3\] must be finite and > 0, got -1"):
        paper.replace(vmax=[1, 1, 1, -1, 1, 1])
    with pytest.raises(ValueError, match="vmax must have 6 entries, got 3"):
        paper.replace(vmax=[1, 1, 1])
    with pytest.raises(ValueError, match="intervals must be in"):
        paper.replace(intervals=0)
    with pytest.raises(ValueError, match="intervals must be an integer"):
        paper.replace(intervals=10.5)
    with pytest.raises(ValueError, match="duration must be finite and > 0"):
        paper.replace(duration=-1.0)
    with pytest.raises(ValueError, match="degree must be 3, 5 or 7, got 4"):
        paper.replace(degree=4)
    with pytest.raises(ValueError, match="accel_fraction"):
        paper.replace(accel_fraction=0.7)
    with pytest.raises(ValueError, match="initial_configuration must have 6 entries"):
        tj.Task(paper.robot, paper.path, [0.0] * 5)
    with pytest.raises(ValueError, match=r"initial_configuration\[2\] must be finite"):
        tj.Task(paper.robot, paper.path, [0, 0, np.nan, 0, 0, 0])


def test_unreachable_paths_name_the_waypoint():
    robot = tj.Robot.ur10()
    down = np.diag([1.0, -1.0, -1.0])
    out_of_reach = tj.Path([tj.Line([0.6, 0, 0.3], [2.5, 0, 0.3], down)])
    q0 = robot.ik(out_of_reach.pose(0.0))[0]
    with pytest.raises(tj.UnreachableError, match=r"waypoint \d+ of 0\.\.20 \(s = "):
        tj.Task(robot, out_of_reach, q0, intervals=20)
    # A tight max_joint_step turns any large move into a reported jump.
    line = tj.Path([tj.Line([0.6, -0.3, 0.3], [0.6, 0.3, 0.3], down)])
    q0 = robot.ik(line.pose(0.0))[0]
    with pytest.raises(tj.UnreachableError, match=r"joint \d \(\w+\) jumps .* rad from waypoint"):
        tj.Task(robot, line, q0, intervals=4, max_joint_step=0.01)
    assert tj.Task(robot, line, q0, intervals=40).waypoints.shape == (41, 6)


def test_urdf_robot_tasks_respect_joint_limits():
    """A URDF chain plans like the built-in arm; narrowed base limits make the sweep unreachable."""
    import pathlib

    urdf = (pathlib.Path(__file__).resolve().parents[2] / "third_party" / "ur10" / "ur10.urdf")
    text = urdf.read_text()
    down = np.diag([1.0, -1.0, -1.0])
    arc = tj.Path([tj.Arc.from_center([0, 0, 0.3], [0, 0, 1], np.pi / 2, [0.7, 0, 0.3], down,
                                      down)])
    builtin = tj.Robot.ur10()
    q0 = builtin.ik(arc.pose(0.0), seed=[0, -1.2, 1.5, -1.9, -1.57, 0])
    robot = tj.Robot.from_urdf(text, "base_link", "tool0")
    task = tj.Task(robot, arc, q0, intervals=10)
    reference = tj.Task(builtin, arc, q0, intervals=10)
    np.testing.assert_allclose(task.waypoints, reference.waypoints, atol=1e-7)
    assert np.ptp(task.waypoints[:, 0]) == pytest.approx(np.pi / 2, abs=1e-6)
    first = '<limit lower="-6.283185307179586" upper="6.283185307179586"'
    narrowed = text.replace(first, f'<limit lower="{q0[0] - 0.5}" upper="{q0[0] + 0.5}"', 1)
    with pytest.raises(tj.UnreachableError, match=r"waypoint \d+ of 0\.\.10"):
        tj.Task(tj.Robot.from_urdf(narrowed, "base_link", "tool0"), arc, q0, intervals=10)
