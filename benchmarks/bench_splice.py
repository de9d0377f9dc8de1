"""Replanning while moving (`timejerk.splice`, beyond the paper).

1. Speed: splices onto 20- and 200-waypoint paths (6 joints): wall and process CPU time per
   splice (median, 90th percentile) side by side (the machine is shared: CPU time is the
   load-robust estimate), and the new part's duration against the best of 10 perturbed starts
   on the first 5. Three kinds: a new random path from a random time of a running 20-waypoint
   plan (the engines side by side: the default lagrangian, slsqp, automatic); the running
   plan's own remaining waypoints from a time in its first interval ("remainder"); the same
   with its last three waypoints moved ("moved goal"). The last two start from the running
   plan's timing (splice.shared_timing).
2. Random moving states: states sampled from running plans (random random-walk paths, random
   times), each spliced onto a new random 20-waypoint path: how many succeed and are certified
   (JoinedTrajectory.within_limits), and the new part's duration and fitness against the best
   of 10 solves of the same task from perturbed starts.
3. Unreachable states: half with one joint's velocity above vmax (refused before planning), half
   too fast to stop at a reversal on the new path (knots="auto", path_tolerance 0: the certified
   deviation refuses it): how many raise BoundaryStateError, and that the CLI writes nothing.
4. Beside Ruckig: from a moving state (v, a within the limits) to one target at rest, Ruckig's
   time-optimal duration with the same per-joint v/a/j limits, and the splice (a = 1, b = 0:
   time alone) onto the straight line to the target sampled at M waypoints. The spline passes
   through every waypoint, so this is the line's time optimum at best, not Ruckig's free one.
   4b. The free splice (path_tolerance=None: no path, the core's free_motion) from running
   states (position to jerk) to a target at rest, beside Ruckig from the same position,
   velocity and acceleration (its jerk may jump; the spline keeps the running jerk): the
   duration ratio, and wall and CPU time per splice (and of the core's free_motion alone).

Usage: python benchmarks/bench_splice.py [--states 1000] [--unreachable 200] [--ruckig 200]
       [--free 200] [--only-free] [--default-engine-only] [--quick]
"""

import argparse
import pathlib
import sys
import tempfile
import time

import numpy as np

import timejerk as tj
from timejerk.endstate import state_at

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)
N_JOINTS = 6


def walk(rng, M, start=None, step=0.15):
    q = np.cumsum(rng.uniform(-step, step, (M, N_JOINTS)), axis=0)
    return q if start is None else q - q[0] + start


def running(rng, M=20):
    return tj.retime(walk(rng, M), **LIMITS, knots="waypoints")


def _timed(call):
    t0, c0 = time.perf_counter(), time.process_time()
    out = call()
    return out, time.perf_counter() - t0, time.process_time() - c0


def _best_of(task, starts=10):
    """The best feasible of `starts` lagrangian solves of task from log-normally perturbed
    baselines (the reference the splice is held to)."""
    base = np.asarray(task.uniform_dt)
    best = None
    for s in range(starts):
        start = base * np.exp(np.random.default_rng(1000 + s).normal(0, 0.3, base.size))
        r = tj.optimize(task, "sqp", start=start,
                        sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.lagrangian))
        if r.feasible and (best is None or r.fitness < best.fitness):
            best = r
    return best


def _row(M, name, walls, cpus, ok, n, ratios=None, evaluations=None):
    line = (f"  {M:4d} waypoints  {name:26s} wall median {1e3 * np.median(walls):7.1f} ms "
            f"p90 {1e3 * np.percentile(walls, 90):7.1f} ms | CPU median "
            f"{1e3 * np.median(cpus):7.1f} ms p90 {1e3 * np.percentile(cpus, 90):7.1f} ms | "
            f"certified {ok}/{n}")
    if evaluations:
        line += f" | evaluations median {np.median(evaluations):.0f}"
    if ratios:
        line += f" | T / best of 10: median {np.median(ratios):.4f} max {np.max(ratios):.4f}"
    print(line)


