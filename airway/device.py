"""The two intubation devices, as everting vine bodies and rigid placement tools.

Design 1 (Sec. 5.2.2, Figs. 5.1-5.4): a mouthpiece datumed on the upper
incisors; a primary body preformed to follow the oral cavity and turn down
the pharynx into the esophagus; a secondary body that branches anteriorly at
a size-dependent arc length from the incisors and is preformed to turn down
into the trachea. Three sizes.

Design 2 (Sec. 5.2.3, Figs. 5.6-5.7): an introducer whose tip indexes on the
oropharyngeal (posterior) wall; a bi-stable assembly pushed along the tongue
base until it drops into the vallecula, where pressing the glossoepiglottic
fold lifts the epiglottis; a toroidal everting sheath that grows from the
assembly's posterior face through the inlet into the trachea. One size.
The tools are Drake bodies (``airway.plant.AddDesign2Tools``).

Each everting body is a ``plants.vine`` robot (``VinePlantParams``): the
same segments, growth law (eq. 2.1), capstan tail (eq. 2.2) and wrinkling
cap (eq. 2.4) as the vine studies, with the body's own numbers. Air comes
from a hand pump limited to 35 kPa (``Pump``).
"""

import dataclasses as dc
import os

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from plants.common.units import CM
from plants.common.validation import require_in_range, require_positive
from plants.vine.body import EvertingBody, validate_body
from plants.vine.plant_params import VinePlantParams, validate_plant_params

PARAMS_DIR = os.path.join(os.path.dirname(__file__), "params")
PUMP_LIMIT_KPA = 35.0  # the hand pump of Sec. 5.2.2


@dc.dataclass
class Pump:
    """A hand pump feeding a dead volume and the growing body.

    Attributes:
        limit_kpa: largest pressure the pump reaches (35 kPa, Sec. 5.2.2).
        flow_cm3_per_s: mean delivered flow while squeezed.
        dead_volume_cm3: volume of the pump's hose and housing.
    """

    limit_kpa: float = PUMP_LIMIT_KPA
    flow_cm3_per_s: float = 40.0
    dead_volume_cm3: float = 30.0


@dc.dataclass
class DeviceBody(EvertingBody):
    """One everting body of a device and its preformed shape (YAML units in names).

    The body's membrane and tail are those of ``plants.vine.EvertingBody``;
    its ``hold_tension_n`` is the drag of the internal tube and the tail.

    Attributes:
        length_cm: the body when grown.
        segment_length_cm: discretization of the Drake chain.
        straight_cm: grown length before the preformed turn.
        turn_deg: signed preformed turn (positive to the left, i.e. toward
            the anterior for a body heading down the pharynx).
        turn_radius_cm: radius of the preformed turn.
    """

    length_cm: float = 20.0
    segment_length_cm: float = 1.5
    straight_cm: float = 5.0
    turn_deg: float = -90.0
    turn_radius_cm: float = 2.0


@dc.dataclass
class Design1:
    """Mouthpiece, primary body into the esophagus, secondary body into the trachea.

    Attributes:
        mouthpiece_exit_cm: where the primary body leaves the mouthpiece,
            posterior of the incisors.
        primary, secondary: the two bodies.
        branch_angle_deg: the secondary's heading from the primary's, toward
            the anterior.
        sizes: size name -> the ITG (cm) the size is centred on.
        branch_lead_cm: how far above the size's ITG (along the primary body,
            from the incisors) the secondary branches: it descends while it
            crosses the hypopharynx, so it must leave above the glottis. The
            study ``airway-attempt`` measures the window this sets.
    """

    mouthpiece_exit_cm: float = 1.5
    branch_lead_cm: float = 1.0
    primary: DeviceBody = dc.field(default_factory=DeviceBody)
    secondary: DeviceBody = dc.field(default_factory=DeviceBody)
    branch_angle_deg: float = 70.0
    sizes: dict[str, float] = dc.field(default_factory=dict)


