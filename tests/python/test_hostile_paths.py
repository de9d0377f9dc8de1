"""Hostile joint-path files and arguments of the retiming surface: each case raised a traceback,
hung, returned a silently wrong result or named the wrong thing before its fix. Every one is
now a ValueError (or a timejerk.Error) naming the argument, key path or file and the value,
shortened; from the CLI exit 1 or 2 with one line on stderr and nothing written."""

import dataclasses
import math
import os
import pathlib
import re

import numpy as np
import pytest
from rosbags.rosbag2 import Writer
from rosbags.typesys import Stores, get_typestore

import timejerk as tj
from timejerk.cli import main
from timejerk.io import files, ros
from timejerk.io.joint_limits import read_joint_limits, urdf_joint_names
from timejerk.io.joint_path import clean_joint_path, read_joint_path, reduce_waypoints

STORE = get_typestore(Stores.ROS2_HUMBLE)
UR10 = tj.Robot.ur10()
NAMES = list(UR10.joint_names)
Q = tj.Task.paper().waypoints[::10].copy()  # 11 waypoints of the README's UR10 seam
UR10_URDF = pathlib.Path(__file__).resolve().parents[2] / "third_party" / "ur10" / "ur10.urdf"


def _csv(path, q=Q, header=True):
    path.write_text((",".join(NAMES) + "\n" if header else "") + "\n".join(
        ",".join(map(repr, row)) for row in np.asarray(q).tolist()) + "\n")
    return path


def _yaml(points, names=NAMES):
    return "joint_names: [" + ", ".join(names) + "]\npoints:\n" + "".join(
        f"  - positions: [{', '.join(map(repr, p))}]\n    time_from_start: {{sec: {k}, "
        "nanosec: 0}\n" for k, p in enumerate(np.asarray(points).tolist()))


@pytest.fixture()
def seam(tmp_path):
    return _csv(tmp_path / "seam.csv")


def _cli(capsys, *argv):
    """(exit code, stderr) of `timejerk ...`; asserts one line and no traceback."""
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert code in (1, 2), err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return code, lines[0]


def _retime(capsys, path, out, *extra):
    return _cli(capsys, "retime", path, "--robot", "ur10", "--method", "uniform", "--quiet",
                "--out", out, *extra)


def _nothing_written(out):
    assert not out.exists() or not any(out.iterdir())


# ---- tracebacks ----

@pytest.mark.parametrize("key", ["position", "sec"])
def test_yaml_integers_beyond_float_range(tmp_path, key):
    text = _yaml(Q[:3])
    huge = "9" * 400
    text = text.replace(repr(float(Q[1][2])), huge, 1) if key == "position" else \
        text.replace("{sec: 2,", f"{{sec: {huge},", 1)
    file = tmp_path / "p.yaml"
    file.write_text(text)
    where = r"points\[1\].positions\[2\]" if key == "position" else r"points\[2\].time_from_start.sec"
    with pytest.raises(ValueError, match=where) as error:
        read_joint_path(file)
    assert len(str(error.value)) < 400  # the 400 digits are shortened


@pytest.mark.parametrize("key", ["max_velocity", "min_position"])
def test_joint_limits_integers_beyond_float_range(tmp_path, key):
    file = tmp_path / "joint_limits.yaml"
    entry = ("has_velocity_limits: true\n    max_velocity: " if key == "max_velocity" else
             "has_position_limits: true\n    max_position: 1.0\n    min_position: -")
    file.write_text(f"joint_limits:\n  {NAMES[0]}:\n    {entry}{'9' * 400}\n")
    with pytest.raises(ValueError, match=rf"joint_limits.{NAMES[0]}.{key} must be a number "
                                         "within float range"):
        read_joint_limits(file, NAMES)


def _never(*args, **kwargs):
    raise AssertionError("work that the bound should have refused ran")


