import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from plants.vine.eversion import (
    capstan_tension,
    cross_section_area,
    eversion_pressure,
    extensibility_from_speed_share,
    growth_velocity,
    threshold_pressure,
)


def test_area():
    assert cross_section_area(0.012) == pytest.approx(4.523893421e-4, rel=1e-9)


def test_capstan_hand_value():
    # 0.1 N held, mu = 0.2, half a turn: 0.1 * exp(0.2 pi).
    assert capstan_tension(0.1, 0.2, np.pi) == pytest.approx(0.187445609, rel=1e-8)


def test_capstan_zero_wrap_is_hold_tension():
    assert capstan_tension(0.3, 0.5, 0.0) == 0.3


def test_simplified_eversion_pressure_hand_value():
    # Eq. 2.2 with the dissertation's constants at 2.4 cm: Y + C / A.
    assert threshold_pressure(3210.0, 0.012, 0.0824) == pytest.approx(3392.14399, rel=1e-8)


def test_full_eversion_pressure_terms_add():
    # Velocity term (v / phi)^(1/n) = (0.01 / 1e-4) = 100 Pa; length friction 0.5 N/m * 2 m = 1 N.
    area = np.pi * 0.01**2
    p = eversion_pressure(3000.0, 0.01, tail_tension=0.2, velocity=0.01, extensibility=1e-4,
                          exponent=1.0, tail_friction_per_length=0.5, length=2.0)
    assert p == pytest.approx(3000.0 + 100.0 + 1.2 / area, rel=1e-12)


def test_exponent_applies_to_speed_term():
    p = eversion_pressure(1000.0, 0.01, velocity=4.0, extensibility=1.0, exponent=2.0)
    assert p == pytest.approx(1000.0 + 2.0)


def test_growth_velocity_zero_below_threshold_and_linear_above():
    thr = threshold_pressure(3210.0, 0.012, 0.0824)
    phi = 2e-5
    assert growth_velocity(thr - 10.0, 3210.0, 0.012, 0.0824, phi) == 0.0
    assert growth_velocity(thr + 210.0, 3210.0, 0.012, 0.0824, phi) == pytest.approx(4.2e-3)


def test_growth_velocity_inverts_eversion_pressure():
    v = 0.03
    p = eversion_pressure(3210.0, 0.012, 0.05, velocity=v, extensibility=3e-4, exponent=1.1)
    assert growth_velocity(p, 3210.0, 0.012, 0.05, 3e-4, exponent=1.1) == pytest.approx(v)


def test_extensibility_from_text():
    # Sec. 2.3.1: at 0.05 m/s the velocity term is about 5 % of Y = 3.21 kPa.
    phi = extensibility_from_speed_share(3210.0, 0.05, 0.05)
    assert phi == pytest.approx(0.05 / 160.5)
    p = eversion_pressure(3210.0, 0.012, velocity=0.05, extensibility=phi)
    assert p == pytest.approx(3210.0 * 1.05)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(yield_pressure=0.0), "yield_pressure"),
        (dict(yield_pressure=np.inf), "yield_pressure"),
        (dict(radius=-0.01), "radius"),
        (dict(radius=np.nan), "radius"),
        (dict(velocity=-1.0), "velocity"),
        (dict(tail_tension=-0.1), "tail_tension"),
        (dict(extensibility=0.0), "extensibility"),
    ],
)
def test_eversion_pressure_bad_input(kwargs, name):
    args = dict(yield_pressure=3210.0, radius=0.012)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        eversion_pressure(**args)


@pytest.mark.parametrize("mu", [-0.1, 2.0, np.nan])
def test_capstan_bad_friction(mu):
    with pytest.raises(ValueError, match=r"mu must lie in \[0, 2\)"):
        capstan_tension(0.1, mu, 1.0)


def test_capstan_bad_angle():
    with pytest.raises(ValueError, match="wrap_angle"):
        capstan_tension(0.1, 0.2, -1.0)


@given(
    hold=st.floats(1e-3, 10.0),
    mu=st.floats(1e-3, 1.99),
    theta=st.floats(0.0, 30.0),
    extra=st.floats(1e-3, 10.0),
)
def test_capstan_rises_with_wrap_angle(hold, mu, theta, extra):
    assert capstan_tension(hold, mu, theta + extra) > capstan_tension(hold, mu, theta)


def test_vectorized():
    out = capstan_tension(0.1, 0.2, np.array([0.0, np.pi, 2 * np.pi]))
    assert out.shape == (3,)
    assert np.all(np.diff(out) > 0)
