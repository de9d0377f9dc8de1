"""Figures of the paper's experiment (Fig. 2-4) and of a task's Cartesian path.

Each function returns a matplotlib Figure built without pyplot: importing this module needs no
display and changes no global backend, savefig renders with Agg, and nothing stays registered in
pyplot (no figure leaks in long loops). Show one in Jupyter by evaluating it; save with
``save(fig, "x.png")``. Methods are keyed "uniform", "pso", "hpso".
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from os import PathLike

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from timejerk import _core

STYLE = {
    "uniform": {"color": "0.45", "label": "Uniform"},
    "pso": {"color": "tab:blue", "label": "PSO"},
    "hpso": {"color": "tab:red", "label": "HPSO"},
    # beyond the paper
    "sqp": {"color": "tab:green", "label": "SQP"},
    "hpso_sqp": {"color": "tab:olive", "label": "HPSO+SQP"},
}
INIT_LINESTYLE = {"box_with_baseline": "-", "box": "--", "around": ":"}
LIMIT_STYLE = {"color": "black", "linestyle": "--", "linewidth": 1.0}
PROCESS_RIPPLE = _core.PROCESS_RIPPLE  # the band a process speed is held in [-]


def _style(method: str) -> dict:
    return STYLE.get(method, {"color": None, "label": method})


def _require_items(name: str, mapping: Mapping) -> None:
    if len(mapping) == 0:
        raise ValueError(f"{name} must hold at least one method, got an empty mapping")


def save(fig: Figure, path: str | PathLike[str], dpi: int = 150) -> None:
    """Writes `fig` to `path` (format from the suffix, e.g. PNG)."""
    fig.savefig(path, dpi=dpi)


def intervals_figure(dts: Mapping[str, ArrayLike]) -> Figure:
    """Fig. 2: the interval lengths dt_i [s] over i = 1..N, one bar panel per method (shared
    axes), the uniform interval dashed in every panel when "uniform" is given."""
    _require_items("dts", dts)
    fig = Figure(figsize=(9.0, 1.8 * len(dts) + 0.8), layout="constrained")
    axes = fig.subplots(len(dts), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    uniform = np.mean(dts["uniform"]) if "uniform" in dts else None
    for ax, (method, dt) in zip(axes, dts.items()):
        dt = np.asarray(dt, dtype=float)
        style = _style(method)
        ax.bar(np.arange(1, dt.size + 1), dt, width=0.85, color=style["color"],
               label=f"{style['label']}: T = {dt.sum():.3f} s")
        if uniform is not None:
            ax.axhline(uniform, color="black", linestyle="--", linewidth=0.8,
                       label=f"uniform {uniform:.3g} s")
        ax.set_ylabel("dt [s]")
        ax.legend(loc="upper right", fontsize="small")
        ax.grid(axis="y", alpha=0.3)
    axes[-1].set_xlabel("interval i")
    axes[-1].set_xlim(0.3, max(np.size(d) for d in dts.values()) + 0.7)
    fig.suptitle("Fig. 2: interpolation time intervals")
    return fig


def _band(ax, x, runs: np.ndarray, band: tuple[float, float], **style) -> None:
    """Median line of `runs` (R, iters), and the band between the given percentiles if R > 1."""
    ax.plot(x, np.median(runs, axis=0), **style)
    if runs.shape[0] > 1:
        lo, hi = np.percentile(runs, band, axis=0)
        ax.fill_between(x, lo, hi, color=style.get("color"), alpha=0.18, linewidth=0)


def convergence_figure(histories: Mapping[str, ArrayLike], uniform_fitness: float | None = None,
                       band: tuple[float, float] = (10.0, 90.0), note: str = "") -> Figure:
    """Fig. 3: best fitness after each iteration. histories[method] is (iters,) for one run or
    (R, iters) for R seeds: then the median line and the band between the `band` percentiles.
    The uniform fitness is drawn dashed; `note` is added to the title."""
    fig = Figure(figsize=(7.5, 4.5), layout="constrained")
    ax = fig.subplots()
    runs_seen = 1
    for method, history in histories.items():
        runs = np.atleast_2d(np.asarray(history, dtype=float))
        runs_seen = max(runs_seen, runs.shape[0])
        x = np.arange(1, runs.shape[1] + 1)
        style = _style(method)
        label = style["label"] if runs.shape[0] == 1 else \
            f"{style['label']} median, {band[0]:.0f}-{band[1]:.0f} % band"
        _band(ax, x, runs, band, color=style["color"], label=label)
    if uniform_fitness is not None:
        ax.axhline(uniform_fitness, color=STYLE["uniform"]["color"], linestyle="--",
                   label=f"Uniform {uniform_fitness:.4f}")
    ax.set_xlabel("iteration")
    ax.set_ylabel("best fitness a T + b J")
    ax.grid(alpha=0.3)
    ax.legend()
    seeds = "one seed" if runs_seen == 1 else f"{runs_seen} seeds"
    ax.set_title(f"Fig. 3: convergence of the fitness ({seeds}{', ' + note if note else ''})")
    return fig


def initialization_figure(histories: Mapping[tuple[str, str], ArrayLike],
                          uniform_fitness: float | None = None) -> Figure:
    """The initialisation modes side by side. histories[(method, initialization)] is (R, iters)
    (or (iters,)). Left: the median best fitness per iteration (line style per mode); right: the
    final fitness of every seed (one dot each) per mode (x group) and method (colour), a bar at
    the median, the uniform fitness dashed."""
    fig = Figure(figsize=(12.0, 4.8), layout="constrained")
    left, right = fig.subplots(1, 2, gridspec_kw={"width_ratios": [3, 2]})
    inits = list(dict.fromkeys(init for _, init in histories))
    methods = list(dict.fromkeys(method for method, _ in histories))
    for (method, init), history in histories.items():
        runs = np.atleast_2d(np.asarray(history, dtype=float))
        style = _style(method)
        left.plot(np.arange(1, runs.shape[1] + 1), np.median(runs, axis=0), color=style["color"],
                  linestyle=INIT_LINESTYLE.get(init, "-."), label=f"{style['label']} {init}")
        final = runs[:, -1]
        x = inits.index(init) + 0.4 * (methods.index(method) - (len(methods) - 1) / 2)
        spread = np.linspace(-0.12, 0.12, final.size) if final.size > 1 else np.zeros(1)
        right.scatter(x + spread, final, s=14, color=style["color"], alpha=0.8,
                      label=style["label"] if init == inits[0] else None)
        right.plot([x - 0.16, x + 0.16], [np.median(final)] * 2, color="black", linewidth=1.5)
    right.set_xticks(range(len(inits)), inits)
    for ax in (left, right):
        if uniform_fitness is not None:
            ax.axhline(uniform_fitness, color=STYLE["uniform"]["color"], linestyle="--",
                       label="Uniform")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    left.set_xlabel("iteration")
    left.set_ylabel("median best fitness")
    right.set_xlabel("initialization")
    right.set_ylabel("final fitness, one dot per seed (bar: median)")
    fig.suptitle("Swarm initialisation: box_with_baseline (default), box (the paper's), around")
    return fig


def _limits(task: _core.Task, joint: int) -> list[float | None]:
    jmax = task.jmax
    return [None, float(task.vmax[joint]), float(task.amax[joint]),
            None if jmax is None else float(np.asarray(jmax)[joint])]


def joint_figure(trajectories: Mapping[str, _core.Trajectory], joint: int = 1,
                 rate_hz: float = 250.0, limits_in_view: bool | None = None) -> Figure:
    """Fig. 4: position, velocity, acceleration and jerk of `joint` (0-based; the paper's joint 2
    is 1) over time for each method, in 2 x 2 panels, sampled with Trajectory.sample(rate_hz).
    The velocity, acceleration (and jerk, if limited) limits of the first trajectory's task are
    dashed at +-limit. limits_in_view: scale the axes to include them; None (default) does so
    unless the curves would use less than a third of the range; the limits then stay drawn off
    scale and a note in the panel says where they are and what share of them the peak uses."""
    _require_items("trajectories", trajectories)
    task = next(iter(trajectories.values())).task
    if isinstance(joint, bool) or not isinstance(joint, (int, np.integer)) or \
            not 0 <= joint < task.dof:
        raise ValueError(f"joint must be an integer in 0..{task.dof - 1} (0-based), got {joint!r}")
    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True).ravel()
    names = ("position", "velocity", "acceleration", "jerk")
    units = ("rad", "rad/s", "rad/s^2", "rad/s^3")
    limits = _limits(task, joint)
    peaks = np.zeros(4)
    spans = np.array([[np.inf, -np.inf]] * 4)
    for method, trajectory in trajectories.items():
        samples = trajectory.sample(rate_hz)
        style = _style(method)
        for k, values in enumerate((samples.q, samples.qd, samples.qdd, samples.qddd)):
            y = values[:, joint]
            axes[k].plot(samples.t, y, color=style["color"], linewidth=1.2,
                         label=f"{style['label']} (T = {trajectory.duration:.2f} s)")
            peaks[k] = max(peaks[k], np.max(np.abs(y)))
            spans[k] = min(spans[k, 0], y.min()), max(spans[k, 1], y.max())
    for k, ax in enumerate(axes):
        limit = limits[k]
        if limit is not None:
            ax.axhline(limit, label="limit", **LIMIT_STYLE)
            ax.axhline(-limit, **LIMIT_STYLE)
            show = limits_in_view if limits_in_view is not None else peaks[k] >= limit / 3
            if show:
                ax.set_ylim(-1.08 * limit, 1.08 * limit)
            else:
                pad = 0.08 * (spans[k, 1] - spans[k, 0]) or 0.08 * limit
                ax.set_ylim(spans[k, 0] - pad, spans[k, 1] + pad)
                ax.text(0.02, 0.03, f"limit +-{limit:g} {units[k]} off scale "
                        f"(peak {100 * peaks[k] / limit:.0f} % of it)", transform=ax.transAxes,
                        fontsize="small", color="0.25")
        ax.set_title(f"({'abcd'[k]}) {names[k]}")
        ax.set_ylabel(f"joint {joint + 1} {names[k]} [{units[k]}]")
        ax.grid(alpha=0.3)
    for ax in axes[2:]:
        ax.set_xlabel("t [s]")
    axes[0].legend(fontsize="small")
    axes[1].legend(handles=[h for h in axes[1].get_lines() if h.get_label() == "limit"],
                   fontsize="small", loc="upper right")
    fig.suptitle(f"Fig. 4: joint {joint + 1} trajectory of the three methods")
    return fig


def torque_figure(trajectory: _core.Trajectory, rate_hz: float = 1000.0) -> Figure:
    """tau_j(t) [N m] of every joint, from the task's inverse dynamics (its gravity, payload and
    friction) at samples of `rate_hz`, against the task's torque limits (dashed at +-limit).
    ValueError for a task without torque limits."""
    task = trajectory.task
    if task.torque_max is None:
        raise ValueError("trajectory: its task has no torque limits (torque_max)")
    dynamics = _core.Dynamics(task.robot, gravity=task.gravity, payload=task.payload,
                              viscous=task.viscous if len(task.viscous) else None,
                              coulomb=task.coulomb if len(task.coulomb) else None)
    samples = trajectory.sample(rate_hz)
    tau = dynamics.inverse_dynamics(samples.q, samples.qd, samples.qdd)
    n = task.dof
    cols = 2 if n > 3 else 1
    rows = -(-n // cols)
    fig = Figure(figsize=(11.0, 2.2 * rows + 1.0), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, cols, sharex=True)).ravel()
    for j in range(n):
        ax = axes[j]
        limit = float(task.torque_max[j])
        ax.plot(samples.t, tau[:, j], linewidth=1.2)
        ax.axhline(limit, label="limit", **LIMIT_STYLE)
        ax.axhline(-limit, **LIMIT_STYLE)
        peak = np.max(np.abs(tau[:, j]))
        ax.set_ylabel(f"tau {j + 1} [N m]")
        ax.set_title(f"{task.joint_names[j]}: peak {100 * peak / limit:.0f} % of {limit:g} N m",
                     fontsize="small")
        ax.grid(alpha=0.3)
    for ax in axes[n:]:
        ax.set_visible(False)
    for ax in axes[max(n - cols, 0):n]:
        ax.set_xlabel("t [s]")
    fig.suptitle(f"Joint torques (payload {task.payload.mass:g} kg, sampled at {rate_hz:g} Hz)")
    return fig


def tool_speed_figure(trajectories: Mapping[str, _core.Trajectory],
                      rate_hz: float = 1000.0) -> Figure:
    """The tool (flange) speed |J_v(q) q'| [m/s] along the path: against the distance travelled
    [m] (the arc length, to the deviation), one line per trajectory (same robot), sampled at
    `rate_hz`, with each task's tool_speed_max (dashed), its process speeds (green, the +-1 %
    band over the intervals that hold them) and the certified peak (check()) in the legend."""
    _require_items("trajectories", trajectories)
    fig = Figure(figsize=(9.0, 4.0), layout="constrained")
    ax = fig.subplots()
    limits = set()
    drawn = False
    for name, trajectory in trajectories.items():
        task = trajectory.task
        if task.robot is None:
            raise ValueError(f"trajectories[{name!r}]: its task has no robot")
        samples = trajectory.sample(rate_hz)
        speed = np.array([np.linalg.norm(task.robot.jacobian(q)[:3] @ qd)
                          for q, qd in zip(samples.q, samples.qd)])
        travelled = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1])
                                                     * np.diff(samples.t))])
        peak = trajectory.check(rate_hz).tool_speed.certified
        ax.plot(travelled, speed, linewidth=1.2, label=f"{name}: T {trajectory.duration:.3g} s, "
                                                       f"peak <= {peak:.4g} m/s certified")
        if task.tool_speed_max is not None:
            limits.add(float(task.tool_speed_max))
        for k, (segment, first, last, v) in enumerate(task.process_bands):
            # the band's intervals, as distance travelled: the knot times mapped onto the samples
            window = np.interp(trajectory.times[[first, last + 1]], samples.t, travelled)
            ax.fill_between(window, (1 - PROCESS_RIPPLE) * v, (1 + PROCESS_RIPPLE) * v,
                            color="tab:green", alpha=0.25, linewidth=0,
                            label="process speed +-1 %" if k == 0 and not drawn else None)
            ax.hlines(v, *window, color="tab:green", linewidth=1.0)
            ax.annotate(f"segments[{segment}] {v:g} m/s", (window.mean(), v), fontsize="small",
                        xytext=(0, -12), textcoords="offset points", ha="center",
                        color="tab:green")
            drawn = True
    for k, limit in enumerate(sorted(limits)):
        ax.axhline(limit, label="tool_speed_max" if k == 0 else None, **LIMIT_STYLE)
    ax.set_xlabel("distance along the path [m]")
    ax.set_ylabel("tool speed [m/s]")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.suptitle(f"Tool speed along the path (sampled at {rate_hz:g} Hz)")
    return fig


def path_figure(task: _core.Task, axis_every: int = 10, axis_length: float = 0.05,
                show_base: bool = True) -> Figure:
    """3-D view of the task's Cartesian path (base frame, [m]) with its N + 1 waypoints at
    s(t_i), the segment junctions, the tool z-axis every `axis_every` waypoints (length
    `axis_length` [m]) and, if show_base, the robot base at the origin; equal axis scaling."""
    if isinstance(axis_every, bool) or not isinstance(axis_every, (int, np.integer)) or \
            axis_every < 1:
        raise ValueError(f"axis_every must be an integer >= 1, got {axis_every!r}")
    path = task.path
    fig = Figure(figsize=(8.0, 7.0), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    curve = path.position(np.linspace(0.0, path.length, 800))
    ax.plot(*curve.T, color="tab:blue", linewidth=1.5, label="path")
    points = path.position(task.arc_lengths)
    ax.scatter(*points.T, s=5, color="tab:red", depthshade=False,
               label=f"{len(points)} waypoints s(t_i)")
    junctions = path.position(path.segment_starts[1:])
    if len(junctions):
        ax.scatter(*junctions.T, s=40, marker="D", color="black", depthshade=False,
                   label="segment junctions")
    chosen = task.arc_lengths[::axis_every]
    poses = path.pose(chosen)
    ax.quiver(*poses[:, :3, 3].T, *poses[:, :3, 2].T, length=axis_length, color="tab:green",
              linewidth=1.0, label="tool z-axis")
    cloud = [curve]
    if show_base:
        ax.scatter([0.0], [0.0], [0.0], s=60, marker="^", color="0.3", depthshade=False,
                   label=f"{task.robot.name} base")
        cloud.append(np.zeros((1, 3)))
    cloud = np.vstack(cloud + [poses[:, :3, 3] + axis_length * poses[:, :3, 2]])
    center = (cloud.min(axis=0) + cloud.max(axis=0)) / 2
    half = (cloud.max(axis=0) - cloud.min(axis=0)).max() / 2 * 1.05
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)
    ax.set_zlim(center[2] - half, center[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(loc="upper left", fontsize="small")
    ax.set_title(f"Task path: {len(path.segments)} segments, {path.length:.3f} m")
    return fig


def pareto_figure(front: Sequence[tuple[float, float]], marks: Mapping[str, tuple[float, float]],
                  topp_time: float | None = None, title: str = "") -> Figure:
    """The time-jerk Pareto front (beyond the paper): `front` (T [s], J [rad/s^3]) in sweep order
    as a line with its points, `marks` {method: (T, J)} (Uniform, PSO, HPSO) as markers, and
    TOPP-RA's duration (time alone) as a vertical line when given."""
    if len(front) == 0:
        raise ValueError("front must hold at least one point, got none")
    fig = Figure(figsize=(7.0, 4.5), layout="constrained")
    ax = fig.subplots()
    t, j = np.asarray(front, dtype=float).T
    ax.plot(t, j, "-o", color="tab:purple", markersize=3, label="Pareto front (SQP)")
    for method, (tm, jm) in marks.items():
        style = _style(method)
        ax.plot([tm], [jm], "s", color=style["color"], markersize=7,
                label=f"{style['label']} ({tm:.3g} s, {jm:.3g})")
    if topp_time is not None:
        ax.axvline(topp_time, **LIMIT_STYLE, label=f"TOPP-RA time alone {topp_time:.3g} s")
    ax.set_xlabel("total time T [s]")
    ax.set_ylabel("jerk measure J [rad/s^3]")
    ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title or "time-jerk Pareto front (beyond the paper)")
    return fig


