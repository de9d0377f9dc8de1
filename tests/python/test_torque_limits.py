"""Torque limits end to end: the [limits] keys of a task file and their errors, Task settings,
retime of a Panda (URDF) and a UR (built-in) joint path under torque limits, checked at 10 kHz
against the constraint's samples and against pinocchio, the printed torque row, the JSON record
and the plot."""

import importlib.metadata
import json
import pathlib

import numpy as np
import pytest

import timejerk as tj
from timejerk.taskfile import parse_task_file

ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")
EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "tasks" / "ur5_glue_seam.toml"


def _with_limits(extra: str) -> str:
    text = EXAMPLE.read_text()
    return text.replace("[limits]\n", "[limits]\n" + extra + "\n", 1)


def test_toml_keys_reach_the_task_and_round_trip():
    text = _with_limits('torque_max = "robot"\n'
                        'payload = { mass = 2.0, center_of_mass = [0.0, 0.01, 0.05] }\n'
                        'gravity = [0.0, 0.0, -9.8]\nviscous = 0.5\ncoulomb = [1, 1, 1, 0.5, 0.5, 0.5]')
    task = parse_task_file(text, EXAMPLE.parent).task
    assert np.array_equal(task.torque_max, [150, 150, 150, 28, 28, 28])  # UR5's published
    assert task.payload.mass == 2.0 and np.array_equal(task.payload.center_of_mass, [0, 0.01, 0.05])
    assert np.array_equal(task.gravity, [0, 0, -9.8])
    assert np.array_equal(task.viscous, np.full(6, 0.5))
    assert np.array_equal(task.coulomb, [1, 1, 1, 0.5, 0.5, 0.5])
    again = parse_task_file(tj.dump_task(task), EXAMPLE.parent).task
    for key in ("torque_max", "gravity", "viscous", "coulomb"):
        assert np.array_equal(getattr(again, key), getattr(task, key)), key
    assert again.payload.mass == 2.0
    assert np.array_equal(again.payload.center_of_mass, task.payload.center_of_mass)
    plain = parse_task_file(EXAMPLE.read_text(), EXAMPLE.parent).task
    assert plain.torque_max is None and "torque_max" not in tj.dump_task(plain)


