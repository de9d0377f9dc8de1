"""`timejerk reproduce` end to end in temporary directories, with a reduced budget.

Every number in the tables is checked against runs.json, against a direct timejerk.optimize call
with the same settings (same seed -> the same fitness, bit for bit) and against the task's own
objective; the statistics are recomputed from runs.json (the Wilcoxon p-value by enumerating
all sign patterns).
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

import timejerk
from timejerk import cli
from timejerk.paper import tables

BUDGET = ["--particles", "20", "--iterations", "20"]
INITS = ("box_with_baseline", "box", "around")
COMMON = {"table2.md", "table2.csv", "initialization.md", "initialization.csv", "runs.json",
          "fig2_intervals.png", "fig3_convergence.png", "fig4_joint2.png", "fig_path3d.png",
          "fig_initialization.png", "fig3_evaluations.png"}
STATS = {"stats.md", "stats.csv", "stats_paired.csv"}


def reproduce(out: Path, *extra: str) -> int:
    return cli.main(["reproduce", "--out", str(out), *BUDGET, "--quiet", *extra])


@pytest.fixture(scope="module")
def task(paper):
    return paper


@pytest.fixture(scope="module")
def one(tmp_path_factory):
    out = tmp_path_factory.mktemp("one") / "results"
    assert reproduce(out) == 0
    return out


@pytest.fixture(scope="module")
def three(tmp_path_factory):
    out = tmp_path_factory.mktemp("three")
    assert reproduce(out, "--runs", "3") == 0
    return out


def load(out: Path) -> dict:
    return json.loads((out / "runs.json").read_text())


def rows_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def rows_md(path: Path, title_starts: str) -> list[list[str]]:
    """The body rows of the first pipe table after the paragraph starting with title_starts."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(title_starts))
    table = [line for line in itertools.takewhile(
        lambda s: s.startswith("|"), itertools.dropwhile(
            lambda s: not s.startswith("|"), lines[start + 1:]))]
    return [[c.strip() for c in line.strip("|").split("|")] for line in table[2:]]


def find(runs: list[dict], method: str, init: str | None, seed: int) -> dict:
    (match,) = [r for r in runs if (r["method"], r["initialization"], r["seed"])
                == (method, init, seed)]
    return match


def test_every_file_is_written_and_valid(one, three):
    assert {p.name for p in one.iterdir()} == COMMON
    assert {p.name for p in three.iterdir()} == COMMON | STATS
    for path in [*one.iterdir(), *three.iterdir()]:
        assert path.stat().st_size > 0, path
        if path.suffix == ".png":
            image = imread(path)
            assert image.ndim == 3 and image.shape[2] in (3, 4)
            assert 500 <= image.shape[0] <= 3000 and 800 <= image.shape[1] <= 3000, image.shape
            assert image[..., :3].std() > 0.05  # not a blank canvas


def test_table2_equals_json_and_a_direct_optimize_call(one, task):
    runs = load(one)["runs"]
    csv_rows = {r["method"]: r for r in rows_csv(one / "table2.csv")}
    md_rows = {r[0]: r for r in rows_md(one / "table2.md", "**Table II**")}
    assert list(csv_rows) == ["uniform", "pso", "hpso"]
    assert list(md_rows) == ["Uniform", "PSO", "HPSO"]
    for method in ("pso", "hpso"):
        direct = timejerk.optimize(task, method, seed=0, particles=20, iterations=20,
                                   initialization="box_with_baseline")
        record = find(runs, method, "box_with_baseline", 0)
        row = csv_rows[method]
        for key, value in (("fitness", direct.fitness), ("total_time", direct.total_time),
                           ("jerk", direct.jerk),
                           ("max_velocity", direct.evaluation.max_velocity.max()),
                           ("max_acceleration", direct.evaluation.max_acceleration.max())):
            assert float(row[key]) == value, (method, key)
        assert record["fitness"] == direct.fitness
        assert record["dt"] == direct.dt.tolist()
        assert row["evaluations"] == str(direct.evaluations) == "400"
        md = md_rows[tables.LABELS[method]]
        assert md[1:4] == [f"{direct.total_time:.4f}", f"{direct.jerk:.4f}",
                           f"{direct.fitness:.5f}"]
        assert md[4:7] == [f"{direct.evaluation.max_velocity.max():.4f}",
                           f"{direct.evaluation.max_acceleration.max():.4f}",
                           "yes" if direct.feasible else "NO"]
        assert float(row["wall_time"]) == record["wall_time"] > 0
    for method, paper in tables.PAPER.items():
        row = csv_rows[method]
        assert [float(row[f"paper_{k}"]) for k in ("total_time", "jerk", "fitness")] == \
            [paper["total_time"], paper["jerk"], paper["fitness"]]
        assert md_rows[tables.LABELS[method]][9:12] == [
            f"{paper['total_time']:.4f}", f"{paper['jerk']:.4f}", f"{paper['fitness']:.5f}"]


