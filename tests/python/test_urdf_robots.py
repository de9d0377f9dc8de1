"""Robot.from_urdf on real descriptions from the example-robot-data package (their meshes are
package:// URIs that are never opened)."""

import importlib.metadata

import numpy as np
import pytest

import timejerk as tj

ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")
# ur_description's `base` (UR's DH frame 0) hangs off base_link rotated by -pi about z, beside
# the arm rather than above it, so the chain is read from base_link and turned by Rz(pi).
RZ_PI = np.diag([-1.0, -1.0, 1.0, 1.0])


def _urdf(relative):
    path = ROBOTS / relative
    assert path.exists(), path
    assert "package://" in path.read_text()  # meshes that are never loaded
    return str(path)


@pytest.mark.parametrize("file, builtin", [("ur5_robot.urdf", tj.Robot.ur5),
                                          ("ur10_robot.urdf", tj.Robot.ur10)])
def test_ur_descriptions_match_the_builtin_dh_models(file, builtin):
    urdf = tj.Robot.from_urdf(_urdf(f"ur_description/urdf/{file}"), "base_link", "tool0")
    ur = builtin()
    assert urdf.joint_names == ur.joint_names
    rng = np.random.default_rng(5)
    for q in rng.uniform(-np.pi, np.pi, (50, 6)):
        # the URDF rounds pi/2 to 12 digits: 1e-10 m and rad
        assert np.abs(RZ_PI @ urdf.fk(q) - ur.fk(q)).max() < 1e-10
    with pytest.raises(ValueError, match="not below base link 'base'"):
        tj.Robot.from_urdf(_urdf(f"ur_description/urdf/{file}"), "base", "tool0")
    # velocity limits from the URDF (the ur10's shoulder joints are slower)
    expected = [2.16, 2.16, 3.15, 3.2, 3.2, 3.2] if "10" in file else [3.15] * 3 + [3.2] * 3
    assert np.allclose(urdf.velocity_limits, expected)


def test_panda_has_seven_joints_and_numeric_ik():
    panda = tj.Robot.from_urdf(_urdf("panda_description/urdf/panda.urdf"), "panda_link0",
                               "panda_link8")
    assert panda.dof == 7 and not panda.has_analytic_ik
    assert panda.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    assert np.allclose(panda.position_limits[3], [-3.0718, -0.0698])
    assert np.allclose(panda.velocity_limits, [2.175] * 4 + [2.61] * 3)
    # closed form (Franka's published DH table): at q = 0 the flange is a3 - a4 + a7 = 0.088 m
    # forward and d1 + d3 + d5 - d_flange = 0.333 + 0.316 + 0.384 - 0.107 m up, pointing down
    assert np.allclose(panda.fk(np.zeros(7)), [[1, 0, 0, 0.088], [0, -1, 0, 0],
                                               [0, 0, -1, 0.926], [0, 0, 0, 1]], atol=1e-12)
    home = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
    rng = np.random.default_rng(2)
    for _ in range(20):
        target = panda.fk(home + rng.normal(0, 0.1, 7))
        q = panda.ik(target, home)
        assert np.abs(panda.fk(q) - target).max() < 1e-8
        assert np.all(q >= panda.position_limits[:, 0]) and np.all(q <= panda.position_limits[:, 1])


@pytest.mark.parametrize("file, base, tip, dof", [
    ("xarm_description/urdf/xarm7.urdf", "link_base", "link7", 7),
    ("z1_description/urdf/z1.urdf", "link00", "link06", 6),
])
def test_other_arms_load_and_their_jacobian_matches_finite_differences(file, base, tip, dof):
    robot = tj.Robot.from_urdf(_urdf(file), base, tip)
    assert robot.dof == dof
    lo, hi = robot.position_limits.T
    rng = np.random.default_rng(9)
    q = lo + (hi - lo) * rng.uniform(0.3, 0.7, dof)
    J = robot.jacobian(q)
    eps = 1e-7
    for j in range(dof):
        dq = np.zeros(dof)
        dq[j] = eps
        diff = (robot.fk(q + dq)[:3, 3] - robot.fk(q - dq)[:3, 3]) / (2 * eps)
        assert np.allclose(J[:3, j], diff, atol=1e-6)
