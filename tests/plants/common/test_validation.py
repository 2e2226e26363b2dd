import dataclasses as dc
from typing import Optional

import numpy as np
import pytest

from plants.common.validation import (
    each,
    field,
    in_range,
    integer_at_least,
    nonempty,
    nonnegative,
    one_of,
    positive,
    require_finite,
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
    validate_fields,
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


@dc.dataclass
class _Inner:
    count: int = field(2, check=integer_at_least(1))
    sizes: list[float] = field(default_factory=lambda: [1.0], check=(nonempty, positive))


@dc.dataclass
class _Outer:
    rate_hz: float = field(60.0, check=positive)
    alpha: float = field(0.05, check=in_range(0.0, 0.5, open_low=True))
    mode: str = field("duty", check=one_of("duty", "pressure"))
    limit: Optional[float] = field(None, check=nonnegative)
    levels: dict[str, float] = field(default_factory=dict, check=each(in_range(0.0, 1.0)))
    inner: _Inner = dc.field(default_factory=_Inner)
    by_name: dict[str, _Inner] = dc.field(default_factory=lambda: {"a": _Inner()})
    listed: list[_Inner] = dc.field(default_factory=lambda: [_Inner()])


def test_validate_fields_accepts_the_defaults():
    validate_fields(_Outer())
    validate_fields(_Outer(limit=0.0))


@pytest.mark.parametrize("change, message", [
    (dict(rate_hz=0.0), r"^rate_hz must be finite and > 0, got 0.0$"),
    (dict(alpha=0.0), r"^alpha must lie in \(0, 0.5\), got 0.0$"),
    (dict(mode="steps"), r"^mode must be one of \('duty', 'pressure'\), got 'steps'$"),
    (dict(limit=-1.0), r"^limit must be finite and >= 0, got -1.0$"),
    (dict(levels={"low": 1.5}), r"^levels.low must lie in \[0, 1\), got 1.5$"),
    (dict(inner=_Inner(count=0)), r"^inner.count must be an integer >= 1, got 0$"),
    (dict(inner=_Inner(count=1.5)), r"^inner.count must be an integer >= 1, got 1.5$"),
    (dict(inner=_Inner(sizes=[])), r"^inner.sizes must not be empty, got \[\]$"),
    (dict(inner=_Inner(sizes=[1.0, -2.0])), r"^inner.sizes must be finite and > 0, got -2.0$"),
    (dict(by_name={"b": _Inner(count=0)}), r"^by_name.b.count must be an integer >= 1"),
    (dict(listed=[_Inner(), _Inner(sizes=[0.0])]), r"^listed\[1\].sizes must be finite"),
])
def test_validate_fields_names_the_full_key(change, message):
    with pytest.raises(ValueError, match=message):
        validate_fields(_Outer(**change))


def test_validate_fields_prefix_and_integer_lists():
    with pytest.raises(ValueError, match=r"^design.count must be an integer >= 1, got 0$"):
        validate_fields(_Inner(count=0), "design.")
    with pytest.raises(ValueError, match=r"^delays must be integers >= 0, got 1.5$"):
        integer_at_least(0)("delays", [0, 1.5])
