"""The O(N) augmented-Lagrangian engine (SqpAlgorithm.lagrangian) on dense joint paths, beside
TOPP-RA in the same run.

1. One smooth 6-joint path (tests/python/reference.py's synthetic_waypoints) sampled at M = 100, 1000,
   10000 waypoints, time alone (a = 1, b = 0), vmax 1 rad/s, amax 2 rad/s^2. TOPP-RA (toppra,
   `TOPPRA` + `ParametrizeConstAccel`, a cubic spline through the same waypoints over their
   normalised chord length, grid 4M intervals capped at 20000) is timed with its Python driver
   (interpolator, constraints, solve, trajectory). timejerk's wall time includes building the
   objective; "evals" are the dense level's evaluations, "coarse" those of its coarser levels
   (every 10th knot, the engine's multigrid start above 400 intervals). Each solve runs in a
   fresh child process, which reports its peak RSS growth (ru_maxrss) during the solve, for
   memory against M.
2. The same paths with a binding jerk limit (half the certified max jerk of the unlimited
   result's largest joint, at most 20 rad/s^3): certified, and its wall time against the
   unlimited case.
3. Task.paper(): the sqp planner (a = 0.9, b = 0.1) with the default `automatic` and with
   `lagrangian`; time alone on its waypoints with `lagrangian` beside TOPP-RA (grid 4M);
   pareto 20 points, with the default engines and with the lagrangian engine for every point.
4. retime's time alone on the dense recorded Panda path of bench_knots.py at M = 50, 100, 200,
   300: the default engine choice with auto and waypoint knots beside SLSQP and AUGLAG alone.

Wall and process CPU time are reported side by side (the CPU time is the load-robust estimate
of an idle machine's wall time for these single-threaded solves).

5. Time alone from 10 starts on the ~100-interval paths (Task.paper()'s waypoints, part 4's
   Panda path and part 1's smooth path at M = 100): the default engine's worst against the
   best of it and SLSQP.

Usage: python benchmarks/bench_dense.py [--quick] [--skip-paper] [--skip-mid] [--skip-robust]
   (--quick: M = 100 and 1000 only, and M = 50-200 in part 4)
"""

import argparse
import json
import subprocess
import sys
import time

CHILD = r"""
import json, logging, re, resource, sys, time
import numpy as np
import timejerk as tj
from timejerk import _core
def synthetic_waypoints(intervals, dof=6):
    # tests/python/reference.py's smooth rest-to-rest path (benchmarks/cpp/bench_objective.cpp)
    A = np.array([1.5, -1.0, 2.0, -0.5, 1.0, -2.0])
    tau = np.arange(intervals + 1)[:, None] / intervals
    p = np.arange(dof)[None, :]
    sigma = tau - np.sin(2 * np.pi * tau) / (2 * np.pi)
    bump = np.sin(np.pi * tau) ** 2
    return (0.1 * p + A[p % 6] * sigma
            + (0.5 + 0.05 * (p % 6)) * bump * np.sin((p + 4) * np.pi * tau + 0.3 * p))
kind, m, jmax = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
q = synthetic_waypoints(m - 1, 6)
vmax, amax = np.full(6, 1.0), np.full(6, 2.0)
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
if kind == "toppra":
    import toppra, toppra.algorithm, toppra.constraint
    logging.getLogger("toppra").setLevel(logging.ERROR)
    cpu = time.process_time()
    start = time.perf_counter()
    chord = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(q, axis=0)).max(axis=1))])
    path = toppra.SplineInterpolator(chord / chord[-1], q)
    grid = np.linspace(0.0, 1.0, min(4 * m, 20000) + 1)
    inst = toppra.algorithm.TOPPRA(
        [toppra.constraint.JointVelocityConstraint(np.column_stack([-vmax, vmax])),
         toppra.constraint.JointAccelerationConstraint(np.column_stack([-amax, amax]))],
        path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory()
    wall = time.perf_counter() - start
    out = {"T": float(traj.duration), "wall": wall, "cpu": time.process_time() - cpu,
           "feasible": True, "jerk": 0.0}
else:
    cpu = time.process_time()
    start = time.perf_counter()
    obj = _core.TimeJerkObjective(q, vmax, amax, None if jmax <= 0 else np.full(6, jmax),
                                  a=1.0, b=0.0)
    dt0 = np.full(m - 1, 1.0 / (m - 1))
    opts = _core.SqpOptions(algorithm=_core.SqpAlgorithm.lagrangian, max_evaluations=3000)
    r = _core.sqp_minimize(obj, dt0, opts)
    wall = time.perf_counter() - start
    ev = r.evaluation
    out = {"T": float(ev.total_time), "wall": wall, "cpu": time.process_time() - cpu,
           "feasible": bool(r.feasible),
           "jerk": float(ev.max_jerk.max()), "evaluations": r.evaluations,
           "coarse": int(re.search(r"and (\d+) on coarser", r.message).group(1))
           if "on coarser" in r.message else 0,
           "status": str(r.status.name), "ratio": float(max((ev.max_velocity / vmax).max(),
                                                          (ev.max_acceleration / amax).max()))}
out["rss_mb"] = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024.0
print(json.dumps(out))
"""


