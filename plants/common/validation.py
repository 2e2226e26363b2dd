"""Argument checks shared by the closed-form models.

Each check accepts a scalar or an array, tests every element, and raises a
``ValueError`` whose message names the parameter, the offending value and the
allowed domain. The checked value is returned as a float ndarray (or float for
scalars) so that callers can write ``r = require_positive("radius", radius)``.
"""

from __future__ import annotations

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


def require_in_range(name: str, value, low: float, high: float, *, closed_high: bool = False):
    """Returns ``value`` as floats; raises unless ``low <= value < high``.

    Args:
        name: parameter name used in the error message.
        value: scalar or array to check.
        low: inclusive lower bound.
        high: upper bound, exclusive unless ``closed_high``.
        closed_high: include ``high`` in the allowed interval.
    """
    array = _as_float_array(name, value)
    upper_ok = array <= high if closed_high else array < high
    bad = ~(np.isfinite(array) & (array >= low) & upper_ok)
    if bad.any():
        bracket = "]" if closed_high else ")"
        raise ValueError(
            f"{name} must lie in [{low:g}, {high:g}{bracket}, got {_first_bad(array, bad)!r}"
        )
    return _ret(array)


def require_friction(name: str, value):
    """Friction coefficients are accepted in [0, 2)."""
    return require_in_range(name, value, 0.0, 2.0)
