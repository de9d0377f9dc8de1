"""timejerk.ParticleSwarm from Python: against an independent reference implementation and
pyswarms, determinism, constraints, callbacks, Ctrl-C, errors and the typed options."""

import copy
import math
import os
import signal
import threading
import time

import numpy as np
import pyswarms
import pytest
from pyswarms.utils.functions import single_obj

import timejerk as tj
from timejerk import testing
import swarm_reference

Kind = testing.BenchmarkFunctionKind


def options(method=tj.Method.hpso, **kw):
    base = dict(particles=20, iterations=60, initialization=tj.Initialization.box, threads=1)
    base.update(kw)
    return tj.SwarmOptions(method=method, **base)


def sphere_loop(x):
    total = 0.0  # the same summation order as the C++ BenchmarkFunction
    for v in x:
        total += v * v
    return total


# ---- the engine is the documented algorithm ----

def test_reference_generator_is_std_mt19937_64():
    rng = swarm_reference.MT19937_64(5489)
    for _ in range(9999):
        rng.bits()
    assert rng.bits() == 9981545732273789042  # [rand.predef]


@pytest.mark.parametrize("hybrid", [False, True])
@pytest.mark.parametrize("seed", [0, 7, 2**63 + 5])
def test_engine_equals_independent_reference_bit_for_bit(hybrid, seed):
    lo, hi = [-5.12, -1.0, 0.0, -3.0], [5.12, 2.0, 4.0, 3.0]
    x, fitness, history, mean_history = swarm_reference.minimize(
        sphere_loop, lo, hi, hybrid=hybrid, particles=12, iterations=40, seed=seed,
        breeding_probability=0.5, cross_subgroup_probability=0.3, subgroups=3)
    o = options(tj.Method.hpso if hybrid else tj.Method.pso, particles=12, iterations=40,
                seed=seed, breeding_probability=0.5, cross_subgroup_probability=0.3, subgroups=3)
    r = tj.ParticleSwarm(o).minimize(sphere_loop, lo, hi)
    assert r.history.tolist() == history
    assert r.mean_history.tolist() == mean_history
    assert r.x.tolist() == x
    assert r.fitness == fitness


# ---- determinism ----

@pytest.mark.parametrize("method", [tj.Method.pso, tj.Method.hpso])
def test_threads_and_reruns_are_bit_identical(method):
    f = testing.BenchmarkFunction(Kind.rastrigin, 6, cost=2e-6)
    runs = [tj.ParticleSwarm(options(method, threads=t, seed=11)).minimize(f, f.lo, f.hi)
            for t in (1, 2, 2, 4)]
    for r in runs[1:]:
        assert np.array_equal(r.x, runs[0].x)
        assert np.array_equal(r.history, runs[0].history)
        assert np.array_equal(r.mean_history, runs[0].mean_history)
        assert r.fitness == runs[0].fitness
    # A Python objective computing the same numbers gives the same run, with 1 or 2 threads.
    g = testing.BenchmarkFunction(Kind.sphere, 5)
    ref = tj.ParticleSwarm(options(method, seed=3)).minimize(g, g.lo, g.hi)
    for t in (1, 2):
        r = tj.ParticleSwarm(options(method, seed=3, threads=t)).minimize(sphere_loop, g.lo, g.hi)
        assert np.array_equal(r.history, ref.history)


def test_different_seeds_differ():
    f = testing.BenchmarkFunction(Kind.ackley, 4)
    a = tj.ParticleSwarm(options(seed=1)).minimize(f, f.lo, f.hi)
    b = tj.ParticleSwarm(options(seed=2)).minimize(f, f.lo, f.hi)
    assert not np.array_equal(a.history, b.history)
    assert a.seed == 1 and b.seed == 2


# ---- benchmark functions and convergence, against pyswarms ----

def test_benchmark_functions_match_pyswarms_definitions():
    fx = single_obj
    rng = np.random.default_rng(0)
    for kind, ref, box in [(Kind.sphere, fx.sphere, 5.12), (Kind.rastrigin, fx.rastrigin, 5.12),
                           (Kind.rosenbrock, fx.rosenbrock, 5.0), (Kind.ackley, fx.ackley, 32.0)]:
        for d in (2, 3, 7):
            f = testing.BenchmarkFunction(kind, d)
            points = rng.uniform(-box, box, size=(200, d))
            ours = np.array([f(p) for p in points])
            np.testing.assert_allclose(ours, ref(points), rtol=1e-12, atol=1e-12)
            assert f(f.minimizer) == pytest.approx(f.minimum, abs=1e-12)
            assert f.lo.shape == (d,) and np.all(f.lo < f.hi)


