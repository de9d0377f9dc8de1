"""Kinematics cost: microseconds per FK / Jacobian / IK call in C++ and from Python.

Runs build/cmake/bench_kinematics (the C++ timings: median and best of 21 batches of 1024 random
UR10 configurations) and then times the Python bindings in the same run: single calls, a batch
FK, and a pure-NumPy DH product as a side-by-side baseline. The published reference for a UR
analytic IK package used from Python is ~4 us FK and ~18 us IK (ur_ikfast).
Run: `python benchmarks/bench_kinematics.py` (after `make bench-build`).
"""

import pathlib
import subprocess
import sys

import numpy as np

import timejerk
from timing import best_time

ROOT = pathlib.Path(__file__).resolve().parents[1]
CPP_BENCH = ROOT / "build" / "cmake" / "bench_kinematics"
URDF = ROOT / "third_party" / "ur10" / "ur10.urdf"


def numpy_dh_fk(q, d=(0.1273, 0, 0, 0.163941, 0.1157, 0.0922), a=(0, -0.612, -0.5723, 0, 0, 0),
                alpha=(np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0)):
    """The UR10 flange pose as a plain NumPy product of DH matrices (baseline)."""
    T = np.eye(4)
    for qi, ai, di, al in zip(q, a, d, alpha):
        ct, st, ca, sa = np.cos(qi), np.sin(qi), np.cos(al), np.sin(al)
        T = T @ np.array([[ct, -st * ca, st * sa, ai * ct], [st, ct * ca, -ct * sa, ai * st],
                          [0, sa, ca, di], [0, 0, 0, 1]])
    return T


def cpp_rows():
    if not CPP_BENCH.exists():
        print(f"(C++ rows skipped: {CPP_BENCH} not built; run `make bench-build`)")
        return []
    out = subprocess.run([str(CPP_BENCH)], check=True, capture_output=True, text=True).stdout
    rows = []
    for line in out.splitlines():
        name, median, best = line.split("\t")
        rows.append((f"C++ {name}", float(median), float(best), 1))
    return rows


def python_rows():
    robot = timejerk.Robot.ur10()
    urdf = timejerk.Robot.from_urdf(URDF, "base_link", "tool0")
    rng = np.random.default_rng(2024)
    q = rng.uniform(-np.pi, np.pi, 6)
    pose = robot.fk(q)
    seed = q + 0.05
    batch = rng.uniform(-np.pi, np.pi, (1000, 6))
    timed = [
        ("Python Robot.fk(q)", lambda: robot.fk(q), 1),
        ("Python Robot.fk(Q), batch of 1000", lambda: robot.fk(batch), 1000),
        ("Python Robot.jacobian(q)", lambda: robot.jacobian(q), 1),
        ("Python Robot.ik(pose) (all solutions)", lambda: robot.ik(pose), 1),
        ("Python Robot.ik(pose, seed) (analytic)", lambda: robot.ik(pose, seed=seed), 1),
        ("Python Robot.ik(pose, seed) (URDF, KDL LMA)", lambda: urdf.ik(pose, seed=seed), 1),
        ("Python NumPy DH product FK (baseline)", lambda: numpy_dh_fk(q), 1),
    ]
    return [(name, best_time(fn) * 1e6, None, points) for name, fn, points in timed]


def main():
    rows = cpp_rows() + python_rows()
    print(f"{'operation':50s} {'us per call':>12s} {'best':>8s} {'us per pose':>12s}")
    for name, us, best, points in rows:
        best_text = f"{best:8.3f}" if best is not None else f"{'':8s}"
        print(f"{name:50s} {us:12.3f} {best_text} {us / points:12.4f}")
    us = {name: value / points for name, value, _, points in rows}
    ratios = [
        ("C++ Robot.ik(pose, seed) (URDF, KDL LMA)", "C++ Robot.ik(pose, seed) (analytic)"),
        ("C++ Robot.fk (URDF, KDL)", "C++ Robot.fk (UR10 built-in)"),
        ("Python NumPy DH product FK (baseline)", "Python Robot.fk(q)"),
    ]
    for slow, fast in ratios:
        if slow in us and fast in us:
            print(f"ratio {slow} / {fast}: {us[slow] / us[fast]:.1f}")
    ik = us.get("C++ ur_ik (all solutions, no checks)")
    if ik is not None:
        verdict = "meets" if ik <= 5.0 else "MISSES"
        print(f"analytic IK in C++: {ik:.2f} us per call, {verdict} the <= 5 us target")
    print("published reference (ur_ikfast, from Python): ~4 us FK, ~18 us IK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
