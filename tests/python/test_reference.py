"""The SciPy reference itself, against closed forms: it is the oracle of the other tests."""

import math

import numpy as np
import pytest
from numpy.polynomial import polynomial as P

import reference as R


def smoothstep(k: int) -> np.ndarray:
    """Monomial coefficients of the rest-to-rest polynomial of degree k: S(0) = 0, S(1) = 1,
    S' proportional to x^m (1-x)^m, m = (k-1)/2."""
    m = (k - 1) // 2
    a = np.zeros(k + 1)
    for j in range(m + 1):
        a[m + j + 1] = math.comb(m, j) * (-1) ** j / (m + j + 1)
    return a / a.sum()


@pytest.mark.parametrize("k", [3, 5, 7])
def test_reproduces_the_rest_to_rest_polynomial_and_its_exact_jerk_integral(k):
    rng = np.random.default_rng(k)
    dt = rng.uniform(0.2, 0.6, 9)
    t = np.concatenate([[0.0], np.cumsum(dt)])
    T = t[-1]
    a = smoothstep(k)
    D = np.array([1.3, -0.4])
    Q = 0.5 + np.outer(P.polyval(t / T, a), D)
    spline = R.reference_spline(Q, dt, degree=k)
    tq = rng.uniform(0, T, 50)
    for r in range(4):
        exact = np.outer(P.polyval(tq / T, P.polyder(a, r)), D) * T**-r + (0.5 if r == 0 else 0.0)
        np.testing.assert_allclose(spline(tq, r), exact, rtol=0, atol=1e-9 * T**-r)
    # int_0^T q'''^2 = D^2 T^-5 int_0^1 S'''^2, integrated exactly in the monomial basis.
    s3 = P.polyder(a, 3)
    closed = D**2 * T**-5 * P.polyval(1.0, P.polyint(P.polymul(s3, s3)))
    np.testing.assert_allclose(R.jerk_integral(spline), closed, rtol=1e-11)


def test_rest_boundary_conditions_hold():
    case = R.synthetic_case(30)
    for k in (3, 5, 7):
        spline = R.reference_spline(case.waypoints, case.dt, degree=k)
        T = spline.t[-1]
        np.testing.assert_allclose(spline(np.array([0.0, T])), case.waypoints[[0, -1]], atol=1e-12)
        for r in range(1, (k - 1) // 2 + 1):
            np.testing.assert_allclose(spline(np.array([0.0, T]), r), 0.0, atol=1e-9)


def test_sampled_maxima_approach_the_analytic_peak_from_below():
    # One interval of the septic smoothstep: |q'| peaks at T/2 with 35/16 D/T.
    Q = np.array([[0.0], [2.0]])
    spline = R.reference_spline(Q, [1.5], degree=7)
    peak = 35 / 16 * 2.0 / 1.5
    coarse = R.dense_max_abs(spline, 1, samples_per_interval=7)[0]
    fine = R.dense_max_abs(spline, 1, samples_per_interval=4000)[0]
    assert coarse < fine <= peak * (1 + 1e-12)
    assert fine > peak * (1 - 1e-6)


def test_evaluate_combines_the_pieces_as_documented():
    case = R.synthetic_case(40)
    dt = case.dt * np.random.default_rng(1).uniform(0.8, 1.2, 40)
    e = R.reference_evaluate(case.waypoints, dt, 0.8, 2.5, jmax=40.0, a=0.6, b=0.4)
    assert e.total_time == pytest.approx(dt.sum(), rel=1e-15)
    assert e.jerk == pytest.approx(np.sum(np.sqrt(e.jerk_integral / e.total_time)), rel=1e-15)
    assert e.fitness == pytest.approx(0.6 * e.total_time + 0.4 * e.jerk, rel=1e-15)
    excess = (np.maximum(0, e.max_velocity / 0.8 - 1).sum()
              + np.maximum(0, e.max_acceleration / 2.5 - 1).sum()
              + np.maximum(0, e.max_jerk / 40.0 - 1).sum())
    assert e.violation == pytest.approx(excess, rel=1e-14)
    assert e.feasible == (e.violation == 0.0)
    relaxed = R.reference_evaluate(case.waypoints, dt, 1e6, 1e6)
    assert relaxed.feasible and relaxed.violation == 0.0


def test_synthetic_path_is_the_documented_formula_and_rests():
    Q = R.synthetic_waypoints(8, dof=7)
    assert Q.shape == (9, 7)
    tau = 3 / 8
    p = 6  # p mod 6 = 0: A = 1.5, B = 0.5
    expected = (0.1 * p + 1.5 * (tau - np.sin(2 * np.pi * tau) / (2 * np.pi))
                + 0.5 * np.sin(np.pi * tau) ** 2 * np.sin(10 * np.pi * tau + 0.3 * p))
    assert Q[3, 6] == pytest.approx(expected, rel=1e-15)
    np.testing.assert_allclose(Q[0], 0.1 * np.arange(7), atol=1e-15)
    dt = R.synthetic_dt(100)
    assert dt.shape == (100,) and np.all(dt > 0)
    assert R.synthetic_case(50).dt.sum() == pytest.approx(20.0)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(dt=np.ones(3)), "dt must have shape"),
        (dict(dt=np.array([1.0, -1.0, 1.0, 1.0])), "dt must be finite and > 0"),
        (dict(waypoints=np.ones(5)), "waypoints must have shape"),
        (dict(degree=4), "degree must be 3, 5 or 7"),
        (dict(vmax=0.0), "vmax must be finite and > 0"),
    ],
)
def test_rejects_bad_input(kwargs, match):
    args = dict(waypoints=R.synthetic_waypoints(4), dt=np.ones(4), vmax=1.0, amax=2.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        R.reference_evaluate(**args)
