"""The gradient planner through the product (beyond the paper): timejerk.optimize with "sqp" and
"hpso+sqp", time-optimal mode, task files naming the methods, `timejerk plan`'s default, the
Pareto front and `timejerk pareto`."""

import csv
import pathlib
import sys

import numpy as np
import pytest

import timejerk as tj
from timejerk import _core
from timejerk.cli import main
from timejerk.pareto import pareto
from timejerk.taskfile import parse_task_file

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from test_taskfile import BASE  # noqa: E402


@pytest.fixture(scope="module")
def paper():
    return tj.Task.paper()


def test_sqp_reaches_the_optimum_certified_feasible(paper):
    r = tj.optimize(paper, "sqp")
    assert r.method is tj.Method.sqp and r.status is tj.SqpStatus.converged
    assert r.feasible and r.trajectory.check(1000.0).within_limits
    assert r.fitness <= 8.2075 * 1.0005  # SciPy SLSQP + finite differences: 8.2075
    # history: best certified-feasible fitness per objective+gradient evaluation, non-increasing
    assert len(r.history) == r.evaluations == r.sqp.evaluations
    assert np.all(np.diff(r.history) <= 0) and r.history[-1] == pytest.approx(r.fitness)
    assert r.history[0] == pytest.approx(paper.objective.evaluate(paper.uniform_dt).fitness)


def test_hpso_sqp_is_no_worse_than_its_swarm_and_counts_both(paper):
    r = tj.optimize(paper, "hpso+sqp", particles=20, iterations=15, seed=3)
    assert r.method is tj.Method.hpso_sqp and r.feasible
    assert r.evaluations == 20 * 15 + r.sqp.evaluations
    assert len(r.history) == 15 + r.sqp.evaluations
    assert r.fitness <= r.history[14] and r.fitness <= 8.2075 * 1.001


def test_a_start_is_never_made_worse(paper):
    start = paper.uniform_dt * np.linspace(0.9, 1.1, paper.intervals)
    assert paper.objective.evaluate(start).feasible
    r = tj.optimize(paper, "sqp", start=start, sqp=tj.SqpOptions(max_evaluations=5))
    assert r.evaluations == 5 and r.status is tj.SqpStatus.max_evaluations
    assert r.fitness <= paper.objective.evaluate(start).fitness
    with pytest.raises(ValueError, match="start"):
        tj.optimize(paper, "hpso", start=start)


def test_time_optimal_mode_binds_a_limit_everywhere(paper):
    fast = paper.replace(a=1.0, b=0.0)
    r = tj.optimize(fast, "sqp")
    # automatic: the lagrangian engine for time alone from LAGRANGIAN_TIME_ALONE_INTERVALS
    assert fast.intervals >= _core.LAGRANGIAN_TIME_ALONE_INTERVALS
    assert r.sqp.algorithm is tj.SqpAlgorithm.lagrangian and r.feasible
    assert r.fitness == pytest.approx(r.total_time)
    # no uniform timing is as fast: the fastest feasible uniform scale by bisection
    lo, hi = 0.01, 1.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        ok = fast.objective.evaluate(paper.uniform_dt * mid).feasible
        lo, hi = (lo, mid) if ok else (mid, hi)
    assert r.total_time < 0.95 * hi * paper.uniform_dt.sum()
    # TOPP-RA re-times the same waypoints to ~5.3 s (benchmarks/README.md): within 4 %
    assert r.total_time <= 1.04 * 5.3160


def test_lagrangian_weighted_plan_reaches_auglags_optimum_in_long_subproblems(paper):
    # The weighted optimum (a = 0.9, b = 0.1) has no limit row active: once a subproblem ends
    # with none active and zero multipliers, the next goes on longer rather than restarting
    # L-BFGS's memory (8.20748005 in 512 evaluations when every subproblem was 80 long).
    options = tj.SqpOptions(algorithm=tj.SqpAlgorithm.lagrangian)
    r = tj.optimize(paper, "sqp", sqp=options)
    auglag = tj.optimize(paper, "sqp", sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.auglag_lbfgs))
    assert r.status is tj.SqpStatus.converged and r.feasible
    assert r.trajectory.check(1000.0).within_limits
    assert r.fitness <= 8.20748 and r.fitness <= (1.0 + 1e-7) * auglag.fitness
    assert r.sqp.evaluations <= 450