def evaluations_figure(swarms: Mapping[str, tuple[int, ArrayLike]],
                       gradient: Mapping[str, ArrayLike], particles: int, iterations: int,
                       uniform_fitness: float | None = None) -> Figure:
    """Fig. 3 against objective evaluations (beyond the paper), so that the comparison is fair:
    swarms[method] = (particles, histories (iters,) or (R, iters)) at evaluations particles x
    (k + 1) (the median over seeds); gradient["sqp"] the best certified-feasible fitness per SQP
    evaluation; gradient["hpso_sqp"] the swarm's `iterations` bests (of `particles` each) then
    the SQP's per evaluation. Log evaluation axis."""
    fig = Figure(figsize=(7.5, 4.5), layout="constrained")
    ax = fig.subplots()
    for method, (m, history) in swarms.items():
        runs = np.atleast_2d(np.asarray(history, dtype=float))
        x = m * np.arange(1, runs.shape[1] + 1)
        style = _style(method)
        ax.plot(x, np.median(runs, axis=0), color=style["color"], label=style["label"])
    for method, history in gradient.items():
        h = np.asarray(history, dtype=float)
        if method == "hpso_sqp":
            x = np.concatenate([particles * np.arange(1, iterations + 1),
                                particles * iterations + np.arange(1, len(h) - iterations + 1)])
        else:
            x = np.arange(1, len(h) + 1)
        style = _style(method)
        finite = np.isfinite(h)
        # HPSO+SQP repeats HPSO's curve up to the budget: dashed, so that HPSO's stays visible
        ax.plot(x[finite], h[finite], color=style["color"], linewidth=2,
                linestyle="--" if method == "hpso_sqp" else "-",
                label=f"{style['label']} (beyond the paper): {h[-1]:.4f} after {x[-1]} "
                      "evaluations")
    if uniform_fitness is not None:
        ax.axhline(uniform_fitness, color=STYLE["uniform"]["color"], linestyle="--",
                   label=f"Uniform {uniform_fitness:.4f}")
    ax.set_xscale("log")
    ax.set_xlabel("objective evaluations (SQP: objective + gradient)")
    ax.set_ylabel("best fitness a T + b J")
    ax.grid(alpha=0.3, which="both")
    fig.legend(fontsize=8, loc="outside lower center", ncols=2)  # every curve stays visible
    ax.set_title("Fig. 3 by evaluations: swarm and gradient planners")
    return fig


