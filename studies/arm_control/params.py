"""Parameters of the ``arm-control`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from controllers.koopman_lqr import KoopmanLqrParams, validate_lqr_params
from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.sensors import MarkerParams
from plants.common.validation import require_positive


@dc.dataclass
class Params:
    arms_file: Optional[str] = None
    rate_hz: float = 60.0
    robot1_markers: MarkerParams = dc.field(default_factory=MarkerParams)
    robot2_markers: MarkerParams = dc.field(
        default_factory=lambda: MarkerParams(layout="muscles", count=5))
    training: StepTraining = dc.field(default_factory=lambda: StepTraining(levels="pressure"))
    robot1_training_episodes: int = 2
    dissertation: KoopmanLqrParams = dc.field(default_factory=lambda: KoopmanLqrParams(
        q_other=1.0, r=3.0, reference="tiled"))
    improved: KoopmanLqrParams = dc.field(default_factory=KoopmanLqrParams)
    lqi_weight: float = 0.01
    circle_radii_mm: list[float] = dc.field(default_factory=lambda: [100, 180, 220])
    circle_frequencies_hz: list[float] = dc.field(
        default_factory=lambda: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1])
    circle_hold_s: float = 2.0
    circle_min_s: float = 5.0
    baseline_frequencies_hz: list[float] = dc.field(default_factory=lambda: [0.1, 0.5, 1.1])
    pointing_targets: int = 6
    pointing_hold_s: float = 3.0
    hold_jitter_mm: float = 2.0
    sweep_delays: list[int] = dc.field(default_factory=lambda: [0, 1, 2, 3, 5])
    sweep_minutes: list[float] = dc.field(default_factory=lambda: [1, 2, 5, 10])
    disturbance_force_n: float = 3.0
    disturbance_duration_s: float = 0.1
    disturbance_gap_s: float = 3.0
    recovery_tolerance_mm: float = 10.0
    moving_speed_mps: float = 0.8
    moving_duration_s: float = 15.0
    contact_radius_mm: float = 30.0
    robot2: bool = True


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    for key in ("rate_hz", "lqi_weight", "circle_hold_s", "circle_min_s", "pointing_hold_s",
                "hold_jitter_mm",
                "disturbance_force_n", "disturbance_duration_s", "disturbance_gap_s",
                "recovery_tolerance_mm", "moving_speed_mps", "moving_duration_s",
                "contact_radius_mm"):
        require_positive(key, getattr(params, key))
    validate_step_training(params.training)
    t = params.training
    if params.robot1_training_episodes < 1:
        raise ValueError(f"robot1_training_episodes must be >= 1, got "
                         f"{params.robot1_training_episodes}")
    budget = params.robot1_training_episodes * t.steps * t.hold_s / 60
    for name in ("dissertation", "improved"):
        validate_lqr_params(getattr(params, name), f"{name}.")
        minutes = getattr(params, name).training_minutes
        if minutes > budget + 1e-9:
            raise ValueError(f"{name}.training_minutes must be <= {budget:g} (the training "
                             f"minutes simulated), got {minutes:g}")
    for key in ("circle_radii_mm", "circle_frequencies_hz", "baseline_frequencies_hz",
                "sweep_minutes"):
        values = getattr(params, key)
        if not values or min(values) <= 0:
            raise ValueError(f"{key} must list positive values, got {values}")
    if max(params.sweep_minutes) > budget + 1e-9:
        raise ValueError(f"sweep_minutes must be <= {budget:g}, got {params.sweep_minutes}")
    if not params.sweep_delays or min(params.sweep_delays) < 0:
        raise ValueError(f"sweep_delays must list delays >= 0, got {params.sweep_delays}")
    if params.pointing_targets < 1:
        raise ValueError(f"pointing_targets must be >= 1, got {params.pointing_targets}")