def test_lagrangian_time_alone_leaves_the_rest_end_local_optimum(paper):
    # One leg ends at 1.0225x TOPP-RA's duration on these waypoints (its intervals next to the
    # rest ends too long); the second leg from reshaped ends, with longer subproblems, reaches
    # 1.0105x in the same budget.
    fast = paper.replace(a=1.0, b=0.0)
    options = tj.SqpOptions(algorithm=tj.SqpAlgorithm.lagrangian)
    r = tj.optimize(fast, "sqp", sqp=options)
    assert r.feasible and r.sqp.evaluations <= options.max_evaluations
    assert r.total_time <= 1.02 * 5.3551  # TOPP-RA, grid 404 (benchmarks/bench_dense.py)
    assert "two legs" in r.sqp.message
    best = [it.best_fitness for it in r.sqp.history]
    assert best[-1] == pytest.approx(r.total_time) and all(np.diff(best) <= 0)
    again = tj.optimize(fast, "sqp", sqp=options)
    assert np.array_equal(again.dt, r.dt)


def test_time_alone_is_within_half_a_percent_of_the_best_of_its_starts(paper):
    # From any feasible start: the default time alone from the uniform dt and from log-normal
    # perturbations of it (its own forward-backward start competes with the given one), against
    # the best of them and of SLSQP from the uniform dt (5.40112 s, the best of 10 starts of
    # SLSQP in benchmarks/README.md).
    fast = paper.replace(a=1.0, b=0.0)
    rng = np.random.default_rng(7)
    starts = [None] + [paper.uniform_dt * np.exp(rng.normal(0.0, 0.3, paper.intervals))
                       for _ in range(4)]
    runs = [tj.optimize(fast, "sqp", **({} if s is None else {"start": s})) for s in starts]
    slsqp = tj.optimize(fast, "sqp", sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.slsqp))
    assert all(r.feasible and r.sqp.algorithm is tj.SqpAlgorithm.lagrangian for r in runs)
    assert slsqp.feasible and slsqp.total_time == pytest.approx(5.40112, abs=1e-4)
    best = min([r.total_time for r in runs] + [slsqp.total_time])
    assert max(r.total_time for r in runs) <= 1.005 * best


@pytest.mark.parametrize("name, method", [("sqp", tj.Method.sqp),
                                          ("hpso+sqp", tj.Method.hpso_sqp)])
def test_task_files_name_the_sqp_methods(name, method):
    loaded = parse_task_file(BASE + f'\n[optimizer]\nmethod = "{name}"\n')
    assert loaded.optimizer["method"] == name
    assert tj.planning.plan_method(name) is method


