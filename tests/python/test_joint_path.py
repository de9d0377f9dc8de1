"""Reading and cleaning joint paths (CSV, ROS YAML), and the waypoint reduction."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import timejerk as tj
from timejerk.io import ros
from timejerk.io.joint_path import (clean_joint_path, read_joint_path, reduce_waypoints,
                                 reduction_error)


def test_csv_with_header_merges_duplicates_and_keeps_names(tmp_path):
    path = tmp_path / "path.csv"
    path.write_text("# from my planner\nshoulder,elbow\n0,0\n0.1,0.05\n0.1,0.05\n0.2,0.1\n")
    got = read_joint_path(path)
    assert got.joint_names == ["shoulder", "elbow"]
    assert np.array_equal(got.positions, [[0, 0], [0.1, 0.05], [0.2, 0.1]])
    assert np.array_equal(got.source_index, [0, 1, 3]) and got.times is None


def test_csv_without_header_and_with_times(tmp_path):
    plain = tmp_path / "plain.csv"
    plain.write_text("0,0,0\n0.1,0.2,0.25\n")
    got = read_joint_path(plain)
    assert got.joint_names is None and got.positions.shape == (2, 3)
    timed = tmp_path / "timed.csv"
    timed.write_text("t,a,b\n0,0,0\n0.5,0.1,0.1\n1.5,0.2,0.1\n")
    got = read_joint_path(timed)
    assert got.joint_names == ["a", "b"] and np.array_equal(got.times, [0, 0.5, 1.5])


def test_a_timejerk_csv_export_reads_as_a_joint_path(tmp_path):
    result = tj.optimize(tj.Task.paper(), "uniform")
    path = tmp_path / "samples.csv"
    tj.export_csv(result, path, rate_hz=50)
    got = read_joint_path(path)
    samples = result.trajectory.sample(50)
    assert got.joint_names is None  # q1..qn: positional, so any robot (panda too) reads it
    assert np.array_equal(got.positions, samples.q[got.source_index])
    assert np.array_equal(got.times, samples.t[got.source_index])


def test_yaml_export_reads_as_a_joint_path(tmp_path):
    result = tj.optimize(tj.Task.paper(), "uniform")
    path = tmp_path / "t.yaml"
    ros.export_ros_yaml(result, path)
    got = read_joint_path(path)
    assert got.joint_names == result.trajectory.task.robot.joint_names
    assert np.allclose(got.positions, result.trajectory.waypoints, atol=1e-12)


def test_a_jump_names_the_waypoint_and_the_joint():
    q = np.zeros((5, 3))
    q[1:, 2] = [0.1, 0.2, 0.7, 0.8]
    with pytest.raises(ValueError, match=r"waypoint 3 jumps 0.5 rad on joint 3 \(wrist\)"):
        clean_joint_path(q, ["a", "b", "wrist"], max_joint_step=0.25)
    assert len(clean_joint_path(q, max_joint_step=None)) == 5


@pytest.mark.parametrize("text, match", [
    ("a,b\n0,0\n1,x\n", r"line 3 column 2: 'x' is not a number"),
    ("a,b\n0,0\n1\n", "line 3 has 1 columns, expected 2"),
    ("a,a\n0,0\n1,1\n", "header must name every column once"),
    ("0,0\n0,0\n", "at least 2 distinct"),
    ("0,nan\n1,1\n", "line 1 column 2: 'nan' is not a number"),
    ("t,a\n1,0\n0,1\n", "times decrease at waypoint 1"),
    ("", "no waypoints"),
])
def test_malformed_csv_names_the_file_and_the_line(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=match) as info:
        read_joint_path(path)
    assert str(path) in str(info.value)


def test_unknown_file_kinds_are_rejected(tmp_path):
    with pytest.raises(ValueError, match="does not exist"):
        read_joint_path(tmp_path / "missing.csv")
    (tmp_path / "p.txt2").write_text("0\n1\n")
    with pytest.raises(ValueError, match="is not a .csv"):
        read_joint_path(tmp_path / "p.txt2")


def test_dense_paths_are_read_and_reduced_within_the_tolerance(tmp_path):
    s = np.linspace(0, 1, 3000)
    q = np.stack([np.sin(2 * s), s**2, 0.3 * np.cos(3 * s)], axis=1)
    path = tmp_path / "dense.csv"
    path.write_text("\n".join(",".join(map(repr, row)) for row in q.tolist()) + "\n")
    got = read_joint_path(path)
    assert len(got) == 3000
    kept = reduce_waypoints(got.positions, 1e-4, max_joint_step=0.25)
    assert kept[0] == 0 and kept[-1] == 2999 and 10 < len(kept) < 300
    assert reduction_error(got.positions, kept) <= 1e-4


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(1e-6, 0.1))
def test_reduction_keeps_every_dropped_waypoint_within_the_tolerance(seed, tolerance):
    rng = np.random.default_rng(seed)
    q = np.cumsum(rng.normal(0, 0.02, (200, 4)), axis=0)
    kept = reduce_waypoints(q, tolerance, max_joint_step=0.3)
    assert reduction_error(q, kept) <= tolerance
    assert np.all(np.abs(np.diff(q[kept], axis=0)) <= 0.3)
    assert np.array_equal(kept, np.unique(kept))


def test_duplicates_merge_by_the_one_rule_on_random_streams():
    # The core's distinct_waypoints (used by Task.from_joint_path and clean_joint_path) against
    # the rule written out: keep row 0, then every row with a joint beyond the tolerance from
    # the last row kept. Random streams that hold still, creep within and step past it.
    rng = np.random.default_rng(7)
    for case in range(2000):
        m, n = int(rng.integers(1, 40)), int(rng.integers(1, 8))
        tolerance = float(rng.choice([0.0, 1e-12, 1e-6, 0.01]))
        steps = rng.choice([0.0, 0.5, 1.0, 1.5, 3.0], size=(m, n)) * tolerance
        steps[rng.random(m) < 0.3] += rng.normal(size=n)
        q = np.cumsum(steps, axis=0)
        keep = [0]
        for i in range(1, m):
            if np.max(np.abs(q[i] - q[keep[-1]])) > tolerance:
                keep.append(i)
        assert list(tj._core.distinct_waypoints(q, tolerance)) == keep, case
    with pytest.raises(ValueError, match="tolerance"):
        tj._core.distinct_waypoints(np.zeros((3, 2)), -1.0)
