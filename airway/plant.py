"""The airway as a deformable proxy in a planar MultibodyPlant.

``AddAirway(plant, geometry, anatomy, tissue)`` adds, before ``Finalize``:

* rigid walls (on a heavy environment body, ``plants.common.environment``):
  the palate, the oral floor and the posterior pharyngeal wall (PPW), which
  runs on as the esophagus' posterior wall;
* compliant bodies on spring-loaded joints (joint PD actuators, implicit in
  the discrete SAP solve, so stiff tissue stays stable at 2 ms steps):

  - the tongue base, with a ramp up to the oral floor, on a prismatic joint
    along the anterior normal n: in a collapsed cadaver it rests on the PPW
    with a preload and the device must wedge it open (the oral floor itself
    is held down by the mouthpiece or introducer, a wall);
  - the epiglottis, a flap on a revolute hinge with stiffness 3 E I / L and a
    rest tilt;
  - the larynx (party wall and anterior tracheal wall, one body) on a
    prismatic joint along n: opening a collapsed esophagus pushes it forward;
  - the arytenoid step on a prismatic joint along the PPW (pushed down), and
    the vocal cords' proxy on a prismatic joint along n (pushed open), both
    carried by the larynx.

Tissue bodies do not collide with each other or with the walls (their
springs and joint limits stand in for that), only with the device. Every
body is an extruded box in the sagittal plane, as the vine's obstacles are.
"""

import dataclasses as dc

import numpy as np
from pydrake.geometry import (
    AddContactMaterial,
    Box,
    CollisionFilterDeclaration,
    GeometrySet,
    ProximityProperties,
    Sphere,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import CoulombFriction
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    PdControllerGains,
    PrismaticJoint,
    RevoluteJoint,
    SpatialInertia,
)
from pydrake.systems.framework import BasicVector, LeafSystem
from pydrake.systems.primitives import ConstantVectorSource

from airway.anatomy import Anatomy, tongue_mass
from airway.geometry import AirwayGeometry, epiglottis_hinge_stiffness
from airway.tissue import Tissue
from plants.common.environment import AddEnvironmentBody
from plants.common.units import CM

_DEPTH = 0.2  # m, extent of every box out of the sagittal plane
_WALL = 1.0 * CM  # thickness of walls
_CORD_THICKNESS = 0.4 * CM
_FOLD_THICKNESS = 0.3 * CM
_RAMP_WIDTH = 1.5 * CM  # how far forward the reference tongue base's top reaches
_TONGUE_THICKNESS = 3.0 * CM  # of the reference tongue base, anterior of its face
_RAMP_ANGLE = np.deg2rad(20.0)  # of that ramp from the pharyngeal axis
_TISSUE_COLOR = np.array([0.85, 0.45, 0.45, 0.6])
_WALL_COLOR = np.array([0.7, 0.6, 0.55, 0.4])
_DAMPING_RATIO = 1.0
_MASS = {"epiglottis": 0.003, "larynx": 0.05, "arytenoid": 0.005, "cords": 0.003}


@dc.dataclass
class Airway:
    """Handles to what ``AddAirway`` built, and the rest positions of its joints."""

    geometry: AirwayGeometry
    model: object
    joints: dict
    rest: dict
    geometries: list
    plant: object = None
    fold: object = None

    def connect(self, builder) -> None:
        """Wires the joints' rest targets and zero feed-forward; filters tissue-tissue contact."""
        plant = self.plant
        na = plant.num_actuated_dofs(self.model)
        order = [self.joints[k] for k in ("tongue", "epiglottis", "larynx", "arytenoid", "cords")]
        target = np.concatenate([[self.rest[j.name()] for j in order], np.zeros(len(order))])
        rest = builder.AddSystem(ConstantVectorSource(target))
        rest.set_name("airway_rest")
        builder.Connect(rest.get_output_port(), plant.get_desired_state_input_port(self.model))
        zero = builder.AddSystem(ConstantVectorSource(np.zeros(na)))
        builder.Connect(zero.get_output_port(), plant.get_actuation_input_port(self.model))
        scene_graph = builder.GetSubsystemByName("scene_graph")
        scene_graph.collision_filter_manager().Apply(
            CollisionFilterDeclaration().ExcludeWithin(GeometrySet(self.geometries)))

    def positions(self, plant, plant_context) -> dict:
        """Joint positions by name (m or rad)."""
        q = plant.GetPositions(plant_context)
        return {name: float(q[j.position_start()]) for name, j in self.joints.items()}

    def set_positions(self, plant, plant_context, values: dict) -> None:
        q = plant.GetPositions(plant_context).copy()
        for name, value in values.items():
            q[self.joints[name].position_start()] = value
        plant.SetPositions(plant_context, q)

    def epiglottis_tilt(self, plant, plant_context) -> float:
        """Posterior tilt (rad) of the epiglottis from the pharyngeal axis."""
        return -float(plant.GetPositions(plant_context)[self.joints["epiglottis"].position_start()])

    def larynx_shift(self, plant, plant_context) -> float:
        return float(plant.GetPositions(plant_context)[self.joints["larynx"].position_start()])


