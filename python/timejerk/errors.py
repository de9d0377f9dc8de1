"""The errors of timejerk and the one place that words a broken limit.

``Error`` (the base of every timejerk error), ``ArgumentError`` (a ``ValueError`` naming the
argument), ``UnreachableError`` and ``BoundaryStateError`` (a moving start or end state no
trajectory can take; raised by the core and above it) come from the core; the limit errors
below are raised above it: ``TrajectoryLimitError`` (an export's check),
``PositionLimitError`` (a retimed trajectory leaves its position limits) and
``ControllerLimitError`` (no knots keep what a controller executes within the limits).

``exceeds`` and ``leaves`` build every "joint j ... > limit" message, for the trajectory's check,
the controller and servoj certificates and the command line alike. They only word a verdict;
the verdict itself is the core's (``TrajectoryCheck.within_limits``) or the certificate's.
"""

from __future__ import annotations

import difflib
import reprlib
from collections.abc import Sequence
from typing import Any

from timejerk._core import ArgumentError, BoundaryStateError, Error, UnreachableError

__all__ = ["ArgumentError", "BoundaryStateError", "ControllerLimitError", "Error",
           "PositionLimitError", "TrajectoryLimitError", "UnreachableError", "exceeds",
           "did_you_mean", "joint_label", "leaves", "shown"]


class TrajectoryLimitError(Error):
    """The trajectory exceeds a joint limit; nothing was written."""


class PositionLimitError(Error):
    """The retimed trajectory leaves a joint's position limits between the waypoints."""


class ControllerLimitError(Error):
    """The executed curve cannot be kept within the limits with the knots allowed."""


UNITS = {"velocity": "rad/s", "acceleration": "rad/s^2", "jerk": "rad/s^3", "torque": "N m"}
LIMIT_NAMES = {"velocity": "vmax", "acceleration": "amax", "jerk": "jmax", "torque": "torque_max"}


MAX_SHOWN = 120  # [characters] of one value quoted in a message (a file's value may be huge)

_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxlist, _SHORT.maxtuple, _SHORT.maxdict = 3, 12, 12, 8
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxlong = MAX_SHOWN, MAX_SHOWN, 40


def shown(value: Any) -> str:
    """repr of value for an error message, numpy scalars and arrays as plain Python numbers and
    lists (``1.0``, not ``np.float64(1.0)``), at most MAX_SHOWN characters whatever the value's
    size (long lists, strings and integers are cut with '...'; the work is bounded too)."""
    if type(value).__module__ == "numpy" and callable(getattr(value, "tolist", None)):
        if getattr(value, "size", 1) > 64:
            value = value.ravel()[:16]
        value = value.tolist()
    if isinstance(value, float):
        text = repr(value)
    else:
        try:
            text = _SHORT.repr(value)
        except Exception:  # a hostile __repr__
            text = f"<{type(value).__name__}>"
    return text if len(text) <= MAX_SHOWN else text[:MAX_SHOWN - 3] + "..."


def did_you_mean(name: str, options: Sequence[str]) -> str:
    """"; did you mean 'x'?" for the option closest to a misspelt name (difflib, similarity >=
    0.6; the name cut at 100 characters so that the work is bounded), else ""."""
    near = difflib.get_close_matches(str(name)[:100], list(options), n=1, cutoff=0.6)
    return f"; did you mean {near[0]!r}?" if near else ""


def joint_label(j: int, joint_names: Sequence[str] | None = None) -> str:
    """'joint 3' or 'joint 3 (elbow_joint)' for the 0-based index j."""
    return f"joint {j + 1}" + (f" ({joint_names[j]})" if joint_names is not None else "")


def exceeds(quantity: str, peaks: Sequence[float], limits: Sequence[float] | None,
            joint_names: Sequence[str] | None = None, what: str = "",
            limit_name: str | None = None) -> list[str]:
    """'joint 2 acceleration 2.13 rad/s^2 > amax 2' for every joint whose peak (n,) is not
    within its limit (n,) (none without limits); quantity: velocity, acceleration or jerk;
    what: a qualifier after the joint (' servoj'); limit_name: default vmax, amax, jmax."""
    if limits is None:
        return []
    name = LIMIT_NAMES[quantity] if limit_name is None else limit_name
    unit = UNITS[quantity]
    return [f"{joint_label(j, joint_names)}{what} {quantity} {peaks[j]:.6g} {unit} > {name} "
            f"{limits[j]:.6g}" for j in range(len(peaks)) if not peaks[j] <= limits[j]]


def leaves(lowest: Sequence[float], highest: Sequence[float], lower: Sequence[float] | None,
           upper: Sequence[float] | None, joint_names: Sequence[str] | None = None,
           what: str = "") -> list[str]:
    """'joint 3 (elbow_joint) reaches 3.2 rad, 0.0584 rad above its upper limit 3.14159' for
    every joint whose certified range [lowest, highest] (n,) leaves [lower, upper] (n,)."""
    found = []
    for j in range(len(lowest)):
        name = joint_label(j, joint_names)
        if lower is not None and lowest[j] < lower[j]:
            found.append(f"{name}{what} reaches {lowest[j]:.6g} rad, {lower[j] - lowest[j]:.3g} "
                         f"rad below its lower limit {lower[j]:.6g}")
        if upper is not None and highest[j] > upper[j]:
            found.append(f"{name}{what} reaches {highest[j]:.6g} rad, {highest[j] - upper[j]:.3g}"
                         f" rad above its upper limit {upper[j]:.6g}")
    return found
