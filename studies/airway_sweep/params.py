"""Parameters of the ``airway-sweep`` study (units in the names)."""

import dataclasses as dc
from typing import Optional


@dc.dataclass
class Params:
    """What the study sweeps.

    Attributes:
        attempts_per_cell: surrogate attempts per heat-map cell.
        setting_attempts: attempts per setting for the population-weighted rate.
        workers: LocalCluster workers (None: one per core).
        scheduler: address of an existing Dask scheduler (None: a LocalCluster).
        settings: setting -> [provider, condition] that stands for it.
        resume_attempts: attempts of the kill-and-resume check.
        speedup_attempts: Drake attempts timed on one and on two workers.
    """

    attempts_per_cell: int = 300
    setting_attempts: int = 2000
    workers: Optional[int] = None
    scheduler: Optional[str] = None
    settings: dict[str, list[str]] = dc.field(default_factory=lambda: {
        "or": ["expert", "clean"], "in_hospital": ["expert", "soiled"],
        "out_of_hospital": ["novice", "soiled"]})
    resume_attempts: int = 2000
    speedup_attempts: int = 16


def validate(p: Params) -> None:
    for key in ("attempts_per_cell", "setting_attempts", "resume_attempts", "speedup_attempts"):
        value = getattr(p, key)
        if int(value) != value or value < 2:
            raise ValueError(f"{key} must be an integer >= 2, got {value!r}")
    if p.workers is not None and p.workers < 1:
        raise ValueError(f"workers must be >= 1 or null, got {p.workers!r}")
    if set(p.settings) != {"or", "in_hospital", "out_of_hospital"}:
        raise ValueError(f"settings must name or, in_hospital and out_of_hospital, got "
                         f"{sorted(p.settings)}")
    for name, (who, where) in p.settings.items():
        if who not in ("expert", "novice") or where not in ("clean", "soiled"):
            raise ValueError(f"settings.{name} must be [expert|novice, clean|soiled], got "
                             f"{[who, where]}")
