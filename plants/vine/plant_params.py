"""Parameters of the Drake vine-robot plant and of a scenario it runs (YAML units in names)."""

import dataclasses as dc
from pathlib import Path
from typing import Optional

import numpy as np
from pydrake.common.yaml import yaml_load, yaml_load_typed

from plants.common.units import CM, KPA
from plants.common.validation import (
    require_finite,
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
)
from plants.vine.body import EvertingBody, validate_body
from plants.vine.path import PathSpec, compile_path

ROBOTS_FILE = Path(__file__).parent / "robots.yaml"
REEL_PLACEMENTS = ("base", "srm")
REEL_MODES = ("out", "lock", "in")
OBSTACLE_KINDS = ("peg", "box")


@dc.dataclass
class SrmParams:
    """The steering-reeling mechanism (Sec. 3.5.2, 3.6.3).

    Attributes:
        proximal_cm, distal_cm: lengths of its two rigid parts.
        friction_force_n: F_fric between the SRM and the skin.
        inversion_force_n: F_I to start inverting the skin.
        hinge_limits_deg: [negative, positive] hinge limits.
        motor_torque_nm: hinge motor torque limit.
        motor_gain_nm_per_rad: stiffness of the hinge's position servo.
        hinge_speed_deg_per_s: the servo's slew rate.
        reel_torque_nm: reel motor torque limit.
        spool_radius_mm: reel radius when full, for the reel's pull.
        advance_damping_n_s_per_m: drag that sets how fast the SRM is pulled
            forward once eq. 3.9's threshold is passed.
    """

    proximal_cm: float = 8.0
    distal_cm: float = 15.0
    friction_force_n: float = 0.65
    inversion_force_n: float = 0.30
    hinge_limits_deg: list[float] = dc.field(default_factory=lambda: [-105.0, 120.0])
    motor_torque_nm: float = 2.5
    motor_gain_nm_per_rad: float = 20.0
    hinge_speed_deg_per_s: float = 90.0
    reel_torque_nm: float = 2.5
    spool_radius_mm: float = 21.0
    advance_damping_n_s_per_m: float = 20.0


@dc.dataclass
class VinePlantParams(EvertingBody):
    """The planar vine robot: an everting body cut into Drake segments.

    The body's own numbers (diameter, Y, C, mu_c, phi, EI) are those of
    ``EvertingBody``; the fields here are the plant's.

    Attributes:
        segment_count: pre-allocated segments (> 0).
        segment_length_cm: length of each segment when full.
        segment_mass_g: mass per segment. The skin and air weigh far less;
            the mass is raised so that the 1 ms discrete step is stable. The
            growth is quasi-static, so it sets transients only.
        bend_damping_ratio: damping of each bend joint relative to critical
            for the inertia of the full chain beyond it.
        wrinkling_pressure_kpa: pressure of the wrinkling-moment cap pi P r^3
            (eq. 2.4) until a pressure is first set: ``VineSimulation.set_pressure``
            moves the cap with the live internal pressure
            (``VineRobot.set_wrinkling_pressure``).
        wall_friction: Coulomb friction between the body and obstacles.
        contact_stiffness_n_per_m: point-contact stiffness of body-obstacle
            contact (an inflated body is stiff against a local dent).
        contact_dissipation_s_per_m: Hunt-Crossley dissipation of contact.
        time_step_ms: discrete step of the MultibodyPlant (SAP).
        reel: ``base`` (tail from a base reel) or ``srm`` (reel in the SRM).
        base_pull_n: largest pull of a base reel's motor when retracting.
        retraction_margin: a retracting reel pulls this many times the
            inversion resistance P A / 2 + F_I (eq. 3.5), up to what its motor
            can give; the excess sets the retraction speed through the tip's
            damping.
        srm: the SRM, used when ``reel`` is ``srm``.
    """

    segment_count: int = 30
    segment_length_cm: float = 2.0
    segment_mass_g: float = 0.5
    bend_damping_ratio: float = 1.0
    wrinkling_pressure_kpa: float = 10.0
    wall_friction: float = 0.3
    contact_stiffness_n_per_m: float = 2.0e4
    contact_dissipation_s_per_m: float = 5.0
    time_step_ms: float = 1.0
    reel: str = "base"
    base_pull_n: float = 20.0
    retraction_margin: float = 1.2
    srm: SrmParams = dc.field(default_factory=SrmParams)

    # SI views -----------------------------------------------------------
    @property
    def segment_length(self) -> float:
        return self.segment_length_cm * CM

    @property
    def wrinkling_moment(self) -> float:
        return np.pi * self.wrinkling_pressure_kpa * KPA * self.radius**3


