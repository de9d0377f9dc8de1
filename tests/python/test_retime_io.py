"""`timejerk retime`'s files: --topic, --knot-rate, --storage, --period, the export set written
whole (bag included), never over the input, and hostile input files."""

import math
import os

import numpy as np
import pytest
import yaml
from rosbags.rosbag2 import Writer

import timejerk as tj
from timejerk.io import ros
from timejerk.cli import main


def retime_at_waypoints(*args, **kwargs):
    """retime with one spline interval per waypoint pair (what these tests are about)."""
    return tj.retime(*args, knots="waypoints", **kwargs)

UR10 = tj.Robot.ur10().joint_names


def _csv(file, q, names=UR10):
    file.write_text(",".join(names) + "\n" + "\n".join(",".join(map(repr, r)) for r in q.tolist())
                    + "\n")
    return file


@pytest.fixture()
def path_csv(tmp_path):
    return _csv(tmp_path / "seam.csv", tj.Task.paper().waypoints)


def _run(capsys, *argv):
    code = main(["retime", *map(str, argv)])
    out = capsys.readouterr()
    assert "Traceback" not in out.err and "np.float64" not in out.out + out.err
    return code, out.out, out.err


def _bag_points(path):
    got = ros.read_bag(path)
    return got.positions, got.times


def test_topic_picks_one_of_two_and_the_cli_names_the_flag(tmp_path, capsys):
    store = ros._typestore()
    q = tj.Task.paper().waypoints
    bag = tmp_path / "two_bag"
    with Writer(bag, version=9) as writer:
        for topic, offset in (("/a", 0.0), ("/b", 0.1)):
            knots = [{"positions": (row + offset).tolist(), "velocities": [], "accelerations": [],
                      "effort": [], "time_from_start": {"sec": k, "nanosec": 0}}
                     for k, row in enumerate(q)]
            msg = ros._ros_message(store, {"joint_names": UR10, "points": knots})
            conn = writer.add_connection(topic, ros.TRAJECTORY, typestore=store)
            writer.write(conn, 0, store.serialize_cdr(msg, ros.TRAJECTORY))
    code, _, err = _run(capsys, bag, "--robot", "ur10", "--amax", "2", "--method", "uniform",
                        "--export", "none")
    assert code == 1 and "--topic" in err and "['/a', '/b']" in err
    out = tmp_path / "out"
    code, printed, err = _run(capsys, bag, "--robot", "ur10", "--amax", "2", "--method",
                              "uniform", "--topic", "/b", "--out", out, "--export", "bag")
    assert code == 0, err
    positions, _ = _bag_points(out / "two_bag_bag")
    assert np.allclose(positions[0], q[0] + 0.1, atol=1e-12)


def test_knot_rate_shapes_the_yaml_and_the_bag_alike(path_csv, tmp_path, capsys):
    out = tmp_path / "fresh" / "nested"
    code, printed, err = _run(capsys, path_csv, "--robot", "ur10", "--amax", "2", "--method",
                              "uniform", "--knot-rate", "40", "--out", out, "--export",
                              "yaml,bag,json", "--storage", "sqlite3")
    assert code == 0, err
    points = yaml.safe_load((out / "seam.yaml").read_text())["points"]
    positions, _ = _bag_points(out / "seam_bag")
    assert any(p.suffix == ".db3" for p in (out / "seam_bag").iterdir())
    duration = tj.load_trajectory_json(out / "seam.json").duration
    assert len(points) == len(positions) >= math.floor(40 * duration) + 1
    assert f"({len(points)} knots, rosbag2, sqlite3)" in printed
    assert np.array_equal(np.array([p["positions"] for p in points]), positions)


@pytest.mark.parametrize("rate, match", [
    ("0", "--knot-rate must be finite and in (0, 10000] Hz, got 0.0"),
    ("nan", "--knot-rate must be finite and in (0, 10000] Hz, got nan"),
    ("1e12", "--knot-rate must be finite and in (0, 10000] Hz, got 1000000000000.0"),
    ("9000", "--knot-rate 9000 Hz over")])
