"""The planner at the paper's budget on Task.paper(): timejerk vs pyswarms + the SciPy reference.

1. timejerk.optimize(Task.paper(), method) for PSO and HPSO with 100 particles x 400 iterations
   (D = N = 100, degree 7), threads = 1 and 2: wall time (best of --repeats), speed-up, best
   fitness, and whether the two thread counts gave bit-identical results.
2. pyswarms' GlobalBestPSO with the same M, iterations, c1 = c2 = 1.49445, w = 0.8, box
   [0.25, 2] x 0.2 s, velocity bound 0.2 x box width and the uniform baseline as particle 0,
   driving tests/python/reference.py: reference_evaluate (NumPy/SciPy: make_interp_spline, dense
   sampling) with a penalty 1e3 x violation for the limits: wall time, time ratio to timejerk,
   best fitness, and that point's certified feasibility (C++ objective).

The reference objective costs ~8 ms per call, so the full pyswarms budget takes minutes;
--pyswarms-iterations K runs only K iterations and extrapolates its time to the full budget
(the fitness is then the one reached after K iterations, and the table says so).

Usage: python benchmarks/bench_planner.py [--repeats 3] [--pyswarms-iterations 400]
Writes benchmarks/out/bench_planner.json (not committed).
"""

import argparse
import json
import logging
import pathlib
import sys
import time

import numpy as np

import timejerk as tj
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))
from reference import reference_evaluate  # noqa: E402  (the SciPy oracle of the tests)

ROOT = pathlib.Path(__file__).resolve().parents[1]
PARTICLES, ITERATIONS = 100, 400
C1 = C2 = 1.49445
W = 0.8
PENALTY = 1e3


def timejerk_runs(task, repeats: int) -> list[dict]:
    rows = []
    for method in ("pso", "hpso"):
        results = {}
        for threads in (1, 2):
            best, result = float("inf"), None
            for _ in range(repeats):
                start = time.perf_counter()
                result = tj.optimize(task, method, seed=0, threads=threads)
                best = min(best, time.perf_counter() - start)
            results[threads] = (best, result)
        (t1, r1), (t2, r2) = results[1], results[2]
        rows.append(dict(method=method, time_1=t1, time_2=t2, speedup=t1 / t2,
                         fitness=r2.fitness, total_time=r2.total_time, jerk=r2.jerk,
                         feasible=r2.feasible,
                         identical=bool(np.array_equal(r1.dt, r2.dt)
                                        and np.array_equal(r1.history, r2.history))))
    return rows


def pyswarms_run(task, iterations: int) -> dict:
    import pyswarms

    logging.getLogger("pyswarms").setLevel(logging.ERROR)
    W_, vmax, amax = task.waypoints, task.vmax, task.amax
    uniform = task.uniform_dt
    lo, hi = 0.25 * uniform, 2.0 * uniform

    def cost(X):
        values = np.empty(len(X))
        for i, dt in enumerate(X):
            e = reference_evaluate(W_, dt, vmax, amax, a=task.a, b=task.b, degree=task.degree)
            values[i] = e.fitness + PENALTY * e.violation
        return values

    rng = np.random.default_rng(0)
    init = rng.uniform(lo, hi, size=(PARTICLES, len(uniform)))
    init[0] = uniform
    optimizer = pyswarms.single.GlobalBestPSO(
        n_particles=PARTICLES, dimensions=len(uniform), options={"c1": C1, "c2": C2, "w": W},
        bounds=(lo, hi), velocity_clamp=(-0.2 * (hi - lo)[0], 0.2 * (hi - lo)[0]),
        init_pos=init, bh_strategy="nearest")
    start = time.perf_counter()
    best_cost, best_dt = optimizer.optimize(cost, iters=iterations, verbose=False)
    elapsed = time.perf_counter() - start
    certified = task.objective.evaluate(best_dt)
    return dict(iterations=iterations, time=elapsed, time_full=elapsed * ITERATIONS / iterations,
                penalised_fitness=float(best_cost), fitness=certified.fitness,
                feasible=certified.feasible, total_time=certified.total_time, jerk=certified.jerk)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--pyswarms-iterations", type=int, default=ITERATIONS)
    args = parser.parse_args()
    task = tj.Task.paper()
    uniform = tj.optimize(task, "uniform")
    print(f"Task.paper(): N = {task.intervals}, degree {task.degree}, budget {PARTICLES} x "
          f"{ITERATIONS}; uniform fitness {uniform.fitness:.5f}")
    rows = timejerk_runs(task, args.repeats)
    print(f"{'timejerk':10} {'1 thread':>10} {'2 threads':>10} {'speed-up':>9} {'fitness':>10} "
          f"{'T [s]':>8} {'J':>8}  identical")
    for r in rows:
        print(f"{r['method']:10} {r['time_1']:9.3f}s {r['time_2']:9.3f}s {r['speedup']:8.2f}x "
              f"{r['fitness']:10.5f} {r['total_time']:8.4f} {r['jerk']:8.4f}  {r['identical']}")
    ps = pyswarms_run(task, args.pyswarms_iterations)
    note = "" if ps["iterations"] == ITERATIONS else \
        f" ({ps['iterations']} iterations run, time extrapolated to {ITERATIONS})"
    pso = rows[0]
    print(f"pyswarms GlobalBestPSO + reference objective{note}: {ps['time_full']:.1f} s, "
          f"fitness {ps['fitness']:.5f} (feasible: {ps['feasible']}); "
          f"time ratio to timejerk PSO (2 threads): {ps['time_full'] / pso['time_2']:.0f}x, "
          f"(1 thread): {ps['time_full'] / pso['time_1']:.0f}x")
    out = ROOT / "benchmarks" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_planner.json").write_text(json.dumps(dict(timejerk=rows, pyswarms=ps), indent=1))


if __name__ == "__main__":
    main()
