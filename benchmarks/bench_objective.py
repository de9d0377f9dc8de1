"""Benchmark of the time-jerk objective: microseconds per evaluate of the C++ core
(benchmarks/cpp/bench_objective.cpp, one thread) for k = 3, 5, 7 and N = 25 ... 1600 with 6
joints, the Python binding's evaluate / evaluate_batch, and the SciPy reference
(tests/python/reference.py: reference_evaluate, 64 samples per interval for the maxima) on identical
input, measured side by side in this run. Writes benchmarks/out/objective.json.

    .venv/bin/python benchmarks/bench_objective.py [--quick]
"""

from __future__ import annotations

import json
import pathlib
import subprocess
import sys

import numpy as np

import timejerk

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "python"))
import reference as R  # noqa: E402  (the SciPy oracle lives with the tests, not in the package)
from timing import best_time

ROOT = pathlib.Path(__file__).resolve().parents[1]
BINARY = ROOT / "build" / "cmake" / "bench_objective"


def best_us(f, repeats: int = 5) -> float:
    """Best of `repeats` batches of the mean time per call [us] (the machine is shared)."""
    return best_time(f, repeat=repeats, batch_time=0.04) * 1e6


def inputs(N: int, perturbed: bool):
    """The C++ benchmark's two inputs (same formulas)."""
    return R.synthetic_waypoints(N, 6), R.synthetic_dt(N, spread=0.3 if perturbed else 0.0)


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    if not BINARY.exists():
        print(f"missing {BINARY}: run `make bench-build` first", file=sys.stderr)
        return 1
    lines = subprocess.run([str(BINARY)] + (["--quick"] if quick else []), check=True,
                           capture_output=True, text=True).stdout.splitlines()
    cpp = [json.loads(line) for line in lines]
    rows = {(r["degree"], r["input"], r["N"]): r for r in cpp if "degree" in r}
    batch = {r["threads"]: r["us_per_row"] for r in cpp if "batch_rows" in r}

    results = {"cpp": cpp, "reference": [], "python": []}
    print("C++ evaluate [us] (spline share in parentheses), 6 joints, one thread")
    sizes = sorted({N for (_, _, N) in rows})
    for inp in ("nominal", "perturbed"):
        print(f"  {inp:9s} " + " ".join(f"{'N=' + str(N):>15s}" for N in sizes))
        for k in (3, 5, 7):
            cells = [f"{rows[(k, inp, N)]['evaluate_us']:7.1f} "
                     f"({rows[(k, inp, N)]['spline_us']:5.1f})" for N in sizes]
            print(f"  k = {k}     " + " ".join(cells))

    print("\nSciPy reference vs C++ at k = 7 (same input, this run)")
    print(f"  {'input':9s} {'N':>5s} {'reference [us]':>15s} {'C++ [us]':>9s} {'ratio':>7s}"
          f" {'binding [us]':>13s} {'J rel. diff':>11s}")
    ref_sizes = [25, 100, 400] if quick else [25, 100, 400, 1600]
    for inp in ("nominal", "perturbed"):
        for N in ref_sizes:
            if (7, inp, N) not in rows:
                continue
            Q, dt = inputs(N, inp == "perturbed")
            ref_us = best_us(lambda: R.reference_evaluate(Q, dt, 1.0, 2.0), repeats=3)
            objective = timejerk.TimeJerkObjective(Q, 1.0, 2.0)
            py_us = best_us(lambda: objective.evaluate(dt))
            e, r = objective.evaluate(dt), R.reference_evaluate(Q, dt, 1.0, 2.0)
            c = rows[(7, inp, N)]["evaluate_us"]
            rel = abs(e.jerk - r.jerk) / r.jerk
            print(f"  {inp:9s} {N:5d} {ref_us:15.0f} {c:9.1f} {ref_us / c:7.0f} {py_us:13.1f}"
                  f" {rel:11.1e}")
            results["reference"].append(dict(input=inp, N=N, reference_us=ref_us, cpp_us=c,
                                             ratio=ref_us / c, binding_us=py_us, jerk_rel_diff=rel))

    N = 100
    Q, dt = inputs(N, True)
    objective = timejerk.TimeJerkObjective(Q, 1.0, 2.0)
    X = np.stack([dt * (0.8 + 0.4 * r / 256) for r in range(256)])
    print(f"\nevaluate_batch, N = {N}, k = 7, 256 perturbed rows [us per row]")
    for threads in (1, 2):
        us = best_us(lambda: objective.evaluate_batch(X, threads=threads), repeats=3) / len(X)
        cpp_us = batch.get(threads, float("nan"))
        print(f"  Python, threads={threads}: {us:6.1f}    C++ binary: {cpp_us:6.1f}")
        results["python"].append(dict(call="evaluate_batch", threads=threads, us_per_row=us))

    out = ROOT / "benchmarks" / "out"
    out.mkdir(parents=True, exist_ok=True)
    (out / "objective.json").write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
