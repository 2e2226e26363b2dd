"""Catching a swinging ball: predict the pendulum, pick an intercept point the tip can reach.

The ball hangs on a string of known pivot. From one measured state the
prediction integrates the spherical pendulum (a taut string of the measured
length, RK4), and the intercept is the first predicted point, no sooner than
a lead time the arm needs to get there, that lies on the arm's reachable
surface: within ``max_radius`` of the axis and within ``tolerance`` of the
bowl height z(r) the tip reaches at that radius.
"""

import numpy as np

GRAVITY = np.array([0.0, 0.0, -9.81])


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


def intercept(times, positions, bowl, max_radius: float, tolerance: float, earliest: float):
    """(time, point) of the first predicted point on the reachable surface, or None."""
    radius = np.hypot(positions[:, 0], positions[:, 1])
    ok = ((times >= earliest) & (radius <= max_radius)
          & (np.abs(positions[:, 2] - bowl(radius)) <= tolerance))
    if not ok.any():
        return None
    i = int(np.argmax(ok))
    return float(times[i]), positions[i].copy()
