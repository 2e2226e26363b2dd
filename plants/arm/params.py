"""Parameters of a pneumatic soft arm, loaded from a YAML arms file (units in the names).

An arms file maps arm names to ``ArmParams``; ``plants/arm/arms.yaml`` holds the
dissertation's Robot 1 and Robot 2, and a new arm is another named entry.
"""

import dataclasses as dc
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.yaml import yaml_dump, yaml_load_file, yaml_load_typed

from plants.arm.sensors import MarkerParams
from plants.common.units import CM, GRAM, KPA
from plants.common.validation import require_in_range, require_nonnegative, require_positive

ARM_PARAMS_FILE = Path(__file__).parent / "arms.yaml"
VALVES = ("flow_pair", "regulator")
# Drake's discrete solvers that integrate the body's joint stiffness implicitly
# (MultibodyPlantConfig.discrete_contact_approximation). TAMSI applies it
# explicitly and diverges at the arms' stiffness (NaN within 2 s at 1 ms).
CONTACT_APPROXIMATIONS = ("sap", "lagged", "similar")
MOMENT_CAPS = ("per_axis", "magnitude")


@dc.dataclass
class MuscleParams:
    """One fabric muscle along the body.

    Attributes:
        angle_deg: angle around the body of its attachment at the mount.
        helix_deg: extra angle around the body gained from mount to tip
            (0: straight along the body; non-zero makes it bend and twist).
        diameter_cm: diameter of the inflated muscle.
    """

    angle_deg: float = 0.0
    helix_deg: float = 0.0
    diameter_cm: float = 1.25


