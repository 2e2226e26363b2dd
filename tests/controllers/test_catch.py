import numpy as np
import pytest

from controllers.arm_tasks.catch import intercept, predict_pendulum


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
