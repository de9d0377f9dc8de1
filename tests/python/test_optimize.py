"""timejerk.optimize on Task.paper(): results, determinism, feasibility, control, bad input."""

import numpy as np
import pytest

import timejerk as tj

BUDGET = dict(particles=30, iterations=60)


@pytest.fixture(scope="module")
def uniform(paper_uniform):
    return paper_uniform


def test_uniform_is_the_baseline(paper, uniform):
    np.testing.assert_array_equal(uniform.dt, paper.uniform_dt)
    e = paper.objective.evaluate(paper.uniform_dt)
    assert (uniform.total_time, uniform.jerk, uniform.fitness) == (e.total_time, e.jerk, e.fitness)
    assert uniform.feasible and uniform.method is tj.Method.uniform
    assert uniform.iterations == 0 and len(uniform.history) == 0 and uniform.evaluations == 1


@pytest.mark.parametrize("method", ["pso", "hpso"])
def test_swarms_beat_the_uniform_baseline(paper, uniform, method):
    r = tj.optimize(paper, method, seed=3, **BUDGET)
    assert r.method is tj.Method[method]
    assert r.feasible and r.fitness < uniform.fitness - 1.0
    assert r.total_time < uniform.total_time
    assert r.evaluations == 30 * 60 and r.iterations == 60 and len(r.history) == 60
    # The history is the best fitness so far: non-increasing, ending at the result.
    assert np.all(np.diff(r.history) <= 0) and r.history[-1] == r.fitness
    assert np.all(np.asarray(r.mean_history) >= np.asarray(r.history))
    # The baseline is particle 0, so even the first iteration is at least as good as uniform.
    assert r.history[0] <= uniform.fitness
    # Interval lengths stay in the default box [0.25, 2] x 0.2 s.
    assert np.all(r.dt >= 0.05 - 1e-15) and np.all(r.dt <= 0.4 + 1e-15)
    e = paper.objective.evaluate(r.dt)
    assert (e.total_time, e.jerk, e.fitness, e.feasible) == (r.total_time, r.jerk, r.fitness, True)
    assert r.total_time == pytest.approx(r.dt.sum(), rel=1e-14)


def test_same_seed_is_bit_identical_for_any_thread_count(paper):
    one = tj.optimize(paper, "hpso", seed=7, threads=1, **BUDGET)
    two = tj.optimize(paper, "hpso", seed=7, threads=2, **BUDGET)
    again = tj.optimize(paper, "hpso", seed=7, threads=2, **BUDGET)
    for r in (two, again):
        np.testing.assert_array_equal(r.dt, one.dt)
        np.testing.assert_array_equal(r.history, one.history)
        np.testing.assert_array_equal(r.mean_history, one.mean_history)
    other = tj.optimize(paper, "hpso", seed=8, threads=2, **BUDGET)
    assert not np.array_equal(other.dt, one.dt)


def test_pure_box_start_is_still_feasible_and_options_pass_through(paper):
    r = tj.optimize(paper, "pso", seed=1, initialization="box", **BUDGET)
    assert r.feasible  # the returned best is feasible once any feasible point was seen
    s = tj.optimize(paper, "hpso", seed=1, subgroups=3, breeding_probability=0.3,
                    inertia_schedule=tj.InertiaSchedule.linear, box_lo=0.5, box_hi=1.5, **BUDGET)
    assert np.all(s.dt >= 0.1 - 1e-15) and np.all(s.dt <= 0.3 + 1e-15)
    penalty = tj.optimize(paper, "hpso", seed=1, constraint_handling="penalty", **BUDGET)
    assert penalty.feasible


def test_callback_sees_every_iteration_and_can_cancel(paper):
    seen = []

    def callback(iteration, best, mean):
        seen.append((iteration, best, mean))
        return iteration < 4

    r = tj.optimize(paper, "hpso", seed=0, callback=callback, **BUDGET)
    assert r.status is tj.SwarmStatus.cancelled and r.iterations == 5
    assert [i for i, _, _ in seen] == [0, 1, 2, 3, 4]
    assert [b for _, b, _ in seen] == list(r.history)
    assert [m for _, _, m in seen] == list(r.mean_history)
    assert r.feasible  # the best so far, with its full evaluation


