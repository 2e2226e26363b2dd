"""A pneumatic soft arm hanging from a mount, as a discrete MultibodyPlant.

The body is N rigid segments joined by bending joints (two revolutes, about
x and y) and, for a helical arm, a twist revolute about the body axis. The
pressurised fabric body gives each joint a stiffness EI / segment length in
bending (EI = E t pi r^3 for a membrane tube) and GJ / segment length in
twist, as implicit PD actuators, which SAP integrates stably at 1-2 ms steps
even for light segments. An inflated tube cannot carry more than its
collapse moment M_c = pi P r^3 (Comer and Levy 1963; eq. 2.4 of the vine
chapter), so a body bent past it folds at constant moment. Two ways to hold
it (``ArmParams.body_moment_cap``):

- ``per_axis``: SAP's effort limit on each bending actuator, exact within
  the implicit step, but on each axis alone: a bend between the axes may
  carry up to sqrt(2) M_c.
- ``magnitude``: ``BodyMomentCap`` moves each bending joint's PD target
  along its bend once the moment K |(q_x, q_y)| would pass M_c, so the
  moment keeps the bend's direction with magnitude M_c whatever it is. The
  target follows the bend one plant step late, which damps a collapsed
  joint by about K h (as the implicit step damps a straight one), so a
  collapsed fold depends more on the step: a full step of Robot 1 on the
  2 ms / 4 ms schedule strays 7.5 mm RMS from the 1 ms plant, against
  1.8 mm with the per-axis limit (Robot 2: 3.7 against 1.5 mm).

The structural damping is joint damping (implicit), set so the first
bending mode has the arm's damping ratio. Muscles and valves are
``MuscleActuation``, on the plant's applied generalized force; markers are
``MarkerSensor``.

Self-contact (``ArmParams.self_contact``). Each segment carries a collision
sphere of the body's largest diameter at its middle, with point contact
(``arm_contact_properties``). The segments are joined through massless
hinge links, so Drake's filter of parent-child pairs does not see adjacent
segments as joined: their spheres are filtered explicitly, and only
non-adjacent segments touch. The plant still skips sampling its output
ports: each output (contact results too) is computed from the current
state when read, and the station reads none of the contact outputs.
"""

import dataclasses as dc

import numpy as np
from pydrake.geometry import (
    AddContactMaterial,
    CollisionFilterDeclaration,
    Cylinder,
    GeometrySet,
    ProximityProperties,
    Sphere,
)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    CoulombFriction,
    ExternallyAppliedSpatialForceMultiplexer,
    MultibodyPlantConfig,
)
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    PdControllerGains,
    RevoluteJoint,
    SpatialInertia,
    UnitInertia,
)
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import ConstantVectorSource

from plants.arm.muscles import ChainKinematics, MuscleActuation, SpatialMuscleReference
from plants.arm.params import ArmParams, validate_arm

_AXES = {"x": [1.0, 0.0, 0.0], "y": [0.0, 1.0, 0.0], "z": [0.0, 0.0, 1.0]}
MUSCLE_FORCE_PATHS = ("generalized", "spatial_reference")


@dc.dataclass
class PneumaticArm:
    """Handles to what ``AddPneumaticArm`` built."""

    plant: object
    scene_graph: object
    model: object
    segments: list
    joints: list
    muscles: MuscleActuation | SpatialMuscleReference
    params: ArmParams
    extras: object = None
    force_inputs: list = dc.field(default_factory=list)


def _segment_inertia(mass: float, length: float, radius: float, tip_mass: float = 0.0):
    """A solid cylinder hanging from its top (the frame origin), plus a tip point mass."""
    inertia = SpatialInertia.SolidCylinderWithMassAboutEnd(mass, radius, length, [0, 0, -1])
    if tip_mass > 0:
        point = [0.0, 0.0, -length]
        inertia += SpatialInertia(tip_mass, point, UnitInertia.PointMass(point))
    return inertia


def _joint_axes(arm: ArmParams) -> list[str]:
    return ["x", "y", "z"] if arm.twist else ["x", "y"]


