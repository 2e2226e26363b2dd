"""Training excitations: steps held until the tip settles, and the saturated-input count."""

import dataclasses as dc

import numpy as np
import pytest

from plants.arm.excitation import StepTraining, step_levels, validate_step_training
from plants.arm.muscles import valve_pressure
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.training import saturated_samples, step_episode

ROBOT1 = dc.replace(load_arm("robot1"), segment_count=6)


def test_settling_steps_end_when_the_tip_is_slow_and_fill_the_budget():
    speed, window, cap = 0.02, 12, 180
    e = step_episode(ROBOT1, MarkerParams(count=2), seed=3, steps=2, hold_s=3.0, rate_hz=60.0,
                     settle_s=0.2, co_contraction="complementary", hold="settle",
                     settle_speed_mps=speed)
    assert len(e["time"]) == 2 * cap  # the same minutes as fixed holds
    tip_speed = np.linalg.norm(e["tip_velocity"], axis=1)
    lengths = np.bincount(e["step"])
    assert np.all(lengths <= cap)
    # More steps than fixed holds fit: the arm settles before the cap.
    assert len(lengths) > 2 and e["settled"].any()
    for label, length in enumerate(lengths):
        mine = e["step"] == label
        settled = e["settled"][mine]
        if settled.any():
            # A settled step ends on a slow window of exactly settle_s.
            assert settled.sum() == window and settled[-window:].all()
            assert np.all(tip_speed[mine][-window:] < speed)
        elif label < len(lengths) - 1:
            # A step cut short without settling only happens at the cap.
            assert length == cap


def test_fixed_holds_are_unchanged_by_the_settle_options():
    fixed = StepTraining(steps=2, hold_s=0.5, settle_s=0.2)
    assert "hold" not in fixed.options(60.0)  # cached episodes keep their keys
    settle = dc.replace(fixed, hold="settle")
    assert settle.options(60.0)["hold"] == "settle"


@pytest.mark.parametrize("change, match", [
    (dict(hold="forever"), "training.hold"),
    (dict(settle_speed_mps=0.0), "training.settle_speed_mps"),
    (dict(hold="settle", settle_s=0.0), "training.settle_s"),
])
def test_bad_step_training(change, match):
    with pytest.raises(ValueError, match=match):
        validate_step_training(dc.replace(StepTraining(), **change))


def test_step_levels_keep_antagonists_complementary():
    levels = step_levels(np.random.default_rng(0), 4, 20, [0.3, 0.85], "complementary",
                         [[0, 1], [2, 3]])
    np.testing.assert_allclose(levels[:, 0] + levels[:, 1], 1.15)


def test_saturated_samples_on_a_linear_regulator():
    arm = dc.replace(ROBOT1, valve="pressure")
    low, high = arm.duty_range
    mid = (low + high) / 2
    inputs = np.array([[mid, mid, mid, mid], [low, mid, mid, mid], [mid, mid, mid, high],
                       [low + 0.01 * (high - low), mid, mid, mid]])
    # The ends of the range saturate; 1 % inside the low end is within the 2 % tolerance.
    np.testing.assert_array_equal(saturated_samples(inputs, arm), [False, True, True, True])
    assert not saturated_samples(inputs[3:], arm, tolerance=0.005).any()


def test_saturated_samples_on_the_flow_pair_follow_its_flat_ends():
    arm = dc.replace(ROBOT1, valve="flow_pair")
    duty = np.linspace(*arm.duty_range, 201)
    pressure = valve_pressure(duty, arm)
    span = pressure[-1] - pressure[0]
    flat = (pressure <= pressure[0] + 0.02 * span) | (pressure >= pressure[-1] - 0.02 * span)
    assert 0 < flat.mean() < 1
    got = saturated_samples(np.repeat(duty[:, None], 4, axis=1), arm)
    np.testing.assert_array_equal(got, flat)
    with pytest.raises(ValueError, match="tolerance"):
        saturated_samples(duty[:, None], arm, tolerance=0.6)


