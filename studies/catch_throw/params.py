"""Parameters of the ``catch-throw`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.arm.ball import BallParams, validate_ball
from plants.arm.station import ArmScenario, LoadArmScenario, validate_scenario
from plants.common.validation import (
    field,
    integer_at_least,
    nonnegative,
    positive,
    validate_fields,
)


@dc.dataclass
class Params:
    scenario: ArmScenario = dc.field(default_factory=lambda: LoadArmScenario("robot1"))
    ball: BallParams = dc.field(default_factory=BallParams)
    catch_radius_m: float = field(0.12, check=positive)
    catch_trials: int = field(20, check=integer_at_least(1))
    swing_deg: list[float] = dc.field(default_factory=lambda: [15.0, 30.0])
    pivot_noise_mm: float = field(5.0, check=nonnegative)
    ball_noise_mm: float = field(0.5, check=nonnegative)
    lead_s: float = field(0.4, check=positive)
    visible_radius_m: float = field(0.5, check=positive)
    catch_s: float = field(4.0, check=positive)
    reach_radius_m: float = field(0.22, check=positive)
    reach_tolerance_m: float = field(0.01, check=positive)
    bins: list[list[float]] = dc.field(default_factory=lambda: [[0.35, 0.0], [0.0, -0.5]])
    bin_height_m: float = -1.0
    bin_radius_m: float = field(0.05, check=positive)
    throw_trials: int = field(10, check=integer_at_least(1))
    bin_jitter_m: float = field(0.03, check=nonnegative)
    horizon_steps: int = field(36, check=integer_at_least(1))
    max_corrections: int = field(6, check=integer_at_least(0))


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_scenario(params.scenario, params.scenario.load_arm(), "scenario.")
    validate_ball(params.ball, 1e-3)
    validate_fields(params)
    if len(params.swing_deg) != 2 or not 0 < params.swing_deg[0] <= params.swing_deg[1] < 80:
        raise ValueError(f"swing_deg must be [low, high] within (0, 80) deg, "
                         f"got {params.swing_deg}")
    if len(params.bins) != 2 or any(len(b) != 2 for b in params.bins):
        raise ValueError(f"bins must list two (x, y) centres, got {params.bins}")
    if params.catch_radius_m > params.reach_radius_m:
        raise ValueError(f"catch_radius_m {params.catch_radius_m:g} lies beyond reach_radius_m "
                         f"{params.reach_radius_m:g}: the swing never enters the workspace")
