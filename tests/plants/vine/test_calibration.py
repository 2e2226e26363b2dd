import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plants.vine.buckling import critical_pressure
from plants.vine.calibration import (
    calibrate_wrap_test,
    compare_axial_fits,
    fit_capstan_mu,
    fit_hold_tension,
    fit_membrane_stiffness,
    fit_wall_thickness,
    loglog_slope,
    scan_wrap_diameter,
    tail_from_wrap_fit,
    wrap_test_pressure,
)

ANGLES = np.pi * np.arange(1, 5)
Y = 3210.0


def test_exact_data_give_exact_mu_and_tension():
    p = wrap_test_pressure(ANGLES, 0.15, 0.23, Y, 0.009)
    assert fit_capstan_mu(ANGLES, p, 0.15, Y, 0.009) == pytest.approx(0.23, rel=1e-8)
    assert fit_hold_tension(ANGLES, p, 0.23, Y, 0.009) == pytest.approx(0.15, rel=1e-10)


def test_procedure_recovers_known_radius():
    r, mu, hold = 0.009, 0.21, 0.07
    tensions = np.array([0.147, 0.196])
    loaded = np.vstack([wrap_test_pressure(ANGLES, t, mu, Y, r) for t in tensions])
    unloaded = wrap_test_pressure(ANGLES, hold, mu, Y, r)
    fit = calibrate_wrap_test(ANGLES, loaded, tensions, unloaded, Y)
    assert fit.radius_fitted
    assert fit.radius == pytest.approx(r, rel=1e-4)
    assert fit.mu_mean == pytest.approx(mu, rel=1e-4)
    assert fit.hold_tension == pytest.approx(hold, rel=1e-3)
    assert fit.rmse < 1.0


def test_given_radius_is_kept():
    tensions = np.array([0.147, 0.196])
    loaded = np.vstack([wrap_test_pressure(ANGLES, t, 0.2, Y, 0.012) for t in tensions])
    fit = calibrate_wrap_test(ANGLES, loaded, tensions, loaded[0], Y, radius=0.012)
    assert not fit.radius_fitted and fit.radius == 0.012
    assert fit.predicted.shape == (3, 4)


def test_shape_mismatch_is_reported():
    with pytest.raises(ValueError, match="loaded_pressures must have shape"):
        calibrate_wrap_test(ANGLES, np.ones((3, 4)) * 5e3, [0.1, 0.2], np.ones(4) * 4e3, Y)


@settings(max_examples=30, deadline=None)
@given(mu=st.floats(0.1, 0.4), hold=st.floats(0.05, 0.3), seed=st.integers(0, 2**32 - 1))
def test_mu_recovered_from_noisy_data(mu, hold, seed):
    # The fit sees the capstan excess P - Y; noise is 1 % of that excess.
    rng = np.random.default_rng(seed)
    p = wrap_test_pressure(ANGLES, hold, mu, Y, 0.012)
    noisy = p + 0.01 * (p - Y) * rng.standard_normal(p.shape)
    assert fit_capstan_mu(ANGLES, noisy, hold, Y, 0.012) == pytest.approx(mu, rel=0.03)
    assert fit_hold_tension(ANGLES, noisy, mu, Y, 0.012) == pytest.approx(hold, rel=0.03)


LENGTHS = np.array([25.4, 38.1, 50.8, 63.5, 76.2]) * 1e-2


@settings(max_examples=30, deadline=None)
@given(t=st.floats(20e-6, 150e-6), seed=st.integers(0, 2**32 - 1))
def test_thickness_recovered_from_noisy_data(t, seed):
    rng = np.random.default_rng(seed)
    p = critical_pressure(0.012, LENGTHS, 303e6 * t, 206e6 * t)
    noisy = p * (1 + 0.01 * rng.standard_normal(p.shape))
    fit = fit_wall_thickness(0.012, LENGTHS, noisy, 303e6, 206e6)
    assert fit.thickness == pytest.approx(t, rel=0.03)


@pytest.mark.parametrize("axial, shear", [(1e4, 200.0), (2.5e4, 543.0), (5e4, 1500.0)])
def test_membrane_stiffness_recovered_from_exact_data(axial, shear):
    p = critical_pressure(0.012, LENGTHS, axial, shear)
    fit = fit_membrane_stiffness(0.012, LENGTHS, p)
    assert fit.axial_stiffness == pytest.approx(axial, rel=1e-6)
    assert fit.shear_stiffness == pytest.approx(shear, rel=1e-6)