def _properties(tissue: Tissue, dissipation: float = 5.0) -> ProximityProperties:
    props = ProximityProperties()
    AddContactMaterial(dissipation, tissue.contact_stiffness_n_per_m,
                       CoulombFriction(tissue.friction, tissue.friction), props)
    return props


def _frame(g: AirwayGeometry, a: float, b: float) -> RigidTransform:
    """The pharynx frame moved to (a, b): x along u (down the PPW), y along -n, z out of plane."""
    R = RotationMatrix.MakeZRotation(g.heading())
    return RigidTransform(R, np.append(g.point(a, b), 0.0))


def _box_pose_local(g: AirwayGeometry, a0, a1, b0, b1) -> tuple[RigidTransform, Box]:
    """A box spanning [a0, a1] x [b0, b1] in pharynx coordinates, posed in the pharynx frame."""
    # The pharynx frame's x axis is u and its y axis is R(90 deg) u = -n, so a point
    # (a, b) sits at (a, -b) in it.
    center = np.array([(a0 + a1) / 2, -(b0 + b1) / 2, 0.0])
    return RigidTransform(center), Box(abs(a1 - a0), abs(b1 - b0), _DEPTH)


def AddAirway(plant, geometry: AirwayGeometry, anatomy: Anatomy, tissue: Tissue,
              static_body=None, fold_lever: float | None = None) -> Airway:
    """Adds the airway's walls and compliant tissue bodies to ``plant`` (not finalized).

    Call ``Airway.connect(builder)`` after ``plant.Finalize()``; ``AddVineRobot``
    does both when given ``add_bodies=airway_adder(...)``.

    Args:
        static_body: optional ``(points, radius)``: a device body grown in an
            earlier stage, now still, as spheres on the walls' body (N, 2
            points in m). Tissue rests on it. Spheres, because Drake's point
            contact between boxes and cylinders or boxes is not dependable.
        fold_lever: optional length (m) of the glossoepiglottic fold, the
            vallecula's floor, as a lever on the epiglottis: it leaves the
            hinge perpendicular to the flap toward the tongue base, so a
            push down into the vallecula turns the flap up (anteriorly).
            Its collision geometry is ``Airway.fold``.
    """
    g = geometry
    model = plant.AddModelInstance("airway")
    props = _properties(tissue)
    geometries = []
    X_WP = _frame(g, 0.0, 0.0)  # pharynx frame at the corner
    half = g.oral_half_height
    bottom = g.a_cords + g.lower_length

    def register(body, X_BG, box, name, color):
        geometries.append(plant.RegisterCollisionGeometry(body, X_BG, box, name, props))
        plant.RegisterVisualGeometry(body, X_BG, box, name, color)

    joints, rest = {}, {}

    def add_prismatic(name, parent_frame, X_PF, axis, mass, lower, upper, stiffness, target):
        body = plant.AddRigidBody(name, model, SpatialInertia.SolidSphereWithMass(mass, 0.01))
        frame = plant.AddFrame(FixedOffsetFrame(f"{name}_frame", parent_frame, X_PF))
        joint = plant.AddJoint(PrismaticJoint(f"{name}_joint", frame, body.body_frame(), axis,
                                              pos_lower_limit=lower, pos_upper_limit=upper))
        _servo(plant, joint, stiffness, mass, target, joints, rest, name)
        return body

    # Tongue: its face (the base, along the PPW) at b = q; dorsum along the oral floor.
    # Its mass and size follow its volume (tongue_mass, g.tongue_scale); its preload,
    # the collapsed tongue's weight on the PPW, is the tissue's (sample_cadaver scales it).
    k_t = tissue.tongue_stiffness_n_per_m
    tongue = add_prismatic("tongue", plant.world_frame(), X_WP, [0, -1, 0], tongue_mass(anatomy),
                           0.0, 2.0 * g.gap_open + 2 * CM, k_t,
                           g.tongue_rest - tissue.tongue_preload_n / k_t)
    # The tongue base curves up into the oral floor: a ramp from the top of
    # its face up to the floor, _RAMP_ANGLE from the pharyngeal axis, so a
    # body pressing down into the slit between it and the PPW wedges the
    # tongue forward (a blunt, rounded top would take the push on its joint).
    # The face ends at the vallecula's rim, g.a_vallecula; a bigger tongue
    # reaches further forward and is thicker (both scale with its size).
    bottom_of_base = g.a_vallecula
    width = _RAMP_WIDTH * g.tongue_scale
    drop = float(np.clip(width / np.tan(_RAMP_ANGLE), 0.2 * CM, bottom_of_base - half - 0.2 * CM))
    thickness = _TONGUE_THICKNESS * g.tongue_scale
    X, box = _box_pose_local(g, half + drop, bottom_of_base, 0.0, thickness)
    register(tongue, X, box, "tongue_base", _TISSUE_COLOR)
    angle = np.arctan2(width, drop)  # of the ramp face from the axis, in (a, b)
    # centre: the face's midpoint moved half a wall into the tongue, (+a, +b)
    ramp_mid = np.array([half + drop / 2, width / 2]) + 0.5 * _WALL * np.array(
        [np.sin(angle), np.cos(angle)])
    # In the pharynx frame (x = a, y = -b) the face runs along (-drop, -width).
    register(tongue, RigidTransform(RotationMatrix.MakeZRotation(angle),
                                    [ramp_mid[0], -ramp_mid[1], 0.0]),
             Box(np.hypot(width, drop), _WALL, _DEPTH), "tongue_ramp", _TISSUE_COLOR)

    # Epiglottis: hinge at (a_hinge, b_hinge); body x axis from hinge to tip; q = -tilt.
    k_e = epiglottis_hinge_stiffness(anatomy, tissue)
    epi = plant.AddRigidBody("epiglottis", model,
                             SpatialInertia.SolidSphereWithMass(_MASS["epiglottis"], 0.005))
    X_WH = RigidTransform(RotationMatrix.MakeZRotation(g.heading() + np.pi),
                          np.append(g.point(g.a_hinge, g.b_hinge), 0.0))
    hinge = plant.AddFrame(FixedOffsetFrame("epiglottis_hinge", plant.world_frame(), X_WH))
    # Lifted by its fold, the flap comes to rest upright against the tongue
    # base (tissue bodies do not touch each other, so the joint stops it).
    lift_stop = 0.0 if fold_lever is not None else np.deg2rad(40)
    joint = plant.AddJoint(RevoluteJoint("epiglottis_joint", hinge, epi.body_frame(), [0, 0, 1],
                                         pos_lower_limit=-np.deg2rad(130),
                                         pos_upper_limit=lift_stop))
    _servo(plant, joint, k_e, _MASS["epiglottis"] * g.epiglottis_length**2, -g.epiglottis_rest,
           joints, rest, "epiglottis")
    length = g.epiglottis_length
    register(epi, RigidTransform([length / 2, 0, 0]),
             Box(length, max(g.epiglottis_thickness, 2e-3), _DEPTH), "epiglottis", _TISSUE_COLOR)
    fold = None
    if fold_lever is not None:
        # The flap runs along the body's x; its +y is the flap turned 90 deg
        # toward the tongue base (anterior), where the fold lies.
        register(epi, RigidTransform([0, fold_lever / 2, 0]),
                 Box(_FOLD_THICKNESS, fold_lever, _DEPTH), "glossoepiglottic_fold", _TISSUE_COLOR)
        fold = geometries[-1]

    # Larynx: party wall (b in [e, e + w]) and anterior tracheal wall, from the arytenoid down.
    larynx = add_prismatic("larynx", plant.world_frame(), X_WP, [0, -1, 0], _MASS["larynx"],
                           -g.esophagus_open, 3 * CM, tissue.larynx_stiffness_n_per_m, 0.0)
    e, w = g.esophagus_open, g.party_wall
    X, box = _box_pose_local(g, g.a_arytenoid + 0.4 * CM, bottom, e, e + w)
    register(larynx, X, box, "party_wall", _TISSUE_COLOR)
    front = g.trachea_anterior
    X, box = _box_pose_local(g, g.a_hinge + 0.4 * CM, bottom, front, front + _WALL)
    register(larynx, X, box, "trachea_anterior", _WALL_COLOR)
    # Arytenoid step: the party wall's top, pushed down along u.
    X_LA = RigidTransform()
    aryt = add_prismatic("arytenoid", larynx.body_frame(), X_LA, [1, 0, 0], _MASS["arytenoid"],
                         -0.2 * CM, 2.0 * CM, tissue.arytenoid_stiffness_n_per_m, 0.0)
    # Its top slopes down toward the trachea (the arytenoids are rounded), so
    # a body landing on it slides forward into the inlet or pushes it down.
    h = anatomy.arytenoid_height_cm * CM
    X, box = _box_pose_local(g, g.a_arytenoid, g.a_arytenoid + 0.4 * CM, e, e + w)
    register(aryt, X, box, "arytenoid", _TISSUE_COLOR)
    angle = np.arctan2(w, h)  # the top face runs along (h, w) in (a, b)
    mid = np.array([g.a_arytenoid - h / 2, e + w / 2]) + 0.5 * _CORD_THICKNESS * np.array(
        [np.sin(angle), -np.cos(angle)])
    register(aryt, RigidTransform(RotationMatrix.MakeZRotation(-angle), [mid[0], -mid[1], 0.0]),
             Box(np.hypot(h, w), _CORD_THICKNESS, _DEPTH), "arytenoid_top", _TISSUE_COLOR)
    # Cords: protrude from the anterior wall, leaving cord_gap to the posterior wall.
    cords = add_prismatic("cords", larynx.body_frame(), RigidTransform(), [0, -1, 0],
                          _MASS["cords"], 0.0, g.trachea_diameter, tissue.cord_stiffness_n_per_m,
                          0.0)
    # The cords close the glottis like a funnel: a 45 deg face from the
    # anterior wall down to the opening they leave, so a body pressing down
    # into them pushes them apart (here: forward).
    open_b = g.trachea_posterior + min(g.cord_gap, g.trachea_diameter)
    reach = front - open_b
    if reach > 1e-4:
        mid = np.array([g.a_cords - reach / 2, open_b + reach / 2])
        mid = mid + 0.5 * _CORD_THICKNESS * np.array([1.0, 1.0]) / np.sqrt(2)
        register(cords, RigidTransform(RotationMatrix.MakeZRotation(np.pi / 4),
                                       [mid[0], -mid[1], 0.0]),
                 Box(reach * np.sqrt(2), _CORD_THICKNESS, _DEPTH), "cords", _TISSUE_COLOR)
    # The walls hang on an environment body, not the world: the vine driver
    # locks joints, and Drake 1.51's locking contact filter misreads world
    # geometry (plants.common.environment).
    world = AddEnvironmentBody(plant, "airway_walls")
    # Walls: the PPW (behind b = 0) from above the oral axis to the bottom, and the palate.
    X, box = _box_pose_local(g, -3 * CM, bottom, -_WALL, 0.0)
    register(world, X_WP @ X, box, "ppw", _WALL_COLOR)
    palate = RigidTransform([g.oral_depth / 2 + 0.25 * CM, half + _WALL / 2, 0.0])
    register(world, palate, Box(g.oral_depth - 0.5 * CM, _WALL, _DEPTH), "palate", _WALL_COLOR)
    # The oral floor (tongue dorsum), held down by the mouthpiece or introducer
    # up to where the open pharynx would begin; only the tongue base collapses.
    floor_end = g.oral_depth - g.gap_open
    floor = RigidTransform([floor_end / 2 + 0.25 * CM, -half - _WALL / 2, 0.0])
    register(world, floor, Box(floor_end - 0.5 * CM, _WALL, _DEPTH), "oral_floor", _WALL_COLOR)

    if static_body is not None:
        points, radius = static_body
        for i, p in enumerate(np.asarray(points, float)):
            X = RigidTransform(np.append(p, 0.0))
            plant.RegisterCollisionGeometry(world, X, Sphere(radius), f"placed_{i}", props)
            plant.RegisterVisualGeometry(world, X, Sphere(radius), f"placed_{i}",
                                         np.array([0.9, 0.75, 0.4, 0.8]))

    return Airway(geometry=g, model=model, joints=joints, rest=rest, geometries=geometries,
                  plant=plant, fold=fold)