@dc.dataclass
class ArmParams:
    """A soft arm hanging from a fixed mount (gravity -z).

    Attributes:
        name: a label.
        length_cm: body length.
        segment_count: rigid segments of the discretised body.
        body_diameter_cm: diameter of the main body (without muscles).
        body_mass_g: mass of body, muscles and trackers, spread evenly.
        tip_mass_g: extra mass at the tip.
        body_pressure_kpa: pressure of the main body.
        membrane_stiffness_n_per_m: axial membrane stiffness E t of the
            body's fabric; the bending stiffness is E t pi r^3.
        twist_membrane_stiffness_n_per_m: shear membrane stiffness G t; the
            torsional stiffness is 2 pi r^3 G t (only with ``twist``).
        twist: whether segments can twist about the body axis.
        damping_ratio: structural damping of the fabric body, as the modal
            damping ratio it gives the first bending mode.
        muscles: the muscles.
        antagonist_pairs: pairs of muscle indices that oppose each other
            (for co-contraction in training inputs).
        muscle_max_contraction: free contraction of a muscle (zero force).
        muscle_strap_stiffness_n: pull per unit stretch (N) of a muscle
            stretched past its rest length, pressurised or not: the fabric
            tube is then a strap along its threads (see ``muscles``).
        muscle_force_factor: fitted share of the ideal McKibben force that
            the fabric muscle delivers (see ``muscles.muscle_tension``).
        muscle_pressure_max_kpa: supply pressure, the muscle pressure at the
            top of the duty range.
        valve: ``flow_pair`` (inlet and exhaust flow valves, exhaust command
            1 - u; sigmoidal pressure) or ``regulator`` (a proportional
            pressure regulator, set point linear in the command); see
            ``muscles`` for both.
        exhaust_pressure_kpa: gauge pressure behind the exhaust ports
            (negative for vacuum); the muscle pressure never falls below it.
        regulator_min_kpa: the regulator's lowest set point (``regulator``),
            at the bottom of the duty range.
        valve_time_constant_ms: first-order lag of each muscle's pressure.
        duty_range: [low, high] commands of the valves' active region.
        time_step_ms: discrete step of the MultibodyPlant (SAP).
        muscle_update_ms: period of the valves and of the muscles' force on
            the plant: equal to ``time_step_ms`` (evaluated at every plant
            step) or a whole multiple of it, at most half the valve time
            constant (held between updates; see ``plants.arm.muscles``).
        discrete_contact_approximation: Drake's discrete solver model, one of
            ``CONTACT_APPROXIMATIONS`` (it also picks how SAP treats the
            joints' stiffness and damping).
        body_moment_cap: how the body's bending moment is held to the collapse
            moment: ``per_axis`` (SAP's effort limit on each bending
            actuator, exact in the step) or ``magnitude`` (on the moment's
            magnitude, by moving the joints' PD targets; see
            ``plants.arm.plant``).
        self_contact: whether non-adjacent segments collide (a sphere of
            ``contact_diameter_cm`` at each segment's middle, point contact).
        contact_diameter_cm: the body's largest diameter, muscles inflated.
        contact_stiffness_n_per_m: point-contact stiffness of the body.
        contact_dissipation_s_per_m: its Hunt-Crossley dissipation.
        contact_friction: its Coulomb friction coefficient.
    """

    name: str = "arm"
    length_cm: float = 45.0
    segment_count: int = 12
    body_diameter_cm: float = 4.0
    body_mass_g: float = 40.0
    tip_mass_g: float = 0.0
    body_pressure_kpa: float = 100.0
    membrane_stiffness_n_per_m: float = 30000.0
    twist_membrane_stiffness_n_per_m: float = 3000.0
    twist: bool = False
    damping_ratio: float = 0.1
    muscles: list[MuscleParams] = dc.field(default_factory=list)
    antagonist_pairs: list[list[int]] = dc.field(default_factory=list)
    muscle_max_contraction: float = 0.35
    muscle_strap_stiffness_n: float = 300.0
    muscle_force_factor: float = 1.0
    muscle_pressure_max_kpa: float = 200.0
    valve: str = "flow_pair"
    exhaust_pressure_kpa: float = -80.0
    regulator_min_kpa: float = 1.0
    valve_time_constant_ms: float = 10.0
    duty_range: list[float] = dc.field(default_factory=lambda: [0.3, 0.85])
    time_step_ms: float = 1.0
    muscle_update_ms: float = 1.0
    discrete_contact_approximation: str = "lagged"
    body_moment_cap: str = "per_axis"
    self_contact: bool = True
    contact_diameter_cm: float = 6.0
    contact_stiffness_n_per_m: float = 5.0e4
    contact_dissipation_s_per_m: float = 2.0
    contact_friction: float = 0.5

    # SI views ----------------------------------------------------------
    @property
    def length(self) -> float:
        return self.length_cm * CM

    @property
    def segment_length(self) -> float:
        return self.length / self.segment_count

    @property
    def body_radius(self) -> float:
        return self.body_diameter_cm * CM / 2

    @property
    def bending_stiffness(self) -> float:
        """EI (N m^2) of the inflated body: E t pi r^3."""
        return self.membrane_stiffness_n_per_m * np.pi * self.body_radius**3

    @property
    def torsional_stiffness(self) -> float:
        """GJ (N m^2) of the body: 2 pi r^3 G t."""
        return 2 * np.pi * self.twist_membrane_stiffness_n_per_m * self.body_radius**3

    @property
    def segment_mass(self) -> float:
        return self.body_mass_g * GRAM / self.segment_count

    @property
    def muscle_pressure_max(self) -> float:
        return self.muscle_pressure_max_kpa * KPA

    @property
    def schedule(self) -> str:
        """The plant's schedule in words, e.g. "2 ms lagged plant, muscles every 4 ms"."""
        return (f"{self.time_step_ms:g} ms {self.discrete_contact_approximation} plant, "
                f"muscles every {self.muscle_update_ms:g} ms")

    @property
    def exhaust_pressure(self) -> float:
        return self.exhaust_pressure_kpa * KPA

    @property
    def regulator_min(self) -> float:
        return self.regulator_min_kpa * KPA


