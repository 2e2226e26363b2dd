"""Parameters of the ``airway-sweep`` study (units in the names)."""

import dataclasses as dc
from typing import Optional

from plants.common.validation import field, integer_at_least, validate_fields


@dc.dataclass
class Params:
    """What the study sweeps.

    Attributes:
        attempts_per_cell: surrogate attempts per heat-map cell.
        subgroup_attempts_per_cell: surrogate attempts per cell of the 2^5
            subgroup design behind the odds ratios.
        setting_attempts: attempts per setting for the population-weighted rate.
        workers: LocalCluster workers (None: one per core).
        scheduler: address of an existing Dask scheduler (None: a LocalCluster).
        settings: setting -> [provider, condition] that stands for it.
        resume_attempts: attempts of the kill-and-resume check.
        drake_subgroup_attempts: Drake attempts per cell of the 2^5 subgroup design
            (32 cells): the odds ratios from the simulated mechanics.
        drake_trend_attempts: Drake attempts per level of design 1's collapse and
            neck-mobility sweeps (every level on the same specimens).
        heldout_attempts_per_map: Drake attempts per success map that the
            surrogate is scored on out of sample (``airway.validation``), spread
            evenly over the map's cells (at least one each).
    """

    attempts_per_cell: int = field(300, check=integer_at_least(2))
    subgroup_attempts_per_cell: int = field(75, check=integer_at_least(2))
    setting_attempts: int = field(2000, check=integer_at_least(2))
    workers: Optional[int] = field(None, check=integer_at_least(1))
    scheduler: Optional[str] = None
    settings: dict[str, list[str]] = dc.field(default_factory=lambda: {
        "or": ["expert", "clean"], "in_hospital": ["expert", "soiled"],
        "out_of_hospital": ["novice", "soiled"]})
    resume_attempts: int = field(2000, check=integer_at_least(2))
    drake_subgroup_attempts: int = field(13, check=integer_at_least(1))
    drake_trend_attempts: int = field(15, check=integer_at_least(1))
    heldout_attempts_per_map: int = field(60, check=integer_at_least(1))


def validate(p: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_fields(p)
    if set(p.settings) != {"or", "in_hospital", "out_of_hospital"}:
        raise ValueError(f"settings must name or, in_hospital and out_of_hospital, got "
                         f"{sorted(p.settings)}")
    for name, (who, where) in p.settings.items():
        if who not in ("expert", "novice") or where not in ("clean", "soiled"):
            raise ValueError(f"settings.{name} must be [expert|novice, clean|soiled], got "
                             f"{[who, where]}")
