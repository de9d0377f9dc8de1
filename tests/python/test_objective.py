"""timejerk.TimeJerkObjective against the independent SciPy reference (tests/python/reference.py), and
its feasibility decision, batch evaluation and input validation."""

import threading

import numpy as np
import pytest

import timejerk
import reference as R


@pytest.fixture(scope="module", params=["paper", "synthetic"])
def task(request, paper):
    """The problems under test: waypoints (N+1, 6) [rad], nominal dt (N,) [s], vmax, amax.

    Task.paper() (its waypoints, uniform dt and limits 1 rad/s, 2 rad/s^2), and a synthetic
    smooth rest-to-rest path of the same size whose velocities and accelerations reach the limits.
    """
    if request.param == "synthetic":
        return R.synthetic_case(100)
    return R.SyntheticCase(paper.waypoints, paper.uniform_dt, float(paper.vmax[0]),
                           float(paper.amax[0]))


def random_dt(task, seed, spread=0.3):
    rng = np.random.default_rng(seed)
    return task.dt * rng.uniform(1 - spread, 1 + spread, task.dt.shape)


SAMPLES = 200  # per interval, for the reference's maxima


def sampling_error(dt, k, d, spline):
    """Bound on how far a sampled max of |q^(d)| can fall below the true one: the maximiser lies
    within half a sample spacing of a sample, so max |q^(d+1)| * spacing / 2 (plus 1%)."""
    if d + 1 > k:
        return 0.0  # piecewise constant: attained on whole intervals, hence sampled exactly
    return 1.01 * R.dense_max_abs(spline, d + 1, SAMPLES) * dt.max() / SAMPLES / 2


@pytest.mark.parametrize("k", [3, 5, 7])
def test_agrees_with_the_reference(task, k):
    objective = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax, degree=k)
    for seed in range(20):
        dt = random_dt(task, seed)
        e = objective.evaluate(dt)
        r = R.reference_evaluate(task.waypoints, dt, task.vmax, task.amax, degree=k,
                                 samples_per_interval=SAMPLES)
        assert e.total_time == pytest.approx(r.total_time, rel=1e-8)
        assert e.jerk == pytest.approx(r.jerk, rel=1e-8)
        assert e.fitness == pytest.approx(r.fitness, rel=1e-8)
        # Certified bounds above the samples, by no more than the tolerance plus the sampling
        # error.
        spline = R.reference_spline(task.waypoints, dt, degree=k)
        for d, ours, sampled in ((1, e.max_velocity, r.max_velocity),
                                 (2, e.max_acceleration, r.max_acceleration),
                                 (3, e.max_jerk, r.max_jerk)):
            assert np.all(ours >= sampled * (1 - 1e-12))
            assert np.all(ours <= sampled * (1 + 1e-6) + sampling_error(dt, k, d, spline))


def test_maxima_are_never_below_a_1khz_sample(task):
    objective = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax)
    for seed in range(5):
        dt = random_dt(task, 50 + seed)
        e = objective.evaluate(dt)
        spline = timejerk.JointSpline(task.waypoints, dt)
        t = np.arange(0.0, spline.duration, 1e-3)
        for d, bound in ((1, e.max_velocity), (2, e.max_acceleration), (3, e.max_jerk)):
            assert np.all(bound >= np.abs(spline.evaluate(t, d)).max(axis=0))
            np.testing.assert_array_equal(bound, spline.max_abs(d))


def test_feasibility_and_violation_follow_the_limits(task):
    dt = random_dt(task, 7, spread=0.05)
    free = timejerk.TimeJerkObjective(task.waypoints, 1e9, 1e9).evaluate(dt)
    assert free.feasible and free.violation == 0.0
    for f in (0.5, 0.999, 1.001, 3.0):
        vmax, amax, jmax = free.max_velocity * f, free.max_acceleration * 10, free.max_jerk * f
        e = timejerk.TimeJerkObjective(task.waypoints, vmax, amax, jmax=jmax).evaluate(dt)
        excess = (np.maximum(0, e.max_velocity / vmax - 1).sum()
                  + np.maximum(0, e.max_jerk / jmax - 1).sum())
        assert e.violation == pytest.approx(excess, rel=1e-12, abs=1e-15)
        assert e.feasible == (f > 1) == (e.violation == 0.0)


def test_time_scaling_of_the_objective(task):
    objective = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax, a=0.0, b=1.0)
    dt = random_dt(task, 8)
    base = objective.evaluate(dt)
    for lam in (0.5, 1.7):
        e = objective.evaluate(lam * dt)
        assert e.total_time == pytest.approx(lam * base.total_time, rel=1e-14)
        assert e.jerk == pytest.approx(base.jerk * lam**-3, rel=1e-9)
        assert e.fitness == e.jerk
        np.testing.assert_allclose(e.max_acceleration, base.max_acceleration * lam**-2, rtol=3e-6)


