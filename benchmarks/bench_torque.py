"""Torque limits: timejerk's torque constraints beside TOPP-RA's JointTorqueConstraint.

Same joint paths for both: M waypoints of a smooth joint-space sweep of the example-robot-data
UR5 (base_link -> tool0) and Panda (panda_link0 -> panda_link8, hand and fingers locked at rest)
URDFs, their velocity and effort limits, an acceleration limit loose enough not to bind
(AMAX), time alone (a = 1, b = 0). TOPP-RA (toppra 0.6, TOPPRA + ParametrizeConstAccel) gets a
cubic spline through the same waypoints, JointVelocityConstraint, JointAccelerationConstraint
and JointTorqueConstraint with pinocchio's rnea as its inverse dynamics (of pinocchio's model of
the whole URDF with the other joints locked, which timejerk's chain reproduces to 1e-9: see
tests/python/test_dynamics.py). Both trajectories are sampled at 10 kHz and their peak
|tau| / tau_max reported: TOPP-RA enforces its constraints at its grid points only, timejerk
plans at torque_samples points per interval and check() certifies the result over continuous
time (interval Newton-Euler over the spline's certified state ranges; the "certified" column).

Then: the same with a jerk limit (timejerk only; v, a, j certified over continuous time), a 5 kg
payload on a built-in UR10e (UR's published mass properties and torque limits) against
MoveIt's 5 rad/s^2 acceleration guess for UR arms on the same path, and the cost of the torque
constraints (CPU and wall time with / without them, the same engine, without and with the
check() that certifies each plan) at M = 100 (NLopt AUGLAG) and M = 1000 waypoints (the O(N)
augmented-Lagrangian engine, which automatic runs there).

Usage: python benchmarks/bench_torque.py
"""

import importlib.metadata
import logging
import time

import numpy as np

import timejerk as tj

RATE = 10_000.0  # [Hz]
AMAX = 200.0  # [rad/s^2], barely binds on these paths (the torques and speeds do)
SAMPLES = 16  # torque samples per interval (Task setting torque_samples, its default)
ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
    "cmeel.prefix/share/example-robot-data/robots")
CASES = {
    "UR5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0",
            [0.0, -1.9, 1.6, -1.2, -1.6, 0.0], [2.4, -0.9, 0.4, -2.4, -0.6, 1.5]),
    "Panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8",
              [-1.2, -0.6, 0.3, -2.4, -0.4, 1.6, 0.2], [1.3, 0.7, -0.5, -1.0, 0.8, 2.8, 1.4]),
}


def sweep(start, end, m: int) -> np.ndarray:
    """m waypoints from start to end with a sideways bow on every joint (a smooth path)."""
    s = np.linspace(0.0, 1.0, m)[:, None]
    start, end = np.asarray(start), np.asarray(end)
    bow = 0.25 * np.sin(np.pi * s) * np.cos(np.arange(start.size))[None, :]
    return start + (end - start) * s + bow


def pin_model(path: str, joint_names):
    import pinocchio as pin

    model = pin.buildModelFromUrdf(path)
    reference = np.clip(pin.neutral(model), model.lowerPositionLimit, model.upperPositionLimit)
    lock = [model.getJointId(n) for n in model.names[1:] if n not in joint_names]
    return pin.buildReducedModel(model, lock, reference) if lock else model


def torque_peak(model, t, q, qd, qdd, tau_max) -> float:
    import pinocchio as pin

    data = model.createData()
    worst = 0.0
    for k in range(len(t)):
        tau = pin.rnea(model, data, q[k], qd[k], qdd[k])
        worst = max(worst, float(np.max(np.abs(tau) / tau_max)))
    return worst


def toppra_plan(model, waypoints, vmax, amax, tau_max, grid: int | None):
    import pinocchio as pin
    import toppra
    import toppra.algorithm
    import toppra.constraint

    data = model.createData()

    def inverse_dynamics(q, v, a):
        return pin.rnea(model, data, q, v, a)

    n = waypoints.shape[1]
    path = toppra.SplineInterpolator(np.linspace(0.0, 1.0, len(waypoints)), waypoints)
    constraints = [
        toppra.constraint.JointVelocityConstraint(np.column_stack([-vmax, vmax])),
        toppra.constraint.JointAccelerationConstraint(np.column_stack([-amax, amax])),
        toppra.constraint.JointTorqueConstraint(inverse_dynamics,
                                                np.column_stack([-tau_max, tau_max]),
                                                np.zeros(n)),
    ]
    extra = {} if grid is None else {"gridpoints": np.linspace(0.0, 1.0, grid + 1)}
    start = time.perf_counter()
    instance = toppra.algorithm.TOPPRA(constraints, path, parametrizer="ParametrizeConstAccel",
                                       **extra)
    trajectory = instance.compute_trajectory()
    elapsed = time.perf_counter() - start
    t = np.arange(0.0, trajectory.duration, 1.0 / RATE)
    return trajectory, elapsed, (t, trajectory(t), trajectory(t, 1), trajectory(t, 2))


