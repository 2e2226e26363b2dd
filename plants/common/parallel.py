"""One way to run independent simulations in worker processes, with a progress bar.

Workers are spawned (a fresh interpreter each: safe beside Drake), as many
as there are cores or jobs; with one, the jobs run in this process.
"""

import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor

from tqdm import tqdm


def process_map(fn, jobs, desc: str, unit: str = "run", workers: int | None = None) -> list:
    """``[fn(job) for job in jobs]`` in worker processes, in order, with a progress bar."""
    jobs = list(jobs)
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    bar = dict(total=len(jobs), desc=desc, unit=unit, file=sys.stderr, leave=False,
               disable=None)
    if workers <= 1:
        return [fn(job) for job in tqdm(jobs, **bar)]
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        return list(tqdm(pool.map(fn, jobs), **bar))