def test_knot_rate_is_capped_up_front(path_csv, tmp_path, capsys, rate, match):
    code, _, err = _run(capsys, path_csv, "--robot", "ur10", "--amax", "2", "--method",
                        "uniform", "--knot-rate", rate, "--out", tmp_path / "out")
    assert code == 1 and match in err, err
    assert not (tmp_path / "out").exists()


def test_a_rerun_replaces_the_whole_set_and_a_failed_one_changes_nothing(path_csv, tmp_path,
                                                                         capsys):
    out = tmp_path / "out"
    common = [path_csv, "--robot", "ur10", "--method", "uniform", "--out", out]
    assert _run(capsys, *common, "--amax", "2")[0] == 0
    first = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    first_bag = _bag_points(out / "seam_bag")[1][-1]
    assert _run(capsys, *common, "--amax", "1")[0] == 0
    second = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    assert set(first) == set(second) == {"seam.csv", "seam.json", "seam.yaml"}
    assert all(first[k] != second[k] for k in first)
    end = yaml.safe_load((out / "seam.yaml").read_text())["points"][-1]["time_from_start"]
    assert _bag_points(out / "seam_bag")[1][-1] == pytest.approx(end["sec"] + end["nanosec"] / 1e9)
    assert _bag_points(out / "seam_bag")[1][-1] > first_bag  # amax 1 is slower
    (out / "seam.json").unlink()
    (out / "seam.json").mkdir()  # the rename of the json fails: nothing else may change
    code, _, err = _run(capsys, *common, "--amax", "3")
    assert code == 1 and "seam.json" in err
    assert (out / "seam.csv").read_bytes() == second["seam.csv"]
    assert (out / "seam.yaml").read_bytes() == second["seam.yaml"]
    assert sorted(p.name for p in out.iterdir()) == ["seam.csv", "seam.json", "seam.yaml",
                                                     "seam_bag"]


def test_the_input_is_never_overwritten(path_csv, capsys):
    before = path_csv.read_bytes()
    code, _, err = _run(capsys, path_csv, "--robot", "ur10", "--amax", "2", "--method",
                        "uniform", "--out", path_csv.parent)
    assert code == 1 and "would overwrite the input" in err and str(path_csv) in err
    assert path_csv.read_bytes() == before
    assert sorted(p.name for p in path_csv.parent.iterdir()) == ["seam.csv"]


def test_default_sqp_with_urscript_reports_the_servoj_certificate(tmp_path, capsys):
    q = tj.Task.paper().waypoints[2:7]
    file = _csv(tmp_path / "short.csv", q)
    out = tmp_path / "out"
    code, printed, err = _run(capsys, file, "--robot", "ur10", "--amax", "2", "--out", out,
                              "--export", "csv,json,urscript", "--period", "0.004", "--quiet")
    assert code == 0, err
    assert "method      sqp" in printed or "sqp," in printed
    assert "servoj (" in printed and "every 4 ms" in printed
    script = (out / "short.script").read_text()
    assert ", 0.004, 0.1, 300)" in script
    traj = tj.load_trajectory_json(out / "short.json")  # a joint-space record reloads
    assert np.allclose(traj.waypoints[traj.task.waypoint_indices], q, atol=1e-12)
    back = retime_at_waypoints(out / "short.csv", tj.Robot.ur10(), amax=2, method="uniform")  # q1..q6
    assert np.allclose(back.trajectory.waypoints[0], q[0], atol=1e-12)
    code, _, err = _run(capsys, file, "--robot", "ur10", "--amax", "2", "--out", out,
                        "--export", "urscript", "--period", "0.5", "--method", "uniform")
    assert code == 1 and "period must be in" in err and "0.5" in err