def collapse_moment(arm: ArmParams) -> float:
    """pi P r^3 (N m): the largest moment the pressurised body carries."""
    return np.pi * arm.body_pressure_kpa * 1e3 * arm.body_radius**3


def capped_targets(bend, stiffness: float, moment: float) -> np.ndarray:
    """PD targets (rad) that hold each joint's bending moment within ``moment`` in magnitude.

    Args:
        bend: (S, 2) bending joint angles (q_x, q_y) of each segment (rad).
        stiffness: the joints' bending stiffness K (N m/rad).
        moment: the collapse moment M_c (N m).

    Returns:
        (S, 2) targets q_d: zero while K |q| <= M_c, else q - (M_c / K) q / |q|,
        so that the PD moment K (q_d - q) has magnitude M_c along -q.
    """
    bend = np.asarray(bend, dtype=float)
    size = np.linalg.norm(bend, axis=-1, keepdims=True)
    excess = np.maximum(size - moment / stiffness, 0.0)
    return np.where(size > 0, excess * bend / np.where(size > 0, size, 1.0), 0.0)


class BodyMomentCap(LeafSystem):
    """The body's PD targets: straight, moved along a bend past the collapse moment.

    Input port ``state`` (the plant's); output ``desired_state`` for the arm's
    model instance (targets, then zero target rates, in actuator order). The
    targets are a discrete state updated every ``period_s`` from the state
    then (``capped_targets``) and held in between, like the muscle force; the
    twist joints' targets stay zero.

    Args:
        arm: the ArmParams.
        bending_positions: (S, 2) indices of each segment's x and y joints in q.
        target_indices: (S, 2) indices of the same joints among the actuators.
        num_states: size of the plant's state.
        num_actuated: actuated joints of the arm's model instance.
        period_s: update period (s).
    """

    def __init__(self, arm: ArmParams, bending_positions, target_indices, num_states: int,
                 num_actuated: int, period_s: float):
        super().__init__()
        self._positions = np.asarray(bending_positions, dtype=int)
        self._targets = np.asarray(target_indices, dtype=int)
        self._stiffness = arm.bending_stiffness / arm.segment_length
        self._moment = collapse_moment(arm)
        self._onset = (self._moment / self._stiffness) ** 2  # |q|^2 at the collapse moment
        self._state_port = self.DeclareVectorInputPort("state", num_states)
        self._desired = self.DeclareDiscreteState(2 * num_actuated)
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareInitializationDiscreteUpdateEvent(self._update)
        self.DeclareStateOutputPort("desired_state", self._desired)

    def _update(self, context, state):
        bend = self._state_port.Eval(context)[self._positions]
        below = (bend * bend).sum(axis=1).max() <= self._onset
        held = context.get_discrete_state(self._desired).get_value()
        if below and not held.any():
            return  # straight targets already held: the update leaves them (the common case)
        desired = np.zeros(held.size)
        if not below:
            desired[self._targets] = capped_targets(bend, self._stiffness, self._moment)
        state.set_value(self._desired, desired)


def arm_contact_properties(arm: ArmParams) -> ProximityProperties:
    """Point-contact material of the arm's body (stiffness, dissipation, friction).

    Give another body's geometry (a ball, say) the same kind of properties
    so the two meet by point contact.
    """
    properties = ProximityProperties()
    friction = CoulombFriction(arm.contact_friction, arm.contact_friction)
    AddContactMaterial(dissipation=arm.contact_dissipation_s_per_m,
                       point_stiffness=arm.contact_stiffness_n_per_m, friction=friction,
                       properties=properties)
    return properties


def segment_centres(arm: ArmParams, plant, context, segments) -> np.ndarray:
    """(S, 3) world positions of the segments' middles, the centres of their contact spheres."""
    middle = [0.0, 0.0, -arm.segment_length / 2]
    return np.array([plant.EvalBodyPoseInWorld(context, body).multiply(middle)
                     for body in segments])


