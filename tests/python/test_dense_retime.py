"""Dense joint paths through timejerk.retime: above 300 intervals time alone runs the O(N)
lagrangian engine; its result is certified, and dense sampling of the trajectory (independent
of the certificate) stays within the limits."""

import numpy as np

import timejerk as tj
from reference import synthetic_waypoints


def test_a_dense_path_is_retimed_by_the_lagrangian_engine_within_its_limits():
    q = synthetic_waypoints(400, 6)
    vmax, amax = np.full(6, 1.0), np.full(6, 2.0)
    result = tj.retime(q, vmax=vmax, amax=amax, a=1.0, b=0.0)
    assert result.sqp.algorithm == tj.SqpAlgorithm.lagrangian
    assert result.feasible
    spline = result.trajectory.spline
    t = np.linspace(0.0, spline.duration, 200_001)
    assert (np.abs(spline.evaluate(t, 1)) <= vmax * (1 + 1e-9)).all()
    assert (np.abs(spline.evaluate(t, 2)) <= amax * (1 + 1e-9)).all()
    # The certified maxima bound the samples and bind: time alone pushes a limit to 1.
    ratio = max((result.evaluation.max_velocity / vmax).max(),
                (result.evaluation.max_acceleration / amax).max())
    assert 0.999 <= ratio <= 1.0
    # Every waypoint is passed at its knot.
    knots = np.concatenate([[0.0], np.cumsum(result.dt)])
    assert np.abs(spline.evaluate(knots, 0) - q).max() < 1e-9


def test_the_lagrangian_engine_is_deterministic_through_retime():
    q = synthetic_waypoints(350, 3)
    a = tj.retime(q, vmax=1.0, amax=2.0, jmax=20.0, a=1.0, b=0.0)
    b = tj.retime(q, vmax=1.0, amax=2.0, jmax=20.0, a=1.0, b=0.0)
    assert np.array_equal(a.dt, b.dt)
    assert a.feasible and a.evaluation.max_jerk.max() <= 20.0
