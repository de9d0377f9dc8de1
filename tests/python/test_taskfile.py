"""Task files: the paper's file equals Task.paper(), round trips, semantics against the core API
built directly (SciPy for roll-pitch-yaw), and every validation message."""

import importlib.util
import math
import os
import pathlib
import re
import textwrap

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import timejerk
from timejerk import Arc, Line, Path, Robot, Task
from timejerk.rotations import quaternion_to_rpy, rpy_to_quaternion
from timejerk import taskfile
from timejerk.taskfile import TaskFile, dump_task, load_task, load_task_file, parse_task_file

ROOT = pathlib.Path(__file__).resolve().parents[2]
TASKS = ROOT / "examples" / "tasks"
UR10_URDF = ROOT / "third_party" / "ur10" / "ur10.urdf"
SETTINGS = ("intervals", "duration", "accel_fraction", "jerk_fraction", "a", "b", "degree",
            "max_joint_step")

# A small valid task: a line, an arc by centre-axis-angle, an arc through a via point (the same
# circle continued), all on the table of Task.paper().
BASE = """
[robot]
model = "ur10"
initial_configuration = [2.02, -0.85, 1.62, 0.81, 1.57, 0.45]

[[path.segments]]
type = "line"
start = [0.45, -0.56, 0.10]
end = [0.60, -0.56, 0.10]
rpy_deg = [180, 0, 0]

[[path.segments]]
type = "arc"
center = [0.60, -0.31, 0.10]
axis = [0, 0, 1]
angle_deg = 45
end_rpy_deg = [180, 0, 20]

[[path.segments]]
type = "arc"
via = [0.8309698831278217, -0.40567085809127245, 0.10]
end = [0.85, -0.31, 0.10]

[timing]
intervals = 20
duration = 6.0

[limits]
vmax = [1, 1, 1, 2, 2, 2]
amax = 2.0
"""