def _servo(plant, joint, stiffness, inertia, target, joints, rest, name):
    """A joint PD actuator: the tissue's spring (implicit in SAP) toward ``target``."""
    actuator = plant.AddJointActuator(f"{name}_spring", joint, effort_limit=1e4)
    damping = 2 * _DAMPING_RATIO * np.sqrt(stiffness * inertia)
    actuator.set_controller_gains(PdControllerGains(p=stiffness, d=damping))
    if isinstance(joint, RevoluteJoint):
        joint.set_default_angle(float(np.clip(target, joint.position_lower_limits()[0],
                                              joint.position_upper_limits()[0])))
    else:
        joint.set_default_translation(float(np.clip(target, joint.position_lower_limits()[0],
                                                    joint.position_upper_limits()[0])))
    joints[name] = joint
    rest[joint.name()] = float(target)


def airway_adder(geometry: AirwayGeometry, anatomy: Anatomy, tissue: Tissue, static_body=None,
                 fold_lever: float | None = None):
    """An ``add_bodies`` hook for ``AddVineRobot`` that adds this airway."""
    return lambda plant, builder: AddAirway(plant, geometry, anatomy, tissue, static_body,
                                            fold_lever)


# -- design 2: the introducer and the bi-stable assembly -----------------------

# The hand's compliance [U]: 1 cm behind where the hand has got to, it pushes 5 N; damped
# near critically for a tool and hand of a few hundred grams.
_HAND_STIFFNESS = 500.0  # N/m
_HAND_DAMPING = 20.0  # N s/m