def test_reduce_tolerance_and_the_waypoint_cap(tmp_path, capsys):
    s = np.linspace(0, 1, 400)[:, None]
    q = np.column_stack([np.zeros((400, 5)), 0.5 * s[:, 0]]) + 0.1
    file = _csv(tmp_path / "dense.csv", q)
    code, printed, err = _run(capsys, file, "--robot", "ur10", "--amax", "2", "--method",
                              "uniform", "--reduce-tolerance", "1e-6", "--export", "none")
    assert code == 0, err
    assert "seam" not in printed and "dense.csv: 2 waypoints x 6 joints" in printed
    dense = np.cumsum(np.full((100_002, 2), 1e-5), axis=0)
    with pytest.raises(ValueError, match="100002 waypoints.*reduce_tolerance"):
        tj.retime(dense, amax=1, vmax=1, method="uniform")


def test_exports_into_a_missing_folder_make_it(tmp_path):
    result = retime_at_waypoints(tj.Task.paper().waypoints, tj.Robot.ur10(), amax=2, method="uniform")
    ros.export_ros_yaml(result, tmp_path / "a" / "m.yaml")
    ros.export_bag(result, tmp_path / "b" / "c" / "bag")
    assert (tmp_path / "a" / "m.yaml").is_file()
    assert np.allclose(_bag_points(tmp_path / "b" / "c" / "bag")[0][0], result.trajectory
                       .waypoints[0], atol=1e-12)
    with pytest.raises(ValueError, match="knot_rate 1e\\+12 Hz|rate_hz must be finite"):
        ros.export_bag(result, tmp_path / "d", rate_hz=1e12)
    assert not (tmp_path / "d").exists()


# ---- hostile files: ValueError naming the file, never a hang or another exception ----

def test_hostile_joint_paths(tmp_path):
    huge = tmp_path / "huge.csv"
    huge.write_text("a,b\n" + "1" * 200_000 + ",1\n")
    nul = tmp_path / "nul.csv"
    nul.write_bytes(b"a,b\n1,\x002\n")
    for file in (huge, nul):
        with pytest.raises(ValueError, match=str(file)):
            tj.load_joint_path(file)
    fifo = tmp_path / "pipe.mcap"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="pipe.mcap.*not a regular file"):
        tj.load_joint_path(fifo)
    bag = tmp_path / "bag"
    bag.mkdir()
    os.mkfifo(bag / "metadata.yaml")
    with pytest.raises(ValueError, match="metadata.yaml.*not a regular file"):
        tj.load_joint_path(bag)
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"\x89MCAP0\r\n" + bytes(range(256)) * 4)
    with pytest.raises(ValueError, match="junk.mcap: not a readable rosbag2"):
        tj.load_joint_path(junk)
    (tmp_path / "empty_bag").mkdir()
    with pytest.raises(ValueError, match="empty_bag"):
        tj.load_joint_path(tmp_path / "empty_bag")


@pytest.mark.parametrize("make, match", [
    (lambda f: os.mkfifo(f), "not a regular file"),
    (lambda f: f.write_bytes(b"\xff\xfe\x00bad"), "not UTF-8"),
    (lambda f: f.write_text("joint_limits: [" * 200), "joint_limits"),
    (lambda f: f.write_text("joint_limits:\n  shoulder_pan_joint:\n    has_velocity_limits: "
                            "true\n    max_velocity: -1\n"), "max_velocity"),
])
def test_hostile_joint_limits_yaml(path_csv, tmp_path, capsys, make, match):
    limits = tmp_path / "joint_limits.yaml"
    make(limits)
    code, _, err = _run(capsys, path_csv, "--robot", "ur10", "--amax", "2", "--method",
                        "uniform", "--joint-limits", limits, "--export", "none")
    assert code == 1 and match in err and "joint_limits" in err


def test_messages_show_plain_numbers():
    with pytest.raises(ValueError) as error:
        tj.retime(tj.Task.paper().waypoints, tj.Robot.ur10(), amax=np.float64(-1.0))
    assert "got -1.0" in str(error.value) and "np." not in str(error.value)
    with pytest.raises(ValueError) as error:
        tj.io.export.check_rate(np.float64(0.0))
    assert str(error.value).endswith("got 0.0")
    times = np.array([0.0, 2.0, 1.0])
    with pytest.raises(ValueError, match=r"\(2.0 -> 1.0\)"):
        tj.io.joint_path.clean_joint_path(np.array([[0.0], [0.1], [0.2]]), times=times)
