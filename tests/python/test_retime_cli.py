"""`timejerk retime` end to end: files in, checked exports out, errors without tracebacks."""

import importlib.metadata

import numpy as np
import pytest
import yaml

import timejerk as tj
from timejerk.cli import main

PANDA = str(importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots/panda_description/urdf/panda.urdf"))


@pytest.fixture()
def path_csv(tmp_path):
    q = tj.Task.paper().waypoints
    file = tmp_path / "seam.csv"
    file.write_text(",".join(tj.Robot.ur10().joint_names) + "\n" + "\n".join(
        ",".join(map(repr, row)) for row in q.tolist()) + "\n")
    return file


def test_retime_writes_every_format(path_csv, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["retime", str(path_csv), "--robot", "ur10", "--vmax", "1", "--amax", "2",
                 "--method", "uniform", "--out", str(out), "--export", "csv,json,yaml,bag"])
    printed = capsys.readouterr().out
    assert code == 0, printed
    assert "controller (quintic" in printed and "within limits" in printed
    assert {p.name for p in out.iterdir()} == {"seam.csv", "seam.json", "seam.yaml", "seam_bag"}
    msg = yaml.safe_load((out / "seam.yaml").read_text())
    assert msg["joint_names"] == tj.Robot.ur10().joint_names
    back = tj.load_joint_path(out / "seam_bag")
    assert np.allclose(back.positions[0], tj.Task.paper().waypoints[0], atol=1e-12)


def test_retime_with_a_urdf_and_joint_limits_yaml(tmp_path, capsys):
    s = np.linspace(0, 1, 40)[:, None]
    q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]) + 0.5 * np.sin(np.pi * s)
    file = tmp_path / "reach.csv"
    np.savetxt(file, q, delimiter=",")
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text("default_velocity_scaling_factor: 0.5\njoint_limits:\n" + "".join(
        f"  panda_joint{i}:\n    has_acceleration_limits: true\n    max_acceleration: 5.0\n"
        for i in range(1, 8)) + "  panda_finger_joint1:\n    has_velocity_limits: true\n"
        "    max_velocity: 0.2\n")
    code = main(["retime", str(file), "--urdf", PANDA, "--base", "panda_link0", "--tip",
                 "panda_link8", "--joint-limits", str(limits), "--acceleration-scaling", "0.5",
                 "--method", "uniform", "--out", str(tmp_path / "out"), "--export", "json"])
    printed = capsys.readouterr().out
    assert code == 0, printed
    record = tj.read_trajectory_json(tmp_path / "out" / "reach.json")
    assert record.metadata["limits"]["amax"] == [2.5] * 7
    assert np.allclose(record.metadata["limits"]["vmax"], [1.0875] * 4 + [1.305] * 3)
    assert record.metadata["joint_names"][0] == "panda_joint1" and record.metadata["task"] is None


@pytest.mark.parametrize("extra, match", [
    (["--robot", "ur10"], "amax: no acceleration limit for joint 1 (shoulder_pan_joint)"),
    (["--robot", "ur10", "--amax", "2", "--export", "png"], "unknown format 'png'"),
    (["--urdf", PANDA, "--amax", "2"], "--urdf needs --base and --tip"),
    (["--robot", "ur5", "--amax", "x"], "--amax must be a number"),
    (["--robot", "ur10", "--amax", "2", "--velocity-scaling", "2"], "velocity_scaling"),
])
def test_retime_errors_exit_1_without_writing(path_csv, tmp_path, capsys, extra, match):
    out = tmp_path / "out"
    code = main(["retime", str(path_csv), "--method", "uniform", "--out", str(out), *extra])
    err = capsys.readouterr().err
    assert code == 1 and match in err and "Traceback" not in err
    assert not out.exists()


def test_the_panda_example_runs(tmp_path):
    import pathlib
    import subprocess
    import sys

    script = pathlib.Path(__file__).resolve().parents[2] / "examples" / "retime_panda.py"
    done = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "feasible True (sqp)" in done.stdout and "within limits" in done.stdout
    back = tj.load_joint_path(tmp_path / "trajectory_bag")
    assert back.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
