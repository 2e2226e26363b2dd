"""Parameters of the ``airway-attempt`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from airway.tissue import SPECIMEN_TYPES
from plants.common.validation import (
    each,
    field,
    in_range,
    integer_at_least,
    positive,
    validate_fields,
)

# The cadaver types of airway.tissue (a mannequin is not a specimen of Table 5.2).
CADAVER_TYPES = tuple(kind for kind in SPECIMEN_TYPES if kind != "mannequin")


@dc.dataclass
class Params:
    """What the study runs.

    Attributes:
        attempts_per_mannequin: attempts per mannequin (Table 5.1: 20).
        mannequin_provider, cadaver_provider: skill level (providers.yaml).
        specimens: cadavers per specimen type (Table 5.2: 22 full bodies by
            its dated rows, 3 busts, 6 heads).
        design2_specimens: cadavers drawn in ``specimens``' mix for design 2's
            rate (a 31-specimen draw varies too much to compare).
        heldout_attempts_per_map: Drake attempts per success map the surrogate
            is scored on out of sample (shared with airway-sweep, which must
            use the same value to read them back from the sweep cache).
        effect_fields: anatomy fields the ``effects`` part moves (empty: every
            sampled field, ``airway.effects.FIELDS``).
        window_half_cm: the depth tolerance the sizes are built for (1.5 cm).
        coverage_target: share of adults the sizes must cover (3 sigma).
        itg_draws: population draws for the sizing.
        spread_factors: scalings of the ITG spread for the coverage curve.
        window_sweep_cm: [from, to, step] of branch offsets swept in
            trucorp_normal to measure the depth window.
        fast_bench_attempts: surrogate attempts timed for its throughput.
        record: write the Meshcat replays.
    """

    attempts_per_mannequin: int = field(20, check=integer_at_least(1))
    mannequin_provider: str = "expert"
    cadaver_provider: str = "expert"
    specimens: dict[str, int] = field(
        default_factory=lambda: {"full_body": 22, "bust": 3, "head": 6},
        check=each(integer_at_least(0)))
    design2_specimens: int = field(300, check=integer_at_least(1))
    heldout_attempts_per_map: int = field(60, check=integer_at_least(1))
    effect_fields: list[str] = dc.field(default_factory=list)
    window_half_cm: float = field(1.5, check=positive)
    coverage_target: float = field(0.997, check=in_range(0.5, 1.0))
    itg_draws: int = field(200000, check=integer_at_least(1))
    spread_factors: list[float] = field(
        default_factory=lambda: [0.6, 0.8, 1.0, 1.2, 1.4, 1.6], check=positive)
    window_sweep_cm: list[float] = dc.field(default_factory=lambda: [-2.5, 2.0, 0.25])
    fast_bench_attempts: int = field(5000, check=integer_at_least(1))
    record: bool = True


def validate(p: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    validate_fields(p)
    for kind in p.specimens:
        if kind not in CADAVER_TYPES:
            raise ValueError(f"specimens: unknown specimen type {kind!r}; allowed "
                             f"{CADAVER_TYPES}")
    from airway.effects import FIELDS

    unknown = [f for f in p.effect_fields if f not in FIELDS]
    if unknown:
        raise ValueError(f"effect_fields: unknown field(s) {unknown}; allowed {FIELDS}")
    if sum(p.specimens.values()) < 1:
        raise ValueError("specimens: give at least one cadaver")
    if len(p.window_sweep_cm) != 3 or not p.window_sweep_cm[0] < p.window_sweep_cm[1] \
            or p.window_sweep_cm[2] <= 0:
        raise ValueError(f"window_sweep_cm must be [from, to, step] with from < to and "
                         f"step > 0, got {p.window_sweep_cm!r}")