def ours(waypoints, robot, vmax, amax, torque=True, jmax=None,
         algorithm=tj.SqpAlgorithm.auglag_lbfgs, **dynamics):
    """Time alone by the SQP planner (NLopt AUGLAG + L-BFGS unless told, from the baseline
    timing)."""
    settings = dict(vmax=vmax, amax=amax, a=1.0, b=0.0)
    if jmax is not None:
        settings["jmax"] = jmax
    if torque:
        settings.update(torque_max="robot", torque_samples=SAMPLES, **dynamics)
    start = time.perf_counter()
    task = tj.Task.from_joint_path(waypoints, robot, **settings)
    result = tj.optimize(task, "sqp", sqp=tj.SqpOptions(algorithm=algorithm))
    elapsed = time.perf_counter() - start
    return result, elapsed


def section_toppra() -> None:
    print("== against TOPP-RA (time alone, torque + velocity limits, 10 kHz samples)")
    print(f"{'robot':6} {'planner':34} {'T [s]':>8} {'ratio':>6} {'compute':>9} "
          f"{'peak |tau|/tau_max':>19} {'certified':>10}")
    for name, (file, base, tip, q0, q1) in CASES.items():
        path = str(ROBOTS / file)
        robot = tj.Robot.from_urdf(path, base, tip)
        model = pin_model(path, robot.joint_names)
        waypoints = sweep(q0, q1, 101)
        vmax, tau_max = robot.velocity_limits, robot.effort_limits
        amax = np.full(robot.dof, AMAX)
        result, elapsed = ours(waypoints, robot, vmax, amax)
        samples = result.trajectory.sample(RATE)
        peak = torque_peak(model, samples.t, samples.q, samples.qd, samples.qdd, tau_max)
        check = result.trajectory.check(1000.0)
        rows = [(f"timejerk SQP, {SAMPLES} samples/interval", result.total_time, elapsed, peak,
                 result.feasible and check.within_limits, float(check.torque_bound.max()))]
        for grid in (None, 400):
            trajectory, t_elapsed, (t, q, qd, qdd) = toppra_plan(model, waypoints, vmax, amax,
                                                                 tau_max, grid)
            rows.append((f"TOPP-RA, grid {'default' if grid is None else grid}",
                         trajectory.duration, t_elapsed,
                         torque_peak(model, t, q, qd, qdd, tau_max), True, None))
        reference = rows[1][1]
        for label, T, seconds, ratio, ok, bound in rows:
            certified = "-" if bound is None else f"{bound:.6f}"
            print(f"{name:6} {label:34} {T:8.4f} {T / reference:6.3f} {seconds * 1e3:7.1f}ms "
                  f"{ratio:19.4f} {certified:>10}{'' if ok else '  (NOT feasible)'}")
        for jmax in (1000.0,):
            result, elapsed = ours(waypoints, robot, vmax, amax, jmax=np.full(robot.dof, jmax))
            samples = result.trajectory.sample(RATE)
            peak = torque_peak(model, samples.t, samples.q, samples.qd, samples.qdd, tau_max)
            ev = result.evaluation
            certified = max((ev.max_velocity / vmax).max(), (ev.max_acceleration / amax).max(),
                            (ev.max_jerk / jmax).max())
            check = result.trajectory.check(1000.0)
            print(f"{name:6} {'timejerk SQP + jmax ' + format(jmax, 'g') + ' rad/s^3':34} "
                  f"{result.total_time:8.4f} {result.total_time / reference:6.3f} "
                  f"{elapsed * 1e3:7.1f}ms {peak:19.4f} {check.torque_bound.max():10.6f}  "
                  f"(v, a, j certified: max ratio {certified:.4f}; feasible "
                  f"{result.feasible and check.within_limits})")


