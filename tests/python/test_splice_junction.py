"""The full start state (Task.start_higher, SplineBoundary::start_higher): a spline of degree
k = 2m+1 that starts with q, q', ..., q^(k-1) given and stays C^(k-1), its knots 1..m free
knots; the gradient of its objective against central differences; and the C^(k-1) junction of
splices onto joint paths, Cartesian tasks and free motions (seeded random running states).

The junction is measured as |new^(r)(0) - old^(r)(at)| against the quantity's scale, the
running plan's largest |q^(r)| (sampled at 2001 points), for every r < k, to 1e-9 in every
order: the new spline's first segment is held in Taylor form at the junction (its derivatives'
coefficients formed from the start state, not as differences of the position's, which keep
only ~eps |dq| r! / h^r of q^(r) over a short first interval)."""

import numpy as np
import pytest

import timejerk as tj
from timejerk import _core
from timejerk.endstate import state_at

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


def _random_spline(rng, k, placeholder=0.0):
    m = (k - 1) // 2
    N, n = int(rng.integers(m + 1, 12)), 3
    W = np.cumsum(rng.normal(size=(N + 1, n)), axis=0)
    dt = rng.uniform(0.2, 2.0, N)
    start = np.zeros((3, n))
    start[:m] = rng.normal(size=(m, n))
    higher = rng.normal(size=(m, n)) * 3
    W[1:m + 1] += placeholder  # the free knots' rows are only a first guess
    return W, dt, start, higher


# Worst relative errors per order r (to the spline's largest |q^(r)|): the start state to 1e-9
# in every order (measured at k = 7: 1.1e-10, 2.1e-10, 2.7e-10 for q^(4..6)); the continuity at
# every interior knot, free or not, to what the spline's pieces keep there (measured 4.7e-10
# and 7.6e-9 for q^(5), q^(6), as at the knots of a rest-to-rest spline).
KNOT_BOUNDS = {3: [1e-9] * 3, 5: [1e-9] * 5, 7: [1e-9] * 5 + [1e-8, 1e-7]}


@pytest.mark.parametrize("k", [3, 5, 7])
def test_the_spline_starts_with_every_derivative_and_stays_c_k_minus_1(k):
    rng = np.random.default_rng(100 + k)
    m = (k - 1) // 2
    start_err, joint_err = np.zeros(k), np.zeros(k)
    for _ in range(200):
        W, dt, start, higher = _random_spline(rng, k)
        sp = _core.JointSpline(W, dt, k, start_state=start, start_higher=higher)
        t = np.asarray(sp.times)
        grid = np.linspace(0, t[-1], 501)
        want = np.vstack([W[0], start[:m], higher])
        for r in range(2 * m + 1):
            scale = max(np.max(np.abs(sp.evaluate(grid, r))), 1.0)
            got = sp.evaluate([0.0], r)[0]
            start_err[r] = max(start_err[r], np.max(np.abs(got - want[r])) / scale)
            # C^(k-1) at every interior knot, the free ones too: the left segment just before
            # the knot (less its slope over 1e-10 s: the next derivative times 1e-10)
            upper = np.max(np.abs(sp.evaluate(grid, r + 1)))
            gap = np.abs(sp.evaluate(t[1:-1] - 1e-10, r) - sp.evaluate(t[1:-1], r))
            joint_err[r] = max(joint_err[r], max(np.max(gap) - 2e-10 * upper, 0.0) / scale)
        # the knots after the free ones are interpolated; the free ones are not the guess
        np.testing.assert_allclose(sp.evaluate(t[m + 1:], 0), W[m + 1:], rtol=0, atol=1e-12)
        np.testing.assert_allclose(np.asarray(sp.waypoints)[m + 1:], W[m + 1:], rtol=0, atol=0)
        np.testing.assert_allclose(sp.evaluate(t[1:m + 1], 0), np.asarray(sp.waypoints)[1:m + 1],
                                   rtol=0, atol=1e-12)
    print(f"k = {k}: start", " ".join(f"{e:.1e}" for e in start_err),
          "| knots", " ".join(f"{e:.1e}" for e in joint_err))
    assert np.all(start_err <= 1e-9) and np.all(joint_err <= KNOT_BOUNDS[k])