@dc.dataclass
class Design2Tools:
    """Handles to what ``AddDesign2Tools`` built.

    Attributes:
        introducer: prismatic joint along the PPW; its position is the tip's
            depth ``a`` (m) below the oral axis.
        slide: prismatic joint of the assembly along the PPW (its depth ``a``, m).
        lateral: prismatic joint of the assembly toward the tongue base (its
            distance ``b`` anterior of the PPW, m), sprung to the track.
        introducer_geometry, assembly_geometry: their collision geometries.
        radius: of both tools' rounded tips (m).
    """

    model: object
    introducer: object
    slide: object
    lateral: object
    introducer_geometry: object
    assembly_geometry: object
    radius: float

    def tips(self, plant, plant_context) -> np.ndarray:
        """World (x, y) (m) of the introducer's and the assembly's tips, (2, 2)."""
        return np.array([plant.EvalBodyPoseInWorld(plant_context, j.child_body()).translation()[:2]
                         for j in (self.introducer, self.lateral)])


def AddDesign2Tools(plant, g: AirwayGeometry, tissue: Tissue, radius: float, mass: float,
                    stop: float, reach: float, track_stiffness: float) -> Design2Tools:
    """Adds design 2's introducer and assembly to ``plant`` in airway ``g`` (not finalized).

    The seating locks joints to hold a tool, so the walls ``AddAirway`` adds
    must not be world geometry (see ``plants.common.environment``); they are not.

    The introducer's rounded tip slides down the posterior pharyngeal wall
    from the oral axis to its stop (the handle's flange at the incisors); the
    assembly then slides down from the oral axis along its track (held on it
    by a spring of ``track_stiffness``, a joint PD actuator whose target a
    ``HandDrive`` sets), wedging the tongue base forward. Both touch every
    tissue body and wall, not each other.

    Args:
        radius: of both tools' tips (m).
        mass: of each tool (kg).
        stop: the introducer's travel (m below the oral axis).
        reach: the assembly's travel (m below the oral axis).
        track_stiffness: N/m.
    """
    model = plant.AddModelInstance("design2_tools")
    plant.gravity_field().set_enabled(model, False)  # the hand carries the tools' weight
    props = _properties(tissue)
    clear = radius + 0.05 * CM  # a tip just clear of the PPW
    wall_axis = plant.AddFrame(FixedOffsetFrame("tools_axis", plant.world_frame(),
                                                _frame(g, 0.0, 0.0)))
    introducer_axis = plant.AddFrame(FixedOffsetFrame("introducer_axis", plant.world_frame(),
                                                      _frame(g, 0.0, clear)))
    introducer = plant.AddRigidBody("introducer", model,
                                    SpatialInertia.SolidSphereWithMass(mass, radius))
    carriage = plant.AddRigidBody("assembly_carriage", model,
                                  SpatialInertia.SolidSphereWithMass(0.5 * mass, radius))
    assembly = plant.AddRigidBody("assembly", model,
                                  SpatialInertia.SolidSphereWithMass(0.5 * mass, radius))
    joint = plant.AddJoint(PrismaticJoint("introducer_joint", introducer_axis,
                                          introducer.body_frame(), [1, 0, 0],
                                          pos_lower_limit=0.0, pos_upper_limit=stop))
    slide = plant.AddJoint(PrismaticJoint("assembly_slide_joint", wall_axis,
                                          carriage.body_frame(), [1, 0, 0],
                                          pos_lower_limit=0.0, pos_upper_limit=reach))
    # The frame's y axis is -n: toward the tongue base is -y.
    lateral = plant.AddJoint(PrismaticJoint("assembly_lateral_joint", carriage.body_frame(),
                                            assembly.body_frame(), [0, -1, 0],
                                            pos_lower_limit=clear,
                                            pos_upper_limit=g.gap_open + 2 * CM))
    actuator = plant.AddJointActuator("assembly_track", lateral, effort_limit=1e4)
    damping = 2 * _DAMPING_RATIO * np.sqrt(track_stiffness * 0.5 * mass)
    actuator.set_controller_gains(PdControllerGains(p=track_stiffness, d=damping))
    lateral.set_default_translation(clear)
    color = np.array([0.3, 0.5, 0.8, 0.9])
    ids = []
    for body, name in ((introducer, "introducer_tip"), (assembly, "assembly_tip")):
        ids.append(plant.RegisterCollisionGeometry(body, RigidTransform(), Sphere(radius), name,
                                                   props))
        plant.RegisterVisualGeometry(body, RigidTransform(), Sphere(radius), name, color)
    return Design2Tools(model=model, introducer=joint, slide=slide, lateral=lateral,
                        introducer_geometry=ids[0], assembly_geometry=ids[1], radius=radius)


