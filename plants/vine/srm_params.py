"""The steering-reeling mechanism's design, its measured contact forces and its workspace map.

Parameters of the closed forms in ``plants.vine.srm`` and ``plants.vine.kinematics``
(Haggerty 2023, Sec. 3.5-3.6), loaded from YAML; units are in the field names.
Each dataclass declares its fields' domains (``plants.common.validation.field``);
its ``validate_*`` function checks those and the relations between fields.
"""

import dataclasses as dc

from plants.common.validation import (
    Check,
    field,
    in_range,
    integer_at_least,
    nonnegative,
    positive,
    require_in_range,
    validate_fields,
)


@dc.dataclass
class SrmDesign:
    """The built robot and its reel (Sec. 3.5.1-3.5.2).

    Attributes:
        target_length_m: everted length the spool must hold.
        skin_thickness_um: skin wall thickness.
        skin_diameter_mm: skin (body) diameter.
        srm_diameter_mm: SRM diameter, the most the reel can be wide.
        reel_bar_diameter_mm: the rod the tail is wound on.
        packing_fraction: measured packing of the wound tail vs the folded limit.
        design_spool_diameter_mm: the text's spool.
        frame_allowance_mm: drivetrain and frame around the spool.
        design_robot_diameter_mm: the text's minimum robot diameter.
        max_operating_pressure_kpa: P_max of the torque sizing.
        motor_rated_torque_nm: rated torque of the reel and hinge motors.
        scaling_diameters_mm: robot diameters of the torque and capacity scaling.
    """

    target_length_m: float = field(2.4, check=positive)
    skin_thickness_um: float = field(71.0, check=positive)
    skin_diameter_mm: float = field(75.0, check=positive)
    srm_diameter_mm: float = field(70.0, check=positive)
    reel_bar_diameter_mm: float = field(3.0, check=positive)
    packing_fraction: float = field(0.572, check=in_range(1e-6, 1.0, closed_high=True))
    design_spool_diameter_mm: float = field(42.0, check=positive)
    frame_allowance_mm: float = field(26.0, check=nonnegative)
    design_robot_diameter_mm: float = field(68.0, check=positive)
    max_operating_pressure_kpa: float = field(7.0, check=positive)
    motor_rated_torque_nm: float = field(2.5, check=positive)
    scaling_diameters_mm: list[float] = field(default_factory=list, check=positive)


def validate_srm_design(d: SrmDesign, prefix: str = "design.") -> None:
    """Raises ValueError naming the YAML key of a bad design entry."""
    validate_fields(d, prefix)
    if len(d.scaling_diameters_mm) < 2:
        raise ValueError(f"{prefix}scaling_diameters_mm needs at least two diameters")
    if d.design_spool_diameter_mm <= d.reel_bar_diameter_mm:
        raise ValueError(
            f"{prefix}design_spool_diameter_mm ({d.design_spool_diameter_mm}) must exceed "
            f"{prefix}reel_bar_diameter_mm ({d.reel_bar_diameter_mm})")


@dc.dataclass
class SrmContactData:
    """The SRM's measured contact forces (Sec. 3.6.3: Mark-10 gauge, five trials each).

    Attributes:
        friction_force_mean_n, friction_force_sd_n: friction in the SRM.
        inversion_force_mean_n, inversion_force_sd_n: the force to invert the skin.
        monte_carlo_samples: draws of the eq. 3.9 threshold's spread.
    """

    friction_force_mean_n: float = field(0.65, check=positive)
    friction_force_sd_n: float = field(0.05, check=nonnegative)
    inversion_force_mean_n: float = field(0.30, check=nonnegative)
    inversion_force_sd_n: float = field(0.05, check=nonnegative)
    monte_carlo_samples: int = field(20000, check=integer_at_least(100))


def _increasing_pair(low: float = -float("inf"), high: float = float("inf")) -> Check:
    """[from, to] with ``low <= from < to <= high``."""
    def check(name, values):
        if len(values) != 2:
            raise ValueError(f"{name} needs two values, got {values!r}")
        require_in_range(name, values, low, high, closed_high=True)
        if not values[0] < values[1]:
            raise ValueError(f"{name} must be increasing, got {values!r}")
    return check


def _point(name: str, values) -> None:
    if len(values) != 2:
        raise ValueError(f"{name} needs (x, y), got {values!r}")


@dc.dataclass
class PrpWorkspace:
    """The PRP robot's workspace map and targets (eqs. 3.10-3.11, Fig. 3.4); lengths in m.

    Attributes:
        total_length: the body length L1 + L2.
        device_limits_deg: the built SRM's hinge limits [lower, upper].
        model_limits_deg: the limits the model figures use.
        min_last_length: shortest L2 (the SRM cannot sit at the tip).
        obstacle_distance: distance of the supporting obstacle from the base.
        obstacle_support_deg: direction the obstacle supports the body in.
        x_range, y_range: the grid of tip positions [from, to].
        grid_step: grid spacing.
        phi_step_deg: tip-orientation resolution.
        target_near, target_away, target_extent: (x, y) targets of the
            orientation ranges.
        l1_fractions: SRM positions along the body for the tip figure.
        constant_curvature_max_bend_deg: the comparison robot's largest bend.
        samples: random configurations of the sampled workspaces.
    """

    total_length: float = field(1.0, check=positive)
    device_limits_deg: list[float] = field(default_factory=lambda: [-105.0, 120.0],
                                           check=_increasing_pair(-180.0, 180.0))
    model_limits_deg: list[float] = field(default_factory=lambda: [-105.0, 105.0],
                                          check=_increasing_pair(-180.0, 180.0))
    min_last_length: float = 0.0625
    obstacle_distance: float = 0.3
    obstacle_support_deg: float = field(45.0, check=in_range(-180.0, 180.0, closed_high=True))
    x_range: list[float] = field(default_factory=lambda: [-0.6, 1.0], check=_increasing_pair())
    y_range: list[float] = field(default_factory=lambda: [-0.6, 0.9], check=_increasing_pair())
    grid_step: float = field(0.02, check=positive)
    phi_step_deg: float = field(1.0, check=in_range(0.01, 10.0, closed_high=True))
    target_near: list[float] = field(default_factory=lambda: [0.35, 0.15], check=_point)
    target_away: list[float] = field(default_factory=lambda: [0.15, -0.25], check=_point)
    target_extent: list[float] = field(default_factory=lambda: [0.1, -0.42], check=_point)
    l1_fractions: list[float] = field(default_factory=lambda: [0.0, 0.33, 0.66],
                                      check=in_range(0.0, 1.0, closed_high=True))
    constant_curvature_max_bend_deg: float = field(270.0, check=positive)
    samples: int = field(4000, check=integer_at_least(10))


def validate_prp_workspace(w: PrpWorkspace, prefix: str = "workspace.") -> None:
    """Raises ValueError naming the YAML key of a bad workspace entry."""
    validate_fields(w, prefix)
    for key in ("device_limits_deg", "model_limits_deg"):
        lower, upper = getattr(w, key)
        if not lower <= 0.0 <= upper:
            raise ValueError(f"{prefix}{key} must bracket 0 deg, got {[lower, upper]}")
    require_in_range(prefix + "min_last_length", w.min_last_length, 0.0, w.total_length / 2)
    require_in_range(prefix + "obstacle_distance", w.obstacle_distance, 1e-9, w.total_length)
