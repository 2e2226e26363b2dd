"""Parameters of the ``airway-trial`` study."""

import dataclasses as dc


@dc.dataclass
class Params:
    """The emulated trial.

    Attributes:
        replicates: trials simulated for the power estimate.
        max_attempts: attempts allowed for overall success.
        alpha: significance level of the paired test.
        scale_factors: trial sizes, in copies of the 16-cadaver design, for the
            attempts needed for 80 % power.
        scale_replicates: trials per size on that curve.
    """

    replicates: int = 400
    max_attempts: int = 3
    alpha: float = 0.05
    scale_factors: list[int] = dc.field(default_factory=lambda: [1, 2, 3, 4, 6, 8])
    scale_replicates: int = 150


def validate(p: Params) -> None:
    for key in ("replicates", "max_attempts", "scale_replicates"):
        value = getattr(p, key)
        if int(value) != value or value < 1:
            raise ValueError(f"{key} must be an integer >= 1, got {value!r}")
    if not 0 < p.alpha < 0.5:
        raise ValueError(f"alpha must lie in (0, 0.5), got {p.alpha!r}")
    if not p.scale_factors or any(int(k) != k or k < 1 for k in p.scale_factors):
        raise ValueError(f"scale_factors must be integers >= 1, got {p.scale_factors!r}")
