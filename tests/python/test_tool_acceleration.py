"""The tool-acceleration limit (beyond the paper): planned by the SQP with its rows, certified
over continuous time by check() against dense samples, the task file key, the CLI flag and the
errors."""

import json

import numpy as np
import pytest

import timejerk as tj
from timejerk.certify.check import violations
from timejerk.taskfile import parse_task_file

LIMIT = 0.3  # [m/s^2]; the unlimited SQP plan of Task.paper() peaks well above it


def dense_tool_acceleration(trajectory, rate=20000.0):
    samples = trajectory.sample(rate)
    robot = trajectory.task.robot
    values = [np.linalg.norm(tj.tool_acceleration(robot.jacobian(q), qd, qdd))
              for q, qd, qdd in zip(samples.q, samples.qd, samples.qdd)]
    return max(values)


@pytest.fixture(scope="module")
def limited(paper):
    return tj.optimize(paper.replace(tool_acceleration_max=LIMIT), "sqp")


def test_tool_acceleration_matches_finite_differences_of_the_tool_velocity(paper):
    robot = paper.robot
    rng = np.random.default_rng(4)
    for _ in range(200):
        q, qd, qdd = rng.uniform(-1, 1, 6), rng.uniform(-2, 2, 6), rng.uniform(-5, 5, 6)
        h = 1e-5

        def velocity(t):
            return robot.jacobian(q + t * qd + 0.5 * t * t * qdd)[:3] @ (qd + t * qdd)

        fd = (velocity(h) - velocity(-h)) / (2 * h)
        exact = tj.tool_acceleration(robot.jacobian(q), qd, qdd)
        assert np.linalg.norm(exact - fd) <= 1e-7 * (1 + np.linalg.norm(fd))


def test_sqp_holds_the_tool_acceleration_limit_certified(limited, paper):
    free = tj.optimize(paper, "sqp").trajectory.check().tool_acceleration
    assert free.certified > 1.5 * LIMIT  # the limit binds
    assert limited.feasible
    checked = limited.trajectory.check()
    assert checked.within_limits
    bound = checked.tool_acceleration
    dense = dense_tool_acceleration(limited.trajectory)
    assert dense <= bound.certified <= LIMIT
    assert bound.certified <= dense * (1 + 1.1e-3)
    assert dense > 0.99 * LIMIT  # the SQP rides it


def test_check_reports_the_peak_tool_acceleration_without_a_limit(paper_uniform):
    checked = paper_uniform.trajectory.check()
    dense = dense_tool_acceleration(paper_uniform.trajectory, 5000.0)
    bound = checked.tool_acceleration
    assert dense <= bound.certified <= dense * 1.011
    assert bound.attained <= dense * (1 + 1e-6) + 1e-12


def test_a_tool_acceleration_the_uniform_timing_exceeds_fails_the_check(paper, paper_uniform):
    peak = paper_uniform.trajectory.check().tool_acceleration.certified
    task = paper.replace(tool_acceleration_max=0.5 * peak)
    result = tj.optimize(task, "uniform")
    assert not result.feasible
    checked = result.trajectory.check()
    assert not checked.within_limits
    assert any("tool_acceleration_max" in v for v in violations(checked, task))


@pytest.mark.parametrize("value", [0.0, -0.1, float("inf"), float("nan")])
def test_bad_tool_acceleration_names_the_key(paper, value):
    with pytest.raises(ValueError, match="tool_acceleration_max"):
        paper.replace(tool_acceleration_max=value)


@pytest.mark.parametrize("text, match", [("-1.0", "tool_acceleration_max"),
                                         ("inf", "tool_acceleration_max"),
                                         ("nan", "tool_acceleration_max"),
                                         ('"fast"', "tool_acceleration_max")])
def test_task_file_rejects_a_bad_tool_acceleration(paper, text, match):
    source = tj.dump_task(paper).replace("[limits]\n", f"[limits]\ntool_acceleration_max = {text}\n")
    with pytest.raises(ValueError, match=match):
        parse_task_file(source)


def test_task_file_round_trips_the_tool_acceleration(paper):
    task = paper.replace(tool_acceleration_max=0.25, tool_samples=12)
    back = parse_task_file(tj.dump_task(task)).task
    assert back.tool_acceleration_max == 0.25 and back.tool_samples == 12
    assert back.tool_speed_max is None
    assert parse_task_file(tj.dump_task(paper)).task.tool_acceleration_max is None


def test_plan_prints_and_records_the_tool_acceleration(tmp_path, paper, capsys):
    from timejerk.cli.main import main

    task_file = tmp_path / "bead.toml"
    task_file.write_text(tj.dump_task(paper.replace(intervals=30)))
    code = main(["plan", str(task_file), "--tool-acceleration-max", str(LIMIT),
                 "--out", str(tmp_path), "--export", "json", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "acceleration <= " in out and f"limit {LIMIT:g} m/s^2" in out
    record = json.loads((tmp_path / "bead.json").read_text())
    assert record["check"]["tool_acceleration_max"] == LIMIT
    assert record["check"]["tool_acceleration_certified"] <= LIMIT
    assert main(["plan", str(task_file), "--tool-acceleration-max", "-1", "--quiet",
                 "--out", str(tmp_path)]) == 1
    assert "--tool-acceleration-max" in capsys.readouterr().err
