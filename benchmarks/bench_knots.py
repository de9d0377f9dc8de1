"""Knots chosen by the planner (`timejerk.retime(..., knots="auto")`) on sparse joint paths.

1. 2-waypoint rest-to-rest moves, 1-7 joints, random distances and v/a/j limits: time alone
   (a = 1, b = 0) against the straight line's time optimum (bang-bang without jmax; with jmax
   the 1-DoF S-curve in the line parameter with each joint's limits scaled onto the line,
   equal to Ruckig's to 1e-9), and the wall time per move; knots="waypoints" (one septic piece)
   beside it on the first moves.
2. Polylines with corners and reversals: path_tolerance 0 against the stop-at-each-corner
   optimum, and path_tolerance > 0 (strictly faster, certified deviation within it).
3. Drake's KinematicTrajectoryOptimization (optional: `pip install drake`) on the same kind
   of 2-waypoint moves, same v/a/j limits, duration and wall time side by side, and on
   bench_dense.py's smooth path at M = 100 (skipped if drake does not import).
4. The README's Retiming examples beside TOPP-RA (v and a limits, time alone): a sparse
   MoveIt-style Panda path (6 waypoints with corners) and a dense recorded one (the Panda path
   of bench_retime.py at M = 200).

Usage: python benchmarks/bench_knots.py [--moves 1000] [--quick]
"""

import argparse
import math
import time

import sys

import numpy as np

import timejerk as tj
from timejerk.testing import line_optimum, random_move


def moves(count, rng, jerk):
    """T / optimum, wall and process CPU time [s] per move (the CPU time is the load-robust
    estimate of an idle machine's wall time: the retime is single-threaded), and the
    knots="waypoints" ratios of the first 20."""
    ratios, walls, cpus, old = [], [], [], []
    for k in range(count):
        W, vmax, amax, jmax = random_move(rng, jerk)
        optimum = line_optimum(W, vmax, amax, jmax)[0]
        cpu, start = time.process_time(), time.perf_counter()
        result = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0)
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu)
        assert result.feasible
        ratios.append(result.total_time / optimum)
        if k < 20:
            before = tj.retime(W, vmax=vmax, amax=amax, jmax=jmax, a=1.0, b=0.0,
                               knots="waypoints")
            old.append(before.total_time / optimum)
    return np.array(ratios), np.array(walls), np.array(cpus), np.array(old)


POLYLINES = {
    "3 joints, 5 corners + reversal": np.array(
        [[0.0, 0.0, 0.0], [0.8, 0.2, -0.3], [0.8, 1.0, 0.1], [0.2, 0.4, 0.4],
         [0.9, 0.5, 0.4], [0.1, 0.5, 0.4]]),
    "7 joints, back and forth 4x": np.array(
        [np.zeros(7), np.full(7, 0.6), np.zeros(7), np.full(7, 0.6), np.zeros(7)])
    + np.linspace(0, 0.1, 5)[:, None],
}
POLY_LIMITS = dict(vmax=1.5, amax=4.0, jmax=40.0)


def polylines():
    """Rows (path, tolerance, way, T / stop-at-corner optimum, certified deviation, wall [s],
    CPU [s], feasible, T / retime's T): retime, and Task.from_joint_path(knots="auto") planned
    by tj.optimize (the same core corner rounds) beside it."""
    rows = []
    for name, W in POLYLINES.items():
        n = W.shape[1]
        lim = {k: np.full(n, v) for k, v in POLY_LIMITS.items()}
        optimum = sum(line_optimum(W[i:i + 2], lim["vmax"], lim["amax"], lim["jmax"])[0]
                      for i in range(len(W) - 1))
        for tol in (0.0, 0.01, 0.05):
            wall, cpu = time.perf_counter(), time.process_time()
            r = tj.retime(W, **lim, a=1.0, b=0.0, path_tolerance=tol)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            dev = r.trajectory.check(1000.0).max_joint_deviation
            rows.append((name, tol, "retime", r.total_time / optimum, dev, wall, cpu,
                         r.feasible, 1.0))
            wall, cpu = time.perf_counter(), time.process_time()
            task = tj.Task.from_joint_path(W, knots="auto", path_tolerance=tol, a=1.0, b=0.0,
                                           **lim)
            t = tj.optimize(task, "sqp")
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            dev = t.trajectory.check(1000.0).max_joint_deviation
            rows.append((name, tol, "Task", t.total_time / optimum, dev, wall, cpu, t.feasible,
                         t.total_time / r.total_time))
    return rows


