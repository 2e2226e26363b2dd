"""The catch's pendulum estimate from noisy ball positions, on a known pendulum."""

import numpy as np
import pytest

from controllers.arm_tasks.pendulum_fit import estimate_pendulum, pivot_from_lines, predict_pendulum

PIVOT = np.array([0.05, -0.10, 0.90])
LENGTH = 0.60
RATE_HZ = 60.0  # the marker camera's rate
CAPTURE_M = 0.03  # the tip magnet's capture radius (plants.arm.ball.BallParams)


def swing(seconds: float):
    """A known spherical swing: 25 deg out in x with a sideways push, from rest in x."""
    angle = np.deg2rad(25.0)
    start = PIVOT + LENGTH * np.array([np.sin(angle), 0.0, -np.cos(angle)])
    times, path = predict_pendulum(PIVOT, start, [0.0, 0.25, 0.0], seconds, 1 / (4 * RATE_HZ))
    return times[::4], path[::4]


def test_a_noise_free_swing_gives_back_its_pivot_and_state():
    times, path = swing(1.5)
    seen = slice(0, 30)  # half a second in view
    est = estimate_pendulum(times[seen], path[seen])
    assert np.linalg.norm(est.pivot - PIVOT) < 1e-3
    assert est.length == pytest.approx(LENGTH, abs=1e-3)
    assert np.linalg.norm(est.position - path[29]) < 1e-3
    assert est.residual_rms < 1e-4


def _prediction_errors(samples: int, trials: int = 5, noise_m: float = 0.002):
    """Errors (m) one second past ``samples`` noisy observations, and the fits' RMS residuals."""
    times, path = swing(3.0)
    rng = np.random.default_rng(3)
    errors, residuals = [], []
    for _ in range(trials):
        seen = path[:samples] + noise_m * rng.standard_normal((samples, 3))
        est = estimate_pendulum(times[:samples], seen)
        _, ahead = predict_pendulum(est.pivot, est.position, est.velocity, 1.0,
                                    1 / (4 * RATE_HZ))
        errors.append(np.linalg.norm(ahead[-1] - path[samples - 1 + int(RATE_HZ)]))
        residuals.append(est.residual_rms)
    return np.array(errors), np.array(residuals)


def test_with_camera_noise_the_prediction_lands_within_the_magnets_reach():
    # Three quarters of a second in view at 60 Hz, 2 mm per coordinate (a marker camera).
    errors, residuals = _prediction_errors(45)
    # Half the capture radius leaves the other half for the arm's tracking error.
    assert errors.max() < CAPTURE_M / 2, errors
    # The fit leaves the noise, no more: RMS distance sqrt(3) x 2 mm.
    np.testing.assert_allclose(residuals, 0.002 * np.sqrt(3), rtol=0.3)


def test_a_shorter_window_predicts_worse():
    # Half a second, a third of the swing's period, pins the length down less well.
    short, _ = _prediction_errors(30)
    long, _ = _prediction_errors(45)
    assert short.max() > CAPTURE_M / 2 > 2 * long.max(), (short, long)


def test_a_ball_moving_straight_defines_no_pivot():
    t = np.arange(20) / RATE_HZ
    falling = np.stack([0.1 * t, 0 * t, 0.5 - 0.5 * 9.81 * t**2], axis=1)
    with pytest.raises(ValueError, match="slack"):
        estimate_pendulum(t, falling)
    straight = np.stack([0.1 * t, 0.05 * t, 0.5 + 0 * t], axis=1)  # held on a straight line
    with pytest.raises(ValueError, match="parallel"):
        estimate_pendulum(t, straight)
    with pytest.raises(ValueError, match="equal steps"):
        estimate_pendulum(np.r_[t[:-1], t[-1] + 0.5], falling)
    with pytest.raises(ValueError, match="at least"):
        estimate_pendulum(t[:5], falling[:5])


def test_lines_through_one_point_meet_there():
    rng = np.random.default_rng(0)
    directions = rng.standard_normal((6, 3))
    points = PIVOT + directions * rng.uniform(0.2, 1.0, (6, 1))
    np.testing.assert_allclose(pivot_from_lines(points, directions), PIVOT, atol=1e-12)


def _catch_window_errors(noise_m: float, samples: int = 18, trials: int = 4):
    """Errors (m) 0.6 s past the first ``samples`` in view of a swing let go out of view,
    and the pivot errors (m): the window run_catch sees (catch_throw.yaml: 0.3 s at 60 Hz
    within 0.3 m of the axis)."""
    pivot = np.array([0.1, 0.0, 0.2])
    angle = np.radians(37.0)
    start = pivot + LENGTH * np.array([0.0, np.sin(angle), -np.cos(angle)])
    times, path = predict_pendulum(pivot, start, [0.0, 0.0, 0.0], 3.0, 1 / (4 * RATE_HZ))
    times, path = times[::4], path[::4]
    first = int(np.argmax(np.hypot(path[:, 0], path[:, 1]) <= 0.3))
    assert first > 0                      # let go out of view
    seen = slice(first, first + samples)
    rng = np.random.default_rng(3)
    errors, pivots = [], []
    for _ in range(trials):
        noise = noise_m * rng.standard_normal((samples, 3))
        est = estimate_pendulum(times[seen], path[seen] + noise)
        _, ahead = predict_pendulum(est.pivot, est.position, est.velocity, 0.6, 1 / (4 * RATE_HZ))
        errors.append(np.linalg.norm(ahead[-1] - path[first + samples - 1 + int(0.6 * RATE_HZ)]))
        pivots.append(np.linalg.norm(est.pivot - pivot))
    return np.array(errors), np.array(pivots)


def test_the_catchs_window_predicts_within_the_magnets_reach():
    # 0.3 s through the bottom of the swing with 0.5 mm tracking noise: the ball 0.6 s on
    # (about when the intercept comes) is predicted within the capture radius.
    errors, pivots = _catch_window_errors(0.0005)
    assert errors.max() < CAPTURE_M, errors
    assert np.median(pivots) < 0.006, pivots
    # With a marker camera's 2 mm the same window predicts several times worse.
    noisy, _ = _catch_window_errors(0.002)
    assert np.median(noisy) > 2.5 * np.median(errors), (noisy, errors)