@pytest.mark.parametrize("k", [3, 5, 7])
def test_the_free_knots_do_not_depend_on_their_first_guess(k):
    rng = np.random.default_rng(200 + k)
    for _ in range(50):
        state = rng.bit_generator.state
        W, dt, start, higher = _random_spline(rng, k)
        rng.bit_generator.state = state
        W2, _, _, _ = _random_spline(rng, k, placeholder=0.3)
        a = _core.JointSpline(W, dt, k, start_state=start, start_higher=higher)
        b = _core.JointSpline(W2, dt, k, start_state=start, start_higher=higher)
        t = np.linspace(0, a.duration, 301)
        for r in range(4):
            scale = max(np.max(np.abs(a.evaluate(t, r))), 1.0)
            assert np.max(np.abs(a.evaluate(t, r) - b.evaluate(t, r))) <= 1e-9 * scale


@pytest.mark.parametrize("k", [3, 5, 7])
def test_the_gradient_with_free_knots_matches_central_differences(k):
    rng = np.random.default_rng(300 + k)
    m = (k - 1) // 2
    worst = 0.0
    for _ in range(25):
        N, n = int(rng.integers(m + 1, 9)), 2
        W = np.cumsum(rng.normal(size=(N + 1, n)), axis=0)
        dt = rng.uniform(0.5, 2.0, N)
        start = np.zeros((3, n))
        start[:m] = rng.normal(size=(m, n))
        obj = _core.TimeJerkObjective(W, 1.0, 1.0, 1.0, 0.9, 0.1, k, start_state=start,
                                      start_higher=rng.normal(size=(m, n)))
        e = obj.evaluate(dt, True)
        names = ("max_velocity", "max_acceleration", "max_jerk")
        fd, fdm = np.zeros(N), [np.zeros((n, N)) for _ in names]
        for i in range(N):
            h = 1e-5 * dt[i]
            a, b = dt.copy(), dt.copy()
            a[i] += h
            b[i] -= h
            ea, eb = obj.evaluate(a), obj.evaluate(b)
            fd[i] = (ea.fitness - eb.fitness) / (2 * h)
            for q, name in enumerate(names):
                fdm[q][:, i] = (np.asarray(getattr(ea, name)) - np.asarray(getattr(eb, name))) / (2 * h)
        err = np.max(np.abs(np.asarray(e.fitness_gradient) - fd)) / (1 + np.max(np.abs(fd)))
        worst = max(worst, err)
        grads = (e.max_velocity_gradient, e.max_acceleration_gradient, e.max_jerk_gradient)
        # (the maxima are certified bounds, within 1e-6 of the true peak: their differences
        # follow the peak's slope to ~1e-5, which the gradient gives exactly)
        for g, f in zip(grads, fdm):
            assert np.max(np.abs(np.asarray(g) - f)) <= 1e-4 * (1 + np.max(np.abs(f)))
    assert worst <= 1e-6


def test_malformed_start_higher_is_a_value_error_naming_it():
    W = np.cumsum(np.ones((6, 2)), axis=0)
    with pytest.raises(ValueError, match="start_higher"):
        _core.JointSpline(W, np.ones(5), 7, start_higher=np.zeros((2, 2)))
    with pytest.raises(ValueError, match="start_higher"):
        _core.JointSpline(W, np.ones(5), 7, start_higher=np.full((3, 2), np.nan))
    with pytest.raises(ValueError, match="start_higher.*4 intervals"):
        _core.JointSpline(W[:4], np.ones(3), 7, start_higher=np.zeros((3, 2)))


def _scale(trajectory, r):
    t = np.linspace(0.0, trajectory.duration, 2001)
    return 1.0 if r == 0 else float(np.max(np.abs(trajectory.spline.evaluate(t, r))))


def _junction(joined):
    """(k,) the relative junction error of each order r < k."""
    old, new = joined.parts[0].trajectory, joined.parts[1].trajectory
    at = joined.parts[0].stop
    out = []
    for r in range(old.task.degree):
        gap = old.spline.evaluate([at], r)[0] - new.spline.evaluate([0.0], r)[0]
        out.append(np.max(np.abs(gap)) / _scale(old, r))
    return np.array(out)


def _running(rng, degree, n=3):
    old = tj.retime(np.cumsum(rng.uniform(-0.4, 0.4, (4, n)), axis=0), **LIMITS, degree=degree,
                    knots="waypoints")
    return old, rng.uniform(0.05, 0.95) * old.trajectory.duration


