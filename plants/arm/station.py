"""The arm station: one builder for the arm, its sensors, an optional ball scene and controller.

``ArmScenario`` (loaded from YAML by ``LoadArmScenario``) names the arm, its
markers, its training, the controller's design parameters and, optionally, a
ball on a pendulum string. ``MakeArmStation`` builds the diagram:

- always: the plant and muscles (``AddPneumaticArm``), the marker sensor and
  the tip's state; inputs ``duty`` (valve duty cycles) and ``tip_force`` (N,
  world), outputs ``markers`` (m, world, flattened), ``pressures`` (Pa),
  ``tip_state`` (position m, velocity m/s; world) and ``tip_pose`` (position,
  quaternion w x y z);
- with ``scenario.ball``: the ball (a free body), the tip magnet and the
  string from ``scenario.pivot_m``; input ``release`` (> 0.5 lets go),
  outputs ``ball_state`` (position, velocity), ``captured``, ``gap`` (ball
  centre to the magnet's face, ``magnet_face_offset``, m) and
  ``ball_contact_steps`` (plant steps on which the ball touched another
  body's collision geometry, other than a held ball's seat on the tip);
- with ``controller`` (any System with a ``markers`` input and a ``duty``
  output, such as ``controllers.koopman_lqr.KoopmanLqrController``): the
  markers feed it and its duty cycles drive the valves; ``duty`` becomes an
  output and every other port of the controller is exported under its own
  name (``reference``, ``u_static``, ...).

``prebuild_callback(builder, station)`` runs just before ``Build`` so a caller
can add and connect systems of its own (the pattern of the manipulation
course's ``MakeHardwareStation``).

For replays, ``SetArmCamera`` points a Meshcat camera at the hanging arm and
``DrawPath`` / ``DrawPoint`` draw a reference, a ball's path or a target
beside it.
"""

import dataclasses as dc
from pathlib import Path
from typing import Optional

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import MeshcatVisualizer, Rgba, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialVelocity
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from controllers.koopman_lqr import KoopmanLqrParams, validate_lqr_params
from plants.arm.ball import (
    AddBall,
    BallContactMonitor,
    BallParams,
    PendulumString,
    TipMagnet,
    validate_ball,
)
from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.params import ARM_PARAMS_FILE, ArmParams, load_arm
from plants.arm.plant import AddPneumaticArm, PneumaticArm
from plants.arm.sensors import MarkerParams, MarkerSensor, marker_points
from plants.common.validation import require_positive

SCENARIOS_FILE = Path(__file__).parent / "scenarios.yaml"


@dc.dataclass
class ArmScenario:
    """Everything one arm experiment needs (YAML).

    Attributes:
        arm: the arm's name in ``arms_file``.
        arms_file: the arms' parameter file (None: ``plants/arm/arms.yaml``).
        markers: the marker sensor.
        rate_hz: the training and control rate.
        training: the held random steps the controller learns from.
        training_seeds: one training episode per seed.
        controller: the Koopman-LQR design parameters.
        ball: the ball, magnet and string (None: no ball).
        pivot_m: the string's pivot (x, y, z), m, world; needed with ``ball``.
        seed: the marker noise seed.
    """

    arm: str = "robot1"
    arms_file: Optional[str] = None
    markers: MarkerParams = dc.field(default_factory=MarkerParams)
    rate_hz: float = 60.0
    training: StepTraining = dc.field(default_factory=StepTraining)
    training_seeds: list[int] = dc.field(default_factory=lambda: [0])
    controller: KoopmanLqrParams = dc.field(default_factory=KoopmanLqrParams)
    ball: Optional[BallParams] = None
    pivot_m: Optional[list[float]] = None
    seed: int = 0

    def load_arm(self) -> ArmParams:
        """The named arm's parameters, validated."""
        return load_arm(self.arm, self.arms_file or ARM_PARAMS_FILE)


