"""Constant-speed process segments (beyond the paper): Line/Arc speed=, held by the planner
within 1 % (measured against FK at 10 kHz), errors for speeds the limits cannot hold or that
would start from rest, and the task file's `speed` key."""

import numpy as np
import pytest

import timejerk as tj
from timejerk.certify.process import process_ripple
from timejerk.taskfile import dump_task, parse_task_file


def with_speed(task, index, speed):
    segments = list(task.path.segments)
    segments[index] = segments[index].with_speed(speed)
    return task.replace(path=tj.Path(segments))


@pytest.fixture(scope="module")
def ramp(paper):
    """Task.paper() with 0.08 m/s on its ramp line (segment 3, mid-path)."""
    task = with_speed(paper, 3, 0.08)
    return task, tj.optimize(task, "sqp")


def fk_speed(trajectory, t):
    """The flange speed by central differences of FK positions (independent of the Jacobian)."""
    robot, spline = trajectory.task.robot, trajectory.spline
    h = 1e-6
    p1 = np.array([robot.fk(q)[:3, 3] for q in spline.evaluate(np.minimum(t + h, trajectory.duration))])
    p0 = np.array([robot.fk(q)[:3, 3] for q in spline.evaluate(np.maximum(t - h, 0.0))])
    return np.linalg.norm(p1 - p0, axis=1) / (2 * h)


def test_the_ramp_line_is_held_at_its_speed_within_one_percent(ramp, paper):
    task, result = ramp
    assert result.feasible
    assert result.trajectory.check().within_limits  # the limits certified everywhere
    [(segment, first, last, speed)] = task.process_bands
    assert (segment, speed) == (3, 0.08)
    # the band covers the segment: its first knot at or before the segment's start, the last after
    s = task.arc_lengths
    start = task.path.segment_starts[3]
    assert s[first] <= start < s[first + 1]
    assert s[last] < start + task.path.segments[3].length <= s[last + 1]
    times = result.trajectory.times
    t = np.linspace(times[first], times[last + 1], int((times[last + 1] - times[first]) * 1e4) + 1)
    v = fk_speed(result.trajectory, t)
    assert np.max(np.abs(v / 0.08 - 1)) <= 0.01
    [measured] = process_ripple(result.trajectory)
    assert measured.ripple <= 0.01
    assert measured.ripple == pytest.approx(np.max(np.abs(v / 0.08 - 1)), abs=1e-5)
    # certified over continuous time: never inside the 10 kHz samples, within 1e-5 v of them
    [certified] = result.trajectory.check().process
    assert certified.segment == 3 and certified.speed == 0.08
    assert certified.minimum <= v.min() and certified.maximum >= v.max()
    assert certified.minimum >= v.min() - 2e-5 * 0.08 and certified.maximum <= v.max() + 2e-5 * 0.08
    assert measured.ripple <= certified.ripple <= 0.01
    assert certified.spread == pytest.approx((certified.maximum - certified.minimum) / 0.08)
    assert measured.step < 1e-3 * 0.08  # the samples are dense against the 1 % band
    # elsewhere the plan is free: faster than the speed somewhere, and not slower than needed
    uniform = tj.optimize(paper, "uniform")
    assert result.total_time < uniform.total_time


def test_the_process_speed_is_not_a_free_plan(paper, ramp):
    """Without the process speed the ramp line moves at another speed: the band is what holds."""
    task, result = ramp
    free = tj.optimize(paper, "sqp")
    [(segment, first, last, speed)] = task.process_bands
    times = free.trajectory.times
    t = np.linspace(times[first], times[last + 1], 400)
    assert np.max(np.abs(fk_speed(free.trajectory, t) / 0.08 - 1)) > 0.2


def test_a_process_segment_that_starts_the_path_needs_a_lead_in(paper):
    with pytest.raises(tj.ProcessSpeedError, match=r"path.segments\[0\].*lead-in") as caught:
        with_speed(paper, 0, 0.05)
    assert caught.value.segment == 0 and caught.value.arc_length == 0.0
    with pytest.raises(tj.ProcessSpeedError, match=r"path.segments\[5\].*lead-out"):
        with_speed(paper, 5, 0.05)


def test_a_speed_beyond_the_joint_limits_names_the_segment_and_the_point(paper):
    with pytest.raises(tj.ProcessSpeedError, match=r"path.segments\[3\].*joint .*s = ") as caught:
        with_speed(paper, 3, 3.0)
    error = caught.value
    assert error.segment == 3 and error.joint is not None
    start = paper.path.segment_starts[3]
    assert start - 0.05 <= error.arc_length <= start + paper.path.segments[3].length + 0.05
    assert isinstance(error, tj.Error)


