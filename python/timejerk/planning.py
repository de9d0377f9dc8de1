"""timejerk.optimize: plan a Task with the uniform baseline, PSO or the hybrid PSO (the paper's
methods), or, beyond the paper, the gradient planner: SQP with exact gradients ("sqp") and HPSO
followed by SQP ("hpso+sqp").

The options and their defaults live once, in the core's structs: ``PlanOptions`` (method, the
dt box) and its ``SwarmOptions`` (particles, iterations, seed, threads, c1, ...). Keywords are set
on them by name; each field converts and checks its own value (``timejerk.ArgumentError`` naming
it), and ``PlanOptions.validate()`` checks the fields that depend on each other.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

from timejerk import _core
from timejerk.errors import did_you_mean

# The SwarmOptions fields, in declaration order (the struct's bound properties); `method` comes
# from the plan's method.
SWARM_OPTIONS = tuple(name for name, value in vars(_core.SwarmOptions).items()
                      if isinstance(value, property) and name != "method")
# The PlanOptions fields given by keyword beside the swarm's.
PLAN_OPTIONS = ("box_lo", "box_hi")


def rekeyed(error: Any, key: str, text: str | None = None) -> Any:
    """The core's ArgumentError `error` about `key` (the caller's name for the argument): the same
    fields, argument = key, and the message ``<key><element> <reason>`` (or `text`)."""
    message = text if text is not None else f"{key}{error.element} {error.reason}"
    new = _core.ArgumentError(message)
    new.argument, new.element, new.reason, new.segment = key, error.element, error.reason, \
        error.segment
    return new


# Names accepted beside the Method members' (task files write HPSO then SQP as "hpso+sqp").
METHOD_ALIASES = {"hpso+sqp": "hpso_sqp"}
# Methods a result reports but a plan cannot ask for (Method.knots: timed by its knots).
REPORTED_ONLY = ("knots",)


def method_names(quote: str = "'") -> str:
    """"'uniform', 'pso', 'hpso', 'sqp' or 'hpso+sqp'": the Method values, for messages."""
    alias = {v: k for k, v in METHOD_ALIASES.items()}
    names = [f"{quote}{alias.get(name, name)}{quote}" for name in _core.Method.__members__
             if name not in REPORTED_ONLY]
    return ", ".join(names[:-1]) + f" or {names[-1]}" if len(names) > 1 else names[0]


def plan_method(method: str | _core.Method) -> _core.Method:
    """The Method from its name (any case) or a Method value."""
    if isinstance(method, _core.Method):
        return method
    if isinstance(method, str):
        name = METHOD_ALIASES.get(method.lower(), method.lower())
        if name in _core.Method.__members__ and name not in REPORTED_ONLY:
            return _core.Method[name]
    raise ValueError(f"method must be {method_names()}, got {method!r}")


def _unknown(name: str, known: tuple[str, ...]) -> ValueError:
    """ValueError "unknown optimizer option 'x'" and the closest known option."""
    return ValueError(f"unknown optimizer option '{name}'{did_you_mean(name, known)}")


def swarm_options(**options: Any) -> _core.SwarmOptions:
    """SwarmOptions from keywords (enum options also by name); ValueError for an unknown name or
    a wrong type or range of a single field."""
    for name in options:
        if name not in SWARM_OPTIONS:
            raise _unknown(name, SWARM_OPTIONS)
    try:
        return _core.SwarmOptions(**options)
    except _core.ArgumentError as error:  # named as the caller named it: "particles must ..."
        raise rekeyed(error, error.argument) from None


def plan_options(method: str | _core.Method | None = None, *, start: Any = None,
                 sqp: _core.SqpOptions | None = None, **options: Any) -> _core.PlanOptions:
    """PlanOptions from optimize()'s keywords: `method` (None: the struct's default), box_lo,
    box_hi, any SwarmOptions field, and for the SQP methods `start` (N,) [s] and `sqp` (an
    SqpOptions). Fields are checked one by one; call ``validate()`` for the checks across
    fields."""
    for name in options:
        if name not in SWARM_OPTIONS and name not in PLAN_OPTIONS:
            raise _unknown(name, SWARM_OPTIONS + PLAN_OPTIONS)
    plan = _core.PlanOptions(swarm=swarm_options(
        **{k: v for k, v in options.items() if k in SWARM_OPTIONS}))
    if method is not None:
        plan.method = plan_method(method)
    for name in PLAN_OPTIONS:
        if name in options:
            setattr(plan, name, options[name])
    if sqp is not None:
        if not isinstance(sqp, _core.SqpOptions):
            raise ValueError(f"sqp must be a timejerk.SqpOptions or None, got {sqp!r}")
        plan.sqp = sqp
    if start is not None:
        plan.start = start
    return plan


def optimize(
    task: _core.Task,
    method: str | _core.Method | None = None,
    *,
    start: Any = None,
    sqp: _core.SqpOptions | None = None,
    progress: bool = False,
    callback: Callable[[int, float, float], Any] | None = None,
    **options: Any,
) -> _core.Result:
    """Plans `task`: the interval lengths dt (N,) minimising fitness = a T + b J under the limits.

    method: "hpso" (the default of PlanOptions: hybrid PSO with subgroups and breeding), "pso"
    (the paper's Algorithm 1) or "uniform" (no search: the baseline dt = duration / N), or
    beyond the paper "sqp" (a deterministic local NLP with exact adjoint gradients, NLopt,
    from the uniform dt or `start` (N,) [s]) or "hpso+sqp" (HPSO at the given budget, then SQP
    from its best); or a Method. sqp: SqpOptions (algorithm, box, tolerances,
    max_evaluations); time-optimal planning is ``optimize(task.replace(a=1, b=0), "sqp")``; on a
    joint-space task that picks its engine by the interval count (timejerk._core.optimize).
    **options: box_lo, box_hi (the search box, in multiples of the uniform interval) and
    any SwarmOptions field: seed, particles, iterations, threads (the budget; Table I: 100 x
    400; the same seed gives bit-identical results for any thread count), c1, c2, inertia,
    subgroups, initialization="box", constraint_handling="penalty", ... Defaults: those of
    PlanOptions() and SwarmOptions(). progress: a tqdm bar on stderr. callback(iteration,
    best_fitness, mean_fitness) runs once per iteration; a falsy return (other than None)
    cancels the run, which then returns the best so far with status SwarmStatus.cancelled.
    Ctrl-C raises KeyboardInterrupt within one iteration.

    Returns a Result: dt, total_time [s], jerk [rad/s^3], fitness, feasible, evaluation, swarm
    (the search's SwarmResult: history, status, iterations, evaluations, seed), wall_time [s],
    trajectory; for the SQP methods also sqp (SqpResult), status is an SqpStatus, history ends
    with the best certified-feasible fitness per SQP evaluation and evaluations counts the
    objective+gradient calls (plus the swarm's for hpso+sqp).
    """
    if not isinstance(task, _core.Task):
        raise TypeError(f"task must be a timejerk.Task, got {type(task).__name__}")
    if callback is not None and not callable(callback):
        raise ValueError(f"callback must be callable or None, got {callback!r}")
    plan = plan_options(method, start=start, sqp=sqp, **options)
    bar = None
    if progress and plan.method not in (_core.Method.uniform, _core.Method.sqp):
        from tqdm import tqdm

        bar = tqdm(total=plan.swarm.iterations, desc=plan.method.name, file=sys.stderr,
                   leave=False, dynamic_ncols=True)

    def report(iteration: int, best: float, mean: float) -> Any:
        if bar is not None:
            bar.update(1)
            bar.set_postfix(best=f"{best:.6g}", refresh=False)
        return True if callback is None else callback(iteration, best, mean)

    wants_callback = bar is not None or callback is not None
    try:
        return _core.optimize(task, plan, report if wants_callback else None)
    finally:
        if bar is not None:
            bar.close()
