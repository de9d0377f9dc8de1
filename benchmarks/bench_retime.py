"""Joint-space retiming (`timejerk.retime`) beside TOPP-RA, on the waypoints of Task.paper() and
on a 7-joint Panda path.

For each path: TOPP-RA (toppra, `TOPPRA` + `ParametrizeConstAccel`, a cubic spline through the
waypoints over their normalised cumulative chord length, the same velocity and acceleration
limits) and timejerk for time alone (a = 1, b = 0), whose limits are certified over continuous
time. TOPP-RA enforces its limits at its grid points only: its trajectory is sampled densely
(200,001 points) and the largest ratio to the limit reported. Then timejerk with a jerk limit
(which TOPP-RA cannot take), and the wall time per retime for M = 10, 100, 1000 waypoints of the
Panda path.

Usage: python benchmarks/bench_retime.py [--method sqp] [--quick]
"""

import argparse
import logging
import time

import numpy as np

import timejerk as tj

SAMPLES = 200_001
# Franka's published limits: velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3]
PANDA_VMAX = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
PANDA_AMAX = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
PANDA_JMAX = np.array([7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0])
PANDA_HOME = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def panda_path(m: int) -> np.ndarray:
    """(m, 7) waypoints of a smooth reach-and-turn motion from the Panda's home pose, inside its
    position limits (each joint a sum of two sines of the path parameter)."""
    s = np.linspace(0.0, 1.0, m)[:, None]
    amplitude = np.array([1.2, 0.5, 0.8, 0.7, 1.0, 0.6, 1.5])
    phase = np.arange(7) * 0.7
    return PANDA_HOME + amplitude * (np.sin(np.pi * s) * np.sin(2 * np.pi * s + phase) * 0.8
                                     + 0.2 * np.sin(np.pi * s))


def toppra_time(q: np.ndarray, vmax: np.ndarray, amax: np.ndarray):
    """TOPP-RA's duration, compute time and max ratios |qd|/vmax, |qdd|/amax between grid points."""
    import toppra
    import toppra.algorithm
    import toppra.constraint

    logging.getLogger("toppra").setLevel(logging.ERROR)
    chord = np.concatenate([[0.0], np.cumsum(np.abs(np.diff(q, axis=0)).max(axis=1))])
    path = toppra.SplineInterpolator(chord / chord[-1], q)
    start = time.perf_counter()
    instance = toppra.algorithm.TOPPRA(
        [toppra.constraint.JointVelocityConstraint(np.column_stack([-vmax, vmax])),
         toppra.constraint.JointAccelerationConstraint(np.column_stack([-amax, amax]))],
        path, parametrizer="ParametrizeConstAccel")
    trajectory = instance.compute_trajectory()
    elapsed = time.perf_counter() - start
    t = np.linspace(0.0, trajectory.duration, SAMPLES)
    v = (np.abs(trajectory(t, 1)) / vmax).max()
    a = (np.abs(trajectory(t, 2)) / amax).max()
    return trajectory.duration, elapsed, v, a


def retime(q, method, **limits):
    start = time.perf_counter()
    # one interval per waypoint pair, as these numbers were taken (the planner's own knots:
    # bench_knots.py)
    result = tj.retime(q, method=method, a=1.0, b=0.0, knots="waypoints", **limits)
    elapsed = time.perf_counter() - start
    ev = result.evaluation
    ratio = max((ev.max_velocity / limits["vmax"]).max(),
                (ev.max_acceleration / limits["amax"]).max())
    return result, elapsed, ratio


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--method", default=None, help="retime method (default: retime's)")
    parser.add_argument("--quick", action="store_true", help="M = 10 and 100 only")
    args = parser.parse_args()
    method = args.method or tj.retime.__kwdefaults__["method"]
    paper = tj.Task.paper()
    cases = [("Task.paper() waypoints (UR10, 101)", paper.waypoints, paper.vmax, paper.amax,
              None),
             ("Panda path (100 waypoints)", panda_path(100), PANDA_VMAX, PANDA_AMAX, PANDA_JMAX)]
    print(f"{'path':38} {'method':12} {'T [s]':>8} {'T/TOPP-RA':>9} {'compute':>9} "
          f"{'max ratio to limit':>19}")
    for name, q, vmax, amax, jmax in cases:
        t_ref, elapsed, v, a = toppra_time(q, vmax, amax)
        print(f"{name:38} {'TOPP-RA':12} {t_ref:8.4f} {1.0:9.3f} {elapsed * 1e3:7.1f}ms "
              f"{max(v, a):19.4f}  (dense samples, between grid points)")
        result, elapsed, ratio = retime(q, method, vmax=vmax, amax=amax)
        print(f"{'':38} {method:12} {result.total_time:8.4f} {result.total_time / t_ref:9.3f} "
              f"{elapsed * 1e3:7.1f}ms {ratio:19.4f}  (certified)")
        jerk = jmax if jmax is not None else 10.0 * amax
        result, elapsed, _ = retime(q, method, vmax=vmax, amax=amax, jmax=jerk)
        jr = (result.evaluation.max_jerk / jerk).max()
        print(f"{'':38} {method + ' +jmax':12} {result.total_time:8.4f} "
              f"{result.total_time / t_ref:9.3f} {elapsed * 1e3:7.1f}ms {jr:19.4f}  "
              "(certified jerk ratio)")
    print()
    print(f"{'Panda path, M waypoints':38} {'method':12} {'T [s]':>8} {'wall time':>10}")
    for m in (10, 100) if args.quick else (10, 100, 1000):
        result, elapsed, _ = retime(panda_path(m), method, vmax=PANDA_VMAX, amax=PANDA_AMAX)
        print(f"{'M = ' + str(m):38} {method:12} {result.total_time:8.4f} "
              f"{elapsed:9.3f}s")


if __name__ == "__main__":
    main()
