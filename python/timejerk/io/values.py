"""The one reader of numbers, for every file format and every Python argument of the readers.

A number read from a file (CSV cell, YAML scalar, bag field) or given as an argument passes
through one of these, so every one is checked the same way:

- ``number(value, where, ...)``: a real number (int or float, NumPy real scalars too; ``bool``,
  ``str``, ``complex``, None refused), finite and within float range (a 400-digit YAML integer
  is refused, never an ``OverflowError``), optionally > 0 / >= 0 / in [lo, hi]. ``ValueError``
  names ``where`` (an argument's name or a file's key path, e.g. ``path.yaml:
  points[3].positions[2]``) and the value, shortened by ``timejerk.errors.shown``.
- ``integer(value, where, lo, hi)``: an int (not bool) in [lo, hi].
- ``cell(text, where)``: a CSV cell: a decimal number as text (no ``nan``/``inf``, no hex).
- ``real_array(value, where)``: a float64 NumPy array of finite numbers; bool, complex, object
  and string arrays refused (not cast to 0/1 or to their real part).
- ``optional_number``: None stays None, anything else ``number``.
"""

from __future__ import annotations

import math
import numbers
import string
from typing import Any

import numpy as np

from timejerk.errors import shown

FLOAT_MAX = 1.7976931348623157e308
_MAX_CELL = 64  # characters of one CSV number: 17 significant digits need ~25


def _kind(value: Any) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "a boolean"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, (complex, np.complexfloating)):
        return "a complex number"
    if value is None:
        return "missing (null)"
    return f"a {type(value).__name__}"


def number(value: Any, where: str, *, positive: bool = False, nonnegative: bool = False,
           lo: float | None = None, hi: float | None = None, unit: str = "") -> float:
    """float(value) when it is a finite real number meeting the bounds; ValueError naming
    `where` and the value otherwise (see the module docstring)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating,
                                                                     np.integer)):
        raise ValueError(f"{where} must be a number{_unit(unit)}, got {_kind(value)} "
                         f"{shown(value)}")
    try:
        x = float(value)
    except OverflowError:  # an int beyond float range
        raise ValueError(f"{where} must be a number within float range (|x| <= 1.8e308), got "
                         f"{shown(value)}") from None
    if not math.isfinite(x):
        raise ValueError(f"{where} must be finite{_unit(unit)}, got {shown(value)}")
    if positive and not x > 0:
        raise ValueError(f"{where} must be > 0{_unit(unit)}, got {shown(value)}")
    if nonnegative and not x >= 0:
        raise ValueError(f"{where} must be >= 0{_unit(unit)}, got {shown(value)}")
    if (lo is not None and x < lo) or (hi is not None and x > hi):
        if lo is not None and hi is not None:
            bound = f"in [{lo:g}, {hi:g}]"
        else:
            bound = f">= {lo:g}" if lo is not None else f"<= {hi:g}"
        raise ValueError(f"{where} must be {bound}{_unit(unit)}, got {shown(value)}")
    return x


def optional_number(value: Any, where: str, **bounds: Any) -> float | None:
    """None for None, else number(value, where, **bounds)."""
    return None if value is None else number(value, where, **bounds)


def integer(value: Any, where: str, lo: int | None = None, hi: int | None = None) -> int:
    """int(value) for an int (not a bool) in [lo, hi]; ValueError naming `where` otherwise."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral,)):
        raise ValueError(f"{where} must be an integer, got {_kind(value)} {shown(value)}")
    x = int(value)
    if (lo is not None and x < lo) or (hi is not None and x > hi):
        low = "" if lo is None else f"{lo}"
        high = "" if hi is None else f"{hi}"
        raise ValueError(f"{where} must be an integer in [{low or '-inf'}, {high or 'inf'}], got "
                         f"{shown(value)}")
    return x


def cell(text: str, where: str) -> float:
    """The number of a CSV cell; ValueError naming `where` for text that is not a finite
    decimal number."""
    stripped = text.strip()
    if len(stripped) > _MAX_CELL or not is_decimal(stripped):
        raise ValueError(f"{where}: {shown(stripped)} is not a number")
    return number(float(stripped), where)


def is_cell_number(text: str) -> bool:
    """Whether a CSV cell reads as a number by ``cell`` (finite, decimal)."""
    stripped = text.strip()
    if len(stripped) > _MAX_CELL or not is_decimal(stripped):
        return False
    return math.isfinite(float(stripped))


def is_decimal(text: str) -> bool:
    """Whether text is a decimal number: [+-] digits [. digits] [(e|E) [+-] digits], at least one
    digit in the mantissa (what float() reads, minus nan, inf, underscores and spaces)."""
    mantissa, _, exponent = text.replace("E", "e").partition("e")
    if _ and not _signed_digits(exponent):
        return False
    if mantissa[:1] in ("+", "-"):
        mantissa = mantissa[1:]
    whole, dot, fraction = mantissa.partition(".")
    return bool(whole or fraction) and _digits(whole) and _digits(fraction)


def _digits(text: str) -> bool:
    return not text.strip(string.digits) and text.isascii()


def _signed_digits(text: str) -> bool:
    text = text[1:] if text[:1] in ("+", "-") else text
    return bool(text) and _digits(text)