def drake_moves(count, rng):
    try:
        from pydrake.all import KinematicTrajectoryOptimization, Solve
    except ImportError:
        return None
    rows = []
    for _ in range(count):
        W, vmax, amax, jmax = random_move(rng, True)
        n = W.shape[1]
        optimum = line_optimum(W, vmax, amax, jmax)[0]
        start = time.perf_counter()
        trajopt = KinematicTrajectoryOptimization(n, 20)
        prog = trajopt.get_mutable_prog()
        trajopt.AddDurationCost(1.0)
        trajopt.AddPathPositionConstraint(W[0], W[0], 0)
        trajopt.AddPathPositionConstraint(W[1], W[1], 1)
        trajopt.AddVelocityBounds(-vmax, vmax)
        trajopt.AddAccelerationBounds(-amax, amax)
        trajopt.AddJerkBounds(-jmax, jmax)
        for s in (0.0, 1.0):
            trajopt.AddPathVelocityConstraint(np.zeros(n), np.zeros(n), s)
            trajopt.AddPathAccelerationConstraint(np.zeros(n), np.zeros(n), s)
        trajopt.AddDurationConstraint(0.01, 100.0)
        result = Solve(prog)
        wall = time.perf_counter() - start
        if not result.is_success():
            rows.append((math.nan, wall))
            continue
        rows.append((trajopt.ReconstructTrajectory(result).end_time() / optimum, wall))
    return np.array(rows)


def drake_dense(m=100):
    """Drake's KinematicTrajectoryOptimization on bench_dense.py's smooth 6-joint path at M = m
    waypoints (vmax 1, amax 2, time alone), each waypoint a path position constraint at its
    normalised chord parameter, beside timejerk's `retime(knots="waypoints")` (the waypoints
    as knots, the O(N) engine's job) on the same waypoints; None without drake."""
    try:
        from pydrake.all import KinematicTrajectoryOptimization, Solve
    except ImportError:
        return None
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1] / "tests"
                           / "python"))
    from reference import synthetic_waypoints

    q = synthetic_waypoints(m - 1, 6)
    n = q.shape[1]
    vmax, amax = np.full(n, 1.0), np.full(n, 2.0)
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    s = chord / chord[-1]
    rows = []
    for points in (m, 2 * m):
        start = time.perf_counter()
        trajopt = KinematicTrajectoryOptimization(n, points)
        prog = trajopt.get_mutable_prog()
        trajopt.AddDurationCost(1.0)
        for si, qi in zip(s, q):
            trajopt.AddPathPositionConstraint(qi, qi, float(si))
        trajopt.AddVelocityBounds(-vmax, vmax)
        trajopt.AddAccelerationBounds(-amax, amax)
        for end in (0.0, 1.0):
            trajopt.AddPathVelocityConstraint(np.zeros(n), np.zeros(n), end)
        trajopt.AddDurationConstraint(0.1, 200.0)
        result = Solve(prog)
        wall = time.perf_counter() - start
        T = trajopt.ReconstructTrajectory(result).end_time() if result.is_success() else math.nan
        rows.append((f"drake, {points} control points", T, wall,
                     f"{result.get_solver_id().name()} {result.get_solution_result().name}"))
    start = time.perf_counter()
    r = tj.retime(q, vmax=vmax, amax=amax, a=1.0, b=0.0, knots="waypoints")
    rows.append(("timejerk retime, knots='waypoints'", r.total_time, time.perf_counter() - start,
                 "certified" if r.feasible else "infeasible"))
    return rows