class HandDrive(LeafSystem):
    """The provider's hand pushing design 2's tools, force-limited.

    The hand advances at ``speed`` from where its tool was when the push
    began and drags the tool along through its own compliance (``stiffness``
    and ``damping``, N/m and N s/m); the push never exceeds ``limit`` (N) and
    never pulls. Phase 0 pushes the introducer down the PPW; phase 1 (the
    introducer now held) pushes the assembly along its track, at most the
    assembly's snap force ``snap`` (N), which the bi-stable element passes no
    more than; the hand's aim error ``aim`` (rad, + toward the tongue base)
    tilts that push off the track. Start a push with ``start``.

    Input port ``state``: the plant's state. Output ports
    ``generalized_force`` (for the plant's applied generalized force input)
    and ``track`` (the assembly's desired lateral state [b (m), 0]: the track
    at the assembly's depth, piecewise linear through ``track_b`` over
    ``track_rise``, for the tools model's desired state input).
    """

    def __init__(self, plant, tools: Design2Tools, limit: float, speed: float, aim: float,
                 snap: float, track_b, track_rise, stiffness: float = _HAND_STIFFNESS,
                 damping: float = _HAND_DAMPING):
        super().__init__()
        for name, value in (("limit", limit), ("speed", speed), ("snap", snap),
                            ("stiffness", stiffness), ("damping", damping)):
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f"HandDrive {name} must be finite and > 0, got {value!r}")
        self._nq, self._nv = plant.num_positions(), plant.num_velocities()
        self._joints = (tools.introducer, tools.slide)
        self._lateral = tools.lateral.velocity_start()
        self._q_slide = tools.slide.position_start()
        self._limit, self._speed, self._aim = float(limit), float(speed), float(aim)
        self._snap, self._k, self._c = float(snap), float(stiffness), float(damping)
        self._track_b, self._track_rise = np.asarray(track_b, float), np.asarray(track_rise, float)
        self.DeclareVectorInputPort("state", self._nq + self._nv)
        # [phase, time the push began (s), the tool's position then (m)]
        self._push = self.DeclareNumericParameter(BasicVector([0.0, 0.0, 0.0]))
        self.DeclareVectorOutputPort("generalized_force", self._nv, self._calc_force)
        self.DeclareVectorOutputPort("track", 2, self._calc_track)

    def start(self, context, phase: int) -> None:
        """Begins pushing the introducer (phase 0) or the assembly (phase 1) from here, now."""
        if phase not in (0, 1):
            raise ValueError(f"phase must be 0 (introducer) or 1 (assembly), got {phase!r}")
        q = self.get_input_port().Eval(context)[: self._nq]
        start = q[self._joints[phase].position_start()]
        context.get_mutable_numeric_parameter(self._push).SetFromVector(
            [float(phase), context.get_time(), float(start)])

    def cap(self, context) -> float:
        """The most the hand pushes (N) in the current phase."""
        phase = context.get_numeric_parameter(self._push).GetAtIndex(0)
        return self._limit if phase == 0 else min(self._limit, self._snap)

    def push(self, context) -> float:
        """The push (N) the hand applies now, along the driven tool."""
        phase, t0, x0 = context.get_numeric_parameter(self._push).get_value()
        joint = self._joints[int(phase)]
        x = self.get_input_port().Eval(context)
        stretch = x0 + self._speed * (context.get_time() - t0) - x[joint.position_start()]
        rate = self._speed - x[self._nq + joint.velocity_start()]
        return float(min(max(self._k * stretch + self._c * rate, 0.0), self.cap(context)))

    def _calc_force(self, context, output) -> None:
        force = np.zeros(self._nv)
        push = self.push(context)
        phase = int(context.get_numeric_parameter(self._push).GetAtIndex(0))
        if phase == 0:
            force[self._joints[0].velocity_start()] = push
        else:
            force[self._joints[1].velocity_start()] = push * np.cos(self._aim)
            force[self._lateral] = push * np.sin(self._aim)
        output.SetFromVector(force)

    def _calc_track(self, context, output) -> None:
        a = self.get_input_port().Eval(context)[self._q_slide]
        output.SetFromVector([float(np.interp(a, self._track_rise, self._track_b)), 0.0])


