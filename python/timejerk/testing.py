"""Helpers for testing and benchmarking: standard benchmark functions for the optimiser
(sphere, Rosenbrock, Rastrigin, Ackley) with their usual boxes and known minima, evaluated in
C++ without the GIL when passed to ``ParticleSwarm.minimize``; random rest-to-rest joint moves
and their straight line's time optimum, for the knot planner's tests and benchmarks. Not part of
the planning API."""

from __future__ import annotations

import numpy as np

from timejerk import knots as kn
from timejerk._core import BenchmarkFunction, BenchmarkFunctionKind

__all__ = ["BenchmarkFunction", "BenchmarkFunctionKind", "line_optimum", "random_move"]


def random_move(rng: np.random.Generator, jerk: bool = True):
    """A random 2-waypoint move: (W (2, n) [rad], vmax (n,) [rad/s], amax (n,) [rad/s^2],
    jmax (n,) [rad/s^3] or None), 1-7 joints, steps up to 3 rad per joint, v 0.5-4, a 1-30,
    j 20-1000 per joint; every draw from `rng`."""
    n = int(rng.integers(1, 8))
    q0 = rng.uniform(-2, 2, n)
    q1 = q0 + rng.uniform(-3, 3, n)
    vmax = rng.uniform(0.5, 4.0, n)
    amax = rng.uniform(1.0, 30.0, n)
    jmax = rng.uniform(20.0, 1000.0, n) if jerk else None
    return np.vstack([q0, q1]), vmax, amax, jmax


def line_optimum(W, vmax, amax, jmax) -> tuple[float, tuple[float, float, float | None]]:
    """The minimum rest-to-rest duration [s] of the straight move W[0] -> W[1] (2, n) [rad]
    under the joint limits (n,), and the line parameter's limits (v, a, j or None) it comes
    from: the 1-DoF S-curve (bang-bang without jmax) with each joint's limits scaled onto the
    line."""
    W = np.asarray(W, dtype=float)
    v, a, j = kn.line_limits(W[1] - W[0], vmax, amax, jmax)
    return kn.optimal_duration(1.0, v, a, j), (v, a, j)
