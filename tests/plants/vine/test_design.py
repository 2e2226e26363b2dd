import dataclasses as dc

import numpy as np
import pytest

from plants.common.units import CM, KPA, UM
from plants.vine.body import EvertingBody
from plants.vine.design import (
    ScaledVine,
    burst_revolutions,
    compare_tails,
    compliance_ratio,
    compliance_sweep,
    evaluate_path,
    scale_sweep,
)
from plants.vine.path import PathSection, PathSpec, compile_path, required_pressure


def family(**kw):
    values = dict(robot=EvertingBody(diameter_cm=2.4), yield_pressure=3.2 * KPA,
                  yield_scaling_exponent=2.0, hold_tension=0.05, capstan_mu=0.2,
                  axial_stiffness=2.5e4, shear_stiffness=5e2, wall_thickness=60 * UM,
                  wall_mu=0.3)
    values.update(kw)
    return ScaledVine(**values)


def axial_path():
    return compile_path(PathSpec(sections=[
        PathSection(length_cm=20.0, turn_deg=30.0, contact_angle_deg=5.0),
        PathSection(length_cm=20.0, turn_deg=-30.0, contact_angle_deg=5.0),
        PathSection(length_cm=20.0)]))


def test_yield_scales_with_the_exponent_and_the_tail_carries_over():
    f = family()
    assert f.yield_at(2.4) == pytest.approx(3.2 * KPA)
    assert f.yield_at(4.8) == pytest.approx(3.2 * KPA / 4)
    body = f.body_at(1.2)
    assert body.yield_pressure == pytest.approx(4 * 3.2 * KPA)
    assert (body.hold_tension_n, body.capstan_mu) == (0.05, 0.2)
    # constant yield force with n = 2
    assert body.yield_pressure * body.area == pytest.approx(f.body_at(2.4).yield_pressure
                                                            * f.body_at(2.4).area)
    with pytest.raises(ValueError, match="diameter_cm"):
        f.yield_at(0.0)


def test_vine_overrides_replace_the_fitted_stiffness():
    vine = family().vine(2.4, 1.0, axial_stiffness=7.0)
    assert vine.axial_stiffness == 7.0 and vine.shear_stiffness == 5e2
    assert vine.material_length == 1.0


def test_evaluate_path_band_brackets_the_nominal_pressure():
    geometry = axial_path()
    vine = family().vine(2.4, 2.0)
    ev = evaluate_path(geometry, vine, 1 * CM, {"low": 2.0, "high": 5.0})
    assert np.all(ev.band["low"] <= ev.pressure) and np.all(ev.pressure <= ev.band["high"])
    assert ev.axial.shape == (2,)
    np.testing.assert_allclose(ev.pressure, required_pressure(ev.positions, geometry, vine))


def test_scale_sweep_burst_decides_completion():
    geometry = axial_path()
    strong, weak = scale_sweep(family(), geometry, 1 * CM, [2.4], 2.0)[0], None
    weak = scale_sweep(family(wall_thickness=0.01 * UM), geometry, 1 * CM, [2.4], 2.0)[0]
    assert strong.completes and strong.fraction == pytest.approx(strong.peak / strong.burst)
    assert strong.positions[-1] == pytest.approx(geometry.length, abs=1 * CM)
    assert not weak.completes and weak.positions[-1] < geometry.length
    assert set(strong.summary()) == {"diameter", "peak", "burst", "completes", "bursts_first",
                                     "fraction"}


def test_burst_revolutions_inverts_the_capstan_pressure():
    body = dc.replace(EvertingBody(diameter_cm=2.4), yield_pressure_kpa=3.0, hold_tension_n=0.05)
    revs = burst_revolutions(body, 0.2, 20 * KPA)
    theta = 2 * np.pi * revs
    assert body.yield_pressure + 0.05 * np.exp(0.2 * theta) / body.area == pytest.approx(20 * KPA)


def test_rolled_tail_outlasts_the_inverted_tail():
    tails = compare_tails(family(), 2.4, 10.0, 3.0, 16, 6.0, 15.0, 1.0, 40)
    inverted, rolled = tails.pressure["inverted"], tails.pressure["rolled"]
    assert inverted[-1] > rolled[-1]
    assert np.ptp(rolled) < np.ptp(inverted)
    revs, shown = tails.until_burst("rolled")
    assert revs.size == shown.size


def test_compliant_fabric_lowers_the_peak_and_the_sweep_reuses_it():
    geometry = axial_path()
    args = (family(), geometry, 1 * CM, 2.4, 2.0, 2.5e4)
    base = compliance_ratio(*args, 300.0, 0.3, 0.0, 45.0)
    assert base.ratio > 1.0
    assert base.ratio == pytest.approx(base.pressure["rigid"].max()
                                       / base.pressure["compliant"].max())
    sweep = compliance_sweep(*args, [300.0 / 2.5e4], 0.3, 0.0, 45.0)
    assert sweep[0] == pytest.approx(base.ratio)
