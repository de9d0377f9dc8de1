"""Seeded random moving states: splices from states sampled on running plans succeed and are
certified; unreachable states get BoundaryStateError; no splice beats Ruckig's time optimum
from the same state (which would mean a broken limit)."""

import numpy as np
import pytest

import timejerk as tj
from timejerk.endstate import state_at

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


def _walk(rng, M, n, start):
    q = np.cumsum(rng.uniform(-0.2, 0.2, (M, n)), axis=0)
    return q - q[0] + start


def test_a_thousand_random_moving_states_splice_and_certify():
    rng = np.random.default_rng(18)
    olds = [tj.retime(_walk(rng, 6, 3, np.zeros(3)), **LIMITS, knots="waypoints")
            for _ in range(10)]
    failed = []
    for k in range(1000):
        old = olds[k % len(olds)]
        at = rng.uniform(0.0, 1.0) * old.trajectory.duration
        state = state_at(old.trajectory, at)
        joined = tj.splice(old, at=at, path=_walk(rng, 5, 3, state[0]))
        new = joined.results[-1].trajectory
        gap = np.abs(state_at(new, 0.0) - state).max()
        if not (joined.within_limits and gap <= 1e-9 * (1 + np.abs(state).max())):
            failed.append((k, at, gap))
    assert not failed, failed[:5]


def test_two_hundred_unreachable_states_are_refused():
    rng = np.random.default_rng(19)
    for k in range(200):
        v = np.zeros(3)
        j = int(rng.integers(3))
        if k % 2 == 0:  # above vmax
            v[j] = rng.choice([-1.0, 1.0]) * rng.uniform(1.0 + 1e-6, 3.0)
            q, kwargs = np.cumsum(rng.uniform(-0.3, 0.3, (4, 3)), axis=0), {"knots": "waypoints"}
        else:  # toward a reversal closer than half the braking distance v^2 / (2 amax)
            speed = rng.uniform(0.5, 0.99)
            q = np.zeros((3, 3))
            q[1, j] = rng.uniform(0.001, 0.5 * speed**2 / (2 * LIMITS["amax"]))
            v[j] = speed
            kwargs = {"knots": "auto", "path_tolerance": 0.0}
        with pytest.raises(tj.BoundaryStateError) as info:
            tj.retime(q, **LIMITS, start_velocity=v, **kwargs)
        e = info.value
        assert e.end == "start" and e.excess > 0
        if k % 2 == 0:
            assert (e.joint, e.quantity) == (j, "velocity")
            assert e.excess == pytest.approx(abs(v[j]) - 1.0)


def test_no_splice_beats_ruckigs_time_optimum_from_the_same_state():
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(20)
    n = 3
    for _ in range(200):
        v0, a0 = rng.uniform(-0.6, 0.6, n), rng.uniform(-1.0, 1.0, n)
        q1 = rng.uniform(-1.5, 1.5, n)
        otg, inp, out = ruckig.Ruckig(n), ruckig.InputParameter(n), ruckig.Trajectory(n)
        inp.current_position, inp.current_velocity = [0.0] * n, list(v0)
        inp.current_acceleration, inp.target_position = list(a0), list(q1)
        inp.max_velocity, inp.max_acceleration = [1.0] * n, [2.0] * n
        inp.max_jerk = [10.0] * n
        otg.calculate(inp, out)
        r = tj.retime(np.linspace(np.zeros(n), q1, 4), **LIMITS, a=1.0, b=0.0,
                      knots="waypoints", start_velocity=v0, start_acceleration=a0)
        assert r.feasible
        assert r.total_time >= out.duration * (1 - 1e-6)
