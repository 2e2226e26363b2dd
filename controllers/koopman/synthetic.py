"""Synthetic data for timing the Koopman fits (the `bench` study's workload)."""

import numpy as np

__all__ = ["chain_data"]


def chain_data(samples: int, states: int, inputs: int, seed: int = 0):
    """Held random steps through a damped chain with cubic springs, plus noise.

    Benchmark data of an arm-like size without simulating an arm: ``states``
    masses in a chain, each on a cubic spring to ground and linear springs to
    its neighbours, driven through a random gain by ``inputs`` inputs held for
    60 samples (one second at 60 Hz).

    Returns:
        (states (T, n), inputs (T, m), settled mask, step index): the fields of
        an ``Episode`` in order.
    """
    rng = np.random.default_rng(seed)
    gain = rng.normal(size=(states, inputs)) / np.sqrt(inputs)
    u = np.repeat(rng.uniform(0, 1, size=(samples // 60 + 1, inputs)), 60, axis=0)[:samples]
    x = np.zeros((samples, states))
    v = np.zeros(states)
    for k in range(samples - 1):
        force = -4 * x[k] - 2 * x[k] ** 3 - 0.4 * v + gain @ np.tanh(3 * (u[k] - 0.5))
        force[1:] += 2 * (x[k, :-1] - x[k, 1:])
        v = v + force / 60
        x[k + 1] = x[k] + v / 60
    step = np.arange(samples) // 60
    settled = np.arange(samples) % 60 >= 40
    return x + 2e-4 * rng.normal(size=x.shape), u, settled, step
