"""The swinging ball's pendulum estimated from noisy position observations.

A catch cannot be given the string's pivot: it sees the ball only, with
noise, for a short window after it swings into view. ``estimate_pendulum``
recovers the pivot, the string's length and the ball's state at the last
observation in two steps:

1. Lines through the pivot. Local quadratic fits over a sliding window give
   each sample's smoothed position p_k and acceleration a_k. On a taut
   string a = g - lambda (p - c) with lambda > 0, so g - a_k points from the
   pivot c toward the ball: every sample defines a line p_k - s u_k,
   u_k = (g - a_k) / |g - a_k|, that passes through c. The pivot is the
   point nearest all of them in least squares,
   (sum_k (I - u_k u_k^T)) c = sum_k (I - u_k u_k^T) p_k,
   and the length the median of |p_k - c|.
2. The motion itself. Pivot, initial position and velocity are refined by
   nonlinear least squares of the observations against the spherical
   pendulum (``predict_pendulum``) started from them; the state at the last
   observation is read off the refined motion.

The fit needs a window in which the swing's direction changes (a ball at
rest, or moving along a straight line, defines no pivot): ``estimate_pendulum``
raises when the lines are too close to parallel. How long a window: for a
0.6 m string seen at 60 Hz with 2 mm noise, half a second (a third of a
period) leaves the length uncertain by up to 4 cm and a prediction one second
ahead off by up to 2 cm; three quarters of a second brings both under 1 cm
(tests/controllers/test_pendulum_fit.py). ``run_catch`` sees less: 0.3 s
through the bottom of the swing with 0.5 mm tracking noise, which predicts
the ball 0.6 s on within the magnet's 3 cm capture radius.

``predict_pendulum`` is the motion both the fit and the catch's prediction
integrate: a ball on a taut string, RK4, kept on the string's sphere.
"""

import dataclasses as dc

import numpy as np
from scipy.optimize import least_squares

GRAVITY = np.array([0.0, 0.0, -9.81])
_TAUT = 0.1  # a string pulling less than this (per unit mass, in g) is taken as slack
_SUBSTEPS = 2  # RK4 steps per observation interval: 8 ms at 60 Hz, 1/190 of a 0.6 m swing


def predict_pendulum(pivot, position, velocity, horizon_s: float, dt: float):
    """(times (K,), positions (K, 3)) of a ball on a taut string from ``pivot``."""
    pivot = np.asarray(pivot, float)
    r = np.asarray(position, float) - pivot
    v = np.asarray(velocity, float)
    length = np.linalg.norm(r)
    if length == 0:
        raise ValueError("the ball sits on the pivot")

    def accel(r, v):
        lam = (r @ GRAVITY + v @ v) / length**2
        return GRAVITY - lam * r

    steps = int(np.ceil(horizon_s / dt))
    out = np.empty((steps + 1, 3))
    out[0] = r
    for k in range(steps):
        k1v, k1r = accel(r, v), v
        k2v, k2r = accel(r + 0.5 * dt * k1r, v + 0.5 * dt * k1v), v + 0.5 * dt * k1v
        k3v, k3r = accel(r + 0.5 * dt * k2r, v + 0.5 * dt * k2v), v + 0.5 * dt * k2v
        k4v, k4r = accel(r + dt * k3r, v + dt * k3v), v + dt * k3v
        r = r + dt / 6 * (k1r + 2 * k2r + 2 * k3r + k4r)
        v = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        r *= length / np.linalg.norm(r)          # stay on the string
        v -= (v @ r) / length**2 * r
        out[k + 1] = r
    return np.arange(steps + 1) * dt, out + pivot


@dc.dataclass
class PendulumEstimate:
    """What ``estimate_pendulum`` found (SI units).

    Attributes:
        pivot: (3,) the string's pivot.
        length: the string's length.
        position, velocity: (3,) the ball's state at the last observation, on
            the fitted sphere.
        time: the last observation's time (s).
        residual_rms: RMS distance of the observations from the fitted motion (m).
    """

    pivot: np.ndarray
    length: float
    position: np.ndarray
    velocity: np.ndarray
    time: float
    residual_rms: float