def self_overlap(arm: ArmParams, centres) -> float:
    """Deepest overlap (m, >= 0) of the contact spheres of non-adjacent segments.

    Args:
        centres: (S, 3) or (T, S, 3) sphere centres (``segment_centres``).
    """
    centres = np.asarray(centres, dtype=float)
    gaps = np.linalg.norm(centres[..., :, None, :] - centres[..., None, :, :], axis=-1)
    count = centres.shape[-2]
    apart = np.triu(np.ones((count, count), dtype=bool), k=2)
    return float((arm.contact_diameter_cm * 1e-2 - gaps[..., apart]).max(initial=0.0))


def _add_self_contact(plant, scene_graph, arm: ArmParams, segments) -> None:
    properties = arm_contact_properties(arm)
    middle = RigidTransform([0, 0, -arm.segment_length / 2])
    radius = arm.contact_diameter_cm * 1e-2 / 2
    ids = [plant.RegisterCollisionGeometry(body, middle, Sphere(radius), f"contact_{i}",
                                           properties)
           for i, body in enumerate(segments)]
    manager = scene_graph.collision_filter_manager()
    for first, second in zip(ids[:-1], ids[1:]):
        manager.Apply(CollisionFilterDeclaration().ExcludeWithin(GeometrySet([first, second])))


def build_structure(plant, scene_graph, arm: ArmParams, damping: float):
    """Adds the arm's segments, joints, body PD actuators and contact geometry to ``plant``.

    Returns:
        (model instance, segment bodies mount to tip, joints in chain order).
    """
    model = plant.AddModelInstance(arm.name)
    length, radius = arm.segment_length, arm.body_radius
    hinge = SpatialInertia.SolidSphereWithMass(1e-4 * arm.segment_mass, radius / 4)
    parent = plant.world_frame()
    segments, joints = [], []
    for i in range(arm.segment_count):
        tip = arm.tip_mass_g * 1e-3 if i == arm.segment_count - 1 else 0.0
        axes = _joint_axes(arm)
        frame = parent
        for axis in axes[:-1]:
            link = plant.AddRigidBody(f"link_{i}_{axis}", model, hinge)
            joints.append(plant.AddJoint(RevoluteJoint(
                f"joint_{i}_{axis}", frame, link.body_frame(), _AXES[axis], damping)))
            frame = link.body_frame()
        body = plant.AddRigidBody(f"segment_{i}", model,
                                  _segment_inertia(arm.segment_mass, length, radius, tip))
        joints.append(plant.AddJoint(RevoluteJoint(
            f"joint_{i}_{axes[-1]}", frame, body.body_frame(), _AXES[axes[-1]], damping)))
        shape = RigidTransform([0, 0, -length / 2])
        plant.RegisterVisualGeometry(body, shape, Cylinder(radius, length), f"segment_{i}",
                                     np.array([0.85, 0.35, 0.25, 0.9]))
        if tip > 0:
            plant.RegisterVisualGeometry(body, RigidTransform([0, 0, -length]),
                                         Sphere(1.2 * radius), "tip_mass",
                                         np.array([0.2, 0.2, 0.2, 1.0]))
        segments.append(body)
        parent = plant.AddFrame(FixedOffsetFrame(f"bottom_{i}", body.body_frame(),
                                                 RigidTransform([0, 0, -length])))
    for joint in joints:
        twist = joint.name().endswith("_z")
        stiffness = (arm.torsional_stiffness if twist else arm.bending_stiffness) / length
        # With the magnitude cap, BodyMomentCap holds the moment, not the actuator.
        per_axis = not twist and arm.body_moment_cap == "per_axis"
        actuator = plant.AddJointActuator(f"{joint.name()}_body", joint,
                                          effort_limit=collapse_moment(arm) if per_axis
                                          else np.inf)
        actuator.set_controller_gains(PdControllerGains(p=stiffness, d=0.0))
    if arm.self_contact:
        _add_self_contact(plant, scene_graph, arm, segments)
    return model, segments, joints


