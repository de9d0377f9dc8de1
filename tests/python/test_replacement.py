"""The JointTrajectory that replaces a running goal with a spliced plan, and the certificate of
what joint_trajectory_controller executes across it: checked against the controller's own
evaluation (jtc_sample, transcribed from trajectory.cpp) and against our trajectories."""

import numpy as np
import pytest
import yaml

import timejerk as tj
from timejerk.certify import controller as ctl
from timejerk.certify.replacement import certify_replacement, replacement_knots
from timejerk.endstate import state_at
from timejerk.io.replacement import export_replacement_yaml, replacement_message

PATH = np.array([[0.0, 0.0, 0.0], [0.4, -0.2, 0.3], [0.9, 0.1, 0.5], [1.2, 0.5, 0.4],
                 [1.0, 0.9, 0.1]])
LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


@pytest.fixture(scope="module")
def spliced():
    old = tj.retime(PATH, **LIMITS)
    at = 0.4 * old.trajectory.duration
    q = state_at(old.trajectory, at)[0]
    return tj.splice(old, at=at, path=q + np.array([[0.3, 0.5, -0.4], [-0.2, 0.9, -0.6]]))


def test_message_is_stamped_at_the_splice_and_starts_in_the_spliced_state(spliced, tmp_path):
    start_ns = 1_700_000_000_123_456_789
    msg, cert = replacement_message(spliced, start_ns)
    at_ns = int(round(spliced.junctions[0] * 1e9))
    stamp = msg["header"]["stamp"]
    assert stamp["sec"] * 10**9 + stamp["nanosec"] == start_ns + at_ns
    first = msg["points"][0]
    assert first["time_from_start"] == {"sec": 0, "nanosec": 0}
    state = state_at(spliced.results[0].trajectory, spliced.junctions[0])
    np.testing.assert_allclose(first["positions"], state[0], atol=1e-12)
    np.testing.assert_allclose(first["velocities"], state[1], atol=1e-9)
    np.testing.assert_allclose(first["accelerations"], state[2], atol=1e-9)
    assert cert.within_limits, cert.violations
    path = tmp_path / "replace.yaml"
    export_replacement_yaml(spliced, path, start_ns)
    assert yaml.safe_load(path.read_text()) == yaml.safe_load(yaml.safe_dump(msg))


def test_executed_sequence_is_old_knots_then_new_ones_and_matches_the_controller(spliced):
    old, new = spliced.results
    at = spliced.junctions[0]
    old_knots = ctl.controller_knots(old.trajectory).knots
    new_knots = ctl.controller_knots(new.trajectory).knots
    at_ns = int(round(at * 1e9))
    knots = replacement_knots(old_knots, at_ns, new_knots)
    assert np.all(np.diff(knots.t_ns) > 0)
    kept = old_knots.t_ns[old_knots.t_ns < at_ns]
    np.testing.assert_array_equal(knots.t_ns[:len(kept)], kept)
    np.testing.assert_array_equal(knots.t_ns[len(kept):], at_ns + new_knots.t_ns)
    # before the last old knot preceding the splice, the controller plays the old goal as before
    t = np.linspace(0, kept[-1] * 1e-9, 200)
    for a, b in zip(ctl.jtc_sample(knots, t), ctl.jtc_sample(old_knots, t)):
        np.testing.assert_allclose(a, b, atol=1e-12)
    # after the splice it plays the new goal, shifted
    t = at + np.linspace(0, new.trajectory.duration, 200)
    for a, b in zip(ctl.jtc_sample(knots, t), ctl.jtc_sample(new_knots, t - at_ns * 1e-9)):
        np.testing.assert_allclose(a, b, atol=1e-9)
    # the certified maxima bound the controller's own samples across the whole replacement
    cert = certify_replacement(old, at, new, old_knots, new_knots)
    dense = np.linspace(0, knots.t[-1], 20001)
    _, qd, qdd = ctl.jtc_sample(knots, dense)
    assert np.all(np.abs(qd).max(axis=0) <= cert.max_velocity + 1e-12)
    assert np.all(np.abs(qdd).max(axis=0) <= cert.max_acceleration + 1e-12)
    assert np.all(cert.max_velocity <= 1.0) and np.all(cert.max_acceleration <= 2.0)
    assert np.all(cert.velocity_jump < 1e-9) and np.all(cert.acceleration_jump < 1e-9)


def test_a_late_arrival_is_certified_from_where_the_robot_is(spliced):
    old, new = spliced.results
    at = spliced.junctions[0]
    old_knots = ctl.controller_knots(old.trajectory).knots
    at_ns = int(round(at * 1e9))
    last = old_knots.t_ns[old_knots.t_ns < at_ns][-1]
    arrival = 0.5 * (last + at_ns) * 1e-9
    knots = replacement_knots(old_knots, at_ns, ctl.controller_knots(new.trajectory).knots,
                              int(round(arrival * 1e9)))
    t = np.linspace(0, arrival, 300)  # unchanged up to the arrival
    for a, b in zip(ctl.jtc_sample(knots, t), ctl.jtc_sample(old_knots, t)):
        np.testing.assert_allclose(a, b, atol=1e-9)
    assert certify_replacement(old, at, new, arrival=arrival).within_limits
    with pytest.raises(ValueError, match="arrival"):
        replacement_knots(old_knots, at_ns, old_knots, at_ns)


def test_the_new_part_alone_starts_without_a_jump_from_its_moving_state(spliced):
    new = spliced.results[-1]
    cert = ctl.controller_knots(new.trajectory)
    assert cert.within_limits, cert.violations
    assert np.all(cert.velocity_jump < 1e-9)
