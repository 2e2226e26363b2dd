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
