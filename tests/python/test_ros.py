"""ROS 2 exports (JointTrajectory YAML and rosbag2) read back by PyYAML and rosbags, and the
readers of ROS files."""

import numpy as np
import pytest
import yaml
from rosbags.rosbag2 import Reader, Writer
from rosbags.typesys import Stores, get_typestore

import timejerk as tj
from timejerk.certify import controller as ctl
from timejerk.io import ros
from timejerk.io.joint_path import read_joint_path

STORE = get_typestore(Stores.ROS2_HUMBLE)


@pytest.fixture(scope="module")
def result():
    return tj.optimize(tj.Task.paper(), "uniform")


def _assert_points_equal_knots(names, points, knots, robot):
    assert names == robot.joint_names
    assert len(points) == len(knots)
    for k, point in enumerate(points):
        for field, want in (("positions", knots.q), ("velocities", knots.qd),
                            ("accelerations", knots.qdd)):
            assert np.max(np.abs(np.asarray(point[field]) - want[k])) <= 1e-12
        t = point["time_from_start"]
        assert t["sec"] * 10**9 + t["nanosec"] == knots.t_ns[k]


def test_yaml_export_reads_back_equal_to_the_knots(result, tmp_path):
    path = tmp_path / "traj.yaml"
    report = ros.export_ros_yaml(result, path)
    msg = yaml.safe_load(path.read_text())
    assert list(msg) == ["header", "joint_names", "points"]
    assert msg["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
    knots = report.controller.knots
    _assert_points_equal_knots(msg["joint_names"], msg["points"], knots,
                               result.trajectory.task.robot)
    assert report.controller.within_limits and report.check.within_limits
    # the knots are our waypoints, at our trajectory's exact state
    assert np.array_equal(knots.t_ns, np.round(result.trajectory.times * 1e9).astype(np.int64))
    assert np.allclose(knots.q, result.trajectory.waypoints, atol=1e-12)
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left
    back = ros.read_ros_yaml(path)
    assert np.array_equal(back.positions, knots.q)
    assert np.allclose(back.times, knots.t, atol=0)


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_bag_export_reads_back_equal_to_the_knots(result, tmp_path, storage):
    path = tmp_path / "bag"
    topic = "/arm_controller/joint_trajectory"
    report = ros.export_bag(result, path, topic=topic, storage=storage, rate_hz=20.0)
    assert (path / "metadata.yaml").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["bag"]
    with Reader(path) as reader:
        [connection] = reader.connections
        assert (connection.topic, connection.msgtype) == (topic, ros.TRAJECTORY)
        [(_, stamp, raw)] = list(reader.messages())
    assert stamp == 0
    msg = STORE.deserialize_cdr(raw, ros.TRAJECTORY)
    points = [{"positions": p.positions, "velocities": p.velocities,
               "accelerations": p.accelerations,
               "time_from_start": {"sec": p.time_from_start.sec,
                                   "nanosec": p.time_from_start.nanosec}} for p in msg.points]
    knots = report.controller.knots
    _assert_points_equal_knots(list(msg.joint_names), points, knots,
                               result.trajectory.task.robot)
    assert len(knots) == 401  # 20 Hz over 20 s and the end
    back = read_joint_path(path, max_joint_step=None)
    assert np.array_equal(back.positions, knots.q)
    with pytest.raises(FileExistsError, match="exists"):
        ros.export_bag(result, path)
    assert [p.name for p in tmp_path.iterdir()] == ["bag"]


def test_cubic_export_carries_no_accelerations(result, tmp_path):
    path = tmp_path / "cubic.yaml"
    report = ros.export_ros_yaml(result, path, interpolation="cubic")
    point = yaml.safe_load(path.read_text())["points"][3]
    assert point["accelerations"] == [] and len(point["velocities"]) == 6
    assert report.controller.interpolation is ctl.Interpolation.cubic


def test_exports_write_nothing_when_the_trajectory_breaks_a_limit(tmp_path):
    slow = tj.optimize(tj.Task.paper().replace(vmax=0.1), "uniform")
    with pytest.raises(tj.TrajectoryLimitError):
        ros.export_ros_yaml(slow, tmp_path / "x.yaml")
    with pytest.raises(tj.TrajectoryLimitError):
        ros.export_bag(slow, tmp_path / "bag")
    assert list(tmp_path.iterdir()) == []


def test_export_arguments_are_checked(result, tmp_path):
    with pytest.raises(ValueError, match="storage"):
        ros.export_bag(result, tmp_path / "b", storage="rosbag1")
    with pytest.raises(ValueError, match="topic"):
        ros.export_bag(result, tmp_path / "b", topic="no_slash")
    with pytest.raises(ValueError, match="joint_names"):
        ros.export_ros_yaml(result, tmp_path / "y.yaml", joint_names=["a", "b"])
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("text, match", [
    ("joint_names: [a, b]\npoints:\n- postions: [0, 1]\n", "did you mean 'positions'"),
    ("joint_names: [a, b]\npoints:\n- positions: [0, 1, 2]\n", r"points\[0\].positions"),
    ("joint_names: [a, a]\npoints:\n- positions: [0, 1]\n", "duplicates"),
    ("joint_name: [a]\npoints: []\n", "did you mean 'joint_names'"),
    ("joint_names: [a]\npoints:\n- positions: [0]\n  time_from_start: {sec: 1, nanosecs: 2}\n",
     "did you mean 'nanosec'"),
    ("joint_names: [a]\npoints: [positions: [.nan]]\n", "finite"),
    ("[unclosed\n", "not valid YAML"),
])
def test_malformed_yaml_names_the_file_and_key(tmp_path, text, match):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=match) as info:
        ros.read_ros_yaml(path)
    assert str(path) in str(info.value)


