"""Training episodes: the arm run under step or Gaussian-sum excitation, reproducible by seed.

An episode is a dict of arrays sampled at the input rate: ``time``,
``inputs`` (duty cycles), ``markers`` (flattened marker positions, m),
``tip`` (m), ``pressures`` (Pa), ``settled`` (True for the last samples of
each held step) and ``step`` (index of the held step). One seed drives both
the excitation and the marker noise. ``saturated_samples`` reads off the
inputs which samples ask a valve for one end of its pressure range.
"""

import numpy as np

from plants.arm.excitation import (
    HOLDS,
    LEVELS,
    circle_inputs,
    gaussian_inputs,
    step_inputs,
    step_levels,
)
from plants.arm.muscles import valve_pressure
from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation
from plants.common.validation import require_positive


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


def saturated_samples(inputs, arm: ArmParams, tolerance: float = 0.02) -> np.ndarray:
    """(T,) bool: some input asks its valve for one end of the pressure range.

    A duty cycle is saturated when its steady valve pressure lies within
    ``tolerance`` of the pressure span from the pressure at either end of
    the duty range: on the flat ends of a sigmoidal valve, or at the range's
    ends for a linear one. Such samples tell the model nothing about how the
    arm answers a change of that input.
    """
    if not 0 <= tolerance < 0.5:
        raise ValueError(f"tolerance must lie in [0, 0.5), got {tolerance!r}")
    low, high = (float(valve_pressure(u, arm)) for u in arm.duty_range)
    span = high - low
    pressure = valve_pressure(np.asarray(inputs, dtype=float), arm)
    return np.any((pressure <= low + tolerance * span) | (pressure >= high - tolerance * span),
                  axis=1)


def step_episode(arm: ArmParams, markers: MarkerParams, seed: int, steps: int, hold_s: float,
                 rate_hz: float, settle_s: float = 1.0, co_contraction: str = "independent",
                 levels: str = "duty", hold: str = "fixed",
                 settle_speed_mps: float = 0.01) -> dict:
    """Runs held random steps (Sec. 4.3.5) and returns the episode.

    ``levels``: ``duty`` draws duty cycles uniformly (the dissertation);
    ``pressure`` draws steady muscle pressures uniformly (``pressure_levels``);
    ``sector`` draws a bending direction and magnitude (``sector_shares``),
    linear in the duty range.
    ``hold``: ``fixed`` holds each step ``hold_s`` and marks its last
    ``settle_s`` settled; ``settle`` holds it until the simulated tip has
    moved slower than ``settle_speed_mps`` (m/s) for ``settle_s``, at most
    ``hold_s``, marks only such slow windows settled, and draws steps until
    the episode lasts ``steps`` x ``hold_s``.
    """
    if levels not in LEVELS:
        raise ValueError(f"levels must be one of {LEVELS}, got {levels!r}")
    if hold not in HOLDS:
        raise ValueError(f"hold must be one of {HOLDS}, got {hold!r}")
    seeds = np.random.SeedSequence(seed).spawn(2)
    rng = np.random.default_rng(seeds[0])
    level_map = pressure_levels(arm) if levels == "pressure" else None
    angles = [m.angle_deg for m in arm.muscles] if levels == "sector" else None
    sim = ArmSimulation(arm, markers, seed=int(seeds[1].generate_state(1)[0]))
    if hold == "fixed":
        inputs, settled, step = step_inputs(rng, len(arm.muscles), steps, hold_s, rate_hz,
                                            arm.duty_range, settle_s, co_contraction,
                                            arm.antagonist_pairs, level_map, angles)
        episode = sim.run(inputs, rate_hz)
    else:
        episode, settled, step = _settling_steps(sim, rng, arm, steps, hold_s, rate_hz, settle_s,
                                                 co_contraction, level_map, angles,
                                                 settle_speed_mps)
    episode.update(settled=settled, step=step, clipped=np.array(sim.clipped_inputs()))
    return episode


def _settling_steps(sim: ArmSimulation, rng, arm: ArmParams, steps: int, hold_s: float,
                    rate_hz: float, settle_s: float, co_contraction: str, level_map,
                    sector_angles_deg, speed_mps: float):
    """Steps held until the simulated tip is slow for ``settle_s`` (or ``hold_s`` has passed)."""
    require_positive("hold_s", hold_s)
    require_positive("rate_hz", rate_hz)
    if not 0 < settle_s < hold_s:
        raise ValueError(f"settle_s must lie in (0, hold_s) with hold: settle, got {settle_s}")
    require_positive("settle_speed_mps", speed_mps)
    cap, window = int(round(hold_s * rate_hz)), max(1, int(round(settle_s * rate_hz)))
    budget = steps * cap
    # Enough levels for the shortest possible holds; one draw keeps the seed's sequence.
    levels = step_levels(rng, len(arm.muscles), budget // window + 1, arm.duty_range,
                         co_contraction, arm.antagonist_pairs, level_map, sector_angles_deg)
    parts, settled, index, total = [], [], [], 0
    for k, level in enumerate(levels):
        if total >= budget:
            break
        slow, held = 0, 0
        while held < min(cap, budget - total):
            sample = sim.run(level[None], rate_hz)
            parts.append(sample)
            held += 1
            slow = slow + 1 if np.linalg.norm(sample["tip_velocity"][0]) < speed_mps else 0
            if slow >= window:
                break
        mask = np.zeros(held, bool)
        if slow >= window:
            mask[-window:] = True
        settled.append(mask)
        index.append(np.full(held, k))
        total += held
    episode = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    return episode, np.concatenate(settled), np.concatenate(index)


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