def _modes(plant, context) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omegas, mode shapes as columns, mass matrix) about the hanging rest state, sorted."""
    mass = plant.CalcMassMatrix(context)
    n = plant.num_velocities()
    stiffness = np.zeros((n, n))
    h = 1e-6
    q0 = plant.GetPositions(context).copy()
    for j in range(n):
        for sign in (1.0, -1.0):
            q = q0.copy()
            q[j] += sign * h
            plant.SetPositions(context, q)
            tau = plant.CalcGravityGeneralizedForces(context)
            stiffness[:, j] -= sign * tau / (2 * h)
    plant.SetPositions(context, q0)
    for index in plant.GetJointActuatorIndices():
        actuator = plant.get_joint_actuator(index)
        v = actuator.joint().velocity_start()
        stiffness[v, v] += actuator.get_controller_gains().p
    values, vectors = np.linalg.eig(np.linalg.solve(mass, stiffness))
    order = np.argsort(values.real)
    return np.sqrt(values.real[order]), vectors[:, order].real, mass


def _structure_only(arm: ArmParams, damping: float):
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=arm.time_step_ms * 1e-3), builder)
    build_structure(plant, scene_graph, arm, damping)
    plant.Finalize()
    return plant, plant.CreateDefaultContext()


def joint_damping_for(arm: ArmParams) -> float:
    """Joint damping (N m s/rad) giving the first bending mode the arm's damping ratio."""
    omegas, shapes, mass = _modes(*_structure_only(arm, damping=0.0))
    shape = shapes[:, 0]
    return 2.0 * arm.damping_ratio * omegas[0] * float(shape @ mass @ shape) / float(shape @ shape)