def _check(times, positions, window: int):
    times = np.asarray(times, float)
    positions = np.asarray(positions, float)
    if times.ndim != 1 or positions.shape != (times.size, 3):
        raise ValueError(f"times must be (K,) and positions (K, 3), got {times.shape} and "
                         f"{positions.shape}")
    if window < 5 or window % 2 == 0:
        raise ValueError(f"window must be an odd number of samples >= 5, got {window!r}")
    if times.size < window + 2:
        raise ValueError(f"estimate_pendulum needs at least window + 2 = {window + 2} "
                         f"observations, got {times.size}")
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
        raise ValueError("times and positions must be finite")
    steps = np.diff(times)
    if np.any(steps <= 0) or np.ptp(steps) > 1e-6 * steps.mean():
        raise ValueError("times must increase in equal steps (one camera rate)")
    return times, positions, float(steps.mean())


def _smoothed(times, positions, window: int):
    """(positions, velocities, accelerations) at the window centres, from quadratic fits."""
    half = window // 2
    out = []
    for k in range(half, times.size - half):
        t = times[k - half:k + half + 1] - times[k]
        c2, c1, c0 = np.polyfit(t, positions[k - half:k + half + 1], 2)
        out.append((c0, c1, 2.0 * c2))
    p, v, a = (np.array(x) for x in zip(*out))
    return p, v, a, np.arange(half, times.size - half)


def pivot_from_lines(points, directions) -> np.ndarray:
    """The point nearest, in least squares, the lines ``points + s directions`` (N, 3 each).

    Raises ValueError when the lines are too close to parallel to meet.
    """
    u = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    projectors = np.eye(3)[None] - u[:, :, None] * u[:, None, :]
    lhs = projectors.sum(axis=0)
    rhs = np.einsum("kij,kj->i", projectors, points)
    singular = np.linalg.svd(lhs, compute_uv=False)
    if singular[-1] < 1e-6 * singular[0]:
        raise ValueError("the observed swing does not turn: its string lines are parallel, "
                         "so they define no pivot")
    return np.linalg.solve(lhs, rhs)


def _motion(params, dt: float, count: int) -> np.ndarray:
    """(count, 3) positions at the observation times of the pendulum ``params``."""
    pivot, start, velocity = params[:3], params[3:6], params[6:9]
    _, path = predict_pendulum(pivot, start, velocity, dt * (count - 1), dt / _SUBSTEPS)
    return path[::_SUBSTEPS][:count]


def estimate_pendulum(times, positions, window: int = 7,
                      gravity=GRAVITY) -> PendulumEstimate:
    """Pivot, length and last state of a ball on a taut string, from noisy positions.

    Args:
        times: (K,) observation times (s), in equal steps.
        positions: (K, 3) observed ball centres (m), world frame (z up).
        window: samples in each local quadratic fit (odd, >= 5).
        gravity: (3,) gravitational acceleration (m/s^2).
    """
    times, positions, dt = _check(times, positions, window)
    p, v, a, index = _smoothed(times, positions, window)
    pull = np.asarray(gravity, float)[None] - a  # along the string, pivot -> ball
    g = np.linalg.norm(gravity)
    if np.median(np.linalg.norm(pull, axis=1)) < _TAUT * g:
        raise ValueError(f"the ball moves with an acceleration within {_TAUT:g} g of gravity's: "
                         "the string is slack (a free flight), so it defines no pivot")
    pivot = pivot_from_lines(p, pull)
    length = float(np.median(np.linalg.norm(p - pivot, axis=1)))
    # The motion's start: the first smoothed sample, put back on the sphere and
    # moved to the first observation's time by its velocity.
    r0 = p[0] - pivot
    r0 *= length / np.linalg.norm(r0)
    v0 = v[0] - (v[0] @ r0) / length**2 * r0
    first = int(index[0])
    guess = np.concatenate([pivot, pivot + r0 - v0 * first * dt, v0])

    def residuals(params):
        return (_motion(params, dt, times.size) - positions).ravel()

    fit = least_squares(residuals, guess, x_scale="jac")
    pivot, start, velocity = fit.x[:3], fit.x[3:6], fit.x[6:9]
    # The last state: the motion one substep past the last observation, so that the
    # velocity there is a central difference.
    h = dt / _SUBSTEPS
    last = _SUBSTEPS * (times.size - 1)
    _, path = predict_pendulum(pivot, start, velocity, last * h + h, h)
    return PendulumEstimate(pivot=pivot, length=float(np.linalg.norm(start - pivot)),
                            position=path[last], velocity=(path[last + 1] - path[last - 1])
                            / (2 * h), time=float(times[-1]),
                            residual_rms=float(np.sqrt(np.mean(fit.fun**2) * 3)))
