"""A splice with no path (path_tolerance=None): from a running trajectory's moving state to one
target at rest, against Ruckig's time optimum (a peer library) and each joint's own 1-DoF
optimum (a lower bound no motion within the limits can beat)."""

import numpy as np
import pytest

import timejerk as tj
from timejerk import _core
from timejerk.endstate import state_at

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


def ruckig_duration(ruckig, q0, v0, a0, q1, limits=LIMITS):
    n = len(q0)
    otg, inp, out = ruckig.Ruckig(n), ruckig.InputParameter(n), ruckig.Trajectory(n)
    inp.current_position, inp.current_velocity = list(q0), list(v0)
    inp.current_acceleration, inp.target_position = list(a0), list(q1)
    inp.max_velocity = list(np.broadcast_to(limits["vmax"], n))
    inp.max_acceleration = list(np.broadcast_to(limits["amax"], n))
    inp.max_jerk = list(np.broadcast_to(limits["jmax"], n))
    otg.calculate(inp, out)
    return out.duration


def test_one_joint_profile_is_ruckigs_time_optimum():
    # 1000 states from which a stop is possible within the limits (v + a|a| / 2J within vmax),
    # random limits: the core's 1-DoF duration is Ruckig's to 1e-9
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(7)
    done = 0
    while done < 1000:
        v_max, a_max, j_max = rng.uniform(0.5, 3.0), rng.uniform(0.5, 5.0), rng.uniform(2.0, 50.0)
        v0, a0 = rng.uniform(-v_max, v_max), rng.uniform(-a_max, a_max)
        if abs(v0 + a0 * abs(a0) / (2 * j_max)) > v_max:
            continue
        p1 = rng.uniform(-2.0, 2.0) * rng.choice([1e-3, 0.1, 1.0])
        T = _core.time_optimal_duration(0.0, v0, a0, p1, v_max, a_max, j_max)
        ref = ruckig_duration(ruckig, [0.0], [v0], [a0], [p1],
                              dict(vmax=v_max, amax=a_max, jmax=j_max))
        assert T == pytest.approx(ref, rel=1e-9, abs=1e-12), (v0, a0, p1, v_max, a_max, j_max)
        done += 1


