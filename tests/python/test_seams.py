"""The seams between the layers: no import cycle, the core does not import Python, no
regular expression reads the core's messages, every default lives once, errors carry fields,
ParticleSwarm never changes the caller's objects, and the runtime needs neither SciPy nor pytest.
"""

import ast
import inspect
import pathlib
import re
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


# The layer of every module, lowest first: a module imports only modules of lower layers (no
# import sideways within a layer, none upwards), except a package's __init__ re-exporting its own
# modules. The order follows the data flow: errors and the core's types, file helpers, readers
# and the planner, the certificates, the limits and the writers, joint paths and task files,
# retiming, plots and the paper, the command line, and the re-exports of the package.
LAYERS = [
    ["timejerk.errors", "timejerk.rotations"],
    ["timejerk.endstate"],
    ["timejerk.io", "timejerk.io.files", "timejerk.io.yaml_document"],
    ["timejerk.io.reading", "timejerk.io.values"],
    ["timejerk.io.joint_csv", "timejerk.certify.executed"],
    ["timejerk.io.joint_limits", "timejerk.planning", "timejerk.certify",
     "timejerk.certify.check", "timejerk.certify.controller", "timejerk.certify.process"],
    ["timejerk.certify.servoj"],
    ["timejerk.limits", "timejerk.io.ros", "timejerk.taskfile.schema", "timejerk.pareto",
     "timejerk.knots", "timejerk.certify.replacement", "timejerk.freemotion"],
    # joint_path reads rosbag2 / ROS YAML through io.ros's message readers
    ["timejerk.io.joint_path", "timejerk.taskfile.path", "timejerk.taskfile.writer",
     "timejerk.io.replacement", "timejerk.testing"],
    ["timejerk.taskfile.reader"],
    ["timejerk.taskfile", "timejerk.retime"],
    ["timejerk.splice"],
    ["timejerk.io.record"],  # the JSON export read back
    ["timejerk.io.export"],  # every format at once, and the JSON's task file
    ["timejerk.plots", "timejerk.paper.tables"],
    ["timejerk.paper.reproduce"],
    ["timejerk.paper", "timejerk.cli.common"],
    ["timejerk.cli.commands", "timejerk.cli.retime", "timejerk.cli.splice"],
    ["timejerk.cli.main"],
    ["timejerk.cli"],
    ["timejerk"],
]


def test_no_import_goes_against_the_layer_order():
    graph = import_graph()
    rank = {m: i for i, layer in enumerate(LAYERS) for m in layer}
    assert set(graph) <= set(rank), f"modules without a layer: {sorted(set(graph) - set(rank))}"
    wrong = []
    for module, imported in sorted(graph.items()):
        for other in sorted(imported):
            own_package = other.startswith(module + ".") and _is_package(module)
            if rank[other] >= rank[module] and not own_package:
                wrong.append(f"{module} (layer {rank[module]}) imports {other} "
                             f"(layer {rank[other]})")
    assert not wrong, "\n".join(wrong)


def _is_package(name: str) -> bool:
    return (PACKAGE.parent.joinpath(*name.split(".")) / "__init__.py").exists()