# The junction to 1e-9 of each order's scale in every order r < k (measured: 0, the new
# spline reproduces the running state bit for bit; before the Taylor form, q^(5) and q^(6) at
# degree 7 kept 1.5e-8 and 9.2e-7 on path splices, up to 5.3e-4 on Cartesian ones).
JUNCTION = 1e-9


@pytest.mark.parametrize("degree", [5, 7])
def test_a_path_splice_is_c_k_minus_1_at_the_junction(degree):
    rng = np.random.default_rng(400 + degree)
    worst = np.zeros(degree)
    for _ in range(150):
        old, at = _running(rng, degree)
        q = state_at(old.trajectory, at)[0] + np.cumsum(rng.uniform(-0.3, 0.3, (3, 3)), axis=0)
        joined = tj.splice(old, at=at, path=q)
        assert joined.within_limits
        new = joined.results[-1].trajectory
        assert new.task.start_higher is not None
        # the path's waypoints after the free knots are interpolated
        np.testing.assert_allclose(new.spline.evaluate(np.asarray(new.spline.times)[-3:], 0), q,
                                   rtol=0, atol=1e-9)
        worst = np.maximum(worst, _junction(joined))
    print(f"degree {degree} path splices, worst relative junction per order:",
          " ".join(f"{w:.1e}" for w in worst))
    assert np.all(worst <= JUNCTION), worst


@pytest.mark.parametrize("degree", [5, 7])
def test_a_splice_onto_the_running_path_is_the_running_plan(degree):
    # the running plan cut at `at` is one polynomial across the junction: with the full state
    # and its own timing the new spline is that plan (no derivative jumps at all)
    rng = np.random.default_rng(500 + degree)
    worst = np.zeros(degree)
    for _ in range(60):
        old, at = _running(rng, degree)
        times = np.asarray(old.trajectory.spline.times)
        i = int(np.searchsorted(times, at, side="right"))
        joined = tj.splice(old, at=at, path=np.asarray(old.trajectory.waypoints)[i:])
        assert joined.within_limits
        if joined.results[-1].method != "uniform":
            worst = np.maximum(worst, _junction(joined))
            continue  # (the running timing was not kept: optimised from it)
        t = np.linspace(at, old.trajectory.duration, 50)
        for r in range(4):
            np.testing.assert_allclose(joined.evaluate(t, r), old.trajectory.spline.evaluate(t, r),
                                       rtol=0, atol=1e-7 * _scale(old.trajectory, r))
        worst = np.maximum(worst, _junction(joined))
    print(f"degree {degree} own-path splices, worst relative junction per order:",
          " ".join(f"{w:.1e}" for w in worst))
    assert np.all(worst <= JUNCTION), worst


SEED = np.array([2.02, -0.85, 1.62, 0.81, 1.57, 0.45])


@pytest.mark.parametrize("degree", [5, 7])
def test_a_cartesian_splice_is_c_k_minus_1_at_the_junction(degree):
    robot = tj.Robot.ur10()
    T0 = np.asarray(robot.fk(SEED))
    p, R = T0[:3, 3], T0[:3, :3]
    old = tj.optimize(tj.Task(robot, tj.Path([tj.Line(p, p + [0.0, 0.15, 0.0], R, R)]), SEED,
                              intervals=20, duration=3.0, vmax=3.0, amax=10.0, degree=degree),
                      "sqp")
    rng = np.random.default_rng(700 + degree)
    worst = np.zeros(degree)
    for _ in range(12):
        at = rng.uniform(0.2, 0.8) * old.total_time
        state = state_at(old.trajectory, at)
        T = np.asarray(robot.fk(state[0]))
        line = tj.Line(T[:3, 3], T[:3, 3] + [0.0, rng.uniform(0.05, 0.2), 0.0], T[:3, :3],
                       T[:3, :3])
        task = tj.Task(robot, tj.Path([line]), state[0], intervals=int(rng.integers(8, 30)),
                       duration=2.0, vmax=3.0, amax=10.0, degree=degree)
        joined = tj.splice(old, at=at, task=task)
        assert joined.within_limits
        assert joined.results[-1].trajectory.task.start_higher is not None
        worst = np.maximum(worst, _junction(joined))
    print(f"degree {degree} Cartesian splices, worst relative junction per order:",
          " ".join(f"{w:.1e}" for w in worst))
    assert np.all(worst <= JUNCTION), worst


