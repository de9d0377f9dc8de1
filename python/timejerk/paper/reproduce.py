"""`timejerk reproduce`: the paper's experiment (section IV) on Task.paper().

Runs the uniform baseline once and PSO and HPSO with Table I's parameters (SwarmOptions'
defaults: c1 = c2 = 1.49445, w = 0.8) for every seed 0..R-1 and every initialisation mode asked
for (the first is the primary one: Table II and Fig. 2-4 use it at seed 0). Writes to the output
directory:

    table2.md, table2.csv          Table II with the paper's numbers, the changes against Uniform
    initialization.md, .csv        PSO and HPSO per initialisation mode at seed 0
    stats.md, stats.csv,           (R > 1) fitness statistics per method and mode, and HPSO
      stats_paired.csv               against PSO paired by seed
    runs.json                      settings and every run (numbers, dt, histories, wall time)
    fig2_intervals.png, fig3_convergence.png, fig4_joint<J>.png, fig_path3d.png,
    fig_initialization.png         (more than one mode)
    fig3_evaluations.png           beyond the paper: best fitness against objective evaluations,
                                   the SQP and HPSO+SQP curves beside PSO and HPSO

Beyond the paper, table2.md also holds the gradient planner's rows (SQP from the uniform dt,
HPSO+SQP at the same budget and seed 0), marked as such, with their wall time and evaluations.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.paper import tables
from timejerk.planning import SWARM_OPTIONS, optimize, plan_options

DEFAULT_INITS = ("box_with_baseline", "box", "around")
BEYOND_METHODS = ("sqp", "hpso_sqp")  # the gradient planner, beyond the paper
FIGURE_SEED = 0
INIT_NOTES = {
    "box_with_baseline": "uniform random in the box, the uniform dt as particle 0 (the default: "
                         "a run never ends worse than the baseline)",
    "box": "uniform random in the box (the paper's initialisation)",
    "around": "the uniform dt plus noise (around_noise of the box width)",
}


@dataclass
class Experiment:
    """What run_experiment did: the task, the settings, one record per run (as in runs.json) and
    the Results of the figure seed (key: (method, initialization or None, seed))."""
    task: _core.Task
    settings: dict[str, Any]
    records: list[dict[str, Any]] = field(default_factory=list)
    results: dict[tuple[str, str | None, int], _core.Result] = field(default_factory=dict)

    def record(self, method: str, initialization: str | None, seed: int) -> dict[str, Any]:
        for r in self.records:
            if (r["method"], r["initialization"], r["seed"]) == (method, initialization, seed):
                return r
        raise KeyError((method, initialization, seed))

    @property
    def uniform(self) -> dict[str, Any]:
        return self.record("uniform", None, 0)

    @property
    def primary(self) -> str:
        return self.settings["initializations"][0]


def record(result: _core.Result, initialization: str | None) -> dict[str, Any]:
    """The JSON record of one run: the certified numbers of Result.evaluation, dt and history."""
    e = result.evaluation
    return {
        "method": result.method.name, "initialization": initialization, "seed": int(result.seed),
        "total_time": e.total_time, "jerk": e.jerk, "fitness": e.fitness,
        "feasible": bool(e.feasible), "violation": e.violation,
        "max_velocity": e.max_velocity.tolist(), "max_acceleration": e.max_acceleration.tolist(),
        "max_jerk": e.max_jerk.tolist(), "evaluations": int(result.evaluations),
        "iterations": int(result.iterations), "status": result.status.name,
        "wall_time": result.wall_time, "dt": result.dt.tolist(),
        "history": np.asarray(result.history).tolist(),
        "mean_history": np.asarray(result.mean_history).tolist(),
    }


def _plain(value: Any) -> Any:
    """JSON-safe: enums by name, arrays as lists, non-finite floats as strings ('-inf')."""
    if hasattr(value, "name") and hasattr(value, "value") and not isinstance(value, str):
        return value.name
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    return value


def task_settings(task: _core.Task) -> dict[str, Any]:
    """Everything that defines the task, including its joint waypoints (N+1, n) [rad]."""
    return _plain({
        "robot": task.robot.name, "dof": task.dof,
        "path_length": task.path.length, "segments": len(task.path.segments),
        "initial_configuration": task.initial_configuration, "intervals": task.intervals,
        "duration": task.duration, "accel_fraction": task.accel_fraction,
        "jerk_fraction": task.jerk_fraction, "vmax": task.vmax, "amax": task.amax,
        "jmax": None if task.jmax is None else np.asarray(task.jmax), "a": task.a, "b": task.b,
        "degree": task.degree, "max_joint_step": task.max_joint_step,
        "waypoints": task.waypoints,
    })


def settings(task: _core.Task, runs: int, particles: int, iterations: int, threads: int,
             inits: tuple[str, ...]) -> dict[str, Any]:
    """The settings block of runs.json (the box is PlanOptions' default). Validates the options
    for both methods, as optimize does (ValueError, e.g. fewer particles than HPSO's
    subgroups)."""
    for method in tables.SWARM_METHODS:
        plan = plan_options(method, particles=particles, iterations=iterations, threads=threads)
        plan.validate()
    options, box_lo, box_hi = plan.swarm, plan.box_lo, plan.box_hi
    return {
        "task": task_settings(task),
        "swarm": _plain({name: getattr(options, name) for name in SWARM_OPTIONS
                         if name not in ("seed", "initialization")}),
        "box_lo": box_lo, "box_hi": box_hi, "runs": runs, "seeds": list(range(runs)),
        "initializations": list(inits), "figure_seed": FIGURE_SEED,
    }


def run_experiment(task: _core.Task, runs: int = 1, particles: int = 100,
                   iterations: int = 400, threads: int = 2,
                   inits: tuple[str, ...] = DEFAULT_INITS, progress: bool = False) -> Experiment:
    """Uniform once, then PSO and HPSO for every seed 0..runs-1 and initialisation mode, with one
    tqdm bar over all their iterations on stderr if `progress`."""
    exp = Experiment(task, settings(task, runs, particles, iterations, threads, inits))
    uniform = optimize(task, "uniform")
    exp.records.append(record(uniform, None))
    exp.results[("uniform", None, 0)] = uniform
    from tqdm import tqdm

    total = runs * len(inits) * len(tables.SWARM_METHODS) * iterations
    with tqdm(total=total, desc="reproduce", unit="it", file=sys.stderr, disable=not progress,
              dynamic_ncols=True) as bar:
        def tick(iteration: int, best: float, mean: float) -> bool:
            bar.update(1)
            return True

        for seed in range(runs):
            for init in inits:
                for method in tables.SWARM_METHODS:
                    bar.set_description(f"{method} {init} seed {seed}", refresh=False)
                    result = optimize(task, method, seed=seed, particles=particles,
                                      iterations=iterations, threads=threads,
                                      initialization=init, callback=tick if progress else None,
                                      box_lo=exp.settings["box_lo"],
                                      box_hi=exp.settings["box_hi"])
                    exp.records.append(record(result, init))
                    if seed == FIGURE_SEED:
                        exp.results[(method, init, seed)] = result
    # Beyond the paper: SQP (deterministic, from the uniform dt) and HPSO+SQP (seed 0, primary
    # initialisation, the same swarm budget).
    sqp = optimize(task, "sqp")
    exp.records.append(record(sqp, None))
    exp.results[("sqp", None, FIGURE_SEED)] = sqp
    hybrid = optimize(task, "hpso+sqp", seed=FIGURE_SEED, particles=particles,
                      iterations=iterations, threads=threads, initialization=inits[0],
                      box_lo=exp.settings["box_lo"], box_hi=exp.settings["box_hi"])
    exp.records.append(record(hybrid, inits[0]))
    exp.results[("hpso_sqp", inits[0], FIGURE_SEED)] = hybrid
    return exp


def beyond_text(exp: Experiment) -> str:
    """The gradient planner's rows of table2.md, marked as beyond the paper."""
    uniform = exp.uniform
    rows = []
    for method, init in (("sqp", None), ("hpso_sqp", exp.primary)):
        r = exp.record(method, init, FIGURE_SEED)
        rows.append([{"sqp": "SQP", "hpso_sqp": "HPSO+SQP"}[method],
                     tables.fmt(r["total_time"], "total_time"), tables.fmt(r["jerk"], "jerk"),
                     tables.fmt(r["fitness"], "fitness"),
                     tables.percent(tables.change(r["fitness"], uniform["fitness"])),
                     "yes" if r["feasible"] else "NO", r["status"], str(r["evaluations"]),
                     f"{r['wall_time']:.3f}"])
    return "\n\n".join([
        "**Beyond the paper: the gradient planner** (not in the paper: SQP with exact "
        "adjoint gradients through the spline system, NLopt; SQP from the uniform dt, HPSO+SQP "
        f"from HPSO's best at the budget above, seed {FIGURE_SEED})",
        tables.markdown(["Method", "T [s]", "J [rad/s^3]", "Fitness", "Fitness vs Uniform",
                         "Feasible", "Status", "Evaluations", "Wall [s]"], rows),
        "Evaluations: objective(+gradient) calls — 100 x 400 = 40,000 for a swarm at the paper's "
        "budget, a few hundred for SQP. The swarm's result lies far above the optimum the "
        "gradient planner reaches on the same objective and limits.",
    ])


def runs_json(exp: Experiment) -> str:
    return json.dumps({
        "version": _core.__version__, "python": platform.python_version(), "numpy": np.__version__,
        "platform": platform.platform(), "paper": tables.PAPER, "settings": exp.settings,
        "runs": [_plain(r) for r in exp.records],
    }, indent=1, allow_nan=False)


def _caption(exp: Experiment) -> str:
    s = exp.settings
    return (f"{s['task']['robot'].upper()}, N = {s['task']['intervals']}, "
            f"{s['swarm']['particles']} particles x {s['swarm']['iterations']} iterations, "
            f"c1 = c2 = {s['swarm']['c1']}, w = {s['swarm']['inertia']}")


def table2_text(exp: Experiment) -> tuple[str, str, str, str]:
    """(table2.md, table2.csv, initialization.md, initialization.csv)."""
    chosen = {"uniform": exp.uniform, **{m: exp.record(m, exp.primary, FIGURE_SEED)
                                          for m in tables.SWARM_METHODS}}
    rows = tables.table2_rows(chosen)
    changed = tables.changes(rows)
    task = exp.settings["task"]
    md = "\n\n".join([
        f"**Table II** (ours: Task.paper(), {_caption(exp)}, seed {FIGURE_SEED}, "
        f"initialization {exp.primary}; paper: its own path)",
        tables.table2_markdown(rows),
        f"Peak qd / qdd: the largest certified max |qd| [rad/s] / |qdd| [rad/s^2] over all "
        f"joints and continuous time (limits {max(task['vmax']):g} rad/s, "
        f"{max(task['amax']):g} rad/s^2). The paper's absolute numbers come from another path; "
        f"compare the changes against Uniform.",
        "**Change against Uniform** (negative = reduction)",
        tables.changes_markdown(changed),
        tables.changes_note(changed, task["a"], task["b"]),
        beyond_text(exp),
    ]) + "\n"
    init_rows = tables.init_rows(exp.records, exp.uniform["fitness"], FIGURE_SEED)
    init_md = "\n\n".join([
        f"**Initialisation modes** (seed {FIGURE_SEED}; uniform fitness "
        f"{tables.fmt(exp.uniform['fitness'], 'fitness')})",
        tables.init_markdown(init_rows),
        "\n".join(f"- {i}: {INIT_NOTES[i]}" for i in exp.settings["initializations"]),
    ]) + "\n"
    return md, tables.table2_csv(rows), init_md, tables.init_csv(init_rows)


def stats_text(exp: Experiment) -> tuple[str, str, str]:
    """(stats.md, stats.csv, stats_paired.csv) over all seeds."""
    uniform = exp.uniform["fitness"]
    stats = tables.statistics(exp.records, uniform)
    pairs = tables.paired(exp.records)
    runs = exp.settings["runs"]
    md = "\n\n".join([
        f"**PSO and HPSO over {runs} seeds (0..{runs - 1})** (Task.paper(), {_caption(exp)}; "
        f"uniform fitness {tables.fmt(uniform, 'fitness')}; std: sample std, n - 1; below Uniform "
        f"at iter.: the median first iteration whose best fitness beats Uniform's)",
        tables.stats_markdown(stats),
        "**HPSO against PSO, paired by seed** (strictly lower fitness; two-sided Wilcoxon "
        "signed-rank test)",
        tables.paired_markdown(pairs),
    ]) + "\n"
    return md, tables.stats_csv(stats), tables.paired_csv(pairs)


def write_figures(exp: Experiment, out: Path, joint: int) -> list[Path]:
    """Fig. 2-4, the 3-D path and (several modes) the initialisation figure; joint is 1-based."""
    from timejerk import plots

    seed, primary = FIGURE_SEED, exp.primary
    chosen = {"uniform": exp.results[("uniform", None, 0)],
              **{m: exp.results[(m, primary, seed)] for m in tables.SWARM_METHODS}}

    def histories(method: str, init: str) -> np.ndarray:
        return np.array([r["history"] for r in exp.records
                         if r["method"] == method and r["initialization"] == init])

    uniform = exp.uniform["fitness"]
    figures = {
        "fig2_intervals.png": plots.intervals_figure({m: r.dt for m, r in chosen.items()}),
        "fig3_convergence.png": plots.convergence_figure(
            {m: histories(m, primary) for m in tables.SWARM_METHODS}, uniform, note=primary),
        f"fig4_joint{joint}.png": plots.joint_figure(
            {m: r.trajectory for m, r in chosen.items()}, joint - 1),
        "fig_path3d.png": plots.path_figure(exp.task),
        # beyond the paper: the same curves against evaluations, the SQP's beside them
        "fig3_evaluations.png": plots.evaluations_figure(
            {m: (exp.settings["swarm"]["particles"], histories(m, primary))
             for m in tables.SWARM_METHODS},
            {m: exp.results[(m, i, seed)].history
             for m, i in (("sqp", None), ("hpso_sqp", primary))},
            exp.settings["swarm"]["particles"], exp.settings["swarm"]["iterations"], uniform),
    }
    if len(exp.settings["initializations"]) > 1:
        figures["fig_initialization.png"] = plots.initialization_figure(
            {(m, i): histories(m, i) for i in exp.settings["initializations"]
             for m in tables.SWARM_METHODS}, uniform)
    written = []
    for name, fig in figures.items():
        plots.save(fig, out / name)
        written.append(out / name)
    return written


def write_outputs(exp: Experiment, out: Path, joint: int = 2) -> tuple[list[Path], str]:
    """Writes every file to `out` (created); returns them and the text printed to stdout."""
    out.mkdir(parents=True, exist_ok=True)
    md, csv_text, init_md, init_csv = table2_text(exp)
    texts = {"table2.md": md, "table2.csv": csv_text, "initialization.md": init_md,
             "initialization.csv": init_csv}
    printed = [md, init_md]
    if exp.settings["runs"] > 1:
        stats_md, stats_csv, paired_csv = stats_text(exp)
        texts |= {"stats.md": stats_md, "stats.csv": stats_csv, "stats_paired.csv": paired_csv}
        printed.append(stats_md)
    texts["runs.json"] = runs_json(exp)
    written = []
    for name, text in texts.items():
        (out / name).write_text(text, encoding="utf-8")
        written.append(out / name)
    written += write_figures(exp, out, joint)
    return written, "\n".join(printed)


def parse_inits(text: str) -> tuple[str, ...]:
    """'box_with_baseline,box' -> the mode names; ValueError for an unknown or repeated one."""
    names = tuple(n.strip() for n in text.split(",") if n.strip())
    known = tuple(_core.Initialization.__members__)
    if not names:
        raise ValueError(f"--init needs at least one of {', '.join(known)}, got {text!r}")
    for n in names:
        if n not in known:
            raise ValueError(f"--init: unknown initialization {n!r} (one of {', '.join(known)})")
    if len(set(names)) != len(names):
        raise ValueError(f"--init names a mode twice: {text!r}")
    return names


def run(args: argparse.Namespace) -> int:
    """The `reproduce` subcommand: 0 on success, 2 for bad arguments, 1 if the output cannot be
    written, 130 when interrupted."""
    def fail(message: str, code: int) -> int:
        print(f"timejerk reproduce: error: {message}", file=sys.stderr)
        return code

    task = _core.Task.paper()
    try:
        inits = parse_inits(args.init)
        if args.runs < 1:
            raise ValueError(f"--runs must be >= 1, got {args.runs}")
        if not 1 <= args.joint <= task.dof:
            raise ValueError(f"--joint must be in 1..{task.dof}, got {args.joint}")
        settings(task, args.runs, args.particles, args.iterations, args.threads, inits)
    except ValueError as e:
        return fail(str(e), 2)
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        return fail(f"cannot create --out {str(out)!r}: {e.strerror}", 1)
    swarm_runs = args.runs * len(inits) * 2
    print(f"timejerk reproduce: Task.paper() ({task.robot.name}, {task.path.length:.3f} m, "
          f"N = {task.intervals}); Uniform + {swarm_runs} PSO/HPSO runs of {args.particles} "
          f"particles x {args.iterations} iterations (seeds 0..{args.runs - 1}, "
          f"initialization {', '.join(inits)})\n", flush=True)
    try:
        exp = run_experiment(task, args.runs, args.particles, args.iterations, args.threads,
                             inits, progress=not args.quiet)
    except KeyboardInterrupt:
        return fail("interrupted", 130)
    try:
        written, text = write_outputs(exp, out, args.joint)
    except OSError as e:
        return fail(f"cannot write to {str(out)!r}: {e}", 1)
    print(text)
    print(f"wrote {len(written)} files to {out}/: {', '.join(p.name for p in written)}")
    return 0
