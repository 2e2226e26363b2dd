"""Step-training settings shared by the arm studies (the YAML ``training:`` block)."""

import dataclasses as dc

from plants.arm.excitation import CO_CONTRACTION
from plants.arm.training import LEVELS
from plants.common.validation import require_positive


@dc.dataclass
class StepTraining:
    """Held random steps (Sec. 4.3.5); one episode is ``steps`` x ``hold_s``.

    Attributes:
        steps: steps per episode.
        hold_s: how long each step is held.
        settle_s: the last part of each hold that counts as settled.
        co_contraction: ``independent``, ``complementary`` or ``floor``.
        levels: ``duty`` (uniform duty cycles, the dissertation) or
            ``pressure`` (uniform steady pressures).
    """

    steps: int = 50
    hold_s: float = 6.0
    settle_s: float = 1.0
    co_contraction: str = "complementary"
    levels: str = "duty"

    def options(self, rate_hz: float) -> dict:
        """Keyword arguments of ``plants.arm.training.step_episode``."""
        options = dict(steps=self.steps, hold_s=self.hold_s, rate_hz=rate_hz,
                       settle_s=self.settle_s, co_contraction=self.co_contraction)
        if self.levels != "duty":  # the default stays out, so cached episodes keep their keys
            options["levels"] = self.levels
        return options


def validate_step_training(t: StepTraining, key: str = "training") -> None:
    if int(t.steps) != t.steps or t.steps < 1:
        raise ValueError(f"{key}.steps must be an integer >= 1, got {t.steps}")
    require_positive(f"{key}.hold_s", t.hold_s)
    if not 0 <= t.settle_s < t.hold_s:
        raise ValueError(f"{key}.settle_s must lie in [0, hold_s), got {t.settle_s}")
    if t.co_contraction not in CO_CONTRACTION:
        raise ValueError(f"{key}.co_contraction must be one of {CO_CONTRACTION}, "
                         f"got {t.co_contraction!r}")
    if t.levels not in LEVELS:
        raise ValueError(f"{key}.levels must be one of {LEVELS}, got {t.levels!r}")
