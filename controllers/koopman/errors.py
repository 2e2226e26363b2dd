"""The dissertation's two prediction error measures.

Sec. 4.2.6 (early work): each one-step error relative to the step the arm
actually took,

    e_i = ||x+_pred - x+_act|| / ||x+_act - x_i||,   e_RMS = sqrt(mean e_i^2);

App. A (eqs. A.1-A.2): relative to the arm length L, in percent,

    e_i = ||x+_pred - x+_act|| / L,                  e_RMS = 100 sqrt(mean e_i^2).

The first blows up when the arm barely moves (noise sets the step), so it
is only meaningful on data that keeps moving.
"""

import numpy as np


def step_normalized_rms(predicted, actual, previous, floor: float = 0.0) -> float:
    """e_RMS of Sec. 4.2.6; steps shorter than ``floor`` (m) are left out."""
    predicted, actual, previous = (np.asarray(a, dtype=float) for a in (predicted, actual,
                                                                         previous))
    step = np.linalg.norm(actual - previous, axis=1)
    keep = step > floor
    if not keep.any():
        raise ValueError(f"no sample moved more than floor = {floor} m")
    e = np.linalg.norm(predicted - actual, axis=1)[keep] / step[keep]
    return float(np.sqrt(np.mean(e**2)))


def length_normalized_rms_pct(predicted, actual, length: float) -> float:
    """e_RMS of eqs. A.1-A.2, in percent of the arm length ``length`` (m)."""
    if not length > 0:
        raise ValueError(f"length must be > 0, got {length!r}")
    e = np.linalg.norm(np.asarray(predicted, float) - np.asarray(actual, float), axis=1) / length
    return float(100.0 * np.sqrt(np.mean(e**2)))
