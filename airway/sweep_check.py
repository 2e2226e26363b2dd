"""Checks of the sweep engine: a SIGKILL and a resume lose nothing, workers change nothing.

``kill_and_resume`` runs ``python -m airway.sweep`` in a child process, kills
it (SIGKILL, its whole process group) once a few shards are on disk, resumes
the sweep in the same folder and compares the table with an uninterrupted run
on one worker and a run on two (the speed-up is measured in the ``bench``
study). ``ExternalCluster`` starts a scheduler and workers from
the shell, as a user's cluster would be, for the ``--scheduler`` path.
"""

import contextlib
import dataclasses as dc
import json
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


def wait_for_shards(out_dir: Path, count: int, proc: subprocess.Popen,
                    timeout_s: float) -> None:
    """Waits until ``count`` shards are in ``out_dir``, ``proc`` ends or ``timeout_s`` passes."""
    deadline = time.time() + timeout_s
    shards = Path(out_dir) / RESULT_DIR
    while time.time() < deadline and proc.poll() is None and (
            not shards.exists() or len(list(shards.glob("part-*"))) < count):
        time.sleep(0.05)


def sweep_command(path: Path, out_dir: Path, scheduler: str | None = None) -> list[str]:
    """``python -m airway.sweep`` on ``path`` into ``out_dir`` (one local worker by default)."""
    where = ["--scheduler", scheduler] if scheduler else ["--workers", "1"]
    return [sys.executable, "-m", "airway.sweep", str(path), "--out", str(out_dir), *where]


class ExternalCluster:
    """A Dask scheduler and workers started from the shell on loopback, as a user would.

    ``dask scheduler --scheduler-file F`` and ``dask worker --scheduler-file F
    --nthreads 1 --nworkers N`` in their own process groups; each worker runs
    under a nanny, which restarts it if it dies. The processes import the
    package from ``package_root`` (put first on their ``PYTHONPATH``).

    Args:
        work: scratch folder for the scheduler file and the logs.
        workers: worker processes.
        package_root: the folder that holds ``airway`` and ``plants``.
        timeout_s: longest wait for the scheduler and all workers.
    """

    def __init__(self, work: Path, workers: int = 2, package_root: Path | None = None,
                 timeout_s: float = 60.0):
        require_positive("workers", workers)
        self.work = Path(work)
        self.workers = int(workers)
        self.root = Path(package_root or Path(__file__).resolve().parents[1])
        self.timeout_s = timeout_s
        self.address = ""
        self._procs: list[subprocess.Popen] = []

    def _start(self, args: list[str], log: str) -> subprocess.Popen:
        env = dict(os.environ, OMP_NUM_THREADS="1",
                   PYTHONPATH=os.pathsep.join(filter(None, [str(self.root),
                                                            os.environ.get("PYTHONPATH")])))
        dask = [sys.executable, "-m", "distributed.cli.dask_" + args[0], *args[1:]]
        out = open(self.work / log, "w")
        proc = subprocess.Popen(dask, cwd=self.work, env=env, stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)
        out.close()
        self._procs.append(proc)
        return proc

    def __enter__(self) -> "ExternalCluster":
        from dask.distributed import Client

        self.work.mkdir(parents=True, exist_ok=True)
        file = self.work / "scheduler.json"
        file.unlink(missing_ok=True)
        self._start(["scheduler", "--scheduler-file", str(file), "--host", "127.0.0.1",
                     "--port", "0", "--no-dashboard"], "scheduler.log")
        deadline = time.time() + self.timeout_s
        while not file.exists() and time.time() < deadline:
            time.sleep(0.1)
        if not file.exists():
            self.__exit__()
            raise RuntimeError(f"the dask scheduler did not start in {self.timeout_s:g} s; "
                               f"see {self.work / 'scheduler.log'}")
        time.sleep(0.2)  # the file may be written in pieces
        self.address = json.loads(file.read_text())["address"]
        self._start(["worker", "--scheduler-file", str(file), "--nthreads", "1",
                     "--nworkers", str(self.workers), "--no-dashboard"], "worker.log")
        with Client(self.address, timeout=self.timeout_s) as client:
            client.wait_for_workers(self.workers, timeout=self.timeout_s)
        return self

    def worker_pids(self) -> dict[str, int]:
        """{worker address: process id} of the workers now connected."""
        from dask.distributed import Client

        with Client(self.address, timeout=self.timeout_s) as client:
            return client.run(os.getpid)

    def __exit__(self, *exc) -> None:
        for proc in reversed(self._procs):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in self._procs:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        self._procs.clear()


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
    shards = killed / RESULT_DIR
    proc = subprocess.Popen(sweep_command(path, killed), start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_for_shards(killed, kill_after_shards, proc, timeout_s)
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
