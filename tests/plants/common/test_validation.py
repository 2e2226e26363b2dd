import numpy as np
import pytest

from plants.common.validation import (
    require_finite,
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
)


def test_accepts_and_returns_floats():
    assert require_positive("x", 2) == 2.0
    assert isinstance(require_positive("x", 2), float)
    np.testing.assert_array_equal(require_nonnegative("x", [0, 1]), [0.0, 1.0])


@pytest.mark.parametrize("value", [0.0, -1.0, np.nan, np.inf, [1.0, -2.0]])
def test_positive_rejects(value):
    with pytest.raises(ValueError, match=r"radius must be finite and > 0"):
        require_positive("radius", value)


def test_message_names_value():
    with pytest.raises(ValueError, match=r"got -2.0"):
        require_positive("radius", [1.0, -2.0])


def test_finite_rejects_nan():
    with pytest.raises(ValueError, match="pressure must be finite"):
        require_finite("pressure", [1.0, np.nan])


def test_non_numeric_is_a_value_error():
    with pytest.raises(ValueError, match="length must be a number"):
        require_positive("length", "abc")


@pytest.mark.parametrize("value", [-0.1, 2.0, 3.5, np.nan])
def test_friction_domain(value):
    with pytest.raises(ValueError, match=r"mu must lie in \[0, 2\)"):
        require_friction("mu", value)


def test_closed_range():
    assert require_in_range("a", 1.0, 0.0, 1.0, closed_high=True) == 1.0
    with pytest.raises(ValueError, match=r"a must lie in \[0, 1\)"):
        require_in_range("a", 1.0, 0.0, 1.0)
