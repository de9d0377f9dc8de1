"""timejerk.pareto: the time-jerk Pareto front of a task (beyond the paper).

The fitness a T + b J weighs the total time T against the jerk measure J. Sweeping the weights
(a = 1 - w, b = w, w from 0, time alone, to `w_max`) and solving each point with the gradient
planner, warm-started from its neighbour's dt, traces the front: T rises and J falls as b grows.
The weighted points are swept from the jerk-heavy end towards time alone: they are smooth
problems (AUGLAG + L-BFGS solves them from a neighbour in tens of milliseconds; near time
alone, NEAR_TIME_ALONE, the lagrangian engine from LAGRANGIAN_TIME_ALONE_INTERVALS). Time alone
(every limit binding; the lagrangian engine from 48 intervals, SLSQP below) does not gain from
its neighbour's dt (its engine starts from its own forward-backward timing), so it runs from
the uniform dt on a second thread beside the sweep (the core releases the GIL). No result
depends on the threads. On Task.paper() the front of 20 points takes about 0.5 s of CPU time,
time alone 0.1 s of it (benchmarks/bench_dense.py part 3).
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import numbers
from typing import Any

import numpy as np

from timejerk import _core
from timejerk.planning import optimize, plan_method
from timejerk.errors import shown


@dataclasses.dataclass(frozen=True)
class ParetoPoint:
    """One point of the front: the weights and the planner's Result for them."""

    a: float                # weight of T [1/s]
    b: float                # weight of J [s^3/rad]
    result: _core.Result    # certified feasible unless result.feasible says otherwise

    @property
    def total_time(self) -> float:
        """T [s]."""
        return self.result.total_time

    @property
    def jerk(self) -> float:
        """J [rad/s^3]."""
        return self.result.jerk


MAX_POINTS = 1000  # points of one front: each is a gradient solve (tens of ms to seconds)
# Weighted points with b at most this are solved by the lagrangian engine unless `sqp` is given:
# near time alone AUGLAG's penalty subproblems creep (Task.paper(), from its neighbour: b = 0.047
# took 682 evaluations, 0.6 s of CPU, 40 % of the sweep; the lagrangian engine 0.14 s, its
# fitness 1.7e-4 above; b = 0.095: 0.05 s against 0.11 s, 1.3e-6 above). Above it AUGLAG is as
# fast or faster (benchmarks/bench_dense.py part 3).
NEAR_TIME_ALONE = 0.1


def weights(points: int, w_max: float = 0.9) -> list[tuple[float, float]]:
    """(a, b) = (1 - w, w) for `points` values of w from 0 (time alone) to w_max, in order."""
    if isinstance(points, bool) or not isinstance(points, numbers.Integral) or \
            not 2 <= points <= MAX_POINTS:
        raise ValueError(f"points must be an integer in [2, {MAX_POINTS}], got {shown(points)}")
    if not (isinstance(w_max, numbers.Real) and 0.0 < w_max < 1.0):
        raise ValueError(f"w_max must be in (0, 1), got {shown(w_max)}")
    return [(1.0 - w, w) for w in np.linspace(0.0, float(w_max), int(points))]


def pareto(task: _core.Task, points: int = 20, method: str | _core.Method = "sqp", *,
           w_max: float = 0.9, **options: Any) -> list[ParetoPoint]:
    """The Pareto front of `task`: `points` ParetoPoints from time alone (a = 1, b = 0) to
    a = 1 - w_max, b = w_max, in that order.

    method: "sqp" (time alone from the uniform dt; the jerk-heavy end w_max from the uniform dt
    and each next one towards time alone from its neighbour's dt) or "hpso+sqp" (the
    jerk-heavy end by HPSO then SQP, the others as with "sqp"). **options: timejerk.optimize
    keywords (sqp=SqpOptions(...), box, and for hpso+sqp the swarm's budget and seed). Without
    `sqp`, the weighted points with b <= NEAR_TIME_ALONE run the lagrangian engine.
    """
    if not isinstance(task, _core.Task):
        raise TypeError(f"task must be a timejerk.Task, got {type(task).__name__}")
    first = plan_method(method)
    if first not in (_core.Method.sqp, _core.Method.hpso_sqp):
        raise ValueError(f"method must be 'sqp' or 'hpso+sqp', got {shown(method)}")
    if "start" in options:
        raise ValueError("start is set by the sweep (each point starts from its neighbour)")
    grid = weights(points, w_max)
    swarm_only = {k: v for k, v in options.items() if k != "sqp" and k not in ("box_lo", "box_hi")}
    sqp_options = {k: v for k, v in options.items() if k not in swarm_only}
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        time_alone = pool.submit(optimize, task.replace(a=1.0, b=0.0), _core.Method.sqp,
                                 **sqp_options)
        front: list[ParetoPoint] = []
        start = None
        for a, b in reversed(grid[1:]):
            weighted = task.replace(a=a, b=b)
            if not front:
                result = optimize(weighted, first, **options)
            else:
                near = ({"sqp": _core.SqpOptions(algorithm=_core.SqpAlgorithm.lagrangian)}
                        if "sqp" not in sqp_options and b <= NEAR_TIME_ALONE and
                        task.intervals >= _core.LAGRANGIAN_TIME_ALONE_INTERVALS else {})
                result = optimize(weighted, _core.Method.sqp, start=start, **sqp_options,
                                  **near)
            front.append(ParetoPoint(a, b, result))
            start = result.dt
        front.append(ParetoPoint(1.0, 0.0, time_alone.result()))
    return front[::-1]
