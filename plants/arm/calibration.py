"""Steady poses of an arm, and the fit of its muscle force factor to a stated curvature."""

import dataclasses as dc

import numpy as np

from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation


def curvature_deg(sim: ArmSimulation) -> float:
    """Total bending (deg): the sum of the angles between successive segment axes.

    Twist about the body axis is not counted; the mount's axis hangs along -z.
    """
    axes = [np.array([0.0, 0.0, 1.0])]
    for body in sim.station.arm.segments:
        X = sim.plant.EvalBodyPoseInWorld(sim.plant_context, body)
        axes.append(X.rotation().matrix()[:, 2])
    axes = np.array(axes)
    cosines = np.clip(np.sum(axes[1:] * axes[:-1], axis=1), -1.0, 1.0)
    return float(np.degrees(np.arccos(cosines)).sum())


def steady_pose(arm: ArmParams, duty, settle_s: float = 4.0, rate_hz: float = 60.0) -> dict:
    """Holds ``duty`` for ``settle_s`` and returns the bend, tip and backbone at the end."""
    sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
    steps = int(round(settle_s * rate_hz))
    record = sim.run(np.tile(np.asarray(duty, dtype=float), (steps, 1)), rate_hz)
    return dict(bend_deg=curvature_deg(sim), tip=record["tip"][-1],
                backbone=record["markers"][-1].reshape(-1, 3), record=record)


def full_actuation(arm: ArmParams, muscle: int = 0) -> np.ndarray:
    """Duty cycles with ``muscle`` at the top of the range and the rest at the floor."""
    low, high = arm.duty_range
    duty = np.full(len(arm.muscles), low)
    duty[muscle] = high
    return duty


def fit_force_factor(arm: ArmParams, target_deg: float, low: float, high: float,
                     iterations: int = 10, settle_s: float = 4.0) -> tuple[float, float]:
    """Bisection on the muscle force factor for a steady bend of ``target_deg``.

    The bend grows with the force factor, so bisection on it converges.

    Returns:
        (force factor, bend in deg it gives).
    """
    def bend(factor):
        return steady_pose(dc.replace(arm, muscle_force_factor=factor), full_actuation(arm),
                           settle_s)["bend_deg"]

    if not bend(low) < target_deg < bend(high):
        raise ValueError(f"target_deg {target_deg} is not bracketed by force factors "
                         f"[{low}, {high}]")
    for _ in range(iterations):
        mid = 0.5 * (low + high)
        if bend(mid) < target_deg:
            low = mid
        else:
            high = mid
    factor = 0.5 * (low + high)
    return factor, bend(factor)