def test_speed_is_validated_and_round_trips_through_the_task_file(paper):
    with pytest.raises(ValueError, match="speed"):
        paper.path.segments[3].with_speed(-1.0)
    task = with_speed(paper, 3, 0.08)
    text = dump_task(task)
    assert "speed = 0.08" in text
    back = parse_task_file(text).task
    assert [s.speed for s in back.path.segments] == [None, None, None, 0.08, None, None]
    assert back.process_bands == task.process_bands
    bad = text.replace("speed = 0.08", "speed = 0")
    with pytest.raises(ValueError, match=r"path.segments\[3\].speed"):
        parse_task_file(bad)


def test_plan_prints_the_ripple_and_the_figure_draws_the_band(ramp, tmp_path, capsys):
    from timejerk import plots
    from timejerk.cli.main import main

    task, result = ramp
    fig = plots.tool_speed_figure({"ramp": result.trajectory}, rate_hz=500.0)
    ax = fig.axes[0]
    band = [c for c in ax.collections if c.get_label() == "process speed +-1 %"]
    assert len(band) == 1
    y = band[0].get_paths()[0].vertices[:, 1]
    assert y.min() == pytest.approx(0.08 * 0.99) and y.max() == pytest.approx(0.08 * 1.01)
    task_file = tmp_path / "ramp.toml"
    task_file.write_text(dump_task(task))
    code = main(["plan", str(task_file), "--out", str(tmp_path), "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    [line] = [row for row in out.splitlines() if row.strip().startswith("process")]
    [measured] = process_ripple(result.trajectory)
    [certified] = result.trajectory.check().process
    assert "segments[3] at 0.08 m/s" in line and f"ripple {100 * certified.ripple:.3g} %" in line
    assert f"measured {100 * measured.ripple:.3g} %" in line and "certified" in line
    assert "speed <= " in out  # the certified peak


def test_the_servoj_stream_keeps_the_process_speed_at_500_hz(ramp, tmp_path):
    from timejerk.certify.process import stream_ripple
    from timejerk.io.export import export_urscript

    task, result = ramp
    [stream] = stream_ripple(result.trajectory, 0.002)
    [dense] = process_ripple(result.trajectory)
    assert stream.rate_hz == pytest.approx(500.0)
    assert stream.ripple <= 0.01
    # the chord speed per period lies within the instantaneous speed's range (to its curvature)
    assert dense.minimum - 1e-6 <= stream.minimum and stream.maximum <= dense.maximum + 1e-9
    # the same targets as the exported script: its servoj positions give the same chords
    export_urscript(result, tmp_path / "ramp.script", period=0.002)
    rows = [line for line in (tmp_path / "ramp.script").read_text().splitlines()
            if line.strip().startswith("servoj([")]
    q = np.array([[float(x) for x in line.split("[")[1].split("]")[0].split(",")] for line in rows])
    p = np.array([task.robot.fk(a)[:3, 3] for a in q])
    t = np.arange(len(q)) * 0.002
    chord = np.linalg.norm(np.diff(p, axis=0), axis=1) / 0.002
    inside = (t[:-1] >= stream.start_time) & (t[1:] <= stream.end_time)
    assert np.max(np.abs(chord[inside] / 0.08 - 1)) == pytest.approx(stream.ripple, abs=2e-4)
    with pytest.raises(ValueError, match="period"):
        stream_ripple(result.trajectory, 0.0)


def test_the_certified_ripple_holds_against_100_khz_samples_around_its_extremes(ramp):
    """100 kHz (Jacobian speeds) in 20 ms windows about the certified extremes' times, and the
    JSON record keeps the certificate."""
    task, result = ramp
    trajectory = result.trajectory
    [certified] = trajectory.check().process
    rng = tj.tool_speed_range(task.robot, trajectory.spline, certified.start_time,
                              certified.end_time, 1e-5 * 0.08)
    assert rng.minimum == certified.minimum and rng.maximum == certified.maximum
    for at in (rng.minimum_time, rng.maximum_time):
        t = np.clip(np.linspace(at - 0.01, at + 0.01, 2001), certified.start_time,
                    certified.end_time)
        q, qd = trajectory.spline.evaluate(t, 0), trajectory.spline.evaluate(t, 1)
        v = np.array([np.linalg.norm(task.robot.jacobian(a)[:3] @ b) for a, b in zip(q, qd)])
        assert certified.minimum <= v.min() and v.max() <= certified.maximum


def test_a_ripple_beyond_one_percent_fails_the_check(paper):
    """A uniform timing does not hold the process speed: check() names the ripple."""
    from timejerk.certify.check import violations

    task = with_speed(paper, 3, 0.08)
    result = tj.optimize(task, "uniform")
    checked = result.trajectory.check()
    [certified] = checked.process
    assert certified.ripple > 0.01 and not checked.within_process and not checked.within_limits
    assert any("certified ripple" in v and "path.segments[3]" in v
               for v in violations(checked, task))
