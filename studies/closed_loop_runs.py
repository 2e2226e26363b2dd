"""Closed-loop runs of the arm with a Koopman-LQR design, in parallel worker processes."""

import dataclasses as dc
import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np
from tqdm import tqdm

from controllers.arm_loop import ClosedLoopSimulation
from plants.arm.simulation import ArmSimulationError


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
    jobs = list(jobs)
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    bar = dict(total=len(jobs), desc=desc, unit="run", file=sys.stderr, leave=False, disable=None)
    if workers <= 1:
        return [_run(j) for j in tqdm(jobs, **bar)]
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        return list(tqdm(pool.map(_run, jobs), **bar))
