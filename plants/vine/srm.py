"""The steering-reeling mechanism (SRM) of Haggerty 2023, Ch. 3: spool, torques, movement.

Spool (Sec. 3.4.1): the tail wound on the SRM's reel is an Archimedes spiral
r = a alpha + b (eq. 3.2), with 2 pi a the thickness of one wrap of folded
tail and b the radius of the reel bar. Its arc length from r = b to r_max
(eq. 3.3) is, with u = r,

    L = (1/a) [F(r_max) - F(b)],  F(u) = u/2 sqrt(u^2 + a^2) + a^2/2 ln(u + sqrt(u^2 + a^2)),

which for r_max >> a is close to (r_max^2 - b^2) / (2 a): length grows as the
square of the spool radius. Eq. 3.4 as printed adds 1 to a squared length
and is not dimensionally consistent; ``spool_length_as_printed`` evaluates it
in SI only to show the discrepancy.

Torques (Sec. 3.4.2): retraction needs F_R = P A / 2 + F_I + F_fric at the
spool's outer radius (eqs. 3.5-3.6); steering needs the wrinkling moment
pi P r^3 of the body (eqs. 3.7-3.8).

Movement (eq. 3.9): with the reel locked, the SRM is pulled to the tip when
P A / 2 > F_fric + F_I; it holds its place (and reeling retracts the body)
when P A / 2 < F_fric - F_I; in between, reeling drags the SRM forward
without retracting the body.

Design evaluations on top: ``design_spool`` (the tail's spiral on the reel),
``torque_scaling`` (torques and capacity of robots scaled from one design),
``advance_pressure_samples`` (Monte Carlo of the advance threshold) and
``compare_reels`` (base reel against SRM on a peg course, eq. 3.1, Fig. 3.6).
"""

import dataclasses as dc
import enum

import numpy as np
from scipy.optimize import brentq

from plants.common.validation import require_in_range, require_nonnegative, require_positive
from plants.vine.body import EvertingBody
from plants.vine.path import PathGeometry, VineProperties, body_curvature, required_pressure


def layer_pitch(thickness, folds=1, packing=1.0):
    """Spiral constant a (m) of eq. 3.2: 2 pi a is the thickness of one wrap.

    A flattened tube is two layers thick; each fold of the flat tail doubles
    that, so one wrap is 2 * 2^folds layers. ``packing`` is the measured
    packing density as a fraction of that limit (0.572 in Sec. 3.6.2), which
    makes each wrap thicker by 1 / packing.

    Args:
        thickness: fabric thickness t (m).
        folds: times the flat tail is folded to fit the reel (>= 0).
        packing: fraction of the theoretical density reached, in (0, 1].
    """
    thickness = require_positive("thickness", thickness)
    folds = require_nonnegative("folds", folds)
    packing = require_in_range("packing", packing, 1e-9, 1.0, closed_high=True)
    return 2.0 * 2.0**folds * thickness / (2.0 * np.pi) / packing


def folds_needed(robot_diameter, reel_width):
    """Smallest number of folds for a lay-flat tail (width pi D / 2) to fit a reel."""
    robot_diameter = require_positive("robot_diameter", robot_diameter)
    reel_width = require_positive("reel_width", reel_width)
    flat_width = np.pi * robot_diameter / 2.0
    return int(max(0, np.ceil(np.log2(flat_width / reel_width))))


def _check_spiral(outer_radius, pitch, bar_radius):
    outer_radius = require_positive("outer_radius", outer_radius)
    pitch = require_positive("pitch", pitch)
    bar_radius = require_nonnegative("bar_radius", bar_radius)
    if np.any(outer_radius < bar_radius):
        raise ValueError(
            f"outer_radius must be >= bar_radius ({bar_radius!r} m), got {outer_radius!r}"
        )
    return outer_radius, pitch, bar_radius


def spiral_angle(radius, pitch, bar_radius):
    """Swept angle alpha (rad) at which the spiral of eq. 3.2 reaches ``radius``."""
    radius, pitch, bar_radius = _check_spiral(radius, pitch, bar_radius)
    return (radius - bar_radius) / pitch