def mode_shapes(arm: ArmParams, count: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """The first ``count`` modes at rest: (omegas in rad/s, backbone shapes (count, N + 1, 3)).

    Each shape is the backbone (segment ends, world frame) displaced along the
    mode, scaled so its largest displacement is 10 % of the arm's length.
    """
    plant, context = _structure_only(arm, damping=0.0)
    omegas, shapes, _ = _modes(plant, context)
    bodies = [plant.GetBodyByName(f"segment_{i}") for i in range(arm.segment_count)]

    def backbone(q):
        plant.SetPositions(context, q)
        ends = [plant.EvalBodyPoseInWorld(context, b).multiply([0, 0, -arm.segment_length])
                for b in bodies]
        return np.vstack([[0.0, 0.0, 0.0], ends])

    rest = backbone(np.zeros(plant.num_positions()))
    out = []
    for k in range(count):
        moved = backbone(1e-3 * shapes[:, k]) - rest
        scale = 0.1 * arm.length / max(np.abs(moved).max(), 1e-12)
        out.append(rest + scale * moved)
    return omegas[:count], np.array(out)


def first_mode(arm: ArmParams) -> tuple[float, float, float]:
    """(omega_1 in rad/s, its damping ratio, omega of the next distinct mode) at rest.

    The first two modes of an axisymmetric arm are the same bend in two
    planes; the "next" mode is the first one at a clearly higher frequency.
    """
    damping = joint_damping_for(arm)
    omegas, shapes, mass = _modes(*_structure_only(arm, damping=0.0))
    shape = shapes[:, 0]
    zeta = damping * float(shape @ shape) / (2 * omegas[0] * float(shape @ mass @ shape))
    higher = omegas[omegas > 1.2 * omegas[0]]
    return float(omegas[0]), zeta, float(higher[0]) if higher.size else float("nan")


def arm_plant_config(arm: ArmParams) -> MultibodyPlantConfig:
    """The arm's discrete plant: its step and solver, output ports not sampled."""
    return MultibodyPlantConfig(time_step=arm.time_step_ms * 1e-3,
                                discrete_contact_approximation=arm.discrete_contact_approximation,
                                use_sampled_output_ports=False)


def AddPneumaticArm(builder, arm: ArmParams, add_bodies=None, extra_force_inputs: int = 0,
                    muscle_forces: str = "generalized") -> PneumaticArm:
    """Adds the arm, its muscles and its rest-state PD targets to ``builder``.

    The muscles' ``duty`` and ``tip_force`` inputs are left for the caller.

    Args:
        add_bodies: optional ``f(plant)`` called before the plant is
            finalized, to add bodies of your own (a ball, say); what it returns
            is kept as ``PneumaticArm.extras``.
        extra_force_inputs: how many ExternallyAppliedSpatialForce sources
            the plant takes; their input ports are ``PneumaticArm.force_inputs``.
        muscle_forces: ``generalized`` (``MuscleActuation``, the arm's model)
            or ``spatial_reference`` (``SpatialMuscleReference`` at the plant
            step, the slower reference the tests and the bench compare with).
    """
    validate_arm(arm)
    if muscle_forces not in MUSCLE_FORCE_PATHS:
        raise ValueError(f"muscle_forces must be one of {MUSCLE_FORCE_PATHS}, "
                         f"got {muscle_forces!r}")
    damping = joint_damping_for(arm)
    plant, scene_graph = AddMultibodyPlant(arm_plant_config(arm), builder)
    model, segments, joints = build_structure(plant, scene_graph, arm, damping)
    extras = add_bodies(plant) if add_bodies is not None else None
    plant.Finalize()
    na = plant.num_actuated_dofs(model)
    axes = _joint_axes(arm)
    chain = [joints[i:i + len(axes)] for i in range(0, len(joints), len(axes))]
    if arm.body_moment_cap == "magnitude":
        # Actuators were added in joint order, one per joint: actuator j drives joints[j].
        order = {joint.index(): j for j, joint in enumerate(joints)}
        # The targets lag the state by up to one update, which damps a collapsed
        # joint by about K times that lag: update them at every plant step.
        targets = builder.AddSystem(BodyMomentCap(
            arm, [[row[0].position_start(), row[1].position_start()] for row in chain],
            [[order[row[0].index()], order[row[1].index()]] for row in chain],
            plant.num_multibody_states(), na, 1e-3 * arm.time_step_ms))
        targets.set_name("body_moment_cap")
        builder.Connect(plant.get_state_output_port(), targets.GetInputPort("state"))
    else:
        targets = builder.AddSystem(ConstantVectorSource(np.zeros(2 * na)))
        targets.set_name("straight_rest")
    builder.Connect(targets.get_output_port(), plant.get_desired_state_input_port(model))
    zero = builder.AddSystem(ConstantVectorSource(np.zeros(na)))
    builder.Connect(zero.get_output_port(), plant.get_actuation_input_port(model))
    spatial = []
    if muscle_forces == "generalized":
        kinematics = ChainKinematics(axes, arm.segment_length,
                                     [[j.position_start() for j in row] for row in chain])
        muscles = builder.AddSystem(MuscleActuation(
            arm, kinematics, [[j.velocity_start() for j in row] for row in chain],
            plant.num_positions(), plant.num_velocities()))
        builder.Connect(plant.get_state_output_port(), muscles.GetInputPort("state"))
        builder.Connect(muscles.GetOutputPort("generalized_force"),
                        plant.get_applied_generalized_force_input_port())
    else:
        muscles = builder.AddSystem(SpatialMuscleReference(arm, [b.index() for b in segments]))
        builder.Connect(plant.get_body_poses_output_port(), muscles.GetInputPort("body_poses"))
        spatial.append(muscles.GetOutputPort("spatial_forces"))
    muscles.set_name("muscles")
    force_inputs = []
    if spatial or extra_force_inputs > 0:
        mux = builder.AddSystem(ExternallyAppliedSpatialForceMultiplexer(
            len(spatial) + extra_force_inputs))
        mux.set_name("spatial_forces")
        for i, port in enumerate(spatial):
            builder.Connect(port, mux.get_input_port(i))
        builder.Connect(mux.get_output_port(), plant.get_applied_spatial_force_input_port())
        force_inputs = [mux.get_input_port(len(spatial) + i) for i in range(extra_force_inputs)]
    return PneumaticArm(plant, scene_graph, model, segments, joints, muscles, arm, extras,
                        force_inputs)
