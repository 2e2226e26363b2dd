"""Parameters of the ``catch-throw`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.arm.ball import BallParams, validate_ball
from plants.arm.station import ArmScenario, LoadArmScenario, validate_scenario
from plants.common.validation import require_nonnegative, require_positive


@dc.dataclass
class Params:
    scenario: ArmScenario = dc.field(default_factory=lambda: LoadArmScenario("robot1"))
    ball: BallParams = dc.field(default_factory=BallParams)
    catch_radius_m: float = 0.12
    catch_trials: int = 20
    swing_deg: list[float] = dc.field(default_factory=lambda: [15.0, 30.0])
    pivot_noise_mm: float = 5.0
    ball_noise_mm: float = 0.5
    lead_s: float = 0.4
    visible_radius_m: float = 0.5
    catch_s: float = 4.0
    reach_radius_m: float = 0.22
    reach_tolerance_m: float = 0.01
    bins: list[list[float]] = dc.field(default_factory=lambda: [[0.35, 0.0], [0.0, -0.5]])
    bin_height_m: float = -1.0
    bin_radius_m: float = 0.05
    throw_trials: int = 10
    bin_jitter_m: float = 0.03
    horizon_steps: int = 36
    max_corrections: int = 6


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_scenario(params.scenario, params.scenario.load_arm(), "scenario.")
    validate_ball(params.ball, 1e-3)
    for key in ("catch_radius_m", "lead_s", "visible_radius_m", "catch_s", "reach_radius_m",
                "reach_tolerance_m", "bin_radius_m"):
        require_positive(key, getattr(params, key))
    for key in ("pivot_noise_mm", "ball_noise_mm", "bin_jitter_m"):
        require_nonnegative(key, getattr(params, key))
    for key in ("catch_trials", "throw_trials", "horizon_steps"):
        if int(getattr(params, key)) != getattr(params, key) or getattr(params, key) < 1:
            raise ValueError(f"{key} must be an integer >= 1, got {getattr(params, key)!r}")
    if params.max_corrections < 0:
        raise ValueError(f"max_corrections must be >= 0, got {params.max_corrections}")
    if len(params.swing_deg) != 2 or not 0 < params.swing_deg[0] <= params.swing_deg[1] < 80:
        raise ValueError(f"swing_deg must be [low, high] within (0, 80) deg, "
                         f"got {params.swing_deg}")
    if len(params.bins) != 2 or any(len(b) != 2 for b in params.bins):
        raise ValueError(f"bins must list two (x, y) centres, got {params.bins}")
    if params.catch_radius_m > params.reach_radius_m:
        raise ValueError(f"catch_radius_m {params.catch_radius_m:g} lies beyond reach_radius_m "
                         f"{params.reach_radius_m:g}: the swing never enters the workspace")
