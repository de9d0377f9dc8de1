"""Cartesian process quality (beyond the paper): a tolerance that chooses N on Task.paper().

For each tolerance (0.1 mm and 0.01 mm of certified distance of FK(q(t)) from the path) the
gradient planner (sqp) plans Task.paper().replace(tolerance=...), which searches N itself. Then:
- the N chosen against brute force (every N from 0.75 x chosen up to chosen, each planned with the
  same method and certified): the smallest N that meets the tolerance;
- the certified deviation against the deviation sampled at 20 kHz (closest points by golden
  section, Trajectory.check): never below, at most 2x above;
- the wall time of the whole search and of one plan at the N chosen (best of 3).

Then the tool-speed limit: Task.paper() with tool_speed_max = 0.15 m/s planned by the SQP from
the uniform start (the default) against the best of 10 starts (uniform dt scaled by a seeded
random factor in [0.5, 2] per interval), its certified peak tool speed (check()) and the peak
sampled at 20 kHz, and the wall time of the plan.

Usage: python benchmarks/bench_process.py [--quick]
"""

import sys
import time

import timejerk as tj

TOLERANCES = (1e-4, 1e-5)  # [m]
METHOD = "sqp"


def plan_at(task, intervals):
    fixed = task.replace(intervals=intervals)  # explicit intervals: no search
    result = tj.optimize(fixed, METHOD)
    return result, tj.cartesian_deviation(fixed, result.trajectory.spline)


def main() -> None:
    quick = "--quick" in sys.argv
    paper = tj.Task.paper()
    print("tolerance  N chosen  tried                      search [s]  plan at N [s]  "
          "certified [mm]  20 kHz [mm]  ratio  brute-force N  chosen/brute")
    for tol in TOLERANCES:
        task = paper.replace(tolerance=tol)
        start = time.perf_counter()
        result = tj.optimize(task, METHOD)
        search_time = time.perf_counter() - start
        chosen = result.trajectory.task.intervals
        tried = ",".join(str(int(n)) for n in result.interval_search[:, 0])
        fixed = task.replace(intervals=chosen)
        plan_time = min(_timed(lambda: tj.optimize(fixed, METHOD)) for _ in range(3))
        certified = result.deviation.position
        dense = result.trajectory.check(20000.0).max_position_deviation
        brute = chosen
        if not quick:
            for n in range(int(0.75 * chosen), chosen):
                if plan_at(task, n)[1].position <= tol:
                    brute = n
                    break
        print(f"{1e3 * tol:7.3g} mm  {chosen:8d}  {tried:25s}  {search_time:10.3f}  "
              f"{plan_time:13.3f}  {1e3 * certified:14.5f}  {1e3 * dense:11.5f}  "
              f"{certified / dense:5.3f}  {brute:13d}  {chosen / brute:12.3f}")
    tool_speed(paper, quick)


def tool_speed(paper, quick: bool) -> None:
    import numpy as np

    task = paper.replace(tool_speed_max=0.15)
    start = time.perf_counter()
    result = tj.optimize(task, METHOD)
    wall = time.perf_counter() - start
    checked = result.trajectory.check()
    samples = result.trajectory.sample(20000.0)
    dense = max(np.linalg.norm(task.robot.jacobian(q)[:3] @ qd)
                for q, qd in zip(samples.q, samples.qd))
    rng = np.random.default_rng(0)
    best = result.total_time
    starts = []
    for _ in range(3 if quick else 10):
        other = tj.optimize(task, METHOD, start=task.uniform_dt * rng.uniform(0.5, 2.0, task.intervals))
        if other.feasible and other.trajectory.check().within_limits:
            starts.append(other.total_time)
            best = min(best, other.total_time)
    print(f"\ntool_speed_max 0.15 m/s: T = {result.total_time:.4f} s (unlimited "
          f"{tj.optimize(paper, METHOD).total_time:.4f} s; path / limit "
          f"{paper.path.length / 0.15:.4f} s), wall {wall:.3f} s, {result.evaluations} evaluations")
    print(f"  certified peak {checked.tool_speed.certified:.6f} m/s, 20 kHz peak {dense:.6f} m/s, "
          f"within limits {checked.within_limits}")
    print(f"  best of {len(starts)} other starts {best:.4f} s: default / best = "
          f"{result.total_time / best:.5f}; starts {', '.join(f'{t:.4f}' for t in starts)}")


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
