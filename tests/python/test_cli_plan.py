"""`timejerk plan` and `timejerk validate` end to end, in-process (timejerk.cli.main) and through
the installed console script."""

import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import timejerk
import timejerk.cli.commands
from timejerk.cli import main
from timejerk.io.record import load_trajectory_json
from timejerk.taskfile import parse_task_file

ROOT = pathlib.Path(__file__).resolve().parents[2]
TASKS = ROOT / "examples" / "tasks"
sys.path.insert(0, str(pathlib.Path(__file__).parent))
from test_taskfile import BASE, COLLINEAR  # noqa: E402

SMALL = BASE + '\n[optimizer]\nmethod = "hpso"\nseed = 2\nparticles = 12\niterations = 8\n'


@pytest.fixture
def small(tmp_path):
    file = tmp_path / "small.toml"
    file.write_text(SMALL)
    return file


@pytest.fixture
def broken(tmp_path):
    file = tmp_path / "broken.toml"
    file.write_text(COLLINEAR)
    return file


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


# ---- validate ----

def test_validate_summarises_the_paper_task(capsys, paper):
    code, out, err = run(capsys, "validate", TASKS / "paper_ur10.toml")
    assert code == 0 and err == ""
    for text in ("paper_ur10.toml: valid", "ur10 (6 joints)", "6 segments (2 lines, 4 arcs), "
                 "1.607 m", "N = 100 (101 waypoints), T_uniform = 20 s", "uniform      feasible",
                 "max |qd|", "max |qdd|", "% of the limit, joint 5", "particles = 100"):
        assert text in out, text
    ev = paper.objective.evaluate(paper.uniform_dt)
    assert f"{100 * ev.max_acceleration.max() / 2.0:.1f}% of the limit" in out


def test_validate_a_broken_file_exits_1_with_the_message(capsys, broken):
    code, out, err = run(capsys, "validate", broken)
    assert code == 1 and out == ""
    assert err.startswith(f"timejerk validate: {broken}: path.segments[2].via is collinear "
                          "with start and end")
    assert "Traceback" not in err
    code, _, err = run(capsys, "validate", broken.with_name("missing.toml"))
    assert code == 1 and "cannot read" in err and "No such file" in err


def test_validate_reports_an_infeasible_uniform_trajectory_but_the_task_is_valid(capsys, tmp_path):
    file = tmp_path / "fast.toml"
    file.write_text(BASE.replace("duration = 6.0", "duration = 1.0"))
    code, out, _ = run(capsys, "validate", file)
    assert code == 0 and "uniform      NOT feasible" in out and "note:" in out


# ---- plan ----

def test_plan_optimises_checks_and_exports(capsys, small, tmp_path):
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "plan", small, "--out", out_dir, "--quiet")
    assert code == 0, err
    for text in ("small.toml: planned", "hpso, seed 2, 12 particles x 8 iterations, 96 "
                 "evaluations", "T ", "J ", "fitness", "feasible   yes", "max |qd|",
                 "max |qdd|", "check      1 kHz: within limits; Cartesian deviation max",
                 "mm (t = ", "wrote"):
        assert text in out, text
    assert sorted(p.name for p in out_dir.iterdir()) == ["small.csv", "small.json",
                                                         "small.script"]
    record = json.loads((out_dir / "small.json").read_text())
    assert (record["result"]["method"], record["result"]["seed"]) == ("hpso", 2)
    assert f"{record['check']['max_position_deviation_mm']:.4g} mm" in out
    # the printed T is the exported one, and the JSON rebuilds the CSV's samples
    assert f"{record['result']['total_time']:.6g} s" in out
    csv = np.loadtxt(out_dir / "small.csv", delimiter=",", skiprows=1)
    trajectory = load_trajectory_json(out_dir / "small.json")
    samples = trajectory.sample(500.0)
    assert np.abs(csv[:, 1:7] - samples.q).max() <= 1e-12
    lines = (out_dir / "small.script").read_text().count("\n  servoj(")
    assert lines == len(trajectory.sample(125.0))


def test_plan_overrides_the_optimizer_table(capsys, small, tmp_path):
    code, out, _ = run(capsys, "plan", small, "--out", tmp_path, "--quiet", "--method", "pso",
                       "--seed", "9", "--particles", "6", "--iterations", "3", "--export", "json")
    assert code == 0 and "pso, seed 9, 6 particles x 3 iterations, 18 evaluations" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["small.json", "small.toml"]
    record = json.loads((tmp_path / "small.json").read_text())
    assert record["result"]["seed"] == 9
    # the embedded task file holds the settings that ran, overrides included
    assert parse_task_file(record["task"]).optimizer == {"method": "pso", "seed": 9,
                                                         "particles": 6, "iterations": 3}


