"""Parameters of the ``arm-control`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from controllers.koopman_lqr import KoopmanLqrParams, validate_lqr_params
from plants.arm.excitation import LEVELS, StepTraining, validate_step_training
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams, validate_markers
from plants.common.validation import (
    field,
    in_range,
    integer_at_least,
    nonempty,
    positive,
    validate_fields,
)

POSITIVE_LIST = (nonempty, positive)


@dc.dataclass
class Params:
    """The study's settings (YAML).

    ``arms`` names the arms to run (from ``arms_file``): the first gets every
    part of the study, each further one the full circle grid, the moving
    target and the workspace tour with its entry of ``arm_controllers`` (an
    arm not listed: the dissertation's controller), and Robot 2 also with the
    dissertation's as its first attempt. ``markers``, ``training_episodes``,
    ``arm_controllers``, ``tip_map_degree`` and ``training_levels`` are per arm
    (an arm not listed gets a backbone marker every third segment, one episode,
    no tip map: its controller is handed the tip reference as it is, and the
    step levels of ``training``). ``circle_radii_mm`` and
    ``pointing_radii_mm`` null: fractions of each arm's reach.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    rate_hz: float = field(60.0, check=positive)
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5)})
    training: StepTraining = dc.field(default_factory=lambda: StepTraining(steps=30, hold_s=10.0,
                                                                       hold="settle"))
    training_episodes: dict[str, int] = dc.field(default_factory=lambda: {"robot1": 2})
    dissertation: KoopmanLqrParams = dc.field(default_factory=lambda: KoopmanLqrParams(
        q_other=1.0, r=3.0, reference="tiled"))
    improved: KoopmanLqrParams = dc.field(default_factory=KoopmanLqrParams)
    arm_controllers: dict[str, KoopmanLqrParams] = dc.field(default_factory=dict)
    tip_map_degree: dict[str, int] = dc.field(default_factory=dict)
    training_levels: dict[str, str] = dc.field(default_factory=dict)
    lqi_weight: float = field(0.01, check=positive)
    circle_radii_mm: Optional[list[float]] = field(default_factory=lambda: [100, 180, 220],
                                                   check=POSITIVE_LIST)
    circle_frequencies_hz: list[float] = field(
        default_factory=lambda: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1], check=POSITIVE_LIST)
    circle_hold_s: float = field(2.0, check=positive)
    circle_min_s: float = field(5.0, check=positive)
    baseline_frequencies_hz: list[float] = field(default_factory=lambda: [0.1, 0.5, 1.1],
                                                 check=POSITIVE_LIST)
    pointing_targets: int = field(6, check=integer_at_least(1))
    pointing_radii_mm: Optional[list[float]] = field(default_factory=lambda: [50, 200],
                                                     check=POSITIVE_LIST)
    pointing_hold_s: float = field(3.0, check=positive)
    hold_jitter_mm: float = field(2.0, check=positive)
    sweep_delays: list[int] = field(default_factory=lambda: [0, 1, 2, 3, 5],
                                    check=(nonempty, integer_at_least(0)))
    sweep_minutes: list[float] = field(default_factory=lambda: [1, 2, 5, 10],
                                       check=POSITIVE_LIST)
    disturbance_force_n: float = field(3.0, check=positive)
    disturbance_duration_s: float = field(0.1, check=positive)
    disturbance_gap_s: float = field(3.0, check=positive)
    recovery_tolerance_mm: float = field(10.0, check=positive)
    moving_speed_mps: float = field(0.8, check=positive)
    moving_duration_s: float = field(15.0, check=positive)
    contact_radius_mm: float = field(30.0, check=positive)
    linearization_hold_s: float = field(4.0, check=in_range(1.0, 60.0))
    workspace_targets: int = field(8, check=integer_at_least(2))
    workspace_hold_s: float = field(3.0, check=in_range(1.0, 60.0))
    workspace_ramp_s: float = field(1.0, check=in_range(0.0, 60.0))
    workspace_tolerance_mm: float = field(30.0, check=positive)
    workspace_beyond_duty: dict[str, list[list[float]]] = dc.field(default_factory=dict)
    workspace_beyond_settle_s: float = field(6.0, check=in_range(1.0, 60.0))
    gain_check_duty: dict[str, dict[str, list[list[float]]]] = dc.field(default_factory=dict)
    first_attempt_radius_mm: float = field(180.0, check=positive)
    first_attempt_frequencies_hz: list[float] = field(default_factory=lambda: [0.1, 1.1],
                                                      check=POSITIVE_LIST)
    prediction_horizon_s: float = field(0.25, check=in_range(0.01, 5.0))


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_fields(params)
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
            validate_markers(params.markers[name], f"markers.{name}")
    main = params.arms[0]

    def budget(name):
        return params.training_episodes.get(name, 1) * t.steps * t.hold_s / 60

    for name, duties in params.workspace_beyond_duty.items():
        if name in params.arms and not all(
                len(d) == len(load_arms([name], params.arms_file)[name].muscles)
                and all(0 <= v <= 1 for v in d) for d in duties):
            raise ValueError(f"workspace_beyond_duty.{name} must list commands of one duty in "
                             f"[0, 1] per muscle, got {duties}")
    for name, pairs in params.gain_check_duty.items():
        if name not in params.arms:
            continue
        muscles = len(load_arms([name], params.arms_file)[name].muscles)
        if set(pairs) != {"mild", "bent"} or not all(
                len(pair) == 2 and all(len(d) == muscles and all(0 <= v <= 1 for v in d)
                                       for d in pair) and pair[0] != pair[1]
                for pair in pairs.values()):
            raise ValueError(f"gain_check_duty.{name} must give 'mild' and 'bent', each two "
                             f"different commands of one duty in [0, 1] per muscle "
                             f"({muscles}), got {pairs}")
    for name in params.arms:
        levels = params.training_levels.get(name, t.levels)
        if levels not in LEVELS:
            raise ValueError(f"training_levels.{name} must be one of {LEVELS}, got {levels!r}")
        degree = params.tip_map_degree.get(name, 1)
        if int(degree) != degree or not 1 <= degree <= 4:
            raise ValueError(f"tip_map_degree.{name} must be an integer in [1, 4], "
                             f"got {degree!r}")
    checks = ([("dissertation", params.dissertation, name) for name in params.arms]
              + [("improved", params.improved, main)]
              + [(f"arm_controllers.{name}", params.arm_controllers[name], name)
                 for name in params.arms if name in params.arm_controllers])
    for key, lqr, name in checks:
        validate_lqr_params(lqr, f"{key}.")
        minutes = lqr.training_minutes
        if minutes > budget(name) + 1e-9:
            raise ValueError(f"{key}.training_minutes must be <= {budget(name):g} (the "
                             f"training minutes simulated for {name}), got {minutes:g}")
    if params.pointing_radii_mm is not None and len(params.pointing_radii_mm) != 2:
        raise ValueError(f"pointing_radii_mm must be [inner, outer], got "
                         f"{params.pointing_radii_mm}")
    budget = budget(main)
    if max(params.sweep_minutes) > budget + 1e-9:
        raise ValueError(f"sweep_minutes must be <= {budget:g}, got {params.sweep_minutes}")