def validate_scenario(s: ArmScenario, arm: ArmParams, prefix: str = "") -> None:
    """Raises ValueError naming the field (after ``prefix``) that is out of its domain."""
    require_positive(f"{prefix}rate_hz", s.rate_hz)
    validate_step_training(s.training, f"{prefix}training")
    validate_lqr_params(s.controller, f"{prefix}controller.")
    if not s.training_seeds:
        raise ValueError(f"{prefix}training_seeds must list at least one seed, got []")
    _validate_ball_scene(s, arm.time_step_ms * 1e-3, prefix)


def _validate_ball_scene(s: ArmScenario, time_step_s: float, prefix: str = "") -> None:
    if s.ball is None:
        return
    validate_ball(s.ball, time_step_s)
    if s.pivot_m is None or len(s.pivot_m) != 3:
        raise ValueError(f"{prefix}pivot_m must be (x, y, z) in m when a ball is set, got "
                         f"{s.pivot_m}")


def LoadArmScenario(name: str = "robot1", filename: str | Path | None = None) -> ArmScenario:
    """The scenario ``name`` from a YAML file of named scenarios (default: scenarios.yaml).

    Raises:
        ValueError: naming the field, when a value is out of its domain.
    """
    path = Path(filename) if filename is not None else SCENARIOS_FILE
    scenario = yaml_load_typed(schema=ArmScenario, filename=str(path), child_name=name)
    validate_scenario(scenario, scenario.load_arm())
    return scenario


