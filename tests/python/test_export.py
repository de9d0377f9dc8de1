"""Exports re-read and checked: CSV rows against Trajectory.sample, the JSON record rebuilding the
same trajectory, URScript servoj targets and periods, and the refusal to write an infeasible one."""

import csv
import json
import re

import numpy as np
import pytest

import timejerk
from timejerk import Robot, Task, Trajectory
from timejerk.certify.check import violations
from timejerk.errors import TrajectoryLimitError
from timejerk.io.export import (controller_period, export_all, export_csv, export_json,
                                export_urscript)
from timejerk.io.record import load_trajectory_json, read_trajectory_json

SERVOJ = re.compile(r"^  servoj\(\[([^\]]*)\], 0, 0, ([0-9.e-]+), ([0-9.]+), ([0-9.]+)\)$")


@pytest.fixture(scope="module")
def task(paper):
    return paper.replace(intervals=30)


@pytest.fixture(scope="module")
def result(task):
    return timejerk.optimize(task, "hpso", particles=16, iterations=12, seed=3)


@pytest.fixture(scope="module")
def infeasible(task):
    trajectory = Trajectory(task, 0.3 * task.uniform_dt)
    assert not trajectory.check().within_limits
    return trajectory


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def servoj_lines(path):
    lines = path.read_text().splitlines()
    return lines, [SERVOJ.match(line) for line in lines if line.startswith("  servoj(")]


# ---- CSV ----

@pytest.mark.parametrize("rate", [500.0, 125.0, 333.0])
def test_csv_rows_are_the_samples(tmp_path, result, rate):
    file = tmp_path / "t.csv"
    checked = export_csv(result, file, rate_hz=rate)
    assert checked.within_limits and checked.rate_hz == 1000.0
    header, table = read_csv(file)
    assert header == ["t"] + [f"{k}{j}" for k in ("q", "qd", "qdd", "qddd") for j in range(1, 7)]
    samples = result.trajectory.sample(rate)
    assert table.shape == (len(samples), 25)
    assert len(samples) == int(np.floor(result.total_time * rate + 1e-9)) + 1 + (
        not np.isclose(result.total_time * rate, round(result.total_time * rate)))
    reference = np.column_stack([samples.t, samples.q, samples.qd, samples.qdd, samples.qddd])
    np.testing.assert_array_equal(table, reference)  # shortest round-trip text: exact
    waypoints = result.trajectory.waypoints
    assert table[0, 0] == 0.0 and table[-1, 0] == pytest.approx(result.total_time, abs=1e-12)
    np.testing.assert_allclose(table[0, 1:7], waypoints[0], atol=1e-12)
    np.testing.assert_allclose(table[-1, 1:7], waypoints[-1], atol=1e-12)
    assert np.abs(table[[0, -1], 7:]).max() < 1e-9  # rest to rest: qd = qdd = qddd = 0
    np.testing.assert_allclose(np.diff(table[:-1, 0]), 1.0 / rate, atol=1e-12)
    assert 0 < table[-1, 0] - table[-2, 0] <= 1.0 / rate + 1e-12


def test_csv_velocities_are_derivatives_of_the_positions(tmp_path, result):
    """Independent check of the columns: central differences of q against qd (and qd -> qdd)."""
    file = tmp_path / "t.csv"
    export_csv(result, file, rate_hz=1000.0)
    _, table = read_csv(file)
    h = 1.0 / 1000.0
    for k in range(2):  # q -> qd, qd -> qdd
        x, dx = table[:-1, 1 + 6 * k:7 + 6 * k], table[:-1, 7 + 6 * k:13 + 6 * k]
        fd = (x[2:] - x[:-2]) / (2 * h)
        assert np.abs(fd - dx[1:-1]).max() < 1e-4 * max(1.0, np.abs(dx).max())


# ---- JSON ----

def test_json_rebuilds_the_same_trajectory(tmp_path, result):
    file = tmp_path / "t.json"
    checked = export_json(result, file)
    trajectory = load_trajectory_json(file)
    a, b = trajectory.sample(500.0), result.trajectory.sample(500.0)
    for key in ("t", "q", "qd", "qdd", "qddd"):
        assert np.abs(getattr(a, key) - getattr(b, key)).max() <= 1e-12, key
    spline = read_trajectory_json(file).spline()
    t = np.linspace(0.0, result.total_time, 3001)
    for d in range(4):
        assert np.abs(spline.evaluate(t, d) - result.trajectory.spline.evaluate(t, d)).max() <= 1e-12
    record = json.loads(file.read_text())
    assert record["version"] == timejerk.__version__ and record["degree"] == 7
    assert record["robot"] == "ur10" and len(record["joint_names"]) == 6
    np.testing.assert_array_equal(record["dt"], result.dt)
    np.testing.assert_array_equal(record["times"], result.trajectory.times)
    np.testing.assert_array_equal(record["waypoints"], result.trajectory.waypoints)
    meta = record["result"]
    assert (meta["method"], meta["seed"], meta["evaluations"]) == ("hpso", 3, result.evaluations)
    assert (meta["total_time"], meta["jerk"], meta["fitness"], meta["feasible"]) == (
        result.total_time, result.jerk, result.fitness, True)
    assert record["check"]["max_position_deviation_mm"] == 1e3 * checked.max_position_deviation
    assert record["check"]["max_position_deviation_mm"] > 0
    assert "[[path.segments]]" in record["task"]


