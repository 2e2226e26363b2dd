"""Timing shared by the studies and the bench: wall time, and process CPU time beside it."""

import time


def best_time(fn, repeats: int = 1) -> float:
    """Shortest wall time (s) of ``repeats`` calls of ``fn`` (at least one call).

    The minimum, not the mean: other work on the machine only ever adds time.
    """
    best = float("inf")
    for _ in range(max(1, repeats)):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def cpu_and_wall(fn) -> tuple[float, float]:
    """(process CPU seconds, wall seconds) of one call of ``fn``."""
    cpu, wall = time.process_time(), time.perf_counter()
    fn()
    return time.process_time() - cpu, time.perf_counter() - wall


def best_cpu_time(fn, repeats: int = 1) -> tuple[float, float]:
    """(CPU s, wall s) of the call with the least process CPU time among ``repeats`` calls.

    CPU time, not wall time: on shared cores other processes stretch the wall
    time but not our own CPU time.
    """
    return min(cpu_and_wall(fn) for _ in range(max(1, repeats)))