def load_vine_robot(name: str, filename: str | Path | None = None) -> VinePlantParams:
    """The named robot of ``filename`` (default: the package's ``robots.yaml``), checked.

    Raises:
        ValueError: ``name`` is not in the file (the message lists the names),
            the entry has a key ``VinePlantParams`` does not know, or a value
            fails ``validate_plant_params`` (the message names ``name.key``).
    """
    filename = str(filename or ROBOTS_FILE)
    names = sorted(yaml_load(filename=filename))
    if name not in names:
        raise ValueError(f"robot {name!r} is not in {filename}; it has {names}")
    try:
        robot = yaml_load_typed(schema=VinePlantParams, filename=filename, child_name=name)
    except RuntimeError as err:   # pydrake's message for unknown keys and wrong types
        raise ValueError(f"{filename}: robot {name!r}: {err}") from None
    try:
        validate_plant_params(robot)
    except ValueError as err:
        raise ValueError(f"{filename}: {name}.{err}") from None
    return robot


@dc.dataclass
class Obstacle:
    """A rigid obstacle in the plane (cm, deg).

    Attributes:
        kind: ``peg`` (vertical cylinder of ``radius_cm``) or ``box``
            (``size_cm`` = [length, width], rotated by ``angle_deg``).
    """

    kind: str = "peg"
    x_cm: float = 0.0
    y_cm: float = 0.0
    radius_cm: float = 2.5
    size_cm: list[float] = dc.field(default_factory=lambda: [10.0, 2.0])
    angle_deg: float = 0.0


@dc.dataclass
class Command:
    """One step of an operating sequence (Fig. 3.2).

    Attributes:
        duration_s: how long the step lasts.
        pressure_kpa: body pressure during the step.
        reel: ``out`` (grow), ``lock`` (hold material; the SRM may be pulled
            forward) or ``in`` (retract).
        hinge_deg: SRM hinge command (SRM robots only); None leaves the
            hinge passive.
    """

    duration_s: float = 1.0
    pressure_kpa: float = 5.0
    reel: str = "out"
    hinge_deg: Optional[float] = None


@dc.dataclass
class Scenario:
    """Where the robot starts, what it meets and what it is told to do.

    Read a scenario file with ``load_scenario``, which checks it as it loads;
    ``VineSimulation`` checks it again against its robot (``validate_scenario``).

    Attributes:
        base_x_cm, base_y_cm, base_heading_deg: the base pose.
        initial_path: shape of the body already grown (None: nothing grown).
        hold_initial_shape: whether the bends of ``initial_path`` are the
            body's rest shape (a body laid into a path keeps it until loaded
            past its wrinkling moment) or the body springs back to straight.
        srm_position_cm: arc length of the SRM's front at the start (SRM
            robots; None puts it at the tip).
        clamped_bends: how many bend joints from the base a rigid nozzle
            holds at their rest angle (a mouthpiece, say); 0 for none.
        preformed_path: a shape set into the body when it was made (a
            heat-formed spline): every segment's rest bend follows it as the
            segment grows, beyond ``initial_path``'s own. None: straight.
        obstacles: pegs and boxes.
        commands: the operating sequence.
    """

    base_x_cm: float = 0.0
    base_y_cm: float = 0.0
    base_heading_deg: float = 0.0
    initial_path: Optional[PathSpec] = None
    hold_initial_shape: bool = True
    srm_position_cm: Optional[float] = None
    preformed_path: Optional[PathSpec] = None
    clamped_bends: int = 0
    obstacles: list[Obstacle] = dc.field(default_factory=list)
    commands: list[Command] = dc.field(default_factory=list)