def child(kind: str, m: int, jmax: float = 0.0) -> dict:
    done = subprocess.run([sys.executable, "-c", CHILD, kind, str(m), str(jmax)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{kind} M = {m} failed:\n{done.stderr}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def dense(ms) -> None:
    print("1-2. Smooth 6-joint path, M waypoints, time alone (vmax 1, amax 2); wall and process "
          "CPU time [s] side by side")
    print(f"{'M':>6} {'TOPP-RA T':>10} {'wall':>7} {'cpu':>7} {'RSS MB':>7} | {'lagrangian T':>12} "
          f"{'T/TOPP-RA':>9} {'wall':>7} {'cpu':>7} {'wall/TOPP':>9} {'cpu/TOPP':>8} {'evals':>6} "
          f"{'coarse':>6} {'RSS MB':>7} | {'jmax':>6} {'T':>8} {'wall':>7} {'cpu':>7} "
          f"{'cpu x unl.':>10} {'cert.':>5}")
    durations = {}
    for m in ms:
        ref = child("toppra", m)
        ours = child("lagrangian", m)
        jmax = min(20.0, 0.5 * ours["jerk"])
        jerk = child("lagrangian", m, jmax)
        durations[m] = ours["T"]
        print(f"{m:6d} {ref['T']:10.4f} {ref['wall']:7.3f} {ref['cpu']:7.3f} {ref['rss_mb']:7.1f} | "
              f"{ours['T']:12.4f} {ours['T'] / ref['T']:9.4f} {ours['wall']:7.3f} {ours['cpu']:7.3f} "
              f"{ours['wall'] / ref['wall']:9.2f} {ours['cpu'] / ref['cpu']:8.2f} "
              f"{ours['evaluations']:6d} {ours['coarse']:6d} {ours['rss_mb']:7.1f}"
              f" | {jmax:6.2f} {jerk['T']:8.4f} {jerk['wall']:7.3f} {jerk['cpu']:7.3f} "
              f"{jerk['cpu'] / ours['cpu']:10.2f} {'yes' if jerk['feasible'] else 'NO':>5}")
    if 1000 in durations and 10000 in durations:
        change = abs(durations[10000] / durations[1000] - 1.0)
        print(f"duration change M = 1000 -> 10000: {100 * change:.3f} %")


def paper() -> None:
    import logging

    import numpy as np
    import toppra
    import toppra.algorithm
    import toppra.constraint

    import timejerk as tj
    from timejerk import _core

    print("\n3. Task.paper() (CPU: process time, the load-robust estimate of an idle wall)")
    task = tj.Task.paper()
    for name, algorithm in (("automatic", _core.SqpAlgorithm.automatic),
                            ("lagrangian", _core.SqpAlgorithm.lagrangian)):
        cpu, start = time.process_time(), time.perf_counter()
        r = tj.optimize(task, "sqp", sqp=_core.SqpOptions(algorithm=algorithm))
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        print(f"sqp {name:11} fitness {r.fitness:.5f}  CPU {cpu * 1e3:7.1f} ms  wall "
              f"{wall * 1e3:7.1f} ms  evaluations {r.sqp.evaluations}  feasible {r.feasible}")
    logging.getLogger("toppra").setLevel(logging.ERROR)
    q = task.waypoints
    start = time.perf_counter()
    chord = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(q, axis=0)).max(axis=1))])
    inst = toppra.algorithm.TOPPRA(
        [toppra.constraint.JointVelocityConstraint(np.column_stack([-task.vmax, task.vmax])),
         toppra.constraint.JointAccelerationConstraint(np.column_stack([-task.amax, task.amax]))],
        toppra.SplineInterpolator(chord / chord[-1], q),
        gridpoints=np.linspace(0.0, 1.0, 4 * len(q) + 1), parametrizer="ParametrizeConstAccel")
    t_ref = inst.compute_trajectory().duration
    wall_ref = time.perf_counter() - start
    print(f"time alone on its waypoints: TOPP-RA {t_ref:.4f} s in {wall_ref * 1e3:.1f} ms wall")
    alone = task.replace(a=1.0, b=0.0)
    for name, algorithm in (("automatic", _core.SqpAlgorithm.automatic),
                            ("lagrangian", _core.SqpAlgorithm.lagrangian)):
        # the user-facing call (timejerk.optimize; automatic: the lagrangian engine from 48
        # intervals for time alone)
        cpu, start = time.process_time(), time.perf_counter()
        r = tj.optimize(alone, "sqp", sqp=_core.SqpOptions(algorithm=algorithm))
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        print(f"   {name:11} {r.total_time:.4f} s = {r.total_time / t_ref:.4f}x in CPU "
              f"{cpu * 1e3:.1f} ms, wall {wall * 1e3:.1f} ms, {r.sqp.evaluations} evaluations "
              f"({r.sqp.algorithm.name}), certified {r.feasible}")
    # (pareto runs time alone on a second thread: its CPU time is both threads')
    cpu, start = time.process_time(), time.perf_counter()
    front = tj.pareto(task, points=20)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    print(f"pareto 20 points: wall {wall:.3f} s, CPU {cpu:.3f} s ({len(front)} points)")
    start = time.perf_counter()
    fast = tj.pareto(task, points=20,
                     sqp=_core.SqpOptions(algorithm=_core.SqpAlgorithm.lagrangian))
    wall_fast = time.perf_counter() - start
    ratios = [p.result.fitness / q.result.fitness for p, q in zip(fast, front)]
    print(f"pareto 20 points, sqp=SqpOptions(algorithm=lagrangian): {wall_fast:.3f} s "
          f"({wall_fast / wall:.2f}x the default's wall); fitness / default's: time-alone end "
          f"{ratios[0]:.4f}, the other 19 at most {max(ratios[1:]):.4f}")


