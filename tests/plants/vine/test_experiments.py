import numpy as np
import pytest

from plants.vine.experiments import fit_capstan


def test_capstan_fit_recovers_mu_from_exact_pressures():
    angles = np.deg2rad([0.0, 90.0, 270.0, 450.0, 630.0])
    pressure = 1.5 + 0.4 * np.exp(0.21 * angles)
    fit = fit_capstan(angles, pressure, 1.5)
    assert fit.capstan_mu == pytest.approx(0.21)
    assert fit.intercept == pytest.approx(np.log(0.4))
    assert fit.r2 == pytest.approx(1.0)


def test_capstan_fit_r2_drops_for_a_flat_noisy_course():
    angles = np.deg2rad([0.0, 90.0, 270.0, 450.0, 630.0])
    pressure = np.array([2.0, 2.3, 1.9, 2.2, 2.0])
    assert fit_capstan(angles, pressure, 1.5).r2 < 0.5


def test_capstan_fit_rejects_pressures_at_or_below_yield():
    with pytest.raises(ValueError, match="yield_kpa"):
        fit_capstan([0.0, 1.0, 2.0], [2.0, 1.5, 3.0], 1.5)
    with pytest.raises(ValueError, match="at least 3"):
        fit_capstan([0.0, 1.0], [2.0, 3.0], 1.5)
