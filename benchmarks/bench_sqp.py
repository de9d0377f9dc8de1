"""The gradient planner's engine (beyond the paper): exact gradients and NLopt's solvers.

1. build/cmake/bench_gradient: evaluate vs evaluate + gradient (T, J, fitness and the 3n maxima)
   and limit_constraints (the SQP callback) at N = 25 ... 1600, n = 6, k = 7.
2. timejerk._core.sqp_minimize on Task.paper() from the uniform dt with each NLopt algorithm
   (SLSQP, MMA, CCSAQ, AUGLAG+LBFGS): fitness, wall time, evaluations, status.
3. The default from 20 random starts (dt = uniform x U(0.4, 1.5), seed 11): spread of the results.
4. Time alone (a = 1, b = 0) on Task.paper()'s waypoints beside TOPP-RA (4000 grid intervals,
   same limits; when toppra is installed): certified T against TOPP-RA's duration.
5. examples/tasks/ur5_glue_seam.toml (per-joint limits, jmax) beside SciPy's SLSQP with finite
   differences on the same objective (log dt in [0.05, 2] x uniform, constraints
   1 - max/limit >= 0 per joint and limited quantity), the reference of the SQP engine.
6. timejerk.pareto(Task.paper(), points=20): wall time, monotonicity of the front.

    .venv/bin/python benchmarks/bench_sqp.py [--quick]
"""

import json
import pathlib
import subprocess
import sys
import time

import numpy as np

import timejerk
from timejerk import _core
from timing import best_time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BINARY = ROOT / "build" / "cmake" / "bench_gradient"
TARGET = 8.2075 * 1.0005  # SciPy SLSQP + finite differences on the same objective


def main(quick: bool) -> None:
    print("1. evaluate vs evaluate + gradient (one thread, k = 7, n = 6), us per call")
    if not BINARY.exists():
        print(f"missing {BINARY}: run `make bench-build` first", file=sys.stderr)
        sys.exit(1)
    lines = subprocess.run([str(BINARY)] + (["--quick"] if quick else []), check=True,
                           capture_output=True, text=True).stdout.splitlines()
    rows = [json.loads(line) for line in lines]
    print(f"{'N':>6} {'evaluate':>10} {'+gradient':>10} {'ratio':>6} {'constraints':>12} "
          f"{'rows':>6} {'w/ grad':>8}")
    for r in rows:
        print(f"{r['N']:>6} {r['evaluate_us']:>10.1f} {r['evaluate_gradient_us']:>10.1f} "
              f"{r['ratio']:>6.2f} {r['limit_constraints_us']:>12.1f} {r['constraint_rows']:>6} "
              f"{r['rows_with_gradient']:>8}")

    task = timejerk.Task.paper()
    obj = task.objective
    uniform = task.uniform_dt
    print(f"\n2. sqp_minimize on Task.paper() (N = {task.intervals}) from the uniform dt "
          f"(fitness {obj.evaluate(uniform).fitness:.4f}); target <= {TARGET:.4f} in <= 100 ms")
    print(f"{'algorithm':>14} {'fitness':>9} {'T [s]':>7} {'J':>7} {'ms':>8} {'evals':>6}  status")
    repeats = 1 if quick else 3
    for algorithm in [_core.SqpAlgorithm.slsqp, _core.SqpAlgorithm.mma,
                      _core.SqpAlgorithm.ccsaq, _core.SqpAlgorithm.auglag_lbfgs,
                      _core.SqpAlgorithm.automatic]:
        opts = _core.SqpOptions()
        opts.algorithm = algorithm
        opts.reference_interval = float(uniform[0])
        opts.max_evaluations = 3000
        seconds = best_time(lambda: _core.sqp_minimize(obj, uniform, opts), repeats, 0.0)
        r = _core.sqp_minimize(obj, uniform, opts)  # deterministic: the timed runs' result
        e = r.evaluation
        print(f"{algorithm.name:>14} {e.fitness:>9.4f} {e.total_time:>7.3f} {e.jerk:>7.3f} "
              f"{seconds * 1e3:>8.1f} {r.evaluations:>6}  {r.status.name}"
              f"{'' if r.feasible else ' (infeasible)'}")

    for method in ("sqp", "hpso+sqp"):
        t0 = time.perf_counter()
        r = timejerk.optimize(task, method)
        print(f"  timejerk.optimize(task, {method!r}): fitness {r.fitness:.5f}, "
              f"{(time.perf_counter() - t0) * 1e3:.0f} ms, {r.evaluations} evaluations, "
              f"{r.status.name}")
    print("\n3. default options from 20 random starts (uniform x U(0.4, 1.5), seed 11)")
    rng = np.random.default_rng(11)
    opts = _core.SqpOptions()
    opts.reference_interval = float(uniform[0])
    results, times = [], []
    for _ in range(5 if quick else 20):
        start = uniform * rng.uniform(0.4, 1.5, uniform.shape)
        t0 = time.perf_counter()
        r = _core.sqp_minimize(obj, start, opts)
        times.append(time.perf_counter() - t0)
        results.append(r.evaluation.fitness if r.feasible else float("inf"))
    results = np.array(results)
    best = results.min()
    print(f"  best {best:.5f}, worst {results.max():.5f} ({(results.max() / best - 1) * 100:.3f} % "
          f"above), all within 0.1 %: {bool(np.all(results <= best * 1.001))}; "
          f"median {np.median(times) * 1e3:.0f} ms per run")


