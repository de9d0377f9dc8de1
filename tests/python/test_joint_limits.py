"""MoveIt joint_limits.yaml: limits, scaling factors, and errors that suggest the near miss."""

import math

import numpy as np
import pytest

from timejerk.io.joint_limits import parse_joint_limits, read_joint_limits, urdf_joint_names

NAMES = ["panda_joint1", "panda_joint2", "panda_joint3"]
FILE = """\
# MoveIt config: joint_limits.yaml
default_velocity_scaling_factor: 0.5
default_acceleration_scaling_factor: 0.25
joint_limits:
  panda_joint1:
    has_velocity_limits: true
    max_velocity: 2.175
    has_acceleration_limits: true
    max_acceleration: 3.75
    has_jerk_limits: true
    max_jerk: 7500
  panda_joint2:
    has_velocity_limits: true
    max_velocity: 2.0
    has_acceleration_limits: false
    max_acceleration: 0
    has_position_limits: true
    min_position: -1.7628
    max_position: 1.7628
  panda_finger_joint1:
    has_velocity_limits: true
    max_velocity: 0.2
"""


def test_the_file_is_read_and_scaled_like_moveit(tmp_path):
    path = tmp_path / "joint_limits.yaml"
    path.write_text(FILE)
    lim = read_joint_limits(path, NAMES, other_joints=["panda_finger_joint1"])
    assert (lim.velocity_scaling, lim.acceleration_scaling) == (0.5, 0.25)
    assert np.allclose(lim.vmax, [0.5 * 2.175, 1.0, math.inf])
    assert np.allclose(lim.amax, [0.25 * 3.75, math.inf, math.inf])  # has_...: false ignores 0
    assert np.allclose(lim.jmax, [7500, math.inf, math.inf])  # jerk is not scaled
    assert np.allclose(lim.lower, [-math.inf, -1.7628, -math.inf])
    assert lim.has("vmax").tolist() == [True, True, False]
    # the caller's factors replace the file's defaults
    lim = read_joint_limits(path, NAMES, other_joints=["panda_finger_joint1"],
                            velocity_scaling=1.0, acceleration_scaling=0.1)
    assert np.allclose(lim.vmax[:2], [2.175, 2.0]) and np.isclose(lim.amax[0], 0.375)


def test_ros2_parameter_nesting_and_defaults():
    data = {"robot_description_planning": {"joint_limits": {
        "j": {"has_velocity_limits": True, "max_velocity": 1}}}}
    lim = parse_joint_limits(data, ["j"])
    assert lim.vmax.tolist() == [1.0] and lim.velocity_scaling == 1.0
    assert lim.jmax_or_none is None


@pytest.mark.parametrize("data, match", [
    ({"joint_limits": {"panda_joint_1": {}}}, "unknown joint 'panda_joint_1'; did you mean "
                                              "'panda_joint1'"),
    ({"joint_limits": {"panda_finger_joint1": {}}}, "unknown joint 'panda_finger_joint1'"),
    ({"joint_limits": {"panda_joint1": {"max_velocty": 1}}}, "did you mean 'max_velocity'"),
    ({"joint_limit": {}}, "unknown key 'joint_limit'; did you mean 'joint_limits'"),
    ({"joint_limits": {"panda_joint1": {"has_velocity_limits": "yes", "max_velocity": 1}}},
     "has_velocity_limits must be true or false"),
    ({"joint_limits": {"panda_joint1": {"has_velocity_limits": True}}}, "max_velocity is missing"),
    ({"joint_limits": {"panda_joint1": {"has_jerk_limits": True, "max_jerk": -1}}},
     r"panda_joint1.max_jerk must be > 0, got -1"),
    ({"joint_limits": {"panda_joint1": {"has_position_limits": True, "min_position": 1,
                                        "max_position": 0}}}, "must be below max_position"),
    ({"default_velocity_scaling_factor": 1.5}, r"default_velocity_scaling_factor must be a "
                                               r"number in \(0, 1\], got 1.5"),
    ({"joint_limits": [1, 2]}, "must map joint names"),
    ([1], "must be a mapping"),
])
def test_errors_name_the_key_and_suggest_the_near_miss(data, match):
    with pytest.raises(ValueError, match=match):
        parse_joint_limits(data, NAMES)


def test_scaling_arguments_are_checked():
    with pytest.raises(ValueError, match="velocity_scaling"):
        parse_joint_limits({}, NAMES, velocity_scaling=0)
    with pytest.raises(ValueError, match="acceleration_scaling"):
        parse_joint_limits({}, NAMES, acceleration_scaling=True)


def test_unreadable_files(tmp_path):
    with pytest.raises(ValueError, match="cannot read"):
        read_joint_limits(tmp_path / "missing.yaml", NAMES)
    bad = tmp_path / "bad.yaml"
    bad.write_text("joint_limits: [\n")
    with pytest.raises(ValueError, match="not valid YAML"):
        read_joint_limits(bad, NAMES)


def test_urdf_joint_names_lists_every_joint():
    urdf = ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed">'
            '<parent link="a"/><child link="b"/></joint></robot>')
    assert urdf_joint_names(urdf) == ["j"]
    with pytest.raises(ValueError, match="urdf"):
        urdf_joint_names("<robot")


def test_task_files_take_joint_limits_yaml(tmp_path):
    import re

    import timejerk as tj

    text = tj.dump_task(tj.Task.paper())
    (tmp_path / "joint_limits.yaml").write_text("joint_limits:\n" + "".join(
        f"  {name}:\n    has_acceleration_limits: true\n    max_acceleration: {1.5 + j}\n"
        for j, name in enumerate(tj.Robot.ur10().joint_names)))
    body = text.replace("[limits]\n", "[limits]\njoint_limits = \"joint_limits.yaml\"\n"
                        "acceleration_scaling = 0.5\n", 1)
    body = re.sub(r"\namax = .*\n", "\n", body, count=1)  # amax from the yaml
    (tmp_path / "task.toml").write_text(body)
    task = tj.load_task(tmp_path / "task.toml")
    assert np.array_equal(task.vmax, np.full(6, 1.0))  # [limits] vmax, not scaled (factor 1)
    assert np.allclose(task.amax, 0.5 * (1.5 + np.arange(6)))
    assert task.jmax is None
    # [limits]' own amax wins over the file's, and is scaled too
    both = text.replace("[limits]\n", "[limits]\njoint_limits = \"joint_limits.yaml\"\n"
                        "acceleration_scaling = 0.5\n", 1)
    assert np.allclose(tj.taskfile.parse_task_file(both, tmp_path).task.amax, 1.0)


def test_task_file_joint_limits_errors_name_the_key(tmp_path):
    import timejerk as tj

    text = tj.dump_task(tj.Task.paper())
    bad = text.replace("[limits]\n", "[limits]\njoint_limit = \"x.yaml\"\n", 1)
    with pytest.raises(ValueError, match="did you mean `limits.joint_limits`"):
        tj.taskfile.parse_task_file(bad, tmp_path)
    missing = text.replace("[limits]\n", "[limits]\njoint_limits = \"missing.yaml\"\n", 1)
    with pytest.raises(ValueError, match="joint_limits: cannot read"):
        tj.taskfile.parse_task_file(missing, tmp_path)