def test_uniform_row_is_the_objective_at_the_uniform_dt(one, task):
    e = task.objective.evaluate(task.uniform_dt)
    row = rows_csv(one / "table2.csv")[0]
    assert row["method"] == "uniform"
    assert float(row["total_time"]) == e.total_time == pytest.approx(20.0, abs=1e-12)
    assert float(row["jerk"]) == e.jerk
    assert float(row["fitness"]) == e.fitness == pytest.approx(0.9 * e.total_time + 0.1 * e.jerk)
    assert float(row["max_velocity"]) == e.max_velocity.max()
    assert float(row["max_acceleration"]) == e.max_acceleration.max()
    assert row["feasible"] == "true" and row["evaluations"] == "1"


def test_paper_numbers_are_self_consistent():
    # Table II of the paper: fitness = 0.9 T + 0.1 J to its 5 decimals.
    for paper in tables.PAPER.values():
        assert 0.9 * paper["total_time"] + 0.1 * paper["jerk"] == pytest.approx(
            paper["fitness"], abs=5e-6)


def test_changes_against_uniform(one):
    rows = {r["method"]: r for r in rows_csv(one / "table2.csv")}
    body = {r[0]: r[1:] for r in rows_md(one / "table2.md", "**Change against Uniform**")}
    assert body["paper HPSO"] == ["-13.4 %", "-58.9 %", "-17.8 %"]  # the numbers
    assert body["paper PSO"] == ["-7.1 %", "-62.3 %", "-12.4 %"]
    for method in ("pso", "hpso"):
        expected = [100 * (float(rows[method][k]) - float(rows["uniform"][k]))
                    / float(rows["uniform"][k]) for k in ("total_time", "jerk", "fitness")]
        assert body[f"ours {tables.LABELS[method]}"] == [f"{v:+.1f} %" for v in expected]
    text = (one / "table2.md").read_text()
    rose = any(float(rows[m]["jerk"]) > float(rows["uniform"]["jerk"]) for m in ("pso", "hpso"))
    assert ("J goes UP on our path" in text) == rose
    assert ("RAISES the jerk" in text) == rose


def test_initialization_table(one):
    runs = load(one)["runs"]
    rows = rows_csv(one / "initialization.csv")
    md = rows_md(one / "initialization.md", "**Initialisation modes**")
    assert [(r["method"], r["initialization"]) for r in rows] == [
        (m, i) for i in INITS for m in ("pso", "hpso")]
    uniform = find(runs, "uniform", None, 0)["fitness"]
    for row, line in zip(rows, md):
        record = find(runs, row["method"], row["initialization"], 0)
        assert float(row["fitness"]) == record["fitness"]
        assert float(row["fitness_change"]) == pytest.approx(
            100 * (record["fitness"] - uniform) / uniform, rel=1e-12)
        assert line[:5] == [tables.LABELS[row["method"]], row["initialization"],
                            f"{record['total_time']:.4f}", f"{record['jerk']:.4f}",
                            f"{record['fitness']:.5f}"]
    # With the uniform dt as particle 0 the swarm never ends worse than the baseline.
    for r in runs:
        if r["initialization"] == "box_with_baseline":
            assert r["fitness"] <= uniform


def test_runs_json(three, task):
    data = load(three)
    assert data["version"] == timejerk.__version__
    s = data["settings"]
    t = s["task"]
    assert t["robot"] == "ur10" and t["intervals"] == 100 and t["duration"] == 20.0
    assert t["vmax"] == task.vmax.tolist() and t["amax"] == task.amax.tolist()
    assert (t["a"], t["b"], t["degree"], t["jmax"]) == (0.9, 0.1, 7, None)
    assert t["waypoints"] == task.waypoints.tolist()
    assert s["swarm"]["c1"] == s["swarm"]["c2"] == 1.49445 and s["swarm"]["inertia"] == 0.8
    assert (s["swarm"]["particles"], s["swarm"]["iterations"]) == (20, 20)
    assert s["swarm"]["target_fitness"] == "-inf"
    assert (s["runs"], s["seeds"], s["initializations"]) == (3, [0, 1, 2], list(INITS))
    runs = data["runs"]
    assert len(runs) == 1 + 3 * len(INITS) * 2 + 2  # + SQP and HPSO+SQP (beyond the paper)
    for r in runs:
        if r["method"] in ("sqp", "hpso_sqp"):
            continue  # test_beyond_the_paper_rows
        assert len(r["dt"]) == 100
        assert math.fsum(r["dt"]) == pytest.approx(r["total_time"], rel=1e-13)
        assert len(r["max_velocity"]) == len(r["max_acceleration"]) == 6
        if r["method"] == "uniform":
            assert r["history"] == [] and r["evaluations"] == 1
            continue
        assert len(r["history"]) == len(r["mean_history"]) == r["iterations"] == 20
        assert np.all(np.diff(r["history"]) <= 0) and r["history"][-1] == r["fitness"]
        assert r["evaluations"] == 400 and r["status"] == "max_iterations"
    # Another seed and mode, replayed directly: bit-identical.
    record = find(runs, "hpso", "box", 2)
    direct = timejerk.optimize(task, "hpso", seed=2, particles=20, iterations=20,
                               initialization="box")
    assert record["dt"] == direct.dt.tolist() and record["fitness"] == direct.fitness
    assert record["history"] == direct.history.tolist()