class PointState(LeafSystem):
    """Pose and velocity (world) of a point fixed in one body.

    Input ports: ``body_poses`` and ``body_spatial_velocities`` (the plant's).
    Output ports: ``state`` [position (3), velocity (3)] and ``pose``
    [position (3), orientation quaternion w, x, y, z (4)].
    """

    def __init__(self, body_index, offset_B=(0.0, 0.0, 0.0)):
        super().__init__()
        self._body = int(body_index)
        self._offset = np.asarray(offset_B, dtype=float)
        self._poses = self.DeclareAbstractInputPort("body_poses",
                                                    AbstractValue.Make([RigidTransform()]))
        self._velocities = self.DeclareAbstractInputPort(
            "body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self.DeclareVectorOutputPort("state", 6, self._calc_state)
        self.DeclareVectorOutputPort("pose", 7, self._calc_pose)

    def _calc_pose(self, context, output):
        X = self._poses.Eval(context)[self._body]
        position = X.translation() + X.rotation().multiply(self._offset)
        output.SetFromVector(np.concatenate([position, X.rotation().ToQuaternion().wxyz()]))

    def _calc_state(self, context, output):
        X = self._poses.Eval(context)[self._body]
        V = self._velocities.Eval(context)[self._body]
        offset_W = X.rotation().multiply(self._offset)
        velocity = V.translational() + np.cross(V.rotational(), offset_W)
        output.SetFromVector(np.concatenate([X.translation() + offset_W, velocity]))


@dc.dataclass
class ArmStation:
    """The built station and handles to its parts (ports in the module docstring).

    Attributes:
        diagram: the Diagram.
        arm: the plant handles (``PneumaticArm``: plant, scene graph, muscles, ...).
        sensor: the marker sensor.
        tip: the tip's PointState.
        visualizer: the MeshcatVisualizer, when a Meshcat was given.
        ball: the ball's body, magnet, string: the ball scene's parts (else None).
        controller: the controller system, when one was given.
    """

    diagram: object
    arm: PneumaticArm
    sensor: MarkerSensor
    tip: PointState
    visualizer: object = None
    ball: object = None
    magnet: TipMagnet | None = None
    string: PendulumString | None = None
    controller: object = None


def MakeArmStation(scenario: ArmScenario, meshcat=None, *, arm: ArmParams | None = None,
                   controller=None, prebuild_callback=None) -> ArmStation:
    """Builds the station of ``scenario`` (see the module docstring).

    Args:
        scenario: the arm, markers, optional ball scene.
        meshcat: optional Meshcat to draw into.
        arm: the arm's parameters, overriding ``scenario.arm`` (a modified arm).
        controller: optional System with input ``markers`` and output ``duty``.
        prebuild_callback: optional ``f(builder, station)`` run before Build
            (``station.diagram`` is None then).
    """
    arm = arm if arm is not None else scenario.load_arm()
    dt = arm.time_step_ms * 1e-3
    ball = scenario.ball
    _validate_ball_scene(scenario, dt)
    builder = DiagramBuilder()
    if ball is None:
        handles = AddPneumaticArm(builder, arm)
    else:
        handles = AddPneumaticArm(builder, arm, add_bodies=lambda plant: AddBall(plant, ball),
                                  extra_force_inputs=2)
    plant = handles.plant
    bodies = [b.index() for b in handles.segments]
    tip_offset = [0.0, 0.0, -arm.segment_length]
    sensor = builder.AddSystem(MarkerSensor(arm, scenario.markers, bodies, scenario.seed))
    sensor.set_name("markers")
    tip = builder.AddSystem(PointState(bodies[-1], tip_offset))
    tip.set_name("tip_state")
    station = ArmStation(None, handles, sensor, tip)
    observers = [sensor, tip]
    if ball is not None:
        body = handles.extras
        magnet = builder.AddSystem(TipMagnet(ball, bodies[-1], magnet_face_offset(arm),
                                             body.index(), dt))
        magnet.set_name("tip_magnet")
        string = builder.AddSystem(PendulumString(ball, scenario.pivot_m, body.index(), dt))
        string.set_name("pendulum_string")
        ball_state = builder.AddSystem(PointState(body.index()))
        ball_state.set_name("ball_state")
        observers += [magnet, string, ball_state]
        builder.Connect(magnet.GetOutputPort("spatial_forces"), handles.force_inputs[0])
        builder.Connect(string.GetOutputPort("spatial_forces"), handles.force_inputs[1])
        builder.Connect(magnet.GetOutputPort("captured"), string.GetInputPort("cut"))
        contacts = builder.AddSystem(BallContactMonitor(body.index(), bodies[-1], dt))
        contacts.set_name("ball_contacts")
        builder.Connect(plant.get_contact_results_output_port(),
                        contacts.GetInputPort("contact_results"))
        builder.Connect(magnet.GetOutputPort("captured"), contacts.GetInputPort("captured"))
        station.ball, station.magnet, station.string = body, magnet, string
    for system in observers:
        builder.Connect(plant.get_body_poses_output_port(), system.GetInputPort("body_poses"))
        if system.HasInputPort("body_spatial_velocities"):
            builder.Connect(plant.get_body_spatial_velocities_output_port(),
                            system.GetInputPort("body_spatial_velocities"))
    duty = handles.muscles.GetInputPort("duty")
    if controller is None:
        builder.ExportInput(duty, "duty")
    else:
        _connect_controller(builder, controller, sensor, duty, arm, scenario.markers)
        station.controller = controller
    builder.ExportInput(handles.muscles.GetInputPort("tip_force"), "tip_force")
    builder.ExportOutput(sensor.GetOutputPort("markers"), "markers")
    builder.ExportOutput(handles.muscles.GetOutputPort("pressures"), "pressures")
    builder.ExportOutput(tip.GetOutputPort("state"), "tip_state")
    builder.ExportOutput(tip.GetOutputPort("pose"), "tip_pose")
    if ball is not None:
        builder.ExportInput(station.magnet.GetInputPort("release"), "release")
        builder.ExportOutput(ball_state.GetOutputPort("state"), "ball_state")
        builder.ExportOutput(station.magnet.GetOutputPort("captured"), "captured")
        builder.ExportOutput(station.magnet.GetOutputPort("gap"), "gap")
        builder.ExportOutput(contacts.GetOutputPort("contact_steps"), "ball_contact_steps")
    if meshcat is not None:
        station.visualizer = MeshcatVisualizer.AddToBuilder(builder, handles.scene_graph,
                                                            meshcat)
    if prebuild_callback is not None:
        prebuild_callback(builder, station)
    station.diagram = builder.Build()
    station.diagram.set_name(f"{arm.name}_station")
    return station


def _connect_controller(builder, controller, sensor, duty, arm, markers) -> None:
    measured = controller.GetInputPort("markers")
    if measured.size() != 3 * len(marker_points(arm, markers)):
        raise ValueError(f"the controller takes {measured.size()} marker coordinates but the "
                         f"arm's markers give {3 * len(marker_points(arm, markers))}")
    command = controller.GetOutputPort("duty")
    if command.size() != len(arm.muscles):
        raise ValueError(f"the controller gives {command.size()} duty cycles but the arm has "
                         f"{len(arm.muscles)} muscles")
    builder.AddSystem(controller)
    builder.Connect(sensor.GetOutputPort("markers"), measured)
    builder.Connect(command, duty)
    for i in range(controller.num_input_ports()):
        port = controller.get_input_port(i)
        if port.get_name() != "markers":
            builder.ExportInput(port, port.get_name())
    for i in range(controller.num_output_ports()):
        port = controller.get_output_port(i)
        builder.ExportOutput(port, port.get_name())


def magnet_face_offset(arm: ArmParams) -> np.ndarray:
    """From the tip body's origin to the tip magnet's face (m, tip body frame).

    The face is where the tip's collision geometry ends along the tip's axis:
    the tip point, or, with self-contact, the far side of the last segment's
    contact sphere if it reaches past the tip point (a sphere of the body's
    largest diameter centred at the segment's middle: Robot 1's reaches 1.2 cm
    past it). The real magnet sits on the tip's face; the sphere stands in for
    the segment's side, so the magnet is put on its surface, where a ball can
    reach it and a held ball rests on the arm.
    """
    reach = arm.segment_length
    if arm.self_contact:
        reach = max(reach, arm.segment_length / 2 + arm.contact_diameter_cm * 1e-2 / 2)
    return np.array([0.0, 0.0, -reach])


def held_ball_offset(arm: ArmParams, ball: BallParams) -> float:
    """How far past the tip point the magnet holds the ball's centre, along the tip's axis (m)."""
    return float(np.linalg.norm(magnet_face_offset(arm))) - arm.segment_length + ball.radius


def set_ball(station: ArmStation, root_context, position, velocity=(0.0, 0.0, 0.0)) -> None:
    """Places the ball (a free body) at ``position`` (m) with ``velocity`` (m/s), world."""
    if station.ball is None:
        raise ValueError("set_ball needs a station built with a ball (scenario.ball)")
    plant = station.arm.plant
    context = plant.GetMyMutableContextFromRoot(root_context)
    plant.SetFreeBodyPose(context, station.ball, RigidTransform(np.asarray(position, float)))
    plant.SetFreeBodySpatialVelocity(context, station.ball,
                                     SpatialVelocity(np.zeros(3), np.asarray(velocity, float)))


def SetArmCamera(meshcat, arm: ArmParams) -> None:
    """Points the Meshcat camera at the arm's middle from 2.5 arm lengths away, a little above."""
    L = arm.length
    meshcat.SetCameraPose(camera_in_world=np.array([1.8 * L, -1.6 * L, 0.3 * L]),
                          target_in_world=np.array([0.0, 0.0, -0.6 * L]))


def DrawPath(meshcat, name: str, points, rgba=(0.1, 0.3, 0.9, 1.0), line_width: float = 3.0):
    """Draws ``points`` (N, 3), m, world, as a polyline at ``/paths/<name>``."""
    vertices = np.asarray(points, dtype=float)
    if vertices.ndim != 2 or vertices.shape[1] != 3 or len(vertices) < 2:
        raise ValueError(f"points must be an (N >= 2, 3) array, got shape {vertices.shape}")
    meshcat.SetLine(f"/paths/{name}", np.asfortranarray(vertices.T), line_width, Rgba(*rgba))


def DrawPoint(meshcat, name: str, position, radius_m: float = 0.015,
              rgba=(0.9, 0.2, 0.1, 0.8)) -> None:
    """Draws a sphere of ``radius_m`` at ``position`` (m, world) at ``/targets/<name>``."""
    meshcat.SetObject(f"/targets/{name}", Sphere(radius_m), Rgba(*rgba))
    meshcat.SetTransform(f"/targets/{name}", RigidTransform(np.asarray(position, float)))