# PSO is the same algorithm as GlobalBestPSO: on par. HPSO's subgroups share information more
# slowly, which costs it precision on a unimodal function: within a factor 10.
@pytest.mark.parametrize("method, factor", [(tj.Method.pso, 3.0), (tj.Method.hpso, 10.0)])
def test_on_par_with_pyswarms_global_best_on_the_same_budget(method, factor):
    # Same M, iterations, c1, c2, w, velocity bound; pyswarms seeded through NumPy's generator.
    ps = pyswarms
    f = testing.BenchmarkFunction(Kind.sphere, 10)
    ours, theirs = [], []
    for seed in range(10):
        o = options(method, particles=30, iterations=150, seed=seed)
        ours.append(tj.ParticleSwarm(o).minimize(f, f.lo, f.hi).fitness)
        np.random.seed(seed)
        opt = ps.single.GlobalBestPSO(30, 10, {"c1": o.c1, "c2": o.c2, "w": o.inertia},
                                      bounds=(f.lo, f.hi), velocity_clamp=(-2.048, 2.048))
        cost, _ = opt.optimize(lambda x: (x**2).sum(axis=1), iters=150, verbose=False)
        theirs.append(cost)
    assert np.median(ours) <= factor * np.median(theirs)
    assert max(ours) < 1e-2


def test_low_dimensional_optima():
    for kind, tol in [(Kind.sphere, 1e-10), (Kind.rosenbrock, 1e-6), (Kind.rastrigin, 1e-6)]:
        f = testing.BenchmarkFunction(kind, 2)
        for seed in range(3):
            r = tj.ParticleSwarm(options(tj.Method.pso, particles=30, iterations=300,
                                         seed=seed)).minimize(f, f.lo, f.hi)
            assert r.fitness < tol, (kind, seed)
            np.testing.assert_allclose(r.x, f.minimizer, atol=1e-2)


def test_hybrid_not_worse_than_standard_on_ackley_fixed_seeds():
    f = testing.BenchmarkFunction(Kind.ackley, 30)
    pso = [tj.ParticleSwarm(options(tj.Method.pso, particles=40, iterations=300, seed=s))
           .minimize(f, f.lo, f.hi).fitness for s in range(6)]
    hpso = [tj.ParticleSwarm(options(tj.Method.hpso, particles=40, iterations=300, seed=s))
            .minimize(f, f.lo, f.hi).fitness for s in range(6)]
    assert np.mean(hpso) <= np.mean(pso)
    assert sum(h <= p for h, p in zip(hpso, pso)) >= 4


# ---- constraints, baselines ----

def test_feasibility_rules_with_a_python_objective():
    seen = []

    def half_plane(x):  # feasible iff x0 >= 2; infeasible points score better
        v = (x[0] + x[1], max(0.0, 2.0 - x[0]))
        seen.append(v)
        return v

    lo, hi = [-5.0, -5.0], [5.0, 5.0]
    o = options(particles=30, iterations=120, seed=5,
                initialization=tj.Initialization.box_with_baseline)
    r = tj.ParticleSwarm(o).minimize(half_plane, lo, hi, baseline=lo)  # infeasible best start
    assert seen[0] == (-10.0, 7.0)
    assert r.feasible and r.violation == 0.0
    assert r.fitness == min(f for f, v in seen if v == 0.0)
    np.testing.assert_allclose(r.x, [2.0, -5.0], atol=1e-3)


def test_baseline_modes():
    f = testing.BenchmarkFunction(Kind.sphere, 3)
    baseline = np.array([1.0, -2.0, 0.5])
    for init in (tj.Initialization.box_with_baseline, tj.Initialization.around):
        first = []
        o = options(particles=10, iterations=5, initialization=init, around_noise=0.02)
        r = tj.ParticleSwarm(o).minimize(lambda x: first.append(x.copy()) or f(x), f.lo, f.hi,
                                         baseline=baseline)
        np.testing.assert_array_equal(first[0], baseline)
        assert r.fitness <= f(baseline)
        if init == tj.Initialization.around:
            assert np.max(np.abs(np.array(first[:10]) - baseline)) <= 0.02 * 10.24 + 1e-12
    with pytest.raises(ValueError, match="baseline is required with initialization=around"):
        tj.ParticleSwarm(options(initialization=tj.Initialization.around)).minimize(
            f, f.lo, f.hi)


