"""Wall-clock timing shared by the studies and the bench."""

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