def obstacle_distance(obstacle: Obstacle, point) -> float:
    """Distance (m) from ``point`` (m) to the obstacle's surface; 0 inside it."""
    offset = np.asarray(point, dtype=float) - np.array([obstacle.x_cm, obstacle.y_cm]) * CM
    if obstacle.kind == "peg":
        return max(0.0, float(np.linalg.norm(offset)) - obstacle.radius_cm * CM)
    angle = np.deg2rad(obstacle.angle_deg)
    local = np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]]) @ offset
    half = np.asarray(obstacle.size_cm) * CM / 2
    return float(np.linalg.norm(np.maximum(np.abs(local) - half, 0.0)))


def validate_plant_params(p: VinePlantParams) -> None:
    """Raises ValueError naming the field for any bad plant parameter."""
    if int(p.segment_count) != p.segment_count or p.segment_count < 1:
        raise ValueError(f"segment_count must be a positive integer, got {p.segment_count!r}")
    validate_body(p)
    for key in ("segment_length_cm", "segment_mass_g", "wrinkling_pressure_kpa", "time_step_ms",
                "base_pull_n", "contact_stiffness_n_per_m"):
        require_positive(key, getattr(p, key))
    require_friction("wall_friction", p.wall_friction)
    require_positive("bend_damping_ratio", p.bend_damping_ratio)
    require_in_range("retraction_margin", p.retraction_margin, 1.0, 10.0)
    require_nonnegative("contact_dissipation_s_per_m", p.contact_dissipation_s_per_m)
    if p.reel not in REEL_PLACEMENTS:
        raise ValueError(f"reel must be one of {REEL_PLACEMENTS}, got {p.reel!r}")
    s = p.srm
    for key in ("proximal_cm", "distal_cm", "friction_force_n", "motor_torque_nm",
                "motor_gain_nm_per_rad", "hinge_speed_deg_per_s", "reel_torque_nm",
                "spool_radius_mm",
                "advance_damping_n_s_per_m"):
        require_positive(f"srm.{key}", getattr(s, key))
    require_nonnegative("srm.inversion_force_n", s.inversion_force_n)
    if len(s.hinge_limits_deg) != 2:
        raise ValueError(f"srm.hinge_limits_deg needs two values, got {s.hinge_limits_deg!r}")
    lower, upper = s.hinge_limits_deg
    require_in_range("srm.hinge_limits_deg lower", lower, -180.0, 0.0, closed_high=True)
    require_in_range("srm.hinge_limits_deg upper", upper, 0.0, 180.0, closed_high=True)
    if not lower < upper:
        raise ValueError(f"srm.hinge_limits_deg are inverted: {s.hinge_limits_deg!r}")


def load_scenario(filename: str | Path, robot: VinePlantParams | None = None, *,
                  min_commands: int = 1) -> Scenario:
    """The ``Scenario`` of a YAML file, checked before anything is simulated.

    Args:
        filename: the scenario's YAML (the fields of ``Scenario``).
        robot: the robot that will run it; None checks only what needs no
            robot (the robot-dependent checks then wait for ``VineSimulation``).
        min_commands: fewest commands the caller needs (an operating sequence
            needs at least one; 0 accepts a scene without commands).

    Raises:
        ValueError: the file has a key ``Scenario`` does not know or a value
            of the wrong type, fewer than ``min_commands`` commands, or an
            entry that ``check_scenario`` (or ``validate_scenario`` with
            ``robot``) refuses; the message starts with the file's name.
    """
    try:
        scenario = yaml_load_typed(schema=Scenario, filename=str(filename))
    except RuntimeError as err:   # pydrake's message for unknown keys and wrong types
        raise ValueError(f"{filename}: {' '.join(str(err).split())}") from None
    try:
        if len(scenario.commands) < min_commands:
            raise ValueError(f"commands needs at least {min_commands} step(s), got "
                             f"{len(scenario.commands)}")
        if robot is None:
            check_scenario(scenario)
        else:
            validate_scenario(scenario, robot)
    except ValueError as err:
        raise ValueError(f"{filename}: {err}") from None
    return scenario