def _primitive(u, pitch):
    root = np.sqrt(u**2 + pitch**2)
    return 0.5 * u * root + 0.5 * pitch**2 * np.log(u + root)


def spool_length(outer_radius, pitch, bar_radius):
    """Tail length (m) on a spool of outer radius ``outer_radius``: eq. 3.3, exactly.

    Args:
        outer_radius: r_max, outer radius of the wound spool (m).
        pitch: spiral constant a (m), see ``layer_pitch``.
        bar_radius: b, radius of the reel bar (m).
    """
    outer_radius, pitch, bar_radius = _check_spiral(outer_radius, pitch, bar_radius)
    return (_primitive(outer_radius, pitch) - _primitive(bar_radius, pitch)) / pitch


def spool_length_as_printed(outer_radius, pitch, bar_radius):
    """Eq. 3.4 exactly as printed, in SI (not dimensionally consistent)."""
    outer_radius, pitch, bar_radius = _check_spiral(outer_radius, pitch, bar_radius)
    u = outer_radius - bar_radius
    return (0.5 * u * np.sqrt(u**2 + 1.0) + 0.5 * np.log(u + np.sqrt(u**2 + 1.0))) / pitch


def spool_radius_for_length(length, pitch, bar_radius):
    """Outer spool radius (m) that holds ``length`` (m) of tail (inverse of eq. 3.3)."""
    length = float(require_positive("length", length))
    pitch = float(require_positive("pitch", pitch))
    bar_radius = float(require_nonnegative("bar_radius", bar_radius))
    upper = np.sqrt(2.0 * pitch * length + bar_radius**2) + 2.0 * pitch
    return brentq(lambda r: spool_length(r, pitch, bar_radius) - length, bar_radius, upper,
                  xtol=1e-12)


def retraction_force(pressure, area, inversion_force, friction_force):
    """Largest force (N) needed to retract: P A / 2 + F_I + F_fric (eq. 3.5)."""
    pressure = require_nonnegative("pressure", pressure)
    area = require_positive("area", area)
    inversion_force = require_nonnegative("inversion_force", inversion_force)
    friction_force = require_nonnegative("friction_force", friction_force)
    return 0.5 * pressure * area + inversion_force + friction_force


def retraction_torque(max_pressure, robot_radius, spool_radius, inversion_force, friction_force):
    """Reel motor torque (N m) with the spool full and the SRM at the tip (eq. 3.6)."""
    robot_radius = require_positive("robot_radius", robot_radius)
    spool_radius = require_positive("spool_radius", spool_radius)
    area = np.pi * robot_radius**2
    return retraction_force(max_pressure, area, inversion_force, friction_force) * spool_radius


def steering_torque(max_pressure, robot_radius):
    """Bending motor torque (N m) that holds any bend: pi P_max r^3 (eqs. 3.7-3.8)."""
    max_pressure = require_positive("max_pressure", max_pressure)
    robot_radius = require_positive("robot_radius", robot_radius)
    return np.pi * max_pressure * robot_radius**3


class SrmRegime(enum.Enum):
    """What the SRM does at a body pressure, with its reel locked or reeling (eq. 3.9)."""

    HOLDS = "holds"  # stays put; reeling retracts the body
    CREEPS = "creeps"  # reeling drags the SRM forward; the body does not retract
    ADVANCES = "advances"  # the everting body pulls the SRM to the tip


