"""Parameters of the ``vine-environment`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

import numpy as np

from plants.common.validation import (
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
)
from plants.vine.body import EvertingBody, validate_body
from plants.vine.path import PathSpec, compile_path
from plants.vine.scenes import TransverseTest, validate_transverse_test


@dc.dataclass
class YieldStats:
    mean_kpa: float = 3.210
    sd_kpa: float = 0.509
    min_kpa: float = 2.301
    max_kpa: float = 4.036
    trials: int = 27


@dc.dataclass
class WrapTestData:
    wrap_angle_pi: list[float] = dc.field(default_factory=list)
    loaded_mass_g: list[float] = dc.field(default_factory=list)
    loaded_pressure_kpa: list[list[float]] = dc.field(default_factory=list)
    unloaded_pressure_kpa: list[float] = dc.field(default_factory=list)
    diameter_cm: Optional[float] = None


@dc.dataclass
class ClosedFormTransverse(TransverseTest):
    """The Fig. 2.5 grid for eq. 2.6, with the tested robot's diameter and wall friction."""

    diameter_cm: float = 2.4
    wall_mu: float = 0.3


@dc.dataclass
class AxialTest:
    diameter_cm: float = 2.4
    youngs_modulus_mpa: float = 303.0
    shear_modulus_mpa: float = 206.0
    buckle_length_cm: list[float] = dc.field(default_factory=list)
    measured_kpa: list[float] = dc.field(default_factory=list)
    printed_predicted_kpa: list[float] = dc.field(default_factory=list)


@dc.dataclass
class PathCase:
    material_length_cm: float = 200.0
    step_cm: float = 1.0
    path: PathSpec = dc.field(default_factory=PathSpec)


@dc.dataclass
class ScaleStudy:
    diameters_cm: list[float] = dc.field(default_factory=list)
    yield_scaling_exponent: float = 2.0


@dc.dataclass
class TailStudy:
    mean_radius_cm: float = 10.0
    revolutions: float = 6.0
    bends_per_revolution: int = 16
    inverted_material_revolutions: float = 12.0
    rolled_inverted_length_cm: float = 15.0
    rolled_extra_pressure_kpa: float = 1.0


@dc.dataclass
class ComplianceStudy:
    diameter_cm: float = 2.4
    thread_stiffness_n_per_m: float = 25000.0
    weave_shear_stiffness_n_per_m: float = 300.0
    poisson_ratio: float = 0.3
    rigid_thread_angle_deg: float = 0.0
    compliant_thread_angle_deg: float = 45.0
    shear_ratio_sweep: list[float] = dc.field(default_factory=list)


@dc.dataclass
class Params:
    yield_pressure: YieldStats = dc.field(default_factory=YieldStats)
    wrap_test: WrapTestData = dc.field(default_factory=WrapTestData)
    transverse: ClosedFormTransverse = dc.field(default_factory=ClosedFormTransverse)
    axial: AxialTest = dc.field(default_factory=AxialTest)
    robot: EvertingBody = dc.field(default_factory=EvertingBody)
    tortuous_path: PathCase = dc.field(default_factory=PathCase)
    all_axial_path: PathCase = dc.field(default_factory=PathCase)
    scale: ScaleStudy = dc.field(default_factory=ScaleStudy)
    tail: TailStudy = dc.field(default_factory=TailStudy)
    compliance: ComplianceStudy = dc.field(default_factory=ComplianceStudy)


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    y = params.yield_pressure
    for key in ("mean_kpa", "sd_kpa", "min_kpa", "max_kpa"):
        require_positive(f"yield_pressure.{key}", getattr(y, key))
    if not y.min_kpa <= y.mean_kpa <= y.max_kpa:
        raise ValueError(f"yield_pressure: need min_kpa <= mean_kpa <= max_kpa, got "
                         f"{y.min_kpa}, {y.mean_kpa}, {y.max_kpa}")
    w = params.wrap_test
    require_positive("wrap_test.wrap_angle_pi", w.wrap_angle_pi)
    require_positive("wrap_test.loaded_mass_g", w.loaded_mass_g)
    require_positive("wrap_test.loaded_pressure_kpa", np.ravel(w.loaded_pressure_kpa))
    require_positive("wrap_test.unloaded_pressure_kpa", w.unloaded_pressure_kpa)
    if np.shape(w.loaded_pressure_kpa) != (len(w.loaded_mass_g), len(w.wrap_angle_pi)):
        raise ValueError("wrap_test.loaded_pressure_kpa must have one row per loaded_mass_g and "
                         "one column per wrap_angle_pi, got shape "
                         f"{np.shape(w.loaded_pressure_kpa)}")
    if len(w.unloaded_pressure_kpa) != len(w.wrap_angle_pi):
        raise ValueError("wrap_test.unloaded_pressure_kpa needs one value per wrap_angle_pi, got "
                         f"{len(w.unloaded_pressure_kpa)}")
    if w.diameter_cm is not None:
        require_positive("wrap_test.diameter_cm", w.diameter_cm)
    t = params.transverse
    require_positive("transverse.diameter_cm", t.diameter_cm)
    require_friction("transverse.wall_mu", t.wall_mu)
    validate_transverse_test(t)
    a = params.axial
    for key in ("diameter_cm", "youngs_modulus_mpa", "shear_modulus_mpa"):
        require_positive(f"axial.{key}", getattr(a, key))
    for key in ("buckle_length_cm", "measured_kpa", "printed_predicted_kpa"):
        values = getattr(a, key)
        require_positive(f"axial.{key}", values)
        if len(values) != len(a.buckle_length_cm) or len(values) < 2:
            raise ValueError(f"axial.{key} needs one value per buckle length (>= 2), "
                             f"got {len(values)}")
    validate_body(params.robot, "robot.")
    for name in ("tortuous_path", "all_axial_path"):
        case = getattr(params, name)
        require_positive(f"{name}.material_length_cm", case.material_length_cm)
        require_positive(f"{name}.step_cm", case.step_cm)
        compile_path(case.path)
    require_positive("scale.diameters_cm", params.scale.diameters_cm)
    require_nonnegative("scale.yield_scaling_exponent", params.scale.yield_scaling_exponent)
    tail = params.tail
    for key in ("mean_radius_cm", "revolutions", "inverted_material_revolutions",
                "rolled_inverted_length_cm"):
        require_positive(f"tail.{key}", getattr(tail, key))
    require_nonnegative("tail.rolled_extra_pressure_kpa", tail.rolled_extra_pressure_kpa)
    if tail.bends_per_revolution < 1:
        raise ValueError(f"tail.bends_per_revolution must be >= 1, got {tail.bends_per_revolution}")
    c = params.compliance
    for key in ("diameter_cm", "thread_stiffness_n_per_m", "weave_shear_stiffness_n_per_m"):
        require_positive(f"compliance.{key}", getattr(c, key))
    require_in_range("compliance.poisson_ratio", c.poisson_ratio, 0.0, 0.5, closed_high=True)
    for key in ("rigid_thread_angle_deg", "compliant_thread_angle_deg"):
        require_in_range(f"compliance.{key}", getattr(c, key), 0.0, 90.0, closed_high=True)
    require_positive("compliance.shear_ratio_sweep", c.shear_ratio_sweep)