def test_a_trajectory_too_long_to_check_is_refused_before_the_check(seam, tmp_path, capsys,
                                                                      monkeypatch):
    out = tmp_path / "out"
    monkeypatch.setattr(tj.Trajectory, "check", _never)
    _, line = _retime(capsys, seam, out, "--vmax", "1e-6", "--amax", "1")
    assert "its check at 1000 Hz needs" in line and "lower the check rate (--check-rate)" in line
    _nothing_written(out)


def test_a_last_point_at_sec_2_63_is_refused(tmp_path):
    file = tmp_path / "p.yaml"
    file.write_text(_yaml(Q[:3]).replace("{sec: 2,", f"{{sec: {2**63},"))
    with pytest.raises(ValueError, match=r"points\[2\].time_from_start.sec must be an integer in "
                                         r"\[0, 2147483647\], got 9223372036854775808"):
        read_joint_path(file)


@pytest.mark.parametrize("text", ["&a {trajectory: *a}", "[" * 5000 + "]" * 5000,
                                  "trajectory:\n" + "".join(" " * k + "- \n"
                                                            for k in range(1, 3000))])
def test_recursive_or_deep_yaml(tmp_path, text):
    file = tmp_path / "p.yaml"
    file.write_text(text)
    with pytest.raises(ValueError, match=r"p.yaml: YAML refused: (alias \*a refers to a value "
                                         r"that contains it|mappings and lists nest more than "
                                         "64 deep)"):
        read_joint_path(file)


def _bag(path, topic, msgtype, payloads, storage="mcap"):
    from rosbags.rosbag2 import StoragePlugin

    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    with Writer(path, version=9, storage_plugin=plugin) as writer:
        conn = writer.add_connection(topic, msgtype, typestore=STORE)
        for k, data in enumerate(payloads):
            writer.write(conn, k * 10**8, data)
    return path


def _joint_state(q, names=NAMES, stamp=0):
    types = STORE.types
    msg = types[ros.JOINT_STATE](
        header=types["std_msgs/msg/Header"](stamp=types["builtin_interfaces/msg/Time"](
            sec=stamp, nanosec=0), frame_id=""),
        name=list(names), position=np.asarray(q, dtype=float), velocity=np.zeros(0),
        effort=np.zeros(0))
    return STORE.serialize_cdr(msg, ros.JOINT_STATE)


def test_an_empty_joint_state_topic(tmp_path):
    bag = _bag(tmp_path / "b", "/joint_states", ros.JOINT_STATE, [])
    with pytest.raises(ValueError, match="/joint_states: the topic holds no messages"):
        read_joint_path(bag)


@pytest.mark.parametrize("msgtype", [ros.TRAJECTORY, ros.JOINT_STATE])
def test_undecodable_cdr(tmp_path, msgtype):
    good = bytes(_joint_state(Q[0]))
    length = (2**31 - 1).to_bytes(4, "little")
    for k, data in enumerate([b"\x00\x01garbage", good[:12] + length + good[16:]]):
        bag = _bag(tmp_path / f"b{k}", "/t", msgtype, [data])
        with pytest.raises(ValueError, match=rf"/t: message 0 is not a valid {msgtype}"):
            read_joint_path(bag)


# ---- hangs ----

@pytest.mark.parametrize("field", ["joint_names", "positions"])
def test_yaml_alias_bomb_in_a_joint_path(tmp_path, field):
    text = "header: {frame_id: &a0 [a, b, c, d, e, f, g, h, i], stamp: {" + ", ".join(
        f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)) + "}}\n"
    if field == "joint_names":
        text += "joint_names: *a8\npoints: [{positions: [1]}]\n"
    else:
        text += f"joint_names: [{NAMES[0]}]\npoints: [{{positions: *a8}}]\n"
    file = tmp_path / "p.yaml"
    file.write_text(text)
    with pytest.raises(ValueError, match="more than 8000000 values after expanding aliases") \
            as error:  # counted while composing: nothing was expanded
        read_joint_path(file)
    assert len(str(error.value)) < 300