@dc.dataclass
class Design2:
    """Introducer, bi-stable assembly in the vallecula, everting sheath.

    Attributes:
        introducer_seat_cm: the introducer's stop: the depth below the oral
            axis its tip reaches on the posterior pharyngeal wall when the
            handle meets the incisors (tissue may stop it sooner).
        throw_cm: [min, max] travel of the assembly beyond the introducer's
            tip; in Drake the max is the slide's stop, and the min only
            enters the closed-form estimate ``assembly_travel``.
        tool_radius_cm: of the introducer's and the assembly's rounded tips.
        tool_mass_g: of each tool, with what of the hand moves with it.
        track_b_cm: [at the oral axis, below the rise] distance of the
            assembly's track anterior of the posterior pharyngeal wall.
        track_rise_cm: [from, to] depths below the oral axis over which the
            track turns from its first distance to its second (straight).
        track_stiffness_n_per_m: how stiffly the track holds the assembly
            on its line against the tissue.
        assembly_aim_deg: the hand's push on the assembly leans this far off
            the track toward the tongue base (the provider's aim error adds).
        push_limit_n: largest push the assembly's bi-stable element passes to
            the vallecula before it snaps (the lift force).
        lift_lever_cm: lever of the glossoepiglottic fold about the
            epiglottis hinge (in Drake, a lever on the flap's body).
        lift_needed_deg: the closed-form estimate's (and the surrogate's)
            lift needed for the snap; Drake reads the flap's pose instead.
        sheath_offset_cm: [above the hinge, posterior of the hinge] of the
            sheath's exit on the seated assembly.
        sheath_angle_deg: the sheath's heading from the pharyngeal axis,
            toward the anterior.
        sheath: the everting sheath.
    """

    introducer_seat_cm: float = 1.0
    throw_cm: list[float] = dc.field(default_factory=lambda: [1.0, 8.0])
    tool_radius_cm: float = 0.4
    tool_mass_g: float = 300.0
    track_b_cm: list[float] = dc.field(default_factory=lambda: [0.9, 2.4])
    track_rise_cm: list[float] = dc.field(default_factory=lambda: [1.8, 3.0])
    track_stiffness_n_per_m: float = 1000.0
    assembly_aim_deg: float = 15.0
    push_limit_n: float = 6.0
    lift_lever_cm: float = 1.0
    lift_needed_deg: float = 25.0
    sheath_offset_cm: list[float] = dc.field(default_factory=lambda: [2.2, 1.2])
    sheath_angle_deg: float = 15.0
    sheath: DeviceBody = dc.field(default_factory=DeviceBody)


@dc.dataclass
class DeviceSet:
    """Both designs and the pump, as in ``airway/params/devices.yaml``.

    ``time_step_ms`` is the discrete step of the everting bodies' plants,
    ``tools_time_step_ms`` that of design 2's seating (rigid tools and snap).
    """

    pump: Pump = dc.field(default_factory=Pump)
    design1: Design1 = dc.field(default_factory=Design1)
    design2: Design2 = dc.field(default_factory=Design2)
    time_step_ms: float = 2.0
    tools_time_step_ms: float = 4.0
    segment_mass_g: float = 0.5
    contact_stiffness_n_per_m: float = 2.0e4


@dc.dataclass(frozen=True)
class Device:
    """One device as an attempt uses it: the design, its size, the shared settings."""

    design: str
    size: str
    devices: DeviceSet

    @property
    def params(self):
        return self.devices.design1 if self.design == "design1" else self.devices.design2

    @property
    def branch_arc(self) -> float:
        """Design 1: arc length (m) from the incisors at which the secondary branches."""
        d = self.devices.design1
        return (d.sizes[self.size] - d.branch_lead_cm) * CM


DESIGNS = ("design1", "design2")


def load_devices(path: str | None = None) -> DeviceSet:
    path = path or os.path.join(PARAMS_DIR, "devices.yaml")
    devices = yaml_load_typed(schema=DeviceSet, filename=path, child_name="devices")
    validate_devices(devices)
    return devices


