import numpy as np
import pytest

from controllers.arm_tasks.catch import intercept
from controllers.arm_tasks.pendulum_fit import predict_pendulum


def test_pendulum_prediction_keeps_the_string_and_its_period():
    length, angle = 0.6, np.radians(12)
    start = length * np.array([np.sin(angle), 0.0, -np.cos(angle)])
    times, path = predict_pendulum([0, 0, 0], start, [0, 0, 0], 3.0, 1 / 240)
    np.testing.assert_allclose(np.linalg.norm(path, axis=1), length, atol=1e-12)
    crossings = times[1:][np.diff(np.sign(path[:, 0])) != 0]
    # Small-amplitude period with its first finite-amplitude correction.
    expected = 2 * np.pi * np.sqrt(length / 9.81) * (1 + angle**2 / 16)
    assert 2 * np.mean(np.diff(crossings)) == pytest.approx(expected, rel=2e-3)
    with pytest.raises(ValueError, match="pivot"):
        predict_pendulum([0, 0, 0], [0, 0, 0], [0, 0, 0], 1.0, 0.01)


def test_intercept_is_the_first_reachable_point_after_the_lead():
    times = np.array([0.0, 0.1, 0.2, 0.3, 0.4])
    flat = lambda r: np.full_like(r, -0.4)  # noqa: E731
    path = np.array([[0.1, 0, -0.4], [0.1, 0, -0.4], [0.5, 0, -0.4], [0.1, 0, -0.3],
                     [0.15, 0, -0.405]])
    # Too early, too far out, too high, then reachable.
    t, point = intercept(times, path, flat, 0.2, 0.01, earliest=0.15)
    assert t == 0.4 and np.allclose(point, [0.15, 0, -0.405])
    assert intercept(times, path, flat, 0.05, 0.01, earliest=0.0) is None


def test_random_swings_reach_their_lowest_point_on_the_bowl():
    from controllers.arm_tasks.catch import SwingSpread, random_swing

    flat = lambda r: np.full_like(np.asarray(r, float), -0.4)  # noqa: E731
    spread = SwingSpread(catch_radius_m=0.12, swing_deg=(20.0, 20.0), pivot_noise_mm=0.0)
    for direction, axis in ((1, 1), (2, 0)):
        pivot, start, velocity = random_swing(np.random.default_rng(3), flat, 0.6, spread,
                                              direction)
        np.testing.assert_allclose(pivot, [0.12, 0.0, 0.2])
        assert np.linalg.norm(start - pivot) == pytest.approx(0.6)
        assert velocity @ (start - pivot) == pytest.approx(0.0, abs=1e-12)
        other = 1 - axis
        assert start[other] == pytest.approx(pivot[other]) and velocity[other] == 0.0
        # Energy of the 20 deg swing: the speed at the start fixes the height reached.
        g, length = 9.81, 0.6
        height = start[2] - (pivot[2] - length) + velocity @ velocity / (2 * g)
        assert height == pytest.approx(length * (1 - np.cos(np.radians(20.0))), rel=0.05)
    with pytest.raises(ValueError, match="direction"):
        random_swing(np.random.default_rng(0), flat, 0.6, spread, 3)


def test_catch_summary_counts_successes_and_reasons():
    from controllers.arm_tasks.catch import CatchResult, summarize_catches

    results = [CatchResult("a", True, "", capture_time=1.0, tip_speed=0.2),
               CatchResult("b", True, "", capture_time=2.0, tip_speed=0.4),
               CatchResult("c", False, "the tip missed the ball"),
               CatchResult("d", False, "the tip missed the ball")]
    s = summarize_catches(results)
    assert (s.trials, s.success_rate) == (4, 0.5)
    assert (s.capture_time_median_s, s.tip_speed_median_mps) == (1.5, pytest.approx(0.3))
    assert s.failures == ["the tip missed the ball"]
    none = summarize_catches(results[2:])
    assert none.success_rate == 0.0 and none.capture_time_median_s is None
