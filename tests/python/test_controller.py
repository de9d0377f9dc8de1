"""The executed-curve certificates of timejerk.certify.controller against dense sampling of the
controller's own formulas, closed forms and the C++ core's certified maxima."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.polynomial import polynomial as P

import timejerk as tj
from timejerk.certify import _bernstein as bz
from timejerk.certify import controller as ctl


@pytest.fixture(scope="module")
def paper():
    return tj.optimize(tj.Task.paper(), "uniform").trajectory


def _random_spline(seed, degree=7, m=6, n=3):
    rng = np.random.default_rng(seed)
    q = np.cumsum(rng.uniform(-0.3, 0.3, (m, n)), axis=0)
    return tj.JointSpline(q, np.round(rng.uniform(0.3, 1.2, m - 1), 3), degree)  # whole ms


# ---- Bernstein tools ----

@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([1, 3, 5, 7]))
def test_hermite_bernstein_is_the_polynomial_with_those_end_derivatives(seed, degree):
    rng = np.random.default_rng(seed)
    c = rng.normal(size=degree + 1)  # power basis in t on [0, h]
    h = rng.uniform(0.01, 3.0)
    m = (degree - 1) // 2
    ders = [P.polyder(c, r) if r else c for r in range(m + 1)]
    start = np.array([P.polyval(0.0, d) for d in ders])
    end = np.array([P.polyval(h, d) for d in ders])
    b = bz.hermite_bernstein(np.array(h), start, end)
    s = np.linspace(0, 1, 33)
    got = bz.value(np.tile(b, (len(s), 1)), s)
    assert np.allclose(got, P.polyval(s * h, c), atol=1e-9 * (1 + np.abs(c).sum() * h**degree))


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(2, 7))
def test_max_abs_bounds_the_closed_form_maximum_tightly(seed, degree):
    rng = np.random.default_rng(seed)
    b = rng.normal(size=(3, degree + 1))
    upper, lower = bz.max_abs(b, np.zeros(3, dtype=int), 1, rtol=1e-10)
    # closed form: |p| is largest at an end or where p' = 0 (roots of the power form)
    truth = 0.0
    for row in b:
        power = np.array([sum(row[i] * math.comb(degree, i) * math.comb(degree - i, k - i)
                              * (-1) ** (k - i) for i in range(k + 1)) for k in range(degree + 1)])
        crit = [r.real for r in np.roots(P.polyder(power)[::-1]) if abs(r.imag) < 1e-9
                and 0 <= r.real <= 1] if degree > 1 else []
        truth = max(truth, *(abs(P.polyval(s, power)) for s in [0.0, 1.0, *crit]))
    assert upper[0] >= truth * (1 - 1e-12)
    assert upper[0] <= truth * (1 + 1e-8) + 1e-14
    assert lower[0] <= truth * (1 + 1e-12)


def test_split_and_elevate_keep_the_polynomial():
    rng = np.random.default_rng(3)
    b = rng.normal(size=(4, 6))
    left, right = bz.split(b)
    s = rng.uniform(size=4)
    assert np.allclose(bz.value(left, s), bz.value(b, s / 2), atol=1e-13)
    assert np.allclose(bz.value(right, s), bz.value(b, 0.5 + s / 2), atol=1e-13)
    assert np.allclose(bz.value(bz.elevate(b, 9), s), bz.value(b, s), atol=1e-13)


# ---- the executed curve ----

@pytest.mark.parametrize("mode", list(ctl.Interpolation))
def test_bernstein_pieces_equal_the_controllers_own_formulas(paper, mode):
    knots = ctl.knots_at(paper, ctl.default_times(paper))
    h, pieces = ctl.executed_bernstein(knots, mode)
    t = np.linspace(0, paper.duration, 7919)
    p, v, a = ctl.jtc_sample(knots, t, mode)
    i = np.clip(np.searchsorted(knots.t, t, side="right") - 1, 0, len(h) - 1)
    s = (t - knots.t[i]) / h[i]
    b = pieces[i]
    n = b.shape[1]
    for derivative, reference in enumerate((p, v, a)):
        got = bz.value(b.reshape(-1, b.shape[-1]), np.repeat(s, n)).reshape(-1, n) \
            if b.shape[-1] else np.zeros_like(reference)
        assert np.allclose(got, reference, atol=1e-10), (mode, derivative)
        b = bz.derivative(b, h[i][:, None]) if b.shape[-1] > 1 else b[..., :0]
    # the knots themselves are reproduced (positions always; velocities unless linear)
    p, v, _ = ctl.jtc_sample(knots, knots.t[:-1], mode)
    assert np.allclose(p, knots.q[:-1], atol=1e-13)
    if mode is not ctl.Interpolation.linear:
        assert np.allclose(v, knots.qd[:-1], atol=1e-13)


def test_quintic_certificate_bounds_dense_samples_and_the_deviation(paper):
    cert = ctl.certify_controller(paper)
    t = np.linspace(0, paper.duration, 200_001)
    p, v, a = ctl.jtc_sample(cert.knots, t)
    for certified, sampled in ((cert.max_velocity, np.abs(v).max(0)),
                               (cert.max_acceleration, np.abs(a).max(0))):
        assert np.all(certified >= sampled)
        assert np.all(certified <= sampled * (1 + 1e-6) + 1e-12)
    dev = np.abs(p - paper.spline.evaluate(t, 0)).max(0)
    assert np.all(cert.max_deviation >= dev)
    assert np.all(cert.max_deviation <= dev * (1 + 1e-3) + 1e-12)
    assert 1e-7 < cert.max_deviation.max() < 1e-4  # a septic is not a quintic
    jerk = np.abs(np.diff(a, axis=0) / np.diff(t)[:, None]).max(0)
    assert np.all(cert.max_jerk >= jerk * (1 - 1e-4))
    assert cert.within_limits and np.all(cert.acceleration_jump < 1e-9)


@pytest.mark.parametrize("degree, mode", [(5, "quintic"), (3, "cubic")])
def test_the_controller_replays_a_spline_of_its_own_degree_exactly(degree, mode):
    """Closed form: a quintic (cubic) spline is the quintic (cubic) Hermite interpolant of its
    own knots, so the executed curve is ours and has our certified maxima."""
    spline = _random_spline(7, degree)
    cert = ctl.certify_controller(spline, None, mode, vmax=10, amax=100, jmax=1000)
    assert cert.max_deviation.max() < 1e-12
    assert np.allclose(cert.max_velocity, spline.max_abs(1), rtol=1e-6)
    assert np.allclose(cert.max_acceleration, spline.max_abs(2), rtol=1e-6)
    if degree == 5:
        assert np.allclose(cert.max_jerk, spline.max_abs(3), rtol=1e-6)


def test_cubic_knots_make_the_acceleration_jump_and_break_a_jerk_limit(paper):
    cert = ctl.certify_controller(paper, interpolation_mode="cubic", jmax=100.0)
    assert np.all(cert.acceleration_jump > 1e-3)
    assert any("acceleration jumps" in v for v in cert.violations)
    linear = ctl.certify_controller(paper, interpolation_mode="linear")
    assert np.all(linear.velocity_jump > 1e-4) and not linear.within_limits


def test_controller_knots_refine_until_the_executed_curve_keeps_the_limits():
    spline = _random_spline(11)
    ours = spline.max_abs(2)
    sparse = ctl.certify_controller(spline, None, "quintic", vmax=100, amax=100)
    assert np.any(sparse.max_acceleration > ours)  # the quintic overshoots ours somewhere
    over = sparse.max_acceleration > ours * (1 + 1e-6)
    amax = np.where(over, 0.5 * (ours + sparse.max_acceleration), 2 * sparse.max_acceleration)
    cert = ctl.controller_knots(spline, None, "quintic", vmax=100, amax=amax)
    assert cert.within_limits and len(cert.knots) > len(sparse.knots)
    assert np.all(cert.max_acceleration <= amax)
    # the original knots are kept, the new ones are whole nanoseconds inside
    assert set(sparse.knots.t_ns) <= set(cert.knots.t_ns)
    with pytest.raises(ctl.ControllerLimitError, match="after 0 halvings"):
        ctl.controller_knots(spline, None, "quintic", vmax=100, amax=amax, max_rounds=0)
    with pytest.raises(ctl.ControllerLimitError, match="itself exceeds amax"):
        ctl.controller_knots(spline, None, "quintic", vmax=100, amax=ours * 0.99)


def test_controller_knots_with_a_rate_and_max_deviation(paper):
    cert = ctl.controller_knots(paper, rate_hz=2.0, max_deviation=1e-6)
    assert cert.within_limits and cert.max_deviation.max() <= 1e-6
    assert np.all(np.diff(cert.knots.t_ns) > 0) and cert.knots.t_ns[0] == 0
    assert cert.knots.t_ns[-1] == math.ceil(paper.duration * 1e9)
    with pytest.raises(ValueError, match="rate_hz"):
        ctl.controller_knots(paper, rate_hz=-1.0)
    with pytest.raises(ValueError, match="interpolation"):
        ctl.certify_controller(paper, interpolation_mode="septic")


def test_servoj_stream_differences_stay_within_the_certified_maxima(paper):
    h = 0.008
    cert = ctl.servoj_certificate(paper, h)
    spline = paper.spline
    assert cert.within_limits and cert.samples == len(paper.sample(1 / h))
    for stream, certified in ((cert.max_velocity, spline.max_abs(1)),
                              (cert.max_acceleration, spline.max_abs(2)),
                              (cert.max_jerk, spline.max_abs(3))):
        assert np.all(stream <= certified * (1 + 1e-9))
        assert np.all(stream >= 0.95 * certified)
    # closed form: linear interpolation deviates at most h^2 / 8 max |q''|
    assert np.all(cert.max_deviation <= h**2 / 8 * spline.max_abs(2) * (1 + 1e-9))
    t = np.linspace(0, paper.duration, 100_003)
    samples = paper.sample(1 / h)
    line = np.stack([np.interp(t, samples.t, samples.q[:, j]) for j in range(6)], axis=1)
    assert np.all(cert.max_deviation >= np.abs(line - spline.evaluate(t, 0)).max(0))
    assert 0 <= cert.end_delay < h
    assert cert.summary().startswith("servoj (2501 targets every 8 ms)")
    with pytest.raises(ValueError, match="period"):
        ctl.servoj_certificate(paper, 0.0)


def test_position_ranges_are_certified_against_dense_samples(paper):
    t = np.linspace(0, paper.duration, 200_001)
    q = paper.spline.evaluate(t, 0)
    lo, hi = ctl.position_range(paper)
    assert np.all(lo <= q.min(0)) and np.all(hi >= q.max(0))
    assert np.allclose(lo, q.min(0), atol=1e-9) and np.allclose(hi, q.max(0), atol=1e-9)
    cert = ctl.certify_controller(paper)
    assert np.all(cert.position_min <= q.min(0) + 1e-5) and np.all(cert.position_max >= hi - 1e-5)
    # a position limit inside the range names the joint and the excess
    upper = hi.copy()
    upper[2] = hi[2] - 0.01
    found = ctl.position_violations(lo, hi, None, upper, ["a", "b", "elbow", "d", "e", "f"])
    assert found == [f"joint 3 (elbow) reaches {hi[2]:.6g} rad, 0.01 rad above its upper limit "
                     f"{upper[2]:.6g}"]
    cert = ctl.certify_controller(paper, upper=upper)
    assert not cert.within_limits and "joint 3 reaches" in cert.violations[0]
