"""The arm with a magnetic ball on a pendulum string: the catch and throw scene.

``MakeArmWithBall`` builds what ``MakeArmDiagram`` does, plus the ball (a
free body), the tip magnet and the string. Besides the arm's ports the
diagram has the input ``release`` (1: > 0.5 releases the ball) and the
outputs ``ball_state`` (position, velocity; world), ``captured`` and ``gap``
(ball centre to tip point, m).
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import MeshcatVisualizer
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from plants.arm.ball import AddBall, BallParams, PendulumString, TipMagnet, validate_ball
from plants.arm.plant import AddPneumaticArm
from plants.arm.sensors import MarkerSensor
from plants.arm.simulation import ArmDiagram, TipState


class BodyState(LeafSystem):
    """Position and velocity (world) of one body's origin: output ``state`` (6)."""

    def __init__(self, body_index):
        super().__init__()
        self._body = int(body_index)
        self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self.DeclareAbstractInputPort("body_spatial_velocities",
                                      AbstractValue.Make([SpatialVelocity()]))
        self.DeclareVectorOutputPort("state", 6, self._calc)

    def _calc(self, context, output):
        X = self.get_input_port(0).Eval(context)[self._body]
        V = self.get_input_port(1).Eval(context)[self._body]
        output.SetFromVector(np.concatenate([X.translation(), V.translational()]))


@dc.dataclass
class ArmWithBall(ArmDiagram):
    ball: object = None
    magnet: TipMagnet = None
    string: PendulumString = None


def MakeArmWithBall(arm, markers, ball: BallParams, pivot, seed: int = 0,
                    meshcat=None) -> ArmWithBall:
    """The arm, its sensors and the ball scene (ports in the module docstring)."""
    dt = arm.time_step_ms * 1e-3
    validate_ball(ball, dt)
    builder = DiagramBuilder()
    handles = AddPneumaticArm(builder, arm, add_bodies=lambda plant: AddBall(plant, ball),
                              extra_force_inputs=2)
    plant, body = handles.plant, handles.extras
    bodies = [b.index() for b in handles.segments]
    sensor = builder.AddSystem(MarkerSensor(arm, markers, bodies, seed))
    sensor.set_name("markers")
    tip = builder.AddSystem(TipState(bodies[-1], [0.0, 0.0, -arm.segment_length]))
    tip.set_name("tip_state")
    magnet = builder.AddSystem(TipMagnet(ball, bodies[-1], [0.0, 0.0, -arm.segment_length],
                                         body.index(), dt))
    magnet.set_name("tip_magnet")
    string = builder.AddSystem(PendulumString(ball, pivot, body.index(), dt))
    string.set_name("pendulum_string")
    ball_state = builder.AddSystem(BodyState(body.index()))
    ball_state.set_name("ball_state")
    for system in (sensor, tip, magnet, string, ball_state):
        builder.Connect(plant.get_body_poses_output_port(), system.get_input_port(0))
    for system in (tip, magnet, string, ball_state):
        builder.Connect(plant.get_body_spatial_velocities_output_port(),
                        system.get_input_port(1))
    builder.Connect(magnet.GetOutputPort("spatial_forces"), handles.force_inputs[0])
    builder.Connect(string.GetOutputPort("spatial_forces"), handles.force_inputs[1])
    builder.Connect(magnet.GetOutputPort("captured"), string.GetInputPort("cut"))
    builder.ExportInput(handles.muscles.get_input_port(0), "duty")
    builder.ExportInput(handles.muscles.get_input_port(2), "tip_force")
    builder.ExportInput(magnet.GetInputPort("release"), "release")
    builder.ExportOutput(sensor.get_output_port(), "markers")
    builder.ExportOutput(handles.muscles.get_output_port(1), "pressures")
    builder.ExportOutput(tip.get_output_port(0), "tip_state")
    builder.ExportOutput(tip.get_output_port(1), "tip_pose")
    builder.ExportOutput(ball_state.get_output_port(), "ball_state")
    builder.ExportOutput(magnet.GetOutputPort("captured"), "captured")
    builder.ExportOutput(magnet.GetOutputPort("gap"), "gap")
    visualizer = (MeshcatVisualizer.AddToBuilder(builder, handles.scene_graph, meshcat)
                  if meshcat is not None else None)
    diagram = builder.Build()
    diagram.set_name(f"{arm.name}_arm_with_ball")
    return ArmWithBall(diagram, handles, sensor, tip, visualizer, body, magnet, string)


def set_ball(diagram_parts: ArmWithBall, root_context, position, velocity=(0.0, 0.0, 0.0)):
    """Places the ball (free body) at ``position`` with ``velocity`` in ``root_context``."""
    plant = diagram_parts.arm.plant
    context = plant.GetMyMutableContextFromRoot(root_context)
    plant.SetFreeBodyPose(context, diagram_parts.ball, RigidTransform(np.asarray(position,
                                                                                 float)))
    plant.SetFreeBodySpatialVelocity(context, diagram_parts.ball,
                                     SpatialVelocity(np.zeros(3), np.asarray(velocity, float)))