def test_yaml_alias_bomb_in_joint_limits(tmp_path):
    text = "cartesian_limits: {" + ", ".join(
        [f"a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]"] + [
            f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]) + \
        "}\njoint_limits:\n  " + NAMES[0] + ":\n    max_velocity: *a8\n"
    file = tmp_path / "joint_limits.yaml"
    file.write_text(text)
    with pytest.raises(ValueError, match="joint_limits.yaml: YAML refused: more than"):
        read_joint_limits(file, NAMES)


def test_shown_values_are_short_whatever_their_size():
    assert len(files.shown(list(range(10**6)))) <= files.MAX_SHOWN
    assert len(files.shown("x" * 10**7)) <= files.MAX_SHOWN
    assert len(files.shown(np.zeros((1000, 1000)))) <= files.MAX_SHOWN
    assert len(files.shown(10**4000)) <= files.MAX_SHOWN
    assert files.shown(np.float64(1.5)) == "1.5" and files.shown([1.0, 2]) == "[1.0, 2]"


def test_a_fifo_urdf_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "robot.urdf"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="is not a regular file"):
        urdf_joint_names(fifo)
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text(f"joint_limits:\n  {NAMES[0]}:\n    has_velocity_limits: false\n")
    with pytest.raises(ValueError, match="urdf: .*robot.urdf.* is not a regular file"):
        tj.retime(Q, UR10, method="uniform", amax=1, joint_limits=limits, urdf=str(fifo))


def test_pareto_points_are_bounded(paper):
    for points in (10**9, 10**5, 1001):
        with pytest.raises(ValueError, match=r"points must be an integer in \[2, 1000\]"):
            tj.pareto(paper, points=points)


def test_a_long_trajectory_is_refused_before_the_check(tmp_path, capsys, monkeypatch):
    file = _csv(tmp_path / "ten.csv", Q[:10])
    out = tmp_path / "out"
    monkeypatch.setattr(tj.Trajectory, "check", _never)  # 316 s and a 2 GB CSV before
    monkeypatch.setattr(tj.Trajectory, "sample", _never)
    _, line = _retime(capsys, file, out, "--vmax", "1e-4", "--amax", "1")
    assert "samples, more than the 2e+06 allowed" in line
    _nothing_written(out)


def test_a_csv_with_too_many_rows_is_refused_while_reading(tmp_path):
    file = tmp_path / "dense.csv"
    rows = np.linspace(0, 1, 200_000)
    file.write_text("a,b\n" + "".join(f"{x!r},{x!r}\n" for x in rows.tolist()))
    with pytest.raises(ValueError, match=r"more than 100001 waypoint rows \(line 100003\)"):
        read_joint_path(file)  # at the row past the cap, not after reading all 200,000


def _dense(count):
    """(count, 6) waypoints on a circle in joints 1-2 [rad]: each is 0.3 (2 pi / count)^2 / 8
    (> 1e-9 rad) off the chord of its neighbours, so reduce_tolerance 1e-9 keeps them all."""
    angle = np.linspace(0.0, 2 * np.pi, count)
    q = np.tile(Q[0], (count, 1))
    q[:, 0] += 0.3 * np.cos(angle)
    q[:, 1] += 0.3 * np.sin(angle)
    return q


