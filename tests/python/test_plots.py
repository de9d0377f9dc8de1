"""timejerk.plots: each figure's artists hold the data they claim (checked against independent
references: the spline evaluated directly, FK of the joint waypoints, percentiles by hand)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure
from matplotlib.image import imread

import timejerk
from timejerk import plots


@pytest.fixture(scope="module")
def task(paper):
    return paper


@pytest.fixture(scope="module")
def results(task):
    out = {"uniform": timejerk.optimize(task, "uniform")}
    for method in ("pso", "hpso"):
        out[method] = timejerk.optimize(task, method, seed=3, particles=16, iterations=12)
    return out


def limit_lines(ax):
    return sorted(line.get_ydata()[0] for line in ax.get_lines()
                  if line.get_linestyle() == "--" and line.get_color() == "black")


def test_intervals_figure_bars_are_dt(results):
    fig = plots.intervals_figure({m: r.dt for m, r in results.items()})
    assert isinstance(fig, Figure)
    axes = fig.axes
    assert len(axes) == 3
    for ax, (method, r) in zip(axes, results.items()):
        bars = ax.patches
        assert len(bars) == 100
        np.testing.assert_array_equal([b.get_height() for b in bars], r.dt)
        np.testing.assert_allclose([b.get_x() + b.get_width() / 2 for b in bars],
                                   np.arange(1, 101))
        assert limit_lines(ax) == [pytest.approx(0.2, abs=1e-12)]  # the uniform interval
        assert f"{plots.STYLE[method]['label']}: T = {r.total_time:.3f} s" in \
            ax.get_legend_handles_labels()[1]


def percentile(values: np.ndarray, q: float) -> float:
    """Linear-interpolation percentile (NumPy's default method), written out."""
    v = np.sort(values)
    pos = q / 100 * (len(v) - 1)
    lo = int(np.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def test_convergence_figure_median_and_band():
    rng = np.random.default_rng(7)
    runs = np.sort(rng.uniform(10, 20, size=(5, 30)), axis=1)[:, ::-1]  # non-increasing
    single = runs[0]
    fig = plots.convergence_figure({"pso": runs, "hpso": single}, uniform_fitness=18.5)
    (ax,) = fig.axes
    lines = {line.get_label(): line for line in ax.get_lines()}
    median = lines["PSO median, 10-90 % band"]
    np.testing.assert_array_equal(median.get_xdata(), np.arange(1, 31))
    np.testing.assert_allclose(median.get_ydata(), [percentile(runs[:, i], 50)
                                                    for i in range(30)], rtol=1e-14)
    np.testing.assert_array_equal(lines["HPSO"].get_ydata(), single)
    assert lines["Uniform 18.5000"].get_ydata()[0] == 18.5
    (band,) = [c for c in ax.collections if isinstance(c, PolyCollection)]  # one band: R > 1
    vertices = band.get_paths()[0].vertices
    for i in range(30):
        ys = vertices[np.isclose(vertices[:, 0], i + 1), 1]
        assert ys.min() == pytest.approx(percentile(runs[:, i], 10), rel=1e-12)
        assert ys.max() == pytest.approx(percentile(runs[:, i], 90), rel=1e-12)
    assert "5 seeds" in ax.get_title()


def test_initialization_figure_dots_are_final_fitness():
    rng = np.random.default_rng(1)
    histories = {(m, i): np.sort(rng.uniform(12, 20, size=(4, 10)), axis=1)[:, ::-1]
                 for i in ("box_with_baseline", "box") for m in ("pso", "hpso")}
    fig = plots.initialization_figure(histories, uniform_fitness=18.0)
    left, right = fig.axes
    dots = right.collections
    assert len(dots) == 4
    for dot, runs in zip(dots, histories.values()):
        np.testing.assert_array_equal(np.sort(dot.get_offsets()[:, 1]), np.sort(runs[:, -1]))
    medians = [line for line in right.get_lines() if line.get_color() == "black"]
    np.testing.assert_allclose([m.get_ydata()[0] for m in medians],
                               [percentile(r[:, -1], 50) for r in histories.values()])
    assert [t.get_text() for t in right.get_xticklabels()] == ["box_with_baseline", "box"]
    curves = [line for line in left.get_lines() if line.get_label() != "Uniform"]
    assert [c.get_linestyle() for c in curves] == ["-", "-", "--", "--"]


@pytest.mark.parametrize("joint", [1, 4])
def test_joint_figure_lines_are_the_trajectory(results, task, joint):
    fig = plots.joint_figure({m: r.trajectory for m, r in results.items()}, joint, rate_hz=100.0)
    axes = fig.axes
    assert len(axes) == 4
    for k, ax in enumerate(axes):
        curves = [line for line in ax.get_lines() if line.get_linestyle() == "-"]
        assert len(curves) == 3
        for line, r in zip(curves, results.values()):
            t = line.get_xdata()
            assert t[0] == 0 and t[-1] == pytest.approx(r.total_time, abs=1e-12)
            np.testing.assert_allclose(np.diff(t)[:-1], 0.01, atol=1e-12)
            np.testing.assert_allclose(line.get_ydata(),
                                       r.trajectory.spline.evaluate(t, k)[:, joint],
                                       rtol=1e-12, atol=1e-12)
    assert limit_lines(axes[0]) == [] and limit_lines(axes[3]) == []  # no position/jerk limits
    assert limit_lines(axes[1]) == [-task.vmax[joint], task.vmax[joint]]
    assert limit_lines(axes[2]) == [-task.amax[joint], task.amax[joint]]


def test_joint_figure_limit_view(results, task):
    trajectories = {m: r.trajectory for m, r in results.items()}
    peak_v = max(np.abs(r.trajectory.sample(100.0).qd[:, 1]).max() for r in results.values())
    assert peak_v < task.vmax[1] / 3  # joint 2 of the paper task uses little of its limit
    auto = plots.joint_figure(trajectories, 1, rate_hz=100.0).axes[1]
    lo, hi = auto.get_ylim()
    assert hi < task.vmax[1] and lo > -task.vmax[1] and hi >= peak_v
    assert any("off scale" in t.get_text() for t in auto.texts)
    forced = plots.joint_figure(trajectories, 1, rate_hz=100.0, limits_in_view=True).axes[1]
    assert forced.get_ylim() == pytest.approx((-1.08 * task.vmax[1], 1.08 * task.vmax[1]))
    assert not forced.texts


def test_joint_figure_draws_a_jerk_limit(task):
    limited = task.replace(jmax=[5, 6, 7, 8, 9, 10])
    r = timejerk.optimize(limited, "uniform")
    jerk_ax = plots.joint_figure({"uniform": r.trajectory}, 2).axes[3]
    assert limit_lines(jerk_ax) == [-7.0, 7.0]


def test_path_figure(task):
    fig = plots.path_figure(task, axis_every=10, axis_length=0.05)
    (ax,) = fig.axes
    (line,) = ax.get_lines()
    xyz = np.array(line.get_data_3d()).T
    np.testing.assert_allclose(xyz, task.path.position(np.linspace(0, task.path.length, 800)))
    scatters = {c.get_label(): c for c in ax.collections}
    points = np.array(scatters["101 waypoints s(t_i)"]._offsets3d).T
    flange = task.robot.fk(task.waypoints)[:, :3, 3]  # the IK waypoints put the tool there
    np.testing.assert_allclose(points, flange, atol=1e-9)
    junctions = np.array(scatters["segment junctions"]._offsets3d).T
    np.testing.assert_allclose(junctions, task.path.position(task.path.segment_starts[1:]))
    arrows = scatters["tool z-axis"]._segments3d  # 11 shafts, then two head strokes each
    assert len(arrows) == 3 * 11
    poses = task.robot.fk(task.waypoints[::10])
    for shaft, pose in zip(arrows[:11], poses):
        tail, tip = pose[:3, 3], pose[:3, 3] + 0.05 * pose[:3, 2]
        ends = np.asarray(shaft)
        assert np.allclose(ends, [tail, tip], atol=1e-9) or \
            np.allclose(ends, [tip, tail], atol=1e-9), (ends, tail, tip)
    spans = [np.ptp(lim) for lim in (ax.get_xlim(), ax.get_ylim(), ax.get_zlim())]
    assert spans == pytest.approx([spans[0]] * 3)  # equal scaling
    assert np.allclose(ax.get_box_aspect() / ax.get_box_aspect()[0], 1)


def test_save_writes_a_png(results, tmp_path):
    fig = plots.intervals_figure({"uniform": results["uniform"].dt})
    plots.save(fig, tmp_path / "x.png", dpi=50)
    image = imread(tmp_path / "x.png")
    assert image.shape[:2] == (int(fig.get_figheight() * 50), int(fig.get_figwidth() * 50))


def test_import_needs_no_display_and_leaves_pyplot_alone():
    code = ("import sys, timejerk.plots as p, numpy as np\n"
            "assert 'matplotlib.pyplot' not in sys.modules\n"
            "fig = p.intervals_figure({'pso': np.ones(4)})\n"
            "import matplotlib.pyplot as plt\n"
            "assert plt.get_fignums() == []\n")
    env = {"PATH": "/usr/bin:/bin", "MPLBACKEND": ""}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=120)
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("call, message", [
    (lambda r, t: plots.joint_figure({"uniform": r["uniform"].trajectory}, 6),
     "joint must be an integer in 0..5 (0-based), got 6"),
    (lambda r, t: plots.joint_figure({"uniform": r["uniform"].trajectory}, -1),
     "joint must be an integer in 0..5 (0-based), got -1"),
    (lambda r, t: plots.joint_figure({"uniform": r["uniform"].trajectory}, 1.0),
     "joint must be an integer in 0..5 (0-based), got 1.0"),
    (lambda r, t: plots.joint_figure({}, 1), "trajectories must hold at least one method"),
    (lambda r, t: plots.intervals_figure({}), "dts must hold at least one method"),
    (lambda r, t: plots.path_figure(t, axis_every=0), "axis_every must be an integer >= 1, got 0"),
])
def test_bad_arguments_are_value_errors_naming_them(results, task, call, message):
    with pytest.raises(ValueError) as info:
        call(results, task)
    assert str(info.value).startswith(message), str(info.value)
