"""The exact gradients of TimeJerkObjective.evaluate(dt, gradient=True) against central finite
differences, and timejerk._core.sqp_minimize against SciPy's SLSQP on the same objective."""

import numpy as np
import pytest
from scipy.optimize import minimize

import timejerk
from timejerk import _core
import reference as R


def small_objective(N=8, n=3, jmax=None, degree=7):
    Q = R.synthetic_waypoints(N, n)
    return timejerk.TimeJerkObjective(Q, 1.0, 2.0, jmax=jmax, a=0.9, b=0.1, degree=degree)


@pytest.mark.parametrize("degree", [3, 5, 7])
def test_gradients_match_central_differences(degree):
    obj = small_objective(degree=degree)
    rng = np.random.default_rng(5)
    for _ in range(5):
        dt = 20.0 / 8 * rng.uniform(0.3, 2.0, 8)
        e = obj.evaluate(dt, gradient=True)
        assert e.fitness_gradient.shape == (8,) and e.max_velocity_gradient.shape == (3, 8)
        np.testing.assert_array_equal(e.total_time_gradient, np.ones(8))
        fd = np.empty(8)
        for i in range(8):
            h = 1e-6 * dt[i]
            up, down = dt.copy(), dt.copy()
            up[i] += h
            down[i] -= h
            fd[i] = (obj.evaluate(up).fitness - obj.evaluate(down).fitness) / (2 * h)
        assert np.max(np.abs(e.fitness_gradient - fd)) <= 1e-6 * np.max(np.abs(fd))
        fdj = np.array([(obj.evaluate(dt + h * np.eye(8)[i]).jerk
                         - obj.evaluate(dt - h * np.eye(8)[i]).jerk) / (2 * h)
                        for i, h in enumerate(1e-6 * dt)])
        assert np.max(np.abs(e.jerk_gradient - fdj)) <= 1e-6 * np.max(np.abs(fdj))


def test_plain_evaluation_has_no_gradient():
    e = small_objective().evaluate(np.full(8, 2.0))
    assert e.fitness_gradient is None and e.max_velocity_gradient is None
    assert e.total_time_gradient is None


def scipy_slsqp(obj, start, lo, hi):
    """SciPy SLSQP on log dt with our exact gradients; constraints 1 - max/limit >= 0 per joint
    and quantity (the certified maxima, differentiated at their argmax)."""
    def f(z):
        e = obj.evaluate(np.exp(z), gradient=True)
        return e.fitness, e.fitness_gradient * np.exp(z)

    def g(z):
        e = obj.evaluate(np.exp(z))
        return np.concatenate([1 - e.max_velocity / obj.vmax, 1 - e.max_acceleration / obj.amax])

    def dg(z):
        e = obj.evaluate(np.exp(z), gradient=True)
        jac = np.vstack([-e.max_velocity_gradient / obj.vmax[:, None],
                         -e.max_acceleration_gradient / obj.amax[:, None]])
        return jac * np.exp(z)[None, :]

    res = minimize(f, np.log(start), jac=True, method="SLSQP", bounds=[(lo, hi)] * len(start),
                   constraints=[{"type": "ineq", "fun": g, "jac": dg}],
                   options={"ftol": 1e-12, "maxiter": 500})
    return res


def test_sqp_matches_scipy_slsqp_on_a_small_problem():
    obj = small_objective()
    start = np.full(8, 2.5)  # the uniform timing of the synthetic path (20 s / 8): feasible
    assert obj.evaluate(start).feasible
    opts = _core.SqpOptions()
    r = _core.sqp_minimize(obj, start, opts)
    assert r.feasible and r.status == _core.SqpStatus.converged, r.message
    assert obj.evaluate(r.dt).feasible
    ref = scipy_slsqp(obj, start, np.log(0.02 * 2.5), np.log(5 * 2.5))
    assert ref.success, ref.message
    # SciPy's optimum sits on the limits; ours 1e-5 inside (the certification margin).
    assert r.evaluation.fitness == pytest.approx(ref.fun, rel=1e-4)
    np.testing.assert_allclose(r.dt, np.exp(ref.x), rtol=2e-3)
    assert len(r.history) == r.evaluations
    assert r.evaluation.fitness < obj.evaluate(start).fitness


def test_sqp_options_are_validated():
    obj = small_objective()
    opts = _core.SqpOptions()
    opts.box_lo = -1.0
    with pytest.raises(ValueError, match="box_lo"):
        _core.sqp_minimize(obj, np.full(8, 2.5), opts)
    with pytest.raises(ValueError, match="start"):
        _core.sqp_minimize(obj, np.full(7, 2.5))


def test_sqp_options_convert_and_name_their_fields():
    opts = _core.SqpOptions(max_evaluations=7, box_hi=4, algorithm=_core.SqpAlgorithm.slsqp)
    assert (opts.max_evaluations, opts.box_hi, opts.algorithm) == (7, 4.0, _core.SqpAlgorithm.slsqp)
    with pytest.raises(ValueError, match="max_evaluations"):
        _core.SqpOptions(max_evaluations="many")
    with pytest.raises(ValueError, match="ftol_rel"):
        opts.ftol_rel = "tight"
    with pytest.raises(ValueError, match="unknown SQP option 'maxeval'"):
        _core.SqpOptions(maxeval=3)
    bad = _core.SqpOptions(margin=0.7)
    with pytest.raises(ValueError, match="margin must be in"):
        bad.validate()