def test_the_waypoints_reaching_a_planner_are_capped_before_the_work(tmp_path, capsys,
                                                                    monkeypatch):
    import importlib

    retime_module = importlib.import_module("timejerk.retime")
    cap = retime_module.MAX_PLANNED_WAYPOINTS
    assert cap == 5001
    calls = []
    optimize = retime_module.optimize
    monkeypatch.setattr(retime_module, "optimize",
                        lambda *a, **k: calls.append(1) or optimize(*a, **k))
    q = _dense(cap + 1)
    assert len(reduce_waypoints(q, 1e-9)) == cap + 1
    for method in ("sqp", "hpso", tj.Method.pso):
        with pytest.raises(ValueError, match=re.escape(
                f"q: {cap + 1} waypoints (after reduce_tolerance 1e-09), more than the {cap} the "
                "planners take") + ".*--reduce-tolerance.*coarser path; method 'uniform' times "
                "up to 100001"):
            tj.retime(q, UR10, method=method, vmax=1, amax=1, reduce_tolerance=1e-9)
    assert calls == []  # refused before the planner (and before the Task) was built
    # the cap counts the waypoints kept: a coarser tolerance brings the same path under it
    kept = reduce_waypoints(q, 1e-5)
    assert 10 < len(kept) < cap
    result = tj.retime(q, UR10, method="pso", particles=4, iterations=2, vmax=1, amax=1,
                       reduce_tolerance=1e-5)
    assert calls == [1] and result.trajectory.waypoints.shape == (len(kept), 6)
    # one evaluation, no optimiser: "uniform" takes the task's own cap
    result = tj.retime(q, UR10, method="uniform", vmax=1, amax=1)
    assert result.trajectory.waypoints.shape == (cap + 1, 6) and calls == [1, 1]
    # the CLI: one line that says how to lower the count, nothing written
    file, out = _csv(tmp_path / "dense.csv", q), tmp_path / "out"
    _, line = _cli(capsys, "retime", file, "--robot", "ur10", "--vmax", "1", "--amax", "1",
                   "--reduce-tolerance", "1e-9", "--quiet", "--out", out)
    assert f"{cap + 1} waypoints (after reduce_tolerance 1e-09), more than the {cap}" in line
    assert "--reduce-tolerance" in line and calls == [1, 1]
    _nothing_written(out)


# ---- silent wrong results ----

def test_a_malformed_first_row_is_not_a_header(tmp_path, capsys):
    q = Q[:10]
    text = "\n".join(",".join(map(repr, row)) for row in q.tolist()) + "\n"
    bad = text.replace(repr(float(q[0][2])), repr(float(q[0][2])) + "x", 1)
    file = tmp_path / "p.csv"
    file.write_text(bad)
    with pytest.raises(ValueError, match=rf"p.csv: line 1 column 3: '{float(q[0][2])!r}x' is not a "
                                         "number"):
        read_joint_path(file)
    out = tmp_path / "out"
    _, line = _retime(capsys, file, out)
    assert "line 1 column 3" in line
    _nothing_written(out)
    file.write_text("a,b\x00,c\n1,2,3\n4,5,6\n")
    with pytest.raises(ValueError, match=r"line 1 column 2: 'b\\x00' is neither a number nor a "
                                         "joint name"):
        read_joint_path(file)
    file.write_text("a,b,c\n1,2,3\n4,nan,6\n")
    with pytest.raises(ValueError, match="line 3 column 2: 'nan' is not a number"):
        read_joint_path(file)


def test_complex_and_boolean_waypoints_and_limits_are_refused():
    with pytest.raises(ValueError, match="waypoints must be an .* real numbers, got complex"):
        clean_joint_path(Q + 1j)
    with pytest.raises(ValueError, match="got booleans"):
        clean_joint_path(np.ones((3, 6), dtype=bool))
    mixed = Q.tolist()  # NumPy would promote the boolean to 1.0 in a list of floats
    mixed[2][4] = True
    with pytest.raises(ValueError, match="got booleans"):
        clean_joint_path(mixed)
    from timejerk.io.values import real_array

    with pytest.raises(ValueError, match=re.escape("x[2, 4] must be a number, got a boolean True")):
        real_array(mixed, "x")
    with pytest.raises(ValueError, match=re.escape("x[1] must be a number, got a boolean False")):
        real_array([0.5, False], "x")
    with pytest.raises(ValueError, match="vmax must be one number or 6 numbers, got booleans"):
        tj.retime(Q, UR10, vmax=True, amax=1, method="uniform")
    with pytest.raises(ValueError, match="amax must be one number or 6 numbers, got complex"):
        tj.retime(Q, UR10, vmax=1, amax=1 + 0j, method="uniform")
    with pytest.raises(ValueError, match="jmax must be one number or 6 numbers"):
        tj.retime(Q, UR10, vmax=1, amax=1, jmax=[1, True, 1, 1, 1, 1], method="uniform")


