"""Parameters of the ``catch-throw`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

import numpy as np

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
    catch_annulus: list[float] = dc.field(default_factory=lambda: [0.3, 0.9])
    catch_lift_m: list[float] = dc.field(default_factory=lambda: [0.0, 0.04])
    catch_trials: int = field(10, check=integer_at_least(1))
    swing_deg: list[float] = dc.field(default_factory=lambda: [32.0, 42.0])
    ball_noise_mm: float = field(0.5, check=nonnegative)
    window_s: float = field(0.3, check=positive)
    lead_s: float = field(0.4, check=positive)
    span_s: float = field(0.3, check=nonnegative)
    visible_radius_m: float = field(0.3, check=positive)
    hold_s: float = field(1.0, check=positive)
    catch_s: float = field(3.5, check=positive)
    refits: int = field(2, check=integer_at_least(0))
    reach_radius_m: float = field(0.22, check=positive)
    reach_tolerance_m: float = field(0.01, check=positive)
    bins: list[list[float]] = dc.field(default_factory=lambda: [[0.30, 0.0], [0.45, 0.0],
                                                                [0.0, -0.30], [0.0, -0.45]])
    bin_height_m: float = -1.0
    bin_radius_m: float = field(0.05, check=positive)
    throw_trials: int = field(2, check=integer_at_least(1))
    retrain_trials: int = field(1, check=integer_at_least(0))
    retrain_seeds: list[int] = dc.field(default_factory=lambda: [301, 302])
    retrain_duration_s: float = field(20.0, check=positive)
    retrain_gaussians: int = field(50, check=integer_at_least(1))
    throw_replays: int = field(4, check=integer_at_least(0))
    horizon_steps: int = field(36, check=integer_at_least(1))
    max_corrections: int = field(3, check=integer_at_least(0))


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_scenario(params.scenario, params.scenario.load_arm(), "scenario.")
    validate_ball(params.ball, 1e-3)
    validate_fields(params)
    if len(params.swing_deg) != 2 or not 0 < params.swing_deg[0] <= params.swing_deg[1] < 80:
        raise ValueError(f"swing_deg must be [low, high] within (0, 80) deg, "
                         f"got {params.swing_deg}")
    if not params.bins or any(len(b) != 2 for b in params.bins):
        raise ValueError(f"bins must list (x, y) centres, got {params.bins}")
    low, high = params.catch_annulus if len(params.catch_annulus) == 2 else (None, None)
    if low is None or not 0 <= low < high <= 1:
        raise ValueError(f"catch_annulus must be [inner, outer] with 0 <= inner < outer <= 1 "
                         f"(fractions of reach_radius_m), got {params.catch_annulus}")
    if len(params.catch_lift_m) != 2 or params.catch_lift_m[0] > params.catch_lift_m[1]:
        raise ValueError(f"catch_lift_m must be [low, high] in m, got {params.catch_lift_m}")
    # Let go at the lowest amplitude, the ball must start beyond the visible radius.
    shortest = params.ball.string_length_cm * 1e-2 * np.sin(np.radians(params.swing_deg[0]))
    if shortest <= params.visible_radius_m:
        raise ValueError(f"swing_deg {params.swing_deg} lets a swing start {shortest:.3f} m out "
                         f"along its direction, inside visible_radius_m "
                         f"{params.visible_radius_m:g}: the ball must start out of view")
