"""Helpers for testing and benchmarking the optimiser: standard benchmark functions (sphere,
Rosenbrock, Rastrigin, Ackley) with their usual boxes and known minima, evaluated in C++ without
the GIL when passed to ``ParticleSwarm.minimize``. Not part of the planning API."""

from timejerk._core import BenchmarkFunction, BenchmarkFunctionKind

__all__ = ["BenchmarkFunction", "BenchmarkFunctionKind"]
