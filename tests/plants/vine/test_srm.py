import numpy as np
import pytest
from scipy.integrate import quad

from plants.vine.body import EvertingBody
from plants.vine.path import compile_path, serpentine_peg_path
from plants.vine.srm import (
    SrmContact,
    SrmRegime,
    advance_pressure_samples,
    advance_pressure_spread,
    compare_reels,
    design_spool,
    folds_needed,
    layer_pitch,
    retraction_force,
    retraction_torque,
    spiral_angle,
    spool_length,
    spool_length_as_printed,
    spool_radius_for_length,
    steering_torque,
    torque_scaling,
)

T = 71e-6
A = layer_pitch(T, 1, 0.572)
B = 1.5e-3


def test_layer_pitch_hand_value():
    # Folded once: four layers a wrap, 4 t / 2 pi, then / 0.572 for the measured packing.
    assert layer_pitch(T, 1, 1.0) == pytest.approx(4 * T / (2 * np.pi))
    assert A == pytest.approx(7.9021e-5, rel=1e-4)


def test_folds_needed():
    assert folds_needed(0.075, 0.070) == 1     # lay-flat 117.8 mm on a 70 mm reel
    assert folds_needed(0.075, 0.200) == 0
    assert folds_needed(0.075, 0.030) == 2


@pytest.mark.parametrize("r_max", [0.005, 0.021, 0.05])
def test_arc_length_matches_quadrature_of_eq_3_3(r_max):
    # Polar arc length of r(alpha) = a alpha + b: integral of sqrt(r^2 + (dr/dalpha)^2).
    alpha_max = spiral_angle(r_max, A, B)
    numeric, _ = quad(lambda al: np.hypot(A * al + B, A), 0.0, alpha_max, limit=500)
    assert spool_length(r_max, A, B) == pytest.approx(numeric, rel=1e-9)


def test_length_grows_with_square_of_radius():
    r = 0.021
    assert spool_length(r, A, B) == pytest.approx((r**2 - B**2) / (2 * A), rel=1e-2)


def test_42mm_spool_hand_values():
    assert spool_length(0.021, A, B) == pytest.approx(2.776, abs=2e-3)
    # Eq. 3.4 as printed, SI: (0.0195/2 sqrt(1.00038) + asinh(0.0195)/2) / a = 246.8 m.
    assert spool_length_as_printed(0.021, A, B) == pytest.approx(246.8, rel=1e-3)


def test_radius_for_length_inverts_the_arc_length():
    r = spool_radius_for_length(2.4, A, B)
    assert spool_length(r, A, B) == pytest.approx(2.4, rel=1e-9)
    assert 2 * r == pytest.approx(0.0391, abs=2e-4)


def test_torque_hand_values():
    p, r_robot, r_spool = 7000.0, 0.034, 0.021
    area = np.pi * r_robot**2
    assert retraction_force(p, area, 0.30, 0.65) == pytest.approx(0.5 * p * area + 0.95)
    assert retraction_torque(p, r_robot, r_spool, 0.30, 0.65) == pytest.approx(
        (0.5 * 7000 * np.pi * 0.034**2 + 0.95) * 0.021)
    assert steering_torque(p, r_robot) == pytest.approx(np.pi * 7000 * 0.034**3)


def test_regimes_on_either_side_of_each_boundary():
    contact = SrmContact(0.65, 0.30)
    area = np.pi * 0.0375**2
    advance, hold = contact.advance_pressure(area), contact.hold_pressure(area)
    assert advance == pytest.approx(2 * 0.95 / area)
    assert hold == pytest.approx(2 * 0.35 / area)
    assert contact.regime(advance * 1.001, area) is SrmRegime.ADVANCES
    assert contact.regime(advance * 0.999, area) is SrmRegime.CREEPS
    assert contact.regime(hold * 1.001, area) is SrmRegime.CREEPS
    assert contact.regime(hold * 0.999, area) is SrmRegime.HOLDS


def test_no_hold_band_when_inversion_exceeds_friction():
    contact = SrmContact(0.2, 0.3)
    assert contact.hold_pressure(1e-3) == 0.0
    assert contact.regime(0.0, 1e-3) is SrmRegime.CREEPS


