"""Composite tortuous-path model of a vine robot (Haggerty 2023, eq. 2.10).

A path is a list of sections. Each section is a straight run followed by an
optional feature at its end: a turn of the body (wrap angle, optional radius)
and, optionally, a wall that the tip strikes at an incidence angle S from the
wall normal. At a wall the body buckles sideways at no extra pressure when
S >= theta_min(R, L_free, mu) (eq. 2.6) and buckles axially otherwise, which
costs the Fichter pressure P_cr(L_free) (eq. 2.9) while the tip is there.
The free length is the distance from the previous turn (or the base).

The pressure to grow with the tip at arc length s is

    P(s) = Y + T_tail(s) / A + P_cr   (at an axial-buckle site only)

where the tail tension follows the capstan law over the curvature that the
still-inverted tail passes (Sec. 2.3.3, 2.4.3):

* ``loose`` tail: the tail runs from the tip back along the body. With L_m of
  material and s everted, min(s, L_m - s) of tail lies inside the body, over
  arc lengths [max(0, 2 s - L_m), s].
* ``base_reel``: the tail runs from a reel at the base through the whole
  body, over [0, s], whatever the material left (Sec. 3.4.1, eq. 3.1).
* ``tip_store``: the material is stored near the tip (a rolled tail riding
  at the tip, Sec. 2.5.3, or the SRM's reel, Ch. 3); only the short length
  between the store and the tip, [s - L_tip, s], is inside the body, and the
  store may add a constant pressure at the tip.

Two tail-tension laws are offered. ``compound`` (the default) is the capstan
law applied to the whole wrap the tail passes, T = C exp(mu_c sum theta_i),
as in the wrap test of Sec. 2.4.1. ``per_bend`` is eq. 2.10 as printed,
T = sum_i C exp(mu_c theta_i), which treats each bend as fed by its own
holding tension; it is kept to show how much the printed form differs.
"""


import dataclasses as dc
from typing import Optional

import numpy as np

from plants.common.units import CM
from plants.common.validation import (
    require_finite,
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
)
from plants.vine.body import EvertingBody, validate_body
from plants.vine.buckling import critical_pressure, incidence_threshold
from plants.vine.eversion import threshold_pressure

TAIL_MODELS = ("loose", "base_reel", "tip_store")
CAPSTAN_MODELS = ("compound", "per_bend")


@dc.dataclass
class PathSection:
    """One straight run and the feature at its end (YAML units: cm, deg).

    Attributes:
        length_cm: straight length grown before the feature, > 0.
        turn_deg: signed change of the body's heading at the end of the run
            (positive to the left); its magnitude is the tail's wrap angle
            and may exceed 360 deg (several wraps around a cylinder).
        turn_radius_cm: radius of the turn; 0 treats it as a point bend.
        contact_angle_deg: incidence of the tip on a wall at the end of the
            run, from the wall normal, in [0, 90); None when no wall is hit.
        label: a name shown in figures.
    """

    length_cm: float = 10.0
    turn_deg: float = 0.0
    turn_radius_cm: float = 0.0
    contact_angle_deg: Optional[float] = None
    label: str = ""


@dc.dataclass
class PathSpec:
    """A named path: sections grown in order from the base."""

    name: str = "path"
    sections: list[PathSection] = dc.field(default_factory=list)


@dc.dataclass(frozen=True)
class VineProperties:
    """Everything eq. 2.10 needs about the robot: its body and how it meets a path.

    Attributes:
        body: the everting body (radius, Y, C, mu_c).
        wall_mu: friction between the robot and walls, for eq. 2.6.
        axial_stiffness: membrane E t (N/m), for eq. 2.9.
        shear_stiffness: membrane G t (N/m), for eq. 2.9.
        material_length: total length of body material L_m (m).
        tail: ``loose``, ``base_reel`` or ``tip_store``.
        tip_tail_length: for ``tip_store``, the tail length between the
            store and the tip (m).
        tip_store_extra_pressure: for ``tip_store``, pressure the store adds
            at the tip (Pa), e.g. a roll riding at the tip.
        capstan_model: ``compound`` or ``per_bend``.
    """

    body: EvertingBody
    wall_mu: float
    axial_stiffness: float
    shear_stiffness: float
    material_length: float
    tail: str = "loose"
    tip_tail_length: float = 0.15
    tip_store_extra_pressure: float = 0.0
    capstan_model: str = "compound"

    def __post_init__(self):
        validate_body(self.body, "body.")
        require_friction("wall_mu", self.wall_mu)
        require_positive("axial_stiffness", self.axial_stiffness)
        require_positive("shear_stiffness", self.shear_stiffness)
        require_positive("material_length", self.material_length)
        require_nonnegative("tip_tail_length", self.tip_tail_length)
        require_nonnegative("tip_store_extra_pressure", self.tip_store_extra_pressure)
        if self.tail not in TAIL_MODELS:
            raise ValueError(f"tail must be one of {TAIL_MODELS}, got {self.tail!r}")
        if self.capstan_model not in CAPSTAN_MODELS:
            raise ValueError(
                f"capstan_model must be one of {CAPSTAN_MODELS}, got {self.capstan_model!r}"
            )


