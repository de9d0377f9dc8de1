"""timejerk.JointSpline against SciPy's B-spline (tests/python/reference.py), closed forms and its own
stated properties."""

import numpy as np
import pytest

import timejerk
import reference as R


@pytest.fixture(scope="module", params=["paper", "synthetic"])
def case(request, paper):
    """The paths under test: Task.paper()'s waypoints and uniform dt, and a synthetic one."""
    if request.param == "synthetic":
        return R.synthetic_case(100)
    return R.SyntheticCase(paper.waypoints, paper.uniform_dt)


def random_dt(case, seed, spread=0.3):
    rng = np.random.default_rng(seed)
    return case.dt * rng.uniform(1 - spread, 1 + spread, case.dt.shape)


@pytest.mark.parametrize("k", [3, 5, 7])
def test_matches_scipy_values_and_derivatives(case, k):
    for seed in range(5):
        dt = random_dt(case, seed)
        ours = timejerk.JointSpline(case.waypoints, dt, degree=k)
        ref = R.reference_spline(case.waypoints, dt, degree=k)
        t = np.random.default_rng(100 + seed).uniform(0, ours.duration, 400)
        for d in range(4):
            expected = ref(t, d)
            scale = np.abs(ref(np.linspace(0, ours.duration, 4001), d)).max(axis=0)
            assert np.all(np.abs(ours.evaluate(t, d) - expected) <= 1e-10 * scale), (k, d)
        np.testing.assert_allclose(ours.jerk_integral(), R.jerk_integral(ref), rtol=1e-9)


def test_shapes_times_and_properties(case):
    dt = random_dt(case, 1)
    s = timejerk.JointSpline(case.waypoints, dt)
    assert (s.degree, s.dof, s.intervals) == (7, 6, 100)
    np.testing.assert_array_equal(s.times, np.concatenate([[0.0], np.cumsum(dt)]))
    assert s.duration == s.times[-1]
    np.testing.assert_array_equal(s.dt, dt)
    np.testing.assert_array_equal(s.waypoints, case.waypoints)
    assert s.evaluate(1.0).shape == (6,)
    assert s.evaluate(np.float64(1.0), 2).shape == (6,)
    assert s.evaluate([0.5, 1.0]).shape == (2, 6)
    np.testing.assert_array_equal(s.evaluate(1.0, 1), s.evaluate([1.0], 1)[0])
    assert s.evaluate(np.array([]), 1).shape == (0, 6)
    assert s.bernstein(2, 10, 1).shape == (7,)
    assert s.jerk_integral().shape == (6,) and s.max_abs(1).shape == (6,)
    assert "JointSpline(degree=7, dof=6, intervals=100" in repr(s)


@pytest.mark.parametrize("k", [3, 5, 7])
def test_interpolates_rests_and_is_smooth_at_the_knots(case, k):
    s = timejerk.JointSpline(case.waypoints, random_dt(case, 2), degree=k)
    np.testing.assert_allclose(s.evaluate(s.times), case.waypoints, rtol=0, atol=1e-14)
    for r in range(1, (k - 1) // 2 + 1):
        np.testing.assert_array_equal(s.evaluate([0.0, s.duration], r), 0.0)
    knots = s.times[1:-1]
    before = np.nextafter(knots, 0)
    for r in range(k):
        scale = np.abs(s.evaluate(np.linspace(0, s.duration, 5001), r)).max()
        assert np.abs(s.evaluate(knots, r) - s.evaluate(before, r)).max() < 1e-9 * scale


@pytest.mark.parametrize("k", [3, 5, 7])
def test_certified_maxima_bound_a_1khz_sample_of_both_splines(case, k):
    dt = random_dt(case, 3)
    s = timejerk.JointSpline(case.waypoints, dt, degree=k)
    ref = R.reference_spline(case.waypoints, dt, degree=k)
    t = np.arange(0.0, s.duration, 1e-3)
    for d in range(1, 4):
        bound = s.max_abs(d)
        ours = np.abs(s.evaluate(t, d)).max(axis=0)
        theirs = np.abs(ref(t, d)).max(axis=0)
        assert np.all(bound >= ours)
        assert np.all(bound >= theirs * (1 - 1e-9))  # a different computation of the same spline
        fine = R.dense_max_abs(ref, d, samples_per_interval=400)
        np.testing.assert_allclose(bound, fine, rtol=2e-5)


def test_certified_maximum_catches_the_peak_between_knots():
    # One interval of the septic rest-to-rest polynomial: q' peaks at T/2 with 35/16 D/T, and
    # the only knots (0 and T) have zero velocity.
    s = timejerk.JointSpline([[0.3], [1.8]], [1.2])
    peak = 35 / 16 * 1.5 / 1.2
    np.testing.assert_array_equal(s.evaluate(s.times, 1), 0.0)
    assert peak <= s.max_abs(1)[0] <= peak * (1 + 1e-6)


def test_uniform_time_scaling(case):
    rng = np.random.default_rng(4)
    for _ in range(10):
        lam = np.exp(rng.uniform(-1, 1))
        dt = random_dt(case, int(rng.integers(1000)))
        s = timejerk.JointSpline(case.waypoints, dt)
        scaled = timejerk.JointSpline(case.waypoints, lam * dt)
        np.testing.assert_allclose(scaled.jerk_integral(), s.jerk_integral() * lam**-5, rtol=1e-9)
        for d in (1, 2, 3):
            np.testing.assert_allclose(scaled.max_abs(d), s.max_abs(d) * lam**-d, rtol=3e-6)


@pytest.mark.parametrize(
    "args, match",
    [
        (dict(dt=np.full(99, 0.2)), r"dt must have 100 entries, got 99"),
        (dict(dt=np.r_[np.full(99, 0.2), np.nan]), r"dt\[99\] must be finite and > 0, got nan"),
        (dict(dt=np.r_[0.0, np.full(99, 0.2)]), r"dt\[0\] must be finite and > 0, got 0"),
        (dict(dt=np.full((100, 1), 0.2)), r"dt must be a vector"),
        (dict(dt="fast"), r"dt must be an array of numbers"),
        (dict(waypoints=np.zeros(101)), r"waypoints must be a 2-D array"),
        (dict(waypoints=np.zeros((1, 6)), dt=np.zeros(0)),
         r"waypoints must have shape \(N\+1, n\)"),
        (dict(degree=6), r"degree must be 3, 5 or 7, got 6"),
    ],
)
def test_rejects_malformed_input_naming_it(case, args, match):
    kwargs = dict(waypoints=case.waypoints, dt=case.dt)
    kwargs.update(args)
    with pytest.raises(ValueError, match=match):
        timejerk.JointSpline(**kwargs)


def test_rejects_bad_queries(case):
    s = timejerk.JointSpline(case.waypoints, case.dt)
    with pytest.raises(ValueError, match=r"t must be in \[0, T = 19.9"):
        s.evaluate(25.0)
    with pytest.raises(ValueError, match=r"t\[1\] must be in"):
        s.evaluate([1.0, np.nan])
    with pytest.raises(ValueError, match="derivative must be in 0..7, got 8"):
        s.evaluate(1.0, 8)
    with pytest.raises(ValueError, match="derivative must be in 0..3, got 4"):
        s.max_abs(4)
    with pytest.raises(ValueError, match=r"segment must be in \[0, 100\), got 100"):
        s.bernstein(0, 100, 1)