def validate_arm(p: ArmParams) -> None:
    """Raises ValueError naming the field for any bad arm parameter."""
    if int(p.segment_count) != p.segment_count or p.segment_count < 2:
        raise ValueError(f"segment_count must be an integer >= 2, got {p.segment_count!r}")
    for key in ("length_cm", "body_diameter_cm", "body_mass_g", "body_pressure_kpa",
                "membrane_stiffness_n_per_m", "twist_membrane_stiffness_n_per_m",
                "damping_ratio", "muscle_force_factor", "muscle_pressure_max_kpa",
                "valve_time_constant_ms", "time_step_ms", "muscle_update_ms",
                "contact_diameter_cm", "contact_stiffness_n_per_m"):
        require_positive(key, getattr(p, key))
    ratio = p.muscle_update_ms / p.time_step_ms
    if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
        raise ValueError(f"muscle_update_ms must be a whole multiple (>= 1) of time_step_ms = "
                         f"{p.time_step_ms:g}, got {p.muscle_update_ms!r}")
    if p.muscle_update_ms > p.time_step_ms and p.muscle_update_ms > p.valve_time_constant_ms / 2:
        raise ValueError(f"muscle_update_ms must be at most half the valve time constant "
                         f"({p.valve_time_constant_ms / 2:g} ms) to hold the muscle force, got "
                         f"{p.muscle_update_ms!r}")
    if p.discrete_contact_approximation not in CONTACT_APPROXIMATIONS:
        raise ValueError(f"discrete_contact_approximation must be one of "
                         f"{CONTACT_APPROXIMATIONS}, got {p.discrete_contact_approximation!r}")
    if p.body_moment_cap not in MOMENT_CAPS:
        raise ValueError(f"body_moment_cap must be one of {MOMENT_CAPS}, got "
                         f"{p.body_moment_cap!r}")
    require_nonnegative("tip_mass_g", p.tip_mass_g)
    require_nonnegative("muscle_strap_stiffness_n", p.muscle_strap_stiffness_n)
    require_nonnegative("contact_dissipation_s_per_m", p.contact_dissipation_s_per_m)
    require_nonnegative("contact_friction", p.contact_friction)
    require_in_range("muscle_max_contraction", p.muscle_max_contraction, 0.01, 0.9)
    if not p.muscles:
        raise ValueError("muscles must list at least one muscle, got none")
    for i, m in enumerate(p.muscles):
        require_positive(f"muscles[{i}].diameter_cm", m.diameter_cm)
        require_in_range(f"muscles[{i}].angle_deg", m.angle_deg, -360.0, 360.0,
                         closed_high=True)
        require_in_range(f"muscles[{i}].helix_deg", m.helix_deg, -360.0, 360.0,
                         closed_high=True)
    for pair in p.antagonist_pairs:
        if len(pair) != 2 or pair[0] == pair[1] or not all(0 <= m < len(p.muscles) for m in pair):
            raise ValueError(f"antagonist_pairs entry {pair!r} must name two different muscles "
                             f"among the {len(p.muscles)}")
    if len(p.duty_range) != 2 or not 0.0 <= p.duty_range[0] < p.duty_range[1] <= 1.0:
        raise ValueError(f"duty_range must be [low, high] within [0, 1], got {p.duty_range!r}")
    if p.valve not in VALVES:
        raise ValueError(f"valve must be one of {VALVES}, got {p.valve!r}")
    require_in_range("exhaust_pressure_kpa", p.exhaust_pressure_kpa, -101.325, 0.0,
                     closed_high=True)
    if p.valve == "regulator":
        require_in_range("regulator_min_kpa", p.regulator_min_kpa, p.exhaust_pressure_kpa,
                         p.muscle_pressure_max_kpa)


def arm_names(filename: str | Path | None = None) -> list[str]:
    """The names of the arms in an arms file (``plants/arm/arms.yaml`` by default)."""
    return list(_arms_file(filename)[1])


