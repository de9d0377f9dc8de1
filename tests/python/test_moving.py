"""Moving start and end states: the spline's boundary rows against SciPy's interpolating spline
with the same end derivatives, the gradient against finite differences, the checks of states
beyond the limits, splicing and chaining."""

import numpy as np
import pytest
from scipy.interpolate import make_interp_spline
from scipy.spatial.transform import Rotation

import timejerk as tj
from timejerk import _core
from timejerk.endstate import state_at
from timejerk.errors import BoundaryStateError
from timejerk.splice import chain, splice


def _random_case(rng, N, n, degree):
    q = np.cumsum(rng.uniform(-0.4, 0.4, (N + 1, n)), axis=0)
    dt = rng.uniform(0.2, 1.5, N)
    m = (degree - 1) // 2
    start, end = np.zeros((3, n)), np.zeros((3, n))
    start[:m] = rng.uniform(-1, 1, (m, n))
    end[:m] = rng.uniform(-1, 1, (m, n))
    return q, dt, start, end


@pytest.mark.parametrize("degree", [3, 5, 7])
def test_boundary_spline_is_scipys_interpolant_with_those_end_derivatives(degree):
    # SciPy's make_interp_spline of degree k with derivatives 1..m given at both ends is the
    # C^(k-1) interpolant our Hermite system computes: an independent reference.
    rng = np.random.default_rng(degree)
    m = (degree - 1) // 2
    for case in range(20):
        N, n = int(rng.integers(1, 9)), int(rng.integers(1, 4))
        q, dt, start, end = _random_case(rng, N, n, degree)
        spline = _core.JointSpline(q, dt, degree, start_state=start, end_state=end)
        t = np.concatenate([[0.0], np.cumsum(dt)])
        probe = np.linspace(0, t[-1], 57)
        for p in range(n):
            bc = ([(r + 1, start[r, p]) for r in range(m)], [(r + 1, end[r, p]) for r in range(m)])
            if N + 1 + 2 * m < degree + 1:
                continue  # too few conditions for SciPy's B-spline basis
            ref = make_interp_spline(t, q[:, p], k=degree, bc_type=bc)
            for d in range(4):
                got = spline.evaluate(probe, d)[:, p]
                want = ref(probe, d)
                assert np.allclose(got, want, rtol=1e-7, atol=1e-7 * (1 + np.abs(want).max())), \
                    (case, p, d)


