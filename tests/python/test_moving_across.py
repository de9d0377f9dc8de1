"""A Cartesian task's moving start and end states against its path: seeded random states along
and across lines and arcs at both ends. A state moving the tool across the path (beyond the
core's allowance, restated here from its rule) is a BoundaryStateError naming the quantity and
the excess, before anything is planned or written. A state accelerating the tool across the path
is refused only when no motion within the joint limits can follow the path within the tolerance
from it: under jmax, the least deviation of the motion that turns it back at the full jerk
(closed form, restated here with an independent difference of FK positions); without jmax the
acceleration turns at once and such states are followed, with the tolerance's N. A state along
the path plans, and the plan is certified within the limits and the tolerance, by the plan and
by check() alike. A state that must exceed a limit stops the tolerance search naming it."""

import re

import numpy as np
import pytest

import timejerk as tj
from timejerk.endstate import state_at

SEED = np.array([2.02, -0.85, 1.62, 0.81, 1.57, 0.45])
DURATION, TOLERANCE = 2.0, 1e-4
# the core's across-speed allowance (task.hpp, moving_task.cpp), restated: 1 mm/s + 2 % of the
# speed along. An across acceleration of that speed per jerk phase Tj of the time scale + 2 % of
# the tool's acceleration was once refused; the cases built from it are now followed.
ACROSS_SPEED, RELATIVE = 1e-3, 0.02
TJ = DURATION * 0.25 / 3.0


def _robot_and_pose():
    robot = tj.Robot.ur10()
    T0 = np.asarray(robot.fk(SEED))
    return robot, T0[:3, 3], T0[:3, :3]


def _paths():
    robot, p, R = _robot_and_pose()
    d = np.array([0.1, 0.05, -0.08]) / np.linalg.norm([0.1, 0.05, -0.08])
    centre = p + [0.0, 0.1, 0.0]
    return robot, {
        "line": (tj.Path([tj.Line(p, p + 0.15 * d, R, R)]), None),
        "arc": (tj.Path([tj.Arc.from_center(centre, [0, 0, 1], 1.5, p, R, R)]), centre),
        "tilted arc": (tj.Path([tj.Arc.from_center(centre, [0, 0.6, 0.8], 1.2, p, R, R)]),
                       centre),
    }


ROBOT, PATHS = _paths()


def _curvature(path, centre, axis, s):
    # kappa n [1/m] from the circle's own centre and axis (not the core's arc)
    if centre is None:
        return np.zeros(3)
    x = np.asarray(path.position(s))
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    r = (x - centre) - ((x - centre) @ axis) * axis  # from the axis to the point
    return -r / (r @ r)


AXES = {"line": None, "arc": [0, 0, 1], "tilted arc": [0, 0.6, 0.8]}


def _joint_state(q, tool_velocity, tool_acceleration, h=1e-6):
    """(q', q'') whose tool velocity is J q' and tool acceleration J q'' + dJ/dt q' (the
    angular parts zero: these paths hold the orientation)."""
    J = np.asarray(ROBOT.jacobian(q))
    qd = np.linalg.solve(J, np.r_[tool_velocity, 0.0, 0.0, 0.0])
    dJ = (np.asarray(ROBOT.jacobian(q + h * qd)) - np.asarray(ROBOT.jacobian(q - h * qd))) / (2 * h)
    qdd = np.linalg.solve(J, np.r_[tool_acceleration, 0.0, 0.0, 0.0] - dJ @ qd)
    return qd, qdd


def _unit_normal(rng, t):
    n = np.cross(t, rng.normal(size=3))
    return n / np.linalg.norm(n)


def _random_end(rng, task, path):
    """A random end of `task` on `path`: (which end, its arc length, its joint position, the
    path's tangent there, a tool speed along it [m/s] and its acceleration along it [m/s^2]),
    speeding up from the start and slowing into the end (a 2 s time scale over 0.15 m would
    otherwise have to reverse: a ValueError of its own)."""
    end = "start" if rng.random() < 0.5 else "end"
    s = 0.0 if end == "start" else path.length
    q = np.asarray(task.waypoints[0 if end == "start" else -1])
    t = np.asarray(path.tangent(s))
    speed, along = rng.uniform(0.02, 0.12), rng.uniform(0.0, 0.5)
    return end, s, q, t, speed, along if end == "start" else -along


