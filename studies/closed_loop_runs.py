"""Closed-loop runs of the arm with a Koopman-LQR design, in parallel worker processes."""

import dataclasses as dc

import numpy as np

from controllers.arm_loop import ClosedLoopSimulation
from plants.arm.simulation import ArmSimulationError
from studies.parallel import process_map


@dc.dataclass
class LoopRun:
    """One closed-loop run.

    Attributes:
        arm, markers: the plant and its sensor.
        design: the controller's KoopmanLqrDesign.
        reference: (T, 3) tip reference at the controller's rate.
        tip_force: optional (T, 3) external tip force.
        seed: the marker noise seed.
        label: for results and messages.
    """

    arm: object
    markers: object
    design: object
    reference: np.ndarray
    tip_force: np.ndarray | None = None
    seed: int = 0
    label: str = ""


def _run(job: LoopRun) -> dict:
    sim = ClosedLoopSimulation(job.arm, job.markers, job.design, job.seed)
    try:
        record = sim.run(job.reference, job.tip_force)
        record["diverged"] = ""
    except ArmSimulationError as err:
        record = {"diverged": str(err)}
    record["clipped"] = sim.clipped_count()
    return record


def run_all(jobs, workers: int | None = None, desc: str = "closed loop") -> list[dict]:
    """Records of ``jobs`` in order; a diverged run has ``diverged`` set to the error."""
    return process_map(_run, jobs, desc, "run", workers)
