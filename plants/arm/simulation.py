"""Runs the arm station (``plants.arm.station``) under sampled inputs.

``ArmSimulation`` holds inputs constant over each sample period (zero-order
hold, as the valve controller does), records the outputs, and stops with
``ArmSimulationError`` naming the time and cause if the state diverges.
"""

import sys

import numpy as np
from pydrake.systems.analysis import Simulator
from tqdm import tqdm

from plants.arm.params import ArmParams
from plants.arm.sensors import MarkerParams
from plants.arm.station import ArmScenario, ArmStation, MakeArmStation

OUTPUTS = ("markers", "pressures", "tip_state", "tip_pose")


class ArmSimulationError(RuntimeError):
    """The arm simulation diverged; the message names the time and the cause."""


class ArmSimulation:
    """An arm ready to step under sampled inputs.

    Args:
        arm: the arm's parameters.
        markers: the marker sensor's layout and sampling.
        seed: seeds the marker noise.
        meshcat: optional Meshcat to draw into.
        station: optional prebuilt station of this arm without a controller
            (the ball scene, say); ``markers``, ``seed`` and ``meshcat`` are then
            the station's own.
    """

    def __init__(self, arm: ArmParams, markers: MarkerParams, seed: int = 0, meshcat=None,
                 station: ArmStation | None = None):
        self.arm = arm
        self.station = station if station is not None else MakeArmStation(
            ArmScenario(arm=arm.name, markers=markers, seed=seed), meshcat, arm=arm)
        self.diagram = self.station.diagram
        self._duty = self.diagram.GetInputPort("duty")
        self._tip_force = self.diagram.GetInputPort("tip_force")
        self.simulator = Simulator(self.diagram)
        self.simulator.set_target_realtime_rate(0.0)
        self.context = self.simulator.get_mutable_context()
        self.plant = self.station.arm.plant
        self.plant_context = self.plant.GetMyMutableContextFromRoot(self.context)
        low = arm.duty_range[0]
        self._duty.FixValue(self.context, np.full(len(arm.muscles), low))
        self._tip_force.FixValue(self.context, np.zeros(3))
        self.simulator.Initialize()

    def outputs(self) -> dict:
        """The station's arm outputs now, by port name."""
        return {name: self.output(name) for name in OUTPUTS}

    def output(self, name: str) -> np.ndarray:
        """A copy of the station's output port ``name`` now."""
        return self.diagram.GetOutputPort(name).Eval(self.context).copy()

    def clipped_inputs(self) -> int:
        muscles = self.station.arm.muscles
        return muscles.clipped_count(muscles.GetMyContextFromRoot(self.context))

    def run(self, inputs, rate_hz: float, tip_force=None) -> dict:
        """Holds each row of ``inputs`` for 1 / rate_hz and records the outputs after it.

        Args:
            inputs: (T, muscles) duty cycles.
            rate_hz: input and recording rate.
            tip_force: optional (T, 3) external tip force (N).

        Returns:
            dict of arrays: time (T,), inputs, markers (T, 3 M), pressures
            (T, muscles), tip (T, 3), tip_velocity (T, 3).
        """
        inputs = np.asarray(inputs, dtype=float)
        if inputs.ndim != 2 or inputs.shape[1] != len(self.arm.muscles):
            raise ValueError(f"inputs must have shape (T, {len(self.arm.muscles)}), "
                             f"got {inputs.shape}")
        if not np.all(np.isfinite(inputs)):
            raise ValueError("inputs must be finite; found NaN or inf")
        period = 1.0 / rate_hz
        start = self.context.get_time()
        records = {k: [] for k in ("time", "markers", "pressures", "tip", "tip_velocity")}
        # Long runs (minutes of training data) show progress on a terminal's stderr.
        rows = tqdm(inputs, desc=f"{self.arm.name} simulation", unit="sample", leave=False,
                    file=sys.stderr, disable=None if len(inputs) > 600 else True)
        for k, row in enumerate(rows):
            self._duty.FixValue(self.context, row)
            if tip_force is not None:
                self._tip_force.FixValue(self.context, tip_force[k])
            self._advance(start + (k + 1) * period)
            # Only the recorded ports: each evaluation of a pose output is Python work.
            tip = self.output("tip_state")
            records["time"].append(self.context.get_time())
            records["markers"].append(self.output("markers"))
            records["pressures"].append(self.output("pressures"))
            records["tip"].append(tip[:3])
            records["tip_velocity"].append(tip[3:])
        result = {k: np.asarray(v) for k, v in records.items()}
        result["inputs"] = inputs
        return result

    def _advance(self, time: float) -> None:
        try:
            self.simulator.AdvanceTo(time)
        except (RuntimeError, ValueError) as err:
            raise ArmSimulationError(f"t = {self.context.get_time():.3f} s: the simulation "
                                     f"failed: {err}") from err
        q = self.plant.GetPositions(self.plant_context)
        v = self.plant.GetVelocities(self.plant_context)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(v))):
            raise ArmSimulationError(f"t = {time:.3f} s: the state is not finite (NaN or inf)")
        if np.any(np.abs(q) > np.pi):
            raise ArmSimulationError(
                f"t = {time:.3f} s: a joint passed 180 deg ({np.rad2deg(np.abs(q).max()):.0f} "
                "deg): the arm folded through itself")