def same_task(a, b, tol=1e-12):
    for name in SETTINGS:
        assert getattr(a, name) == getattr(b, name), name
    for name in ("vmax", "amax", "initial_configuration"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert (a.jmax is None) == (b.jmax is None)
    if a.jmax is not None:
        np.testing.assert_array_equal(a.jmax, b.jmax)
    assert a.robot.name == b.robot.name and len(a.path.segments) == len(b.path.segments)
    assert a.waypoints.shape == b.waypoints.shape
    assert np.abs(a.waypoints - b.waypoints).max() <= tol


def quat_deg(rpy_deg):
    return Rotation.from_euler("xyz", rpy_deg, degrees=True).as_quat()


# ---- the paper's file ----

def test_paper_file_equals_task_paper(paper):
    from_file = load_task(TASKS / "paper_ur10.toml")
    same_task(from_file, paper)
    assert np.array_equal(from_file.waypoints, paper.waypoints)  # in fact bit for bit
    optimizer = load_task_file(TASKS / "paper_ur10.toml").optimizer
    assert optimizer == {"method": "hpso", "seed": 0, "particles": 100, "iterations": 400,
                         "threads": 2}


def test_paper_file_is_current():
    spec = importlib.util.spec_from_file_location("make_paper", TASKS / "make_paper_ur10.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert (TASKS / "paper_ur10.toml").read_text(encoding="utf-8") == module.paper_toml(), \
        "stale: run python examples/tasks/make_paper_ur10.py"


@pytest.mark.parametrize("file", sorted(TASKS.glob("*.toml")), ids=lambda p: p.name)
def test_example_tasks_load_validate_and_round_trip(file):
    loaded = load_task_file(file)
    task = loaded.task
    assert task.objective.evaluate(task.uniform_dt).feasible
    again = parse_task_file(loaded.to_toml())
    same_task(again.task, task)
    assert again.optimizer == loaded.optimizer


# ---- round trips ----

def test_paper_round_trip_is_exact_and_idempotent(tmp_path, paper):
    text = dump_task(paper)
    file = tmp_path / "t.toml"
    file.write_text(text)
    back = load_task(str(file))
    same_task(back, paper, tol=0.0)
    assert dump_task(back) == text
    assert "[optimizer]" not in text  # a bare Task has no optimiser settings


def random_task(rng):
    """A tangent-continuous chain of lines and arcs (both arc forms) near a reachable pose of
    a random UR arm, random orientations and settings, built with the core API directly."""
    robot = getattr(Robot, rng.choice(["ur5", "ur10", "ur5e", "ur10e", "ur16e"]))()
    p = np.array([rng.uniform(0.3, 0.5), rng.uniform(-0.3, 0.3), rng.uniform(0.05, 0.3)])
    q = Rotation.from_euler("xyz", [180, 0, rng.uniform(-90, 90)], degrees=True)
    heading = np.array([1.0, rng.uniform(-0.5, 0.5), rng.uniform(-0.2, 0.2)])
    heading /= np.linalg.norm(heading)
    segments = []
    for k in range(rng.integers(1, 5)):
        q1 = q * Rotation.from_rotvec(rng.normal(0, 0.1, 3))
        kind = rng.choice(["line", "center", "via"])
        if kind == "line":
            end = p + rng.uniform(0.02, 0.1) * heading
            seg = Line(p, end, q.as_quat(), q1.as_quat())
        else:
            axis = np.cross(heading, rng.normal(size=3))
            axis /= np.linalg.norm(axis)
            radius, angle = rng.uniform(0.05, 0.15), rng.uniform(0.2, 1.0)
            seg = Arc.from_center(p + radius * np.cross(axis, heading), axis, angle, p,
                                  q.as_quat(), q1.as_quat())
            if kind == "via":
                seg = Arc(p, seg.via, seg.end, q.as_quat(), q1.as_quat())
        segments.append(seg)
        p, q, heading = np.asarray(seg.end), q1, np.asarray(seg.tangent(seg.length))
    path = Path(segments)
    first = np.eye(4)
    first[:3, :3], first[:3, 3] = Rotation.from_quat(segments[0].start_orientation).as_matrix(), \
        segments[0].start
    q0 = robot.ik(first)[rng.integers(0, 8) % len(robot.ik(first))]
    settings = dict(intervals=int(rng.integers(5, 40)), duration=float(rng.uniform(2, 20)),
                    accel_fraction=float(rng.uniform(0.1, 0.45)),
                    jerk_fraction=float(rng.uniform(0.1, 0.5)),
                    vmax=rng.uniform(0.5, 3, 6) if rng.random() < 0.5 else float(rng.uniform(1, 2)),
                    amax=float(rng.uniform(1, 5)), a=float(rng.uniform(0, 1)),
                    b=float(rng.uniform(0, 1)), degree=int(rng.choice([3, 5, 7])),
                    max_joint_step=1.0)
    if rng.random() < 0.5:
        settings["jmax"] = rng.uniform(5, 50, 6)
    return Task(robot, path, q0, **settings)


def test_random_tasks_round_trip_exactly():
    rng = np.random.default_rng(11)
    checked = vias = 0
    while checked < 40:
        try:
            task = random_task(rng)
        except timejerk.UnreachableError:
            continue
        text = dump_task(task)
        vias += text.count("via = ")
        back = parse_task_file(text).task
        same_task(back, task)
        for a, b in zip(task.path.segments, back.path.segments):
            for key in ("start", "end", "start_orientation", "end_orientation"):
                assert np.abs(np.asarray(getattr(a, key)) - getattr(b, key)).max() <= 1e-15
        assert dump_task(back) == text
        checked += 1
    assert vias > 0  # the via-point form is exercised too


def test_file_semantics_match_the_core_api():
    """rpy_deg is R = Rz Ry Rx (SciPy's extrinsic "xyz"), start and orientation default to the
    previous end, angle_deg is degrees, via arcs pass through the via point."""
    task = parse_task_file(BASE).task
    o0, o1 = quat_deg([180, 0, 0]), quat_deg([180, 0, 20])
    line = Line([0.45, -0.56, 0.10], [0.60, -0.56, 0.10], o0)
    arc = Arc.from_center([0.60, -0.31, 0.10], [0, 0, 1], math.pi / 4, line.end, o0, o1)
    via = Arc(arc.end, [0.8309698831278217, -0.40567085809127245, 0.10], [0.85, -0.31, 0.10], o1)
    direct = Task(Robot.ur10(), Path([line, arc, via]), [2.02, -0.85, 1.62, 0.81, 1.57, 0.45],
                  intervals=20, duration=6.0, vmax=[1, 1, 1, 2, 2, 2], amax=2.0)
    same_task(task, direct)
    np.testing.assert_allclose(task.vmax, [1, 1, 1, 2, 2, 2])
    assert task.jmax is None and task.degree == 7 and task.a == 0.9  # Task's defaults


def test_rpy_radians_and_quaternion_forms_agree():
    rpy = BASE.replace("rpy_deg = [180, 0, 0]", f"rpy = [{math.pi!r}, 0, 0]")
    quat = BASE.replace("rpy_deg = [180, 0, 0]", "orientation = [2.0, 0, 0, 0]")  # normalised
    reference = parse_task_file(BASE).task
    same_task(parse_task_file(rpy).task, reference)
    same_task(parse_task_file(quat).task, reference)


def test_rpy_conversions_against_scipy():
    rng = np.random.default_rng(3)
    rpy = np.column_stack([rng.uniform(-np.pi, np.pi, 2000), rng.uniform(-1.5, 1.5, 2000),
                           rng.uniform(-np.pi, np.pi, 2000)])
    for angles in rpy:
        q = rpy_to_quaternion(angles)
        ref = Rotation.from_euler("xyz", angles).as_quat()
        assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) < 1e-15
        assert np.abs(quaternion_to_rpy(q) - Rotation.from_quat(q).as_euler("xyz")).max() < 1e-9
    for pitch in (math.pi / 2, -math.pi / 2):  # gimbal lock: the rotation is what must agree
        q = rpy_to_quaternion([0.3, pitch, -1.1])
        back = Rotation.from_euler("xyz", quaternion_to_rpy(q))
        assert (back.inv() * Rotation.from_quat(q)).magnitude() < 1e-7


def test_urdf_robot_path_is_relative_to_the_task_file(tmp_path):
    relative = os.path.relpath(UR10_URDF, tmp_path)
    text = BASE.replace('model = "ur10"',
                        f'urdf = "{relative}"\nbase = "base_link"\ntip = "tool0"')
    file = tmp_path / "urdf_task.toml"
    file.write_text(text)
    loaded = load_task_file(file)
    assert not loaded.task.robot.has_analytic_ik and loaded.robot["urdf"] == str(UR10_URDF)
    builtin = parse_task_file(BASE).task
    assert np.abs(loaded.task.waypoints - builtin.waypoints).max() < 1e-7  # numeric IK
    same_task(parse_task_file(loaded.to_toml()).task, loaded.task)
    with pytest.raises(ValueError, match=r"^robot: task.robot \('ur10'\) comes from a URDF"):
        dump_task(loaded.task)
    missing = text.replace(relative, "missing.urdf")
    with pytest.raises(ValueError, match="^robot.urdf: no such file 'missing.urdf' "):
        parse_task_file(missing, base_dir=tmp_path)


def test_the_documented_example_is_a_valid_task():
    doc = taskfile.__doc__
    loaded = parse_task_file(textwrap.dedent(doc[doc.index("::\n\n") + 4:doc.index("\nRules.")]))
    assert len(loaded.task.path.segments) == 3 and loaded.optimizer["method"] == "hpso"
    np.testing.assert_array_equal(loaded.task.amax, [2, 2, 2, 3, 3, 3])
    assert loaded.task.objective.evaluate(loaded.task.uniform_dt).feasible


def test_optimizer_table_round_trips_with_enum_options():
    text = BASE + '\n[optimizer]\nmethod = "PSO"\ninitialization = "box"\nc1 = 1.2\nbox_hi = 1.5\n'
    loaded = parse_task_file(text)
    assert loaded.optimizer == {"method": "pso", "initialization": "box", "c1": 1.2,
                                "box_hi": 1.5}
    assert parse_task_file(loaded.to_toml()).optimizer == loaded.optimizer
    enum = TaskFile(loaded.task, {"initialization": timejerk.Initialization.around}, loaded.robot)
    assert parse_task_file(enum.to_toml()).optimizer == {"initialization": "around"}


def test_task_file_optimize_uses_the_optimizer_table():
    text = BASE + '\n[optimizer]\nmethod = "pso"\nseed = 5\nparticles = 12\niterations = 4\n'
    loaded = parse_task_file(text)
    result = loaded.optimize()
    assert (result.method.name, result.seed, result.iterations) == ("pso", 5, 4)
    assert result.evaluations == 12 * 4
    assert loaded.optimize(seed=6, method="uniform").method.name == "uniform"


# ---- validation messages ----

def edit(old, new):
    assert old in BASE, old
    return BASE.replace(old, new, 1)


COLLINEAR = edit("via = [0.8309698831278217, -0.40567085809127245, 0.10]",
                 "via = [0.81338834764831845, -0.39838834764831845, 0.10]")

MESSAGES = [
    (COLLINEAR, "path.segments[2].via is collinear with start and end (sine of the angle at "
                "via "),
    (edit("vmax = [1, 1, 1, 2, 2, 2]", "vmax = [1, 1, 1, -1, 2, 2]"),
     "limits.vmax[3] must be > 0, got -1"),
    (edit("amax = 2.0", "amax = 0.0"), "limits.amax must be > 0, got 0.0"),
    (edit("amax = 2.0", "amax = inf"), "limits.amax must be finite, got inf"),
    (edit("amax = 2.0", "amax = [2, 2]"),
     "limits.amax must be one number or 6 (one per joint), got 2"),
    (edit("duration = 6.0", "duraton = 6.0"),
     "unknown key `timing.duraton`; did you mean `timing.duration`?"),
    (edit("[limits]", "[limit]"), "unknown key `limit`; did you mean `limits`?"),
    (edit("center = [0.60", "centre = [0.60"),
     "unknown key `path.segments[1].centre`; did you mean `path.segments[1].center`?"),
    (edit("amax = 2.0", "amax = 2.0\ndegree = 5"),
     "unknown key `limits.degree`; it belongs in [objective]"),
    (BASE + "\n[optimizer]\npartciles = 10\n",
     "unknown key `optimizer.partciles`; did you mean `optimizer.particles`?"),
    (edit("start = [0.45, -0.56, 0.10]\n", ""),
     "path.segments[0].start is required on the first segment"),
    (edit("rpy_deg = [180, 0, 0]\n", ""),
     "path.segments[0].orientation is required on the first segment"),
    (edit("intervals = 20", "intervals = 20.5"), "timing.intervals must be an integer, got a float 20.5"),
    (edit("duration = 6.0", 'duration = "6"'),
     "timing.duration must be a number, got a string '6'"),
    # every number through timejerk.io.values: within float range, no booleans, key path named
    (edit("duration = 6.0", "duration = 1" + "0" * 400),
     "timing.duration must be a number within float range (|x| <= 1.8e308), got 1000"),
    (edit("intervals = 20", "intervals = 1" + "0" * 400),
     "timing.intervals must be an integer in [-2147483648, 2147483647], got 1000"),
    (edit("vmax = [1, 1, 1, 2, 2, 2]", "vmax = [1, true, 1, 2, 2, 2]"),
     "limits.vmax[1] must be a number, got a boolean True"),
    (edit("amax = 2.0", "amax = false"), "limits.amax must be a number, got a boolean False"),
    (edit("start = [0.45, -0.56, 0.10]", "start = [0.45, -0.56, 1" + "0" * 400 + "]"),
     "path.segments[0].start[2] must be a number within float range"),
    (edit("angle_deg = 45", "angle_deg = nan"), "path.segments[1].angle_deg must be finite, got nan"),
    (edit("start = [0.45, -0.56, 0.10]", "start = [0.45, -0.56]"),
     "path.segments[0].start must have 3 entries, got 2"),
    (edit("end = [0.60, -0.56, 0.10]", 'end = "far"'),
     "path.segments[0].end must be a list of 3 numbers, got 'far'"),
    (edit("initial_configuration = [2.02,", 'initial_configuration = [true,'),
     "robot.initial_configuration[0] must be a number, got a boolean True"),
    (edit("initial_configuration = [2.02, -0.85, 1.62, 0.81, 1.57, 0.45]",
          "initial_configuration = [2.02, -0.85]"),
     "robot.initial_configuration must have 6 entries, got 2"),
    (edit('model = "ur10"', 'model = "ur11"'),
     "robot.model must be one of ur3, ur5, ur10, ur3e, ur5e, ur10e, ur16e (or give `urdf`), "
     "got 'ur11'; did you mean"),
    (edit('model = "ur10"', "model = [" + ", ".join(["10"] * 1000) + "]"),  # shown, cut short
     "robot.model must be a non-empty string, got [10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10,"
     " ...]"),
    (edit('model = "ur10"', 'model = "ur10"\nurdf = "x.urdf"'),
     "[robot] needs either `model` (a built-in arm) or `urdf`, `base` and `tip`, not both"),
    (edit('model = "ur10"', 'urdf = "x.urdf"\nbase = "base_link"'),
     "robot.tip is required with `urdf`"),
    (edit('type = "line"', 'type = "spline"'),
     "path.segments[0].type must be \"line\" or \"arc\", got 'spline'"),
    (edit("end = [0.60, -0.56, 0.10]", "end = [0.60, -0.56, 0.10]\nvia = [0.5, -0.5, 0.1]"),
     "path.segments[0].via is not used by a line (start, end)"),
    (edit("angle_deg = 45", "angle_deg = 45\nend = [1, 1, 1]"),
     "path.segments[1].end is not used by an arc by centre, axis and angle"),
    (edit("angle_deg = 45", "angle_deg = 45\nangle = 0.7"),
     "path.segments[1]: give `angle` [rad] or `angle_deg`, not both"),
    (edit("angle_deg = 45", "angle_deg = 0"),
     "path.segments[1].angle_deg must satisfy 0 < |angle_deg| < 360, got 0"),
    (edit("angle_deg = 45", "angle = -7.0"),
     "path.segments[1].angle must satisfy 0 < |angle| < 2 pi, got -7.0"),
    (edit("axis = [0, 0, 1]", "axis = [0, 0, 0]"),
     "path.segments[1].axis must be non-zero, got norm 0"),
    (edit("rpy_deg = [180, 0, 0]", "rpy_deg = [180, 0, 0]\norientation = [1, 0, 0, 0]"),
     "path.segments[0]: give one of `orientation`, `rpy_deg`, not several"),
    (edit("rpy_deg = [180, 0, 0]", "orientation = [0, 0, 0, 0]"),
     "path.segments[0].orientation must be a quaternion [x, y, z, w] with non-zero norm"),
    (edit("end = [0.60, -0.56, 0.10]", "end = [0.45, -0.56, 0.10]"),
     "path.segments[0].end coincides with start (0 m apart"),
    (edit("type = \"arc\"\ncenter", "type = \"arc\"\nstart = [0.601, -0.56, 0.10]\ncenter"),
     "path.segments[0] -> path.segments[1]: start is 0.001 m from the end of the previous "
     "segment (at most 1e-09 m allowed); omit its `start`"),
    (edit("axis = [0, 0, 1]", "axis = [0, 0, -1]"),
     "path.segments[0] -> path.segments[1]: tangent turns 180 deg"),
    (edit("amax = 2.0", "amax = 2.0\nmax_joint_step = -1"),
     "limits.max_joint_step must be finite and > 0, got -1"),
    (BASE + "\n[objective]\ndegree = 4\n", "objective.degree must be 3, 5 or 7, got 4"),
    (edit("duration = 6.0", "duration = 6.0\naccel_fraction = 0.7"), "timing.accel_fraction"),
    (BASE + '\n[optimizer]\nmethod = "ga"\n',
     "optimizer.method must be \"uniform\", \"pso\", \"hpso\", \"sqp\" or \"hpso+sqp\", got 'ga'"),
    (BASE + "\n[optimizer]\nseed = -1\n", "optimizer.seed must be in [0, 2**64), got -1"),
    (BASE + "\n[optimizer]\nparticles = 0\n", "optimizer.particles must be >= 1, got 0"),
    (BASE + '\n[optimizer]\ninitialization = "boxx"\n',
     "optimizer.initialization must be one of"),
    (BASE + '\n[optimizer]\nparticles = "many"\n', "optimizer.particles must be an integer, got 'many'"),
    (BASE + "\n[optimizer]\nc1 = [1]\n", "optimizer.c1 must be a number, got [1]"),
    (BASE + "\n[optimizer]\nbox_lo = 3.0\n",
     "optimizer.box_hi must be > box_lo, got box_lo = 3, box_hi = 2"),
    (BASE + '\n[optimizer]\nmethod = "hpso"\nparticles = 10\nsubgroups = 20\n',
     "optimizer.subgroups must be <= particles (10), got 20"),
    (BASE + "\n[optimizer]\nseed = 1.0\n", "optimizer.seed must be an integer, got 1.0"),
    (BASE + "\n[optimizer]\nseed = true\n", "optimizer.seed must be an integer, got True"),
    (BASE + "\n[optimizer]\ninitialization = 1\n",
     "optimizer.initialization must be one of box, box_with_baseline, around, got 1"),
    ("robot = \"ur10\"\n", "`robot` must be a table ([robot]), got 'ur10'"),
    (BASE.replace("[robot]", "[robot"), "not valid TOML: "),
    ("[timing]\nintervals = 3\n", "[robot] is required"),
    (BASE[:BASE.index("[[path.segments]]")], "path.segments is required"),
]


@pytest.mark.parametrize("text, message", MESSAGES, ids=[m[:40] for _, m in MESSAGES])
def test_validation_message(text, message):
    with pytest.raises(ValueError) as info:
        parse_task_file(text)
    assert not isinstance(info.value, timejerk.Error)
    assert str(info.value).startswith(message), str(info.value)


def test_optimizer_table_is_checked_for_the_method_it_names():
    # subgroups <= particles binds HPSO only; PSO runs with any swarm size >= 1
    pso = parse_task_file(BASE + '\n[optimizer]\nmethod = "pso"\nparticles = 3\n')
    assert pso.optimizer == {"method": "pso", "particles": 3}
    assert pso.optimize(iterations=2).iterations == 2
    with pytest.raises(ValueError, match=re.escape("optimizer.subgroups must be <= particles (3)")):
        parse_task_file(BASE + '\n[optimizer]\nmethod = "hpso"\nparticles = 3\n')


def test_unreachable_path_names_the_segment_and_stays_unreachable_error():
    text = edit("end = [0.85, -0.31, 0.10]\n", "end = [0.85, -0.31, 0.10]\n\n"
                "[[path.segments]]\ntype = \"line\"\nend = [0.85, 2.5, 0.10]\n")
    text = text.replace("intervals = 20", "intervals = 400")
    with pytest.raises(timejerk.UnreachableError) as info:
        parse_task_file(text)
    match = re.match(r"^path\.segments\[3\]: waypoint \d+ of 0\.\.400 \(s = ([0-9.]+) m\): ",
                     str(info.value))
    assert match, str(info.value)
    first_three = sum(seg.length for seg in parse_task_file(BASE).task.path.segments)
    assert float(match.group(1)) > first_three  # the waypoint does lie on segment 3


def test_from_toml_keeps_the_exception_types(tmp_path):
    file = tmp_path / "bad.toml"
    file.write_text(COLLINEAR)
    with pytest.raises(ValueError, match=re.escape("path.segments[2].via is collinear with start and end")):
        load_task(file)
    with pytest.raises(FileNotFoundError):
        load_task(tmp_path / "missing.toml")


def test_position_limits_a_task_file_cannot_keep_are_refused_not_dropped(paper):
    # Tighter position limits than the robot's come from a joint_limits.yaml (or
    # position_limits=) that the Task does not keep: dumping must not silently lose them.
    q = np.asarray(paper.waypoints)
    limits = np.column_stack([q.min(0) - 0.5, q.max(0) + 0.5])
    tight = paper.replace(position_limits=limits)
    assert np.array_equal(tight.position_limits, np.column_stack([
        np.maximum(limits[:, 0], paper.robot.position_limits[:, 0]),
        np.minimum(limits[:, 1], paper.robot.position_limits[:, 1])]))
    with pytest.raises(ValueError, match="limits: the task's position limits are tighter"):
        dump_task(tight)
    # the robot's own limits round-trip as before
    dump_task(paper)
