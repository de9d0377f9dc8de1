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
sampled at 20 kHz, and the wall and process CPU time of the plan (best of 3; CPU time is the
load-robust estimate of the idle wall time on the shared machine).

Then a tool-acceleration limit: Task.paper() with tool_acceleration_max = 0.3 m/s^2, its
certified peak (check()) against 20 kHz samples, T and the times.

Then a process speed: Task.paper() with 0.08 m/s on its ramp line (path.segments[3]): T, the
ramp's tool speed range and ripple certified over continuous time (check().process) beside the
ripple measured at 10 kHz (timejerk.certify.process), check()'s verdict, the wall time; and the
speeds the limits refuse (ProcessSpeedError before planning, or from the plan).

Usage: python benchmarks/bench_process.py [--quick] [--process-only] [--tool-only]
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
    if "--process-only" in sys.argv:
        process_speed(paper)
        return
    if "--tool-only" in sys.argv:
        tool_speed(paper, quick)
        tool_acceleration(paper)
        return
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
    tool_acceleration(paper)
    process_speed(paper)


def process_speed(paper) -> None:
    from timejerk.certify.process import process_ripple

    print("\nprocess speed on path.segments[3] (the ramp line)")
    print("speed [m/s]  T [s]  wall [s]  evaluations  certified min..max [m/s]  certified "
          "ripple [%]  10 kHz min..max [m/s]  ripple 10 kHz [%]  check [s]  within limits")
    for speed in (0.04, 0.08, 0.12, 0.2, 0.3):
        segments = list(paper.path.segments)
        segments[3] = segments[3].with_speed(speed)
        try:
            task = paper.replace(path=tj.Path(segments))
            start = time.perf_counter()
            result = tj.optimize(task, METHOD)
            wall = time.perf_counter() - start
        except tj.ProcessSpeedError as error:
            print(f"{speed:11g}  ProcessSpeedError: {error}")
            continue
        [band] = process_ripple(result.trajectory)
        start = time.perf_counter()
        checked = result.trajectory.check()
        check_time = time.perf_counter() - start
        [certified] = checked.process
        print(f"{speed:11g}  {result.total_time:5.3f}  {wall:8.3f}  {result.evaluations:11d}  "
              f"{certified.minimum:.6f}..{certified.maximum:.6f}  "
              f"{100 * certified.ripple:18.4f}  {band.minimum:.6f}..{band.maximum:.6f}  "
              f"{100 * band.ripple:17.4f}  {check_time:9.3f}  {checked.within_limits} "
              f"({certified.evaluations} Jacobians)")


def tool_speed(paper, quick: bool) -> None:
    import numpy as np

    task = paper.replace(tool_speed_max=0.15)
    times = []
    for _ in range(3):
        start, cpu = time.perf_counter(), time.process_time()
        result = tj.optimize(task, METHOD)
        times.append((time.perf_counter() - start, time.process_time() - cpu))
    wall, cpu = min(t[0] for t in times), min(t[1] for t in times)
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
          f"{paper.path.length / 0.15:.4f} s), wall {wall:.3f} s, CPU {cpu:.3f} s (best of 3), "
          f"{result.evaluations} evaluations ({1e3 * cpu / result.evaluations:.2f} ms CPU each), "
          f"{result.sqp.message}")
    print(f"  certified peak {checked.tool_speed.certified:.6f} m/s, 20 kHz peak {dense:.6f} m/s, "
          f"within limits {checked.within_limits}")
    print(f"  best of {len(starts)} other starts {best:.4f} s: default / best = "
          f"{result.total_time / best:.5f}; starts {', '.join(f'{t:.4f}' for t in starts)}")


def tool_acceleration(paper) -> None:
    import numpy as np

    limit = 0.3
    task = paper.replace(tool_acceleration_max=limit)
    start, cpu = time.perf_counter(), time.process_time()
    result = tj.optimize(task, METHOD)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    free = tj.optimize(paper, METHOD).trajectory.check().tool_acceleration.certified
    start = time.perf_counter()
    checked = result.trajectory.check()
    check_time = time.perf_counter() - start
    samples = result.trajectory.sample(20000.0)
    dense = max(np.linalg.norm(tj.tool_acceleration(task.robot.jacobian(q), qd, qdd))
                for q, qd, qdd in zip(samples.q, samples.qd, samples.qdd))
    bound = checked.tool_acceleration
    print(f"\ntool_acceleration_max {limit:g} m/s^2: T = {result.total_time:.4f} s (unlimited "
          f"peak {free:.4f} m/s^2), wall {wall:.3f} s, CPU {cpu:.3f} s, {result.evaluations} "
          f"evaluations, {result.sqp.message}")
    print(f"  certified peak {bound.certified:.6f} m/s^2 ({bound.evaluations} Jacobians, check "
          f"{check_time:.3f} s), 20 kHz peak {dense:.6f} m/s^2, certified / sampled "
          f"{bound.certified / dense:.5f}, within limits {checked.within_limits}")


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
