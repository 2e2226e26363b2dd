"""Characterising an arm: steady poses, its static map, a step response, held steps.

The experiments behind Fig. 4.1 (top) and Fig. 4.8C of Haggerty 2023, the
step response of Sec. 4.3, the steady bend over an input grid and the
self-contact check, each a function of the arm's parameters that returns
plain data (no plotting).
"""

import dataclasses as dc
import itertools
import os

import numpy as np

from plants.arm.calibration import curvature_deg, full_actuation, steady_pose
from plants.arm.params import ArmParams
from plants.arm.plant import segment_centres, self_overlap
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation
from plants.common.parallel import process_map
from plants.common.validation import require_positive


def second_muscle(arm: ArmParams) -> int | None:
    """The first muscle after muscle 0 that does not oppose it, or None.

    Used for the two-muscle pose: muscles 0 and this one pull on the same side.
    """
    opposed = {m for pair in arm.antagonist_pairs if 0 in pair for m in pair}
    return next((m for m in range(1, len(arm.muscles)) if m not in opposed), None)


def pose_inputs(arm: ArmParams) -> list[tuple[str, np.ndarray]]:
    """(label, duty cycles) of the steady poses of Fig. 4.1 (top).

    Each muscle alone at the top of the duty range, then two non-opposing
    muscles together (when the arm has two), then every muscle at the floor.
    """
    n = len(arm.muscles)
    cases = [(f"muscle {m + 1}", full_actuation(arm, m)) for m in range(n)]
    second = second_muscle(arm)
    if second is not None:
        both = full_actuation(arm, 0)
        both[second] = arm.duty_range[1]
        cases.append(("two muscles", both))
    cases.append(("rest", np.full(n, arm.duty_range[0])))
    return cases


@dc.dataclass
class SteadyPose:
    """One steady pose.

    Attributes:
        label: what the input is (``"muscle 1"``, ``"two muscles"``, ``"rest"``).
        duty: the held duty cycles (one per muscle).
        bend_deg: total bending of the backbone (deg).
        backbone: (N + 1, 3) marker positions from the mount down (m, world frame).
    """

    label: str
    duty: np.ndarray
    bend_deg: float
    backbone: np.ndarray


def steady_poses(arm: ArmParams, settle_s: float) -> list[SteadyPose]:
    """The steady poses of ``pose_inputs(arm)``, each held for ``settle_s`` (s)."""
    require_positive("settle_s", settle_s)
    out = []
    for label, duty in pose_inputs(arm):
        pose = steady_pose(arm, duty, settle_s)
        out.append(SteadyPose(label, duty, float(pose["bend_deg"]),
                              np.vstack([[0.0, 0.0, 0.0], pose["backbone"]])))
    return out


@dc.dataclass
class StaticMap:
    """Steady tip deflection against a normalised input (Fig. 4.8C).

    Attributes:
        muscles: the driven muscles: an antagonist pair, driven complementary
            about mid-range, or one muscle alone (an arm without pairs).
        command: the normalised input from -1 to 1: (u1 - u2) / (u_high - u_low)
            for a pair, 2 (u - u_low) / (u_high - u_low) - 1 for one muscle.
        deflection: steady tip x (m) for a pair; for one muscle, the angle
            (rad) between the mount's axis (-z) and the line from the mount to
            the tip, which keeps growing as the body curls past 90 deg.
        line: slope and intercept of the least-squares line through the points.
        r2: its coefficient of determination (1 for a linear map).
    """

    muscles: tuple[int, ...]
    command: np.ndarray
    deflection: np.ndarray
    line: np.ndarray
    r2: float

    @property
    def fitted(self) -> np.ndarray:
        """The line at each input (m)."""
        return np.polyval(self.line, self.command)


def static_map(arm: ArmParams, points: int, settle_s: float) -> StaticMap:
    """Fig. 4.8C: the static input-to-deflection map of the arm.

    The arm's first antagonist pair, driven complementary about mid-range;
    an arm without pairs drives muscle 1 alone over the duty range, the
    others at the floor.

    Args:
        arm: the arm.
        points: inputs evenly spaced over [-1, 1] (>= 2).
        settle_s: hold time of each input before reading the tip (s).
    """
    if points < 2:
        raise ValueError(f"points must be >= 2, got {points}")
    low, high = arm.duty_range
    mid, half = (low + high) / 2, (high - low) / 2
    command = np.linspace(-1.0, 1.0, points)
    pair = arm.antagonist_pairs[0] if arm.antagonist_pairs else None
    deflection = []
    for c in command:
        duty = np.full(len(arm.muscles), low)
        if pair is not None:
            duty[pair[0]], duty[pair[1]] = mid + c * half, mid - c * half
            deflection.append(steady_pose(arm, duty, settle_s)["tip"][0])
        else:
            duty[0] = mid + c * half
            tip = steady_pose(arm, duty, settle_s)["tip"]
            deflection.append(np.arctan2(np.linalg.norm(tip[:2]), -tip[2]))
    deflection = np.array(deflection)
    line = np.polyfit(command, deflection, 1)
    residual = deflection - np.polyval(line, command)
    r2 = 1 - residual @ residual / np.sum((deflection - deflection.mean()) ** 2)
    return StaticMap(tuple(pair) if pair is not None else (0,), command, deflection, line,
                     float(r2))


@dc.dataclass
class InputGrid:
    """Steady poses over every combination of ``levels`` duty cycles per muscle.

    Attributes:
        duty: (K, muscles) the held inputs.
        bend_deg: (K,) total bending of each steady pose (deg).
        tip_distance: (K,) distance of the tip from the mount (m).
    """

    duty: np.ndarray
    bend_deg: np.ndarray
    tip_distance: np.ndarray