def test_json_of_a_plain_trajectory_has_its_evaluation(tmp_path, task):
    trajectory = Trajectory(task, task.uniform_dt)
    export_json(trajectory, tmp_path / "u.json")
    meta = json.loads((tmp_path / "u.json").read_text())["result"]
    ev = task.objective.evaluate(task.uniform_dt)
    assert meta["total_time"] == pytest.approx(20.0) and meta["jerk"] == ev.jerk
    assert "method" not in meta


def test_json_reader_rejects_other_files_and_changed_waypoints(tmp_path, result):
    file = tmp_path / "t.json"
    export_json(result, file)
    record = json.loads(file.read_text())
    (tmp_path / "x.json").write_text(json.dumps({"format": "other"}))
    with pytest.raises(ValueError, match="not a timejerk trajectory"):
        read_trajectory_json(tmp_path / "x.json")
    record["waypoints"][5][2] += 1e-6
    file.write_text(json.dumps(record))
    with pytest.raises(timejerk.Error, match="re-solves to waypoints 1e-06 rad from the stored"):
        load_trajectory_json(file)
    stored = read_trajectory_json(file).spline()  # the stored, changed trajectory still loads
    assert stored.evaluate(result.trajectory.times[5])[2] == pytest.approx(
        result.trajectory.waypoints[5, 2] + 1e-6, abs=1e-12)
    record["dt"] = record["dt"][:-1]
    file.write_text(json.dumps(record))
    with pytest.raises(ValueError, match=r"waypoints must be \(N\+1, n\) and dt \(N,\)"):
        read_trajectory_json(file)


# ---- URScript ----

@pytest.mark.parametrize("robot, period", [("ur10", 0.008), ("ur10e", 0.002)])
def test_urscript_plays_one_servoj_per_sample_at_the_controller_period(tmp_path, task, robot,
                                                                       period):
    arm = task.replace(robot=getattr(Robot, robot)())
    trajectory = timejerk.optimize(arm, method="uniform").trajectory
    file = tmp_path / "t.script"
    export_urscript(trajectory, file)
    lines, servos = servoj_lines(file)
    samples = trajectory.sample(1.0 / period)
    assert all(servos) and len(servos) == len(samples)
    q = np.array([[float(x) for x in m.group(1).split(",")] for m in servos])
    np.testing.assert_array_equal(q, samples.q)
    assert {m.group(2) for m in servos} == {repr(period)}
    assert {(m.group(3), m.group(4)) for m in servos} == {("0.1", "300")}
    movej = [i for i, line in enumerate(lines) if line.startswith("  movej(")]
    assert len(movej) == 1 and movej[0] < lines.index(next(line for line in lines
                                                           if line.startswith("  servoj(")))
    start = re.match(r"^  movej\(\[([^\]]*)\]", lines[movej[0]]).group(1)
    np.testing.assert_array_equal([float(x) for x in start.split(",")], trajectory.waypoints[0])
    assert lines[-1] == "timejerk_trajectory()" and "def timejerk_trajectory():" in lines


def test_urscript_period_override_and_controller_periods(tmp_path, result):
    export_urscript(result, tmp_path / "t.script", period=0.004, lookahead_time=0.05, gain=500)
    _, servos = servoj_lines(tmp_path / "t.script")
    assert len(servos) == len(result.trajectory.sample(250.0))
    assert {(m.group(2), m.group(3), m.group(4)) for m in servos} == {("0.004", "0.05", "500")}
    assert [controller_period(r) for r in ("ur3", "ur5", "ur10")] == [0.008] * 3
    assert [controller_period(r) for r in ("ur3e", "ur5e", "ur10e", "ur16e")] == [0.002] * 4
    with pytest.raises(ValueError, match="period: robot 'kuka' is not a known UR arm"):
        controller_period("kuka")
    for kwargs, message in [({"gain": 50}, "gain must be in"),
                            ({"lookahead_time": 0.5}, "lookahead_time must be in"),
                            ({"period": 0.0}, "period must be in")]:
        with pytest.raises(ValueError, match=message):
            export_urscript(result, tmp_path / "bad.script", **kwargs)
    assert not (tmp_path / "bad.script").exists()


# ---- the check before writing ----

@pytest.mark.parametrize("write", [
    lambda x, d: export_csv(x, d / "f.csv"),
    lambda x, d: export_json(x, d / "f.json"),
    lambda x, d: export_urscript(x, d / "f.script"),
    lambda x, d: export_all(x, d / "out", "f"),
], ids=["csv", "json", "urscript", "all"])
def test_exports_refuse_a_trajectory_beyond_its_limits(tmp_path, infeasible, write):
    with pytest.raises(TrajectoryLimitError, match=r"^the trajectory exceeds its limits \(joint "
                       r"\d acceleration [0-9.]+ rad/s\^2 > amax 2.*\): not exported$") as info:
        write(infeasible, tmp_path)
    assert isinstance(info.value, timejerk.Error)
    assert list(tmp_path.rglob("*")) == []


