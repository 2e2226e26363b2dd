"""Parameters of the ``arm-plant`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc
from typing import Optional

from plants.arm.excitation import CO_CONTRACTION
from plants.arm.params import load_arms
from plants.arm.sensors import MarkerParams
from plants.common.validation import require_positive


@dc.dataclass
class Training:
    steps: int = 50
    hold_s: float = 6.0
    settle_s: float = 1.0
    rate_hz: float = 60.0
    co_contraction: str = "complementary"


@dc.dataclass
class Params:
    """The study's parameters.

    Attributes:
        arms_file: the arms file (null: plants/arm/arms.yaml).
        arms: the arms to study, by name in ``arms_file``; step training runs
            on the first, the Gaussian-sum example on the last.
        markers: marker sets by arm name; an arm not listed gets
            ``plants.arm.params.default_markers`` from its segment count.
    """

    arms_file: Optional[str] = None
    arms: list[str] = dc.field(default_factory=lambda: ["robot1", "robot2"])
    markers: dict[str, MarkerParams] = dc.field(default_factory=lambda: {
        "robot1": MarkerParams(), "robot2": MarkerParams(layout="muscles", count=5)})
    settle_s: float = 4.0
    static_map_points: int = 11
    step_duration_s: float = 2.0
    step_rate_hz: float = 500.0
    training: Training = dc.field(default_factory=Training)
    gaussian_s: float = 20.0
    recording_s: float = 3.0


def validate(params: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain.

    The arms are loaded here, so a missing arms file, an arm it lacks or a key
    it should not have fails before any simulation.
    """
    for key in ("settle_s", "step_duration_s", "step_rate_hz", "gaussian_s", "recording_s"):
        require_positive(key, getattr(params, key))
    if params.static_map_points < 3:
        raise ValueError(f"static_map_points must be >= 3, got {params.static_map_points}")
    t = params.training
    if t.steps < 1:
        raise ValueError(f"training.steps must be >= 1, got {t.steps}")
    require_positive("training.hold_s", t.hold_s)
    require_positive("training.rate_hz", t.rate_hz)
    if not 0 <= t.settle_s < t.hold_s:
        raise ValueError(f"training.settle_s must lie in [0, hold_s), got {t.settle_s}")
    if t.co_contraction not in CO_CONTRACTION:
        raise ValueError(f"training.co_contraction must be one of {CO_CONTRACTION}, "
                         f"got {t.co_contraction!r}")
    load_arms(params.arms, params.arms_file)
    for name in params.arms:
        if name not in params.markers:
            continue
        m = params.markers[name]
        require_positive(f"markers.{name}.rate_hz", m.rate_hz)
        if m.layout not in ("backbone", "muscles"):
            raise ValueError(f"markers.{name}.layout must be 'backbone' or 'muscles', "
                             f"got {m.layout!r}")
