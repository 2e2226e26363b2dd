"""Steady poses of an arm, and the fit of its muscle force factor to a stated curvature.

The fit is also a command, for a new arm in an arms file::

    python -m plants.arm.calibration ARMS_FILE ARM --curvature-deg 110

prints the force factor to write into the arm's ``muscle_force_factor``; bad
input prints one line and exits 2.
"""

import argparse
import dataclasses as dc
import sys

import numpy as np

from plants.arm.params import ArmParams, load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation
from plants.common.validation import require_positive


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

    if not 0 < low < high:
        raise ValueError(f"force factor bracket must satisfy 0 < low < high, got [{low}, {high}]")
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


EXIT_BAD_INPUT = 2


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise ValueError(message)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m plants.arm.calibration",
                     description="Fit an arm's muscle force factor to a stated curvature: one "
                                 "muscle at the top of the duty range, the others at the floor.")
    parser.add_argument("arms_file", help="YAML arms file (name: ArmParams entries)")
    parser.add_argument("arm", help="name of the arm in the file")
    parser.add_argument("--curvature-deg", type=float, required=True,
                        help="the steady total bending to reach (deg)")
    parser.add_argument("--low", type=float, default=0.05, help="lowest force factor tried")
    parser.add_argument("--high", type=float, default=2.0, help="highest force factor tried")
    parser.add_argument("--iterations", type=int, default=10, help="bisection steps")
    parser.add_argument("--settle-s", type=float, default=4.0,
                        help="how long each steady pose is held (s)")
    return parser


def main(argv=None) -> int:
    """Prints ``muscle_force_factor: F`` and the bend it gives; exit 2 on bad input."""
    try:
        args = _parser().parse_args(argv)
        require_positive("--curvature-deg", args.curvature_deg)
        require_positive("--settle-s", args.settle_s)
        if args.iterations < 1:
            raise ValueError(f"--iterations must be >= 1, got {args.iterations}")
        arm = load_arm(args.arm, args.arms_file)
        factor, bend = fit_force_factor(arm, args.curvature_deg, args.low, args.high,
                                        args.iterations, args.settle_s)
    except ValueError as err:
        print(f"{_parser().prog}: {' '.join(str(err).split())}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"muscle_force_factor: {factor:.4g}  # {args.arm}: {bend:.1f} deg "
          f"(target {args.curvature_deg:g} deg)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