@dc.dataclass
class Design2Exit:
    """Handles to what ``AddDesign2Exit`` built.

    Attributes:
        model: its model instance (two PD-driven joints: its desired state
            input takes [a, b, a rate, b rate]).
        joints: prismatic joints of the exit's depth ``a`` and its distance
            ``b`` anterior of the posterior pharyngeal wall (m).
        geometry: the exit's collision geometry.
        park: (a, b) (m) where it waits, clear of the airway, until the snap.
        stiffness: of the pull toward the target (N/m).
        force_limit: the most the pull gives (N).
    """

    model: object
    joints: tuple
    geometry: object
    park: tuple
    stiffness: float
    force_limit: float

    def at_limit(self, target, here) -> bool:
        """Whether the pull toward ``target`` from ``here`` ((a, b), m) is at its limit."""
        gap = np.asarray(target, float) - np.asarray(here, float)
        return bool(np.linalg.norm(gap) * self.stiffness >= self.force_limit)

    def position(self, plant, plant_context) -> np.ndarray:
        """(a, b) (m) of the exit in pharynx coordinates."""
        return np.array([j.get_translation(plant_context) for j in self.joints])

    def place(self, plant, plant_context, ab) -> None:
        """Puts the exit at (a, b) (m), at rest."""
        for joint, value in zip(self.joints, ab):
            joint.set_translation(plant_context, float(value))
            joint.set_translation_rate(plant_context, 0.0)