def test_exceptions_from_the_callback_propagate(paper):
    def interrupt(iteration, best, mean):
        if iteration == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tj.optimize(paper, "pso", callback=interrupt, **BUDGET)

    def broken(iteration, best, mean):
        raise RuntimeError("callback failed")

    with pytest.raises(RuntimeError, match="callback failed"):
        tj.optimize(paper, "hpso", callback=broken, **BUDGET)


def test_progress_bar_goes_to_stderr(paper, capsys):
    tj.optimize(paper, "hpso", progress=True, particles=10, iterations=5)
    captured = capsys.readouterr()
    assert captured.out == "" and "hpso" in captured.err


def test_bad_arguments_raise_value_errors(paper):
    with pytest.raises(ValueError, match=r"method must be 'uniform', 'pso', 'hpso', 'sqp' or 'hpso\+sqp', got 'ga'"):
        tj.optimize(paper, "ga")
    with pytest.raises(ValueError, match="unknown optimizer option 'partcles'; did you mean 'particles'"):
        tj.optimize(paper, "hpso", partcles=10)
    with pytest.raises(ValueError, match="initialization must be one of"):
        tj.optimize(paper, "hpso", initialization="random")
    with pytest.raises(ValueError, match="particles"):
        tj.optimize(paper, "hpso", particles=0)
    with pytest.raises(ValueError, match="box_hi must be > box_lo"):
        tj.optimize(paper, "hpso", box_lo=1.0, box_hi=0.5, **BUDGET)
    with pytest.raises(ValueError, match="box_lo must be finite and > 0"):
        tj.optimize(paper, "hpso", box_lo=0.0, **BUDGET)


@pytest.mark.parametrize("options, message", [
    (dict(seed=1.5), "seed must be an integer, got 1.5"),
    (dict(seed="1"), "seed must be an integer, got '1'"),
    (dict(seed=True), "seed must be an integer, got True"),
    (dict(iterations=2.0), "iterations must be an integer, got 2.0"),
    (dict(c1="fast"), "c1 must be a number, got 'fast'"),
    (dict(c1=None), "c1 must be a number, got None"),
    (dict(initialization=1), "initialization must be one of box, box_with_baseline, around, "
                             "got 1"),
    (dict(boundary=tj.Initialization.box), "boundary must be one of"),
    (dict(box_lo="a"), "box_lo must be a number, got 'a'"),
    (dict(box_hi=[2.0]), "box_hi must be a number"),
    (dict(callback=3), "callback must be callable or None, got 3"),
])
def test_wrong_types_are_value_errors_naming_the_option(paper, options, message):
    with pytest.raises(ValueError) as info:
        tj.optimize(paper, "hpso", **{**BUDGET, **options})
    assert str(info.value).startswith(message), str(info.value)


def test_numpy_scalars_are_accepted_as_settings(paper):
    a = tj.optimize(paper, "pso", seed=np.int64(3), particles=np.int32(8), iterations=np.int64(4),
                    c1=np.float32(1.5), box_hi=np.float64(1.5))
    b = tj.optimize(paper, "pso", seed=3, particles=8, iterations=4, c1=float(np.float32(1.5)),
                    box_hi=1.5)
    np.testing.assert_array_equal(a.dt, b.dt)
    assert a.seed == 3 and a.iterations == 4


def test_a_task_of_another_type_is_a_clear_type_error():
    with pytest.raises(TypeError, match="task must be a timejerk.Task, got str"):
        tj.optimize("paper.toml")