@pytest.mark.parametrize("degree", [5, 7])
def test_a_joint_space_task_splice_is_c_k_minus_1_and_keeps_the_users_waypoints(degree):
    # a task= splice with a joint-space task: m knots are inserted into its first interval
    # (Task.with_start_knots), so that its rows stay the user's waypoints
    rng = np.random.default_rng(800 + degree)
    m = (degree - 1) // 2
    worst, full = np.zeros(degree), 0
    for _ in range(40):
        old, at = _running(rng, degree)
        q = state_at(old.trajectory, at)[0] + np.cumsum(rng.uniform(-0.3, 0.3, (4, 3)), axis=0)
        q[0] = state_at(old.trajectory, at)[0]
        task = tj.Task.from_joint_path(q, **LIMITS, degree=degree)
        joined = tj.splice(old, at=at, task=task)
        assert joined.within_limits
        new = joined.results[-1].trajectory
        if new.task.start_higher is None:
            # (no plan within the limits starts with the full state: C^m, q..q^(m) exact)
            assert np.all(_junction(joined)[:m + 1] <= JUNCTION)
            continue
        full += 1
        assert new.task.waypoints.shape[0] == len(q) + m
        np.testing.assert_array_equal(new.task.waypoint_indices,
                                      np.r_[0, np.arange(m + 1, len(q) + m)])
        times = np.asarray(new.spline.times)
        np.testing.assert_allclose(new.spline.evaluate(times[m + 1:], 0), q[1:], rtol=0,
                                   atol=1e-9)
        worst = np.maximum(worst, _junction(joined))
    print(f"degree {degree} joint-space task splices: {full}/40 from the full state, worst "
          "relative junction per order:", " ".join(f"{w:.1e}" for w in worst))
    assert full >= 36
    assert np.all(worst <= JUNCTION), worst


def test_with_start_knots_inserts_knots_into_the_first_interval_only():
    q = np.array([[0.0, 0.0], [0.4, -0.2], [0.9, 0.3]])
    task = tj.Task.from_joint_path(q, times=[0.0, 1.0, 3.0], **LIMITS)
    more = task.with_start_knots([0.5, 0.75])
    np.testing.assert_allclose(more.waypoints, [[0, 0], [0.2, -0.1], [0.3, -0.15], [0.4, -0.2],
                                                [0.9, 0.3]], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(more.waypoint_indices, [0, 3, 4])
    assert more.intervals == 4
    assert task.with_start_knots([]).intervals == 2
    with pytest.raises(ValueError, match="fractions"):
        task.with_start_knots([0.5, 0.4])
    with pytest.raises(ValueError, match="fractions"):
        task.with_start_knots([1.0])
    with pytest.raises(ValueError, match="fractions"):
        tj.Task.from_joint_path(q, knots="auto", **LIMITS).with_start_knots([0.5])


@pytest.mark.parametrize("degree", [5, 7])
def test_a_free_splice_is_c_k_minus_1_at_the_junction(degree):
    # path_tolerance=None: the core's free motion smoothed from the full running state, so its
    # spline starts with q..q^(k-1) too (its first knots ~1 ms apart)
    rng = np.random.default_rng(900 + degree)
    m = (degree - 1) // 2
    worst, full, count = np.zeros(degree), 0, 60
    for _ in range(count):
        old, at = _running(rng, degree)
        target = state_at(old.trajectory, at)[0] + rng.uniform(-1.5, 1.5, 3)
        joined = tj.splice(old, at=at, path=target, path_tolerance=None, a=1.0, b=0.0)
        assert joined.within_limits
        new = joined.results[-1].trajectory
        gaps = _junction(joined)
        if new.task.start_higher is None:
            assert np.all(gaps[:m + 1] <= JUNCTION)
            continue
        full += 1
        worst = np.maximum(worst, gaps)
    print(f"degree {degree} free splices: {full}/{count} from the full state, worst relative "
          "junction per order:", " ".join(f"{w:.1e}" for w in worst))
    assert full >= 0.9 * count
    assert np.all(worst <= JUNCTION), worst