def test_violations_name_every_joint_over_its_limit(infeasible):
    checked = infeasible.check(1000.0)
    found = violations(checked, infeasible.task)
    over = np.nonzero(checked.certified.max_acceleration > 2.0)[0]
    assert [f.split(" ")[1] for f in found if "acceleration" in f] == [str(j + 1) for j in over]


def test_export_all_writes_each_format_once_checked(tmp_path, result):
    report = export_all(result, tmp_path / "out", "paper", ["csv", "urscript"], rate_hz=100.0)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["paper.csv", "paper.script"]
    assert report.samples == {"csv": len(result.trajectory.sample(100.0)),
                              "urscript": len(result.trajectory.sample(125.0))}
    with pytest.raises(ValueError, match="export format must be one of csv, json, urscript"):
        export_all(result, tmp_path / "none", "x", ["pdf"])
    assert not (tmp_path / "none").exists()


@pytest.mark.parametrize("formats", [["json", "csv"], ["urscript", "json", "csv"]])
def test_export_all_writes_nothing_when_a_later_format_fails(tmp_path, result, formats):
    with pytest.raises(ValueError, match=r"rate_hz must be finite and in \(0, 10000\] Hz, got 0.0"):
        export_all(result, tmp_path / "out", "x", formats, rate_hz=0.0)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("field, value, message", [
    ("degree", "7", "degree must be an integer (3, 5 or 7), got '7'"),
    ("degree", 7.0, "degree must be an integer (3, 5 or 7), got 7.0"),
    ("degree", True, "degree must be an integer (3, 5 or 7), got True"),
])
def test_json_reader_names_a_malformed_field(tmp_path, result, field, value, message):
    file = tmp_path / "t.json"
    export_json(result, file)
    record = json.loads(file.read_text())
    record[field] = value
    file.write_text(json.dumps(record))
    with pytest.raises(ValueError, match=re.escape(f"{file}: {message}")):
        read_trajectory_json(file)


HUGE = 10 ** 400  # a JSON integer beyond float range


@pytest.mark.parametrize("field, change, message", [
    ("dt", lambda v: [True] + v[1:], "dt[0] must be a number, got a boolean True"),
    ("dt", lambda v: v[:-1] + [HUGE], "dt[{last}] must be a number within float range"),
    ("dt", lambda v: v[:-1] + [float("nan")], "dt[{last}] must be finite, got nan"),
    ("dt", lambda v: v[:-1] + ["0.1"], "dt must hold numbers, got str"),
    ("waypoints", lambda v: [v[0][:2] + [HUGE] + v[0][3:]] + v[1:],
     "waypoints element 2 must be a number within float range"),
    ("waypoints", lambda v: v[:1] + [[False] + v[1][1:]] + v[2:],
     "waypoints[1, 0] must be a number, got a boolean False"),
])
def test_json_reader_reads_every_number_through_the_one_reader(tmp_path, result, field, change,
                                                               message):
    file = tmp_path / "t.json"
    export_json(result, file)
    record = json.loads(file.read_text())
    record[field] = change(record[field])
    file.write_text(json.dumps(record))
    message = message.replace("{last}", str(len(record["dt"]) - 1))
    with pytest.raises(ValueError, match=re.escape(f"{file}: {message}")):
        read_trajectory_json(file)


@pytest.mark.parametrize("key, value, message", [
    ("a", True, "joint_space.a must be a number, got a boolean True"),
    ("b", HUGE, "joint_space.b must be a number within float range"),
    ("max_joint_step", -1, "joint_space.max_joint_step must be > 0 [rad], got -1"),
    ("vmax", [1.0, True], "limits.vmax must be one number or 2 numbers"),
    ("jmax", [0.0, 3.0], "limits.jmax must be > 0, got [0.0, 3.0]"),
    ("jmax", [5.0, 3.0], None),  # a well-formed change reads back
])
def test_joint_space_json_fields_go_through_the_one_reader(tmp_path, key, value, message):
    task = Task.from_joint_path(np.array([[0.0, 0.0], [0.5, 0.2], [1.0, 0.3]]), None,
                                ["j1", "j2"], vmax=[1.0, 1.0], amax=[2.0, 2.0])
    file = tmp_path / "j.json"
    export_json(Trajectory(task, task.uniform_dt), file)
    record = json.loads(file.read_text())
    (record["limits"] if key in ("vmax", "amax", "jmax") else record["joint_space"])[key] = value
    file.write_text(json.dumps(record))
    if message is None:
        np.testing.assert_array_equal(load_trajectory_json(file).task.jmax, value)
        return
    with pytest.raises(ValueError, match=re.escape(f"{file}: {message}")):
        load_trajectory_json(file)


def test_json_reader_names_a_file_that_is_not_text(tmp_path):
    file = tmp_path / "t.json"
    file.write_bytes(b"\xff\xfe{}")
    with pytest.raises(ValueError, match=re.escape(f"path: '{file}' is not UTF-8 text")):
        read_trajectory_json(file)
