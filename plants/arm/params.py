"""Parameters of a pneumatic soft arm, loaded from YAML (units in the names)."""

import dataclasses as dc
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from plants.common.units import CM, GRAM, KPA
from plants.common.validation import require_in_range, require_nonnegative, require_positive

ARM_PARAMS_FILE = Path(__file__).parent / "arms.yaml"
VALVES = ("flow_pair", "pressure")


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
        muscle_force_factor: fitted share of the ideal McKibben force that
            the fabric muscle delivers (see ``muscles.muscle_tension``).
        muscle_pressure_max_kpa: supply pressure, the muscle pressure at the
            top of the duty range.
        valve: ``flow_pair`` (inlet and exhaust flow valves, exhaust command
            1 - u; sigmoidal pressure) or ``pressure`` (a regulator, linear);
            see ``muscles`` for both.
        exhaust_pressure_kpa: gauge pressure behind the exhaust valves
            (``flow_pair``; negative for vacuum).
        valve_time_constant_ms: first-order lag of each muscle's pressure.
        duty_range: [low, high] duty cycles of the valves' active region.
        time_step_ms: discrete step of the MultibodyPlant (SAP).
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
    muscle_force_factor: float = 1.0
    muscle_pressure_max_kpa: float = 200.0
    valve: str = "flow_pair"
    exhaust_pressure_kpa: float = -80.0
    valve_time_constant_ms: float = 10.0
    duty_range: list[float] = dc.field(default_factory=lambda: [0.3, 0.85])
    time_step_ms: float = 1.0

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
    def exhaust_pressure(self) -> float:
        return self.exhaust_pressure_kpa * KPA


def validate_arm(p: ArmParams) -> None:
    """Raises ValueError naming the field for any bad arm parameter."""
    if int(p.segment_count) != p.segment_count or p.segment_count < 2:
        raise ValueError(f"segment_count must be an integer >= 2, got {p.segment_count!r}")
    for key in ("length_cm", "body_diameter_cm", "body_mass_g", "body_pressure_kpa",
                "membrane_stiffness_n_per_m", "twist_membrane_stiffness_n_per_m",
                "damping_ratio", "muscle_force_factor", "muscle_pressure_max_kpa",
                "valve_time_constant_ms", "time_step_ms"):
        require_positive(key, getattr(p, key))
    require_nonnegative("tip_mass_g", p.tip_mass_g)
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
    if p.valve == "flow_pair":
        require_in_range("exhaust_pressure_kpa", p.exhaust_pressure_kpa, -101.325, 0.0,
                         closed_high=True)
        if p.duty_range[0] >= 0.5:
            raise ValueError(f"duty_range low must be < 0.5 with valve 'flow_pair' (else inlet "
                             f"and exhaust are both shut at some command), got {p.duty_range!r}")


def load_arm(name: str, filename: str | Path | None = None) -> ArmParams:
    """The named arm (``robot1``, ``robot2``, or your own) from a YAML file."""
    path = Path(filename) if filename is not None else ARM_PARAMS_FILE
    params = yaml_load_typed(schema=ArmParams, filename=str(path), child_name=name)
    validate_arm(params)
    return params
