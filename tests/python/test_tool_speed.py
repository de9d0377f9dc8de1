"""The tool-speed limit (beyond the paper): planned by the SQP with its rows, certified over
continuous time by check() against dense samples, the task file keys and the errors."""

import numpy as np
import pytest

import timejerk as tj
from timejerk.taskfile import parse_task_file


def dense_tool_speed(trajectory, rate=20000.0):
    samples = trajectory.sample(rate)
    robot = trajectory.task.robot
    speeds = [np.linalg.norm(robot.jacobian(q)[:3] @ qd) for q, qd in zip(samples.q, samples.qd)]
    return max(speeds), samples.t[int(np.argmax(speeds))]


@pytest.fixture(scope="module")
def limited(paper):
    return tj.optimize(paper.replace(tool_speed_max=0.15), "sqp")


def test_sqp_holds_the_tool_speed_limit_certified(limited, paper):
    assert limited.feasible
    checked = limited.trajectory.check()
    assert checked.within_limits
    dense, when = dense_tool_speed(limited.trajectory)
    bound = checked.tool_speed
    assert dense <= bound.certified <= 0.15
    assert bound.certified <= dense * (1 + 1.1e-3)
    assert dense > 0.149  # the limit binds: the SQP rides it
    # path length / limit is a lower bound on T; the unconstrained optimum is far faster
    assert limited.total_time > paper.path.length / 0.15
    assert limited.total_time < 1.12 * paper.path.length / 0.15


def test_check_reports_the_peak_tool_speed_without_a_limit(paper_uniform):
    checked = paper_uniform.trajectory.check()
    dense, when = dense_tool_speed(paper_uniform.trajectory, 5000.0)
    assert dense <= checked.tool_speed.certified <= dense * 1.011
    assert checked.tool_speed.attained <= dense * (1 + 1e-6) + 1e-12


def test_a_tool_speed_the_uniform_timing_exceeds_fails_the_check(paper):
    task = paper.replace(tool_speed_max=0.05)  # the uniform bead cruises at ~0.1 m/s
    result = tj.optimize(task, "uniform")
    assert not result.feasible
    assert not result.trajectory.check().within_limits


@pytest.mark.parametrize("value", [0.0, -0.1, float("inf")])
def test_bad_tool_speed_names_the_key(paper, value):
    with pytest.raises(ValueError, match="tool_speed_max"):
        paper.replace(tool_speed_max=value)


def test_task_file_round_trips_the_tool_speed(paper):
    task = paper.replace(tool_speed_max=0.15, tool_samples=12)
    back = parse_task_file(tj.dump_task(task)).task
    assert back.tool_speed_max == 0.15 and back.tool_samples == 12
    assert parse_task_file(tj.dump_task(paper)).task.tool_speed_max is None


def test_plan_prints_and_records_the_tool_speed(tmp_path, paper, capsys):
    import json

    from timejerk.cli.main import main

    task_file = tmp_path / "bead.toml"
    task_file.write_text(tj.dump_task(paper.replace(intervals=30)))
    code = main(["plan", str(task_file), "--tool-speed-max", "0.15", "--tolerance", "1e-3",
                 "--tool-speed-figure",
                 "--out", str(tmp_path), "--export", "json", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "speed <= " in out and "limit 0.15 m/s" in out and "Cartesian deviation <=" in out
    assert (tmp_path / "bead_tool_speed.png").stat().st_size > 1000
    record = json.loads((tmp_path / "bead.json").read_text())
    assert record["check"]["tool_speed_max"] == 0.15
    assert record["check"]["tool_speed_certified"] <= 0.15
    assert record["check"]["certified_position_deviation_mm"] <= record["check"]["tolerance_mm"]


def test_tool_speed_figure_draws_the_samples_and_the_limit(limited, paper_uniform, tmp_path):
    from timejerk import plots

    fig = plots.tool_speed_figure({"limited": limited.trajectory,
                                   "uniform": paper_uniform.trajectory}, rate_hz=200.0)
    ax = fig.axes[0]
    lines = ax.get_lines()
    speed = lines[0].get_ydata()
    assert 0.149 < max(speed) <= 0.15
    assert abs(lines[0].get_xdata()[-1] - limited.trajectory.task.path.length) < 1e-3
    assert any(np.allclose(line.get_ydata(), 0.15) for line in lines[2:])
    plots.save(fig, tmp_path / "speed.png")
    assert (tmp_path / "speed.png").stat().st_size > 1000
