"""The design insights of Haggerty 2023, Sec. 2.5, from the composite path model (eq. 2.10).

``ScaledVine`` carries the Ch. 2 fits (wrap-test tail, Fichter membrane
stiffnesses, wall thickness) to a robot of any diameter: the yield pressure
scales as Y (D_ref / D)^n (n = 2 keeps the yield force Y A constant), the
tail constants and stiffnesses stay those fitted. On top of it:

* ``evaluate_path``: the required pressure along a path, with the band that the
  spread of the measured yield pressure gives (Fig. 2.7).
* ``scale_sweep``: several diameters on one path against their burst pressures
  (Fig. 2.9).
* ``compare_tails``: an inverted tail against a rolled (tip-stored) tail on the
  concentric-cylinder wrap (Fig. 2.11), and ``burst_revolutions``, its closed form.
* ``compliance_ratio`` and ``compliance_sweep``: a rigid against a bias-cut
  compliant fabric (Fig. 2.8).

All quantities are SI (m, Pa, N) unless a name says otherwise.
"""

import dataclasses as dc

import numpy as np

from plants.common.units import CM, KPA
from plants.common.validation import require_positive
from plants.vine.body import EvertingBody
from plants.vine.eversion import threshold_pressure
from plants.vine.membrane import off_axis_stiffness
from plants.vine.path import (
    PathGeometry,
    VineProperties,
    axial_contacts,
    compile_path,
    concentric_wrap_path,
    evaluation_positions,
    required_pressure,
    tail_tension,
)


@dc.dataclass(frozen=True)
class ScaledVine:
    """A robot family: the reference body's fits carried to any diameter.

    Attributes:
        robot: the reference body (its diameter and skin; Y, C, mu_c are replaced).
        yield_pressure: measured Y (Pa) at the reference diameter.
        yield_scaling_exponent: n in Y(D) = Y (D_ref / D)^n.
        hold_tension: fitted tail tension C (N).
        capstan_mu: fitted capstan friction mu_c.
        axial_stiffness: fitted membrane E t (N/m).
        shear_stiffness: fitted membrane G t (N/m).
        wall_thickness: skin thickness (m) for the burst pressure.
        wall_mu: wall friction of the path's contacts.
    """

    robot: EvertingBody
    yield_pressure: float
    yield_scaling_exponent: float
    hold_tension: float
    capstan_mu: float
    axial_stiffness: float
    shear_stiffness: float
    wall_thickness: float
    wall_mu: float

    def yield_at(self, diameter_cm: float) -> float:
        """Y (Pa) at ``diameter_cm``, scaled from the reference robot's."""
        require_positive("diameter_cm", diameter_cm)
        ratio = self.robot.diameter_cm / diameter_cm
        return self.yield_pressure * ratio**self.yield_scaling_exponent

    def body_at(self, diameter_cm: float) -> EvertingBody:
        """The body at ``diameter_cm`` with the fitted tail and the scaled yield."""
        return dc.replace(self.robot, diameter_cm=diameter_cm,
                          yield_pressure_kpa=self.yield_at(diameter_cm) / KPA,
                          hold_tension_n=self.hold_tension, capstan_mu=self.capstan_mu)

    def burst_at(self, diameter_cm: float) -> float:
        """Burst pressure (Pa) of the body at ``diameter_cm``."""
        return self.body_at(diameter_cm).burst_pressure(self.wall_thickness)

    def vine(self, diameter_cm: float, material_length: float, **overrides) -> VineProperties:
        """Path-model properties at ``diameter_cm`` with ``material_length`` (m) of skin.

        Args:
            diameter_cm: body diameter (cm).
            material_length: skin on the robot (m), everted or not.
            **overrides: any other ``VineProperties`` field (tail model, stiffnesses).
        """
        values = dict(body=self.body_at(diameter_cm), wall_mu=self.wall_mu,
                      axial_stiffness=self.axial_stiffness,
                      shear_stiffness=self.shear_stiffness, material_length=material_length)
        values.update(overrides)
        return VineProperties(**values)


@dc.dataclass
class PathEvaluation:
    """Eq. 2.10 along one path.

    Attributes:
        positions: tip positions along the path (m).
        pressure: required pressure (Pa) with the nominal yield.
        band: required pressure (Pa) for each named yield pressure of ``evaluate_path``.
        axial: per wall contact, True where it buckles axially (else transversely).
        per_bend: required pressure (Pa) with eq. 2.10's printed per-bend capstan sum.
    """

    positions: np.ndarray
    pressure: np.ndarray
    band: dict[str, np.ndarray]
    axial: np.ndarray
    per_bend: np.ndarray