@dc.dataclass(frozen=True)
class SrmContact:
    """Forces between the SRM and the body (N), Sec. 3.6.3.

    Attributes:
        friction_force: F_fric, sliding friction between SRM and skin.
        inversion_force: F_I, force to start inverting the skin.
    """

    friction_force: float
    inversion_force: float

    def __post_init__(self):
        require_positive("friction_force", self.friction_force)
        require_nonnegative("inversion_force", self.inversion_force)

    def advance_pressure(self, area):
        """Pressure (Pa) above which the SRM is pulled to the tip: 2 (F_fric + F_I) / A."""
        area = require_positive("area", area)
        return 2.0 * (self.friction_force + self.inversion_force) / area

    def hold_pressure(self, area):
        """Pressure (Pa) below which the SRM holds: 2 (F_fric - F_I) / A, at least 0."""
        area = require_positive("area", area)
        return max(0.0, 2.0 * (self.friction_force - self.inversion_force)) / area

    def regime(self, pressure, area) -> SrmRegime:
        """The regime of eq. 3.9 at ``pressure`` (Pa) for a body of cross-section ``area``."""
        pressure = float(require_nonnegative("pressure", pressure))
        if pressure > self.advance_pressure(area):
            return SrmRegime.ADVANCES
        if pressure < self.hold_pressure(area):
            return SrmRegime.HOLDS
        return SrmRegime.CREEPS


def advance_pressure_spread(friction_mean, friction_sd, inversion_mean, inversion_sd, area):
    """Mean and SD (Pa) of the advance threshold 2 (F_fric + F_I) / A.

    The threshold is linear in the two forces, so with independent errors the
    SD is 2 sqrt(sd_fric^2 + sd_I^2) / A exactly.
    """
    friction_sd = require_nonnegative("friction_sd", friction_sd)
    inversion_sd = require_nonnegative("inversion_sd", inversion_sd)
    mean = SrmContact(friction_mean, inversion_mean).advance_pressure(area)
    return mean, 2.0 * np.hypot(friction_sd, inversion_sd) / area


def advance_pressure_samples(rng: np.random.Generator, friction_mean, friction_sd,
                             inversion_mean, inversion_sd, area, count: int) -> np.ndarray:
    """Monte Carlo draws (Pa) of the advance threshold 2 (F_fric + F_I) / A.

    The two forces (N) are drawn from independent normals, clipped to stay
    physical: the friction positive, the inversion force non-negative.

    Args:
        rng: the random generator.
        friction_mean, friction_sd: F_fric mean and SD (N).
        inversion_mean, inversion_sd: F_I mean and SD (N).
        area: body cross-section (m^2).
        count: number of draws (>= 1).
    """
    area = require_positive("area", area)
    count = int(require_positive("count", count))
    friction = np.clip(rng.normal(friction_mean, friction_sd, count), 1e-6, None)
    inversion = np.clip(rng.normal(inversion_mean, inversion_sd, count), 0.0, None)
    return 2 * (friction + inversion) / area


@dc.dataclass
class TorqueScaling:
    """Motor torques and spool capacity of robots scaled from one design (eqs. 3.3-3.8).

    Attributes:
        robot_diameter: robot diameters (m).
        reel_torque: reel motor torque (N m) per diameter (eq. 3.6).
        steer_torque: steering motor torque (N m) per diameter (eq. 3.8).
        spool_length: tail (m) the scaled spool holds (eq. 3.3).
    """

    robot_diameter: np.ndarray
    reel_torque: np.ndarray
    steer_torque: np.ndarray
    spool_length: np.ndarray


def torque_scaling(max_pressure, robot_diameters, spool_to_robot, inversion_force,
                   friction_force, pitch, bar_radius) -> TorqueScaling:
    """Torques and capacity when the spool scales with the robot.

    Args:
        max_pressure: P_max (Pa).
        robot_diameters: robot diameters (m).
        spool_to_robot: spool diameter / robot diameter of the design.
        inversion_force: F_I (N), the same at every size.
        friction_force: F_fric (N), the same at every size.
        pitch: spiral constant a (m) of the tail.
        bar_radius: reel bar radius b (m).
    """
    d = np.asarray(robot_diameters, dtype=float)
    spool = spool_to_robot * d / 2
    return TorqueScaling(
        robot_diameter=d,
        reel_torque=retraction_torque(max_pressure, d / 2, spool, inversion_force,
                                      friction_force),
        steer_torque=steering_torque(max_pressure, d / 2),
        spool_length=spool_length(spool, pitch, bar_radius))