def mid(ms=(50, 100, 200, 300)) -> None:
    """4. retime's time alone on the dense recorded Panda path of bench_knots.py (item 4) at M
    waypoints: the default (the lagrangian engine from 120 intervals, beside SLSQP from 48)
    with knots "auto" (path_tolerance 0.01) and "waypoints", and the best of SLSQP and AUGLAG
    (the default below 48 intervals, before up to 300), each beside TOPP-RA."""
    import timejerk as tj
    from timejerk import _core

    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
    from bench_retime import PANDA_AMAX, PANDA_VMAX, panda_path, toppra_time

    print("\n4. retime, time alone, the dense recorded Panda path (Franka's vmax, amax); wall and "
          "process CPU time [s]")
    print(f"{'M':>5} {'TOPP-RA T':>9} {'timejerk':34} {'T':>8} {'T/TOPP-RA':>9} {'wall':>7} "
          f"{'cpu':>7} {'engine':>12}")
    for m in ms:
        q = panda_path(m)
        ref = toppra_time(q, PANDA_VMAX, PANDA_AMAX)[0]
        cases = [("default, knots='auto'", "auto", None), ("default, knots='waypoints'",
                                                         "waypoints", None)]
        cases += [(f"{name}, knots='waypoints'", "waypoints", algorithm) for name, algorithm in
                  (("SLSQP", _core.SqpAlgorithm.slsqp),
                   ("AUGLAG", _core.SqpAlgorithm.auglag_lbfgs))]
        runs = {}
        for label, knots, algorithm in cases:
            extra = {} if algorithm is None else {"sqp": _core.SqpOptions(algorithm=algorithm)}
            cpu, start = time.process_time(), time.perf_counter()
            r = tj.retime(q, vmax=PANDA_VMAX, amax=PANDA_AMAX, a=1.0, b=0.0, knots=knots,
                          **extra)
            wall, cpu = time.perf_counter() - start, time.process_time() - cpu
            runs[label] = (r, wall, cpu)
            print(f"{m:5d} {ref:9.4f} {label:34} {r.total_time:8.4f} {r.total_time / ref:9.4f} "
                  f"{wall:7.3f} {cpu:7.3f} {r.sqp.algorithm.name:>12}", flush=True)
        nlopt = [runs[k] for k in runs if k.startswith(("SLSQP", "AUGLAG"))]
        best = min(nlopt, key=lambda x: (not x[0].feasible, x[0].total_time))
        print(f"{m:5d} {ref:9.4f} {'best of SLSQP and AUGLAG (before)':34} "
              f"{best[0].total_time:8.4f} {best[0].total_time / ref:9.4f} "
              f"{sum(x[1] for x in nlopt):7.3f} {sum(x[2] for x in nlopt):7.3f}")


