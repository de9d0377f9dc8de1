"""Hostile joint-path files and arguments of the retiming surface: each case raised a traceback,
hung, returned a silently wrong result or named the wrong thing before its fix. Every one is
now a ValueError (or a timejerk.Error) naming the argument, key path or file and the value,
shortened; from the CLI exit 1 or 2 with one line on stderr and nothing written."""

import os
import re

import numpy as np
import pytest

import timejerk as tj
from timejerk import errors
from timejerk.io import ros
from timejerk.io.joint_limits import read_joint_limits, urdf_joint_names
from timejerk.io.joint_path import clean_joint_path, read_joint_path, reduce_waypoints
from hostile_support import (NAMES, Q, UR10, write_bag, cli_error, write_csv, joint_state_cdr,
                             never, nothing_written, retime_error, yaml_text)

@pytest.fixture()
def seam(tmp_path):
    return write_csv(tmp_path / "seam.csv")


# ---- tracebacks ----

@pytest.mark.parametrize("key", ["position", "sec"])
def test_yaml_integers_beyond_float_range(tmp_path, key):
    text = yaml_text(Q[:3])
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



def test_a_trajectory_too_long_to_check_is_refused_before_the_check(seam, tmp_path, capsys,
                                                                      monkeypatch):
    out = tmp_path / "out"
    monkeypatch.setattr(tj.Trajectory, "check", never)
    _, line = retime_error(capsys, seam, out, "--vmax", "1e-6", "--amax", "1")
    assert "its check at 1000 Hz needs" in line and "lower the check rate (--check-rate)" in line
    nothing_written(out)


def test_a_last_point_at_sec_2_63_is_refused(tmp_path):
    file = tmp_path / "p.yaml"
    file.write_text(yaml_text(Q[:3]).replace("{sec: 2,", f"{{sec: {2**63},"))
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


def test_an_empty_joint_state_topic(tmp_path):
    bag = write_bag(tmp_path / "b", "/joint_states", ros.JOINT_STATE, [])
    with pytest.raises(ValueError, match="/joint_states: the topic holds no messages"):
        read_joint_path(bag)


@pytest.mark.parametrize("msgtype", [ros.TRAJECTORY, ros.JOINT_STATE])
def test_undecodable_cdr(tmp_path, msgtype):
    good = bytes(joint_state_cdr(Q[0]))
    length = (2**31 - 1).to_bytes(4, "little")
    for k, data in enumerate([b"\x00\x01garbage", good[:12] + length + good[16:]]):
        bag = write_bag(tmp_path / f"b{k}", "/t", msgtype, [data])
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
        ["a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9]"] + [
            f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]) + \
        "}\njoint_limits:\n  " + NAMES[0] + ":\n    max_velocity: *a8\n"
    file = tmp_path / "joint_limits.yaml"
    file.write_text(text)
    with pytest.raises(ValueError, match="joint_limits.yaml: YAML refused: more than"):
        read_joint_limits(file, NAMES)


def test_shown_values_are_short_whatever_their_size():
    assert len(errors.shown(list(range(10**6)))) <= errors.MAX_SHOWN
    assert len(errors.shown("x" * 10**7)) <= errors.MAX_SHOWN
    assert len(errors.shown(np.zeros((1000, 1000)))) <= errors.MAX_SHOWN
    assert len(errors.shown(10**4000)) <= errors.MAX_SHOWN
    assert errors.shown(np.float64(1.5)) == "1.5" and errors.shown([1.0, 2]) == "[1.0, 2]"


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
    file = write_csv(tmp_path / "ten.csv", Q[:10])
    out = tmp_path / "out"
    monkeypatch.setattr(tj.Trajectory, "check", never)  # 316 s and a 2 GB CSV before
    monkeypatch.setattr(tj.Trajectory, "sample", never)
    _, line = retime_error(capsys, file, out, "--vmax", "1e-4", "--amax", "1")
    assert "samples, more than the 2e+06 allowed" in line
    nothing_written(out)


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
    file, out = write_csv(tmp_path / "dense.csv", q), tmp_path / "out"
    _, line = cli_error(capsys, "retime", file, "--robot", "ur10", "--vmax", "1", "--amax", "1",
                   "--reduce-tolerance", "1e-9", "--quiet", "--out", out)
    assert f"{cap + 1} waypoints (after reduce_tolerance 1e-09), more than the {cap}" in line
    assert "--reduce-tolerance" in line and calls == [1, 1]
    nothing_written(out)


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
    _, line = retime_error(capsys, file, out)
    assert "line 1 column 3" in line
    nothing_written(out)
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
    _, line = retime_error(capsys, seam, out, "--vmax", "1", "--amax", "1", "--a", "0", "--b", "0")
    assert "a and b are both 0" in line
    nothing_written(out)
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