def test_threshold_spread_matches_monte_carlo():
    area = np.pi * 0.0375**2
    mean, sd = advance_pressure_spread(0.65, 0.05, 0.30, 0.05, area)
    rng = np.random.default_rng(1)
    samples = 2 * (rng.normal(0.65, 0.05, 200_000) + rng.normal(0.30, 0.05, 200_000)) / area
    assert np.mean(samples) == pytest.approx(mean, rel=2e-3)
    assert np.std(samples) == pytest.approx(sd, rel=1e-2)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: layer_pitch(-1e-6), "thickness"),
        (lambda: layer_pitch(T, 1, 1.5), "packing"),
        (lambda: spool_length(0.001, A, B), "outer_radius must be >= bar_radius"),
        (lambda: spool_length(0.02, 0.0, B), "pitch"),
        (lambda: spool_radius_for_length(-1.0, A, B), "length"),
        (lambda: retraction_force(1e3, 1e-3, -0.1, 0.65), "inversion_force"),
        (lambda: steering_torque(0.0, 0.03), "max_pressure"),
        (lambda: SrmContact(0.0, 0.3), "friction_force"),
        (lambda: SrmContact(0.65, -0.3), "inversion_force"),
        (lambda: SrmContact(0.65, 0.3).regime(-1.0, 1e-3), "pressure"),
    ],
)
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_monte_carlo_samples_match_the_linear_spread():
    area = np.pi * 0.0375**2
    samples = advance_pressure_samples(np.random.default_rng(1), 0.65, 0.05, 0.3, 0.05, area,
                                       20000)
    mean, sd = advance_pressure_spread(0.65, 0.05, 0.3, 0.05, area)
    assert samples.shape == (20000,)
    assert np.mean(samples) == pytest.approx(mean, rel=5e-3)
    assert np.std(samples) == pytest.approx(sd, rel=3e-2)
    with pytest.raises(ValueError, match="area"):
        advance_pressure_samples(np.random.default_rng(1), 0.65, 0.05, 0.3, 0.05, 0.0, 10)


def test_torque_scaling_matches_the_single_design():
    d = np.array([0.034, 0.068])
    scaled = torque_scaling(7e3, d, 42 / 68, 0.3, 0.65, 1e-4, 1.5e-3)
    assert scaled.reel_torque[1] == pytest.approx(retraction_torque(7e3, 0.034, 0.021, 0.3, 0.65))
    assert scaled.steer_torque[1] == pytest.approx(steering_torque(7e3, 0.034))
    assert scaled.steer_torque[1] / scaled.steer_torque[0] == pytest.approx(8.0)
    assert scaled.spool_length[1] == pytest.approx(spool_length(0.021, 1e-4, 1.5e-3))


def test_srm_pressure_stays_flat_while_the_base_reel_compounds():
    body = EvertingBody(diameter_cm=7.5, yield_pressure_kpa=0.01, hold_tension_n=0.5,
                        capstan_mu=0.2)
    geometry = compile_path(serpentine_peg_path(4, 20.0, 20.0, 2.0, 10.0))
    reels = compare_reels(body, geometry, 0.05, 20)
    base, srm = reels.peak_pressure["base reel"], reels.peak_pressure["SRM (tip reel)"]
    assert reels.path_angle_deg[0] == pytest.approx(0.0)
    assert np.all(np.diff(reels.path_angle_deg) > 0)
    assert base[-1] / base[0] > 2.0
    # the SRM carries only the last few cm of tail: once that lies in one turn it stops growing
    np.testing.assert_allclose(srm[2:], srm[-1], rtol=1e-9)
    assert srm[-1] < 0.25 * base[-1]
    with pytest.raises(ValueError, match="samples_per_leg"):
        compare_reels(body, geometry, 0.05, 1)


def test_spool_design_folds_the_tail_and_holds_its_target():
    spool = design_spool(0.075, 0.070, 71e-6, 0.572, 1.5e-3)
    assert spool.folds == folds_needed(0.075, 0.070) == 1
    assert spool.pitch == pytest.approx(spool.ideal_pitch / 0.572)
    assert spool.length(0.021, ideal=True) > spool.length(0.021)
    assert spool.length(spool.radius_for(2.4)) == pytest.approx(2.4)
    with pytest.raises(ValueError, match="bar_radius"):
        design_spool(0.075, 0.070, 71e-6, 0.572, -1.0)