def check_scenario(scenario: Scenario) -> None:
    """Raises ValueError naming the field for a scenario entry that is bad for any robot.

    Every number must be finite; pressures >= 0, durations > 0, pegs and
    boxes of positive size; reel modes and obstacle kinds from their lists;
    the paths must compile.
    """
    for key in ("initial_path", "preformed_path"):
        spec = getattr(scenario, key)
        if spec is None:
            continue
        try:
            compile_path(spec)
        except ValueError as err:
            raise ValueError(f"{key}: {err}") from None
    for key in ("base_x_cm", "base_y_cm", "base_heading_deg"):
        require_finite(key, getattr(scenario, key))
    if scenario.srm_position_cm is not None:
        require_nonnegative("srm_position_cm", scenario.srm_position_cm)
    if int(scenario.clamped_bends) != scenario.clamped_bends or scenario.clamped_bends < 0:
        raise ValueError(f"clamped_bends must be an integer >= 0, got {scenario.clamped_bends!r}")
    for i, obstacle in enumerate(scenario.obstacles):
        where = f"obstacles[{i}]"
        if obstacle.kind not in OBSTACLE_KINDS:
            raise ValueError(f"{where}.kind must be one of {OBSTACLE_KINDS}, got {obstacle.kind!r}")
        for key in ("x_cm", "y_cm", "angle_deg"):
            require_finite(f"{where}.{key}", getattr(obstacle, key))
        if obstacle.kind == "peg":
            require_positive(f"{where}.radius_cm", obstacle.radius_cm)
        else:
            if len(obstacle.size_cm) != 2:
                raise ValueError(f"{where}.size_cm needs [length, width], got {obstacle.size_cm}")
            require_positive(f"{where}.size_cm", obstacle.size_cm)
    for i, command in enumerate(scenario.commands):
        where = f"commands[{i}]"
        require_positive(f"{where}.duration_s", command.duration_s)
        require_nonnegative(f"{where}.pressure_kpa", command.pressure_kpa)
        if command.reel not in REEL_MODES:
            raise ValueError(f"{where}.reel must be one of {REEL_MODES}, got {command.reel!r}")
        if command.hinge_deg is not None:
            require_finite(f"{where}.hinge_deg", command.hinge_deg)


def validate_scenario(scenario: Scenario, p: VinePlantParams) -> None:
    """Raises ValueError naming the field for any bad scenario entry, or one ``p`` cannot run.

    ``check_scenario``'s checks, then the robot's: the initial path fits its
    segments, no obstacle overlaps the base, hinge commands lie within the
    SRM's limits and only an SRM robot gets them.
    """
    check_scenario(scenario)
    total = p.segment_count * p.segment_length
    if scenario.initial_path is not None:
        geometry = compile_path(scenario.initial_path)
        if geometry.length > total + 1e-9:
            raise ValueError(
                f"initial_path is {geometry.length / CM:.1f} cm long but the robot has only "
                f"{total / CM:.1f} cm of segments (segment_count x segment_length_cm)")
    base = np.array([scenario.base_x_cm, scenario.base_y_cm]) * CM
    for i, obstacle in enumerate(scenario.obstacles):
        where = f"obstacles[{i}]"
        gap = obstacle_distance(obstacle, base)
        if gap < p.radius:
            raise ValueError(
                f"{where} overlaps the base: it comes within {gap / CM:.2f} cm of the base, "
                f"closer than the body radius {p.radius / CM:g} cm")
    lower, upper = p.srm.hinge_limits_deg
    for i, command in enumerate(scenario.commands):
        where = f"commands[{i}]"
        if command.hinge_deg is None:
            continue
        if not lower <= command.hinge_deg <= upper:
            raise ValueError(
                f"{where}.hinge_deg must lie within the hinge limits [{lower:g}, {upper:g}] deg, "
                f"got {command.hinge_deg!r}")
        if p.reel != "srm":
            raise ValueError(f"{where}.hinge_deg needs an SRM robot (reel: srm)")