# ---- callbacks, cancellation, Ctrl-C, exceptions ----

def test_callback_sees_history_and_cancels():
    f = testing.BenchmarkFunction(Kind.rastrigin, 3)
    calls = []

    def callback(k, best, mean):
        calls.append((k, best, mean))
        return None if k < 4 else False  # None continues

    r = tj.ParticleSwarm(options(threads=2)).minimize(f, f.lo, f.hi, callback=callback)
    assert r.status == tj.SwarmStatus.cancelled
    assert r.iterations == 5 and r.evaluations == 100
    assert [c[0] for c in calls] == list(range(5))
    assert [c[1] for c in calls] == r.history.tolist()
    assert [c[2] for c in calls] == r.mean_history.tolist()


def test_target_fitness_stops():
    f = testing.BenchmarkFunction(Kind.sphere, 2)
    r = tj.ParticleSwarm(options(iterations=1000, target_fitness=1e-4)).minimize(f, f.lo, f.hi)
    assert r.status == tj.SwarmStatus.target_reached
    assert r.fitness <= 1e-4 < r.history[-2]


@pytest.mark.parametrize("threads", [1, 2])
def test_python_exceptions_propagate_with_their_type(threads):
    def bad(x):
        if x[0] > 0.0:
            raise ZeroDivisionError("boom")
        return float(x[0])

    with pytest.raises(ZeroDivisionError, match="boom"):
        tj.ParticleSwarm(options(threads=threads)).minimize(bad, [-1.0], [1.0])

    def bad_callback(k, best, mean):
        raise KeyError("cb")

    with pytest.raises(KeyError, match="cb"):
        tj.ParticleSwarm(options(threads=threads)).minimize(sphere_loop, [-1.0], [1.0],
                                                            callback=bad_callback)


@pytest.mark.parametrize("value", [None, "1.0", (1.0,), (1.0, 2.0, 3.0), [1.0, "x"], object()])
def test_malformed_objective_results_are_value_errors(value):
    with pytest.raises(ValueError, match="objective must return a float or"):
        tj.ParticleSwarm(options()).minimize(lambda x: value, [0.0], [1.0])


def test_negative_violation_and_non_callables_are_value_errors():
    with pytest.raises(ValueError, match="violation -1 \\(must be >= 0\\) for particle 0"):
        tj.ParticleSwarm(options()).minimize(lambda x: (0.0, -1.0), [0.0], [1.0])
    with pytest.raises(ValueError, match="objective must be callable"):
        tj.ParticleSwarm(options()).minimize(3.0, [0.0], [1.0])
    with pytest.raises(ValueError, match="callback must be callable or None"):
        tj.ParticleSwarm(options()).minimize(sphere_loop, [0.0], [1.0], callback=1)


def slow_python_sphere(x):
    time.sleep(1e-3)
    return float(x @ x)


@pytest.mark.parametrize("objective", ["benchmark", "python"])
@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_within_an_iteration_and_raises_keyboard_interrupt(objective, threads):
    # >= 40 s of work; SIGINT after 0.3 s must end it promptly, in C++ or in Python code.
    f = testing.BenchmarkFunction(Kind.sphere, 10, cost=1e-3)
    if objective == "python":
        f = slow_python_sphere
    o = options(particles=20, iterations=4000, threads=threads)
    lo, hi = np.full(10, -5.12), np.full(10, 5.12)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        tj.ParticleSwarm(o).minimize(f, lo, hi)
    elapsed = time.perf_counter() - start
    timer.join()
    assert elapsed < 5.0  # one iteration is 10-20 ms


def test_gil_is_released_during_a_run():
    f = testing.BenchmarkFunction(Kind.sphere, 5, cost=2e-4)
    o = options(particles=10, iterations=100, threads=2)  # ~0.1 s
    ticks = []
    worker = threading.Thread(target=lambda: ticks.append(tj.ParticleSwarm(o).minimize(
        f, f.lo, f.hi)))
    worker.start()
    count = 0
    while worker.is_alive():
        count += 1  # Python runs here meanwhile only if the run released the GIL
        time.sleep(0)
    worker.join()
    assert count > 10
    assert ticks[0].iterations == 100


# ---- options, results, argument errors ----

