"""Tables of `timejerk reproduce`: Table II, the changes against Uniform, the initialisation modes
and the statistics over seeds, as README-ready Markdown and as CSV.

Every function works on run records, the plain dicts that runs.json holds (see
timejerk.paper.reproduce.record): method, initialization, seed, total_time [s], jerk [rad/s^3],
fitness, max_velocity (n,) [rad/s], max_acceleration (n,) [rad/s^2], feasible, evaluations,
wall_time [s], ... CSV cells keep full precision (repr of the float); Markdown cells are rounded
to the digits given in FORMATS.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

LABELS = {"uniform": "Uniform", "pso": "PSO", "hpso": "HPSO"}
METHODS = ("uniform", "pso", "hpso")
SWARM_METHODS = ("pso", "hpso")

# The paper's Table II: total time T [s], jerk J [rad/s^3], fitness 0.9 T + 0.1 J.
PAPER = {
    "uniform": {"total_time": 20.0, "jerk": 19.3154, "fitness": 19.93154},
    "pso": {"total_time": 18.5858, "jerk": 7.2879, "fitness": 17.45601},
    "hpso": {"total_time": 17.3158, "jerk": 7.9377, "fitness": 16.37799},
}

# Decimal places in Markdown: the paper's own precision for T, J and fitness.
# p-values: two significant digits in general format (1.9e-06).
FORMATS = {"total_time": 4, "jerk": 4, "fitness": 5, "peak": 4, "wall_time": 2, "percent": 1}


def fmt(value: float, key: str) -> str:
    """value rounded to FORMATS[key] decimals; 'p': two significant digits; NaN: 'n/a'."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return f"{value:.2g}" if key == "p" else f"{value:.{FORMATS[key]}f}"


def percent(value: float) -> str:
    """A signed change in percent, e.g. '-13.4 %'."""
    return f"{value:+.{FORMATS['percent']}f} %"