def _case(rng, kind, across):
    """A random state at a random end of path `kind`: (task at rest, end, q', q'', the across
    speed and acceleration given, the allowance of each)."""
    path, centre = PATHS[kind]
    task = tj.Task(ROBOT, path, SEED, intervals=20, duration=DURATION, vmax=3.0, amax=10.0,
                   tolerance=TOLERANCE)
    end, s, q, t, speed, along = _random_end(rng, task, path)
    v_allowed = ACROSS_SPEED + RELATIVE * speed
    v_across = a_across = 0.0
    if across == "velocity":
        v_across = v_allowed * rng.uniform(1.5, 20.0)
    a_allowed_base = v_allowed / TJ
    a_path = along * t + speed ** 2 * _curvature(path, centre, AXES[kind], s)
    n = _unit_normal(rng, t)
    # f times the allowance, which itself grows with the tool's acceleration: a fixed point
    f = {"acceleration": rng.uniform(1.5, 20.0), None: rng.uniform(0.0, 0.7)}.get(across, 0.0)
    for _ in range(60):
        a_across = f * (a_allowed_base + RELATIVE * np.linalg.norm(a_path + a_across * n))
    v = speed * t + v_across * _unit_normal(rng, t)
    a = a_path + a_across * n
    qd, qdd = _joint_state(q, v, a)
    a_allowed = a_allowed_base + RELATIVE * np.linalg.norm(a)
    return task, end, qd, qdd, (v_across, v_allowed), (a_across, a_allowed)


def _moving(task, end, qd, qdd):
    return task.replace(**{f"{end}_velocity": qd, f"{end}_acceleration": qdd})


def test_every_state_moving_across_the_path_is_refused_naming_the_quantity_and_the_excess():
    across = "velocity"
    rng = np.random.default_rng(11)
    counts = {}
    for case in range(240):
        kind = list(PATHS)[case % 3]
        task, end, qd, qdd, (v, v_allowed), (a, a_allowed) = _case(rng, kind, across)
        with pytest.raises(tj.BoundaryStateError) as caught:
            _moving(task, end, qd, qdd)
        e = caught.value
        assert e.end == end and e.joint == -1, str(e)
        assert e.quantity == "path deviation", str(e)
        assert e.value == pytest.approx(v, rel=1e-6) and e.limit == pytest.approx(
            v_allowed, rel=1e-9)
        assert e.excess == pytest.approx(e.value - e.limit) and e.excess > 0
        worded = re.search(r"more than (\S+) m/s .*?by (\S+) m/s", str(e))
        assert worded, str(e)  # the message words the limit and the excess
        assert float(worded.group(1)) == pytest.approx(e.limit, rel=1e-5)
        assert float(worded.group(2)) == pytest.approx(e.excess, rel=1e-5)
        counts[(kind, end)] = counts.get((kind, end), 0) + 1
    assert len(counts) == 6 and min(counts.values()) >= 20  # every path at both ends


def test_every_state_along_the_path_is_taken_with_its_path_motion():
    # the accepted side of the same rule, on hundreds of states: the task is made and reports
    # the path motion the state was built with
    rng = np.random.default_rng(13)
    for case in range(300):
        kind = list(PATHS)[case % 3]
        task, end, qd, qdd, _, (a, a_allowed) = _case(rng, kind, None)
        moving = _moving(task, end, qd, qdd)
        motion = np.asarray(moving.start_path_motion if end == "start" else moving.end_path_motion)
        assert motion[2] < 1e-9 and motion[3] < 1e-9  # nothing across in speed or turn
        assert motion[4] == pytest.approx(a, rel=1e-5, abs=1e-7) and motion[4] < a_allowed