def evaluate_path(geometry: PathGeometry, vine: VineProperties, step: float,
                  yields_kpa: dict[str, float]) -> PathEvaluation:
    """The required pressure along ``geometry`` and its band over yield pressures.

    Args:
        geometry: the compiled path.
        vine: the robot.
        step: spacing of the evaluated tip positions (m).
        yields_kpa: named yield pressures (kPa), e.g. mean +/- SD, min and max.
    """
    s = evaluation_positions(geometry, step)
    band = {}
    for name, value in yields_kpa.items():
        body = dc.replace(vine.body, yield_pressure_kpa=value)
        band[name] = required_pressure(s, geometry, dc.replace(vine, body=body))
    return PathEvaluation(
        positions=s, pressure=required_pressure(s, geometry, vine), band=band,
        axial=axial_contacts(geometry, vine),
        per_bend=required_pressure(s, geometry, dc.replace(vine, capstan_model="per_bend")))


@dc.dataclass
class ScaleRow:
    """One diameter of ``scale_sweep``.

    Attributes:
        diameter: body diameter (cm).
        peak: peak required pressure (Pa) over the path.
        burst: burst pressure (Pa).
        completes: the robot reaches the path's end below its burst pressure.
        bursts_first: it bursts already at its first axial buckle.
        fraction: peak / burst.
        positions: tip positions (m) up to where it bursts (or the end).
        pressure: required pressure (Pa) at ``positions``.
    """

    diameter: float
    peak: float
    burst: float
    completes: bool
    bursts_first: bool
    fraction: float
    positions: np.ndarray
    pressure: np.ndarray

    def summary(self) -> dict:
        """The scalar fields as plain floats and bools (for JSON)."""
        return dict(diameter=float(self.diameter), peak=float(self.peak),
                    burst=float(self.burst), completes=bool(self.completes),
                    bursts_first=bool(self.bursts_first), fraction=float(self.fraction))


def scale_sweep(family: ScaledVine, geometry: PathGeometry, step: float, diameters_cm,
                material_length: float) -> list[ScaleRow]:
    """Each diameter of ``family`` along ``geometry`` against its burst pressure.

    Args:
        family: the scaled robot.
        geometry: the compiled path.
        step: spacing of the evaluated tip positions (m).
        diameters_cm: the diameters (cm).
        material_length: skin on each robot (m).
    """
    s = evaluation_positions(geometry, step)
    rows = []
    for d in diameters_cm:
        vine = family.vine(d, material_length)
        pressure = required_pressure(s, geometry, vine)
        burst = family.burst_at(d)
        over = np.nonzero(pressure >= burst)[0]
        reach = s[over[0]] if over.size else geometry.length
        first_axial = geometry.contact_position[axial_contacts(geometry, vine)][:1]
        at_first = required_pressure(first_axial, geometry, vine)
        shown = s <= reach
        rows.append(ScaleRow(diameter=d, peak=pressure.max(), burst=burst,
                             completes=not over.size,
                             bursts_first=bool(np.any(at_first >= burst)),
                             fraction=pressure.max() / burst,
                             positions=s[shown], pressure=pressure[shown]))
    return rows


def burst_revolutions(body: EvertingBody, capstan_mu: float, burst: float) -> float:
    """Wrap (revolutions) at which Y + C exp(mu_c theta) / A reaches ``burst`` (Pa)."""
    excess = (burst - body.yield_pressure) * body.area / body.hold_tension_n
    return float(np.log(excess) / capstan_mu / (2 * np.pi))


