"""An independent NumPy/SciPy implementation of the time-jerk objective (the oracle of the tests
and the baseline of the benchmarks). It shares no code with the C++ core.

The joint trajectory is SciPy's interpolating B-spline of degree k through the waypoints at
t_i = sum(dt[:i]) (``scipy.interpolate.make_interp_spline``: knots at the waypoint times, hence
C^(k-1)) with rest boundary conditions: derivatives 1..(k-1)/2 zero at both ends. The jerk
integral is exact (Gauss-Legendre per knot interval, exact for the piecewise polynomial
jerk^2); the maxima come from dense sampling, so they are lower bounds that approach the true
maxima as ``samples_per_interval`` grows (the C++ core certifies upper bounds instead).
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

__all__ = [
    "ReferenceEvaluation",
    "SyntheticCase",
    "dense_max_abs",
    "jerk_integral",
    "reference_evaluate",
    "reference_spline",
    "synthetic_case",
    "synthetic_dt",
    "synthetic_waypoints",
]


def _rest_conditions(degree: int, dof: int) -> list[tuple[int, np.ndarray]]:
    if degree not in (3, 5, 7):
        raise ValueError(f"degree must be 3, 5 or 7, got {degree}")
    return [(r, np.zeros(dof)) for r in range(1, (degree - 1) // 2 + 1)]


def _checked(waypoints, dt) -> tuple[np.ndarray, np.ndarray]:
    Q = np.asarray(waypoints, dtype=float)
    h = np.asarray(dt, dtype=float)
    if Q.ndim != 2 or Q.shape[0] < 2 or Q.shape[1] < 1:
        raise ValueError(f"waypoints must have shape (N+1, n), N >= 1, got {Q.shape}")
    if h.shape != (Q.shape[0] - 1,):
        raise ValueError(f"dt must have shape ({Q.shape[0] - 1},), got {h.shape}")
    if not np.all(np.isfinite(Q)):
        raise ValueError("waypoints must be finite")
    if not np.all(np.isfinite(h) & (h > 0)):
        raise ValueError("dt must be finite and > 0")
    return Q, h


def reference_spline(waypoints, dt, degree: int = 7) -> BSpline:
    """SciPy's rest-to-rest interpolating spline of `degree` through `waypoints` (N+1, n) [rad]
    at the times cumsum(dt) [s]: a vector-valued BSpline, spline(t) -> (len(t), n)."""
    Q, h = _checked(waypoints, dt)
    times = np.concatenate([[0.0], np.cumsum(h)])
    bc = _rest_conditions(degree, Q.shape[1])
    return make_interp_spline(times, Q, k=degree, bc_type=(bc, bc), axis=0)


def jerk_integral(spline: BSpline) -> np.ndarray:
    """Exact int (d^3 q/dt^3)^2 dt over the spline's domain per joint (n,) [rad^2/s^5]:
    Gauss-Legendre with k nodes on every knot interval (exact to degree 2k-1 >= 2(k-3))."""
    k = spline.k
    jerk = spline.derivative(3)
    knots = np.unique(spline.t[k:-k])
    nodes, weights = np.polynomial.legendre.leggauss(k)
    a, b = knots[:-1, None], knots[1:, None]
    t = 0.5 * (b - a) * nodes[None, :] + 0.5 * (a + b)  # (intervals, k)
    values = jerk(t.ravel()).reshape(t.shape + (-1,))  # (intervals, k, n)
    return np.einsum("ik,ikn->n", 0.5 * (b - a) * weights[None, :], values**2)


def dense_max_abs(spline: BSpline, derivative: int, samples_per_interval: int = 64) -> np.ndarray:
    """max |q^(derivative)| per joint (n,) over `samples_per_interval` uniform samples per knot
    interval plus the knots: a lower bound of the continuous maximum."""
    k = spline.k
    knots = np.unique(spline.t[k:-k])
    s = np.linspace(0.0, 1.0, samples_per_interval + 1)
    t = (knots[:-1, None] + (knots[1:] - knots[:-1])[:, None] * s[None, :]).ravel()
    f = spline.derivative(derivative) if derivative else spline
    return np.max(np.abs(f(t)), axis=0)


@dataclasses.dataclass(frozen=True)
class ReferenceEvaluation:
    """The quantities of timejerk.Evaluation, from the reference (maxima sampled)."""

    total_time: float
    jerk: float
    fitness: float
    max_velocity: np.ndarray
    max_acceleration: np.ndarray
    max_jerk: np.ndarray
    jerk_integral: np.ndarray
    feasible: bool
    violation: float


def _limits(x, n: int, name: str) -> np.ndarray:
    v = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(v) & (v > 0)):
        raise ValueError(f"{name} must be finite and > 0")
    return v


def reference_evaluate(waypoints, dt, vmax, amax, jmax=None, a: float = 0.9, b: float = 0.1,
                       degree: int = 7, samples_per_interval: int = 64) -> ReferenceEvaluation:
    """The time-jerk objective at dt: T = sum(dt), J = sum_j sqrt(int jerk_j^2 / T),
    fitness = a T + b J, sampled maxima, violation = sum max(0, max/limit - 1)."""
    spline = reference_spline(waypoints, dt, degree)
    n = spline.c.shape[1]
    T = float(spline.t[-1])
    integral = jerk_integral(spline)
    J = float(np.sum(np.sqrt(integral / T)))
    maxima = [dense_max_abs(spline, d, samples_per_interval) for d in (1, 2, 3)]
    limits = [_limits(vmax, n, "vmax"), _limits(amax, n, "amax"),
              None if jmax is None else _limits(jmax, n, "jmax")]
    violation = sum(float(np.sum(np.maximum(0.0, m / lim - 1.0)))
                    for m, lim in zip(maxima, limits) if lim is not None)
    feasible = all(bool(np.all(m <= lim)) for m, lim in zip(maxima, limits) if lim is not None)
    return ReferenceEvaluation(T, J, a * T + b * J, *maxima, integral, feasible, violation)


def synthetic_waypoints(intervals: int, dof: int = 6) -> np.ndarray:
    """A smooth rest-to-rest joint path (N+1, dof) [rad], the same formula as
    benchmarks/cpp/bench_objective.cpp: q_p(tau) = 0.1 p + A_p sigma(tau)
    + (0.5 + 0.05 (p mod 6)) sin^2(pi tau) sin((p+4) pi tau + 0.3 p), tau = i/N,
    sigma(tau) = tau - sin(2 pi tau)/(2 pi), A = (1.5, -1, 2, -0.5, 1, -2)."""
    A = np.array([1.5, -1.0, 2.0, -0.5, 1.0, -2.0])
    tau = np.arange(intervals + 1)[:, None] / intervals
    p = np.arange(dof)[None, :]
    sigma = tau - np.sin(2 * np.pi * tau) / (2 * np.pi)
    bump = np.sin(np.pi * tau) * np.sin(np.pi * tau)
    return (0.1 * p + A[p % 6] * sigma
            + (0.5 + 0.05 * (p % 6)) * bump * np.sin((p + 4) * np.pi * tau + 0.3 * p))


def synthetic_dt(intervals: int, total: float = 20.0, spread: float = 0.3) -> np.ndarray:
    """Reproducible pseudo-random interval lengths (N,) [s] around total/N, like a PSO particle
    (the benchmark's "perturbed" input, same formula as benchmarks/cpp/bench_objective.cpp):
    (total/N) (1 + spread u_i), u_i = 2 frac(43758.5453 sin(12.9898 (i+1))) - 1 in [-1, 1)."""
    x = 43758.5453 * np.sin(12.9898 * (np.arange(intervals) + 1))
    u = 2.0 * (x - np.floor(x)) - 1.0
    return total / intervals * (1.0 + spread * u)


@dataclasses.dataclass(frozen=True)
class SyntheticCase:
    """A stand-in for the paper's task: waypoints (N+1, dof) [rad], the nominal interval lengths
    dt (N,) [s] and the paper's limits vmax [rad/s], amax [rad/s^2]."""

    waypoints: np.ndarray
    dt: np.ndarray
    vmax: float = 1.0
    amax: float = 2.0


def synthetic_case(intervals: int = 100, dof: int = 6) -> SyntheticCase:
    """synthetic_waypoints with uniform dt = 20 s / N (the paper's "Uniform" timing): joint
    velocities and accelerations of the order of the paper's limits."""
    return SyntheticCase(synthetic_waypoints(intervals, dof), np.full(intervals, 20.0 / intervals))