def section_payload() -> None:
    print("== UR10e (UR's published parameters): payload and MoveIt's 5 rad/s^2 guess")
    robot = tj.Robot.ur10e()
    waypoints = sweep([0.0, -2.0, 1.8, -1.4, -1.6, 0.0], [2.2, -1.0, 0.6, -2.2, -0.8, 1.2], 101)
    vmax, amax = robot.velocity_limits, np.full(6, AMAX)
    rows = []
    for label, kwargs in (("torque limits, no payload", {}),
                          ("torque limits, 5 kg payload", {"payload": {
                              "mass": 5.0, "center_of_mass": [0.0, 0.0, 0.05]}})):
        result, elapsed = ours(waypoints, robot, vmax, amax, **kwargs)
        check = result.trajectory.check(RATE)
        rows.append((label, result.total_time, elapsed, float(check.torque_ratio.max()),
                     result.feasible and check.within_limits, float(check.torque_bound.max())))
    moveit, elapsed = ours(waypoints, robot, vmax, np.full(6, 5.0), torque=False)
    # the 5 rad/s^2 plan's torques with the 5 kg payload
    dyn = tj.Dynamics(robot, payload={"mass": 5.0, "center_of_mass": [0.0, 0.0, 0.05]})
    s = moveit.trajectory.sample(RATE)
    tau = dyn.inverse_dynamics(s.q, s.qd, s.qdd)
    rows.append(("amax 5 rad/s^2 (MoveIt), no torque limits", moveit.total_time, elapsed,
                 float(np.max(np.abs(tau) / robot.effort_limits)), moveit.feasible, None))
    print(f"{'plan':44} {'T [s]':>8} {'compute':>9} {'peak |tau|/tau_max':>19} "
          f"{'certified':>10}")
    for label, T, seconds, ratio, ok, bound in rows:
        certified = "-" if bound is None else f"{bound:.6f}"
        print(f"{label:44} {T:8.4f} {seconds * 1e3:7.1f}ms {ratio:19.4f} {certified:>10}"
              f"{'' if ok else '  (NOT feasible)'}")
    print("(peak |tau|/tau_max at 10 kHz with each plan's own payload; the 5 rad/s^2 plan's "
          "with the 5 kg payload)")
    print(f"5 kg torque-limited plan vs 5 rad/s^2: {rows[1][1] / rows[2][1]:.3f} x the duration")


def section_cost() -> None:
    print("== cost: the same plan with / without torque limits (UR5e built-in, time alone; "
          "single-threaded; CPU = process time, wall = elapsed)")
    robot = tj.Robot.ur5e()
    for m, algorithm in ((100, tj.SqpAlgorithm.auglag_lbfgs),
                         (1000, tj.SqpAlgorithm.lagrangian)):
        waypoints = sweep([0.0, -1.9, 1.6, -1.2, -1.6, 0.0], [2.4, -0.9, 0.4, -2.4, -0.6, 1.5],
                          m)
        vmax, amax = robot.velocity_limits, np.full(6, AMAX)
        times = {}
        for torque in (False, True):
            best = (np.inf, np.inf)
            for _ in range(2 if m == 100 else 1):
                cpu = time.process_time()
                result, elapsed = ours(waypoints, robot, vmax, amax, torque=torque,
                                       algorithm=algorithm)
                best = min(best, (time.process_time() - cpu, elapsed))
            cpu, wall = time.process_time(), time.perf_counter()
            check = result.trajectory.check(1000.0)
            checked = (time.process_time() - cpu, time.perf_counter() - wall)
            bound = float(check.torque_bound.max()) if torque else 0.0
            times[torque] = (best, checked, result.total_time, result.evaluations,
                             result.feasible and check.within_limits, bound)
        (c0, k0, T0, e0, f0, _), (c1, k1, T1, e1, f1, b1) = times[False], times[True]
        print(f"M = {m:5} ({algorithm.name}): without: CPU {c0[0]:.3f} s, wall {c0[1]:.3f} s "
              f"(T {T0:.4f} s, {e0} evaluations, feasible {f0}); with torque: CPU "
              f"{c1[0]:.3f} s, wall {c1[1]:.3f} s (T {T1:.4f} s, {e1} evaluations, feasible "
              f"{f1}, certified peak {b1:.6f})")
        print(f"         ratio: CPU {c1[0] / c0[0]:.2f} x, wall {c1[1] / c0[1]:.2f} x; with "
              f"check() after each plan (CPU {k0[0]:.3f} s / {k1[0]:.3f} s): CPU "
              f"{(c1[0] + k1[0]) / (c0[0] + k0[0]):.2f} x, wall "
              f"{(c1[1] + k1[1]) / (c0[1] + k0[1]):.2f} x")


def main() -> None:
    logging.getLogger("toppra").setLevel(logging.ERROR)
    section_toppra()
    section_payload()
    section_cost()


if __name__ == "__main__":
    main()
