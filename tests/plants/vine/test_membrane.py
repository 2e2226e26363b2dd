import numpy as np
import pytest

from plants.vine.membrane import burst_pressure, hoop_stress, off_axis_stiffness


def test_burst_hand_value():
    # 10 MPa * 50 um / 1.2 cm.
    assert burst_pressure(0.012, 50e-6, 10e6) == pytest.approx(41666.6667, rel=1e-8)


def test_burst_is_where_hoop_stress_reaches_strength():
    p = burst_pressure(0.02, 60e-6, 12e6)
    assert hoop_stress(p, 0.02, 60e-6) == pytest.approx(12e6)


def test_burst_scales_inverse_with_radius():
    assert burst_pressure(0.0243, 64e-6, 1e7) * 0.0243 == pytest.approx(
        burst_pressure(0.0081, 64e-6, 1e7) * 0.0081
    )


def test_off_axis_limits():
    e1, e2, g12, nu = 25000.0, 20000.0, 300.0, 0.3
    assert off_axis_stiffness(e1, e2, g12, nu, 0.0) == pytest.approx((e1, g12))
    assert off_axis_stiffness(e1, e2, g12, nu, np.pi / 2) == pytest.approx((e2, g12))


def test_off_axis_bias_hand_value():
    e, g12, nu = 25000.0, 300.0, 0.3
    axial, shear = off_axis_stiffness(e, e, g12, nu, np.pi / 4)
    assert axial == pytest.approx(1.0 / (0.25 * (2 / e - 2 * nu / e + 1 / g12)))
    assert shear == pytest.approx(1.0 / (2 / e + 2 * nu / e))
    # On the bias a soft weave is soft axially (about 4 G_12) and stiff in shear.
    assert axial == pytest.approx(4 * g12, rel=0.05)
    assert shear > 10 * g12


@pytest.mark.parametrize(
    "args, name",
    [
        ((0.0, 5e-5, 1e7), "radius"),
        ((0.01, -5e-5, 1e7), "thickness"),
        ((0.01, 5e-5, np.inf), "tensile_strength"),
    ],
)
def test_burst_bad_input(args, name):
    with pytest.raises(ValueError, match=name):
        burst_pressure(*args)


@pytest.mark.parametrize("angle", [-0.1, 2.0])
def test_off_axis_angle_domain(angle):
    with pytest.raises(ValueError, match="angle must lie"):
        off_axis_stiffness(1.0, 1.0, 0.1, 0.3, angle)


def test_off_axis_poisson_domain():
    with pytest.raises(ValueError, match="poisson_12"):
        off_axis_stiffness(1.0, 1.0, 0.1, 0.7, 0.0)