def AddDesign2Exit(plant, g: AirwayGeometry, tissue: Tissue, radius: float, mass: float,
                   force_limit: float) -> Design2Exit:
    """Adds the sheath's exit on design 2's assembly: a ball of the sheath's ``radius``.

    The bi-stable element's snap carries the exit from the assembly down past
    the epiglottis to where the sheath leaves it. Here the exit is a body on
    two prismatic joints in the sagittal plane, pulled toward a moving target
    (``ExitPath``) by joint PD actuators with the hand's stiffness and damping,
    each limited so the pull never exceeds ``force_limit`` (N); it touches the
    tissue and the walls, so a flap lying against the posterior wall blocks it
    or is pushed by it. It waits at ``park``, clear of the airway, until the snap.
    """
    model = plant.AddModelInstance("design2_exit")
    plant.gravity_field().set_enabled(model, False)
    axis = plant.AddFrame(FixedOffsetFrame("exit_axis", plant.world_frame(), _frame(g, 0.0, 0.0)))
    carriage = plant.AddRigidBody("exit_carriage", model,
                                  SpatialInertia.SolidSphereWithMass(0.5 * mass, radius))
    ball = plant.AddRigidBody("sheath_exit", model,
                              SpatialInertia.SolidSphereWithMass(0.5 * mass, radius))
    park = (-4.0 * CM, 3.0 * CM)  # above the oral axis and the palate
    along = plant.AddJoint(PrismaticJoint("exit_a_joint", axis, carriage.body_frame(), [1, 0, 0],
                                          pos_lower_limit=-0.1, pos_upper_limit=0.3))
    # The frame's y axis is -n, so a translation along -y is one toward the tongue base.
    across = plant.AddJoint(PrismaticJoint("exit_b_joint", carriage.body_frame(),
                                           ball.body_frame(), [0, -1, 0],
                                           pos_lower_limit=-0.1, pos_upper_limit=0.1))
    for joint, start in ((along, park[0]), (across, park[1])):
        actuator = plant.AddJointActuator(f"{joint.name()}_pull", joint,
                                          effort_limit=force_limit / np.sqrt(2.0))
        actuator.set_controller_gains(PdControllerGains(p=_HAND_STIFFNESS, d=_HAND_DAMPING))
        joint.set_default_translation(start)
    props = _properties(tissue)
    geometry = plant.RegisterCollisionGeometry(ball, RigidTransform(), Sphere(radius),
                                               "sheath_exit", props)
    plant.RegisterVisualGeometry(ball, RigidTransform(), Sphere(radius), "sheath_exit",
                                 np.array([0.95, 0.8, 0.3, 0.9]))
    return Design2Exit(model=model, joints=(along, across), geometry=geometry, park=park,
                       stiffness=_HAND_STIFFNESS, force_limit=force_limit)