def time_alone(quick: bool) -> None:
    task = timejerk.Task.paper()
    uniform = task.uniform_dt
    obj = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax, task.jmax, a=1.0,
                                     b=0.0, degree=task.degree)
    print("\n4. time alone (a = 1, b = 0) on Task.paper()'s waypoints, from the uniform dt")
    try:
        import logging

        import toppra
        import toppra.algorithm
        import toppra.constraint

        logging.getLogger("toppra").setLevel(logging.ERROR)
        geometric = toppra.SplineInterpolator(task.arc_lengths / task.path.length, task.waypoints)
        instance = toppra.algorithm.TOPPRA(
            [toppra.constraint.JointVelocityConstraint(np.column_stack([-task.vmax, task.vmax])),
             toppra.constraint.JointAccelerationConstraint(
                 np.column_stack([-task.amax, task.amax]))],
            geometric, parametrizer="ParametrizeConstAccel",
            gridpoints=np.linspace(0.0, 1.0, 4001))
        t0 = time.perf_counter()
        topp = instance.compute_trajectory().duration
        print(f"  TOPP-RA (4000 grid intervals; limits at grid points only): T = {topp:.4f} s "
              f"({(time.perf_counter() - t0) * 1e3:.0f} ms)")
    except ImportError:
        topp = None
        print("  toppra not installed: no reference")
    for algorithm in [_core.SqpAlgorithm.slsqp, _core.SqpAlgorithm.auglag_lbfgs]:
        opts = _core.SqpOptions()
        opts.algorithm = algorithm
        opts.reference_interval = float(uniform[0])
        opts.max_evaluations = 1000 if quick else 5000
        t0 = time.perf_counter()
        r = _core.sqp_minimize(obj, uniform, opts)
        seconds = time.perf_counter() - t0
        ratio = f", {r.evaluation.total_time / topp:.4f} x TOPP-RA" if topp else ""
        print(f"  {algorithm.name:>13}: certified T = {r.evaluation.total_time:.4f} s{ratio} "
              f"({seconds * 1e3:.0f} ms, {r.evaluations} evaluations, {r.status.name})")


def glue_seam() -> None:
    from scipy.optimize import minimize

    task = timejerk.load_task_file(ROOT / "examples" / "tasks" / "ur5_glue_seam.toml").task
    obj = task.objective
    uniform = task.uniform_dt
    limits = [obj.vmax, obj.amax] + ([obj.jmax] if obj.jmax is not None else [])
    print(f"\n5. {task.intervals} intervals of ur5_glue_seam.toml (jmax "
          f"{'set' if obj.jmax is not None else 'none'}), from the uniform dt "
          f"(fitness {obj.evaluate(uniform).fitness:.4f})")
    count = [0]

    def f(z):
        count[0] += 1
        return obj.evaluate(np.exp(z)).fitness

    def g(z):
        count[0] += 1
        e = obj.evaluate(np.exp(z))
        maxima = [e.max_velocity, e.max_acceleration, e.max_jerk][:len(limits)]
        return np.concatenate([1 - m / lim for m, lim in zip(maxima, limits)])

    z0 = np.log(uniform)
    bounds = list(zip(np.log(0.05 * uniform), np.log(2.0 * uniform)))
    t0 = time.perf_counter()
    res = minimize(f, z0, method="SLSQP", bounds=bounds,
                   constraints=[{"type": "ineq", "fun": g}], options={"maxiter": 500})
    scipy_s = time.perf_counter() - t0
    e = obj.evaluate(np.exp(res.x))
    print(f"  SciPy SLSQP + FD: fitness {e.fitness:.5f} (certified feasible: {e.feasible}), "
          f"{scipy_s:.2f} s, {count[0]} evaluations")
    opts = _core.SqpOptions()
    opts.reference_interval = float(uniform[0])
    t0 = time.perf_counter()
    r = _core.sqp_minimize(obj, uniform, opts)
    print(f"  sqp_minimize (default): fitness {r.evaluation.fitness:.5f} (certified feasible: "
          f"{r.feasible}), {(time.perf_counter() - t0) * 1e3:.0f} ms, {r.evaluations} "
          f"evaluations, {r.status.name}")


def serial_sweep(task, points: int = 20) -> float:
    """pareto() with its time-alone point planned after the sweep on the same thread (the
    previous implementation: from its neighbour's dt), for the A/B."""
    from timejerk.pareto import weights

    t0 = time.perf_counter()
    start = None
    for a, b in reversed(weights(points)):
        result = timejerk.optimize(task.replace(a=a, b=b), "sqp", start=start)
        start = result.dt
    return time.perf_counter() - t0


def front() -> None:
    task = timejerk.Task.paper()
    serial, parallel = [], []
    for _ in range(3):  # alternating pairs: the machine's load changes
        serial.append(serial_sweep(task))
        t0 = time.perf_counter()
        points = timejerk.pareto(task, points=20)
        parallel.append(time.perf_counter() - t0)
    t = np.array([p.total_time for p in points])
    j = np.array([p.jerk for p in points])
    monotone = bool(np.all(np.diff(t) >= -1e-4 * t[1:]) and np.all(np.diff(j) <= 1e-4 * j[:-1]))
    first = points[0].result
    print(f"\n6. pareto(Task.paper(), points=20): {' / '.join(f'{x:.2f}' for x in parallel)} s "
          f"(target < 1 s; time alone on a second thread: {first.wall_time:.2f} s, "
          f"{first.evaluations} evaluations); one thread, same points: "
          f"{' / '.join(f'{x:.2f}' for x in serial)} s; "
          f"{sum(p.result.evaluations for p in points)} evaluations, all feasible: "
          f"{all(p.result.feasible for p in points)}, monotone: {monotone}; "
          f"T {t[0]:.3f} .. {t[-1]:.3f} s, J {j[0]:.3f} .. {j[-1]:.3f}")


if __name__ == "__main__":
    quick = "--quick" in sys.argv[1:]
    main(quick)
    time_alone(quick)
    glue_seam()
    front()
