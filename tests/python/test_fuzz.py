"""Property and fuzz tests (hypothesis: derandomized, no example database, bounded example
counts): every mutation of the example task files and of an exported JSON record is a ValueError, a
timejerk.Error or a valid result, never another exception; certified maxima are never below
densely sampled values on random splines, task limits and paths; UR IK from any finite seed
reaches the pose. The counts are listed in the README's "Guarantees"."""

import json
import math
import pathlib
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import timejerk
from fuzz_support import mutated_text
from timejerk import JointSpline, Robot, Task, Trajectory
from timejerk.io import export
from timejerk.io import record as record_module
from timejerk.taskfile import parse_task_file

TASKS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "tasks"
EXAMPLES = {name: (TASKS / name).read_text(encoding="utf-8")
            for name in ("paper_ur10.toml", "ur5_glue_seam.toml")}
FUZZ = settings(max_examples=150, deadline=None, database=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

ODD_NUMBERS = ["0", "-0.0", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "2147483648",
               "9223372036854775808", "1e200", "-1", "3", "7", "1000000", "0.5", "\"x\"", "[]",
               "{}", "true", "[1e300, 1e300, 1e300, 1e300]"]
ODD_TEXT = ["[", "]", "{", "}", "=", "\"", "'''", "\n", "#", ".", ",", "[[path.segments]]\n",
            "\ufeff", "\x00", "é", "[robot]\n", "type = \"arc\"\n", "urdf = \"/dev/zero\"\n",
            "x = " + "[" * 200, "a.b.c.d.e.f = 1\n"]


def _assert_certified_above_samples(task, dt):
    """The certified maxima of the trajectory are never below its 2 kHz samples."""
    checked = Trajectory(task, dt).check(2000.0)
    ev = checked.certified
    for certified, sampled in ((ev.max_velocity, checked.sampled_max_velocity),
                               (ev.max_acceleration, checked.sampled_max_acceleration),
                               (ev.max_jerk, checked.sampled_max_jerk)):
        assert np.all(np.asarray(certified) >= np.asarray(sampled) * (1 - 1e-12))


@st.composite
def mutated_task_text(draw):
    """One of the example task files, mutated (fuzz_support.mutated_text)."""
    text = draw(st.sampled_from(sorted(EXAMPLES.values())))
    return draw(mutated_text(text, ODD_NUMBERS, ODD_TEXT))


def small_sampling(text):
    """Mutations may ask for 1e5 intervals: valid, but seconds of IK each; keep N small."""
    return re.sub(r"(?m)^intervals = \d{4,}", "intervals = 200", text)


@FUZZ
@given(mutated_task_text())
def test_mutated_task_files_are_value_errors_timejerk_errors_or_tasks(text):
    try:
        loaded = parse_task_file(small_sampling(text), TASKS)
    except (ValueError, timejerk.Error):
        return
    task = loaded.task
    assert task.waypoints.shape == (task.intervals + 1, task.dof)
    assert np.isfinite(task.waypoints).all()
    assert parse_task_file(loaded.to_toml(), TASKS).task.waypoints.shape == task.waypoints.shape


@pytest.fixture(scope="module")
def record_text(tmp_path_factory):
    task = Task.paper().replace(intervals=40)
    file = tmp_path_factory.mktemp("json") / "t.json"
    export.export_json(Trajectory(task, task.uniform_dt), file)
    return file.read_text()


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers(-2**70, 2**70) | st.floats() | st.text(max_size=5),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=5), inner,
                                                                 max_size=4),
    max_leaves=20)


@FUZZ
@given(data=st.data())
def test_mutated_json_records_are_value_errors_timejerk_errors_or_trajectories(
        tmp_path_factory, record_text, data):
    record = json.loads(record_text)
    for _ in range(data.draw(st.integers(1, 3))):
        key = data.draw(st.sampled_from(sorted(record)))
        choice = data.draw(st.sampled_from(["replace", "delete", "perturb"]))
        if choice == "replace":
            record[key] = data.draw(JSON_VALUES)
        elif choice == "delete":
            del record[key]
        elif isinstance(record[key], list) and record[key]:  # one row fewer, or one replaced
            i = data.draw(st.integers(0, len(record[key]) - 1))
            if data.draw(st.booleans()):
                del record[key][i]
            else:
                record[key][i] = data.draw(JSON_VALUES)
        if not record:
            break
    text = json.dumps(record)
    if data.draw(st.booleans()):
        a = data.draw(st.integers(0, len(text)))
        text = text[:a] + data.draw(st.text(max_size=6)) + text[a + data.draw(st.integers(0, 6)):]
    file = tmp_path_factory.mktemp("fuzz") / "t.json"
    file.write_text(text, encoding="utf-8")
    for read in (record_module.read_trajectory_json, record_module.load_trajectory_json):
        try:
            out = read(file)
        except (ValueError, timejerk.Error):
            continue
        if read is record_module.read_trajectory_json:
            try:
                out.spline()
            except (ValueError, timejerk.Error):
                pass