def speed(count, quality=5, engines=True):
    print("## 1. splice time, wall and process CPU side by side (6 joints, vmax 1, amax 2, "
          "jmax 10, a 0.9, b 0.1)")
    rng = np.random.default_rng(0)
    old = running(rng)
    engines = {"default": None, "slsqp": tj.SqpAlgorithm.slsqp,
               "automatic": tj.SqpAlgorithm.automatic} if engines else {"default": None}
    for M in (20, 200):
        cases = []
        for _ in range(count):
            at = rng.uniform(0.05, 0.95) * old.trajectory.duration
            cases.append((at, walk(rng, M, state_at(old.trajectory, at)[0])))
        for name, algorithm in engines.items():
            if M == 200 and name == "slsqp" and count > 5:
                use = cases[:5]  # ~10 s each
            else:
                use = cases
            walls, cpus, ok, ratios, evaluations = [], [], 0, [], []
            for k, (at, path) in enumerate(use):
                extra = {} if algorithm is None else {"sqp": tj.SqpOptions(algorithm=algorithm)}
                joined, wall, cpu = _timed(lambda: tj.splice(old, at=at, path=path, **extra))
                walls.append(wall)
                cpus.append(cpu)
                ok += joined.within_limits
                evaluations.append(joined.results[-1].sqp.evaluations)
                if algorithm is None and k < quality:
                    new = joined.results[-1]
                    best = _best_of(new.trajectory.task)
                    if best is not None:
                        ratios.append(new.total_time / best.total_time)
            _row(M, f"new path, {name}", walls, cpus, ok, len(use), ratios, evaluations)
        # a replan along the running plan's own path: its remaining waypoints from a time in
        # its first interval on, as they are ("remainder") and with the last three moved by up
        # to 0.15 rad per joint ("moved goal"): the running plan's timing is the start
        plan = tj.retime(walk(rng, M + 2), **LIMITS, knots="waypoints")
        times, knots = np.asarray(plan.trajectory.spline.times), np.asarray(plan.trajectory.waypoints)
        for name in ("remainder", "moved goal"):
            walls, cpus, ok, ratios, none = [], [], 0, [], 0
            for k in range(count):
                at = rng.uniform(0.05, 0.95) * times[1]
                path = np.vstack([state_at(plan.trajectory, at)[0], knots[1:]])
                if name == "moved goal":
                    path[-3:] += rng.uniform(-0.15, 0.15, (3, N_JOINTS))
                joined, wall, cpu = _timed(lambda: tj.splice(plan, at=at, path=path))
                walls.append(wall)
                cpus.append(cpu)
                ok += joined.within_limits
                if k < quality:
                    new = joined.results[-1]
                    best = _best_of(new.trajectory.task)
                    if best is None:
                        none += 1  # no start of the 10 reached a certified plan
                    else:
                        ratios.append(new.total_time / best.total_time)
            _row(M, f"running path, {name}", walls, cpus, ok, count, ratios)
            if none:
                print(f"        ({none} of {min(quality, count)}: none of the 10 starts found a "
                      "certified plan)")


def moving_states(count, starts=10):
    print(f"## 2. {count} random moving states, splice vs best of {starts} starts")
    rng = np.random.default_rng(1)
    ok = errors = 0
    t_ratio, f_ratio = [], []
    olds = [running(rng) for _ in range(20)]
    for k in range(count):
        old = olds[k % len(olds)]
        at = rng.uniform(0.0, 1.0) * old.trajectory.duration
        path = walk(rng, 20, state_at(old.trajectory, at)[0])
        try:
            joined = tj.splice(old, at=at, path=path)
        except tj.BoundaryStateError:
            errors += 1
            continue
        ok += joined.within_limits
        new = joined.results[-1]
        task = new.trajectory.task
        best = _best_of(task, starts)
        if best is not None:
            t_ratio.append(new.total_time / best.total_time)
            f_ratio.append(new.fitness / best.fitness)
    t_ratio, f_ratio = np.array(t_ratio), np.array(f_ratio)
    print(f"  succeeded and certified {ok}/{count}, BoundaryStateError {errors}")
    print(f"  duration / best of {starts}: median {np.median(t_ratio):.4f}, max "
          f"{t_ratio.max():.4f}, within 2 %: {np.mean(t_ratio <= 1.02) * 100:.1f} %")
    print(f"  fitness  / best of {starts}: median {np.median(f_ratio):.4f}, max "
          f"{f_ratio.max():.4f}, within 2 %: {np.mean(f_ratio <= 1.02) * 100:.1f} %")