def _plan_and_certify(task, end, qd, qdd):
    """The plan from the moving state, certified within the limits and the tolerance, with
    check()'s deviation bound the plan's own and above the deviation sampled at 10 kHz; the plan's
    certified deviation [m]."""
    result = tj.optimize(_moving(task, end, qd, qdd), "sqp")
    check = result.trajectory.check(10000.0)
    # the limits certified over continuous time, by the plan and by check()
    assert result.feasible and check.certified.feasible and check.within_limits, end
    assert check.within_position_limits and check.within_process and check.within_tolerance
    assert result.deviation.position <= TOLERANCE
    # check() certifies the orientation too, and its position bound is still the plan's
    assert check.certified_deviation.position == result.deviation.position
    # both bound the deviation sampled at 10 kHz, and not loosely
    sampled = check.max_position_deviation
    assert sampled <= result.deviation.position * (1 + 1e-9) + 1e-12
    assert result.deviation.position <= 1.25 * sampled * 1.001 + 1e-9
    assert check.max_orientation_deviation <= check.certified_deviation.orientation + 1e-12
    assert check.certified_deviation.orientation <= 1.25 * check.max_orientation_deviation + 2e-9
    # the plan starts (ends) in the given state
    spline = result.trajectory.spline
    at = [0.0] if end == "start" else [result.trajectory.duration]
    np.testing.assert_allclose(spline.evaluate(at, 1)[0], qd, atol=1e-9)
    np.testing.assert_allclose(spline.evaluate(at, 2)[0], qdd, atol=1e-8)
    return result.deviation.position


@pytest.mark.parametrize("seed, count", [(14, 24), (16, 12)])
def test_states_along_the_path_plan_and_are_certified_within_limits_and_tolerance(seed, count):
    # seed 14's 24 include the arc end on which check()'s bound was once 13.7 mm against 2.7 um
    # sampled (the orientation's refinement had spent the evaluations the position needed)
    rng = np.random.default_rng(seed)
    worst = 0.0
    for case in range(count):
        kind = list(PATHS)[case % 3]
        task, end, qd, qdd, _, _ = _case(rng, kind, None)
        worst = max(worst, _plan_and_certify(task, end, qd, qdd))
    print(f"largest certified deviation {worst:.3g} m (tolerance {TOLERANCE:g} m)")


JMAX = 20.0  # [rad/s^3] the jerk limit of the jerk-limited cases
MARGIN = 1.05  # the core's margin on the tool's capacity (task.hpp), restated


def _tool_jerk_at_zero_joint_jerk(q, qd, qdd, h=4e-3):
    # d^3/dt^3 of FK(q + q' t + q'' t^2 / 2) at t = 0, by a five-point difference of positions
    # (independent of the core's difference of J q'' + dJ/dt q')
    def p(t):
        return np.asarray(ROBOT.fk(q + qd * t + 0.5 * qdd * t * t))[:3, 3]
    return (p(2 * h) - 2 * p(h) + 2 * p(-h) - p(-2 * h)) / (2 * h ** 3)


def _least_deviation(q, qd, qdd, v_across, a_across, end, jmax):
    """The least distance from the path of any motion from the state whose tool jerk across the
    path is bounded by the joint jerk limit (restated: the peak of x = v t + a t^2/2 - j t^3/6
    along the across acceleration's direction and the across velocity's)."""
    J = np.asarray(ROBOT.jacobian(q))[:3]
    sign = -1.0 if end == "end" else 1.0  # the motion leading into the end, time reversed
    v_across = sign * np.asarray(v_across)
    r = sign * _tool_jerk_at_zero_joint_jerk(q, qd, qdd)
    least = 0.0
    for direction in (a_across, v_across):
        if np.linalg.norm(direction) == 0.0:
            continue
        e = direction / np.linalg.norm(direction)
        v, a = e @ v_across, e @ a_across
        j = MARGIN * (np.abs(e @ J) @ np.full(6, jmax) + abs(e @ r))
        if a <= 0 and v <= 0:
            continue
        t = np.roots([-j / 2, a, v]).real.max()  # where x' returns to zero
        least = max(least, v * t + a * t * t / 2 - j * t ** 3 / 6)
    return least


