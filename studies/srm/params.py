"""Parameters of the ``srm`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

import numpy as np

from plants.common.validation import require_in_range, require_nonnegative, require_positive
from plants.vine.body import CalibratedTail, load_calibrated_tail, validate_tail
from plants.vine.scenes import PegCourse, validate_peg_course


@dc.dataclass
class Design:
    target_length_m: float = 2.4
    skin_thickness_um: float = 71.0
    skin_diameter_mm: float = 75.0
    srm_diameter_mm: float = 70.0
    reel_bar_diameter_mm: float = 3.0
    packing_fraction: float = 0.572
    design_spool_diameter_mm: float = 42.0
    frame_allowance_mm: float = 26.0
    design_robot_diameter_mm: float = 68.0
    max_operating_pressure_kpa: float = 7.0
    motor_rated_torque_nm: float = 2.5
    scaling_diameters_mm: list[float] = dc.field(default_factory=list)


@dc.dataclass
class SrmContactData:
    friction_force_mean_n: float = 0.65
    friction_force_sd_n: float = 0.05
    inversion_force_mean_n: float = 0.30
    inversion_force_sd_n: float = 0.05
    monte_carlo_samples: int = 20000


@dc.dataclass
class Workspace:
    total_length: float = 1.0
    device_limits_deg: list[float] = dc.field(default_factory=lambda: [-105.0, 120.0])
    model_limits_deg: list[float] = dc.field(default_factory=lambda: [-105.0, 105.0])
    min_last_length: float = 0.0625
    obstacle_distance: float = 0.3
    obstacle_support_deg: float = 45.0
    x_range: list[float] = dc.field(default_factory=lambda: [-0.6, 1.0])
    y_range: list[float] = dc.field(default_factory=lambda: [-0.6, 0.9])
    grid_step: float = 0.02
    phi_step_deg: float = 1.0
    target_near: list[float] = dc.field(default_factory=lambda: [0.35, 0.15])
    target_away: list[float] = dc.field(default_factory=lambda: [0.15, -0.25])
    target_extent: list[float] = dc.field(default_factory=lambda: [0.1, -0.42])
    l1_fractions: list[float] = dc.field(default_factory=lambda: [0.0, 0.33, 0.66])
    constant_curvature_max_bend_deg: float = 270.0
    samples: int = 4000


@dc.dataclass
class Params:
    design: Design = dc.field(default_factory=Design)
    srm_contact: SrmContactData = dc.field(default_factory=SrmContactData)
    peg_course: PegCourse = dc.field(default_factory=PegCourse)
    tail: CalibratedTail = dc.field(default_factory=load_calibrated_tail)
    workspace: Workspace = dc.field(default_factory=Workspace)


def _pair(name, values, low=-np.inf, high=np.inf):
    if len(values) != 2:
        raise ValueError(f"{name} needs two values, got {values!r}")
    require_in_range(name, values, low, high, closed_high=True)
    if not values[0] < values[1]:
        raise ValueError(f"{name} must be increasing, got {values!r}")


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    d = params.design
    for key in ("target_length_m", "skin_thickness_um", "skin_diameter_mm", "srm_diameter_mm",
                "reel_bar_diameter_mm", "design_spool_diameter_mm", "design_robot_diameter_mm",
                "max_operating_pressure_kpa", "motor_rated_torque_nm"):
        require_positive(f"design.{key}", getattr(d, key))
    require_nonnegative("design.frame_allowance_mm", d.frame_allowance_mm)
    require_in_range("design.packing_fraction", d.packing_fraction, 1e-6, 1.0, closed_high=True)
    require_positive("design.scaling_diameters_mm", d.scaling_diameters_mm)
    if len(d.scaling_diameters_mm) < 2:
        raise ValueError("design.scaling_diameters_mm needs at least two diameters")
    if d.design_spool_diameter_mm <= d.reel_bar_diameter_mm:
        raise ValueError(
            f"design.design_spool_diameter_mm ({d.design_spool_diameter_mm}) must exceed "
            f"design.reel_bar_diameter_mm ({d.reel_bar_diameter_mm})")
    c = params.srm_contact
    require_positive("srm_contact.friction_force_mean_n", c.friction_force_mean_n)
    require_nonnegative("srm_contact.inversion_force_mean_n", c.inversion_force_mean_n)
    require_nonnegative("srm_contact.friction_force_sd_n", c.friction_force_sd_n)
    require_nonnegative("srm_contact.inversion_force_sd_n", c.inversion_force_sd_n)
    if c.monte_carlo_samples < 100:
        raise ValueError(
            f"srm_contact.monte_carlo_samples must be >= 100, got {c.monte_carlo_samples}")
    validate_peg_course(params.peg_course)
    validate_tail(params.tail)
    w = params.workspace
    require_positive("workspace.total_length", w.total_length)
    _pair("workspace.device_limits_deg", w.device_limits_deg, -180.0, 180.0)
    _pair("workspace.model_limits_deg", w.model_limits_deg, -180.0, 180.0)
    for key in ("device_limits_deg", "model_limits_deg"):
        lower, upper = getattr(w, key)
        if not lower <= 0.0 <= upper:
            raise ValueError(f"workspace.{key} must bracket 0 deg, got {[lower, upper]}")
    require_in_range("workspace.min_last_length", w.min_last_length, 0.0, w.total_length / 2)
    require_in_range("workspace.obstacle_distance", w.obstacle_distance, 1e-9, w.total_length)
    require_in_range("workspace.obstacle_support_deg", w.obstacle_support_deg, -180.0, 180.0,
                     closed_high=True)
    _pair("workspace.x_range", w.x_range)
    _pair("workspace.y_range", w.y_range)
    require_positive("workspace.grid_step", w.grid_step)
    require_in_range("workspace.phi_step_deg", w.phi_step_deg, 0.01, 10.0, closed_high=True)
    for key in ("target_near", "target_away", "target_extent"):
        if len(getattr(w, key)) != 2:
            raise ValueError(f"workspace.{key} needs (x, y), got {getattr(w, key)!r}")
    require_in_range("workspace.l1_fractions", w.l1_fractions, 0.0, 1.0, closed_high=True)
    require_positive("workspace.constant_curvature_max_bend_deg",
                     w.constant_curvature_max_bend_deg)
    if w.samples < 10:
        raise ValueError(f"workspace.samples must be >= 10, got {w.samples}")