class ExitPath(LeafSystem):
    """The target the sheath's exit is pulled toward: parked, then along a path.

    Output port ``desired_state``: [a, b, a rate, b rate] (m, m/s) for the
    exit model's desired state input. Until ``start`` it is the park at rest;
    from ``start`` on, a point moving at ``speed`` (m/s) along the polyline
    through the given (a, b) points, then resting at its end.
    """

    def __init__(self, park, speed: float, points: int = 3):
        super().__init__()
        if not np.isfinite(speed) or speed <= 0:
            raise ValueError(f"ExitPath speed must be finite and > 0, got {speed!r}")
        self._speed, self._n = float(speed), int(points)
        # [start time (NaN: parked), then the path's points a0, b0, a1, b1, ...]
        self._path = self.DeclareNumericParameter(BasicVector(
            np.concatenate([[np.nan], np.tile(np.asarray(park, float), self._n)])))
        self.DeclareVectorOutputPort("desired_state", 4, self._calc)

    def start(self, context, points) -> None:
        """Sets the path (``points`` (a, b) pairs, m) and starts it now."""
        points = np.asarray(points, float)
        if points.shape != (self._n, 2):
            raise ValueError(f"ExitPath points must be {self._n} (a, b) pairs, got shape "
                             f"{points.shape}")
        context.get_mutable_numeric_parameter(self._path).SetFromVector(
            np.concatenate([[context.get_time()], points.ravel()]))

    def target(self, context) -> tuple[np.ndarray, np.ndarray, bool]:
        """(position, velocity, whether the target has reached the path's end) now."""
        values = context.get_numeric_parameter(self._path).get_value()
        points = values[1:].reshape(self._n, 2)
        if np.isnan(values[0]):
            return points[0], np.zeros(2), False
        steps = np.diff(points, axis=0)
        lengths = np.linalg.norm(steps, axis=1)
        s = self._speed * (context.get_time() - values[0])
        for p, step, length in zip(points[:-1], steps, lengths):
            if s < length:
                direction = step / length
                return p + s * direction, self._speed * direction, False
            s -= length
        return points[-1], np.zeros(2), True

    def _calc(self, context, output) -> None:
        position, velocity, _ = self.target(context)
        output.SetFromVector(np.concatenate([position, velocity]))