def test_action_goal_yaml_is_read(tmp_path):
    path = tmp_path / "goal.yaml"
    path.write_text("trajectory:\n  joint_names: [j1, j2]\n  points:\n"
                    "  - {positions: [0.0, 0.1], time_from_start: {sec: 0, nanosec: 0}}\n"
                    "  - {positions: [0.2, 0.3], time_from_start: {sec: 1, nanosec: 500000000}}\n")
    got = ros.read_ros_yaml(path)
    assert got.joint_names == ["j1", "j2"]
    assert np.array_equal(got.positions, [[0.0, 0.1], [0.2, 0.3]])
    assert np.array_equal(got.times, [0.0, 1.5])


def test_joint_state_bag_is_read_in_the_first_messages_order(tmp_path):
    path = tmp_path / "states"
    types = STORE.types
    JointState, Header, Time = (types["sensor_msgs/msg/JointState"], types["std_msgs/msg/Header"],
                                types["builtin_interfaces/msg/Time"])
    rng = np.random.default_rng(0)
    q = np.cumsum(rng.uniform(0, 0.01, (50, 3)), axis=0)
    with Writer(path, version=9) as writer:
        conn = writer.add_connection("/joint_states", ros.JOINT_STATE, typestore=STORE)
        for k in range(50):
            order = [0, 1, 2] if k == 0 else list(rng.permutation(3))
            msg = JointState(header=Header(stamp=Time(sec=100 + k // 10, nanosec=(k % 10) * 10**8),
                                           frame_id=""),
                             name=[f"j{i}" for i in order], position=q[k, order],
                             velocity=np.zeros(0), effort=np.zeros(0))
            writer.write(conn, 10**9 * k, STORE.serialize_cdr(msg, ros.JOINT_STATE))
    got = ros.read_bag(path)
    assert got.joint_names == ["j0", "j1", "j2"]
    assert np.array_equal(got.positions, q)
    assert np.allclose(got.times, 0.1 * np.arange(50), atol=1e-9)
    with pytest.raises(ValueError, match="topic '/nope'"):
        ros.read_bag(path, topic="/nope")
    with pytest.raises(ValueError, match="not a readable rosbag2"):
        ros.read_bag(tmp_path)


def test_the_readme_ros_example_runs(tmp_path, monkeypatch, capsys):
    import pathlib
    import re

    text = (pathlib.Path(__file__).resolve().parents[2] / "README.md").read_text()
    section = text[text.index("## ROS 2: trajectories out"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("controller (quintic, 101 knots)") and "within limits" in lines[0]
    assert lines[1].startswith("servoj (") and lines[1].endswith("within limits")
    assert read_joint_path(tmp_path / "traj_bag").positions.shape == (101, 6)
    assert read_joint_path(tmp_path / "traj.yaml").positions.shape == (101, 6)
