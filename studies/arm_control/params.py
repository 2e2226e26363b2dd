"""Parameters of the ``arm-control`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from controllers.koopman_lqr import KoopmanLqrParams, validate_lqr_params
from plants.arm.excitation import StepTraining, validate_step_training
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams
from plants.common.validation import require_nonnegative, require_positive


@dc.dataclass
class Params:
    """The study's settings (YAML).

    ``arms`` names the arms to run (from ``arms_file``): the first gets every
    part of the study, each further one the circles at the baseline
    frequencies and the moving target with the dissertation's controller.
    ``markers`` and ``training_episodes`` are per arm (an arm not listed gets
    a backbone marker every third segment and one episode). ``circle_radii_mm`` and
    ``pointing_radii_mm`` null: fractions of each arm's reach.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    rate_hz: float = 60.0
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5)})
    training: StepTraining = dc.field(default_factory=lambda: StepTraining(levels="pressure"))
    training_episodes: dict[str, int] = dc.field(default_factory=lambda: {"robot1": 2})
    dissertation: KoopmanLqrParams = dc.field(default_factory=lambda: KoopmanLqrParams(
        q_other=1.0, r=3.0, reference="tiled"))
    improved: KoopmanLqrParams = dc.field(default_factory=KoopmanLqrParams)
    lqi_weight: float = 0.01
    circle_radii_mm: Optional[list[float]] = dc.field(default_factory=lambda: [100, 180, 220])
    circle_frequencies_hz: list[float] = dc.field(
        default_factory=lambda: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1])
    circle_hold_s: float = 2.0
    circle_min_s: float = 5.0
    baseline_frequencies_hz: list[float] = dc.field(default_factory=lambda: [0.1, 0.5, 1.1])
    pointing_targets: int = 6
    pointing_radii_mm: Optional[list[float]] = dc.field(default_factory=lambda: [50, 200])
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


def _validate_markers(m: MarkerParams, key: str) -> None:
    if m.layout not in ("backbone", "muscles"):
        raise ValueError(f"{key}.layout must be 'backbone' or 'muscles', got {m.layout!r}")
    if int(m.count) != m.count or m.count < 1:
        raise ValueError(f"{key}.count must be an integer >= 1, got {m.count!r}")
    require_positive(f"{key}.rate_hz", m.rate_hz)
    require_nonnegative(f"{key}.noise_mm", m.noise_mm)
    if int(m.latency_samples) != m.latency_samples or m.latency_samples < 0:
        raise ValueError(f"{key}.latency_samples must be an integer >= 0, "
                         f"got {m.latency_samples!r}")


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
    load_arms(params.arms, params.arms_file)
    # Entries for arms that are not run are ignored: a --params file adds to the default
    # maps (robot1's two episodes stay), so a run of another arm must not trip over them.
    for name in params.arms:
        count = params.training_episodes.get(name, 1)
        if int(count) != count or not 1 <= count <= 8:
            raise ValueError(f"training_episodes.{name} must be an integer in [1, 8], "
                             f"got {count!r}")
        if name in params.markers:
            _validate_markers(params.markers[name], f"markers.{name}")
    main = params.arms[0]

    def budget(name):
        return params.training_episodes.get(name, 1) * t.steps * t.hold_s / 60

    checks = [("dissertation", name) for name in params.arms] + [("improved", main)]
    for key, name in checks:
        validate_lqr_params(getattr(params, key), f"{key}.")
        minutes = getattr(params, key).training_minutes
        if minutes > budget(name) + 1e-9:
            raise ValueError(f"{key}.training_minutes must be <= {budget(name):g} (the "
                             f"training minutes simulated for {name}), got {minutes:g}")
    for key in ("circle_radii_mm", "pointing_radii_mm"):
        values = getattr(params, key)
        if values is not None and (not values or min(values) <= 0):
            raise ValueError(f"{key} must list positive values or be null, got {values}")
    if params.pointing_radii_mm is not None and len(params.pointing_radii_mm) != 2:
        raise ValueError(f"pointing_radii_mm must be [inner, outer], got "
                         f"{params.pointing_radii_mm}")
    for key in ("circle_frequencies_hz", "baseline_frequencies_hz", "sweep_minutes"):
        values = getattr(params, key)
        if not values or min(values) <= 0:
            raise ValueError(f"{key} must list positive values, got {values}")
    budget = budget(main)
    if max(params.sweep_minutes) > budget + 1e-9:
        raise ValueError(f"sweep_minutes must be <= {budget:g}, got {params.sweep_minutes}")
    if not params.sweep_delays or min(params.sweep_delays) < 0:
        raise ValueError(f"sweep_delays must list delays >= 0, got {params.sweep_delays}")
    if params.pointing_targets < 1:
        raise ValueError(f"pointing_targets must be >= 1, got {params.pointing_targets}")