def test_a_and_b_both_zero(seam, tmp_path, capsys):
    with pytest.raises(ValueError, match="a and b are both 0"):
        tj.retime(Q, UR10, vmax=1, amax=1, a=0, b=0, method="uniform")
    with pytest.raises(ValueError, match="a and b are both 0"):
        tj.TimeJerkObjective(Q, [1.0] * 6, [1.0] * 6, a=0.0, b=0.0)
    out = tmp_path / "out"
    _, line = _retime(capsys, seam, out, "--vmax", "1", "--amax", "1", "--a", "0", "--b", "0")
    assert "a and b are both 0" in line
    _nothing_written(out)
    with pytest.raises(ValueError, match="a must be finite"):
        tj.retime(Q, UR10, vmax=1, amax=1, a=float("nan"), method="uniform")


def test_reduce_waypoints_on_its_edge_inputs():
    assert reduce_waypoints(np.arange(5.0)[:, None], 0.1).tolist() == [0, 4]
    with pytest.raises(ValueError, match=r"q must be \(M, n\) waypoints .* got shape \(5,\)"):
        reduce_waypoints(np.arange(5.0), 0.1)
    q = np.column_stack([np.arange(5.0), np.zeros(5)])
    q[2, 1] = np.nan
    with pytest.raises(ValueError, match="q waypoint 2 joint 2 is nan"):
        reduce_waypoints(q, 0.1)


# ---- wrong error class ----

def test_max_joint_step_none_means_no_bound():
    q = np.array([[0.0] * 6, [3.0] * 6, [6.0] * 6])  # 3 rad steps: beyond pi/2
    with pytest.raises(ValueError, match="jumps 3 rad"):
        tj.retime(q, None, vmax=1, amax=1, method="uniform", knots="waypoints",
                  max_joint_step=math.pi / 2)
    for step in (None, math.inf):  # no guard: a joint path's steps are the user's (the default)
        result = tj.retime(q, None, vmax=1, amax=1, method="uniform", knots="waypoints",
                           max_joint_step=step)
        assert np.array_equal(result.trajectory.waypoints, q)
    default = tj.retime(q, None, vmax=1, amax=1, method="uniform", knots="waypoints")
    assert np.array_equal(default.trajectory.waypoints, q)


def test_reduce_waypoints_of_no_waypoints():
    with pytest.raises(ValueError, match=r"M >= 1, n >= 1, got shape \(0, 6\)"):
        reduce_waypoints(np.zeros((0, 6)), 0.1)


@pytest.mark.parametrize("kwargs, match", [
    ({"reduce_tolerance": "0.1"}, "reduce_tolerance must be a number [rad], got a string '0.1'"),
    ({"max_joint_step": "1"}, "max_joint_step must be a number [rad], got a string '1'"),
    ({"max_joint_step": True}, "max_joint_step must be a number [rad], got a boolean True"),
])
def test_strings_for_numbers(kwargs, match):
    with pytest.raises(ValueError, match=match.replace("[", r"\[").replace("]", r"\]")):
        tj.retime(Q, UR10, vmax=1, amax=1, method="uniform", **kwargs)
    with pytest.raises(ValueError, match="tolerance must be a number"):
        reduce_waypoints(Q, "0.1")


@pytest.fixture(scope="module")
def result():
    return tj.retime(Q, UR10, vmax=1, amax=1, method="uniform")


def test_export_bag_timestamp_beyond_int64(result, tmp_path):
    for stamp in (2**64, 2**63, -1, True, 1.5):
        with pytest.raises(ValueError, match="timestamp_ns must be an integer"):
            ros.export_bag(result, tmp_path / "bag", timestamp_ns=stamp)
    assert not (tmp_path / "bag").exists()