def test_result_trajectory_samples_and_check(paper):
    r = tj.optimize(paper, "hpso", seed=2, **BUDGET)
    traj = r.trajectory
    np.testing.assert_array_equal(traj.dt, r.dt)
    assert traj.duration == pytest.approx(r.total_time, rel=1e-14)
    np.testing.assert_allclose(traj.times, np.concatenate([[0], np.cumsum(r.dt)]), rtol=1e-14)
    s = traj.sample(500)
    assert s.t[0] == 0.0 and s.t[-1] == traj.duration
    np.testing.assert_allclose(np.diff(s.t[:-1]), 0.002, rtol=1e-9)
    assert 0 < s.t[-1] - s.t[-2] <= 0.002
    np.testing.assert_allclose(s.q[[0, -1]], paper.waypoints[[0, -1]], atol=1e-12)
    np.testing.assert_allclose(s.qd[[0, -1]], 0.0, atol=1e-12)
    # Samples are the spline's values.
    np.testing.assert_array_equal(s.qdd, traj.spline.evaluate(s.t, 2))
    check = traj.check(1000)
    assert check.within_limits and check.rate_hz == 1000
    for sampled, certified in ((check.sampled_max_velocity, r.evaluation.max_velocity),
                               (check.sampled_max_acceleration, r.evaluation.max_acceleration),
                               (check.sampled_max_jerk, r.evaluation.max_jerk)):
        assert np.all(sampled <= certified) and np.all(sampled >= certified * (1 - 1e-3))
    with pytest.raises(ValueError, match="rate must be finite and > 0"):
        traj.sample(0)


def test_cartesian_deviation_matches_a_brute_force_search(paper):
    """check()'s deviation against dense FK and a dense search along the whole path."""
    r = tj.optimize(paper, "hpso", seed=2, **BUDGET)
    check = r.trajectory.check(200)
    s = r.trajectory.sample(200)
    tool = paper.robot.fk(s.q)[:, :3, 3]
    from scipy.spatial import cKDTree

    grid = np.linspace(0, paper.path.length, 1_000_001)
    deviation, _ = cKDTree(paper.path.position(grid)).query(tool)
    # Grid step h = 1.6e-6 m: the nearest grid point is at most sqrt(d^2 + h^2 / 4) away,
    # d + h^2 / (8 d) < d + 1e-8 for the d ~ 1e-4 m found here.
    assert check.max_position_deviation <= deviation.max()
    assert check.max_position_deviation == pytest.approx(deviation.max(), abs=1e-8)
    assert check.worst_time == pytest.approx(s.t[np.argmax(deviation)], abs=1e-12)
    assert 0 < check.max_position_deviation < 2e-3


def test_a_huge_search_box_does_not_end_the_run(paper):
    """Interval vectors the spline system cannot solve (timejerk.Error: dt ratios of ~1e6 and
    more, reached here when positions are clamped at a tiny box_lo) rank last; the run goes on."""
    dt = paper.uniform_dt.copy()
    dt[::2] = 1e-6
    with pytest.raises(tj.Error, match="not numerically positive definite"):
        paper.objective.evaluate(dt)
    r = tj.optimize(paper, "pso", seed=0, box_lo=1e-9, particles=20, iterations=10)
    assert np.isinf(r.mean_history).any()  # some particle failed and ranked last
    assert r.feasible and r.fitness <= tj.optimize(paper, "uniform").fitness


def test_samples_have_no_near_duplicate_end(paper):
    """A duration a hair above a multiple of the period ends on that grid point, replaced by T."""
    dt = paper.uniform_dt.copy()
    dt[-1] += 1e-10  # T = 20 s + 1e-10 s
    s = tj.Trajectory(paper, dt).sample(500)
    assert len(s) == 10001 and s.t[-1] == pytest.approx(20.0, abs=1e-9)
    assert np.diff(s.t).min() > 0.0019
    dt[-1] += 1e-4  # clearly past the grid point: one short last step
    s = tj.Trajectory(paper, dt).sample(500)
    assert len(s) == 10002 and s.t[-1] - s.t[-2] == pytest.approx(1e-4, rel=1e-3)