@pytest.mark.parametrize("extra, key", [
    ('torque_max = 100\npayload = { mass = -1.0, center_of_mass = [0, 0, 0] }',
     "limits.payload.mass"),
    ('torque_max = 100\npayload = { mass = 1.0, center_of_mass = [0, nan, 0] }',
     "limits.payload.center_of_mass"),
    ('torque_max = 100\npayload = { mass = 1.0, center_of_mass = [0, inf, 0] }',
     "limits.payload.center_of_mass"),
    ('torque_max = 100\npayload = { mass = 1.0, com = [0, 0, 0] }', "limits.payload.com"),
    ('torque_max = -5', "limits.torque_max"),
    ('torque_max = [1, 2]', "limits.torque_max"),
    ('torque_max = 100\nviscous = -1', "limits.viscous"),
    ('torque_max = 100\ngravity = [0, 0]', "limits.gravity"),
])
def test_bad_toml_values_name_the_key(extra, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")) as info:
        parse_task_file(_with_limits(extra), EXAMPLE.parent)
    if "payload.mass" in key or "center_of_mass" in key:
        assert isinstance(info.value, tj.ArgumentError)
        assert info.value.argument == key


def test_task_settings_errors():
    q = np.linspace([0.0] * 6, [0.5] * 6, 5)
    with pytest.raises(tj.ArgumentError, match="torque_max needs a robot"):
        tj.Task.from_joint_path(q, None, vmax=1.0, amax=2.0, torque_max=10.0)
    with pytest.raises(tj.ArgumentError, match="payload.mass"):
        tj.Task.from_joint_path(q, tj.Robot.ur5e(), amax=2.0, torque_max="robot",
                                payload={"mass": -2.0, "center_of_mass": [0, 0, 0]})
    with pytest.raises(ValueError, match="payload.center_of_mass"):
        tj.Task.from_joint_path(q, tj.Robot.ur5e(), amax=2.0, torque_max="robot",
                                payload={"mass": 2.0, "center_of_mass": [0, np.nan, 0]})
    panda_free = tj.Robot.from_urdf(
        '<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/>'
        '<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>'
        '<joint name="j" type="continuous"><parent link="a"/><child link="b"/>'
        '<axis xyz="0 0 1"/></joint></robot>', "a", "b")
    with pytest.raises(tj.ArgumentError, match="gives no effort limit for joint 'j'"):
        tj.Task.from_joint_path(np.array([[0.0], [1.0]]), panda_free, vmax=1.0, amax=1.0,
                                torque_max="robot")


def _ratio_10khz(result, tau_max, dynamics):
    s = result.trajectory.sample(10_000.0)
    return np.max(np.abs(dynamics.inverse_dynamics(s.q, s.qd, s.qdd)) / tau_max, axis=0)


def test_panda_retime_under_torque_limits():
    path = str(ROBOTS / "panda_description/urdf/panda.urdf")
    robot = tj.Robot.from_urdf(path, "panda_link0", "panda_link8")
    s = np.linspace(0.0, 1.0, 41)[:, None]
    q = np.array([-1.2, -0.6, 0.3, -2.4, -0.4, 1.6, 0.2]) + \
        np.array([2.5, 1.3, -0.8, 1.4, 1.2, 1.2, 1.2]) * s
    free = tj.retime(q, robot, amax=100.0, a=1.0, b=0.0, knots="waypoints")
    limited = tj.retime(q, robot, amax=100.0, a=1.0, b=0.0, torque_max="robot",
                        knots="waypoints")
    assert limited.feasible
    dynamics = tj.Dynamics(robot)
    tau_max = robot.effort_limits
    # Without torque limits this path needs more torque than the Panda has; with them, the
    # plan is slower and its torques stay within the limits at 10 kHz (the constraint follows
    # each peak between its 16 samples per interval).
    assert _ratio_10khz(free, tau_max, dynamics).max() > 1.5
    ratio = _ratio_10khz(limited, tau_max, dynamics)
    assert ratio.max() <= 1.0 + 1e-6, ratio
    assert ratio.max() > 0.99  # and the limit is what binds
    assert limited.total_time > free.total_time
    check = limited.trajectory.check(1000.0)
    assert check.torque_ratio.max() <= 1.0 + 1e-6 and check.torque_ratio.shape == (7,)
    j = int(np.argmax(check.torque_ratio))
    assert 0.0 <= check.torque_time[j] <= limited.total_time
    # pinocchio's rnea on the whole URDF with the fingers locked agrees with the reported peak
    pin = pytest.importorskip("pinocchio")
    model = pin.buildModelFromUrdf(path)
    lock = [model.getJointId(n) for n in model.names[1:] if n not in robot.joint_names]
    reduced = pin.buildReducedModel(model, lock, pin.neutral(model))
    data = reduced.createData()
    t = check.torque_time[j]
    qs = [limited.trajectory.spline.evaluate(np.array([t]), d)[0] for d in range(3)]
    assert abs(pin.rnea(reduced, data, *qs)[j] - check.torque_peak[j]) < 1e-9


def test_ur_retime_with_payload_and_the_printed_row(tmp_path, capsys):
    from timejerk.cli import main

    robot = tj.Robot.ur10e()
    s = np.linspace(0.0, 1.0, 31)[:, None]
    q = np.array([0.0, -2.0, 1.8, -1.4, -1.6, 0.0]) + np.array([2.2, 1.0, -1.2, -0.8, 0.8, 1.2]) * s
    payload = {"mass": 5.0, "center_of_mass": [0.0, 0.0, 0.05]}
    bare = tj.retime(q, robot, amax=30.0, a=1.0, b=0.0, torque_max="robot", knots="waypoints")
    loaded = tj.retime(q, robot, amax=30.0, a=1.0, b=0.0, torque_max="robot", payload=payload,
                       knots="waypoints")
    assert bare.feasible and loaded.feasible
    assert loaded.total_time > bare.total_time  # the payload slows it down
    ratio = _ratio_10khz(loaded, robot.effort_limits, tj.Dynamics(robot, payload=payload))
    assert ratio.max() <= 1.0 + 1e-6
    # the CLI: flags, the torque row, the JSON record with the dynamics used
    csv = tmp_path / "path.csv"
    np.savetxt(csv, q, delimiter=",", header=",".join(robot.joint_names), comments="")
    code = main(["retime", str(csv), "--robot", "ur10e", "--knots", "waypoints", "--amax", "30",
                 "--a", "1", "--b", "0",
                 "--torque-max", "robot", "--payload-mass", "5", "--payload-com", "0,0,0.05",
                 "--out", str(tmp_path / "out"), "--export", "json", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "max |tau|" in out and "% of the limit" in out
    record = json.loads(next((tmp_path / "out").glob("*.json")).read_text())
    dyn = record["limits"]["dynamics"]
    assert dyn["payload"]["mass"] == 5.0 and dyn["torque_max"] == list(robot.effort_limits)
    assert dyn["gravity"] == [0.0, 0.0, -9.81]
    assert len(record["check"]["torque_ratio"]) == 6


def test_torque_figure_draws_the_limits():
    pytest.importorskip("matplotlib")
    from timejerk.plots import torque_figure

    robot = tj.Robot.ur5e()
    q = np.linspace([0.0, -1.5, 1.2, -1.0, -1.5, 0.0], [1.0, -1.0, 0.8, -1.6, -1.0, 0.5], 11)
    result = tj.retime(q, robot, amax=10.0, torque_max="robot", knots="waypoints")
    fig = torque_figure(result.trajectory, rate_hz=500.0)
    axes = [ax for ax in fig.axes if ax.get_visible()]
    assert len(axes) == 6
    limits = sorted({abs(line.get_ydata()[0]) for line in axes[0].get_lines()[1:]})
    assert limits == [150.0]
    with pytest.raises(ValueError, match="no torque limits"):
        torque_figure(tj.retime(q, robot, amax=10.0, knots="waypoints").trajectory)


def test_plan_prints_the_torque_row(tmp_path, capsys):
    from timejerk.cli import main

    text = _with_limits('torque_max = "robot"\n'
                        'payload = { mass = 3.0, center_of_mass = [0.0, 0.0, 0.1] }')
    file = tmp_path / "task.toml"
    file.write_text(text)
    code = main(["plan", str(file), "--method", "sqp", "--export", "none", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    row = next(line for line in out.splitlines() if "max |tau|" in line)
    assert "% of the limit 150" in row and "over continuous time" in row
    bound = float(row.split("certified <= ")[1].split("%")[0])
    peak = float(row.split("(")[1].split("%")[0])
    assert peak <= bound <= peak * (1 + 1e-3) + 0.01  # printed to 0.01 %


def test_the_lagrangian_engine_takes_torque_limits():
    # The O(N) engine penalises the torque rows beside the objective's own limit rows: its plan
    # holds the torques (certified over continuous time by check()) and is as fast as the
    # NLopt engine's, which takes them as constraints.
    robot = tj.Robot.ur10e()
    s = np.linspace(0.0, 1.0, 21)[:, None]
    q = np.array([0.0, -2.0, 1.8, -1.4, -1.6, 0.0]) + np.array([2.2, 1.0, -1.2, -0.8, 0.8, 1.2]) * s
    payload = {"mass": 5.0, "center_of_mass": [0.0, 0.0, 0.05]}
    plans = {}
    for algorithm in (tj.SqpAlgorithm.lagrangian, tj.SqpAlgorithm.auglag_lbfgs):
        plans[algorithm] = tj.retime(q, robot, amax=200.0, a=1.0, b=0.0, torque_max="robot",
                                     payload=payload, knots="waypoints",
                                     sqp=tj.SqpOptions(algorithm=algorithm))
    free = tj.retime(q, robot, amax=200.0, a=1.0, b=0.0, knots="waypoints",
                     sqp=tj.SqpOptions(algorithm=tj.SqpAlgorithm.lagrangian))
    lagrangian = plans[tj.SqpAlgorithm.lagrangian]
    assert lagrangian.feasible
    check = lagrangian.trajectory.check(1000.0)
    assert check.within_limits and check.torque_bound.max() <= 1.0
    assert check.torque_ratio.max() > 0.99  # the torques bind
    dyn = tj.Dynamics(robot, payload=payload)
    assert _ratio_10khz(lagrangian, robot.effort_limits, dyn).max() <= 1.0
    # without the torque rows the same engine plans faster and breaks the torque limits
    assert free.total_time < lagrangian.total_time
    assert _ratio_10khz(free, robot.effort_limits, dyn).max() > 1.05
    assert lagrangian.total_time <= 1.02 * plans[tj.SqpAlgorithm.auglag_lbfgs].total_time