ROBOT2_ANGLES = [0.0, 120.0, 240.0]


def _pull(levels, angles_deg):
    """The sum of the muscles' unit pulls weighted by their levels, (steps, 2)."""
    a = np.radians(angles_deg)
    return levels @ np.stack([np.cos(a), np.sin(a)], axis=1)


def test_sector_steps_reach_the_corners_that_uniform_duty_cycles_miss():
    rng = np.random.default_rng(1)
    sector = step_levels(rng, 3, 4000, [0.0, 1.0], sector_angles_deg=ROBOT2_ANGLES)
    uniform = step_levels(np.random.default_rng(1), 3, 4000, [0.0, 1.0])

    def bent(levels):
        """Share of steps whose pull is at least 0.9 of one muscle at full duty: near a
        corner of the input cube (one muscle high, the others low), the most bent poses."""
        return np.mean(np.linalg.norm(_pull(levels, ROBOT2_ANGLES), axis=1) >= 0.9)

    assert bent(sector) > 3 * bent(uniform)
    # Above the shared floor at most two neighbours pull, never all three.
    assert np.all((sector - sector.min(axis=1, keepdims=True) > 0).sum(axis=1) <= 2)
    # The spread is uniform in [0, 1]; uniform duty cycles draw it with density 6 m (1 - m).
    spread = np.ptp(sector, axis=1)
    np.testing.assert_allclose(np.histogram(spread, bins=4, range=(0, 1))[0] / 4000, 0.25,
                               atol=0.03)
    # The direction is uniform: each muscle's third of the circle gets a third of the steps.
    pull = _pull(sector, ROBOT2_ANGLES)
    third = np.floor(np.mod(np.degrees(np.arctan2(pull[:, 1], pull[:, 0])) + 60, 360) / 120)
    np.testing.assert_allclose(np.bincount(third.astype(int)) / 4000, 1 / 3, atol=0.03)


def test_sector_steps_stay_in_the_duty_range_and_point_where_drawn():
    low, high = 0.3, 0.85
    levels = step_levels(np.random.default_rng(2), 4, 500, [low, high],
                         sector_angles_deg=[0.0, 90.0, 180.0, 270.0])
    assert levels.min() >= low - 1e-12 and levels.max() <= high + 1e-12
    # The spread of the duty cycles spans the range's whole width as the magnitude does.
    share = np.ptp(levels, axis=1) / (high - low)
    assert share.max() > 0.99 and share.min() < 0.01
    # Opposite muscles never pull above the floor together (the bend needs no antagonist).
    floor = levels.min(axis=1)
    np.testing.assert_allclose(np.minimum(levels[:, 0], levels[:, 2]), floor)
    np.testing.assert_allclose(np.minimum(levels[:, 1], levels[:, 3]), floor)


@pytest.mark.parametrize("kwargs, match", [
    (dict(muscles=3, sector_angles_deg=[0.0, 120.0]), "sector_angles_deg"),
    (dict(muscles=3, sector_angles_deg=[0.0, 90.0, 150.0]), "angles_deg"),
    (dict(muscles=3, sector_angles_deg=[0.0, 0.0, 180.0]), "angles_deg"),
    (dict(muscles=4, sector_angles_deg=[0.0, 90.0, 180.0, 270.0], co_contraction="complementary",
          pairs=[[0, 2], [1, 3]]), "co_contraction"),
])
def test_bad_sector_steps(kwargs, match):
    with pytest.raises(ValueError, match=match):
        step_levels(np.random.default_rng(0), steps=5, duty_range=[0.0, 1.0], **kwargs)


def test_sector_levels_are_a_training_option_and_the_default_keeps_its_key():
    assert "levels" not in StepTraining().options(60.0)
    assert StepTraining(levels="sector").options(60.0)["levels"] == "sector"
    validate_step_training(StepTraining(levels="sector"))
