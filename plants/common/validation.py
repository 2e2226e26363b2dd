"""Argument checks shared by the closed-form models and the parameter dataclasses.

Each ``require_*`` check accepts a scalar or an array, tests every element, and
raises a ``ValueError`` whose message names the parameter, the offending value
and the allowed domain. The checked value is returned as a float ndarray (or
float for scalars) so that callers can write ``r = require_positive("radius", radius)``.

A parameter dataclass declares each field's domain where the field is defined,
``rate_hz: float = field(60.0, check=positive)``, and ``validate_fields(obj)``
walks the dataclass (and the dataclasses, lists and dicts inside it) and raises
on the first field outside its domain, naming its full YAML key. Checks between
fields (shapes that must match, ``min <= mean <= max``) stay explicit code.
"""

from __future__ import annotations

import dataclasses as dc
from collections.abc import Callable

import numpy as np


def _as_float_array(name: str, value) -> np.ndarray:
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError) as err:
        raise ValueError(f"{name} must be a number or array of numbers, got {value!r}") from err


def _first_bad(array: np.ndarray, bad: np.ndarray) -> float:
    return float(array[bad].flat[0])


def _ret(array: np.ndarray):
    return float(array) if array.ndim == 0 else array


def require_finite(name: str, value):
    """Returns ``value`` as floats; raises if any element is NaN or infinite."""
    array = _as_float_array(name, value)
    bad = ~np.isfinite(array)
    if bad.any():
        raise ValueError(f"{name} must be finite, got {_first_bad(array, bad)!r}")
    return _ret(array)


def require_positive(name: str, value):
    """Returns ``value`` as floats; raises unless every element is finite and > 0."""
    array = _as_float_array(name, value)
    bad = ~(np.isfinite(array) & (array > 0))
    if bad.any():
        raise ValueError(f"{name} must be finite and > 0, got {_first_bad(array, bad)!r}")
    return _ret(array)


def require_nonnegative(name: str, value):
    """Returns ``value`` as floats; raises unless every element is finite and >= 0."""
    array = _as_float_array(name, value)
    bad = ~(np.isfinite(array) & (array >= 0))
    if bad.any():
        raise ValueError(f"{name} must be finite and >= 0, got {_first_bad(array, bad)!r}")
    return _ret(array)


def require_in_range(name: str, value, low: float, high: float, *, closed_high: bool = False,
                     open_low: bool = False):
    """Returns ``value`` as floats; raises unless ``low <= value < high``.

    Args:
        name: parameter name used in the error message.
        value: scalar or array to check.
        low: lower bound, inclusive unless ``open_low``.
        high: upper bound, exclusive unless ``closed_high``.
        closed_high: include ``high`` in the allowed interval.
        open_low: exclude ``low`` from the allowed interval.
    """
    array = _as_float_array(name, value)
    upper_ok = array <= high if closed_high else array < high
    lower_ok = array > low if open_low else array >= low
    bad = ~(np.isfinite(array) & lower_ok & upper_ok)
    if bad.any():
        left, right = "(" if open_low else "[", "]" if closed_high else ")"
        raise ValueError(
            f"{name} must lie in {left}{low:g}, {high:g}{right}, got {_first_bad(array, bad)!r}"
        )
    return _ret(array)


def require_friction(name: str, value):
    """Friction coefficients are accepted in [0, 2)."""
    return require_in_range(name, value, 0.0, 2.0)


def require_integer_at_least(name: str, value, low: int):
    """Returns ``value``; raises unless every element is an integer >= ``low``."""
    array = _as_float_array(name, value)
    bad = ~(np.isfinite(array) & (array == np.round(array)) & (array >= low))
    if bad.any():
        if array.ndim == 0:
            raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
        first = np.asarray(value)[bad].flat[0].item()  # as given: 2, not 2.0
        raise ValueError(f"{name} must be integers >= {low}, got {first!r}")
    return value


# ----------------------------------------------------------------- declared domains
Check = Callable[[str, object], object]
"""A field's domain: called as ``check(key, value)``, raises ValueError when outside it."""

positive: Check = require_positive
nonnegative: Check = require_nonnegative
finite: Check = require_finite
friction: Check = require_friction


def in_range(low: float, high: float, *, closed_high: bool = False,
             open_low: bool = False) -> Check:
    """The interval ``[low, high)`` (ends as ``require_in_range`` takes them)."""
    def check(name, value):
        return require_in_range(name, value, low, high, closed_high=closed_high,
                                open_low=open_low)
    return check


def integer_at_least(low: int) -> Check:
    """Integers (every element of a list) no smaller than ``low``."""
    def check(name, value):
        return require_integer_at_least(name, value, low)
    return check


def one_of(*choices) -> Check:
    """One of the listed values (names, modes)."""
    def check(name, value):
        if value not in choices:
            raise ValueError(f"{name} must be one of {choices}, got {value!r}")
        return value
    return check


def nonempty(name: str, value):
    """A list, mapping or string with at least one element."""
    if len(value) == 0:
        raise ValueError(f"{name} must not be empty, got {value!r}")
    return value


def each(check: Check) -> Check:
    """``check`` applied to every entry of a list (``key[i]``) or a mapping (``key.name``)."""
    def check_each(name, value):
        items = value.items() if isinstance(value, dict) else enumerate(value)
        for k, v in items:
            check(f"{name}.{k}" if isinstance(value, dict) else f"{name}[{k}]", v)
        return value
    return check_each


def field(default=dc.MISSING, *, check: Check | tuple[Check, ...],
          default_factory=dc.MISSING):
    """A dataclass field whose domain ``validate_fields`` checks.

    Args:
        default: the default value (use ``default_factory`` for lists and dicts).
        check: one check or a tuple of checks, applied in order.
        default_factory: called for the default value.
    """
    checks = check if isinstance(check, tuple) else (check,)
    return dc.field(default=default, default_factory=default_factory,
                    metadata={"checks": checks})


def validate_fields(obj, prefix: str = "") -> None:
    """Checks every declared field domain in the dataclass ``obj``, recursively.

    Dataclasses held in fields, in lists or in dicts are walked too, so the
    error names the full YAML key (``markers.robot2.count``). A field left
    ``None`` (an optional one set to null) is not checked.

    Args:
        obj: a dataclass instance.
        prefix: the YAML key of ``obj`` followed by a dot (``""`` at the top).
    """
    for f in dc.fields(obj):
        key, value = prefix + f.name, getattr(obj, f.name)
        if value is None:
            continue
        for check in f.metadata.get("checks", ()):
            check(key, value)
        _walk(value, key)


def _walk(value, key: str) -> None:
    if dc.is_dataclass(value):
        validate_fields(value, key + ".")
    elif isinstance(value, dict):
        for k, v in value.items():
            _walk(v, f"{key}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _walk(v, f"{key}[{i}]")