def unreachable(count):
    print(f"## 3. {count} unreachable states")
    rng = np.random.default_rng(2)
    refused = 0
    for k in range(count):
        v = np.zeros(3)
        j = int(rng.integers(3))
        if k % 2 == 0:  # above vmax
            v[j] = rng.choice([-1, 1]) * rng.uniform(1.0001, 3.0)
            q = np.cumsum(rng.uniform(-0.3, 0.3, (4, 3)), axis=0)
            kwargs = dict(knots="waypoints")
        else:  # toward a reversal closer than the braking distance
            speed_ = rng.uniform(0.5, 0.99)
            gap = rng.uniform(0.001, 0.5 * speed_**2 / (2 * LIMITS["amax"]))
            v[j] = speed_
            q = np.zeros((3, 3))
            q[1, j] = gap
            kwargs = dict(knots="auto", path_tolerance=0.0)
        try:
            tj.retime(q, **LIMITS, start_velocity=v, **kwargs)
        except tj.BoundaryStateError:
            refused += 1
    print(f"  BoundaryStateError {refused}/{count}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "p.csv").write_text("0,0,0\n0.4,0.2,0.1\n0.8,0.1,0.3\n")
        from timejerk.cli.main import main
        code = main(["retime", str(tmp / "p.csv"), "--vmax", "1", "--amax", "2",
                     "--start-velocity", "1.5,0,0", "--out", str(tmp / "out")])
        written = list((tmp / "out").glob("*")) if (tmp / "out").exists() else []
        print(f"  CLI exit {code}, files written {len(written)}")


def beside_ruckig(count):
    try:
        import ruckig
    except ImportError:
        print("## 4. ruckig not installed: skipped")
        return
    print(f"## 4. beside Ruckig, {count} moving states to a target at rest (3 joints)")
    rng = np.random.default_rng(3)
    n = 3
    ratios = {2: [], 8: []}
    for _ in range(count):
        v0 = rng.uniform(-0.6, 0.6, n)
        a0 = rng.uniform(-1.0, 1.0, n)
        q1 = rng.uniform(-1.5, 1.5, n)
        otg, inp, out = ruckig.Ruckig(n), ruckig.InputParameter(n), ruckig.Trajectory(n)
        inp.current_position, inp.current_velocity = [0.0] * n, list(v0)
        inp.current_acceleration = list(a0)
        inp.target_position = list(q1)
        inp.max_velocity, inp.max_acceleration = [LIMITS["vmax"]] * n, [LIMITS["amax"]] * n
        inp.max_jerk = [LIMITS["jmax"]] * n
        otg.calculate(inp, out)
        for M in ratios:
            try:
                r = tj.retime(np.linspace(np.zeros(n), q1, M), **LIMITS, a=1.0, b=0.0,
                              knots="waypoints", start_velocity=v0, start_acceleration=a0)
            except tj.BoundaryStateError:
                continue
            ratios[M].append(r.total_time / out.duration)
    for M, rs in ratios.items():
        rs = np.array(rs)
        print(f"  M = {M:2d} waypoints on the line: T / T_ruckig median {np.median(rs):.3f}, "
              f"min {rs.min():.3f}, max {rs.max():.3f}, within 1 %: "
              f"{np.mean(rs <= 1.01) * 100:.1f} % ({len(rs)} solved)")


def free_beside_ruckig(count):
    try:
        import ruckig
    except ImportError:
        print("## 4b. ruckig not installed: skipped")
        return
    print(f"## 4b. free splices (path_tolerance=None) beside Ruckig, {count} running states "
          "to a target at rest (3 joints)")
    rng = np.random.default_rng(4)
    n = 3
    ratios, walls, cpus, cores, ok = [], [], [], [], 0
    for _ in range(count):
        old = tj.retime(np.cumsum(rng.uniform(-0.4, 0.4, (4, n)), axis=0), **LIMITS,
                        knots="waypoints")
        at = rng.uniform(0.2, 0.8) * old.trajectory.duration
        state = state_at(old.trajectory, at)
        q1 = state[0] + rng.uniform(-1.5, 1.5, n)
        otg, inp, out = ruckig.Ruckig(n), ruckig.InputParameter(n), ruckig.Trajectory(n)
        inp.current_position, inp.current_velocity = list(state[0]), list(state[1])
        inp.current_acceleration, inp.target_position = list(state[2]), list(q1)
        inp.max_velocity, inp.max_acceleration = [LIMITS["vmax"]] * n, [LIMITS["amax"]] * n
        inp.max_jerk = [LIMITS["jmax"]] * n
        otg.calculate(inp, out)
        c0, t0 = time.process_time(), time.perf_counter()
        joined = tj.splice(old, at=at, path=q1, path_tolerance=None, a=1.0, b=0.0)
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        c0 = time.process_time()
        tj._core.free_motion(state, q1, LIMITS["vmax"], LIMITS["amax"], LIMITS["jmax"], 7)
        cores.append(time.process_time() - c0)
        ok += joined.within_limits
        ratios.append(joined.results[-1].total_time / out.duration)
    rs = np.array(ratios)
    print(f"  T / T_ruckig median {np.median(rs):.4f}, min {rs.min():.4f}, max {rs.max():.4f}, "
          f"within 1 %: {np.mean(rs <= 1.01) * 100:.1f} %, within 2 %: "
          f"{np.mean(rs <= 1.02) * 100:.1f} %, certified {ok}/{count}")
    print(f"  per splice: wall median {1e3 * np.median(walls):.1f} ms (p90 "
          f"{1e3 * np.percentile(walls, 90):.1f}), CPU median {1e3 * np.median(cpus):.1f} ms "
          f"(p90 {1e3 * np.percentile(cpus, 90):.1f}); of it the core's free_motion CPU median "
          f"{1e3 * np.median(cores):.1f} ms")


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument("--states", type=int, default=1000)
    p.add_argument("--unreachable", type=int, default=200)
    p.add_argument("--ruckig", type=int, default=200)
    p.add_argument("--speed", type=int, default=30)
    p.add_argument("--free", type=int, default=200)
    p.add_argument("--only-free", action="store_true")
    p.add_argument("--default-engine-only", action="store_true",
                   help="section 1 without the slsqp and automatic rows (minutes at 200)")
    p.add_argument("--quick", action="store_true")
    args = p.parse_args(argv)
    if args.quick:
        args.states, args.unreachable, args.ruckig, args.speed, args.free = 20, 20, 20, 5, 5
    if args.only_free:
        free_beside_ruckig(args.free)
        return 0
    speed(args.speed, engines=not args.default_engine_only)
    moving_states(args.states)
    unreachable(args.unreachable)
    if args.ruckig:
        beside_ruckig(args.ruckig)
    if args.free:
        free_beside_ruckig(args.free)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