def _jerk_limited_case(rng, kind, magnitude):
    """A state at a random end of path `kind` accelerating the tool `magnitude` [m/s^2] across
    it, in a task with the jerk limit JMAX: (task, end, q', q'', least deviation)."""
    path, centre = PATHS[kind]
    task = tj.Task(ROBOT, path, SEED, duration=DURATION, vmax=3.0, amax=10.0, jmax=JMAX,
                   tolerance=TOLERANCE)
    end, s, q, t, speed, along = _random_end(rng, task, path)
    n = _unit_normal(rng, t)
    v_across = 0.5 * ACROSS_SPEED * _unit_normal(rng, t)  # within the across-speed allowance
    a = along * t + speed ** 2 * _curvature(path, centre, AXES[kind], s) + magnitude * n
    qd, qdd = _joint_state(q, speed * t + v_across, a)
    return task, end, qd, qdd, _least_deviation(q, qd, qdd, v_across, magnitude * n, end, JMAX)


def test_an_acceleration_across_the_path_is_refused_when_no_motion_within_jmax_follows_it():
    # the rule's two sides on 480 seeded states: beyond 1.5x the tolerance every one raises
    # with the least deviation as its value; below 0.7x every one is taken (between them the
    # difference methods of the core and of this restatement could disagree: skipped)
    rng = np.random.default_rng(12)
    refused, taken = {}, 0
    for case in range(480):
        kind = list(PATHS)[case % 3]
        magnitude = 10 ** rng.uniform(-1.5, 0.5)
        task, end, qd, qdd, least = _jerk_limited_case(rng, kind, magnitude)
        if least > 1.5 * TOLERANCE:
            with pytest.raises(tj.BoundaryStateError) as caught:
                _moving(task, end, qd, qdd)
            e = caught.value
            assert e.end == end and e.joint == -1, str(e)
            assert e.quantity == "path deviation acceleration", str(e)
            assert e.value == pytest.approx(least, rel=1e-3) and e.limit == TOLERANCE
            assert e.excess == pytest.approx(e.value - e.limit) and e.excess > 0
            worded = re.search(r"leaves the path by (\S+) m, more than the tolerance (\S+) m "
                               r"by (\S+) m", str(e))
            assert worded and "m/s^2 across the path" in str(e), str(e)
            assert float(worded.group(1)) == pytest.approx(least, rel=1e-3)
            assert float(worded.group(3)) == pytest.approx(e.excess, rel=1e-5)
            refused[(kind, end)] = refused.get((kind, end), 0) + 1
        elif least < 0.7 * TOLERANCE:
            moving = _moving(task, end, qd, qdd)
            motion = moving.start_path_motion if end == "start" else moving.end_path_motion
            assert np.asarray(motion)[4] == pytest.approx(magnitude, rel=1e-5, abs=1e-7)
            taken += 1
    assert len(refused) == 6 and min(refused.values()) >= 15  # every path at both ends
    assert taken >= 100


def test_without_a_jerk_limit_an_acceleration_across_the_path_is_followed():
    # Without jmax the tool's acceleration can turn at once: the states the across-speed
    # allowance per jerk phase once refused (1.5-20x that allowance) are followable, and the
    # tolerance's N follows them (a shorter first interval), certified within the tolerance.
    rng = np.random.default_rng(12)
    worst = 0.0
    for case in range(240):
        kind = list(PATHS)[case % 3]
        task, end, qd, qdd, _, (a, a_old) = _case(rng, kind, "acceleration")
        moving = _moving(task, end, qd, qdd)  # taken
        motion = np.asarray(moving.start_path_motion if end == "start" else moving.end_path_motion)
        assert motion[4] == pytest.approx(a, rel=1e-5, abs=1e-7) and a > 1.5 * a_old
        if case % 20 == 0:  # 12 of them planned, N chosen by the tolerance
            free = tj.Task(ROBOT, task.path, SEED, duration=DURATION, vmax=3.0, amax=10.0,
                           tolerance=TOLERANCE)
            worst = max(worst, _plan_and_certify(free, end, qd, qdd))
    print(f"largest certified deviation {worst:.3g} m (tolerance {TOLERANCE:g} m)")