def test_sqp_options_take_names_and_list_the_choices():
    assert tj.SqpOptions(algorithm="slsqp").algorithm == tj.SqpAlgorithm.slsqp
    options = tj.SqpOptions()
    options.algorithm = "auglag_lbfgs"
    assert options.algorithm == tj.SqpAlgorithm.auglag_lbfgs
    with pytest.raises(ValueError, match="SqpOptions.algorithm must be one of slsqp, mma, ccsaq, "
                                         "auglag_lbfgs, automatic, got 'foo'"):
        tj.SqpOptions(algorithm="foo")
    with pytest.raises(ValueError, match="SqpOptions.per_joint must be True or False, got 'yes'"):
        tj.SqpOptions(per_joint="yes")
    with pytest.raises(ValueError, match="per_joint must be True or False, got 1"):
        tj.SqpOptions().per_joint = 1
    assert tj.SqpOptions(per_joint=True).per_joint is True


def test_export_ros_yaml_max_deviation_is_checked_first(result, tmp_path, monkeypatch):
    monkeypatch.setattr(tj.Trajectory, "check", _never)  # refused before the check and the
    monkeypatch.setattr(tj.certify.controller, "certify_controller", _never)  # refinement
    for value in (-1, 0, float("nan"), "0.1"):
        with pytest.raises(ValueError, match="max_deviation must be"):
            ros.export_ros_yaml(result, tmp_path / "t.yaml", max_deviation=value)
    with pytest.raises(ValueError, match="max_deviation must be > 0"):
        tj.certify.controller.controller_knots(result, max_deviation=-1)
    assert not (tmp_path / "t.yaml").exists()


# ---- unclear messages ----

@pytest.mark.parametrize("extra, match", [
    (["--vmax", "1e-300", "--amax", "1"], r"vmax of joint 1 \(shoulder_pan_joint\) must be in "
                                          r"\[1e-06, 1e\+09\] rad/s, got 1e-300"),
    (["--vmax", "1", "--amax", "1", "--acceleration-scaling", "1e-300"],
     r"amax of joint 1 .* got 1e-300 \(after the scaling factor 1e-300\)"),
    (["--vmax", "1e308", "--amax", "1e308"], r"vmax of joint 1 .* got 1e\+308"),
])
def test_extreme_limits_are_named_where_given(seam, tmp_path, capsys, extra, match):
    out = tmp_path / "out"
    _, line = _retime(capsys, seam, out, *extra)
    assert re.search(match, line), line
    assert "dt[" not in line
    _nothing_written(out)


def test_extreme_limits_in_joint_limits_yaml_and_sqp_options(tmp_path):
    file = tmp_path / "joint_limits.yaml"
    file.write_text(f"joint_limits:\n  {NAMES[1]}:\n    has_jerk_limits: true\n"
                    "    max_jerk: 1.0e-300\n")
    with pytest.raises(ValueError, match=rf"joint_limits.{NAMES[1]}.max_jerk must be in "
                                         r"\[1e-06, 1e\+15\] rad/s\^3, got 1e-300"):
        read_joint_limits(file, NAMES)
    with pytest.raises(ValueError, match=r"reference_interval x \[box_lo, box_hi\] must stay "
                                         r"within \[1e-30, 1e\+30\] s, got 1e\+300"):
        tj.optimize(tj.Task.paper(), "sqp", sqp=tj.SqpOptions(reference_interval=1e300))


def test_knot_rate_is_named(seam, tmp_path, capsys, result):
    out = tmp_path / "out"
    with _no_warning():
        _, line = _retime(capsys, seam, out, "--vmax", "1", "--amax", "1", "--knot-rate",
                          "1e-300")
    assert line.startswith("timejerk retime: --knot-rate must be at least 0.001 Hz")
    _nothing_written(out)
    with pytest.raises(ValueError, match="rate_hz must be at least 0.001 Hz"):
        ros.export_ros_yaml(result, tmp_path / "t.yaml", rate_hz=1e-300)


class _no_warning:
    def __enter__(self):
        import warnings

        self._catch = warnings.catch_warnings()
        self._catch.__enter__()
        warnings.simplefilter("error")

    def __exit__(self, *exc):
        return self._catch.__exit__(*exc)


@pytest.mark.parametrize("value, match", [(float("nan"), "must be finite"),
                                          (-1e-3, "must be >= 0"), ("0", "must be a number")])