@dc.dataclass(frozen=True)
class PathGeometry:
    """A path compiled to arrays (SI): bends and wall contacts along arc length.

    Attributes:
        length: total arc length (m).
        bend_start, bend_end: arc length where each bend begins and ends (m);
            equal for point bends.
        bend_angle: unsigned wrap angle of each bend (rad).
        bend_heading: signed heading change of each bend (rad), for drawing.
        contact_position: arc length of each wall contact (m).
        contact_incidence: incidence from the wall normal (rad).
        contact_free_length: unsupported length at each contact (m).
        labels: label of each contact.
    """

    length: float
    bend_start: np.ndarray
    bend_end: np.ndarray
    bend_angle: np.ndarray
    bend_heading: np.ndarray
    contact_position: np.ndarray
    contact_incidence: np.ndarray
    contact_free_length: np.ndarray
    labels: tuple[str, ...]


def compile_path(spec: PathSpec) -> PathGeometry:
    """Turns a YAML-level ``PathSpec`` into arc-length arrays.

    Raises:
        ValueError: on an empty path or a section with a bad value; the message
            names the section index and field.
    """
    if not spec.sections:
        raise ValueError(f"path {spec.name!r} has no sections; at least one is required")
    s = 0.0
    last_bend_end = 0.0
    starts, ends, angles, headings = [], [], [], []
    contacts, incidences, free_lengths, labels = [], [], [], []
    for i, section in enumerate(spec.sections):
        where = f"path {spec.name!r} section {i}"
        s += require_positive(f"{where} length_cm", section.length_cm) * CM
        radius = require_nonnegative(f"{where} turn_radius_cm", section.turn_radius_cm) * CM
        turn = np.deg2rad(require_finite(f"{where} turn_deg", section.turn_deg))
        if section.contact_angle_deg is not None:
            incidence = require_in_range(
                f"{where} contact_angle_deg", section.contact_angle_deg, 0.0, 90.0
            )
            contacts.append(s)
            incidences.append(np.deg2rad(incidence))
            free_lengths.append(s - last_bend_end)
            labels.append(section.label or f"contact {len(contacts)}")
        if turn != 0.0:
            arc = radius * abs(turn)
            starts.append(s)
            ends.append(s + arc)
            angles.append(abs(turn))
            headings.append(turn)
            s += arc
            last_bend_end = s
    return PathGeometry(
        length=s,
        bend_start=np.array(starts),
        bend_end=np.array(ends),
        bend_angle=np.array(angles),
        bend_heading=np.array(headings),
        contact_position=np.array(contacts),
        contact_incidence=np.array(incidences),
        contact_free_length=np.array(free_lengths),
        labels=tuple(labels),
    )


def _wrap_in_window(geometry: PathGeometry, window_start, window_end) -> np.ndarray:
    """Angle (rad) of each bend lying in [window_start, window_end], shape (N, M)."""
    start = geometry.bend_start[None, :]
    end = geometry.bend_end[None, :]
    lo = np.asarray(window_start, dtype=float)[:, None]
    hi = np.asarray(window_end, dtype=float)[:, None]
    arc = end - start
    overlap = np.clip(np.minimum(hi, end) - np.maximum(lo, start), 0.0, None)
    fraction = np.where(arc > 0, overlap / np.where(arc > 0, arc, 1.0), 0.0)
    # A point bend is wrapped once the tip has passed it and the tail still covers it.
    point = (arc == 0) & (start < hi) & (start >= lo)
    fraction = np.where(arc > 0, fraction, point.astype(float))
    return fraction * geometry.bend_angle[None, :]


