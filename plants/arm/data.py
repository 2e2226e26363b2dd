"""The arms' training data: simulated episodes, generated in parallel and cached on disk.

A job names an arm (its full parameters), the marker set, an excitation
kind with its options, and a seed; its key is a hash of all of them, so a
changed parameter means a new episode. Finished episodes are written
atomically, one file each: an interrupted run keeps them and the next run
starts from the missing ones. The cache lives in ``$SOFTROBOTS_CACHE`` or,
by default, ``results/.cache``, in its folder ``arm-episodes``.

``training_episodes`` is the short way in: the held random steps of
``plants.arm.excitation.StepTraining`` (Sec. 4.3.5), one episode per seed.
"""

import dataclasses as dc
import hashlib
import json
import os
from pathlib import Path

import numpy as np

from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.training import circle_episode, gaussian_episode, step_episode
from plants.common.parallel import process_map

# Bump when the simulation changes in a way the parameters do not show.
SIMULATION_VERSION = 3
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
        """The cache key: a hash of every field and ``SIMULATION_VERSION``."""
        text = json.dumps(dict(arm=dc.asdict(self.arm), markers=dc.asdict(self.markers),
                               kind=self.kind, seed=self.seed, options=self.options,
                               version=SIMULATION_VERSION), sort_keys=True, default=list)
        return hashlib.sha256(text.encode()).hexdigest()[:20]


def cache_dir(cache: Path | str | None = None) -> Path:
    """The episode folder under ``cache``, else ``$SOFTROBOTS_CACHE``, else ``results/.cache``."""
    root = cache if cache is not None else os.environ.get("SOFTROBOTS_CACHE",
                                                          Path("results") / ".cache")
    return Path(root) / "arm-episodes"


def _simulate(job_and_path) -> Path:
    job, path = job_and_path
    record = KINDS[job.kind](job.arm, job.markers, job.seed, **job.options)
    scratch = path.with_name(path.stem + f".{os.getpid()}.tmp.npz")
    np.savez_compressed(scratch, **{k: np.asarray(record[k]) for k in EPISODE_ARRAYS})
    os.replace(scratch, path)
    return path


def _load(path: Path) -> dict:
    with np.load(path) as data:
        return {k: data[k] for k in data.files}


def episodes(jobs, workers: int | None = None, desc: str = "arm episodes",
             cache: Path | str | None = None) -> list[dict]:
    """The records of ``jobs`` (in order), simulating the ones not in the cache.

    Args:
        jobs: EpisodeJobs.
        workers: worker processes (default: one per core, at most one per job).
        desc: the progress bar's label.
        cache: the cache's root folder (default: see ``cache_dir``).

    Returns:
        One dict of arrays per job, keyed by ``EPISODE_ARRAYS`` (see
        ``plants.arm.training``).
    """
    jobs = list(jobs)
    for job in jobs:
        if job.kind not in KINDS:
            raise ValueError(f"kind must be one of {tuple(KINDS)}, got {job.kind!r}")
    folder = cache_dir(cache)
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{job.arm.name}-{job.kind}-{job.key()}.npz" for job in jobs]
    missing = [(j, p) for j, p in zip(jobs, paths) if not p.exists()]
    missing = list({str(p): (j, p) for j, p in missing}.values())
    if missing:
        process_map(_simulate, missing, desc, "episode", workers)
    return [_load(p) for p in paths]


def training_episodes(arm: ArmParams, markers: MarkerParams, training: StepTraining, seeds,
                      rate_hz: float = 60.0, *, cache: Path | str | None = None,
                      workers: int | None = None) -> list[dict]:
    """Step-training records of ``arm``, one per seed, from the cache or simulated.

    Args:
        arm: the arm.
        markers: its marker set.
        training: the held steps.
        seeds: one seed per episode (an int is one episode).
        rate_hz: the input and sampling rate.
        cache: the cache's root folder (default: see ``cache_dir``).
        workers: worker processes for the missing episodes.
    """
    validate_step_training(training)
    seeds = [seeds] if np.isscalar(seeds) else list(seeds)
    if not seeds:
        raise ValueError("seeds must name at least one episode, got none")
    options = training.options(rate_hz)
    jobs = [EpisodeJob(arm, markers, "steps", int(s), options) for s in seeds]
    return episodes(jobs, workers, f"{arm.name} training data", cache)
