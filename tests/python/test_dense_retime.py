"""Dense joint paths through timejerk.retime: from 120 intervals time alone runs the O(N)
lagrangian engine alone (from 48 beside SLSQP); its result is certified, dense sampling of the
trajectory (independent of the certificate) stays within the limits, and the duration converges
in the sampling."""

import numpy as np

import timejerk as tj
from timejerk import _core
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


def _duration_change(q_dense, q_sparse, **limits):
    dense = tj.retime(q_dense, a=1.0, b=0.0, knots="waypoints", **limits)
    sparse = tj.retime(q_sparse, a=1.0, b=0.0, knots="waypoints", **limits)
    assert dense.feasible and sparse.feasible
    return dense, abs(dense.total_time / sparse.total_time - 1.0)


def test_the_duration_converges_in_the_sampling_through_every_engine_choice():
    # One smooth motion sampled at 101 (SLSQP beside the lagrangian engine), 401 (the
    # lagrangian engine alone) and 1201 waypoints (from its coarse level of every 10th knot):
    # the same certified duration to 1 % (measured 0.39 % and 0.74 %).
    limits = dict(vmax=np.full(6, 1.0), amax=np.full(6, 2.0))
    mid, change = _duration_change(synthetic_waypoints(400, 6), synthetic_waypoints(100, 6),
                                   **limits)
    assert mid.sqp.algorithm == tj.SqpAlgorithm.lagrangian
    assert change < 0.01
    dense, change = _duration_change(synthetic_waypoints(1200, 6),
                                     synthetic_waypoints(100, 6), **limits)
    assert "coarser levels" in dense.sqp.message
    assert change < 0.01
    spline = dense.trajectory.spline  # the coarse start's plan, certified and sampled
    t = np.linspace(0.0, spline.duration, 400_001)
    assert (np.abs(spline.evaluate(t, 1)) <= limits["vmax"] * (1 + 1e-9)).all()
    assert (np.abs(spline.evaluate(t, 2)) <= limits["amax"] * (1 + 1e-9)).all()


def test_a_recorded_path_times_alike_with_auto_and_waypoint_knots():
    # A dense curved path (a corner at every waypoint): the auto layout's knots are its
    # waypoints, and from LAGRANGIAN_MIN_INTERVALS on both layouts go to the lagrangian engine,
    # whose forward-backward start does not depend on the layout's baseline times.
    q = synthetic_waypoints(199, 6)
    assert q.shape[0] - 1 >= _core.LAGRANGIAN_MIN_INTERVALS
    limits = dict(vmax=np.full(6, 1.0), amax=np.full(6, 2.0), a=1.0, b=0.0)
    auto = tj.retime(q, knots="auto", **limits)
    waypoints = tj.retime(q, knots="waypoints", **limits)
    assert auto.sqp.algorithm == waypoints.sqp.algorithm == tj.SqpAlgorithm.lagrangian
    assert auto.feasible and waypoints.feasible
    assert auto.trajectory.task.intervals == 199
    assert abs(auto.total_time / waypoints.total_time - 1.0) < 1e-9
    assert auto.trajectory.check(1000.0).max_joint_deviation <= 0.01


def test_between_the_thresholds_the_lagrangian_engine_alone_meets_slsqp():
    # Without torque limits time alone runs the lagrangian engine alone from
    # LAGRANGIAN_BESIDE_INTERVALS (= the automatic rule's LAGRANGIAN_TIME_ALONE_INTERVALS); it
    # ends within 0.5 % of SLSQP's optimum here, in a fraction of its time.
    q = synthetic_waypoints(60, 4)
    assert _core.LAGRANGIAN_BESIDE_INTERVALS <= 60 < _core.LAGRANGIAN_MIN_INTERVALS
    assert _core.LAGRANGIAN_BESIDE_INTERVALS == _core.LAGRANGIAN_TIME_ALONE_INTERVALS
    limits = dict(vmax=1.0, amax=2.0, a=1.0, b=0.0, knots="waypoints")
    default = tj.retime(q, **limits)
    lagrangian = tj.retime(q, sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.lagrangian), **limits)
    slsqp = tj.retime(q, sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.slsqp), **limits)
    assert default.feasible and default.sqp.algorithm is tj.SqpAlgorithm.lagrangian
    assert np.array_equal(default.dt, lagrangian.dt)
    assert default.total_time <= 1.005 * min(r.total_time for r in (default, slsqp) if r.feasible)