def test_duplicate_tolerance_is_checked(value, match):
    with pytest.raises(ValueError, match=f"duplicate_tolerance {match}"):
        clean_joint_path(Q, duplicate_tolerance=value)


def test_a_bag_without_joint_topics_lists_what_it_has(tmp_path):
    text = STORE.serialize_cdr(STORE.types["std_msgs/msg/String"](data="hi"),
                               "std_msgs/msg/String")
    bag = _bag(tmp_path / "b", "/chatter", "std_msgs/msg/String", [text])
    with pytest.raises(ValueError, match=r"no trajectory_msgs/msg/JointTrajectory or "
                                         r"sensor_msgs/msg/JointState topic; the bag has "
                                         r"/chatter \(std_msgs/msg/String\)"):
        read_joint_path(bag)


def test_urdf_errors_name_the_option(seam, tmp_path, capsys):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/></robot")
    for urdf in (bad, tmp_path / "missing.urdf"):
        _, line = _cli(capsys, "retime", seam, "--urdf", urdf, "--base", "a", "--tip", "b",
                       "--method", "uniform", "--out", tmp_path / "out")
        assert line.startswith(f"timejerk retime: --urdf '{urdf}': "), line
        assert "source" not in line


def test_a_read_only_out_names_the_target(seam, tmp_path, capsys, monkeypatch):
    import tempfile

    def refuse(*args, dir=None, **kwargs):
        raise PermissionError(13, "Permission denied", os.path.join(dir, ".seam.csv.x1y2.tmp"))

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    monkeypatch.setattr(tempfile, "mkdtemp", refuse)
    out = tmp_path / "out"
    _, line = _retime(capsys, seam, out, "--vmax", "1", "--amax", "1", "--export", "csv")
    assert f"cannot write {out / 'seam.csv'}: Permission denied" in line
    assert ".tmp" not in line


def test_a_file_named_dot_csv_and_duplicate_joint_names(tmp_path):
    file = _csv(tmp_path / ".csv")
    assert read_joint_path(file).joint_names == NAMES
    with pytest.raises(ValueError, match="joint_names must be distinct; 'a' appears twice"):
        tj.retime(Q, None, joint_names=["a", "a", "b", "c", "d", "e"], vmax=1, amax=1,
                  method="uniform")
    twice = tmp_path / "twice.csv"
    twice.write_text("a,a\n0,0\n1,1\n")
    with pytest.raises(ValueError, match="'a' appears twice"):
        read_joint_path(twice)


# ---- the one number reader and the one YAML reader ----

@pytest.mark.parametrize("value, match", [
    (True, "must be a number, got a boolean True"), ("1", "must be a number, got a string '1'"),
    (1j, "got a complex number 1j"), (None, "got missing"), (10**400, "within float range"),
    (float("nan"), "must be finite, got nan"), (-np.inf, "must be finite, got -inf"),
    (np.bool_(True), "got a boolean"), ([1.0], "got a list [1.0]")])
def test_number_refuses(value, match):
    from timejerk.io.values import number

    with pytest.raises(ValueError, match=r"^f.yaml: k\[2\] .*" + re.escape(match)):
        number(value, "f.yaml: k[2]")


def test_number_accepts_reals_and_bounds():
    from timejerk.io.values import integer, number

    assert number(np.float32(0.5), "x") == 0.5 and number(np.int64(3), "x") == 3.0
    assert number(2**1000, "x") == float(2**1000)
    with pytest.raises(ValueError, match=r"x must be > 0 \[rad\], got 0"):
        number(0, "x", positive=True, unit="rad")
    with pytest.raises(ValueError, match=r"x must be in \[1, 2\], got 3"):
        number(3, "x", lo=1, hi=2)
    with pytest.raises(ValueError, match=r"n must be an integer in \[0, 10\], got 11"):
        integer(11, "n", 0, 10)
    with pytest.raises(ValueError, match="n must be an integer, got a float 1.0"):
        integer(1.0, "n")