def test_batch_equals_single_evaluations_for_any_thread_count(task):
    objective = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax, jmax=60.0)
    X = np.stack([random_dt(task, 100 + s) for s in range(17)])
    singles = [objective.evaluate(x) for x in X]
    for threads in (1, 2, 5):
        b = objective.evaluate_batch(X, threads=threads)
        assert len(b) == 17 and b.feasible.dtype == bool and b.max_velocity.shape == (17, 6)
        for r, e in enumerate(singles):
            assert (b.total_time[r], b.jerk[r], b.fitness[r], b.violation[r], b.feasible[r]) == (
                e.total_time, e.jerk, e.fitness, e.violation, e.feasible)
            np.testing.assert_array_equal(b.max_velocity[r], e.max_velocity)
            np.testing.assert_array_equal(b.max_acceleration[r], e.max_acceleration)
            np.testing.assert_array_equal(b.max_jerk[r], e.max_jerk)


def test_python_threads_can_evaluate_concurrently(task):
    # The GIL is released inside evaluate_batch: two Python threads run it at once and get the
    # serial results.
    objective = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax)
    X = np.stack([random_dt(task, 200 + s) for s in range(40)])
    expected = objective.evaluate_batch(X).fitness
    results = [None, None]

    def work(i):
        results[i] = objective.evaluate_batch(X).fitness

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, expected)


def test_properties_and_read_only_results(task):
    o = timejerk.TimeJerkObjective(task.waypoints, 1.5, [2.0] * 6, a=0.8, b=0.2, degree=5)
    assert (o.dimension, o.dof, o.degree, o.a, o.b) == (100, 6, 5, 0.8, 0.2)
    np.testing.assert_array_equal(o.vmax, np.full(6, 1.5))
    np.testing.assert_array_equal(o.amax, np.full(6, 2.0))
    assert o.jmax is None
    np.testing.assert_array_equal(o.waypoints, task.waypoints)
    e = o.evaluate(task.dt)
    assert e.fitness == pytest.approx(0.8 * e.total_time + 0.2 * e.jerk, rel=1e-15)
    with pytest.raises(AttributeError):
        e.fitness = 0.0
    assert "Evaluation(total_time=" in repr(e) and "feasible=" in repr(e)
    assert "TimeJerkObjective(dimension=100" in repr(o)


@pytest.mark.parametrize(
    "args, match",
    [
        (dict(vmax=-1.0), r"vmax\[0\] must be finite and > 0, got -1"),
        (dict(vmax=[1.0] * 5), r"vmax must have 6 entries, got 5"),
        (dict(amax=np.nan), r"amax\[0\] must be finite and > 0, got nan"),
        (dict(jmax=0.0), r"jmax\[0\] must be finite and > 0, got 0"),
        (dict(a=-1.0), r"a must be >= 0, got -1"),
        (dict(b=np.inf), r"b must be finite, got inf"),
        (dict(degree=9), r"degree must be 3, 5 or 7, got 9"),
        (dict(waypoints=[[0.0, 1.0]]), r"waypoints must have shape \(N\+1, n\)"),
        (dict(waypoints="path"), r"waypoints must be an array of numbers"),
    ],
)
def test_construction_rejects_malformed_input(task, args, match):
    kwargs = dict(waypoints=task.waypoints, vmax=1.0, amax=2.0)
    kwargs.update(args)
    with pytest.raises(ValueError, match=match):
        timejerk.TimeJerkObjective(**kwargs)


def test_evaluation_rejects_malformed_input(task):
    o = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax)
    bad = task.dt.copy()
    bad[3] = -0.2
    with pytest.raises(ValueError, match=r"dt\[3\] must be finite and > 0, got -0.2"):
        o.evaluate(bad)
    bad[3] = np.nan
    with pytest.raises(ValueError, match=r"dt\[3\] must be finite and > 0, got nan"):
        o.evaluate(bad)
    with pytest.raises(ValueError, match="dt must have 100 entries, got 99"):
        o.evaluate(task.dt[:-1])
    with pytest.raises(ValueError, match=r"X must have shape \(M, 100\), got \(2, 99\)"):
        o.evaluate_batch(np.ones((2, 99)))
    X = np.ones((2, 100))
    X[1, 5] = 0.0
    with pytest.raises(ValueError, match=r"X\[1, 5\] must be finite and > 0, got 0"):
        o.evaluate_batch(X)
    with pytest.raises(ValueError, match="threads must be >= 1, got 0"):
        o.evaluate_batch(np.ones((2, 100)), threads=0)
    with pytest.raises(ValueError, match="X must be a 2-D array"):
        o.evaluate_batch(np.ones(100))


def test_extreme_interval_ratios_raise_timejerk_error(task):
    o = timejerk.TimeJerkObjective(task.waypoints, task.vmax, task.amax)
    dt = np.where(np.arange(100) % 2, 1e-6, 1e6)
    with pytest.raises(timejerk.Error, match="not numerically positive definite"):
        o.evaluate(dt)


def test_task_objective_is_the_objective_of_its_waypoints_and_limits(paper):
    direct = timejerk.TimeJerkObjective(paper.waypoints, paper.vmax, paper.amax, a=paper.a,
                                        b=paper.b, degree=paper.degree)
    for seed in range(3):
        dt = random_dt(R.SyntheticCase(paper.waypoints, paper.uniform_dt), seed)
        e, d = paper.objective.evaluate(dt), direct.evaluate(dt)
        assert (e.total_time, e.jerk, e.fitness, e.violation) == (d.total_time, d.jerk, d.fitness,
                                                                   d.violation)
        np.testing.assert_array_equal(e.max_acceleration, d.max_acceleration)
    assert paper.objective.evaluate(paper.uniform_dt).total_time == pytest.approx(20.0, rel=1e-14)