def markdown(header: Sequence[str], rows: Iterable[Sequence[Any]],
             right: Sequence[bool] | None = None) -> str:
    """A pipe table with padded columns (readable as text, renders on GitHub). right[i]: align
    column i right (default: every column but the first)."""
    rows = [[str(c) for c in row] for row in rows]
    right = right if right is not None else [i > 0 for i in range(len(header))]
    widths = [max(len(str(h)), *(len(r[i]) for r in rows)) if rows else len(str(h))
              for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        return "| " + " | ".join(c.rjust(w) if r else c.ljust(w)
                                 for c, w, r in zip(cells, widths, right)) + " |"

    rule = "|" + "|".join(("-" * (w + 1) + ":") if r else (":" + "-" * (w + 1))
                          for w, r in zip(widths, right)) + "|"
    return "\n".join([line(header), rule, *(line(r) for r in rows)])


def to_csv(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """CSV text; floats in repr (round-trip) form, booleans as true/false."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow(["true" if c is True else "false" if c is False else
                         repr(c) if isinstance(c, float) else c for c in row])
    return buf.getvalue()


def change(value: float, reference: float) -> float:
    """Signed relative change (value - reference) / reference [%]."""
    return 100.0 * (value - reference) / reference


# --- Table II ---------------------------------------------------------------------------------

TABLE2_CSV = ("method", "initialization", "seed", "total_time", "jerk", "fitness",
              "max_velocity", "max_acceleration", "feasible", "evaluations", "wall_time",
              "paper_total_time", "paper_jerk", "paper_fitness")


def table2_rows(records: Mapping[str, Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One row per method of `records` (method -> record): our numbers and the paper's. The
    peaks are the largest certified max |qd| / |qdd| over all joints."""
    rows = []
    for method in METHODS:
        r = records[method]
        rows.append({
            "method": method, "initialization": r["initialization"] or "", "seed": r["seed"],
            "total_time": r["total_time"], "jerk": r["jerk"], "fitness": r["fitness"],
            "max_velocity": max(r["max_velocity"]), "max_acceleration": max(r["max_acceleration"]),
            "feasible": r["feasible"], "evaluations": r["evaluations"],
            "wall_time": r["wall_time"],
            **{f"paper_{k}": v for k, v in PAPER[method].items()},
        })
    return rows


def table2_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    header = ("Method", "T [s]", "J [rad/s^3]", "Fitness", "peak qd [rad/s]",
              "peak qdd [rad/s^2]", "Feasible", "Evaluations", "Wall [s]", "Paper T [s]",
              "Paper J", "Paper fitness")
    body = [(LABELS[r["method"]], fmt(r["total_time"], "total_time"), fmt(r["jerk"], "jerk"),
             fmt(r["fitness"], "fitness"), fmt(r["max_velocity"], "peak"),
             fmt(r["max_acceleration"], "peak"), "yes" if r["feasible"] else "NO",
             r["evaluations"], fmt(r["wall_time"], "wall_time"),
             fmt(r["paper_total_time"], "total_time"), fmt(r["paper_jerk"], "jerk"),
             fmt(r["paper_fitness"], "fitness")) for r in rows]
    return markdown(header, body)


def table2_csv(rows: Sequence[Mapping[str, Any]]) -> str:
    return to_csv(TABLE2_CSV, ([r[k] for k in TABLE2_CSV] for r in rows))


def changes(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """PSO and HPSO against Uniform, ours and the paper's: signed changes of T, J, fitness [%]."""
    by = {r["method"]: r for r in rows}
    out = []
    for source, prefix in (("ours", ""), ("paper", "paper_")):
        for method in SWARM_METHODS:
            out.append({"source": source, "method": method, **{
                key: change(by[method][prefix + key], by["uniform"][prefix + key])
                for key in ("total_time", "jerk", "fitness")}})
    return out


def changes_markdown(changed: Sequence[Mapping[str, Any]]) -> str:
    header = ("Against Uniform", "T", "J", "Fitness")
    body = [(f"{'ours' if c['source'] == 'ours' else 'paper'} {LABELS[c['method']]}",
             percent(c["total_time"]), percent(c["jerk"]), percent(c["fitness"]))
            for c in changed]
    return markdown(header, body)


def changes_note(changed: Sequence[Mapping[str, Any]], a: float, b: float) -> str:
    """What the changes say, stated plainly (J rising while T falls is said, not hidden); a, b:
    the fitness weights."""
    ours = {c["method"]: c for c in changed if c["source"] == "ours"}
    paper = {c["method"]: c for c in changed if c["source"] == "paper"}
    lines = []
    for m in SWARM_METHODS:
        o, p = ours[m], paper[m]
        verb = "lowers" if o["jerk"] < 0 else "RAISES"
        lines.append(f"- {LABELS[m]}: ours changes T by {percent(o['total_time'])}, J by "
                     f"{percent(o['jerk'])} ({verb} the jerk) and the fitness by "
                     f"{percent(o['fitness'])}; the paper's: {percent(p['total_time'])}, "
                     f"{percent(p['jerk'])}, {percent(p['fitness'])}.")
    if any(ours[m]["jerk"] > 0 for m in SWARM_METHODS):
        lines.append(f"- Unlike the paper, J goes UP on our path while T falls: our uniform "
                     f"trajectory is smooth (no jerk spikes to remove, which is where the paper's "
                     f"Fig. 4(d) finds its gain), and with fitness = {a:g} T + {b:g} J a second "
                     f"saved is worth {a / b:g} units of J, so the swarm trades jerk for time.")
    return "\n".join(lines)


# --- Initialisation modes at one seed -------------------------------------------------------

INIT_CSV = ("method", "initialization", "seed", "total_time", "jerk", "fitness", "feasible",
            "fitness_change")


def init_rows(records: Iterable[Mapping[str, Any]], uniform_fitness: float,
              seed: int = 0) -> list[dict[str, Any]]:
    """PSO and HPSO at `seed` for every initialisation mode, with the fitness change [%]."""
    rows = []
    for r in records:
        if r["method"] in SWARM_METHODS and r["seed"] == seed:
            rows.append({k: r[k] for k in INIT_CSV[:-1]}
                        | {"fitness_change": change(r["fitness"], uniform_fitness)})
    return rows


def init_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    header = ("Method", "Initialization", "T [s]", "J [rad/s^3]", "Fitness", "Feasible",
              "Fitness vs Uniform")
    body = [(LABELS[r["method"]], r["initialization"], fmt(r["total_time"], "total_time"),
             fmt(r["jerk"], "jerk"), fmt(r["fitness"], "fitness"),
             "yes" if r["feasible"] else "NO", percent(r["fitness_change"])) for r in rows]
    return markdown(header, body, right=[False, False] + [True] * 5)


def init_csv(rows: Sequence[Mapping[str, Any]]) -> str:
    return to_csv(INIT_CSV, ([r[k] for k in INIT_CSV] for r in rows))


# --- Statistics over seeds -----------------------------------------------------------------

STATS_CSV = ("method", "initialization", "runs", "fitness_mean", "fitness_std", "fitness_median",
             "fitness_best", "fitness_worst", "total_time_mean", "jerk_mean", "feasible",
             "worse_than_uniform", "crossing_median", "wall_time_mean")
PAIRED_CSV = ("initialization", "runs", "hpso_wins", "hpso_win_share", "mean_difference",
              "wilcoxon_p")


def _groups(records: Iterable[Mapping[str, Any]]) -> dict[tuple[str, str], list]:
    groups: dict[tuple[str, str], list] = {}
    for r in records:
        if r["method"] in SWARM_METHODS:
            groups.setdefault((r["method"], r["initialization"]), []).append(r)
    for runs in groups.values():
        runs.sort(key=lambda r: r["seed"])
    return groups


def crossing(history: Sequence[float], uniform_fitness: float) -> float:
    """The first iteration (1-based) whose best fitness is below the uniform one; inf if none."""
    below = np.flatnonzero(np.asarray(history, dtype=float) < uniform_fitness)
    return float(below[0] + 1) if below.size else math.inf


def statistics(records: Iterable[Mapping[str, Any]], uniform_fitness: float) -> list[dict]:
    """Per (method, initialisation): mean, sample std (n - 1; 0 for one run), median, best and
    worst fitness, mean T and J, the number of feasible runs and of runs ending worse than the
    uniform fitness, and the median over seeds of the first iteration below it (inf: never in
    at least half the runs)."""
    out = []
    for (method, init), runs in _groups(records).items():
        f = np.array([r["fitness"] for r in runs])
        crossings = [crossing(r["history"], uniform_fitness) for r in runs]
        out.append({
            "method": method, "initialization": init, "runs": len(runs),
            "fitness_mean": float(f.mean()),
            "fitness_std": float(f.std(ddof=1)) if len(f) > 1 else 0.0,
            "fitness_median": float(np.median(f)), "fitness_best": float(f.min()),
            "fitness_worst": float(f.max()),
            "total_time_mean": float(np.mean([r["total_time"] for r in runs])),
            "jerk_mean": float(np.mean([r["jerk"] for r in runs])),
            "feasible": sum(bool(r["feasible"]) for r in runs),
            "worse_than_uniform": int(np.sum(f > uniform_fitness)),
            "crossing_median": float(np.median(crossings)),
            "wall_time_mean": float(np.mean([r["wall_time"] for r in runs])),
        })
    return out


def paired(records: Iterable[Mapping[str, Any]]) -> list[dict]:
    """HPSO against PSO per initialisation, paired by seed: the number and share of seeds where
    HPSO's fitness is strictly lower, the mean difference HPSO - PSO, and the two-sided Wilcoxon
    signed-rank p-value (NaN when every difference is zero, or when SciPy, an optional
    dependency: ``pip install timejerk[stats]``, is not installed)."""
    try:
        from scipy.stats import wilcoxon
    except ImportError:
        wilcoxon = None

    groups = _groups(records)
    out = []
    for init in dict.fromkeys(i for _, i in groups):
        pso = {r["seed"]: r["fitness"] for r in groups.get(("pso", init), [])}
        hpso = {r["seed"]: r["fitness"] for r in groups.get(("hpso", init), [])}
        seeds = sorted(pso.keys() & hpso.keys())
        if not seeds:
            continue
        d = np.array([hpso[s] - pso[s] for s in seeds])
        p = float(wilcoxon(d).pvalue) if wilcoxon is not None and np.any(d != 0) else math.nan
        wins = int(np.sum(d < 0))
        out.append({"initialization": init, "runs": len(seeds), "hpso_wins": wins,
                    "hpso_win_share": wins / len(seeds), "mean_difference": float(d.mean()),
                    "wilcoxon_p": p})
    return out


def stats_markdown(stats: Sequence[Mapping[str, Any]]) -> str:
    header = ("Method", "Initialization", "Runs", "Fitness mean", "Std", "Median", "Best",
              "Worst", "T mean [s]", "J mean [rad/s^3]", "Feasible", "Worse than Uniform",
              "Below Uniform at iter.")
    body = [(LABELS[s["method"]], s["initialization"], s["runs"], fmt(s["fitness_mean"], "fitness"),
             fmt(s["fitness_std"], "fitness"), fmt(s["fitness_median"], "fitness"),
             fmt(s["fitness_best"], "fitness"), fmt(s["fitness_worst"], "fitness"),
             fmt(s["total_time_mean"], "total_time"), fmt(s["jerk_mean"], "jerk"),
             f"{s['feasible']}/{s['runs']}", f"{s['worse_than_uniform']}/{s['runs']}",
             "never" if math.isinf(s["crossing_median"]) else f"{s['crossing_median']:g}")
            for s in stats]
    return markdown(header, body, right=[False, False] + [True] * 11)


def paired_markdown(pairs: Sequence[Mapping[str, Any]]) -> str:
    header = ("Initialization", "HPSO beats PSO", "Share", "Mean HPSO - PSO", "Wilcoxon p")
    body = [(p["initialization"], f"{p['hpso_wins']}/{p['runs']} seeds",
             f"{100 * p['hpso_win_share']:.0f} %",
             f"{p['mean_difference']:+.{FORMATS['fitness']}f}",
             fmt(p["wilcoxon_p"], "p")) for p in pairs]
    return markdown(header, body, right=[False, True, True, True, True])


def stats_csv(stats: Sequence[Mapping[str, Any]]) -> str:
    return to_csv(STATS_CSV, ([s[k] for k in STATS_CSV] for s in stats))


def paired_csv(pairs: Sequence[Mapping[str, Any]]) -> str:
    return to_csv(PAIRED_CSV, ([p[k] for k in PAIRED_CSV] for p in pairs))