def test_beyond_the_paper_rows(one, task):
    runs = load(one)["runs"]
    sqp, hybrid = find(runs, "sqp", None, 0), find(runs, "hpso_sqp", INITS[0], 0)
    direct = timejerk.optimize(task, "sqp")
    assert sqp["dt"] == direct.dt.tolist() and sqp["evaluations"] == direct.evaluations
    assert sqp["status"] == "converged" and sqp["feasible"] and hybrid["feasible"]
    assert len(sqp["history"]) == sqp["evaluations"]
    assert hybrid["evaluations"] == 20 * 20 + len(hybrid["history"]) - 20
    assert hybrid["fitness"] <= find(runs, "hpso", INITS[0], 0)["fitness"]
    # the paper's Table II keeps its three rows; the gradient planner's are marked beyond it
    assert [r["method"] for r in rows_csv(one / "table2.csv")] == ["uniform", "pso", "hpso"]
    rows = {r[0]: r for r in rows_md(one / "table2.md", "**Beyond the paper")}
    assert list(rows) == ["SQP", "HPSO+SQP"]
    assert rows["SQP"][3] == tables.fmt(sqp["fitness"], "fitness")
    assert rows["SQP"][7] == str(sqp["evaluations"])
    assert rows["HPSO+SQP"][7] == str(hybrid["evaluations"])


def test_same_numbers_with_one_thread(one, tmp_path):
    assert reproduce(tmp_path, "--threads", "1") == 0
    strip = [{k: v for k, v in r.items() if k != "wall_time"} for r in load(one)["runs"]]
    assert [{k: v for k, v in r.items() if k != "wall_time"}
            for r in load(tmp_path)["runs"]] == strip


def wilcoxon_p(d: np.ndarray) -> float:
    """Exact two-sided Wilcoxon signed-rank p-value by enumerating all 2^n sign patterns
    (distinct non-zero |d|)."""
    ranks = np.argsort(np.argsort(np.abs(d))) + 1
    observed = ranks[d > 0].sum()
    sums = [sum(r for r, s in zip(ranks, signs) if s)
            for signs in itertools.product((0, 1), repeat=len(d))]
    le = np.mean([t <= observed for t in sums])
    ge = np.mean([t >= observed for t in sums])
    return min(1.0, 2 * min(le, ge))