def test_no_private_name_is_imported_across_modules():
    found = []
    for file in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(file.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("timejerk"):
                for alias in node.names:
                    if alias.name.startswith("_") and alias.name != "_core" and \
                            not alias.name.startswith("__"):
                        found.append(f"{file.relative_to(ROOT)}: {node.module}.{alias.name}")
    assert not found, found


# C++: the domain folders and what each may include (its own domain and the lower layers).
CPP_LAYERS = [["common"], ["kinematics", "path", "spline"], ["objective"], ["task", "optimize"],
              ["plan"]]
CPP_EXTRA = {"dynamics": {"common", "kinematics"}}  # beside kinematics, built on it


def _cpp_allowed() -> dict[str, set[str]]:
    allowed = {}
    for i, layer in enumerate(CPP_LAYERS):
        below = {d for lower in CPP_LAYERS[:i] for d in lower}
        if i >= 2:
            below |= set(CPP_EXTRA)
        for domain in layer:
            allowed[domain] = below | {domain}
    for domain, deps in CPP_EXTRA.items():
        allowed[domain] = deps | {domain}
    return allowed


def test_no_cpp_include_goes_against_the_layer_order():
    allowed = _cpp_allowed()
    wrong, seen = [], set()
    for root in (ROOT / "cpp" / "include" / "timejerk", ROOT / "cpp" / "src"):
        for source in sorted(root.rglob("*.[ch]pp")):
            domain = source.relative_to(root).parts[0]
            assert domain in allowed, f"{source}: domain {domain!r} has no layer"
            seen.add(domain)
            for line in source.read_text().splitlines():
                if not line.startswith('#include "'):
                    continue
                target = line.split('"')[1]
                parts = target.split("/")
                if parts[0] == "timejerk":
                    parts = parts[1:]
                if len(parts) < 2:
                    continue  # beside its own .cpp
                if parts[0] not in allowed[domain]:
                    wrong.append(f"{source.relative_to(ROOT)} ({domain}) includes {target}")
    assert seen >= {d for layer in CPP_LAYERS for d in layer}
    assert not wrong, "\n".join(wrong)


def test_the_cpp_layer_check_catches_an_upward_include():
    allowed = _cpp_allowed()
    assert "plan" not in allowed["spline"] and "task" not in allowed["optimize"]
    assert "kinematics" not in allowed["path"] and "dynamics" in allowed["objective"]
    assert allowed["dynamics"] == {"common", "kinematics", "dynamics"}


# "iss" + "ue": the pattern must not find itself
WORK_ITEM = re.compile(r"\b(?:[Ii]ss" + r"ues?\s*#?\d|[Ww]ork[ -]items?\b)")


def test_no_work_item_is_named_in_the_product_or_its_docs():
    files = [ROOT / "README.md"]
    for folder in ("python", "cpp", "examples", "benchmarks", "tests"):
        files += [f for f in (ROOT / folder).rglob("*") if f.is_file() and f.suffix in
                  (".py", ".pyi", ".cpp", ".hpp", ".md", ".toml", ".txt", ".csv", ".yaml")]
    found = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in files
             for m in WORK_ITEM.finditer(f.read_text(errors="replace"))]
    assert not found, found
    assert WORK_ITEM.search("the gradient planner (" + "iss" + "ue 11; ...)")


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


def test_the_bindings_do_not_import_python_and_python_patches_no_core_class(paper):
    for source in (ROOT / "cpp").rglob("*.[ch]pp"):
        assert 'module_::import("timejerk' not in source.read_text(), source
    # Task files and the controller certificate are functions of their own modules.
    assert tj.load_task(ROOT / "examples" / "tasks" / "paper_ur10.toml").intervals == 100
    assert tj.dump_task(paper).startswith("[robot]")
    for cls in (tj.Task, tj.TrajectoryCheck):
        assert not {"from_toml", "to_toml", "controller"} & set(vars(cls)), cls
    for file in PACKAGE.rglob("*.py"):  # no assignment to an attribute of a core class
        for node in ast.walk(ast.parse(file.read_text())):
            if isinstance(node, ast.Assign):
                for target in node.targets:
                    if isinstance(target, ast.Attribute) and isinstance(target.value, ast.Name):
                        assert target.value.id not in vars(_core) or \
                            not isinstance(getattr(_core, target.value.id), type), \
                            f"{file}: {target.value.id}.{target.attr} ="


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
    # The default method is the core's (sqp, beyond the paper); the swarm's defaults are
    # SwarmOptions' (the paper's experiment names hpso and pso explicitly).
    assert plan.method == tj.Method.sqp and defaults.method == tj.Method.hpso
    r = tj.optimize(paper)
    direct = _core.optimize(paper, plan)
    assert r.method == tj.Method.sqp
    np.testing.assert_array_equal(r.dt, direct.dt)
    np.testing.assert_array_equal(r.dt, r.trajectory.dt)  # Result.dt is the trajectory's
    r = tj.optimize(paper, "hpso")
    direct = _core.optimize(paper, tj.PlanOptions(method=tj.Method.hpso))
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


# ---- ParticleSwarm(options, **kw) changes nothing of the caller's ----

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


def test_every_cpp_input_error_is_an_argument_error_with_fields(paper):
    plain = re.compile(r"(?<![\w:&])invalid_argument\(|throw std::invalid_argument\(")
    found = []
    for source in sorted((ROOT / "cpp").rglob("*.[ch]pp")):
        for number, line in enumerate(source.read_text().splitlines(), 1):
            code = line.split("//")[0]
            if plain.search(code) and "void invalid_argument(" not in code and \
                    "throw std::invalid_argument(concat(parts...))" not in code:
                found.append(f"{source.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not found, found
    for call, argument in ((lambda: tj.JointSpline(np.zeros((3, 2)), [1.0, 1.0], 4), "degree"),
                           (lambda: paper.replace(intervalls=3), "intervalls"),
                           (lambda: tj.JointSpline(np.zeros((3, 2)), [1.0, 1.0]).evaluate(5.0),
                            "t"),
                           (lambda: tj.Robot.named("ur99"), "name"),
                           (lambda: _core.certified_max_abs(np.zeros((1, 9))), "pieces")):
        with pytest.raises(tj.ArgumentError) as info:
            call()
        assert info.value.argument == argument and info.value.reason, str(info.value)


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