def tail_window(positions, vine: VineProperties):
    """Arc-length interval [start, end] (m) occupied by the inverted tail."""
    positions = np.asarray(positions, dtype=float)
    if vine.tail == "loose":
        start = np.maximum(0.0, 2.0 * positions - vine.material_length)
    elif vine.tail == "base_reel":
        start = np.zeros_like(positions)
    else:
        start = np.maximum(0.0, positions - vine.tip_tail_length)
    return start, positions


def tail_wrap_angle(positions, geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """Total curvature (rad) passed by the inverted tail with the tip at ``positions``."""
    start, end = tail_window(positions, vine)
    return _wrap_in_window(geometry, start, end).sum(axis=1)


def body_curvature(positions, geometry: PathGeometry) -> np.ndarray:
    """Accumulated curvature (rad) of the everted body from the base to the tip."""
    positions = np.asarray(positions, dtype=float)
    return _wrap_in_window(geometry, np.zeros_like(positions), positions).sum(axis=1)


def tail_tension(positions, geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """Tail tension at the tip (N) from the capstan law over the tail's wrap."""
    start, end = tail_window(positions, vine)
    wraps = _wrap_in_window(geometry, start, end)
    if vine.capstan_model == "compound":
        return vine.body.tail_tension(wraps.sum(axis=1))
    covered = wraps > 0
    return (vine.body.tail_tension(wraps) * covered).sum(axis=1)


def contact_theta_min(geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """theta_min (rad) of eq. 2.6 at each contact; pi/2 where none exists."""
    angle = incidence_threshold(vine.body.radius, geometry.contact_free_length, vine.wall_mu)
    return np.minimum(angle, np.pi / 2)


def axial_contacts(geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """True for contacts where the tip buckles axially (S < theta_min)."""
    return geometry.contact_incidence < contact_theta_min(geometry, vine)


def contact_critical_pressure(geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """P_cr (Pa) of eq. 2.9 at each contact for its free length."""
    if geometry.contact_position.size == 0:
        return np.zeros(0)
    return critical_pressure(
        vine.body.radius, geometry.contact_free_length, vine.axial_stiffness, vine.shear_stiffness
    )


def required_pressure(positions, geometry: PathGeometry, vine: VineProperties) -> np.ndarray:
    """Pressure (Pa) to grow with the tip at each of ``positions`` (m): eq. 2.10.

    The axial-buckle term applies at the exact arc length of an axial contact
    (the leading buckle site); evaluate there to see the peak.
    """
    positions = require_in_range("positions", positions, 0.0, geometry.length, closed_high=True)
    positions = np.atleast_1d(positions)
    base = threshold_pressure(vine.body.yield_pressure, vine.body.radius,
                              tail_tension(positions, geometry, vine))
    if vine.tail == "tip_store":
        base = base + vine.tip_store_extra_pressure
    axial = axial_contacts(geometry, vine)
    if not axial.any():
        return base
    at_site = np.isclose(
        positions[:, None], geometry.contact_position[None, axial], rtol=0.0, atol=1e-9
    )
    buckle = (at_site * contact_critical_pressure(geometry, vine)[None, axial]).max(axis=1)
    return base + buckle


def evaluation_positions(geometry: PathGeometry, step: float) -> np.ndarray:
    """A uniform grid of tip positions (m) that also holds every contact."""
    step = require_positive("step", step)
    grid = np.linspace(0.0, geometry.length, int(np.ceil(geometry.length / step)) + 1)
    return np.unique(np.concatenate([grid, geometry.contact_position]))


def heading_at(positions, geometry: PathGeometry) -> np.ndarray:
    """Heading (rad) of the path at arc lengths ``positions``, from 0 at the base.

    A point bend turns the heading just after its position.
    """
    s = np.asarray(positions, dtype=float)
    heading = np.zeros_like(s)
    for start, end, turn in zip(geometry.bend_start, geometry.bend_end, geometry.bend_heading):
        if end > start:
            heading += turn * np.clip((s - start) / (end - start), 0.0, 1.0)
        else:
            heading += turn * (s > start)
    return heading


def centerline(geometry: PathGeometry, step: float = 0.005) -> np.ndarray:
    """Planar centerline (x, y) in m of the path, starting at the origin along +x."""
    s = np.linspace(0.0, geometry.length, max(2, int(np.ceil(geometry.length / step)) + 1))
    heading = heading_at(s, geometry)
    ds = np.diff(s)
    x = np.concatenate([[0.0], np.cumsum(np.cos(heading[:-1]) * ds)])
    y = np.concatenate([[0.0], np.cumsum(np.sin(heading[:-1]) * ds)])
    return np.column_stack([x, y])


def concentric_wrap_path(mean_radius_cm: float, revolutions: float,
                         bends_per_revolution: int = 16) -> PathSpec:
    """The path between two concentric cylinders of Sec. 2.5.3, as a PathSpec.

    The body circles the inner cylinder; each revolution is split into
    ``bends_per_revolution`` arcs of the mean radius, so the tail's wrap grows
    by 2 pi per revolution.
    """
    mean_radius_cm = require_positive("mean_radius_cm", mean_radius_cm)
    revolutions = require_positive("revolutions", revolutions)
    if bends_per_revolution < 1:
        raise ValueError(f"bends_per_revolution must be >= 1, got {bends_per_revolution}")
    count = int(np.ceil(revolutions * bends_per_revolution))
    turn = 360.0 * revolutions / count
    # A tiny straight keeps each section well-formed; the arc carries the length.
    sections = [
        PathSection(length_cm=1e-6, turn_deg=turn, turn_radius_cm=mean_radius_cm)
        for _ in range(count)
    ]
    return PathSpec(name="concentric wrap", sections=sections)


def serpentine_peg_path(pegs: int, row_gap_cm: float, peg_spacing_cm: float,
                        wrap_radius_cm: float, lead_cm: float) -> PathSpec:
    """The serpentine peg course of Sec. 3.6.1 as a PathSpec.

    The body runs ``lead_cm`` to the first peg and turns 90 deg around it,
    then crosses between the two rows and turns 180 deg around each further
    peg, alternating sides; the path angle after k pegs is 90 + 180 (k - 1)
    deg. Each crossing is taken as the straight line between staggered pegs,
    hypot(row gap, spacing / 2), and a last half crossing leads to the tip.

    Args:
        pegs: number of pegs wrapped (>= 0).
        row_gap_cm: distance between the rows (30 cm in the text).
        peg_spacing_cm: spacing of the pegs in a row (28 cm in the text).
        wrap_radius_cm: radius of the body's centreline around a peg.
        lead_cm: straight run before the first peg.
    """
    if pegs < 0:
        raise ValueError(f"pegs must be >= 0, got {pegs}")
    row_gap_cm = require_positive("row_gap_cm", row_gap_cm)
    peg_spacing_cm = require_positive("peg_spacing_cm", peg_spacing_cm)
    wrap_radius_cm = require_nonnegative("wrap_radius_cm", wrap_radius_cm)
    lead_cm = require_positive("lead_cm", lead_cm)
    crossing = float(np.hypot(row_gap_cm, peg_spacing_cm / 2.0))
    sections = []
    for k in range(pegs):
        turn = 90.0 if k == 0 else 180.0 * (-1.0) ** k
        sections.append(PathSection(length_cm=lead_cm if k == 0 else crossing, turn_deg=turn,
                                    turn_radius_cm=wrap_radius_cm, label=f"peg {k + 1}"))
    sections.append(PathSection(length_cm=crossing / 2.0 if pegs else lead_cm, label="tip"))
    return PathSpec(name=f"serpentine, {pegs} pegs", sections=sections)


def turn_centres(geometry: PathGeometry) -> np.ndarray:
    """(M, 2) centres (m) of the path's turns, base at the origin heading +x.

    A turn of radius r turns about a point r to its inner side; point bends
    (radius 0) have their centre at the bend.
    """
    centres = []
    for start, end, turn in zip(geometry.bend_start, geometry.bend_end, geometry.bend_heading):
        point = centerline_point(geometry, start)
        heading = float(heading_at([start], geometry)[0])
        radius = (end - start) / abs(turn)
        side = np.sign(turn)
        centres.append(point + radius * side * np.array([-np.sin(heading), np.cos(heading)]))
    return np.array(centres).reshape(-1, 2)


def centerline_point(geometry: PathGeometry, position: float, step: float = 5e-4) -> np.ndarray:
    """Position (m) of the centreline at arc length ``position``."""
    s = np.linspace(0.0, position, max(2, int(np.ceil(position / step)) + 1))
    heading = heading_at(s[:-1], geometry)
    ds = np.diff(s)
    return np.array([np.sum(np.cos(heading) * ds), np.sum(np.sin(heading) * ds)])
