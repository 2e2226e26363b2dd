import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from plants.vine.buckling import (
    critical_pressure,
    critical_pressure_from_moduli,
    critical_pressure_root,
    fichter_critical_load,
    incidence_residual,
    membrane_stiffness,
    restoring_moment,
    theta_min,
    transverse_buckles,
    transverse_buckling_load,
)


def test_restoring_moment_hand_value():
    assert restoring_moment(1000.0, 0.01) == pytest.approx(np.pi * 1e-3)
    assert transverse_buckling_load(1000.0, 0.01, 0.5) == pytest.approx(2 * np.pi * 1e-3)


def test_theta_min_hand_value():
    # 2.4 cm robot, 15.24 cm free length, mu = 0.3: atan(0.07874) + atan(0.3).
    assert np.rad2deg(theta_min(0.012, 0.1524, 0.3)) == pytest.approx(21.2014337, rel=1e-8)


def test_theta_min_solves_eq_2_6():
    for r, length, mu in [(0.012, 0.15, 0.3), (0.03, 0.2, 0.0), (0.005, 0.5, 1.2)]:
        root = brentq(incidence_residual, 1e-9, np.pi / 2 - 1e-9, args=(r, length, mu))
        assert theta_min(r, length, mu) == pytest.approx(root, abs=1e-10)


def test_transverse_buckles_above_theta_min_only():
    limit = theta_min(0.012, 0.2, 0.3)
    assert transverse_buckles(limit + 1e-3, 0.012, 0.2, 0.3)
    assert not transverse_buckles(limit - 1e-3, 0.012, 0.2, 0.3)


def test_geometry_that_cannot_buckle_raises():
    with pytest.raises(ValueError, match="cannot buckle transversely"):
        theta_min(0.1, 0.1, 1.5)


@pytest.mark.parametrize("mu", [-0.01, 2.0])
def test_theta_min_bad_friction(mu):
    with pytest.raises(ValueError, match="mu must lie"):
        theta_min(0.012, 0.2, mu)


@pytest.mark.parametrize("theta", [-0.1, np.pi / 2, 2.0])
def test_incidence_domain(theta):
    with pytest.raises(ValueError, match="incidence must lie"):
        transverse_buckles(theta, 0.012, 0.2, 0.3)


def test_critical_pressure_hand_value():
    # R = 1 cm, L = 50 cm, E t = 1000 N/m, G t = 100 N/m:
    # a = 1000 pi (1e-6) pi^2 / 0.25 = 0.1240251, b = 100 pi 0.01 = 0.3141593 * 10,
    # x = (-b + sqrt(b^2 + 4ab)) / 2 = 0.1194810 N, P = x / (pi 1e-4).
    assert critical_pressure(0.01, 0.5, 1000.0, 100.0) == pytest.approx(380.3198567, rel=1e-8)


def test_closed_form_matches_printed_eq_2_9():
    r, length, e, g, t = 0.012, 0.381, 303e6, 206e6, 60e-6
    area, inertia = np.pi * r**2, np.pi * r**3 * t
    shear = g * np.pi * r * t / area
    cross = 4 * e * g * inertia * np.pi**3 * r * t / (area**2 * length**2)
    printed = 0.5 * np.sqrt(shear**2 + cross) - shear / 2
    assert critical_pressure_from_moduli(r, length, e, g, t) == pytest.approx(printed, rel=1e-9)


def test_closed_form_satisfies_eq_2_8():
    axial, shear = membrane_stiffness(303e6, 206e6, 60e-6)
    p = critical_pressure(0.012, 0.3, axial, shear)
    area = np.pi * 0.012**2
    assert fichter_critical_load(p * area, 0.012, 0.3, axial, shear) == pytest.approx(p * area)


@settings(max_examples=60, deadline=None)
@given(
    radius=st.floats(0.003, 0.05),
    length=st.floats(0.05, 2.0),
    axial=st.floats(1e2, 1e6),
    shear=st.floats(1.0, 1e5),
)
def test_eq_2_9_matches_direct_root(radius, length, axial, shear):
    closed = critical_pressure(radius, length, axial, shear)
    root = critical_pressure_root(radius, length, axial, shear)
    assert abs(root / closed - 1.0) < 1e-9


@settings(max_examples=60, deadline=None)
@given(
    radius=st.floats(0.003, 0.05),
    length=st.floats(0.05, 2.0),
    factor=st.floats(1.01, 5.0),
    axial=st.floats(1e2, 1e6),
    shear=st.floats(1.0, 1e5),
)
def test_critical_pressure_falls_with_free_length(radius, length, factor, axial, shear):
    assert critical_pressure(radius, length * factor, axial, shear) < critical_pressure(
        radius, length, axial, shear
    )


@given(
    radius=st.floats(0.003, 0.05),
    length=st.floats(0.1, 2.0),
    mu=st.floats(0.0, 1.5),
    extra=st.floats(0.01, 0.4),
)
def test_theta_min_rises_with_friction(radius, length, mu, extra):
    assert theta_min(radius, length, mu + extra) > theta_min(radius, length, mu)


@pytest.mark.parametrize(
    "args, name",
    [
        ((0.0, 0.3, 1e3, 1e2), "radius"),
        ((0.01, -0.3, 1e3, 1e2), "free_length"),
        ((0.01, 0.3, np.nan, 1e2), "axial_stiffness"),
        ((0.01, 0.3, 1e3, 0.0), "shear_stiffness"),
    ],
)
def test_critical_pressure_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        critical_pressure(*args)


def test_bad_thickness():
    with pytest.raises(ValueError, match="thickness"):
        critical_pressure_from_moduli(0.012, 0.3, 303e6, 206e6, -1e-6)


def test_cannot_buckle_message_names_the_ratio():
    with pytest.raises(ValueError, match=r"R/L = 2"):
        theta_min([0.01, 0.2], [0.2, 0.1], 0.8)
