"""Parameters of the ``arm-plant`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from plants.arm.excitation import CO_CONTRACTION
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams, validate_markers
from plants.common.validation import (
    field,
    integer_at_least,
    one_of,
    positive,
    validate_fields,
)


@dc.dataclass
class Training:
    """The step training of Sec. 4.3.5 (``steps`` holds of ``hold_s``) sampled at ``rate_hz``."""

    steps: int = field(50, check=integer_at_least(1))
    hold_s: float = field(6.0, check=positive)
    settle_s: float = 1.0
    rate_hz: float = field(60.0, check=positive)
    co_contraction: str = field("complementary", check=one_of(*CO_CONTRACTION))


@dc.dataclass
class Params:
    """The study's parameters.

    Attributes:
        arms_file: the arms file (null: plants/arm/arms.yaml).
        arms: the arms to study, by name in ``arms_file``; step training runs
            on the first, the Gaussian-sum example on the last.
        markers: marker sets by arm name; an arm not listed gets
            ``plants.arm.params.default_markers`` from its segment count.
        flow_pair_duty_range: the active region of the flow valves (Sec.
            4.2.4) for the static map of the first arm on them.
        grid_arms: arms whose steady bend is measured over a full input grid.
        grid_levels: duty levels per muscle in that grid.
        penetration_s: length of the held random steps (each
            ``training.hold_s``) over which each arm's self-overlap is read.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5)})
    settle_s: float = field(4.0, check=positive)
    static_map_points: int = field(11, check=integer_at_least(3))
    step_duration_s: float = field(2.0, check=positive)
    step_rate_hz: float = field(500.0, check=positive)
    training: Training = dc.field(default_factory=Training)
    gaussian_s: float = field(20.0, check=positive)
    recording_s: float = field(3.0, check=positive)
    flow_pair_duty_range: list[float] = dc.field(default_factory=lambda: [0.3, 0.85])
    grid_arms: list[str] = dc.field(default_factory=lambda: ["robot2"])
    grid_levels: int = field(3, check=integer_at_least(2))
    penetration_s: float = field(30.0, check=positive)


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain.

    The arms are loaded here, so a missing arms file, an arm it lacks or a key
    it should not have fails before any simulation.
    """
    validate_fields(params)
    t = params.training
    if not 0 <= t.settle_s < t.hold_s:
        raise ValueError(f"training.settle_s must lie in [0, hold_s), got {t.settle_s}")
    load_arms(params.arms, params.arms_file)
    unknown = [name for name in params.grid_arms if name not in params.arms]
    if unknown:
        raise ValueError(f"grid_arms must name arms of the study {params.arms}, got {unknown}")
    span = params.flow_pair_duty_range
    if len(span) != 2 or not 0.0 <= span[0] < span[1] <= 1.0:
        raise ValueError(f"flow_pair_duty_range must be [low, high] within [0, 1], got "
                         f"{params.flow_pair_duty_range!r}")
    for name in params.arms:
        if name in params.markers:
            validate_markers(params.markers[name], f"markers.{name}")