def test_yaml_reader_caps():
    from timejerk.io.yaml_document import load_yaml

    assert load_yaml("a: &x [1, 2]\nb: *x\n", "f") == {"a": [1, 2], "b": [1, 2]}
    assert load_yaml("[" * 63 + "]" * 63, "f") is not None
    with pytest.raises(ValueError, match="f: YAML refused: mappings and lists nest more than 64"):
        load_yaml("[" * 65 + "]" * 65, "f")
    with pytest.raises(ValueError, match="f: 11 characters of YAML, more than the 10 allowed"):
        load_yaml("a: 12345678", "f", max_bytes=10)
    with pytest.raises(ValueError, match="f: not valid YAML"):
        load_yaml("!!python/object/apply:os.system ['true']", "f")
    with pytest.raises(ValueError, match="expected a single document"):
        load_yaml("a: 1\n---\nb: 2\n", "f")


def test_the_check_runs_once_per_run(seam, tmp_path, capsys, monkeypatch):
    calls = []
    check = tj.Trajectory.check

    def counted(self, rate_hz=1000.0):
        calls.append(rate_hz)
        return check(self, rate_hz)

    monkeypatch.setattr(tj.Trajectory, "check", counted)
    code = main(["retime", str(seam), "--robot", "ur10", "--method", "uniform", "--quiet",
                 "--vmax", "1", "--amax", "1", "--out", str(tmp_path / "out"),
                 "--export", "csv,json,yaml,bag"])
    assert code == 0, capsys.readouterr().err
    assert calls == [1000.0]  # run(), export_all and yaml_text each checked before
    assert len(list((tmp_path / "out").iterdir())) == 4


def test_the_controller_knots_are_refined_once_per_run(seam, tmp_path, capsys, monkeypatch):
    from timejerk.certify import controller as ctl

    calls = []
    refine = ctl.controller_knots

    def counted(*args, **kwargs):
        calls.append(args[1:2])
        return refine(*args, **kwargs)

    monkeypatch.setattr(ctl, "controller_knots", counted)
    out = tmp_path / "out"
    code = main(["retime", str(seam), "--robot", "ur10", "--method", "uniform", "--vmax", "1",
                 "--amax", "1", "--knot-rate", "20", "--out", str(out),
                 "--export", "yaml,bag"])
    printed = capsys.readouterr().out
    assert code == 0, printed
    assert calls == [(20.0,)]  # the printed certificate's and the exports' knots (twice before)
    knots = int(printed.split("controller (quintic, ")[1].split(" knots")[0])
    assert f"seam.yaml ({knots} knots)" in printed and f"seam_bag ({knots} knots" in printed
    assert ros.read_ros_yaml(out / "seam.yaml").positions.shape[0] == knots


def test_a_certificate_handed_to_the_export_is_held_to_its_verdict(tmp_path):
    from timejerk.certify import controller as ctl
    from timejerk.io.export import export_all

    result = tj.retime(Q, UR10, method="uniform", vmax=1, amax=1)
    good = ctl.controller_knots(result)
    text, report = ros.yaml_text(result, certificate=good)
    assert report.controller is good and text == ros.yaml_text(result)[0]
    cubic = ctl.controller_knots(result, interpolation="cubic")
    with pytest.raises(ValueError, match="certificate: its knots are cubic, the export quintic"):
        export_all(result, tmp_path / "a", "x", ["yaml"], certificate=cubic)
    other = ctl.controller_knots(tj.retime(Q[:5], UR10, method="uniform", vmax=1, amax=1))
    with pytest.raises(ValueError, match="certificate: its knots do not span this trajectory"):
        export_all(result, tmp_path / "b", "x", ["bag"], certificate=other)
    failed = dataclasses.replace(good, violations=["velocity of joint 1"])
    with pytest.raises(ctl.ControllerLimitError, match="velocity of joint 1"):
        export_all(result, tmp_path / "c", "x", ["yaml"], certificate=failed)
    assert not any((tmp_path / d).exists() for d in "abc")
