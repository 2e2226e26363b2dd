"""Training episodes: the arm run under step or Gaussian-sum excitation, reproducible by seed.

An episode is a dict of arrays sampled at the input rate: ``time``,
``inputs`` (duty cycles), ``markers`` (flattened marker positions, m),
``tip`` (m), ``pressures`` (Pa), ``settled`` (True for the last samples of
each held step) and ``step`` (index of the held step). One seed drives both
the excitation and the marker noise.
"""

import numpy as np

from plants.arm.excitation import circle_inputs, gaussian_inputs, step_inputs
from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation


def step_episode(arm: ArmParams, markers: MarkerParams, seed: int, steps: int, hold_s: float,
                 rate_hz: float, settle_s: float = 1.0,
                 co_contraction: str = "independent") -> dict:
    """Runs held random steps (Sec. 4.3.5) and returns the episode."""
    seeds = np.random.SeedSequence(seed).spawn(2)
    inputs, settled, step = step_inputs(np.random.default_rng(seeds[0]), len(arm.muscles),
                                        steps, hold_s, rate_hz, arm.duty_range, settle_s,
                                        co_contraction, arm.antagonist_pairs)
    sim = ArmSimulation(arm, markers, seed=int(seeds[1].generate_state(1)[0]))
    episode = sim.run(inputs, rate_hz)
    episode.update(settled=settled, step=step, clipped=np.array(sim.clipped_inputs()))
    return episode


def gaussian_episode(arm: ArmParams, markers: MarkerParams, seed: int, duration_s: float,
                     rate_hz: float, gaussians: int = 150) -> dict:
    """Runs the smooth Gaussian-sum signal of Sec. 4.2.5 and returns the episode."""
    seeds = np.random.SeedSequence(seed).spawn(2)
    inputs = gaussian_inputs(np.random.default_rng(seeds[0]), len(arm.muscles), duration_s,
                             rate_hz, arm.duty_range, gaussians)
    sim = ArmSimulation(arm, markers, seed=int(seeds[1].generate_state(1)[0]))
    episode = sim.run(inputs, rate_hz)
    episode.update(settled=np.zeros(len(inputs), bool), step=np.zeros(len(inputs), int),
                   clipped=np.array(sim.clipped_inputs()))
    return episode


def circle_episode(arm: ArmParams, markers: MarkerParams, seed: int, frequencies_hz,
                   cycles: float, amplitude: float, rate_hz: float, lead_s: float = 3.0) -> dict:
    """Runs the sinusoidal circle inputs of App. A (Fig. A.2); ``segment`` labels frequencies."""
    inputs, segment = circle_inputs(len(arm.muscles), frequencies_hz, cycles, amplitude,
                                    rate_hz, arm.duty_range, arm.antagonist_pairs, lead_s)
    sim = ArmSimulation(arm, markers, seed=seed)
    episode = sim.run(inputs, rate_hz)
    episode.update(settled=np.zeros(len(inputs), bool), step=segment,
                   clipped=np.array(sim.clipped_inputs()))
    return episode
