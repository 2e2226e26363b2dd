"""Checks of the sweep engine: a SIGKILL and a resume lose nothing, workers change nothing.

``kill_and_resume`` runs ``python -m airway.sweep`` in a child process, kills
it (SIGKILL, its whole process group) once a few shards are on disk, resumes
the sweep in the same folder and compares the table with an uninterrupted run
on one worker and a run on two. ``worker_speedup`` times a Drake sweep on one
worker and on two.
"""

import dataclasses as dc
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

from airway.sweep import RESULT_DIR, load_results, parse_sweep, run_sweep
from plants.common.validation import require_positive

# Columns that may differ between identical runs (wall-clock time).
TIMING_COLUMNS = ["wall_s"]


def resume_spec(attempts: int, seed: int, batch_size: int = 20) -> dict:
    """The surrogate sweep of the kill-and-resume check, as plain data.

    Design 2 over provider x condition (four cells), ``attempts // 4`` attempts
    per cell, in batches of ``batch_size`` so that a kill lands between shards.
    """
    return dict(name="resume_check", fidelity="fast", attempts_per_cell=attempts // 4,
                batch_size=batch_size, seed=seed, base={"design": "design2"},
                factors={"provider": ["expert", "novice"], "condition": ["clean", "soiled"]})


@dc.dataclass
class ResumeCheck:
    """What a kill and a resume did to a sweep.

    Attributes:
        attempts: attempts of the sweep.
        on_disk_at_kill: attempts stored when the child was killed.
        lost: attempts of the uninterrupted table missing after the resume.
        duplicates: attempts stored twice over the kill and the resume.
        resumed_identical: the resumed table equals the uninterrupted one (timings aside).
        workers_identical: two workers give the one-worker table (timings aside).
    """

    attempts: int
    on_disk_at_kill: int
    lost: int
    duplicates: int
    resumed_identical: bool
    workers_identical: bool


def kill_and_resume(spec: dict, work: Path, kill_after_shards: int = 3,
                    timeout_s: float = 300.0) -> ResumeCheck:
    """Kills a sweep part way, resumes it, and compares it with uninterrupted runs.

    Args:
        spec: the sweep as plain data (``airway.sweep.parse_sweep``'s input).
        work: an empty scratch folder (the runs' folders go in it).
        kill_after_shards: shards on disk before the kill.
        timeout_s: longest wait for them (s); the child is killed then anyway.
    """
    require_positive("kill_after_shards", kill_after_shards)
    work = Path(work)
    sweep = parse_sweep(spec)
    path = work / "sweep.yaml"
    path.write_text(yaml.safe_dump(spec))
    killed = work / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "airway.sweep", str(path), "--out",
                             str(killed), "--workers", "1"], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + timeout_s
    shards = killed / RESULT_DIR
    while time.time() < deadline and proc.poll() is None and (
            not shards.exists() or len(list(shards.glob("part-*"))) < kill_after_shards):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = len(load_results(killed))
    resumed = run_sweep(sweep, killed, workers=1, progress=False)
    whole = run_sweep(sweep, work / "whole", workers=1, progress=False)
    two = run_sweep(sweep, work / "two", workers=2, progress=False)
    raw = pd.concat([pd.read_parquet(s) for s in shards.glob("part-*.parquet")])
    return ResumeCheck(
        attempts=len(whole), on_disk_at_kill=before,
        lost=len(set(whole["id"]) - set(resumed["id"])),
        duplicates=int(raw["id"].duplicated().sum()),
        resumed_identical=bool(resumed.drop(columns=TIMING_COLUMNS).equals(
            whole.drop(columns=TIMING_COLUMNS))),
        workers_identical=bool(two.drop(columns=TIMING_COLUMNS).equals(
            whole.drop(columns=TIMING_COLUMNS))))


def worker_speedup(attempts: int, seed: int, work: Path, timer) -> dict[int, float]:
    """Wall time (s) of a design-2 Drake sweep of ``attempts`` on one and on two workers.

    Args:
        attempts: Drake attempts (one per batch).
        seed: the sweeps' seed.
        work: scratch folder for the two runs.
        timer: ``timer(fn) -> seconds`` (e.g. a best-of-n timer).

    Returns:
        {1: seconds, 2: seconds}, cluster start included.
    """
    timings = {}
    for workers in (1, 2):
        spec = parse_sweep(dict(name=f"speed_{workers}", fidelity="drake",
                                attempts_per_cell=attempts, batch_size=1, seed=seed,
                                base={"design": "design2"}, factors={"provider": ["expert"]}))
        timings[workers] = timer(lambda spec=spec, n=workers: run_sweep(
            spec, Path(work) / f"speed_{n}", workers=n, progress=False))
    return timings
