"""Inverse dynamics (KDL's recursive Newton-Euler) against pinocchio's rnea and crba on the UR
and Panda descriptions of example-robot-data, the parts of the URDF beyond the chain's tip
locked at rest (pinocchio's buildReducedModel), payloads, and the argument errors."""

import importlib.metadata

import numpy as np
import pytest

import timejerk as tj

pin = pytest.importorskip("pinocchio")

ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")

CASES = [
    ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0"),
    ("ur_description/urdf/ur5_robot.urdf", "base_link", "wrist_2_link"),  # wrist 3 locked
    ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8"),  # hand and fingers
    ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand"),
]


def _reduced(path, joint_names):
    """pinocchio's model of the whole URDF with every joint outside `joint_names` locked at 0
    (clamped into its limits), as timejerk lumps the bodies beyond the tip."""
    model = pin.buildModelFromUrdf(path)
    reference = np.clip(pin.neutral(model), model.lowerPositionLimit, model.upperPositionLimit)
    lock = [model.getJointId(name) for name in model.names[1:] if name not in joint_names]
    reduced = pin.buildReducedModel(model, lock, reference) if lock else model
    assert [reduced.names[i] for i in range(1, reduced.njoints)] == list(joint_names)
    return reduced


@pytest.mark.parametrize("file, base, tip", CASES)
def test_inverse_dynamics_matches_pinocchio_rnea(file, base, tip):
    path = str(ROBOTS / file)
    robot = tj.Robot.from_urdf(path, base, tip)
    model = _reduced(path, robot.joint_names)
    data = model.createData()
    rng = np.random.default_rng(5)
    n = robot.dof
    Q = rng.uniform(-2.5, 2.5, (300, n))
    QD = rng.uniform(-3, 3, (300, n))
    QDD = rng.uniform(-10, 10, (300, n))
    tau = robot.inverse_dynamics(Q, QD, QDD)
    assert tau.shape == (300, n)
    for q, qd, qdd, t in zip(Q, QD, QDD, tau):
        ref = pin.rnea(model, data, q, qd, qdd)
        assert np.abs(t - ref).max() < 1e-9 * max(1.0, np.abs(ref).max())
    # one configuration: (n,) -> (n,); the mass matrix against crba
    assert np.array_equal(robot.inverse_dynamics(Q[0], QD[0], QDD[0]), tau[0])
    M = robot.mass_matrix(Q[0])
    ref = pin.crba(model, data, Q[0])
    ref = np.triu(ref) + np.triu(ref, 1).T
    assert np.abs(M - ref).max() < 1e-9


def test_payload_matches_a_pinocchio_body_at_the_flange():
    path = str(ROBOTS / "panda_description/urdf/panda.urdf")
    robot = tj.Robot.from_urdf(path, "panda_link0", "panda_link8")
    model = _reduced(path, robot.joint_names)
    com = np.array([0.01, -0.02, 0.08])
    inertia = np.diag([0.01, 0.02, 0.015])
    frame = model.getFrameId("panda_link8")
    placement = model.frames[frame].placement
    joint = model.frames[frame].parentJoint
    body = pin.Inertia(2.5, com, inertia)
    model.inertias[joint] = model.inertias[joint] + placement.act(body)
    data = model.createData()
    rng = np.random.default_rng(9)
    payload = tj.Payload(2.5, com, inertia)
    for _ in range(50):
        q, qd, qdd = rng.uniform(-2, 2, (3, 7))
        ref = pin.rnea(model, data, q, qd, qdd)
        assert np.abs(robot.inverse_dynamics(q, qd, qdd, payload=payload) - ref).max() < 1e-9
        dyn = tj.Dynamics(robot, payload=payload)
        assert np.abs(dyn.inverse_dynamics(q, qd, qdd) - ref).max() < 1e-9
    # the dict form: a point mass
    point = tj.Robot.inverse_dynamics(robot, q, qd, qdd, payload={"mass": 2.5, "center_of_mass": com})
    assert np.abs(point - tj.Dynamics(robot, payload=tj.Payload(2.5, com)).inverse_dynamics(
        q, qd, qdd)).max() == 0.0


def test_gravity_and_friction():
    robot = tj.Robot.ur5e()
    q = np.array([0.3, -1.0, 1.2, -0.4, 1.5, 0.2])
    zero = np.zeros(6)
    # No gravity and no motion: no torque. Gravity reversed: the torque reverses.
    assert np.abs(robot.inverse_dynamics(q, zero, zero, gravity=[0, 0, 0])).max() == 0.0
    down = robot.inverse_dynamics(q, zero, zero)
    up = robot.inverse_dynamics(q, zero, zero, gravity=[0, 0, 9.81])
    assert np.allclose(up, -down, atol=1e-12)
    qd = np.array([1.0, -1.0, 0.0, 2.0, -0.5, 0.1])
    dyn = tj.Dynamics(robot, viscous=0.5, coulomb=[1, 2, 3, 4, 5, 6])
    extra = dyn.inverse_dynamics(q, qd, zero) - robot.inverse_dynamics(q, qd, zero)
    assert np.allclose(extra, 0.5 * qd + np.arange(1, 7) * np.sign(qd), atol=1e-12)


def test_builtin_arms_carry_the_published_limits():
    assert np.array_equal(tj.Robot.ur5e().effort_limits, [150, 150, 150, 28, 28, 28])
    assert np.array_equal(tj.Robot.ur10e().effort_limits, [330, 330, 150, 54, 54, 54])
    assert np.array_equal(tj.Robot.ur3().effort_limits, [56, 56, 28, 12, 12, 12])
    panda = tj.Robot.from_urdf(str(ROBOTS / "panda_description/urdf/panda.urdf"),
                               "panda_link0", "panda_link8")
    assert np.array_equal(panda.effort_limits, [87, 87, 87, 87, 12, 12, 12])


@pytest.mark.parametrize("payload, key", [
    ({"mass": -1.0, "center_of_mass": [0, 0, 0]}, "payload.mass"),
    ({"mass": 1.0, "center_of_mass": [0, float("nan"), 0]}, "payload.center_of_mass"),
    ({"mass": 1.0, "center_of_mass": [0, 0]}, "payload.center_of_mass"),
    ({"mass": 1.0, "weight": 3}, "payload has unknown key 'weight'"),
    ({"mass": float("inf")}, "payload.mass"),
])
def test_bad_payloads_name_the_key(payload, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        tj.Robot.ur5e().inverse_dynamics(np.zeros(6), np.zeros(6), np.zeros(6), payload=payload)


def test_bad_states_name_the_argument():
    robot = tj.Robot.ur5e()
    with pytest.raises(ValueError, match="qd"):
        robot.inverse_dynamics(np.zeros(6), np.zeros(5), np.zeros(6))
    with pytest.raises(ValueError, match="qdd"):
        robot.inverse_dynamics(np.zeros(6), np.zeros(6), [0, 0, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match="gravity"):
        robot.inverse_dynamics(np.zeros(6), np.zeros(6), np.zeros(6), gravity=[0, 0])