def readme_paths():
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parent))
    from bench_retime import PANDA_AMAX, PANDA_HOME, PANDA_VMAX, panda_path, toppra_time

    sparse = PANDA_HOME + np.array([[0, 0, 0, 0, 0, 0, 0], [0.8, 0.3, -0.2, 0.4, 0.1, 0.2, 0.5],
                                    [1.2, -0.2, 0.3, 0.6, -0.4, 0.5, 0.9],
                                    [0.4, -0.4, 0.5, 0.2, -0.6, 0.1, 1.4],
                                    [-0.3, 0.1, 0.2, -0.2, 0.2, -0.3, 0.6],
                                    [0.0, 0.2, 0.0, 0.1, 0.0, 0.0, 0.0]])
    rows = []
    for name, q in (("sparse MoveIt-style, M = 6", sparse), ("dense recorded, M = 200",
                                                             panda_path(200))):
        toppra = toppra_time(q, PANDA_VMAX, PANDA_AMAX)
        # (path tolerance 0 on the dense path would stop at each of its 198 corners)
        settings = ((("auto", 0.0),) if len(q) < 20 else ()) + (("auto", 0.01),
                                                                  ("waypoints", None))
        for knots, tol in settings:
            start = time.perf_counter()
            extra = {} if tol is None else {"path_tolerance": tol}
            r = tj.retime(q, vmax=PANDA_VMAX, amax=PANDA_AMAX, a=1.0, b=0.0, knots=knots,
                          **extra)
            wall = time.perf_counter() - start
            dev = r.trajectory.check(1000.0).max_joint_deviation
            rows.append((name, knots, tol, r.total_time, toppra[0], wall, toppra[1], dev,
                         r.trajectory.task.intervals))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--moves", type=int, default=1000)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    count = 50 if args.quick else args.moves
    rng = np.random.default_rng(16)
    print(f"1. {count} random 2-waypoint rest-to-rest moves (1-7 joints), time alone")
    for jerk in (True, False):
        ratios, walls, cpus, old = moves(count if jerk else count // 2, rng, jerk)
        label = "with jmax (vs S-curve)" if jerk else "without jmax (vs bang-bang)"
        print(f"   {label}: T / optimum max {ratios.max():.4f}, median {np.median(ratios):.4f},"
              f" {np.mean(ratios <= 1.01) * 100:.1f} % within 1 %")
        for name, values in (("CPU", cpus), ("wall", walls)):
            print(f"      {name:4} per move: median {1e3 * np.median(values):.2f} ms, p99 "
                  f"{1e3 * np.quantile(values, 0.99):.2f} ms, max {1e3 * values.max():.2f} ms, "
                  f"{np.mean(values <= 5e-3) * 100:.1f} % <= 5 ms")
        print(f"      knots='waypoints' on the first {len(old)}: T / optimum median "
              f"{np.median(old):.3f}, max {old.max():.3f}")
    print("2. polylines (v 1.5, a 4, j 40 on every joint), time alone")
    print(f"   {'path':<32} {'tol':>6} {'way':>6} {'T/stop-opt':>10} {'deviation':>10} "
          f"{'wall':>8} {'CPU':>8} {'T/retime':>9}")
    for name, tol, way, ratio, dev, wall, cpu, ok, same in polylines():
        print(f"   {name:<32} {tol:6.3f} {way:>6} {ratio:10.4f} {dev:10.3g} {wall:7.3f}s "
              f"{cpu:7.3f}s {same:9.6f}" + ("" if ok else "  INFEASIBLE"))
    print("4. README paths, Panda v/a limits, time alone, beside TOPP-RA (its cubic spline "
          "through the waypoints)")
    for name, knots, tol, T, T_ra, wall, wall_ra, dev, N in readme_paths():
        label = knots if tol is None else f"{knots}, tol {tol:g}"
        print(f"   {name:<27} {label:<16} T {T:7.4f} s ({T / T_ra:5.3f}x TOPP-RA {T_ra:.4f} s),"
              f" wall {wall:6.2f} s (TOPP-RA {wall_ra:.3f} s), {N} intervals, deviation "
              f"{dev:.3g} rad")
    drake = drake_moves(10 if args.quick else 50, np.random.default_rng(16))
    if drake is None:
        print("3. Drake: not installed (pip install drake), skipped")
    else:
        print(f"3. Drake KinematicTrajectoryOptimization (20 control points), "
              f"{len(drake)} moves: T / optimum median {np.nanmedian(drake[:, 0]):.4f}, "
              f"failed {int(np.isnan(drake[:, 0]).sum())}; wall median "
              f"{np.median(drake[:, 1]):.3f} s")
        print("   the smooth 6-joint path of bench_dense.py at M = 100 (vmax 1, amax 2):")
        for label, T, wall, status in drake_dense(100):
            print(f"   {label:<36} T {T:8.4f} s  wall {wall:7.2f} s  {status}")


if __name__ == "__main__":
    main()