def real_array(value: Any, where: str, ndim: int | None = None) -> np.ndarray:
    """A float64 array of `value`, all finite; bool, complex, string and object element types
    are a ValueError naming `where` (never cast silently)."""
    if isinstance(value, np.ndarray):
        arr = value
    else:
        try:
            arr = np.asarray(value)
        except (TypeError, ValueError):  # ragged nested lists
            raise ValueError(f"{where} must be an array of numbers, got {shown(value)}") from None
    kind = arr.dtype.kind
    if kind == "b":
        raise ValueError(f"{where} must hold numbers, got booleans {shown(value)}")
    if kind in "iuf" and not isinstance(value, np.ndarray) and arr.size:
        # NumPy promotes a list mixing booleans and numbers ([true, 0.5]) to numbers: look
        flags = np.array(value, dtype=object).ravel().tolist()
        found = next((k for k, x in enumerate(flags) if isinstance(x, (bool, np.bool_))), None)
        if found is not None:
            index = np.unravel_index(found, arr.shape) if arr.ndim else ()
            raise ValueError(f"{where}{list(map(int, index)) if index else ''} must be a "
                             f"number, got a boolean {flags[found]}")
    if kind == "c":
        raise ValueError(f"{where} must hold real numbers, got complex {shown(value)}")
    if kind == "O":  # a list mixing types: each element through number()
        flat = arr.ravel()
        for k, item in enumerate(flat.tolist()):
            number(item, f"{where}[{k}]" if arr.ndim <= 1 else f"{where} element {k}")
        arr = np.asarray(flat.astype(float)).reshape(arr.shape)
    elif kind not in "iuf":
        raise ValueError(f"{where} must hold numbers, got {arr.dtype.name} {shown(value)}")
    out = np.asarray(arr, dtype=float)
    if ndim is not None and out.ndim != ndim:
        raise ValueError(f"{where} must be a {ndim}-D array, got shape {out.shape}")
    bad = np.flatnonzero(~np.isfinite(out.ravel()))
    if len(bad):
        index = np.unravel_index(int(bad[0]), out.shape) if out.ndim else ()
        raise ValueError(f"{where}{list(map(int, index)) if index else ''} must be finite, got "
                         f"{shown(float(out.ravel()[bad[0]]))}")
    return out


def _unit(unit: str) -> str:
    return f" [{unit}]" if unit else ""


# [rad/s^k] the range of a velocity / acceleration / jerk limit: beyond it the timing of a joint
# step (pi/2 .. 1e-9 rad) leaves the spline's interval range [1e-30, 1e30] s or loses every
# digit; +inf means "no limit" where a limit may be absent
LIMIT_RANGE = {"vmax": (1e-6, 1e9, "rad/s"), "amax": (1e-6, 1e12, "rad/s^2"),
               "jmax": (1e-6, 1e15, "rad/s^3")}


def check_limit(value: float, where: str, quantity: str, detail: str = "") -> float:
    """value when it is +inf or within LIMIT_RANGE[quantity]; ValueError naming `where`."""
    lo, hi, unit = LIMIT_RANGE[quantity]
    if value == math.inf or lo <= value <= hi:
        return value
    raise ValueError(f"{where} must be in [{lo:g}, {hi:g}] {unit}, got {shown(value)}{detail}")


def limit_array(value: Any, name: str, n: int) -> np.ndarray:
    """(n,) limits [rad/s^k] of one number or n numbers: real (bool, complex, strings refused),
    > 0, +inf allowed (no limit), NaN refused; ValueError naming `name` and the value."""
    try:
        kind = np.asarray(value).dtype.kind if not isinstance(value, (str, bytes)) else "U"
    except ValueError:  # ragged
        kind = "O"
    if kind not in "iufO":
        what = {"b": "booleans", "c": "complex numbers"}.get(kind, "no numbers")
        raise ValueError(f"{name} must be one number or {n} numbers, got {what} {shown(value)}")
    try:
        items = np.asarray(value, dtype=object).ravel().tolist()
        for k, item in enumerate(items):
            if isinstance(item, (bool, np.bool_, str, complex, np.complexfloating)) or \
                    not isinstance(item, (numbers.Real, np.floating, np.integer)):
                raise TypeError
            float(item)
        arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be one number or {n} numbers, got {shown(value)}") from None
    if not np.all(arr > 0):  # inf is allowed (no limit), NaN and <= 0 not
        raise ValueError(f"{name} must be > 0, got {shown(value)}")
    return arr


MAX_RATE_HZ = 10_000.0  # [Hz] export sample rates: 20x the fastest UR controller (500 Hz)


def check_rate(rate_hz: float, name: str = "rate_hz") -> float:
    """rate_hz itself when finite and in (0, MAX_RATE_HZ] [Hz]; else ValueError naming `name`."""
    if isinstance(rate_hz, bool) or not isinstance(rate_hz, numbers.Real):
        raise ValueError(f"{name} must be a number [Hz], got {shown(rate_hz)}")
    if not (math.isfinite(rate_hz) and 0 < rate_hz <= MAX_RATE_HZ):
        raise ValueError(f"{name} must be finite and in (0, {MAX_RATE_HZ:g}] Hz, got "
                         f"{shown(rate_hz)}")
    return float(rate_hz)