def test_a_state_that_must_exceed_vmax_stops_the_tolerance_search_naming_the_limit():
    # a start at 1 - 1e-4 of joint j's vmax, accelerating it: under jmax its velocity
    # overshoots by at least q''^2 / (2 jmax) - 1e-4 vmax > 0, so no plan is within the limits
    path = PATHS["line"][0]
    q = np.asarray(tj.Task(ROBOT, path, SEED, duration=DURATION).waypoints[0])
    t = np.asarray(path.tangent(0.0))
    qd, qdd = _joint_state(q, 0.1 * t, 0.5 * t)
    j = int(np.argmax(np.abs(qd) * (np.sign(qd) == np.sign(qdd))))
    vmax = np.full(6, 3.0)
    vmax[j] = abs(qd[j]) * (1 + 1e-4)
    jmax = 1.0
    assert qdd[j] ** 2 / (2 * jmax) > vmax[j] - abs(qd[j])  # the overshoot is unavoidable

    def task(tolerance):
        return tj.Task(ROBOT, path, SEED, duration=DURATION, vmax=vmax, amax=10.0, jmax=jmax,
                       tolerance=tolerance).replace(start_velocity=qd, start_acceleration=qdd)

    # a tolerance the first N cannot meet: the search stops at once with the exceeded limit
    with pytest.raises(tj.BoundaryStateError) as caught:
        tj.optimize(task(1e-9), "sqp")
    e = caught.value
    assert e.end == "start" and e.quantity in ("velocity", "acceleration", "jerk"), str(e)
    limit = {"velocity": vmax, "acceleration": np.full(6, 10.0), "jerk": np.full(6, jmax)}
    assert e.limit == limit[e.quantity][e.joint] and e.value > e.limit, str(e)
    assert "at 100 intervals the certified deviation is" in str(e)
    assert f"joint {e.joint + 1} {e.quantity}" in str(e) and "moving start state" in str(e)
    # a tolerance the first N meets: the plan is returned, and marked beyond its limits
    result = tj.optimize(task(1e-3), "sqp")
    assert not result.feasible and not result.trajectory.check(1000.0).within_limits


