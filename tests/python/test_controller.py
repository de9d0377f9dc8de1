"""The executed-curve certificates of timejerk.certify.controller against dense sampling of the
controller's own formulas, closed forms and the C++ core's certified maxima; the core's
certified-range kernel against closed forms and an independent NumPy branch and bound."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.polynomial import polynomial as P

import bernstein_reference as bz
import timejerk as tj
from timejerk import _core
from timejerk.certify import controller as ctl
from timejerk.certify import executed
from timejerk.certify import servoj
from timejerk.errors import leaves

TOL = _core.CERTIFIED_RELATIVE_TOLERANCE


@pytest.fixture(scope="module")
def paper():
    return tj.optimize(tj.Task.paper(), "uniform").trajectory


def _random_spline(seed, degree=7, m=6, n=3):
    rng = np.random.default_rng(seed)
    q = np.cumsum(rng.uniform(-0.3, 0.3, (m, n)), axis=0)
    return tj.JointSpline(q, np.round(rng.uniform(0.3, 1.2, m - 1), 3), degree)  # whole ms


# ---- the certified-range kernel and the Bernstein tools ----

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
    b = np.asarray(_core.hermite_bernstein([h], start[None], end[None]))[0]
    np.testing.assert_allclose(b, bz.hermite_bernstein(np.array(h), start, end),
                               rtol=1e-12, atol=1e-12 * np.abs(b).max())
    s = np.linspace(0, 1, 33)
    got = _core.bernstein_value(np.tile(b, (len(s), 1)), s)
    assert np.allclose(got, P.polyval(s * h, c), atol=1e-9 * (1 + np.abs(c).sum() * h**degree))


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 7))
def test_max_abs_and_the_range_bound_the_closed_form_extrema_tightly(seed, degree):
    rng = np.random.default_rng(seed)
    b = rng.normal(size=(3, degree + 1))
    upper, lower = _core.certified_max_abs(b, np.zeros(3, dtype=int))
    # closed form: |p| is largest at an end or where p' = 0 (roots of the power form)
    truth = 0.0
    for row in b:
        power = np.array([sum(row[i] * math.comb(degree, i) * math.comb(degree - i, k - i)
                              * (-1) ** (k - i) for i in range(k + 1)) for k in range(degree + 1)])
        crit = [r.real for r in np.roots(P.polyder(power)[::-1]) if abs(r.imag) < 1e-9
                and 0 <= r.real <= 1] if degree > 1 else []
        truth = max(truth, *(abs(P.polyval(s, power)) for s in [0.0, 1.0, *crit]))
    assert upper[0] >= truth * (1 - 1e-12)
    assert upper[0] <= truth * (1 + TOL) + 1e-14
    assert lower[0] <= truth * (1 + 1e-12)
    # the range: dense samples lie within it, its ends within the tolerance of the span
    s = np.linspace(0, 1, 4001)
    values = np.concatenate([_core.bernstein_value(np.repeat(row[None], len(s), 0), s)
                             for row in b])
    lowest, highest = _core.certified_range(b, np.zeros(3, dtype=int))
    span = b.max() - b.min()
    assert lowest[0] <= values.min() and highest[0] >= values.max()
    ref_lo, ref_hi = bz.value_range(b, np.zeros(3, dtype=int), 1, rtol=1e-12)
    assert ref_lo[0] - TOL * span - 1e-14 <= lowest[0] <= ref_lo[0] + 1e-12 * span
    assert ref_hi[0] - 1e-12 * span <= highest[0] <= ref_hi[0] + TOL * span + 1e-14


def test_the_kernel_groups_pieces_and_checks_its_inputs():
    rng = np.random.default_rng(7)
    b = rng.normal(size=(500, 6))
    groups = rng.integers(0, 9, 500)
    upper, lower = _core.certified_max_abs(b, groups, 10)  # group 9 has no piece
    ref_up, ref_low = bz.max_abs(b, groups, 10, rtol=1e-12)
    assert np.all(upper >= ref_low) and np.all(upper <= ref_up * (1 + TOL) + 1e-14)
    assert upper[9] == lower[9] == 0.0
    each, _ = _core.certified_max_abs(b)  # no groups: one result per piece
    assert each.shape == (500,)
    np.testing.assert_array_equal([each[groups == g].max() for g in range(9)], upper[:9])
    lo, hi = _core.certified_range(b, groups, 10)
    assert lo[9] == math.inf and hi[9] == -math.inf
    for bad, match in ((dict(pieces=np.zeros((2, 9))), "pieces"),
                       (dict(pieces=[[0.0, np.nan]]), "pieces must be finite"),
                       (dict(pieces=np.zeros((2, 3)), groups=[0, -1]), "groups"),
                       (dict(pieces=np.zeros((2, 3)), groups=[0.0, 1.0]), "groups"),
                       (dict(pieces=np.zeros((2, 3)), groups=[0, 3], group_count=2), "groups")):
        with pytest.raises(tj.ArgumentError, match=match):
            _core.certified_max_abs(**bad)
    with pytest.raises(tj.ArgumentError, match="h"):
        _core.hermite_bernstein([0.0], [[1.0]], [[2.0]])
    with pytest.raises(tj.ArgumentError, match="start"):
        _core.hermite_bernstein([1.0], np.zeros((1, 5)), np.zeros((1, 5)))


def test_elevation_keeps_the_polynomial():
    rng = np.random.default_rng(3)
    b = rng.normal(size=(4, 6))
    s = rng.uniform(size=4)
    np.testing.assert_allclose(_core.bernstein_value(b, s), bz.value(b, s), atol=1e-14)
    assert np.allclose(_core.bernstein_value(executed._elevate(b, 7), s), bz.value(b, s), atol=1e-13)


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
        got = _core.bernstein_value(np.ascontiguousarray(b.reshape(-1, b.shape[-1])),
                                    np.repeat(s, n)).reshape(-1, n) \
            if b.shape[-1] else np.zeros_like(reference)
        assert np.allclose(got, reference, atol=1e-10), (mode, derivative)
        # the product's derivative of the pieces, against the controller's own formulas
        b = ctl.bernstein_derivative(b, h[i][:, None]) if b.shape[-1] > 1 else b[..., :0]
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
    cert = ctl.certify_controller(paper, interpolation="cubic", jmax=100.0)
    assert np.all(cert.acceleration_jump > 1e-3)
    assert any("acceleration jumps" in v for v in cert.violations)
    linear = ctl.certify_controller(paper, interpolation="linear")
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
        ctl.certify_controller(paper, interpolation="septic")


def test_servoj_stream_differences_stay_within_the_certified_maxima(paper):
    h = 0.008
    cert = servoj.servoj_certificate(paper, h)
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
        servoj.servoj_certificate(paper, 0.0)


def test_position_ranges_are_certified_against_dense_samples(paper):
    t = np.linspace(0, paper.duration, 200_001)
    q = paper.spline.evaluate(t, 0)
    lo, hi = ctl.position_range(paper)
    assert np.all(lo <= q.min(0)) and np.all(hi >= q.max(0))
    span = hi - lo
    assert np.all(lo >= q.min(0) - TOL * span - 1e-12) and np.all(hi <= q.max(0) + TOL * span + 1e-12)
    # the spline's own pieces (JointSpline.position_range) and the reference agree
    ref_lo, ref_hi = bz.value_range(
        executed._ours_bernstein(paper.spline, paper.times[:-1], paper.times[1:]).reshape(-1, 8),
        np.tile(np.arange(6), paper.spline.intervals), 6, rtol=1e-12)
    assert np.all(np.abs(lo - ref_lo) <= TOL * span + 1e-12)
    assert np.all(np.abs(hi - ref_hi) <= TOL * span + 1e-12)
    cert = ctl.certify_controller(paper)
    assert np.all(cert.position_range[:, 0] <= q.min(0) + 1e-5)
    assert np.all(cert.position_range[:, 1] >= hi - 1e-5)
    # a position limit inside the range names the joint and the excess
    upper = hi.copy()
    upper[2] = hi[2] - 0.01
    found = leaves(lo, hi, None, upper, ["a", "b", "elbow", "d", "e", "f"])
    assert found == [f"joint 3 (elbow) reaches {hi[2]:.6g} rad, 0.01 rad above its upper limit "
                     f"{upper[2]:.6g}"]
    cert = ctl.certify_controller(paper, upper=upper)
    assert not cert.within_limits and "joint 3 reaches" in cert.violations[0]
