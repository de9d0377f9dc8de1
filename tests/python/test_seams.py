"""The seams between the layers (issue 10): no import cycle, the core does not import Python, no
regular expression reads the core's messages, every default lives once, errors carry fields,
ParticleSwarm never changes the caller's objects, and the runtime needs neither SciPy nor pytest.
"""

import ast
import inspect
import pathlib
import subprocess
import sys
import tomllib

import numpy as np
import pytest

import timejerk as tj
from timejerk import _core, planning
from timejerk.cli.main import build_parser

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "python" / "timejerk"


# ---- imports ----

def _module_name(file: pathlib.Path) -> str:
    parts = list(file.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(file: pathlib.Path) -> set[str]:
    """The timejerk modules `file` imports, anywhere in it (also inside functions)."""
    name = _module_name(file)
    package = name if file.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.walk(ast.parse(file.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("timejerk")}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            if not base.startswith("timejerk"):
                continue
            for alias in node.names:  # `from . import x` may name a module
                candidate = f"{base}.{alias.name}"
                found.add(candidate if _is_module(candidate) else base)
    return {m for m in found if m != name and m != "timejerk._core"}


def _is_module(name: str) -> bool:
    path = PACKAGE.parent.joinpath(*name.split("."))
    return any(path.with_suffix(ext).exists() for ext in (".py", ".pyi")) or \
        (path / "__init__.py").exists()


def import_graph() -> dict[str, set[str]]:
    return {_module_name(f): _imports(f) for f in PACKAGE.rglob("*.py")}


def test_the_import_graph_has_no_cycle():
    graph = import_graph()
    assert "timejerk.taskfile.schema" in graph and "timejerk.paper.reproduce" in graph
    # A package's __init__ may re-export its modules; the modules must not import one another
    # in a circle (the package itself counts as its __init__).
    state: dict[str, int] = {}

    def visit(node: str, trail: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                raise AssertionError("import cycle: " + " -> ".join(trail + [node, nxt]))
            if nxt not in state:
                visit(nxt, trail + [node])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [])


def test_the_taskfile_schema_is_a_leaf_and_the_library_does_not_import_the_paper():
    graph = import_graph()
    assert not {m for m in graph["timejerk.taskfile.schema"] if m.startswith("timejerk.taskfile")}
    for module in ("timejerk.taskfile.path", "timejerk.taskfile.writer"):
        assert {m for m in graph[module] if m.startswith("timejerk.taskfile")} == \
            {"timejerk.taskfile.schema"}, module
    library = [m for m in graph if not m.startswith("timejerk.paper") and not m.startswith("timejerk.cli")]
    for module in library:
        assert not any(m.startswith("timejerk.paper") for m in graph[module]), module


def test_each_module_imports_alone_in_a_fresh_interpreter():
    names = sorted(import_graph())
    code = ("import importlib, sys\n"
            f"for name in {names!r}:\n"
            "    for m in [m for m in sys.modules if m.startswith('timejerk')]:\n"
            "        del sys.modules[m]\n"
            "    importlib.import_module(name)\n"
            "print('ok')\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr


def test_the_bindings_do_not_import_python(paper):
    for source in (ROOT / "cpp").rglob("*.[ch]pp"):
        assert 'module_::import("timejerk' not in source.read_text(), source
    # The task-file methods are attached above the core and stay public.
    assert tj.Task.from_toml(ROOT / "examples" / "tasks" / "paper_ur10.toml").intervals == 100
    assert paper.to_toml().startswith("[robot]")


def test_no_regular_expression_reads_the_core_messages():
    for file in PACKAGE.rglob("*.py"):
        tree = ast.parse(file.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                assert "re" not in {a.name for a in node.names}, file
            elif isinstance(node, ast.ImportFrom):
                assert node.module != "re", file


# ---- one source for options and defaults ----

def test_optimize_without_arguments_is_plan_options_defaults(paper):
    defaults = tj.SwarmOptions()
    plan = tj.PlanOptions()
    signature = inspect.signature(tj.optimize)
    for p in signature.parameters.values():  # no number repeated in the signature
        assert p.default in (inspect.Parameter.empty, None, False), p
    r = tj.optimize(paper)
    direct = _core.optimize(paper, plan)
    assert r.method == plan.method == defaults.method == tj.Method.hpso
    assert r.iterations == defaults.iterations and r.seed == defaults.seed
    assert r.evaluations == defaults.particles * defaults.iterations
    np.testing.assert_array_equal(r.dt, direct.dt)
    np.testing.assert_array_equal(r.history, direct.history)
    assert np.all(r.dt >= plan.box_lo * paper.uniform_dt[0] - 1e-15)
    assert np.all(r.dt <= plan.box_hi * paper.uniform_dt[0] + 1e-15)
    # The options fields, read back from the struct, equal the keyword defaults everywhere.
    assert repr(planning.plan_options()) == repr(plan)
    assert repr(tj.SwarmOptions(**{k: getattr(defaults, k) for k in planning.SWARM_OPTIONS})) \
        == repr(defaults)
    rep = build_parser().parse_args(["reproduce"])
    assert (rep.particles, rep.iterations, rep.threads) == \
        (defaults.particles, defaults.iterations, defaults.threads)


def test_options_are_set_by_name_and_enum_fields_take_names():
    o = tj.SwarmOptions(particles=7, initialization="box", boundary=tj.BoundaryHandling.reflect)
    assert (o.particles, o.initialization, o.boundary) == \
        (7, tj.Initialization.box, tj.BoundaryHandling.reflect)
    assert eval(repr(o), vars(tj)) == o
    with pytest.raises(tj.ArgumentError) as info:
        tj.SwarmOptions(particles=0)
    assert (info.value.argument, info.value.reason) == ("particles", "must be >= 1, got 0")
    with pytest.raises(ValueError, match="unknown swarm option 'partcles'"):
        tj.SwarmOptions(partcles=3)
    with pytest.raises(ValueError, match="SwarmOptions.method must be pso or hpso"):
        tj.ParticleSwarm(method=tj.Method.uniform)


# ---- ParticleSwarm(options, **kw) changes nothing of the caller's (issue 9, item 3) ----

def test_particle_swarm_keywords_do_not_change_the_shared_default():
    before = repr(tj.ParticleSwarm().options)
    assert tj.ParticleSwarm(particles=5).options.particles == 5
    assert tj.ParticleSwarm().options.particles == tj.SwarmOptions().particles == 100
    assert repr(tj.ParticleSwarm().options) == before


def test_particle_swarm_keywords_do_not_change_the_callers_options():
    mine = tj.SwarmOptions(seed=4)
    swarm = tj.ParticleSwarm(mine, particles=7)
    assert swarm.options.particles == 7 and swarm.options.seed == 4
    assert mine.particles == 100 and mine.seed == 4
    swarm.options.particles = 9  # `options` is a copy, too
    assert swarm.options.particles == 7


def test_a_failed_construction_leaves_nothing_changed():
    mine = tj.SwarmOptions()
    for bad in (dict(particles=2), dict(particles=10, subgroups=20), dict(particles="x")):
        with pytest.raises(ValueError):
            tj.ParticleSwarm(**bad)
        with pytest.raises(ValueError):
            tj.ParticleSwarm(mine, **bad)
    assert repr(mine) == repr(tj.SwarmOptions())
    assert repr(tj.ParticleSwarm().options) == repr(tj.SwarmOptions())


# ---- structured errors ----

def test_argument_errors_carry_the_argument(paper):
    with pytest.raises(tj.ArgumentError) as info:
        tj.Line([0, float("nan"), 0], [1, 0, 0])
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.argument, e.element, e.reason, e.segment) == ("start", "[1]", "must be finite, got nan",
                                                           None)
    assert str(e) == "Line: start[1] must be finite, got nan"
    with pytest.raises(tj.ArgumentError) as info:
        tj.Arc([0, 0, 0], [1, 1, 1], [2, 2, 2])
    assert info.value.argument == "via"
    with pytest.raises(tj.ArgumentError) as info:
        paper.replace(vmax=[1, 1, 1, -1, 1, 1])
    assert (info.value.argument, info.value.element) == ("vmax", "[3]")


def test_junction_errors_carry_the_segment():
    with pytest.raises(tj.ArgumentError) as info:
        tj.Path([tj.Line([0, 0, 0], [1, 0, 0]), tj.Line([1, 0, 0], [2, 0, 0]),
                 tj.Line([2, 0, 0], [2, 1, 0])])
    assert (info.value.segment, info.value.argument) == (2, "tangent")
    with pytest.raises(tj.ArgumentError) as info:
        tj.Path([tj.Line([0, 0, 0], [1, 0, 0]), tj.Line([1, 1e-3, 0], [2, 0, 0])])
    assert (info.value.segment, info.value.argument) == (1, "start")


def test_unreachable_errors_carry_waypoint_joint_and_segment():
    robot = tj.Robot.ur10()
    down = [1.0, 0.0, 0.0, 0.0]
    path = tj.Path([tj.Line([0.5, -0.3, 0.2], [0.5, 0.3, 0.2], down),
                    tj.Line([0.5, 0.3, 0.2], [0.5, 3.0, 0.2], down)])
    q0 = robot.ik(path.pose(0.0))[0]
    with pytest.raises(tj.UnreachableError) as info:
        tj.Task(robot, path, q0, intervals=40)
    e = info.value
    assert e.segment == 1 and 0 < e.waypoint <= 40
    lengths = np.cumsum([seg.length for seg in path.segments])
    # The waypoint lies on the segment named: its arc length is past the first segment's end.
    scale = tj.SCurve.with_duration(path.length, 20.0, 0.25, 1 / 3)
    assert scale.evaluate(20.0 * e.waypoint / 40).position > lengths[0]
    assert e.joint is None or 0 <= e.joint < 6


# ---- the runtime without SciPy and pytest ----

def test_runtime_dependencies_exclude_scipy_and_pytest():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    runtime = " ".join(project["dependencies"]).lower()
    assert "scipy" not in runtime and "pytest" not in runtime
    assert not (PACKAGE / "reference.py").exists()
    assert "BenchmarkFunction" not in tj.__all__ and not hasattr(tj, "BenchmarkFunction")


BLOCK = ("import sys\n"
         "class Block:\n"
         "    def find_spec(self, name, path=None, target=None):\n"
         "        if name.split('.')[0] in ('scipy', 'pytest'):\n"
         "            raise ImportError('blocked: ' + name)\n"
         "sys.meta_path.insert(0, Block())\n")


def test_import_and_commands_work_without_scipy_and_pytest(tmp_path):
    task = ROOT / "examples" / "tasks" / "ur5_glue_seam.toml"
    code = BLOCK + (
        "import timejerk, timejerk.taskfile, timejerk.io.export, timejerk.paper.reproduce\n"
        "from timejerk import cli\n"
        f"assert cli.main(['validate', {str(task)!r}]) == 0\n"
        f"assert cli.main(['plan', {str(task)!r}, '--particles', '8', '--iterations', '3',"
        f" '--quiet', '--out', {str(tmp_path / 'plan')!r}]) == 0\n"
        f"assert cli.main(['reproduce', '--particles', '8', '--iterations', '3', '--runs', '2',"
        f" '--init', 'box', '--quiet', '--out', {str(tmp_path / 'rep')!r}]) == 0\n"
        "assert not [m for m in sys.modules if m.split('.')[0] in ('scipy', 'pytest')]\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert (tmp_path / "rep" / "table2.md").exists() and (tmp_path / "rep" / "stats.md").exists()


def test_task_file_errors_keep_the_fields_under_the_files_keys():
    from test_taskfile import BASE, COLLINEAR, edit

    from timejerk.taskfile import parse_task_file

    with pytest.raises(tj.ArgumentError) as info:
        parse_task_file(COLLINEAR)
    assert (info.value.argument, info.value.reason[:16]) == ("path.segments[2].via",
                                                             "is collinear wit")
    with pytest.raises(tj.ArgumentError) as info:
        parse_task_file(BASE + "\n[optimizer]\nparticles = 0\n")
    assert str(info.value) == "optimizer.particles must be >= 1, got 0"
    text = edit("end = [0.85, -0.31, 0.10]\n", "end = [0.85, -0.31, 0.10]\n\n"
                "[[path.segments]]\ntype = \"line\"\nend = [0.85, 2.5, 0.10]\n")
    with pytest.raises(tj.UnreachableError) as info:
        parse_task_file(text.replace("intervals = 20", "intervals = 400"))
    e = info.value
    assert e.segment == 3 and str(e).startswith(f"path.segments[3]: waypoint {e.waypoint} of ")
