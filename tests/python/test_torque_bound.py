"""The certified torque bound of check() against pinocchio's rnea sampled at 10 kHz on random
trajectories of the example-robot-data UR5 and Panda (and the built-in UR10e with a payload and
friction): never below any sample, at most the 1e-3 tolerance above the samples' peak, and the
verdict within_limits follows it."""

import importlib.metadata

import numpy as np
import pytest

import timejerk as tj

pin = pytest.importorskip("pinocchio")
ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")
CASES = {
    "UR5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "Panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8"),
}
RATE = 10_000.0


def _reduced(path, names):
    model = pin.buildModelFromUrdf(path)
    reference = np.clip(pin.neutral(model), model.lowerPositionLimit, model.upperPositionLimit)
    lock = [model.getJointId(n) for n in model.names[1:] if n not in names]
    return pin.buildReducedModel(model, lock, reference) if lock else model


def _pin_peaks(model, trajectory, tau_max):
    s = trajectory.sample(RATE)
    data = model.createData()
    tau = np.array([pin.rnea(model, data, s.q[k], s.qd[k], s.qdd[k]) for k in range(len(s.t))])
    return np.max(np.abs(tau), axis=0) / tau_max


def _random_trajectory(robot, rng, scale):
    n, N = robot.dof, int(rng.integers(4, 9))
    lo, hi = robot.position_limits[:, 0], robot.position_limits[:, 1]
    centre = 0.5 * (np.clip(lo, -3, 3) + np.clip(hi, -3, 3))
    q = centre + np.cumsum(rng.uniform(-0.5, 0.5, (N + 1, n)), axis=0)
    q = np.clip(q, np.maximum(lo, -3) + 0.1, np.minimum(hi, 3) - 0.1)
    dt = rng.uniform(0.15, 0.5, N)
    return q, dt * scale


@pytest.mark.parametrize("name", list(CASES))
def test_certified_bound_covers_10khz_pinocchio_samples_and_is_tight(name):
    file, base, tip = CASES[name]
    path = str(ROBOTS / file)
    robot = tj.Robot.from_urdf(path, base, tip)
    model = _reduced(path, robot.joint_names)
    rng = np.random.default_rng(19)
    verdicts = set()
    for trial in range(6):
        q, dt = _random_trajectory(robot, rng, 1.0 if trial % 2 else 0.6)
        free = tj.Trajectory(tj.Task.from_joint_path(q, robot, amax=1e4, degree=7), dt)
        # limits 1 % above or below each joint's peak torque: the bound must decide them
        tau_max = _pin_peaks(model, free, 1.0) * (1.01 if trial % 2 else 0.99)
        task = tj.Task.from_joint_path(q, robot, amax=1e4, torque_max=tau_max, degree=7)
        trajectory = tj.Trajectory(task, dt)
        check = trajectory.check(1000.0)
        peaks = _pin_peaks(model, trajectory, tau_max)
        bound = np.asarray(check.torque_bound)
        assert bound.shape == (robot.dof,)
        assert np.all(bound >= peaks), (trial, bound - peaks)
        # within the tolerance of the attained peak (relative, or to 1 % of the limit)
        attained = np.asarray(check.torque_ratio)
        assert np.all(bound <= attained + 1e-3 * np.maximum(attained, 0.01) + 1e-12), trial
        assert np.all(attained >= peaks * (1 - 1e-3)), trial  # 10 kHz finds the same peaks
        over = bound.max() > 1.0
        if over:
            assert not check.within_limits
        elif check.certified.feasible and check.within_position_limits:
            assert check.within_limits
        verdicts.add(over)
    assert verdicts == {True, False}  # both sides of the limit were decided


def test_certified_bound_with_payload_and_friction_on_a_builtin_ur():
    robot = tj.Robot.ur10e()
    rng = np.random.default_rng(3)
    payload = {"mass": 5.0, "center_of_mass": [0.0, 0.02, 0.06]}
    dyn = tj.Dynamics(robot, payload=payload, viscous=0.8, coulomb=[3, 3, 3, 1, 1, 1])
    for _ in range(3):
        q, dt = _random_trajectory(robot, rng, 0.8)
        task = tj.Task.from_joint_path(q, robot, amax=1e4, torque_max="robot", payload=payload,
                                       viscous=0.8, coulomb=[3, 3, 3, 1, 1, 1])
        trajectory = tj.Trajectory(task, dt)
        check = trajectory.check(1000.0)
        s = trajectory.sample(RATE)
        peaks = np.max(np.abs(dyn.inverse_dynamics(s.q, s.qd, s.qdd)), axis=0) / \
            robot.effort_limits
        bound = np.asarray(check.torque_bound)
        assert np.all(bound >= peaks)
        assert np.all(bound <= np.asarray(check.torque_ratio) * (1 + 1e-3) + 1e-5)