@settings(max_examples=30, deadline=None)
@given(axial=st.floats(1e4, 5e4), shear=st.floats(200.0, 1500.0), seed=st.integers(0, 2**32 - 1))
def test_membrane_fit_recovers_the_curve_from_noisy_data(axial, shear, seed):
    # With five lengths the two stiffnesses trade off (G t is known to about 5 % per
    # 1 % noise, see ``relative_std``), but the fitted curve is recovered. The fit
    # minimises the relative residuals r = P / measured - 1 and the true curve is one
    # candidate, so |r_fit| <= |r_true|; by the triangle inequality every point of the
    # fitted curve then lies within 2 |r_true| of the true one (relative to the data).
    # A fixed tolerance instead fails on the odd 3-sigma draw of the noise.
    rng = np.random.default_rng(seed)
    p = critical_pressure(0.012, LENGTHS, axial, shear)
    noisy = p * (1 + 0.01 * rng.standard_normal(p.shape))
    fit = fit_membrane_stiffness(0.012, LENGTHS, noisy)
    r_true = np.linalg.norm(p / noisy - 1)
    r_fit = np.linalg.norm(fit.predicted / noisy - 1)
    assert r_fit <= r_true * (1 + 1e-9)
    assert np.all(np.abs(fit.predicted - p) / noisy <= 2 * r_true + 1e-12)
    assert fit.relative_std[1] > fit.relative_std[0]


def test_table_2_2_measured_row_fit_quality():
    measured = np.array([27.689, 15.763, 9.993, 6.170, 4.654]) * 1e3
    two = fit_membrane_stiffness(0.012, LENGTHS, measured)
    one = fit_wall_thickness(0.012, LENGTHS, measured, 303e6, 206e6)
    # Two free stiffnesses fit the measured row much better than one thickness.
    assert two.mape < 5.0
    assert one.mape > 2 * two.mape
    assert 20e-6 < one.thickness < 150e-6


def test_loglog_slope_recovers_a_power_law():
    x = np.array([1.0, 2.0, 5.0, 9.0])
    assert loglog_slope(x, 3.0 * x**-1.7) == pytest.approx(-1.7)


def test_wrap_scan_is_best_at_the_true_diameter():
    r, mu, hold = 0.009, 0.21, 0.07
    tensions = np.array([0.147, 0.196])
    loaded = np.vstack([wrap_test_pressure(ANGLES, t, mu, Y, r) for t in tensions])
    unloaded = wrap_test_pressure(ANGLES, hold, mu, Y, r)
    scan = scan_wrap_diameter(ANGLES, loaded, tensions, unloaded, Y, [1.2, 1.8, 2.4])
    assert np.argmin(scan.rmse) == 1
    assert scan.mu_mean[1] == pytest.approx(mu, rel=1e-6)
    assert scan.rmse[1] < 1e-6 * Y < scan.rmse[0]


def test_axial_comparison_on_an_exact_eq_2_9_row():
    radius, lengths = 0.012, np.array([0.25, 0.4, 0.6, 0.9])
    measured = critical_pressure(radius, lengths, 2.0e4, 8.0e2)
    printed = 1.3 * measured * (lengths / lengths[0]) ** 0.4
    cmp = compare_axial_fits(radius, lengths, measured, printed, 303e6, 206e6)
    assert cmp.stiffness.mape < 1e-3
    assert cmp.root_error < 1e-3
    assert cmp.measured_slope == pytest.approx(loglog_slope(lengths, measured))
    assert cmp.printed_slope == pytest.approx(cmp.measured_slope + 0.4)
    assert cmp.printed_stiffness.mape > cmp.stiffness.mape


def test_tail_from_wrap_fit_keeps_the_yield_force():
    tensions = np.array([0.147, 0.196])
    loaded = np.vstack([wrap_test_pressure(ANGLES, t, 0.21, Y, 0.009) for t in tensions])
    unloaded = wrap_test_pressure(ANGLES, 0.07, 0.21, Y, 0.009)
    fit = calibrate_wrap_test(ANGLES, loaded, tensions, unloaded, Y, radius=0.009)
    tail = tail_from_wrap_fit(fit, Y, 4.5e-4, "test")
    assert (tail.capstan_mu, tail.hold_tension_n) == (fit.mu_mean, fit.hold_tension)
    assert tail.yield_force_n == pytest.approx(Y * 4.5e-4)
    assert tail.source == "test"
    with pytest.raises(ValueError, match="area"):
        tail_from_wrap_fit(fit, Y, 0.0, "test")
