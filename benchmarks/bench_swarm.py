"""Swarm engine benchmark (generic objective; the time-jerk objective has its own benchmark).

The paper's budget, 100 particles x 400 iterations, on a 100-D Rastrigin function:
1. the C++ binary build/cmake/bench_swarm: threads 1 vs 2 with an artificial cost of ~20 us per
   evaluation (a busy wait), and the engine's own overhead (cost 0);
2. the same from Python (timejerk.testing.BenchmarkFunction runs in C++ without the GIL);
3. pyswarms' GlobalBestPSO with the same M, iterations, c1, c2, w, velocity bound and boundary
   rule (clamp, pyswarms' "nearest") on a vectorised NumPy Rastrigin, with the same artificial
   cost (20 us per particle, busy-waited in Python) and without it; time ratios against
   timejerk measured side by side in this run.

Usage: python benchmarks/bench_swarm.py [--cost-us 20] [--repeats 3] [--quick]
Writes benchmarks/out/bench_swarm.json (not committed).
"""

import argparse
import importlib.util
import json
import logging
import pathlib
import subprocess
import sys
import time

import numpy as np

import timejerk as tj
from timejerk import testing

ROOT = pathlib.Path(__file__).resolve().parents[1]
BINARY = ROOT / "build" / "cmake" / "bench_swarm"
M, ITERATIONS, D = 100, 400, 100


def run_cpp(cost_us: float, repeats: int) -> list[dict]:
    if not BINARY.exists():
        print(f"  (skipped: {BINARY} not built; run `make bench-build`)")
        return []
    out = subprocess.run([str(BINARY), str(cost_us), str(repeats)], check=True,
                         capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def best_time(fn, repeats: int):
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - start)
    return best, result


def timejerk_run(method, threads: int, cost_us: float, iterations: int):
    f = testing.BenchmarkFunction(testing.BenchmarkFunctionKind.rastrigin, D, cost=cost_us * 1e-6)
    options = tj.SwarmOptions(method=method, particles=M, iterations=iterations, threads=threads,
                              initialization=tj.Initialization.box, seed=1)
    return tj.ParticleSwarm(options).minimize(f, f.lo, f.hi)


def spin(seconds: float) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


def pyswarms_run(cost_us: float, iterations: int, seed: int = 1) -> float:
    import pyswarms as ps

    logging.disable(logging.CRITICAL)  # pyswarms logs every run at INFO

    def rastrigin(x):  # (M, D) -> (M,)
        if cost_us > 0:
            spin(cost_us * 1e-6 * x.shape[0])  # the same artificial cost per particle
        return 10.0 * x.shape[1] + (x**2 - 10.0 * np.cos(2.0 * np.pi * x)).sum(axis=1)

    o = tj.SwarmOptions()
    vmax = o.velocity_fraction * 10.24
    np.random.seed(seed)
    # bh_strategy "nearest" clamps to the box like our default BoundaryHandling.clamp.
    opt = ps.single.GlobalBestPSO(M, D, {"c1": o.c1, "c2": o.c2, "w": o.inertia},
                                  bounds=(np.full(D, -5.12), np.full(D, 5.12)),
                                  velocity_clamp=(-vmax, vmax), bh_strategy="nearest")
    cost, _ = opt.optimize(rastrigin, iters=iterations, verbose=False)
    return float(cost)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cost-us", type=float, default=20.0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="40 iterations, 1 repeat")
    args = parser.parse_args(argv)
    iterations = 40 if args.quick else ITERATIONS
    repeats = 1 if args.quick else args.repeats
    report: dict = {"particles": M, "iterations": iterations, "dimension": D,
                    "cost_us": args.cost_us}

    print(f"1. C++ bench_swarm: {M} particles x {ITERATIONS} iterations, {D}-D Rastrigin")
    report["cpp"] = run_cpp(args.cost_us, repeats)
    for r in report["cpp"]:
        print(f"  {r['method']:4s} cost {r['cost_us']:4g} us: 1 thread {r['wall_time_1']:.3f} s, "
              f"2 threads {r['wall_time_2']:.3f} s, speed-up {r['speedup']:.2f}x, "
              f"identical {r['identical']}, best {r['fitness']:.4g}")

    print(f"2. Python timejerk.ParticleSwarm + BenchmarkFunction ({iterations} iterations)")
    rows = {}
    for cost in (args.cost_us, 0.0):
        for method in (tj.Method.pso, tj.Method.hpso):
            t1, r1 = best_time(lambda: timejerk_run(method, 1, cost, iterations), repeats)
            t2, r2 = best_time(lambda: timejerk_run(method, 2, cost, iterations), repeats)
            same = bool(np.array_equal(r1.history, r2.history))
            rows[(method.name, cost)] = (t1, t2, r2.fitness)
            print(f"  {method.name:4s} cost {cost:4g} us: 1 thread {t1:.3f} s, 2 threads {t2:.3f} s"
                  f", speed-up {t1 / t2:.2f}x, identical {same}, best {r2.fitness:.4g}")
            report.setdefault("python", []).append(
                {"method": method.name, "cost_us": cost, "wall_time_1": t1, "wall_time_2": t2,
                 "speedup": t1 / t2, "identical": same, "fitness": r2.fitness})

    # A Python objective pays one call per particle and holds the GIL: threads do not help.
    def rastrigin_point(x):
        return 10.0 * D + float((x**2 - 10.0 * np.cos(2.0 * np.pi * x)).sum())

    lo, hi = np.full(D, -5.12), np.full(D, 5.12)
    for threads in (1, 2):
        o = tj.SwarmOptions(method=tj.Method.pso, particles=M, iterations=iterations,
                            threads=threads, initialization=tj.Initialization.box, seed=1)
        tpy, rpy = best_time(lambda: tj.ParticleSwarm(o).minimize(rastrigin_point, lo, hi),
                             repeats)
        rows[("python_objective", threads)] = tpy
        print(f"  pso  Python objective (NumPy per point), {threads} thread(s): {tpy:.3f} s, "
              f"best {rpy.fitness:.4g}")
        report.setdefault("python_objective", []).append(
            {"threads": threads, "wall_time": tpy, "fitness": rpy.fitness})

    print(f"3. pyswarms GlobalBestPSO, same budget, NumPy Rastrigin ({iterations} iterations)")
    if importlib.util.find_spec("pyswarms") is None:
        print("  (skipped: pyswarms not installed)")
        return 0
    for cost in (args.cost_us, 0.0):
        tp, best = best_time(lambda: pyswarms_run(cost, iterations), repeats)
        t1, t2, ours = rows[("pso", cost)]
        print(f"  cost {cost:4g} us: pyswarms {tp:.3f} s (best {best:.4g}); timejerk pso "
              f"2 threads {t2:.3f} s (best {ours:.4g}): pyswarms / timejerk = {tp / t2:.2f}x "
              f"(1 thread: {tp / t1:.2f}x)")
        report.setdefault("pyswarms", []).append(
            {"cost_us": cost, "wall_time": tp, "fitness": best, "ratio_to_timejerk_2": tp / t2,
             "ratio_to_timejerk_1": tp / t1, "timejerk_fitness": ours})

    tp0 = report["pyswarms"][-1]["wall_time"]
    print(f"  cost    0 us: pyswarms {tp0:.3f} s; timejerk pso with a Python objective "
          f"{rows[('python_objective', 1)]:.3f} s: pyswarms / timejerk = "
          f"{tp0 / rows[('python_objective', 1)]:.2f}x")

    out = ROOT / "benchmarks" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_swarm.json").write_text(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
