"""Simulated arm episodes, generated in parallel and cached on disk.

A job names an arm (its full parameters), the marker set, an excitation
kind with its options, and a seed; its key is a hash of all of them, so a
changed parameter means a new episode. Finished episodes are written
atomically, one file each: an interrupted run keeps them and the next run
starts from the missing ones. The cache lives in ``$SOFTROBOTS_CACHE`` or,
by default, ``results/.cache/arm-episodes``.
"""

import dataclasses as dc
import hashlib
import json
import os
from pathlib import Path

import numpy as np

from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.training import circle_episode, gaussian_episode, step_episode
from studies.parallel import process_map

# Bump when the simulation changes in a way the parameters do not show.
SIMULATION_VERSION = 2
KINDS = {"steps": step_episode, "gaussian": gaussian_episode, "circle": circle_episode}
EPISODE_ARRAYS = ("time", "inputs", "markers", "tip", "tip_velocity", "pressures", "settled",
                  "step")


@dc.dataclass
class EpisodeJob:
    """One episode to simulate.

    Attributes:
        arm: the arm's parameters.
        markers: the marker set.
        kind: ``steps``, ``gaussian`` or ``circle`` (plants.arm.training).
        seed: seeds inputs and noise.
        options: keyword arguments of the kind's function.
    """

    arm: ArmParams
    markers: MarkerParams
    kind: str
    seed: int
    options: dict

    def key(self) -> str:
        text = json.dumps(dict(arm=dc.asdict(self.arm), markers=dc.asdict(self.markers),
                               kind=self.kind, seed=self.seed, options=self.options,
                               version=SIMULATION_VERSION), sort_keys=True, default=list)
        return hashlib.sha256(text.encode()).hexdigest()[:20]


def cache_dir() -> Path:
    return Path(os.environ.get("SOFTROBOTS_CACHE", Path("results") / ".cache")) / "arm-episodes"


def _simulate(job: EpisodeJob, path: Path) -> Path:
    if job.kind not in KINDS:
        raise ValueError(f"kind must be one of {tuple(KINDS)}, got {job.kind!r}")
    record = KINDS[job.kind](job.arm, job.markers, job.seed, **job.options)
    scratch = path.with_name(path.stem + f".{os.getpid()}.tmp.npz")
    np.savez_compressed(scratch, **{k: np.asarray(record[k]) for k in EPISODE_ARRAYS})
    os.replace(scratch, path)
    return path


def _simulate_job(job_and_path) -> Path:
    return _simulate(*job_and_path)


def load(path: Path) -> dict:
    with np.load(path) as data:
        return {k: data[k] for k in data.files}


def episodes(jobs, workers: int | None = None, desc: str = "arm episodes") -> list[dict]:
    """The records of ``jobs`` (in order), simulating the ones not in the cache."""
    jobs = list(jobs)
    for job in jobs:
        if job.kind not in KINDS:
            raise ValueError(f"kind must be one of {tuple(KINDS)}, got {job.kind!r}")
    folder = cache_dir()
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{job.arm.name}-{job.kind}-{job.key()}.npz" for job in jobs]
    missing = [(j, p) for j, p in zip(jobs, paths) if not p.exists()]
    missing = list({str(p): (j, p) for j, p in missing}.values())
    if missing:
        process_map(_simulate_job, missing, desc, "episode", workers)
    return [load(p) for p in paths]
