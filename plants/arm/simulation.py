"""Builds the arm's diagram and runs it under sampled inputs.

``MakeArmDiagram`` wires the plant, its muscles, the marker sensor and a tip
state system into a diagram with inputs ``duty`` and ``tip_force`` and
outputs ``markers``, ``pressures``, ``tip_state`` (position and velocity of
the tip point, world frame) and ``tip_pose`` (position and quaternion).
``ArmSimulation`` holds inputs constant over each sample period (zero-order
hold, as the valve controller does), records the outputs, and stops with
``ArmSimulationError`` naming the time and cause if the state diverges.
"""

import dataclasses as dc
import sys

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import MeshcatVisualizer
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from tqdm import tqdm

from plants.arm.params import ArmParams
from plants.arm.plant import AddPneumaticArm
from plants.arm.sensors import MarkerParams, MarkerSensor


class ArmSimulationError(RuntimeError):
    """The arm simulation diverged; the message names the time and the cause."""


class TipState(LeafSystem):
    """Pose and velocity (world) of the tip point at the end of the last segment.

    Output ports: ``tip_state`` [position (3), velocity (3)] and ``tip_pose``
    [position (3), orientation quaternion w, x, y, z (4)].
    """

    def __init__(self, body_index, tip_offset):
        super().__init__()
        self._body = int(body_index)
        self._offset = np.asarray(tip_offset, dtype=float)
        self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self.DeclareAbstractInputPort("body_spatial_velocities",
                                      AbstractValue.Make([SpatialVelocity()]))
        self.DeclareVectorOutputPort("tip_state", 6, self._calc)
        self.DeclareVectorOutputPort("tip_pose", 7, self._calc_pose)

    def _calc_pose(self, context, output):
        X = self.get_input_port(0).Eval(context)[self._body]
        position = X.translation() + X.rotation().multiply(self._offset)
        output.SetFromVector(np.concatenate([position, X.rotation().ToQuaternion().wxyz()]))

    def _calc(self, context, output):
        X = self.get_input_port(0).Eval(context)[self._body]
        V = self.get_input_port(1).Eval(context)[self._body]
        offset_W = X.rotation().multiply(self._offset)
        velocity = V.translational() + np.cross(V.rotational(), offset_W)
        output.SetFromVector(np.concatenate([X.translation() + offset_W, velocity]))


@dc.dataclass
class ArmDiagram:
    diagram: object
    arm: object
    sensor: MarkerSensor
    tip: TipState
    visualizer: object = None


def MakeArmDiagram(arm: ArmParams, markers: MarkerParams, seed: int = 0,
                   meshcat=None) -> ArmDiagram:
    """The arm with sensors, ready to simulate (see the module docstring for ports)."""
    builder = DiagramBuilder()
    handles = AddPneumaticArm(builder, arm)
    plant = handles.plant
    bodies = [b.index() for b in handles.segments]
    sensor = builder.AddSystem(MarkerSensor(arm, markers, bodies, seed))
    sensor.set_name("markers")
    builder.Connect(plant.get_body_poses_output_port(), sensor.get_input_port(0))
    tip = builder.AddSystem(TipState(bodies[-1], [0.0, 0.0, -arm.segment_length]))
    tip.set_name("tip_state")
    builder.Connect(plant.get_body_poses_output_port(), tip.get_input_port(0))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), tip.get_input_port(1))
    builder.ExportInput(handles.muscles.get_input_port(0), "duty")
    builder.ExportInput(handles.muscles.get_input_port(2), "tip_force")
    builder.ExportOutput(sensor.get_output_port(), "markers")
    builder.ExportOutput(handles.muscles.get_output_port(1), "pressures")
    builder.ExportOutput(tip.get_output_port(0), "tip_state")
    builder.ExportOutput(tip.get_output_port(1), "tip_pose")
    visualizer = (MeshcatVisualizer.AddToBuilder(builder, handles.scene_graph, meshcat)
                  if meshcat is not None else None)
    diagram = builder.Build()
    diagram.set_name(f"{arm.name}_arm")
    return ArmDiagram(diagram, handles, sensor, tip, visualizer)


class ArmSimulation:
    """An arm ready to step under sampled inputs.

    Args:
        arm: the arm's parameters.
        markers: the marker sensor's layout and sampling.
        seed: seeds the marker noise.
        meshcat: optional Meshcat to draw into.
        parts: optional prebuilt ArmDiagram whose first ports match
            ``MakeArmDiagram``'s (the ball scene of ``plants.arm.ball_scene``).
    """

    def __init__(self, arm: ArmParams, markers: MarkerParams, seed: int = 0, meshcat=None,
                 parts: ArmDiagram | None = None):
        self.arm = arm
        self.parts = parts if parts is not None else MakeArmDiagram(arm, markers, seed, meshcat)
        self.diagram = self.parts.diagram
        self.simulator = Simulator(self.diagram)
        self.simulator.set_target_realtime_rate(0.0)
        self.context = self.simulator.get_mutable_context()
        self.plant = self.parts.arm.plant
        self.plant_context = self.plant.GetMyMutableContextFromRoot(self.context)
        low = arm.duty_range[0]
        self.diagram.get_input_port(0).FixValue(self.context, np.full(len(arm.muscles), low))
        self.diagram.get_input_port(1).FixValue(self.context, np.zeros(3))
        self.simulator.Initialize()

    def outputs(self) -> dict:
        return {
            "markers": self.diagram.get_output_port(0).Eval(self.context).copy(),
            "pressures": self.diagram.get_output_port(1).Eval(self.context).copy(),
            "tip_state": self.diagram.get_output_port(2).Eval(self.context).copy(),
            "tip_pose": self.diagram.get_output_port(3).Eval(self.context).copy(),
        }

    def clipped_inputs(self) -> int:
        muscles = self.parts.arm.muscles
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
            self.diagram.get_input_port(0).FixValue(self.context, row)
            if tip_force is not None:
                self.diagram.get_input_port(1).FixValue(self.context, tip_force[k])
            self._advance(start + (k + 1) * period)
            out = self.outputs()
            records["time"].append(self.context.get_time())
            records["markers"].append(out["markers"])
            records["pressures"].append(out["pressures"])
            records["tip"].append(out["tip_state"][:3])
            records["tip_velocity"].append(out["tip_state"][3:])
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