def input_grid(arm: ArmParams, levels: int, settle_s: float,
               workers: int | None = None) -> InputGrid:
    """Holds each input of a full grid (``levels`` per muscle, over the duty range) from rest.

    The inputs are split over ``workers`` processes (default: one per core;
    1 runs here), each one simulation reset to its initial state before
    each input.
    """
    if levels < 2:
        raise ValueError(f"levels must be >= 2, got {levels}")
    require_positive("settle_s", settle_s)
    values = np.linspace(*arm.duty_range, levels)
    duty = np.array(list(itertools.product(values, repeat=len(arm.muscles))))
    count = min(len(duty), workers or os.cpu_count() or 1)
    chunks = [(arm, rows, settle_s) for rows in np.array_split(duty, count)]
    parts = process_map(_grid_poses, chunks, f"{arm.name} input grid", "chunk", count)
    return InputGrid(duty, np.concatenate([p[0] for p in parts]),
                     np.concatenate([p[1] for p in parts]))


def _grid_poses(job) -> tuple[np.ndarray, np.ndarray]:
    """(bends in deg, tip distances in m) of one chunk of ``input_grid``'s inputs."""
    arm, duty, settle_s = job
    sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
    start = sim.simulator.get_context().Clone()
    steps = int(round(settle_s * 60.0))
    bends, tips = [], []
    for row in duty:
        sim.simulator.get_mutable_context().SetTimeStateAndParametersFrom(start)
        # The input is not part of the state: set it before the initialization
        # events compute the first held muscle force, else the last input leaks in.
        sim.diagram.GetInputPort("duty").FixValue(sim.context, row)
        sim.simulator.Initialize()
        record = sim.run(np.tile(row, (steps, 1)), 60.0)
        bends.append(curvature_deg(sim))
        tips.append(np.linalg.norm(record["tip"][-1]))
    return np.array(bends), np.array(tips)


def self_penetration(arm: ArmParams, seconds: float, hold_s: float, rate_hz: float,
                     seed: int) -> float:
    """Deepest overlap (m) of non-adjacent segments' contact spheres under held random steps.

    Training-like inputs: ``seconds / hold_s`` duty vectors, uniform over the
    duty range, each held ``hold_s``; the overlap is read at every sample.
    """
    require_positive("hold_s", hold_s)
    count = max(1, int(round(seconds / hold_s)))
    inputs = held_steps(arm, count * hold_s, rate_hz, seed, count)
    sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
    segments = sim.station.arm.segments
    worst = 0.0
    for row in inputs:
        sim.run(row[None], rate_hz)
        worst = max(worst, self_overlap(arm, segment_centres(arm, sim.plant, sim.plant_context,
                                                             segments)))
    return worst


@dc.dataclass
class StepResponse:
    """The tip's response to a full step on one muscle.

    Attributes:
        time: sample times (s).
        displacement: distance of the tip from where it started (m).
        acceleration: |d tip velocity / dt| between samples (m/s^2), one fewer sample.
        mocap_acceleration: |second difference of the tip position| at the
            motion-capture rate (m/s^2), what markers would see.
    """

    time: np.ndarray
    displacement: np.ndarray
    acceleration: np.ndarray
    mocap_acceleration: np.ndarray

    @property
    def time_to_peak_s(self) -> float:
        """Time of the largest tip displacement (s)."""
        return float(self.time[int(np.argmax(self.displacement))])


def step_response(arm: ArmParams, markers: MarkerParams, seed: int, duration_s: float,
                  rate_hz: float, mocap_hz: float = 60.0) -> StepResponse:
    """Muscle 1 from the floor to the top of the duty range, the rest at the floor.

    Args:
        duration_s: how long the step is held (s).
        rate_hz: input and recording rate (Hz).
        mocap_hz: rate at which the tip position is differenced twice (Hz); the
            stride is the nearest whole number of recorded samples.
    """
    require_positive("duration_s", duration_s)
    require_positive("rate_hz", rate_hz)
    require_positive("mocap_hz", mocap_hz)
    sim = ArmSimulation(arm, markers, seed=seed)
    steps = int(round(duration_s * rate_hz))
    record = sim.run(np.tile(full_actuation(arm), (steps, 1)), rate_hz)
    displacement = np.linalg.norm(record["tip"] - record["tip"][0], axis=1)
    accel = np.linalg.norm(np.diff(record["tip_velocity"], axis=0), axis=1) * rate_hz
    stride = max(1, int(round(rate_hz / mocap_hz)))
    mocap = record["tip"][::stride]
    mocap_accel = np.linalg.norm(np.diff(mocap, 2, axis=0), axis=1) * (rate_hz / stride) ** 2
    return StepResponse(record["time"], displacement, accel, mocap_accel)


def held_steps(arm: ArmParams, seconds: float, rate_hz: float, seed: int,
               count: int = 3) -> np.ndarray:
    """Inputs (samples, muscles) of ``count`` random duty vectors, each held seconds / count.

    The duty cycles are uniform over the arm's duty range; used for replays.
    """
    require_positive("seconds", seconds)
    require_positive("rate_hz", rate_hz)
    if count < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    low, high = arm.duty_range
    rng = np.random.default_rng(seed)
    return np.repeat(rng.uniform(low, high, size=(count, len(arm.muscles))),
                     int(round(seconds * rate_hz / count)), axis=0)