@settings(max_examples=60, deadline=None, database=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1), intervals=st.integers(1, 6), dof=st.integers(1, 3),
       degree=st.sampled_from([3, 5, 7]), scale=st.floats(1e-3, 1e3))
def test_certified_spline_maxima_are_never_below_dense_samples(seed, intervals, dof, degree,
                                                               scale):
    rng = np.random.default_rng(seed)
    waypoints = rng.uniform(-3, 3, (intervals + 1, dof))
    dt = scale * rng.uniform(0.05, 1.0, intervals)
    spline = JointSpline(waypoints, dt, degree)
    t = np.linspace(0.0, spline.duration, 4001)
    for derivative in range(1, 4):
        sampled = np.abs(spline.evaluate(t, derivative)).max(axis=0)
        certified = spline.max_abs(derivative)
        assert np.all(certified >= sampled * (1 - 1e-12) - 1e-300), (derivative, certified,
                                                                     sampled)


@settings(max_examples=30, deadline=None, database=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1), intervals=st.integers(8, 40),
       vmax=st.floats(0.2, 3.0), amax=st.floats(0.5, 6.0), jmax=st.floats(2.0, 60.0),
       degree=st.sampled_from([3, 5, 7]), duration=st.floats(5.0, 40.0))
def test_certified_task_maxima_are_never_below_dense_samples(seed, intervals, vmax, amax, jmax,
                                                             degree, duration):
    task = Task.paper().replace(intervals=intervals, vmax=vmax, amax=amax, jmax=jmax,
                                max_joint_step=3.0, degree=degree, duration=duration)
    dt = task.uniform_dt * np.random.default_rng(seed).uniform(0.3, 2.0, intervals)
    _assert_certified_above_samples(task, dt)


@settings(max_examples=200, deadline=None, database=None, derandomize=True)
@given(seed=st.integers(0, 2**32 - 1), joint=st.integers(0, 5), exponent=st.floats(0, 308),
       negative=st.booleans(), arm=st.sampled_from(["ur3", "ur5", "ur10", "ur3e", "ur16e"]))
def test_ik_from_any_finite_seed_reaches_the_pose(seed, joint, exponent, negative, arm):
    robot = getattr(Robot, arm)()
    q = np.random.default_rng(seed).uniform(-math.pi, math.pi, 6)
    pose = robot.fk(q)
    start = q.copy()
    start[joint] = (-1 if negative else 1) * 10.0 ** exponent
    assume(math.isfinite(start[joint]))
    solution = robot.ik(pose, start)
    error = robot.fk(solution) - pose
    assert np.abs(error).max() <= 1e-9


@settings(max_examples=25, deadline=None, database=None, derandomize=True,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(seed=st.integers(0, 2**32 - 1), vmax=st.floats(0.3, 3.0), amax=st.floats(0.5, 6.0),
       degree=st.sampled_from([3, 5, 7]), intervals=st.integers(10, 40))
def test_certified_maxima_on_random_paths_are_never_below_dense_samples(seed, vmax, amax,
                                                                        degree, intervals):
    """A random line then a random arc by centre from the paper's start pose (UR10)."""
    rng = np.random.default_rng(seed)
    paper = Task.paper()
    start = paper.path.segments[0].start
    down = paper.path.segments[0].start_orientation
    end = start + rng.uniform(-0.12, 0.12, 3)
    tangent = (end - start) / np.linalg.norm(end - start)
    normal = np.cross(tangent, rng.normal(size=3))  # an arc tangent to the line at its end
    centre = end + rng.uniform(0.03, 0.15) * np.cross(normal, tangent) / np.linalg.norm(normal)
    try:
        path = timejerk.Path([
            timejerk.Line(start, end, down),
            timejerk.Arc.from_center(centre, normal, rng.uniform(0.3, 2.0), end, down)])
        task = Task(paper.robot, path, paper.initial_configuration, intervals=intervals,
                    duration=float(rng.uniform(8.0, 30.0)), vmax=vmax, amax=amax,
                    jmax=float(rng.uniform(5.0, 50.0)), degree=degree, max_joint_step=3.0)
    except timejerk.Error:  # unreachable: another example
        assume(False)
    dt = task.uniform_dt * rng.uniform(0.3, 2.0, intervals)
    _assert_certified_above_samples(task, dt)
