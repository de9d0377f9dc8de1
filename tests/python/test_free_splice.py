"""A splice with no path (path_tolerance=None): from a running trajectory's moving state to one
target at rest, against Ruckig's time optimum (a peer library) and each joint's own 1-DoF
optimum (a lower bound no motion within the limits can beat)."""

import numpy as np
import pytest

import timejerk as tj
from timejerk.endstate import state_at

LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


def ruckig_duration(ruckig, q0, v0, a0, q1):
    n = len(q0)
    otg, inp, out = ruckig.Ruckig(n), ruckig.InputParameter(n), ruckig.Trajectory(n)
    inp.current_position, inp.current_velocity = list(q0), list(v0)
    inp.current_acceleration, inp.target_position = list(a0), list(q1)
    inp.max_velocity, inp.max_acceleration = [LIMITS["vmax"]] * n, [LIMITS["amax"]] * n
    inp.max_jerk = [LIMITS["jmax"]] * n
    otg.calculate(inp, out)
    return out.duration


@pytest.mark.parametrize("seed", range(4))
def test_free_splice_is_certified_and_near_ruckigs_optimum(seed):
    ruckig = pytest.importorskip("ruckig")
    rng = np.random.default_rng(seed)
    n = 3
    old = tj.retime(np.cumsum(rng.uniform(-0.4, 0.4, (4, n)), axis=0), **LIMITS,
                    knots="waypoints")
    at = rng.uniform(0.2, 0.8) * old.trajectory.duration
    state = state_at(old.trajectory, at)
    q1 = state[0] + rng.uniform(-1.5, 1.5, n)
    joined = tj.splice(old, at=at, path=q1, path_tolerance=None, a=1.0, b=0.0)
    new = joined.results[-1]
    assert joined.within_limits and new.feasible
    # the junction: q, q', q'', q''' of the new part equal the running state there
    start = np.array([new.trajectory.spline.evaluate([0.0], d)[0] for d in range(4)])
    np.testing.assert_allclose(start, state, rtol=0, atol=1e-9)
    end = np.array([new.trajectory.spline.evaluate([new.total_time], d)[0] for d in range(4)])
    np.testing.assert_allclose(end, np.vstack([q1, np.zeros((3, n))]), rtol=0, atol=1e-9)
    T = ruckig_duration(ruckig, state[0], state[1], state[2], q1)
    own = max(ruckig_duration(ruckig, state[0][[j]], state[1][[j]], state[2][[j]], q1[[j]])
              for j in range(n))
    assert new.total_time >= own * (1 - 1e-9)  # no joint faster than its own optimum
    # within 1 % though the spline's jerk is continuous and starts at the running jerk, where
    # Ruckig's jumps
    assert new.total_time <= 1.01 * T


def test_free_splice_takes_one_target_only_its_last_row():
    old = tj.retime(np.array([[0.0, 0.0], [0.3, -0.2], [0.6, 0.1]]), **LIMITS,
                    knots="waypoints")
    at = 0.5 * old.trajectory.duration
    target = np.array([0.8, -0.5])
    a = tj.splice(old, at=at, path=target, path_tolerance=None, a=1.0, b=0.0)
    b = tj.splice(old, at=at, path=np.array([[5.0, 5.0], target]), path_tolerance=None,
                  a=1.0, b=0.0)
    assert a.results[-1].total_time == b.results[-1].total_time