def test_plan_refuses_to_write_a_trajectory_beyond_its_limits(capsys, tmp_path):
    file = tmp_path / "fast.toml"
    file.write_text(BASE.replace("duration = 6.0", "duration = 1.0"))
    code, out, err = run(capsys, "plan", file, "--method", "uniform", "--out", tmp_path / "out")
    assert code == 1 and "feasible   NO" in out and "1 kHz: FAILED" in out
    assert err.startswith("timejerk plan: the trajectory exceeds its limits (joint ")
    assert err.rstrip().endswith("); nothing written")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("argv, message", [
    (["--export", "csv,pdf"], "timejerk plan: --export: unknown format 'pdf'"),
    (["--particles", "0"], "timejerk plan: optimizer: "),
    (["--period", "0"], "timejerk plan: export: period must be in [0.001, 0.1] s, got 0.0"),
    (["--period", "1e-9"], "timejerk plan: export: period must be in [0.001, 0.1] s, got 1e-09"),
    (["--rate", "0"], "timejerk plan: export: --rate must be finite and in (0, 10000] Hz, got 0.0"),
    (["--rate", "5e6"], "timejerk plan: export: --rate must be finite and in (0, 10000] Hz"),
    (["--rate", "nan", "--export", "json,csv"], "timejerk plan: export: --rate must be finite"),
])
def test_plan_bad_options_exit_1(capsys, small, tmp_path, argv, message):
    # all before the optimiser runs (--period 1e-9 failed only after it, about the "rate")
    code, out, err = run(capsys, "plan", small, "--out", tmp_path / "out", "--quiet",
                         "--iterations", "2", *argv)
    assert code == 1 and err.startswith(message), err
    assert out == ""  # refused before the optimiser ran
    assert not (tmp_path / "out").exists()


def test_plan_ignores_the_rate_when_no_csv_is_written(capsys, small, tmp_path):
    code, _, err = run(capsys, "plan", small, "--out", tmp_path / "out", "--quiet",
                       "--rate", "0", "--export", "json")
    assert code == 0, err
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["small.json"]


def test_ctrl_c_during_plan_exits_130_without_a_traceback(capsys, small, tmp_path, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(timejerk.cli.commands, "optimize", interrupted)
    code, out, err = run(capsys, "plan", small, "--out", tmp_path / "out", "--quiet")
    assert (code, out, err) == (130, "", "timejerk plan: interrupted\n")
    assert not (tmp_path / "out").exists()


def test_plan_a_broken_file_exits_1(capsys, broken, tmp_path):
    code, out, err = run(capsys, "plan", broken, "--out", tmp_path / "out")
    assert code == 1 and out == "" and "path.segments[2].via is collinear with start and end" in err
    assert not (tmp_path / "out").exists()


def test_plan_the_paper_task_with_its_full_budget(capsys, tmp_path, paper):
    code, out, _ = run(capsys, "plan", TASKS / "paper_ur10.toml", "--out", tmp_path, "--quiet",
                       "--export", "json")
    assert code == 0
    meta = json.loads((tmp_path / "paper_ur10.json").read_text())["result"]
    uniform = paper.objective.evaluate(paper.uniform_dt)
    assert meta["evaluations"] == 100 * 400 and meta["feasible"]
    assert meta["fitness"] < uniform.fitness and meta["total_time"] < 20.0
    reference = timejerk.optimize(paper, "hpso", seed=0)  # the file's [optimizer]: Table I, seed 0
    assert meta["fitness"] == reference.fitness


# ---- the installed console script ----

def console(*argv, cwd):
    script = pathlib.Path(sys.executable).with_name("timejerk")
    assert script.exists(), f"console script not installed at {script}"
    return subprocess.run([str(script), *map(str, argv)], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def test_console_script_plans_an_example_and_rejects_a_broken_file(tmp_path, broken):
    done = console("plan", TASKS / "ur5_glue_seam.toml", "--particles", "10", "--iterations", "5",
                   "--quiet", "--out", "results", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "ur5_glue_seam.toml: planned" in done.stdout and "within limits" in done.stdout
    assert sorted(p.name for p in (tmp_path / "results").iterdir()) == [
        "ur5_glue_seam.csv", "ur5_glue_seam.json", "ur5_glue_seam.script"]
    script = (tmp_path / "results" / "ur5_glue_seam.script").read_text()
    assert ", 0, 0, 0.008, 0.1, 300)" in script  # the UR5 is a CB-series arm
    done = console("validate", broken, cwd=tmp_path)
    assert done.returncode == 1 and done.stdout == ""
    assert "path.segments[2].via is collinear with start and end" in done.stderr
    assert "Traceback" not in done.stderr
    done = console("validate", TASKS / "ur5_glue_seam.toml", cwd=tmp_path)
    assert done.returncode == 0 and "ur5 (6 joints)" in done.stdout


def test_plan_out_that_is_a_file_is_named_before_optimising(capsys, small, tmp_path):
    file = tmp_path / "afile"
    file.write_text("x")
    code, out, err = run(capsys, "plan", small, "--out", file, "--quiet", "--iterations", "2")
    assert code == 1 and out == ""
    assert err.startswith(f"timejerk plan: export: --out: '{file}' exists and is not a directory")