def test_statistics_recomputed_from_runs_json(three):
    runs = load(three)["runs"]
    uniform = find(runs, "uniform", None, 0)["fitness"]
    stats = rows_csv(three / "stats.csv")
    md = rows_md(three / "stats.md", "**PSO and HPSO over 3 seeds")
    assert [(s["method"], s["initialization"]) for s in stats] == [
        (m, i) for i in INITS for m in ("pso", "hpso")]
    for s, line in zip(stats, md):
        group = [find(runs, s["method"], s["initialization"], seed) for seed in range(3)]
        f = [r["fitness"] for r in group]
        mean = math.fsum(f) / 3
        std = math.sqrt(math.fsum((x - mean) ** 2 for x in f) / 2)
        assert int(s["runs"]) == 3
        assert float(s["fitness_mean"]) == pytest.approx(mean, rel=1e-14)
        assert float(s["fitness_std"]) == pytest.approx(std, rel=1e-9)
        assert float(s["fitness_median"]) == sorted(f)[1]
        assert (float(s["fitness_best"]), float(s["fitness_worst"])) == (min(f), max(f))
        assert float(s["total_time_mean"]) == pytest.approx(
            math.fsum(r["total_time"] for r in group) / 3, rel=1e-14)
        assert float(s["jerk_mean"]) == pytest.approx(
            math.fsum(r["jerk"] for r in group) / 3, rel=1e-14)
        assert int(s["feasible"]) == sum(r["feasible"] for r in group)
        assert int(s["worse_than_uniform"]) == sum(x > uniform for x in f)
        first = sorted(min([i + 1 for i, v in enumerate(r["history"]) if v < uniform],
                           default=math.inf) for r in group)
        assert float(s["crossing_median"]) == first[1]
        assert line == [tables.LABELS[s["method"]], s["initialization"], "3", f"{mean:.5f}",
                        f"{std:.5f}", f"{sorted(f)[1]:.5f}", f"{min(f):.5f}", f"{max(f):.5f}",
                        f"{float(s['total_time_mean']):.4f}", f"{float(s['jerk_mean']):.4f}",
                        f"{s['feasible']}/3", f"{s['worse_than_uniform']}/3",
                        "never" if first[1] == math.inf else f"{first[1]:g}"]
    pairs = rows_csv(three / "stats_paired.csv")
    pair_md = rows_md(three / "stats.md", "**HPSO against PSO")
    assert [p["initialization"] for p in pairs] == list(INITS)
    for p, line in zip(pairs, pair_md):
        d = np.array([find(runs, "hpso", p["initialization"], k)["fitness"]
                      - find(runs, "pso", p["initialization"], k)["fitness"] for k in range(3)])
        wins = int(np.sum(d < 0))
        assert int(p["hpso_wins"]) == wins and float(p["hpso_win_share"]) == wins / 3
        assert float(p["mean_difference"]) == pytest.approx(d.mean(), rel=1e-12)
        assert float(p["wilcoxon_p"]) == pytest.approx(wilcoxon_p(d), rel=1e-12)
        assert line[1:3] == [f"{wins}/3 seeds", f"{100 * wins / 3:.0f} %"]
        assert line[4] == f"{wilcoxon_p(d):.2g}"


def test_stdout_prints_the_tables(tmp_path, capsys):
    assert reproduce(tmp_path, "--init", "box", "--joint", "3") == 0
    captured = capsys.readouterr()
    assert (tmp_path / "table2.md").read_text() in captured.out
    assert (tmp_path / "initialization.md").read_text() in captured.out
    assert captured.err == ""  # --quiet: no progress bar
    names = {p.name for p in tmp_path.iterdir()}
    assert "fig4_joint3.png" in names and "fig_initialization.png" not in names
    assert load(tmp_path)["settings"]["initializations"] == ["box"]


def test_progress_bar_on_stderr(tmp_path, capsys):
    assert cli.main(["reproduce", "--out", str(tmp_path), "--particles", "10",
                     "--iterations", "5", "--init", "around"]) == 0
    err = capsys.readouterr().err
    assert "10/10" in err and "hpso around seed 0" in err


@pytest.mark.parametrize("args, message", [
    (["--init", "boxx"], "unknown initialization 'boxx'"),
    (["--init", "box,box"], "names a mode twice"),
    (["--init", ","], "--init needs at least one"),
    (["--runs", "0"], "--runs must be >= 1, got 0"),
    (["--joint", "7"], "--joint must be in 1..6, got 7"),
    (["--particles", "0"], "particles"),
    (["--iterations", "-3"], "iterations"),
    (["--particles", "3"], "SwarmOptions.subgroups must be <= particles (3), got 4"),
])
def test_bad_arguments_exit_2_and_write_nothing(tmp_path, capsys, args, message):
    out = tmp_path / "never"
    assert cli.main(["reproduce", "--out", str(out), "--quiet", *args]) == 2
    err = capsys.readouterr().err
    assert err.startswith("timejerk reproduce: error: ") and message in err
    assert not out.exists()


def test_unwritable_output_exits_1(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert reproduce(blocker / "sub") == 1
    assert "cannot create --out" in capsys.readouterr().err


def test_console_script(tmp_path):
    script = Path(sys.executable).with_name("timejerk")
    assert script.exists(), script
    done = subprocess.run([str(script), "reproduce", "--out", str(tmp_path), "--particles", "10",
                           "--iterations", "5", "--init", "box_with_baseline", "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "**Table II**" in done.stdout and done.stderr == ""
    assert (tmp_path / "table2.md").read_text() in done.stdout
    assert {"table2.csv", "runs.json", "fig4_joint2.png"} <= {p.name for p in tmp_path.iterdir()}
    help_text = subprocess.run([str(script), "reproduce", "--help"], capture_output=True,
                               text=True, timeout=60).stdout
    for option in ("--runs", "--out", "--init", "--joint", "--quiet"):
        assert option in help_text