def _cases(count, n=3, seed=11):
    """count running states (10 per running plan, at uniform random times) and targets."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        old = tj.retime(np.cumsum(rng.uniform(-0.4, 0.4, (4, n)), axis=0), **LIMITS,
                        knots="waypoints")
        for _ in range(10):
            at = rng.uniform(0.05, 0.95) * old.trajectory.duration
            state = state_at(old.trajectory, at)
            out.append((old, at, state, state[0] + rng.uniform(-1.5, 1.5, n)))
    return out[:count]


def test_free_splice_is_certified_and_within_one_percent_of_ruckig_on_200_cases():
    ruckig = pytest.importorskip("ruckig")
    n = 3
    ratios, full = [], 0
    for old, at, state, q1 in _cases(200, n):
        joined = tj.splice(old, at=at, path=q1, path_tolerance=None, a=1.0, b=0.0)
        new = joined.results[-1]
        assert joined.within_limits and new.feasible
        # the junction: q .. q^(6) of the new part equal the running state there (the free
        # motion starts from the full state; its spline's first segment in Taylor form)
        spline = new.trajectory.spline
        start = np.array([spline.evaluate([0.0], d)[0] for d in range(7)])
        running = np.array([old.trajectory.spline.evaluate([at], d)[0] for d in range(7)])
        np.testing.assert_allclose(start[:4], state, rtol=0, atol=1e-9)
        if new.trajectory.task.start_higher is not None:
            full += 1
            for d in range(7):
                scale = max(1.0, np.max(np.abs(old.trajectory.spline.evaluate(
                    np.linspace(0, old.trajectory.duration, 501), d))))
                np.testing.assert_allclose(start[d], running[d], rtol=0, atol=1e-9 * scale)
        end = np.array([spline.evaluate([new.total_time], d)[0] for d in range(4)])
        np.testing.assert_allclose(end, np.vstack([q1, np.zeros((3, n))]), rtol=0, atol=1e-9)
        T = ruckig_duration(ruckig, state[0], state[1], state[2], q1)
        own = max(ruckig_duration(ruckig, state[0][[j]], state[1][[j]], state[2][[j]], q1[[j]])
                  for j in range(n))
        assert new.total_time >= own * (1 - 1e-9)  # no joint faster than its own optimum
        ratios.append(new.total_time / T)
    assert full >= 190  # (measured: 200 of 200 from the full state)
    ratios = np.array(ratios)
    # within 1 % on every case, though the spline's jerk is continuous and starts at the
    # running jerk, where Ruckig's jumps (measured: median 1.0032, the largest 1.0075)
    assert ratios.max() <= 1.01, (ratios.max(), int(np.argmax(ratios)))


def test_free_motion_keeps_the_limits_and_starts_at_the_state_at_degree_5():
    old = tj.retime(np.array([[0.0, 0.0], [0.4, -0.3], [0.9, 0.2]]), **LIMITS, degree=5,
                    knots="waypoints")
    at = 0.4 * old.trajectory.duration
    state = state_at(old.trajectory, at)
    joined = tj.splice(old, at=at, path=[1.5, -1.0], path_tolerance=None, a=1.0, b=0.0)
    new = joined.results[-1]
    assert joined.within_limits and new.feasible
    spline = new.trajectory.spline
    start = np.array([spline.evaluate([0.0], d)[0] for d in range(3)])
    np.testing.assert_allclose(start, state[:3], rtol=0, atol=1e-9)
    own = max(_core.time_optimal_duration(state[0, j], state[1, j], state[2, j],
                                          [1.5, -1.0][j], 1.0, 2.0, 10.0) for j in range(2))
    assert own <= new.total_time <= 1.01 * own


def test_free_motion_is_deterministic_and_refuses_malformed_input():
    state = np.array([[0.0, 0.1], [0.3, -0.2], [0.5, 0.1], [1.0, -2.0]])
    a = _core.free_motion(state, [1.0, -1.0], 1.0, 2.0, 10.0, 7)
    b = _core.free_motion(state, [1.0, -1.0], 1.0, 2.0, 10.0, 7)
    assert np.array_equal(a.knots, b.knots) and np.array_equal(a.times, b.times)
    assert a.duration == pytest.approx(a.joint_durations.max(), rel=0.01)
    with pytest.raises(ValueError, match="amax"):
        _core.free_motion(state, [1.0, -1.0], 1.0, [2.0, -1.0], 10.0, 7)
    with pytest.raises(ValueError, match="state"):
        _core.free_motion(state[:3], [1.0, -1.0], 1.0, 2.0, 10.0, 7)
    with pytest.raises(ValueError, match=r"state.*4\.\.7"):
        _core.free_motion(np.vstack([state, np.zeros((4, 2))]), [1.0, -1.0], 1.0, 2.0, 10.0, 7)
    # rows q^(4..6) of zeros are the four-row state
    c = _core.free_motion(np.vstack([state, np.zeros((3, 2))]), [1.0, -1.0], 1.0, 2.0, 10.0, 7)
    assert np.array_equal(a.knots, c.knots) and np.array_equal(a.times, c.times)
    with pytest.raises(ValueError, match="degree"):
        _core.free_motion(state, [1.0, -1.0], 1.0, 2.0, 10.0, 6)


def test_free_splice_takes_one_target_only_its_last_row():
    old = tj.retime(np.array([[0.0, 0.0], [0.3, -0.2], [0.6, 0.1]]), **LIMITS,
                    knots="waypoints")
    at = 0.5 * old.trajectory.duration
    target = np.array([0.8, -0.5])
    a = tj.splice(old, at=at, path=target, path_tolerance=None, a=1.0, b=0.0)
    b = tj.splice(old, at=at, path=np.array([[5.0, 5.0], target]), path_tolerance=None,
                  a=1.0, b=0.0)
    assert a.results[-1].total_time == b.results[-1].total_time


def test_the_free_motion_from_the_full_state_is_what_a_full_state_spline_follows():
    # from q..q^(6) the core smooths the profile continued by a pre-start polynomial whose
    # convolution is the running Taylor polynomial of degree 6: the spline that starts with
    # that state (its knots 1..3 free) puts its free knots where the smoothed motion is, to
    # within ~2x the 4th order's share q^(4) t^4 / 24 of them (on [0, w] the smoothed motion
    # is of degree up to 10, the spline of degree 7; measured 1.97). From q..q''' only (q^(4..6)
    # taken as 0 by the motion) they are 44x that share apart.
    rng = np.random.default_rng(3)
    worst = {4: 0.0, 7: 0.0}
    for _ in range(30):
        s = np.zeros((7, 3))
        s[0], s[1] = rng.uniform(-1, 1, 3), rng.uniform(-0.5, 0.5, 3)
        s[2], s[3], s[4:] = rng.uniform(-1, 1, 3), rng.uniform(-5, 5, 3), rng.uniform(-20, 20, (3, 3))
        target = s[0] + rng.uniform(-1.5, 1.5, 3)
        for rows in worst:
            motion = _core.free_motion(s[:rows], target, 1.0, 2.0, 10.0, 7)
            knots, times = np.asarray(motion.knots), np.asarray(motion.times)
            spline = _core.JointSpline(knots, np.diff(times), 7, start_state=s[1:4],
                                       start_higher=s[4:7])
            share = np.abs(s[4]) * times[1:4, None] ** 4 / 24
            gap = np.abs(np.asarray(spline.waypoints)[1:4] - knots[1:4]) / share
            worst[rows] = max(worst[rows], float(gap.max()))
    assert worst[7] <= 4.0 and worst[4] >= 20.0, worst
