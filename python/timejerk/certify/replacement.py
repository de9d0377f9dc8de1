"""What joint_trajectory_controller executes when a spliced plan replaces its running goal.

Read from ros2_controllers (joint_trajectory_controller.cpp, ``blend_with_active_trajectory``,
the default ``allow_trajectory_replacement: true``; trajectory.cpp, ``Trajectory::sample``): a
new JointTrajectory arriving while a goal runs is placed at ``new_start = cursor + (stamp -
now)`` when its ``header.stamp`` lies in the future (speed scaling 1: at ``stamp`` itself), else
at ``cursor`` (now). The old goal's points strictly between the cursor and new_start are kept in
front of the new points (the prefix), a bridge point sampled from the old goal at new_start is
added only when it lies strictly before the first new point, and the whole is re-anchored at the
cursor. On its first sample the controller interpolates from the state at arrival to the first
kept point, which is the old goal's own piece there (a quintic, cubic or line is fixed by its end
states, so cutting it at the arrival changes nothing).

So for the new part stamped at the splice time ``at`` (its first point at time_from_start 0,
holding the spliced state) and arriving before ``at``, the controller executes: the old goal's
knots up to ``at``, one piece from the last old knot before ``at`` to the spliced state at
``at`` (both on our old trajectory), then the new knots. ``replacement_knots`` builds exactly
that knot sequence on the old goal's time axis and ``certify_replacement`` certifies it with the
controller model of ``timejerk.certify.controller`` (the same Bernstein pieces and certified
kernel). A message arriving at or after ``at`` is placed at its arrival instead, where the robot
is elsewhere: the export must be sent before ``at`` (``arrival`` < at).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.certify import controller as ctl
from timejerk.errors import exceeds, leaves


@dataclasses.dataclass(frozen=True)
class ReplacementCertificate(ctl.ControllerCertificate):
    """A ControllerCertificate of the executed curve across a replacement (its knots: the
    executed sequence on the old goal's time axis, see replacement_knots), with the splice time
    at_ns [ns] on that axis. max_deviation is not measured (zeros): the limits are certified."""

    at_ns: int = 0


def replacement_knots(old: ctl.Knots, at_ns: int, new: ctl.Knots,
                      arrival_ns: int | None = None) -> ctl.Knots:
    """The knots the controller interpolates across the replacement, on the old goal's time
    axis [ns]: the old knots before at_ns, the new ones shifted by at_ns. arrival_ns: when the
    new message arrives (old axis); None: before the last old knot preceding at_ns. An arrival
    after that knot adds the old executed state at the arrival as a knot (exact: see the
    module). ValueError unless arrival_ns < at_ns."""
    at_ns = int(at_ns)
    if arrival_ns is not None and not int(arrival_ns) < at_ns:
        raise ValueError(f"arrival_ns must be before the splice time {at_ns} ns (a message "
                         f"arriving later is placed at its arrival), got {arrival_ns}")
    keep = old.t_ns < at_ns
    t, q, qd, qdd = old.t_ns[keep], old.q[keep], old.qd[keep], old.qdd[keep]
    if arrival_ns is not None and int(arrival_ns) > int(t[-1]):
        a = np.array([int(arrival_ns) * 1e-9])
        mode = ctl.Interpolation.quintic
        state = ctl.jtc_sample(old, a, mode)
        t = np.append(t, int(arrival_ns))
        q, qd, qdd = (np.vstack([x, s]) for x, s in zip((q, qd, qdd), state))
    return ctl.Knots(np.concatenate([t, at_ns + new.t_ns]).astype(np.int64),
                     np.vstack([q, new.q]), np.vstack([qd, new.qd]), np.vstack([qdd, new.qdd]))


def certify_replacement(old: Any, at: float, new: Any, old_knots: ctl.Knots | None = None,
                        new_knots: ctl.Knots | None = None,
                        interpolation: str | ctl.Interpolation = ctl.Interpolation.quintic,
                        arrival: float | None = None) -> ReplacementCertificate:
    """Certificate of what the controller executes when `new` (the spliced plan: a Result or
    Trajectory starting in old's state at `at` [s]) replaces the running `old` (Result or
    Trajectory) at `at`, with the old goal's knots old_knots (default: controller_knots of old)
    and the new part's new_knots (default: controller_knots of new), against the new task's
    limits (which the splice checked old's state against) and both tasks' position limits.
    arrival [s]: when the message arrives (old time; see replacement_knots)."""
    old_t, new_t = (x.trajectory if isinstance(x, _core.Result) else x for x in (old, new))
    mode = ctl.as_interpolation(interpolation)
    if old_knots is None:
        old_knots = ctl.controller_knots(old_t, interpolation=mode).knots
    if new_knots is None:
        new_knots = ctl.controller_knots(new_t, interpolation=mode).knots
    at_ns = int(round(float(at) * ctl.NS))
    knots = replacement_knots(old_knots, at_ns, new_knots,
                              None if arrival is None else int(round(float(arrival) * ctl.NS)))
    h, pos = ctl.executed_bernstein(knots, mode)
    n, K1 = pos.shape[1], len(h)
    maxima: dict[str, np.ndarray] = {}
    b = pos
    for name in ("velocity", "acceleration", "jerk"):
        b = ctl.bernstein_derivative(b, h[:, None]) if b.shape[-1] > 1 else np.zeros((K1, n, 1))
        maxima[name] = ctl.max_abs_pieces(b)
    vel = ctl.bernstein_derivative(pos, h[:, None])
    acc = ctl.bernstein_derivative(vel, h[:, None]) if vel.shape[-1] > 1 else np.zeros((K1, n, 1))
    start = np.asarray(old_t.task.start_state)
    velocity_jumps = ctl.knot_jumps(vel, start[0])
    acceleration_jumps = ctl.knot_jumps(acc, start[1])
    task = new_t.task
    lowest, highest = (np.asarray(v) for v in _core.certified_range(
        np.ascontiguousarray(pos.reshape(K1 * n, -1)), np.tile(np.arange(n), K1), n))
    limits = np.asarray(task.position_limits)
    old_limits = np.asarray(old_t.task.position_limits)
    found = leaves(lowest, highest, np.maximum(limits[:, 0], old_limits[:, 0]),
                   np.minimum(limits[:, 1], old_limits[:, 1]))
    for quantity, lim in (("velocity", task.vmax), ("acceleration", task.amax),
                          ("jerk", task.jmax)):
        found += exceeds(quantity, maxima[quantity].max(axis=0), lim)
    velocity_jump, acceleration_jump = velocity_jumps.max(axis=0), acceleration_jumps.max(axis=0)
    found += ctl.jump_findings(velocity_jumps, acceleration_jumps, knots, h,
                               task.jmax is not None)
    maxima["deviation"] = np.zeros((K1, n))
    return ReplacementCertificate(
        mode, knots, maxima["velocity"].max(axis=0), maxima["acceleration"].max(axis=0),
        maxima["jerk"].max(axis=0), velocity_jump, acceleration_jump, np.zeros(n),
        np.column_stack([lowest, highest]), maxima, found, at_ns)