def test_options_defaults_are_table_one():
    o = tj.SwarmOptions()
    assert (o.method, o.particles, o.iterations) == (tj.Method.hpso, 100, 400)
    assert (o.c1, o.c2, o.inertia) == (1.49445, 1.49445, 0.8)
    assert o.initialization == tj.Initialization.box_with_baseline
    assert o.constraint_handling == tj.ConstraintHandling.feasibility_rules
    assert (o.threads, o.seed, o.target_fitness) == (2, 0, -math.inf)
    assert repr(eval(repr(o), vars(tj))) == repr(o)  # noqa: S307 - repr round trip
    c = copy.deepcopy(o)
    c.particles = 7
    assert o.particles == 100


@pytest.mark.parametrize("name, value, message", [
    ("particles", 0, "SwarmOptions.particles must be >= 1, got 0"),
    ("c1", -1.0, "SwarmOptions.c1 must be finite and >= 0, got -1"),
    ("inertia", math.nan, "SwarmOptions.inertia must be finite and >= 0, got nan"),
    ("velocity_fraction", 1.5, "SwarmOptions.velocity_fraction must be in \\(0, 1\\], got 1.5"),
    ("breeding_probability", -0.1, "SwarmOptions.breeding_probability must be in \\[0, 1\\]"),
    ("threads", 0, "SwarmOptions.threads must be >= 1, got 0"),
    ("seed", -1, "SwarmOptions.seed must be in \\[0, 2\\*\\*64\\), got -1"),
    ("seed", 2**64, "SwarmOptions.seed must be in"),
])
def test_bad_options_name_the_option(name, value, message):
    with pytest.raises(ValueError, match=message):
        tj.SwarmOptions(**{name: value})
    o = tj.SwarmOptions()
    before = repr(o)
    with pytest.raises(ValueError, match=message):
        setattr(o, name, value)
    assert repr(o) == before  # a rejected value changes nothing
    with pytest.raises(ValueError, match=message):
        tj.ParticleSwarm(**{name: value})


def test_cross_field_checks_and_overrides():
    o = tj.SwarmOptions(particles=3)  # subgroups = 4 > 3: only the swarm can tell
    with pytest.raises(ValueError, match="SwarmOptions.subgroups must be <= particles \\(3\\)"):
        tj.ParticleSwarm(o)
    assert tj.ParticleSwarm(o, subgroups=3).options.subgroups == 3
    assert tj.ParticleSwarm(o, method=tj.Method.pso).options.method == tj.Method.pso
    with pytest.raises(ValueError, match="unknown swarm option 'partcles'"):
        tj.ParticleSwarm(partcles=3)


def test_result_is_read_only_numpy():
    f = testing.BenchmarkFunction(Kind.sphere, 3)
    r = tj.ParticleSwarm(options()).minimize(f, f.lo, f.hi)
    assert r.x.shape == (3,) and r.x.dtype == np.float64
    assert r.history.shape == (60,) and r.mean_history.shape == (60,)
    assert r.evaluations == 20 * 60 and r.wall_time > 0.0
    assert "SwarmResult(fitness=" in repr(r)
    with pytest.raises(AttributeError):
        r.fitness = 0.0


@pytest.mark.parametrize("lo, hi, message", [
    ([0.0, 0.0], [1.0], "hi must have as many entries as lo \\(2\\), got 1"),
    ([0.0, 1.0], [1.0, 1.0], "lo\\[1\\] must be < hi\\[1\\]"),
    ([0.0, math.nan], [1.0, 1.0], "lo\\[1\\] must be finite, got nan"),
    ([0.0], [math.inf], "hi\\[0\\] must be finite, got inf"),
    ("ab", [1.0], "lo must be an array of numbers"),
    ([[0.0]], [[1.0]], "lo must be a vector"),
])
def test_bad_box_names_the_argument(lo, hi, message):
    with pytest.raises(ValueError, match=message):
        tj.ParticleSwarm(options()).minimize(sphere_loop, lo, hi)


def test_benchmark_function_arguments():
    with pytest.raises(ValueError, match="dimension of rosenbrock must be >= 2, got 1"):
        testing.BenchmarkFunction(Kind.rosenbrock, 1)
    with pytest.raises(ValueError, match="cost must be in \\[0, 1\\] s, got -1"):
        testing.BenchmarkFunction(Kind.sphere, 2, cost=-1.0)
    with pytest.raises(ValueError, match="x must have 2 entries, got 3"):
        testing.BenchmarkFunction(Kind.sphere, 2)([1.0, 2.0, 3.0])