def load_arm(name: str, filename: str | Path | None = None) -> ArmParams:
    """The named arm (``robot1``, ``robot2``, or your own) from an arms file.

    Raises:
        ValueError: the file is missing, has no arm ``name``, gives a key that
            is not an arm parameter, or gives a bad value; the message names
            the file, the arm and the field.
    """
    path, entries = _arms_file(filename)
    if name not in entries:
        raise ValueError(f"arms_file {path} has no arm {name!r}; it has: "
                         f"{', '.join(map(str, entries)) or 'none'}")
    entry = entries[name]
    if not isinstance(entry, dict):
        raise ValueError(f"arms_file {path}: arm {name!r} must be a mapping of arm parameters, "
                         f"got {entry!r}")
    _check_keys(f"{name}", entry, ArmParams, path)
    for i, muscle in enumerate(entry.get("muscles") or []):
        if not isinstance(muscle, dict):
            raise ValueError(f"arms_file {path}: {name}.muscles[{i}] must be a mapping, "
                             f"got {muscle!r}")
        _check_keys(f"{name}.muscles[{i}]", muscle, MuscleParams, path)
    try:
        params = yaml_load_typed(schema=ArmParams, filename=str(path), child_name=name)
    except (RuntimeError, TypeError, ValueError) as err:
        field = next((key for key in entry if not _loads(key, entry[key])), None)
        where = f"{name}.{field} = {entry[field]!r}" if field is not None else f"arm {name!r}"
        raise ValueError(f"arms_file {path}: {where}: {' '.join(str(err).split())}") from err
    try:
        validate_arm(params)
    except ValueError as err:
        raise ValueError(f"arms_file {path}: arm {name!r}: {err}") from err
    return params


def load_arms(names, filename: str | Path | None = None) -> dict[str, ArmParams]:
    """{name: arm} for each of ``names``, in order (see ``load_arm``)."""
    names = list(names)
    if not names:
        raise ValueError("arms must name at least one arm, got none")
    if len(set(names)) != len(names):
        raise ValueError(f"arms must not repeat a name, got {names}")
    return {name: load_arm(name, filename) for name in names}


def default_markers(arm: ArmParams, rate_hz: float = 60.0) -> MarkerParams:
    """Markers for an arm whose study gives none: a tracker set on the backbone at
    every third segment end (Robot 1's four on twelve segments), at least two."""
    return MarkerParams(layout="backbone", count=max(2, arm.segment_count // 3), rate_hz=rate_hz)


def short_name(name: str) -> str:
    """The prefix of an arm's metric keys: ``r1`` and ``r2`` for the dissertation's
    Robot 1 and Robot 2 (``helical_sec42`` is Robot 2's body on the Sec. 4.2 valves),
    the arm's own name for any other."""
    return {"robot1": "r1", "robot2": "r2", "helical_sec42": "r2"}.get(name, name)


def display_name(name: str) -> str:
    """``Robot 1`` and ``Robot 2`` for the dissertation's arms, any other arm by its name."""
    return {"robot1": "Robot 1", "robot2": "Robot 2",
            "helical_sec42": "Robot 2 (Sec. 4.2 flow valves)"}.get(name, name)


def _arms_file(filename) -> tuple[Path, dict]:
    path = Path(filename) if filename is not None else ARM_PARAMS_FILE
    if not path.is_file():
        raise ValueError(f"arms_file {path}: no such file")
    try:
        entries = yaml_load_file(str(path))
    except yaml.YAMLError as err:
        raise ValueError(f"arms_file {path}: not readable as YAML: "
                         f"{' '.join(str(err).split())}") from err
    if not isinstance(entries, dict):
        raise ValueError(f"arms_file {path} must map arm names to arm parameters, "
                         f"got {type(entries).__name__}")
    return path, entries


def _loads(key: str, value) -> bool:
    """Whether ``key: value`` alone loads as an ``ArmParams`` field."""
    try:
        yaml_load_typed(schema=ArmParams, data=yaml_dump({key: value}))
    except (RuntimeError, TypeError, ValueError):
        return False
    return True


def _check_keys(where: str, entry: dict, schema, path: Path) -> None:
    allowed = [f.name for f in dc.fields(schema)]
    unknown = [key for key in entry if key not in allowed]
    if unknown:
        raise ValueError(f"arms_file {path}: {where}.{unknown[0]} is not a parameter of "
                         f"{schema.__name__}; allowed: {', '.join(allowed)}")
