"""Parameters of the ``airway-trial`` study."""

import dataclasses as dc

from plants.common.validation import (
    field,
    in_range,
    integer_at_least,
    nonempty,
    validate_fields,
)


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

    replicates: int = field(400, check=integer_at_least(1))
    max_attempts: int = field(3, check=integer_at_least(1))
    alpha: float = field(0.05, check=in_range(0.0, 0.5, open_low=True))
    scale_factors: list[int] = field(default_factory=lambda: [1, 2, 3, 4, 6, 8],
                                     check=(nonempty, integer_at_least(1)))
    scale_replicates: int = field(150, check=integer_at_least(1))


def validate(p: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_fields(p)
