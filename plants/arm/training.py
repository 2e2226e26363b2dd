"""Training episodes: the arm run under step or Gaussian-sum excitation, reproducible by seed.

An episode is a dict of arrays sampled at the input rate: ``time``,
``inputs`` (duty cycles), ``markers`` (flattened marker positions, m),
``tip`` (m), ``pressures`` (Pa), ``settled`` (True for the last samples of
each held step) and ``step`` (index of the held step). One seed drives both
the excitation and the marker noise.
"""

import numpy as np

from plants.arm.excitation import LEVELS, circle_inputs, gaussian_inputs, step_inputs
from plants.arm.muscles import valve_pressure
from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation


def pressure_levels(arm: ArmParams):
    """s in [0, 1] -> the duty cycle whose steady valve pressure is s of the way to supply.

    Pressures below atmospheric (a flat muscle) are skipped: s = 0 is the
    duty cycle at which the muscle starts to pull.
    """
    duty = np.linspace(*arm.duty_range, 2001)
    pressure = np.maximum.accumulate(valve_pressure(duty, arm))
    start = np.searchsorted(pressure, 0.0)
    p, u = pressure[start:], duty[start:]
    keep = np.concatenate([[True], np.diff(p) > 1e-6 * p[-1]])
    p, u = p[keep], u[keep]
    return lambda s: np.interp(p[0] + np.asarray(s) * (p[-1] - p[0]), p, u)


def step_episode(arm: ArmParams, markers: MarkerParams, seed: int, steps: int, hold_s: float,
                 rate_hz: float, settle_s: float = 1.0, co_contraction: str = "independent",
                 levels: str = "duty") -> dict:
    """Runs held random steps (Sec. 4.3.5) and returns the episode.

    ``levels``: ``duty`` draws duty cycles uniformly (the dissertation);
    ``pressure`` draws steady muscle pressures uniformly (``pressure_levels``).
    """
    if levels not in LEVELS:
        raise ValueError(f"levels must be one of {LEVELS}, got {levels!r}")
    seeds = np.random.SeedSequence(seed).spawn(2)
    inputs, settled, step = step_inputs(np.random.default_rng(seeds[0]), len(arm.muscles),
                                        steps, hold_s, rate_hz, arm.duty_range, settle_s,
                                        co_contraction, arm.antagonist_pairs,
                                        pressure_levels(arm) if levels == "pressure" else None)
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