@dc.dataclass
class TailComparison:
    """Inverted against rolled tail on the concentric-cylinder wrap.

    Attributes:
        revolutions: tip position in revolutions between the cylinders.
        burst: burst pressure (Pa) of the body.
        vines: the two robots, keys ``"inverted"`` and ``"rolled"``.
        pressure: required pressure (Pa) per robot at ``revolutions``.
        burst_revolution: revolutions at which each robot first reaches ``burst``
            (None if it never does).
    """

    revolutions: np.ndarray
    burst: float
    vines: dict[str, VineProperties]
    pressure: dict[str, np.ndarray]
    burst_revolution: dict[str, float | None]

    def until_burst(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(revolutions, pressure) of robot ``name`` up to where it bursts."""
        end = self.burst_revolution[name]
        shown = self.revolutions <= (self.revolutions[-1] if end is None else end)
        return self.revolutions[shown], self.pressure[name][shown]


def compare_tails(family: ScaledVine, diameter_cm: float, mean_radius_cm: float,
                  revolutions: float, bends_per_revolution: int,
                  inverted_material_revolutions: float, rolled_inverted_length_cm: float,
                  rolled_extra_pressure_kpa: float, samples_per_turn: int) -> TailComparison:
    """An inverted and a rolled (tip-stored) tail grown between two concentric cylinders.

    Args:
        family: the scaled robot.
        diameter_cm: body diameter (cm).
        mean_radius_cm: mean radius of the gap between the cylinders (cm).
        revolutions: turns of the path.
        bends_per_revolution: wall contacts per turn.
        inverted_material_revolutions: skin of the inverted robot, in turns.
        rolled_inverted_length_cm: inverted skin behind the rolled robot's tip store (cm).
        rolled_extra_pressure_kpa: extra pressure the tip store needs (kPa).
        samples_per_turn: evaluated tip positions per turn.
    """
    turn_length = 2 * np.pi * mean_radius_cm * CM
    geometry = compile_path(concentric_wrap_path(mean_radius_cm, revolutions,
                                                 bends_per_revolution))
    s = evaluation_positions(geometry, turn_length / samples_per_turn)
    burst = family.burst_at(diameter_cm)
    vines = {
        "inverted": family.vine(diameter_cm, inverted_material_revolutions * turn_length),
        "rolled": family.vine(diameter_cm, revolutions * turn_length, tail="tip_store",
                              tip_tail_length=rolled_inverted_length_cm * CM,
                              tip_store_extra_pressure=rolled_extra_pressure_kpa * KPA),
    }
    revs = s / turn_length
    pressure, burst_revolution = {}, {}
    for name, vine in vines.items():
        pressure[name] = required_pressure(s, geometry, vine)
        over = np.nonzero(pressure[name] >= burst)[0]
        burst_revolution[name] = float(revs[over[0]]) if over.size else None
    return TailComparison(revolutions=revs, burst=burst, vines=vines, pressure=pressure,
                          burst_revolution=burst_revolution)


@dc.dataclass
class ComplianceResult:
    """Rigid against compliant fabric along one path.

    Attributes:
        positions: tip positions (m).
        vines: the two robots, keys ``"rigid"`` and ``"compliant"``.
        pressure: required pressure (Pa) per robot.
        ratio: peak pressure, rigid / compliant.
        all_transverse_ratio: the rigid peak over the compliant robot's pressure if
            every wall contact buckled sideways (eq. 2.2 with the tail tension).
    """

    positions: np.ndarray
    vines: dict[str, VineProperties]
    pressure: dict[str, np.ndarray]
    ratio: float
    all_transverse_ratio: float


def compliance_ratio(family: ScaledVine, geometry: PathGeometry, step: float,
                     diameter_cm: float, material_length: float, thread_stiffness: float,
                     weave_shear_stiffness: float, poisson_ratio: float,
                     rigid_thread_angle_deg: float,
                     compliant_thread_angle_deg: float) -> ComplianceResult:
    """Peak pressures of the same woven skin cut at two thread angles.

    The orthotropic fabric (thread stiffness E_1 = E_2, weave shear G_12) is
    rotated to each angle; its axial and shear stiffnesses enter Fichter's
    eq. 2.9 through the path model.

    Args:
        family: the scaled robot (its fitted stiffnesses are replaced).
        geometry: the compiled path.
        step: spacing of the evaluated tip positions (m).
        diameter_cm: body diameter (cm).
        material_length: skin on the robot (m).
        thread_stiffness: E_1 t = E_2 t (N/m).
        weave_shear_stiffness: G_12 t (N/m).
        poisson_ratio: nu_12 of the fabric.
        rigid_thread_angle_deg: thread angle of the rigid body (deg from the axis).
        compliant_thread_angle_deg: thread angle of the compliant body (deg).
    """
    s = evaluation_positions(geometry, step)
    vines, pressure = {}, {}
    for name, angle in (("rigid", rigid_thread_angle_deg),
                        ("compliant", compliant_thread_angle_deg)):
        axial, shear = off_axis_stiffness(thread_stiffness, thread_stiffness,
                                          weave_shear_stiffness, poisson_ratio,
                                          np.deg2rad(angle))
        vines[name] = family.vine(diameter_cm, material_length, axial_stiffness=axial,
                                  shear_stiffness=shear)
        pressure[name] = required_pressure(s, geometry, vines[name])
    rigid_peak = pressure["rigid"].max()
    body = vines["compliant"].body
    sideways = threshold_pressure(body.yield_pressure, body.radius,
                                  tail_tension(s, geometry, vines["compliant"]))
    return ComplianceResult(positions=s, vines=vines, pressure=pressure,
                            ratio=float(rigid_peak / pressure["compliant"].max()),
                            all_transverse_ratio=float(rigid_peak / sideways.max()))


def compliance_sweep(family: ScaledVine, geometry: PathGeometry, step: float,
                     diameter_cm: float, material_length: float, thread_stiffness: float,
                     shear_ratios, poisson_ratio: float, rigid_thread_angle_deg: float,
                     compliant_thread_angle_deg: float) -> np.ndarray:
    """``compliance_ratio`` for each weave shear G_12 = ratio * E_1 in ``shear_ratios``."""
    return np.array([
        compliance_ratio(family, geometry, step, diameter_cm, material_length,
                         thread_stiffness, r * thread_stiffness, poisson_ratio,
                         rigid_thread_angle_deg, compliant_thread_angle_deg).ratio
        for r in shear_ratios])