def robust(starts: int = 10) -> None:
    """5. Time alone from `starts` starts (the uniform dt and log-normal perturbations of it,
    sigma 0.3, seed 1) on the ~100-interval paths: Task.paper()'s waypoints (timejerk.optimize),
    the Panda path of part 4 and part 1's smooth path at M = 100 (waypoint knots,
    sqp_minimize), the default engine beside SLSQP; the default's worst against the best of
    all."""
    import numpy as np

    import timejerk as tj
    from timejerk import _core

    here = __import__("pathlib").Path(__file__).resolve().parent
    sys.path[:0] = [str(here), str(here.parent / "tests" / "python")]
    from bench_retime import PANDA_AMAX, PANDA_VMAX, panda_path
    from reference import synthetic_waypoints

    print(f"\n5. Time alone from {starts} starts (default engine and SLSQP; CPU per solve)")
    alone = tj.Task.paper().replace(a=1.0, b=0.0)
    objectives = {
        "panda M = 100": _core.TimeJerkObjective(panda_path(100), PANDA_VMAX, PANDA_AMAX, None,
                                                 a=1.0, b=0.0),
        "smooth M = 100": _core.TimeJerkObjective(synthetic_waypoints(99), np.ones(6),
                                                  np.full(6, 2.0), None, a=1.0, b=0.0)}

    def solve(name, algorithm, start):
        options = _core.SqpOptions(algorithm=algorithm)
        cpu = time.process_time()
        if name == "Task.paper()":
            r = tj.optimize(alone, "sqp", sqp=options, start=start)
            out = (r.total_time, r.feasible, r.sqp.algorithm.name, r.sqp.evaluations)
        else:
            r = _core.sqp_minimize(objectives[name], start, options)
            out = (r.evaluation.total_time, r.feasible, r.algorithm.name, r.evaluations)
        return out + (time.process_time() - cpu,)

    rng = np.random.default_rng(1)
    for name in ("Task.paper()", "panda M = 100", "smooth M = 100"):
        base = (np.asarray(alone.uniform_dt) if name == "Task.paper()"
                else np.full(objectives[name].dimension, 0.05))
        runs = {"default": [], "slsqp": []}
        for k in range(starts):
            start = base if k == 0 else base * np.exp(rng.normal(0.0, 0.3, base.size))
            runs["default"].append(solve(name, _core.SqpAlgorithm.automatic, start))
            runs["slsqp"].append(solve(name, _core.SqpAlgorithm.slsqp, start))
        feasible = [r[0] for rs in runs.values() for r in rs if r[1]]
        best = min(feasible)
        worst = max(r[0] if r[1] else float("inf") for r in runs["default"])
        slsqp = min(r[0] if r[1] else float("inf") for r in runs["slsqp"])
        print(f"{name:15} best of all {best:.5f} s (SLSQP's best {slsqp:.5f}); "
              f"default ({runs['default'][0][2]}) worst {worst:.5f} s = "
              f"{100 * (worst / best - 1):.3f} % above, CPU <= "
              f"{max(r[4] for r in runs['default']):.3f} s, evaluations <= "
              f"{max(r[3] for r in runs['default'])} (SLSQP <= "
              f"{max(r[4] for r in runs['slsqp']):.3f} s)", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--skip-paper", action="store_true")
    parser.add_argument("--skip-mid", action="store_true")
    parser.add_argument("--skip-robust", action="store_true")
    args = parser.parse_args()
    dense((100, 1000) if args.quick else (100, 1000, 10000))
    if not args.skip_paper:
        paper()
    if not args.skip_mid:
        mid((50, 100, 200) if args.quick else (50, 100, 200, 300))
    if not args.skip_robust:
        robust()


if __name__ == "__main__":
    main()