def validate_devices(d: DeviceSet) -> None:
    require_in_range("pump.limit_kpa", d.pump.limit_kpa, 1.0, PUMP_LIMIT_KPA, closed_high=True)
    require_positive("pump.flow_cm3_per_s", d.pump.flow_cm3_per_s)
    require_positive("pump.dead_volume_cm3", d.pump.dead_volume_cm3)
    require_positive("time_step_ms", d.time_step_ms)
    require_positive("tools_time_step_ms", d.tools_time_step_ms)
    for name, body in (("design1.primary", d.design1.primary),
                       ("design1.secondary", d.design1.secondary),
                       ("design2.sheath", d.design2.sheath)):
        validate_body(body, f"{name}.")
        for key in ("length_cm", "segment_length_cm", "turn_radius_cm"):
            require_positive(f"{name}.{key}", getattr(body, key))
        if body.yield_pressure_kpa >= d.pump.limit_kpa:
            raise ValueError(f"{name}.yield_pressure_kpa = {body.yield_pressure_kpa:g} is not "
                             f"below the pump limit {d.pump.limit_kpa:g} kPa")
    if not d.design1.sizes:
        raise ValueError("design1.sizes is empty: give at least one size (name: branch arc cm)")
    for size, arc in d.design1.sizes.items():
        require_positive(f"design1.sizes.{size}", arc)
    lo, hi = d.design2.throw_cm
    if not 0 <= lo < hi:
        raise ValueError(f"design2.throw_cm must be [min, max] with 0 <= min < max, got "
                         f"{d.design2.throw_cm!r}")
    require_positive("design2.push_limit_n", d.design2.push_limit_n)
    require_positive("design2.tool_radius_cm", d.design2.tool_radius_cm)
    require_positive("design2.tool_mass_g", d.design2.tool_mass_g)
    require_positive("design2.lift_lever_cm", d.design2.lift_lever_cm)
    require_positive("design2.track_stiffness_n_per_m", d.design2.track_stiffness_n_per_m)
    require_in_range("design2.assembly_aim_deg", d.design2.assembly_aim_deg, -45.0, 45.0,
                     closed_high=True)
    lo, hi = d.design2.track_rise_cm
    if not 0 <= lo < hi:
        raise ValueError(f"design2.track_rise_cm must be [from, to] with 0 <= from < to, got "
                         f"{d.design2.track_rise_cm!r}")
    for i, b in enumerate(d.design2.track_b_cm):
        require_positive(f"design2.track_b_cm[{i}]", b)


def make_device(design: str, size: str | None = None, devices: DeviceSet | None = None) -> Device:
    """A device by design and size; ValueError names the bad one and what exists."""
    devices = devices or load_devices()
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}, got {design!r}")
    if design == "design1":
        if size not in devices.design1.sizes:
            raise ValueError(f"size must be one of {sorted(devices.design1.sizes)} for design1, "
                             f"got {size!r}")
    else:
        size = "one_size"
    return Device(design=design, size=size, devices=devices)


def check_reach(device: Device, itg_cm: float) -> None:
    """Raises ValueError when a design-1 size cannot be placed: its branch lies beyond
    the primary body's material.

    A size far off the patient's ITG is placed and attempted like any other
    (the mechanics decides whether its branch finds the trachea); only a
    branch point past the end of the primary body (mouthpiece exit plus
    body length, from the incisors) does not exist on the device.

    Args:
        device: the device; design 2 always passes.
        itg_cm: the patient's incisor-to-glottis distance (cm), named in the error.
    """
    if device.design != "design1":
        return
    d = device.devices.design1
    material = d.primary.length_cm + d.mouthpiece_exit_cm
    if device.branch_arc / CM >= material:
        raise ValueError(f"size {device.size!r} branches at {device.branch_arc / CM:g} cm, "
                         f"beyond the primary body's reach ({material:g} cm from the incisors; "
                         f"ITG {itg_cm:g} cm)")


def vine_params(body: DeviceBody, devices: DeviceSet, friction: float,
                wrinkling_kpa: float = 15.0) -> VinePlantParams:
    """The body as a ``plants.vine`` robot."""
    count = int(np.ceil(body.length_cm / body.segment_length_cm - 1e-9))
    membrane = {f.name: getattr(body, f.name) for f in dc.fields(EvertingBody)}
    params = VinePlantParams(
        **membrane, segment_count=count, segment_length_cm=body.length_cm / count,
        segment_mass_g=devices.segment_mass_g, wrinkling_pressure_kpa=wrinkling_kpa,
        wall_friction=friction, contact_stiffness_n_per_m=devices.contact_stiffness_n_per_m,
        time_step_ms=devices.time_step_ms, reel="base")
    validate_plant_params(params)
    return params