def test_the_cli_refuses_a_task_file_accelerating_across_the_path(tmp_path, capsys):
    from timejerk.cli.main import main

    rng = np.random.default_rng(15)
    least = 0.0
    while least <= 1.5 * TOLERANCE:  # a state no motion within jmax follows
        task, end, qd, qdd, least = _jerk_limited_case(rng, "arc", 10 ** rng.uniform(-0.5, 0.5))
    # the task at rest, with the state as its [ends] table
    file = tmp_path / "across.toml"
    rows = "".join(f"{end}_{name} = [{', '.join(repr(float(x)) for x in value)}]\n"
                   for name, value in (("velocity", qd), ("acceleration", qdd)))
    file.write_text(tj.dump_task(task) + "\n[ends]\n" + rows)
    out = tmp_path / "out"
    code = main(["plan", str(file), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 1
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "accelerates the tool" in lines[0] and "m/s^2 across the path" in lines[0]
    assert not out.exists() or not any(out.iterdir())


def _running_arc():
    # a plan along an arc of radius 0.1 m: at a quarter of it the tool runs fast with its
    # centripetal acceleration
    robot, p, R = _robot_and_pose()
    arc = tj.Arc.from_center(p + [0.0, 0.1, 0.0], [0, 0, 1], 2.0, p, R, R)
    old = tj.optimize(tj.Task(robot, tj.Path([arc]), SEED, intervals=20, duration=3.0,
                              vmax=3.0, amax=10.0), "sqp")
    return robot, old


def test_a_splice_onto_the_tangent_line_is_followed_unless_jmax_forbids_it():
    robot, old = _running_arc()
    at = 0.5 * old.total_time
    state = state_at(old.trajectory, at)
    T = np.asarray(robot.fk(state[0]))
    x, R = T[:3, 3], T[:3, :3]
    v = (np.asarray(robot.jacobian(state[0])) @ state[1])[:3]
    direction = v / np.linalg.norm(v)

    # the tangent line at the running point: the velocity is along it, the centripetal
    # acceleration of the arc (v^2 / r) is across it
    def line(tolerance, **limits):
        return tj.Task(robot, tj.Path([tj.Line(x, x + 0.1 * direction, R, R)]), state[0],
                       duration=2.0, vmax=3.0, amax=10.0, tolerance=tolerance, **limits)

    # without a jerk limit the acceleration can turn at once: followed within the tolerance
    joined = tj.splice(old, at=at, task=line(1e-4))
    new = joined.results[1]
    assert new.feasible and joined.within_limits and new.deviation.position <= 1e-4
    # under jmax = 50 rad/s^3 the least motion turning it back leaves the line by ~8 um
    a = (np.asarray(robot.jacobian(state[0])) @ state[2])[:3] + _dj(robot, state[0], state[1])
    least = _least_deviation(state[0], state[1], state[2], np.zeros(3),
                             a - (a @ direction) * direction, "start", 50.0)
    assert 2e-6 < least < 2e-5
    with pytest.raises(tj.BoundaryStateError) as caught:
        tj.splice(old, at=at, task=line(0.5 * least, jmax=50.0))
    e = caught.value
    assert e.end == "start" and e.quantity == "path deviation acceleration" and e.joint == -1
    assert e.value == pytest.approx(least, rel=1e-2) and e.excess > 0
    assert "centripetal" in str(e)
    # within twice that tolerance it is taken and planned
    joined = tj.splice(old, at=at, task=line(1e-4, jmax=50.0))
    assert joined.results[1].feasible and joined.within_limits
    assert joined.results[1].deviation.position <= 1e-4
    # onto the same circle from there the running state is along the path: it is taken,
    # planned and certified within the tolerance
    arc = tj.Arc.from_center(np.asarray(old.trajectory.task.path.position(0.0)) + [0, 0.1, 0],
                             [0, 0, 1], 0.6, x, R, R)
    on = tj.Task(robot, tj.Path([arc]), state[0], duration=2.0, vmax=3.0, amax=10.0,
                 tolerance=1e-4)
    joined = tj.splice(old, at=at, task=on)
    new = joined.results[1]
    assert new.feasible and joined.within_limits and new.deviation.position <= 1e-4


def _dj(robot, q, qd, h=1e-6):
    # dJ/dt q' (the tool's acceleration at q'' = 0), by a central difference along q'
    dJ = (np.asarray(robot.jacobian(q + h * qd)) - np.asarray(robot.jacobian(q - h * qd))) / (2 * h)
    return (dJ @ qd)[:3]


def test_jerk_limited_states_below_the_bound_plan_or_are_marked_beyond_their_limits():
    # The bound is a lower bound: below it a plan may still need more jerk than jmax gives (the
    # spline turns the state over its first intervals, not at the full jerk from t = 0). Each
    # accepted state either plans within the limits and the tolerance (certified), or its plan
    # is marked beyond its limits and check() refuses it, or the search stops naming the limit.
    rng = np.random.default_rng(18)
    outcomes = {"certified": 0, "marked": 0, "stopped": 0}
    while sum(outcomes.values()) < 9:
        kind = list(PATHS)[sum(outcomes.values()) % 3]
        task, end, qd, qdd, least = _jerk_limited_case(rng, kind, 10 ** rng.uniform(-1.5, -0.5))
        if least > 0.7 * TOLERANCE:
            continue
        try:
            result = tj.optimize(_moving(task, end, qd, qdd), "sqp")
        except tj.BoundaryStateError as e:
            assert e.end == end and e.joint >= 0 and e.value > e.limit, str(e)
            outcomes["stopped"] += 1
            continue
        check = result.trajectory.check(1000.0)
        assert check.certified_deviation.position == result.deviation.position
        if result.feasible and result.deviation.position <= TOLERANCE:
            assert check.within_limits
            outcomes["certified"] += 1
        else:
            assert not check.within_limits
            outcomes["marked"] += 1
    assert outcomes["certified"] >= 1
    print(outcomes)