def test_plan_uses_sqp_when_the_task_file_names_no_method(capsys, tmp_path):
    file = tmp_path / "plain.toml"
    file.write_text(BASE)
    assert "method" not in parse_task_file(BASE).optimizer
    code = main(["plan", str(file), "--out", str(tmp_path), "--quiet", "--export", "none"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "method     sqp, seed" in out and "SQP converged in" in out


def front_is_monotone(front, rtol=1e-4):
    t = np.array([p.total_time for p in front])
    j = np.array([p.jerk for p in front])
    return bool(np.all(np.diff(t) >= -rtol * t[1:]) and np.all(np.diff(j) <= rtol * j[:-1]))


def test_pareto_front_is_monotone_and_warm_started(paper):
    task = paper.replace(intervals=40)
    front = pareto(task, points=6)
    assert [p.a for p in front] == pytest.approx([1.0, 0.82, 0.64, 0.46, 0.28, 0.1])
    assert [p.b for p in front] == pytest.approx([0.0, 0.18, 0.36, 0.54, 0.72, 0.9])
    assert all(p.result.feasible for p in front)
    assert front_is_monotone(front)
    assert front[-1].total_time > 2 * front[0].total_time
    # each point is the optimum of its weights: no other point of the front does better on them
    for p in front:
        for q in front:
            assert p.a * p.total_time + p.b * p.jerk <= \
                (p.a * q.total_time + p.b * q.jerk) * (1 + 1e-5)
    # time alone ran on the second thread: the same as planning it alone, bit for bit
    alone = tj.optimize(task.replace(a=1.0, b=0.0), "sqp")
    assert np.array_equal(front[0].result.dt, alone.dt)
    again = pareto(task, points=6)
    assert all(np.array_equal(p.result.dt, q.result.dt) for p, q in zip(front, again))
    with pytest.raises(ValueError, match="points"):
        pareto(task, points=1)
    with pytest.raises(ValueError, match="method"):
        pareto(task, method="hpso")


def test_pareto_near_time_alone_runs_the_lagrangian_engine(paper):
    # The weighted points with b <= NEAR_TIME_ALONE run the lagrangian engine (AUGLAG creeps
    # there), the others AUGLAG; the point next to time alone against AUGLAG from the same
    # neighbour's dt.
    from timejerk.pareto import NEAR_TIME_ALONE

    task = paper.replace(intervals=60)
    front = pareto(task, points=20)
    assert front_is_monotone(front) and all(p.result.feasible for p in front)
    for p in front[1:]:
        assert p.result.sqp.algorithm is (tj.SqpAlgorithm.lagrangian if p.b <= NEAR_TIME_ALONE
                                          else tj.SqpAlgorithm.auglag_lbfgs)
    near = front[1]
    assert 0.0 < near.b <= NEAR_TIME_ALONE < front[3].b
    auglag = tj.optimize(task.replace(a=near.a, b=near.b), "sqp", start=front[2].result.dt,
                         sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.auglag_lbfgs))
    assert near.result.fitness <= (1.0 + 5e-4) * auglag.fitness
    # a given `sqp` holds for every point
    given = pareto(task, points=20, sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.auglag_lbfgs))
    assert all(p.result.sqp.algorithm is tj.SqpAlgorithm.auglag_lbfgs for p in given[1:])


def test_pareto_command_writes_csv_and_figure(capsys, tmp_path):
    file = tmp_path / "small.toml"
    file.write_text(BASE + '\n[optimizer]\nparticles = 8\niterations = 5\n')
    out_dir = tmp_path / "out"
    code = main(["pareto", str(file), "--points", "5", "--out", str(out_dir)])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert sorted(p.name for p in out_dir.iterdir()) == ["fig_pareto.png", "pareto.csv"]
    with open(out_dir / "pareto.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 5 and rows[0]["b"] == "0"
    assert all(r["feasible"] == "1" for r in rows)
    t = [float(r["total_time_s"]) for r in rows]
    assert t == sorted(t)
    assert (out_dir / "fig_pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "5 Pareto points" in out
    # a second run that cannot write the figure leaves the first run's pair untouched
    before = (out_dir / "pareto.csv").read_bytes()
    (out_dir / "fig_pareto.png").unlink()
    (out_dir / "fig_pareto.png").mkdir()
    assert main(["pareto", str(file), "--points", "3", "--out", str(out_dir)]) == 1
    assert "fig_pareto.png: it is a directory" in capsys.readouterr().err
    assert (out_dir / "pareto.csv").read_bytes() == before
    assert sorted(p.name for p in out_dir.iterdir()) == ["fig_pareto.png", "pareto.csv"]


def test_ctrl_c_stops_the_sqp(paper):
    import os
    import signal
    import threading
    import time

    # SLSQP asked for by name, ~1 s at N = 100 (time alone's default engine there, the
    # lagrangian one, can end on its own stop rules within the 0.15 s before the signal)
    fast = paper.replace(a=1.0, b=0.0)
    timer = threading.Timer(0.15, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            tj.optimize(fast, "sqp", sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.slsqp,
                                                       max_evaluations=100000, ftol_rel=0,
                                                       xtol_rel=0))
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 5.0
