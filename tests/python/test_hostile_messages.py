"""Hostile joint-path files and arguments of the retiming surface, continued: inputs that
raised the wrong error class or an unclear message before their fix, and the one number reader
and the one YAML reader every file goes through. Each is now a ValueError (or a timejerk.Error)
naming the argument, key path or file and the value; from the CLI exit 1 or 2 with one line on
stderr and nothing written."""

import dataclasses
import math
import os
import re

import numpy as np
import pytest

import timejerk as tj
from timejerk.cli import main
from timejerk.io import ros
from timejerk.io.joint_limits import read_joint_limits
from timejerk.io.joint_path import clean_joint_path, read_joint_path, reduce_waypoints
from hostile_support import (NAMES, Q, STORE, UR10, write_bag, cli_error, write_csv, never,
                             nothing_written, retime_error)

@pytest.fixture()
def seam(tmp_path):
    return write_csv(tmp_path / "seam.csv")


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
    monkeypatch.setattr(tj.Trajectory, "check", never)  # refused before the check and the
    monkeypatch.setattr(tj.certify.controller, "certify_controller", never)  # refinement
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
    _, line = retime_error(capsys, seam, out, *extra)
    assert re.search(match, line), line
    assert "dt[" not in line
    nothing_written(out)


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
        _, line = retime_error(capsys, seam, out, "--vmax", "1", "--amax", "1", "--knot-rate",
                          "1e-300")
    assert line.startswith("timejerk retime: --knot-rate must be at least 0.001 Hz")
    nothing_written(out)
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
    bag = write_bag(tmp_path / "b", "/chatter", "std_msgs/msg/String", [text])
    with pytest.raises(ValueError, match=r"no trajectory_msgs/msg/JointTrajectory or "
                                         r"sensor_msgs/msg/JointState topic; the bag has "
                                         r"/chatter \(std_msgs/msg/String\)"):
        read_joint_path(bag)


def test_urdf_errors_name_the_option(seam, tmp_path, capsys):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/></robot")
    for urdf in (bad, tmp_path / "missing.urdf"):
        _, line = cli_error(capsys, "retime", seam, "--urdf", urdf, "--base", "a", "--tip", "b",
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
    _, line = retime_error(capsys, seam, out, "--vmax", "1", "--amax", "1", "--export", "csv")
    assert f"cannot write {out / 'seam.csv'}: Permission denied" in line
    assert ".tmp" not in line


def test_a_file_named_dot_csv_and_duplicate_joint_names(tmp_path):
    file = write_csv(tmp_path / ".csv")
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