@dc.dataclass
class ReelComparison:
    """Pressure to grow along a course with a base reel and with an SRM (Fig. 3.6).

    Attributes:
        path_angle_deg: body curvature (deg) accumulated at the end of each straight leg.
        peak_pressure: per robot (``"base reel"``, ``"SRM (tip reel)"``), the peak
            required pressure (Pa) on each straight leg.
    """

    path_angle_deg: np.ndarray
    peak_pressure: dict[str, np.ndarray]


def compare_reels(body: EvertingBody, geometry: PathGeometry, srm_tip_gap: float,
                  samples_per_leg: int) -> ReelComparison:
    """Eq. 3.1 for a base reel (tail through every bend) against an SRM (tail at the tip).

    The walls are pegs that the body wraps, so the buckling stiffnesses do not
    matter (set to 1 N/m) and the skin is long enough never to run out.

    Args:
        body: the robot's body (Y, C, mu_c).
        geometry: the compiled peg course.
        srm_tip_gap: tail between the SRM and the tip (m).
        samples_per_leg: evaluated tip positions on each straight leg (>= 2).
    """
    srm_tip_gap = require_nonnegative("srm_tip_gap", srm_tip_gap)
    if samples_per_leg < 2:
        raise ValueError(f"samples_per_leg must be >= 2, got {samples_per_leg!r}")
    common = dict(body=body, wall_mu=0.3, axial_stiffness=1.0, shear_stiffness=1.0,
                  material_length=10 * geometry.length)
    robots = {"base reel": VineProperties(tail="base_reel", **common),
              "SRM (tip reel)": VineProperties(tail="tip_store", tip_tail_length=srm_tip_gap,
                                               **common)}
    starts = np.concatenate([[0.0], geometry.bend_end])
    ends = np.concatenate([geometry.bend_start, [geometry.length]])
    peaks = {name: np.array([required_pressure(np.linspace(a, b, samples_per_leg), geometry,
                                               vine).max() for a, b in zip(starts, ends)])
             for name, vine in robots.items()}
    return ReelComparison(path_angle_deg=np.rad2deg(body_curvature(ends, geometry)),
                          peak_pressure=peaks)


@dc.dataclass(frozen=True)
class SpoolDesign:
    """The tail's spiral on the SRM reel (eqs. 3.2-3.3).

    Attributes:
        folds: times the lay-flat tail is folded to fit the reel.
        pitch: spiral constant a (m) at the measured packing.
        ideal_pitch: spiral constant a (m) at perfect packing.
        bar_radius: reel bar radius b (m).
    """

    folds: int
    pitch: float
    ideal_pitch: float
    bar_radius: float

    def length(self, outer_radius, ideal: bool = False):
        """Tail (m) held by a spool of ``outer_radius`` (m), measured or perfect packing."""
        return spool_length(outer_radius, self.ideal_pitch if ideal else self.pitch,
                            self.bar_radius)

    def radius_for(self, length) -> float:
        """Outer spool radius (m) that holds ``length`` (m) at the measured packing."""
        return spool_radius_for_length(length, self.pitch, self.bar_radius)


def design_spool(robot_diameter, reel_width, thickness, packing, bar_radius) -> SpoolDesign:
    """The spiral of a robot's tail on a reel of the SRM.

    Args:
        robot_diameter: body diameter D (m); the flat tail is pi D / 2 wide.
        reel_width: width of the reel (m) the folded tail must fit.
        thickness: fabric thickness t (m).
        packing: measured packing as a fraction of the theoretical density, in (0, 1].
        bar_radius: reel bar radius b (m).
    """
    folds = folds_needed(robot_diameter, reel_width)
    return SpoolDesign(folds=folds, pitch=layer_pitch(thickness, folds, packing),
                       ideal_pitch=layer_pitch(thickness, folds, 1.0),
                       bar_radius=float(require_nonnegative("bar_radius", bar_radius)))
