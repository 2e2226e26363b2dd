"""Intervals, power, eq. 5.1 and the regression helpers against known values."""

import numpy as np
import pandas as pd
import pytest

from airway import stats


def test_intervals_match_the_reference_table():
    # airway-data.md sec. 5.1, computed with statsmodels and scipy
    assert stats.wilson(94, 100) == pytest.approx((0.875, 0.972), abs=1e-3)
    assert stats.clopper_pearson(94, 100) == pytest.approx((0.874, 0.978), abs=1e-3)
    assert stats.wilson(20, 20)[1] == pytest.approx(1.0)
    assert stats.wilson(27, 31) == pytest.approx((0.711, 0.949), abs=1e-3)
    assert stats.clopper_pearson(27, 31) == pytest.approx((0.702, 0.964), abs=1e-3)
    with pytest.raises(ValueError, match="successes"):
        stats.wilson(21, 20)


def test_power_and_sample_size():
    assert stats.power_two_proportions(0.87, 0.63, 32) == pytest.approx(0.60, abs=0.01)
    assert stats.power_two_proportions(0.93, 0.70, 32) == pytest.approx(0.67, abs=0.01)
    assert stats.power_two_proportions(0.95, 0.80, 32) == pytest.approx(0.44, abs=0.01)
    assert 48 <= stats.n_for_power(0.87, 0.63) <= 50  # reference: 48-50
    assert 102 <= stats.n_for_power(0.93, 0.80) <= 108  # reference: about 102-107 by method
    assert stats.n_for_power(0.5, 0.5) == float("inf")


def test_eq_5_1():
    shares = {"or": 0.88, "in_hospital": 0.08, "out_of_hospital": 0.04}
    fps = {"or": 0.95, "in_hospital": 0.85, "out_of_hospital": 0.65}
    assert stats.weighted_fps(shares, fps) == pytest.approx(0.930, abs=5e-4)
    with pytest.raises(ValueError, match="sum to 1"):
        stats.weighted_fps({"or": 0.5, "ih": 0.2}, {"or": 0.9, "ih": 0.9})


def test_apnoea_and_exceedance():
    assert stats.safe_apnoea_s(25.0) == pytest.approx(595.0)
    assert stats.safe_apnoea_s(50.0) == pytest.approx(196.0)
    assert stats.exceedance([10, 200, 300], 180.0) == pytest.approx(2 / 3)
    assert stats.exceedance([100, 100], [50, 150]) == pytest.approx(0.5)


def test_mcnemar_and_logistic_odds_ratios():
    device = np.array([1] * 10 + [0] * 2, bool)
    traditional = np.array([0] * 8 + [1] * 4, bool)
    assert stats.mcnemar_p(device, traditional) < 0.2
    rng = np.random.default_rng(0)
    x = rng.integers(0, 2, 4000)
    p = 1 / (1 + np.exp(-(0.5 + np.log(3.0) * x)))
    frame = pd.DataFrame({"x": x, "y": rng.random(4000) < p})
    fit = stats.logistic_odds_ratios(frame, "y", ["x"])
    assert fit["method"] == "logit"
    assert fit["x"][1] < 3.0 < fit["x"][2]
    separated = pd.DataFrame({"x": [0] * 10 + [1] * 10, "y": [0] * 10 + [1] * 10})
    fit = stats.logistic_odds_ratios(separated, "y", ["x"])
    assert fit["method"].startswith("ridge")
    assert fit["x"][0] > 1.0


def test_anchors_hold_the_eq_5_1_shares():
    a = stats.load_anchors()
    assert sum(a["weights"].values()) == pytest.approx(1.0)
    assert set(a["target_first_pass"]) == set(a["weights"])
