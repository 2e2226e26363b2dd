import numpy as np
from threadpoolctl import threadpool_info

from plants.common.parallel import process_map, single_blas_thread


def blas_threads(_job=None) -> list[int]:
    return [lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"]


def square(x):
    return x * x


def test_single_blas_thread_limits_and_restores():
    before = blas_threads()
    with single_blas_thread():
        assert blas_threads() and set(blas_threads()) == {1}
        # BLAS still computes, on one thread.
        a = np.arange(9.0).reshape(3, 3)
        np.testing.assert_array_equal(a @ np.eye(3), a)
    assert blas_threads() == before


def test_pool_workers_run_blas_on_one_thread():
    assert process_map(square, range(5), "squares", workers=2) == [0, 1, 4, 9, 16]
    for threads in process_map(blas_threads, range(2), "threads", workers=2):
        assert threads and set(threads) == {1}
