"""The one set of value validators: every config, parameter set and option is checked here.

Each ``check_*`` takes the owner (class or option name), the field name and the value, returns
the value converted to its plain Python type (``np.int64(4)`` -> ``4``, ``np.float32`` ->
``float``, a list -> a tuple) and raises :class:`~pneumo_env.errors.UserError` (a
``ValueError``) whose message names ``owner.name``, the value and what is allowed:

>>> check_range("ValveParams", "turns", -1.0, 0.0, math.inf, lo_open=True)
Traceback (most recent call last):
...
pneumo_env.errors.UserError: ValveParams.turns=-1.0 is outside the allowed range (0, inf]

Types are checked at the boundary, strictly: a bool is not a number (``True`` is not 1), a
string is not a bool (``"no"`` and ``"False"`` are rejected, not taken as true) and not a
number. PyYAML (YAML 1.1) reads ``1e9`` and ``1.0e9`` as *strings* (a float needs a dot and
a signed exponent, ``1.0e+9``); such a value gets a message saying it was read as a string
and what to write instead, not "outside the range". NaN and ±inf fail every range check.

The strict dataclass loader that applies these per field type is :mod:`pneumo_env.loading`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Collection, Mapping
from typing import Any

import numpy as np

from pneumo_env.errors import UserError

__all__ = [
    "check_bool",
    "check_choice",
    "check_float",
    "check_int",
    "check_mapping",
    "check_pair",
    "check_range",
    "check_str",
    "describe",
    "is_real",
    "yaml_number",
]

_EXPONENT = re.compile(r"^\s*([-+]?)(\d*)(?:\.(\d*))?[eE]([-+]?)(\d+)\s*$")


def _label(owner: str, name: str) -> str:
    return f"{owner}.{name}" if owner and name else (owner or name)


def describe(value: Any) -> str:
    """A short description of a value's type for error messages (``"the string 'no'"``)."""
    if isinstance(value, str):
        return f"the string {value!r}"
    if value is None:
        return "None (null)"
    return f"{type(value).__name__} {value!r}" if is_real(value) else type(value).__name__


def is_real(value: Any) -> bool:
    """True for a real number (Python or numpy int/float), False for bools and everything else."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def yaml_number(text: str, integer: bool = False) -> str | None:
    """How to write the numeric string ``text`` so that PyYAML reads a number, or None.

    ``"1e9"`` -> ``"1.0e+9"`` (``"1000000000"`` with ``integer``); None if ``text`` is not a
    number at all.
    """
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    if integer:
        return str(int(value)) if math.isfinite(value) and value.is_integer() else None
    m = _EXPONENT.match(text)
    if m is None:
        return repr(value) if math.isfinite(value) else None
    sign, whole, frac, esign, exp = m.groups()
    return f"{sign}{whole or '0'}.{frac or '0'}e{esign or '+'}{exp}"


def _not_a_number(label: str, value: Any, integer: bool = False) -> UserError:
    kind = "an integer" if integer else "a number"
    if isinstance(value, str):
        fix = yaml_number(value, integer)
        if fix is not None:
            return UserError(
                f"{label}={value!r} was read as a string, not as a number (PyYAML reads "
                f"forms such as 1e9 or 1.0e9 as text, and quoted values are text): "
                f"write {fix}"
            )
    return UserError(f"{label}={value!r} must be {kind}, got {describe(value)}")


def _interval(lo: float, hi: float, lo_open: bool, hi_open: bool) -> str:
    return f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"


def check_range(
    owner: str,
    name: str,
    value: Any,
    lo: float = -math.inf,
    hi: float = math.inf,
    lo_open: bool = False,
    hi_open: bool = False,
) -> float:
    """A finite real number in ``[lo, hi]`` (``lo_open``/``hi_open`` exclude that end).

    Returns:
        ``float(value)``.

    Raises:
        UserError: not a real number (bools and strings included), NaN, ±inf or outside
            the range; the message names ``owner.name``, the value and the range.
    """
    label = _label(owner, name)
    if not is_real(value):
        raise _not_a_number(label, value)
    v = float(value)
    ok = math.isfinite(v) and (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
    if not ok:
        raise UserError(
            f"{label}={value!r} is outside the allowed range {_interval(lo, hi, lo_open, hi_open)}"
        )
    return v


check_float = check_range
"""Alias of :func:`check_range` (a finite float, optionally in a range)."""


def check_int(
    owner: str, name: str, value: Any, lo: int | None = None, hi: int | None = None
) -> int:
    """An integer (Python or numpy; not a bool, not a float such as ``4.0``) in ``[lo, hi]``.

    Returns:
        ``int(value)``.

    Raises:
        UserError: not an integer or outside the range.
    """
    label = _label(owner, name)
    if not isinstance(value, (int, np.integer)) or isinstance(value, (bool, np.bool_)):
        raise _not_a_number(label, value, integer=True)
    v = int(value)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        low = "-inf" if lo is None else str(lo)
        high = "inf" if hi is None else str(hi)
        raise UserError(f"{label}={value!r} is outside the allowed range [{low}, {high}]")
    return v


def check_bool(owner: str, name: str, value: Any) -> bool:
    """``True`` or ``False`` (a Python or numpy bool); strings and numbers are rejected.

    Raises:
        UserError: anything else, e.g. ``"no"`` or ``"False"`` (which ``bool()`` would take
            as true) or ``1``.
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    hint = " (write true or false, without quotes)" if isinstance(value, str) else ""
    raise UserError(
        f"{_label(owner, name)}={value!r} must be true or false, got {describe(value)}{hint}"
    )


def check_str(owner: str, name: str, value: Any) -> str:
    """A string.

    Raises:
        UserError: anything else.
    """
    if not isinstance(value, str):
        raise UserError(f"{_label(owner, name)}={value!r} must be a string, got {describe(value)}")
    return value


def check_choice(owner: str, name: str, value: Any, choices: Collection[Any]) -> Any:
    """One of ``choices``.

    Raises:
        UserError: anything else; the message lists the choices.
    """
    try:
        ok = value in choices and not isinstance(value, bool)
    except TypeError:  # unhashable
        ok = False
    if not ok:
        raise UserError(f"{_label(owner, name)}={value!r} must be one of {sorted(choices)}")
    return value


def check_mapping(owner: str, name: str, value: Any) -> dict[str, Any]:
    """A mapping (returned as a new ``dict``).

    Raises:
        UserError: anything else (e.g. a YAML list where a mapping is expected).
    """
    if not isinstance(value, Mapping):
        raise UserError(f"{_label(owner, name)} must be a mapping, got {describe(value)}")
    return dict(value)


def check_pair(
    owner: str, name: str, value: Any, lo: float = -math.inf, hi: float = math.inf
) -> tuple[float, float] | None:
    """A ``(low, high)`` range with ``lo <= low <= high <= hi``, or None.

    Accepts a tuple, list or array of two real numbers.

    Returns:
        ``(float(low), float(high))`` or None.

    Raises:
        UserError: not a pair of numbers, low > high, NaN/inf or outside ``[lo, hi]``.
    """
    if value is None:
        return None
    label = _label(owner, name)
    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__"):
        raise UserError(f"{label}={value!r} must be a (low, high) pair or None")
    if len(value) != 2:
        raise UserError(f"{label}={value!r} must be a (low, high) pair, got {len(value)} entries")
    low = check_range(owner, f"{name}[0]", value[0], lo, hi)
    high = check_range(owner, f"{name}[1]", value[1], lo, hi)
    if low > high:
        raise UserError(f"{label}={value!r}: need low <= high")
    return (low, high)
