"""One way to run independent simulations in worker processes, with a progress bar.

Workers are spawned (a fresh interpreter each: safe beside Drake), as many
as there are cores or jobs; with one, the jobs run in this process. Each
worker runs BLAS on one thread (``single_blas_thread``): the workers already
fill the cores, and BLAS threads on top of them would only contend.
"""

import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor

from threadpoolctl import threadpool_limits
from tqdm import tqdm


def single_blas_thread() -> threadpool_limits:
    """Limits every BLAS library loaded in this process to one thread.

    As a context manager (``with single_blas_thread(): ...``) the previous
    limits come back on exit; called alone it holds for the process. Only
    libraries already loaded are limited, so import numpy and scipy.linalg
    first.
    """
    return threadpool_limits(limits=1, user_api="blas")


def _start_worker():
    # numpy and scipy each bring their own OpenBLAS; load both before limiting them.
    import numpy  # noqa: F401
    import scipy.linalg  # noqa: F401

    single_blas_thread()


def process_map(fn, jobs, desc: str, unit: str = "run", workers: int | None = None) -> list:
    """``[fn(job) for job in jobs]`` in worker processes, in order, with a progress bar."""
    jobs = list(jobs)
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    bar = dict(total=len(jobs), desc=desc, unit=unit, file=sys.stderr, leave=False,
               disable=None)
    if workers <= 1:
        return [fn(job) for job in tqdm(jobs, **bar)]
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_start_worker) as pool:
        return list(tqdm(pool.map(fn, jobs), **bar))
