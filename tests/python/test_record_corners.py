"""A JSON export of a knots "auto" joint-space task keeps its layout: the user's polyline
(joint_path), the corners its plan passes without stopping (flowing_corners, corner_offsets)
and its torque limits, so that load_trajectory_json gives back the same task (the same knots,
to the bit, and the same plan from optimize) and not a task of the bare knots."""

import json

import numpy as np
import pytest

import timejerk as tj

# corners, a reversal and a collinear waypoint (row 1)
W = np.array([[0.0, 0.0, 0.0], [0.8, 0.2, -0.3], [1.2, 0.3, -0.45], [1.2, 1.0, 0.1],
              [0.2, 0.4, 0.4], [0.9, 0.5, 0.4], [0.1, 0.5, 0.4]])
LIMITS = dict(vmax=np.array([1.5, 1.0, 2.0]), amax=np.array([4.0, 3.0, 5.0]),
              jmax=np.array([40.0, 30.0, 60.0]))


def exported(tmp_path, x, name="t.json"):
    """(file, its record) of export_json(x)."""
    file = tmp_path / name
    tj.export_json(x, file)
    return file, json.loads(file.read_text())


@pytest.mark.parametrize("weights", [dict(a=1.0, b=0.0), dict(a=0.9, b=0.1)])
def test_the_flowing_corners_round_trip(tmp_path, weights):
    task = tj.Task.from_joint_path(W, knots="auto", path_tolerance=0.01, **weights, **LIMITS)
    result = tj.optimize(task, "sqp")
    chosen = result.trajectory.task
    assert chosen.flowing_corners  # the plan lets some corners flow: a choice to keep
    file, record = exported(tmp_path, result)
    space = record["joint_space"]
    assert space["knots"] == "auto" and space["flowing_corners"] == chosen.flowing_corners
    assert np.array_equal(space["joint_path"], W)
    back = tj.load_trajectory_json(file)
    assert back.task.knots == "auto" and back.task.path_tolerance == 0.01
    assert back.task.flowing_corners == chosen.flowing_corners
    assert np.array_equal(back.task.corner_offsets, chosen.corner_offsets)
    assert np.array_equal(back.task.joint_path, W)
    assert np.array_equal(back.task.waypoints, chosen.waypoints)
    assert list(back.task.waypoint_indices) == list(chosen.waypoint_indices)
    assert np.array_equal(back.dt, result.dt)
    t = np.linspace(0, result.total_time, 333)
    assert np.array_equal(back.spline.evaluate(t), result.trajectory.spline.evaluate(t))
    # the corners are chosen: optimize plans the read-back task as it is, the same plan
    assert np.array_equal(tj.optimize(back.task, "sqp").dt, result.dt)
    # and writing it again gives the same record
    _, again = exported(tmp_path, back, "again.json")
    assert again["joint_space"] == space


def test_corners_not_chosen_yet_stay_unchosen(tmp_path):
    task = tj.Task.from_joint_path(W, knots="auto", path_tolerance=0.01, a=1.0, b=0.0, **LIMITS)
    assert task.flowing_corners is None
    file, record = exported(tmp_path, tj.Trajectory(task, task.uniform_dt))
    assert "flowing_corners" not in record["joint_space"]
    back = tj.load_trajectory_json(file)
    assert back.task.knots == "auto" and back.task.flowing_corners is None
    assert np.array_equal(back.task.waypoints, task.waypoints)


def test_a_record_whose_corners_lay_out_other_knots_is_an_error(tmp_path):
    task = tj.Task.from_joint_path(W, knots="auto", path_tolerance=0.01, **LIMITS)
    result = tj.optimize(task, "sqp")
    file, record = exported(tmp_path, result)
    assert record["joint_space"]["flowing_corners"] != []
    record["joint_space"]["flowing_corners"] = []  # every corner rests: other knots
    file.write_text(json.dumps(record))
    with pytest.raises(tj.Error, match="lays out knots .* from the stored waypoints"):
        tj.load_trajectory_json(file)
    t = np.linspace(0, result.total_time, 99)  # the stored knots are still the trajectory
    spline = tj.read_trajectory_json(file).spline()
    assert np.array_equal(spline.evaluate(t), result.trajectory.spline.evaluate(t))
    record["joint_space"]["flowing_corners"] = [1]  # collinear: no corner
    file.write_text(json.dumps(record))
    with pytest.raises(ValueError, match=r"flowing\[0\] must be a corner"):
        tj.load_trajectory_json(file)
    record["joint_space"]["knots"] = "dense"
    file.write_text(json.dumps(record))
    with pytest.raises(ValueError, match="joint_space.knots must be 'auto' or 'waypoints'"):
        tj.load_trajectory_json(file)


def test_an_older_record_without_the_layout_is_its_stored_knots(tmp_path):
    result = tj.optimize(tj.Task.from_joint_path(W, knots="auto", **LIMITS), "sqp")
    file, record = exported(tmp_path, result)
    for key in ("knots", "joint_path", "flowing_corners", "corner_offsets"):
        del record["joint_space"][key]
    file.write_text(json.dumps(record))
    back = tj.load_trajectory_json(file)
    assert back.task.knots == "waypoints" and back.task.flowing_corners is None
    assert np.array_equal(back.task.waypoints, result.trajectory.task.waypoints)
    assert np.array_equal(back.dt, result.dt)


def test_the_torque_limits_round_trip_with_the_layout(tmp_path):
    q = np.array([[0.0, -1.2, 1.0, -1.4, -1.5, 0.0], [0.6, -1.0, 1.2, -1.6, -1.5, 0.3],
                  [1.0, -1.4, 0.9, -1.2, -1.4, 0.5]])
    payload = {"mass": 2.0, "center_of_mass": [0.0, 0.0, 0.05]}
    result = tj.retime(q, tj.Robot.named("ur5e"), vmax=1.0, amax=2.0, a=1.0, b=0.0,
                       torque_max="robot", payload=payload, viscous=[0.5] * 6)
    task = result.trajectory.task
    file, _ = exported(tmp_path, result)
    back = tj.load_trajectory_json(file).task
    assert np.array_equal(back.torque_max, task.torque_max)
    assert back.payload.mass == 2.0 and np.array_equal(back.payload.center_of_mass,
                                                       task.payload.center_of_mass)
    assert np.array_equal(back.viscous, task.viscous) and back.coulomb is not None
    assert back.coulomb.size == 0 and back.torque_samples == task.torque_samples
    assert back.flowing_corners == task.flowing_corners
    assert np.array_equal(back.waypoints, task.waypoints)