def splice_figure(joined, joint: int = 0, rate_hz: float = 500.0) -> Figure:
    """Replanning while moving: position, velocity and acceleration of `joint` (0-based) of a
    spliced trajectory (timejerk.splice's JoinedTrajectory) over time, the running plan's tail
    after the splice dashed, the splice time marked, the limits dotted."""
    old, new = joined.parts[0].trajectory, joined.parts[-1].trajectory
    at = float(joined.junctions[0])
    if isinstance(joint, bool) or not isinstance(joint, (int, np.integer)) or \
            not 0 <= joint < old.task.dof:
        raise ValueError(f"joint must be an integer in 0..{old.task.dof - 1} (0-based), got "
                         f"{joint!r}")
    fig = Figure(figsize=(9.0, 7.0), layout="constrained")
    axes = fig.subplots(3, 1, sharex=True)
    names, units = ("position", "velocity", "acceleration"), ("rad", "rad/s", "rad/s^2")
    joined_t = np.linspace(0.0, joined.duration, max(int(joined.duration * rate_hz), 2) + 1)
    tail_t = np.linspace(at, old.duration, max(int((old.duration - at) * rate_hz), 2) + 1)
    limits = _limits(new.task, joint)
    for k, ax in enumerate(axes):
        ax.plot(joined_t, joined.evaluate(joined_t, k)[:, joint], color="C0", linewidth=1.4,
                label="spliced trajectory")
        ax.plot(tail_t, old.spline.evaluate(tail_t, k)[:, joint], color="C3", linestyle="--",
                linewidth=1.2, label="running plan's tail (replaced)")
        ax.axvline(at, color="0.4", linewidth=0.8, linestyle=":")
        if limits[k] is not None:
            ax.axhline(limits[k], label="limit", **LIMIT_STYLE)
            ax.axhline(-limits[k], **LIMIT_STYLE)
        ax.set_ylabel(f"joint {joint + 1} {names[k]} [{units[k]}]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Splice at t = {at:.3g} s: q, q', q'' continuous across the junction")
    return fig