@pytest.mark.parametrize("degree", [5, 7])
def test_end_rows_hold_the_given_states(degree):
    rng = np.random.default_rng(10 + degree)
    q, dt, start, end = _random_case(rng, 6, 3, degree)
    spline = _core.JointSpline(q, dt, degree, start_state=start, end_state=end)
    T = spline.duration
    for r in range((degree - 1) // 2):
        assert np.allclose(spline.evaluate([0.0], r + 1)[0], start[r], rtol=0, atol=1e-9)
        assert np.allclose(spline.evaluate([T], r + 1)[0], end[r], rtol=0, atol=1e-9)


@pytest.mark.parametrize("degree", [5, 7])
def test_gradient_with_moving_ends_matches_finite_differences(degree):
    rng = np.random.default_rng(20 + degree)
    for case in range(6):
        N, n = int(rng.integers(1, 7)), 3
        q, dt, start, end = _random_case(rng, N, n, degree)
        obj = _core.TimeJerkObjective(q, 2.0, 3.0, 5.0, 0.9, 0.1, degree, start_state=start,
                                      end_state=end)
        e = obj.evaluate(dt, True)
        h = 1e-6
        for i in range(N):
            plus, minus = dt.copy(), dt.copy()
            plus[i] += h
            minus[i] -= h
            ep, em = obj.evaluate(plus), obj.evaluate(minus)
            fd = (ep.fitness - em.fitness) / (2 * h)
            assert e.fitness_gradient[i] == pytest.approx(fd, rel=1e-5, abs=1e-6), (case, i)
            fd_jerk = (ep.jerk - em.jerk) / (2 * h)
            assert e.jerk_gradient[i] == pytest.approx(fd_jerk, rel=1e-5, abs=1e-6), (case, i)


def test_moving_ends_change_the_objective():
    # The boundary enters the right-hand side: the same waypoints and dt give another spline.
    rng = np.random.default_rng(3)
    q, dt, start, end = _random_case(rng, 5, 2, 7)
    rest = _core.TimeJerkObjective(q, 2.0, 3.0, 5.0).evaluate(dt)
    moving = _core.TimeJerkObjective(q, 2.0, 3.0, 5.0, start_state=start,
                                     end_state=end).evaluate(dt)
    assert moving.jerk != pytest.approx(rest.jerk, rel=1e-6)


def test_degree_refuses_states_it_cannot_fix():
    q = np.array([[0.0], [1.0]])
    with pytest.raises(ValueError, match="start_acceleration"):
        _core.JointSpline(q, [1.0], 3, start_state=[[0.0], [1.0], [0.0]])
    with pytest.raises(ValueError, match="end_jerk"):
        _core.JointSpline(q, [1.0], 5, end_state=[[0.0], [0.0], [1.0]])
    with pytest.raises(ValueError, match="start_velocity"):
        tj.Task.from_joint_path(np.array([[0.0, 0], [1, 1]]), vmax=1, amax=1,
                                start_velocity=[np.nan, 0])


PATH = np.array([[0.0, 0.0, 0.0], [0.4, -0.2, 0.3], [0.9, 0.1, 0.5], [1.2, 0.5, 0.4],
                 [1.0, 0.9, 0.1]])
LIMITS = dict(vmax=1.0, amax=2.0, jmax=10.0)


@pytest.mark.parametrize("knots", ["auto", "waypoints"])
def test_retime_from_a_moving_start_is_certified_and_starts_in_that_state(knots):
    if knots == "auto":  # along the first segment: the path is followed within its tolerance
        direction = (PATH[1] - PATH[0]) / np.abs(PATH[1] - PATH[0]).max()
        v0, a0, j0 = 0.5 * direction, 0.3 * direction, -1.0 * direction
    else:  # any state: the spline passes through the waypoints
        v0, a0, j0 = np.array([0.5, -0.2, 0.3]), np.array([0.3, 0.1, -0.2]), np.array([-1.0, 0.5, 0])
    r = tj.retime(PATH, **LIMITS, start_velocity=v0, start_acceleration=a0, start_jerk=j0,
                  knots=knots)
    assert r.feasible and r.trajectory.check(1000).within_limits
    s = state_at(r.trajectory, 0.0)
    np.testing.assert_allclose(s[1:], [v0, a0, j0], atol=1e-9)
    task = r.trajectory.task
    np.testing.assert_allclose(task.start_state, [v0, a0, j0])
    assert task.moving
    for d, lim in zip((1, 2, 3), (1.0, 2.0, 10.0)):
        assert np.all(r.trajectory.spline.max_abs(d) <= lim)


def test_start_beyond_a_limit_names_joint_quantity_and_excess():
    with pytest.raises(BoundaryStateError) as info:
        tj.retime(PATH, **LIMITS, start_velocity=[0.2, -1.25, 0.0])
    e = info.value
    assert (e.end, e.joint, e.quantity) == ("start", 1, "velocity")
    assert e.excess == pytest.approx(0.25)
    assert "joint 2" in str(e) and "velocity" in str(e) and "0.25" in str(e)
    assert isinstance(e, tj.Error)


def test_a_state_that_cannot_be_followed_is_an_error_not_a_feasible_result():
    # At the acceleration limit with jerk pushing further: beyond amax right after t = 0
    # whatever the plan.
    with pytest.raises(BoundaryStateError) as info:
        tj.retime(PATH, **LIMITS, knots="waypoints", start_acceleration=[2.0, 0, 0],
                  start_jerk=[5.0, 0, 0])
    assert info.value.quantity == "acceleration" and info.value.joint == 0
    assert info.value.excess > 0


def _running():
    return tj.retime(PATH, **LIMITS)


@pytest.mark.parametrize("fraction", [0.2, 0.5, 0.8])
def test_splice_joins_in_the_running_state(fraction):
    old = _running()
    at = fraction * old.trajectory.duration
    new_path = np.array([[0.0, 0.0, 0.0], [0.2, 0.6, -0.3], [-0.3, 0.8, -0.5]])
    joined = splice(old, at=at, path=new_path + state_at(old.trajectory, at)[0])
    assert joined.within_limits
    new = joined.results[-1].trajectory
    for d in range(4):
        before = old.trajectory.spline.evaluate([at], d)[0]
        after = new.spline.evaluate([0.0], d)[0]
        scale = max(1.0, np.abs(before).max())
        assert np.abs(before - after).max() <= 1e-9 * scale, d
    assert joined.duration == pytest.approx(at + new.duration)
    # the joined curve is the old one before the junction and the new one after
    t = np.array([0.5 * at, at + 0.5 * new.duration])
    np.testing.assert_allclose(joined.evaluate(t)[0], old.trajectory.spline.evaluate(t[:1])[0])
    np.testing.assert_allclose(joined.evaluate(t)[1], new.spline.evaluate([0.5 * new.duration])[0])
    np.testing.assert_allclose(joined.evaluate([joined.duration])[0], new_path[-1]
                               + state_at(old.trajectory, at)[0], atol=1e-12)


def test_splice_of_a_state_beyond_the_new_limits_is_refused():
    old = _running()
    at = 0.5 * old.trajectory.duration
    v = np.abs(state_at(old.trajectory, at)[1]).max()
    with pytest.raises(BoundaryStateError):
        splice(old, at=at, path=[[1.5, 1.5, 1.5]], vmax=0.5 * v)


def test_chain_joins_plans_that_meet_at_speed():
    v = np.array([0.3, 0.2, -0.1])
    a = tj.retime(PATH[:3], **LIMITS, end_velocity=v, knots="waypoints")
    b = tj.retime(PATH[2:], **LIMITS, start_velocity=v, knots="waypoints")
    joined = chain([a, b])
    assert joined.within_limits
    T = a.trajectory.duration
    np.testing.assert_allclose(joined.junctions, [T])
    for d in range(4):
        np.testing.assert_allclose(a.trajectory.spline.evaluate([T], d)[0],
                                   b.trajectory.spline.evaluate([0.0], d)[0], atol=1e-9)
    c = tj.retime(PATH[2:], **LIMITS)  # starts at rest: does not meet a at speed
    with pytest.raises(ValueError, match="velocity"):
        chain([a, c])


def test_json_record_round_trips_the_end_states(tmp_path):
    v0, v1 = np.array([0.3, -0.1, 0.2]), np.array([-0.2, 0.1, 0.05])
    r = tj.retime(PATH, **LIMITS, start_velocity=v0, start_acceleration=[0.1, 0, 0],
                  end_velocity=v1, knots="waypoints")
    path = tmp_path / "moving.json"
    tj.export_json(r, path)
    back = tj.load_trajectory_json(path)
    np.testing.assert_array_equal(back.task.start_state, r.trajectory.task.start_state)
    np.testing.assert_array_equal(back.task.end_state, r.trajectory.task.end_state)
    t = np.linspace(0, r.trajectory.duration, 101)
    for d in range(4):
        np.testing.assert_allclose(back.spline.evaluate(t, d), r.trajectory.spline.evaluate(t, d),
                                   atol=1e-12)
        np.testing.assert_allclose(tj.read_trajectory_json(path).spline().evaluate(t, d),
                                   r.trajectory.spline.evaluate(t, d), atol=1e-12)


def _along_path(task, s, rate):
    """The joint rates (n,) that move the tool along task's path at s at `rate` [m/s or m/s^2]
    along the tangent, turning with the path's orientation (a Cartesian task's end state must
    be along its path)."""
    path = task.path
    q = np.asarray(task.waypoints)[0 if s == 0 else -1]
    h = 1e-4 if s == 0 else -1e-4
    r0, r1 = (Rotation.from_quat(path.orientation(x)) for x in (s, s + h))
    twist = np.r_[rate * np.asarray(path.tangent(s)), rate * (r1 * r0.inv()).as_rotvec() / h]
    return np.linalg.lstsq(np.asarray(task.robot.jacobian(q)), twist, rcond=None)[0]


def test_task_file_round_trips_the_end_states_of_a_cartesian_task(tmp_path):
    task = tj.Task.paper()
    moving = task.replace(start_velocity=_along_path(task, 0.0, 0.02),
                          end_acceleration=_along_path(task, task.path.length, -0.05))
    text = tj.dump_task(moving)
    assert "[ends]" in text and "start_velocity" in text and "end_acceleration" in text
    file = tmp_path / "moving.toml"
    file.write_text(text)
    back = tj.load_task(file)
    np.testing.assert_array_equal(back.start_state, moving.start_state)
    np.testing.assert_array_equal(back.end_state, moving.end_state)
    assert "[ends]" not in tj.dump_task(task)
    spline = tj.Trajectory(back, back.uniform_dt).spline
    np.testing.assert_allclose(spline.evaluate([0.0], 1)[0], moving.start_state[0], atol=1e-12)


def test_cli_splice_writes_the_new_part_and_the_replacement(tmp_path, capsys):
    from timejerk.cli.main import main

    old = _running()
    running = tmp_path / "running.json"
    tj.export_json(old, running)
    at = 0.5 * old.trajectory.duration
    q0 = state_at(old.trajectory, at)[0]
    new_path = tmp_path / "new.csv"
    rows = q0 + np.array([[0.0, 0.0, 0.0], [0.3, 0.4, -0.2], [0.1, 0.9, -0.5]])
    new_path.write_text("joint_1,joint_2,joint_3\n" + "\n".join(
        ",".join(repr(float(x)) for x in row) for row in rows) + "\n")
    code = main(["splice", str(running), "--at", repr(at), str(new_path), "--out",
                 str(tmp_path / "out"), "--old-start-ns", "5000000000"])
    captured = capsys.readouterr()
    out = captured.out
    assert code == 0, captured.err
    assert "certified within limits" in out and "within limits" in out
    spliced = tj.load_trajectory_json(tmp_path / "out" / "running_spliced.json")
    np.testing.assert_allclose(spliced.task.start_state, state_at(old.trajectory, at)[1:],
                               atol=1e-12)
    import yaml
    msg = yaml.safe_load((tmp_path / "out" / "running_replace.yaml").read_text())
    stamp = msg["header"]["stamp"]
    assert stamp["sec"] * 10**9 + stamp["nanosec"] == 5_000_000_000 + round(at * 1e9)
    # a splice time off the running trajectory: one line, exit 1, nothing written
    code = main(["splice", str(running), "--at", "99", str(new_path), "--out",
                 str(tmp_path / "none")])
    assert code == 1 and "at must be in [0, T" in capsys.readouterr().err
    assert not (tmp_path / "none").exists() or not any((tmp_path / "none").iterdir())


def test_cli_retime_takes_a_start_velocity(tmp_path, capsys):
    from timejerk.cli.main import main

    path = tmp_path / "p.csv"
    path.write_text("\n".join(",".join(repr(float(x)) for x in row) for row in PATH) + "\n")
    code = main(["retime", str(path), "--vmax", "1", "--amax", "2", "--jmax", "10",
                 "--start-velocity", "0.3,-0.1,0.2", "--out", str(tmp_path / "o"),
                 "--export", "json"])
    assert code == 0, capsys.readouterr()
    back = tj.load_trajectory_json(tmp_path / "o" / "p.json")
    np.testing.assert_allclose(back.task.start_state[0], [0.3, -0.1, 0.2])
    code = main(["retime", str(path), "--vmax", "1", "--amax", "2", "--start-velocity",
                 "0.3,-1.5,0.2", "--export", "none"])
    assert code == 1
    assert "start state: joint 2 (joint_2) velocity -1.5 rad/s exceeds vmax 1 by 0.5" in capsys.readouterr().err


def test_too_fast_to_stop_at_a_reversal_is_refused_on_the_path():
    # At 0.9 rad/s toward a reversal 0.01 rad ahead (stopping needs >= 0.9^2 / (2 amax) = 0.2
    # rad): the plan overshoots the reversal, which the certified deviation catches.
    q = np.array([[0.0, 0, 0], [0.01, 0, 0], [0, 0, 0]])
    with pytest.raises(BoundaryStateError) as info:
        tj.retime(q, **LIMITS, knots="auto", path_tolerance=0.0, start_velocity=[0.9, 0, 0])
    e = info.value
    assert e.quantity == "path deviation" and e.end == "start"
    assert e.value >= 0.9**2 / (2 * 2.0) - 0.01 - 1e-9  # at least the braking overshoot
    # slow enough to stop in time: followed exactly
    r = tj.retime(q, **LIMITS, knots="auto", path_tolerance=0.0, start_velocity=[0.05, 0, 0])
    dev = tj.path_deviation(r.trajectory.spline, r.trajectory.task.waypoint_indices)
    assert r.feasible and dev.max_deviation <= 1e-9


def test_splice_onto_a_task_starts_in_the_running_state():
    old = _running()
    at = 0.3 * old.trajectory.duration
    state = state_at(old.trajectory, at)
    task = tj.Task.from_joint_path(np.vstack([state[0], state[0] + [0.5, -0.4, 0.2]]),
                                   vmax=1.2, amax=2.5, jmax=12.0)
    joined = splice(old, at=at, task=task)
    assert joined.within_limits
    new = joined.results[-1].trajectory
    assert new.task.vmax[0] == 1.2  # planned with the task's own limits
    np.testing.assert_allclose(state_at(new, 0.0)[1:], state[1:], atol=1e-9)
    with pytest.raises(ValueError, match="running position"):
        splice(old, at=at, task=tj.Task.from_joint_path(np.vstack([state[0] + 0.1, state[0]]),
                                                        vmax=1, amax=2, jmax=10))


def test_splice_figure_draws_the_joined_curve_and_the_dashed_tail():
    from timejerk import plots

    old = _running()
    at = 0.5 * old.trajectory.duration
    q0 = state_at(old.trajectory, at)[0]
    joined = splice(old, at=at, path=q0 + np.array([[0.0, 0, 0], [0.3, 0.2, -0.1]]))
    fig = plots.splice_figure(joined, joint=1)
    velocity = fig.axes[1]
    solid, dashed = velocity.get_lines()[:2]
    assert dashed.get_linestyle() == "--"
    t, y = dashed.get_data()
    assert t[0] == pytest.approx(at)
    np.testing.assert_allclose(y, old.trajectory.spline.evaluate(t, 1)[:, 1])
    t, y = solid.get_data()
    np.testing.assert_allclose(y, joined.evaluate(t, 1)[:, 1])
    with pytest.raises(ValueError, match="joint"):
        plots.splice_figure(joined, joint=3)


@pytest.mark.parametrize("degree", [5, 7])
def test_a_spline_cut_at_a_knot_is_its_two_halves_with_the_knot_state_as_boundary(degree):
    # The C^(k-1) interpolant restricted to [t_0, t_i] is the interpolant of its waypoints there
    # with end derivatives 1..m taken from the whole (and likewise after t_i): the boundary rows
    # must reproduce both halves exactly.
    rng = np.random.default_rng(30 + degree)
    m = (degree - 1) // 2
    for _ in range(50):
        N, n = int(rng.integers(2, 12)), int(rng.integers(1, 5))
        q, dt, start, end = _random_case(rng, N, n, degree)
        whole = _core.JointSpline(q, dt, degree, start_state=start, end_state=end)
        i = int(rng.integers(1, N))
        ti = float(np.sum(dt[:i]))
        cut = np.zeros((3, n))
        for r in range(m):
            cut[r] = whole.evaluate([ti], r + 1)[0]
        left = _core.JointSpline(q[:i + 1], dt[:i], degree, start_state=start, end_state=cut)
        right = _core.JointSpline(q[i:], dt[i:], degree, start_state=cut, end_state=end)
        tl = np.linspace(0, ti, 31)
        tr = np.linspace(0, right.duration, 31)
        for d in range(4):
            scale = 1 + np.abs(whole.evaluate(np.linspace(0, whole.duration, 61), d)).max()
            np.testing.assert_allclose(left.evaluate(tl, d), whole.evaluate(tl, d),
                                       atol=1e-8 * scale)
            np.testing.assert_allclose(right.evaluate(tr, d),
                                       whole.evaluate(np.minimum(tr + ti, whole.duration), d),
                                       atol=1e-8 * scale)


def test_every_export_of_a_moving_start_starts_in_that_state(tmp_path):
    import csv as csvmod
    import yaml
    from timejerk.io.export import export_all
    from timejerk.io.ros import read_bag

    v0 = np.array([0.3, -0.1, 0.2])
    a0 = np.array([0.2, 0.0, -0.1])
    r = tj.retime(PATH, **LIMITS, start_velocity=v0, start_acceleration=a0, knots="waypoints")
    export_all(r, tmp_path, "m", ["csv", "json", "yaml", "bag"])
    with open(tmp_path / "m.csv") as f:
        rows = list(csvmod.reader(f))
    header, first = rows[0], np.array([float(x) for x in rows[1]])
    qd = [first[header.index(f"qd{j}")] for j in (1, 2, 3)]
    np.testing.assert_allclose(qd, v0, atol=1e-9)
    point = yaml.safe_load((tmp_path / "m.yaml").read_text())["points"][0]
    np.testing.assert_allclose(point["velocities"], v0, atol=1e-9)
    np.testing.assert_allclose(point["accelerations"], a0, atol=1e-9)
    back = tj.load_trajectory_json(tmp_path / "m.json")
    np.testing.assert_allclose(back.task.start_state[:2], [v0, a0])
    assert read_bag(tmp_path / "m_bag").positions.shape[1] == 3
