"""Parameters of the ``airway-attempt`` study, as loaded from YAML (units in the names)."""

import dataclasses as dc

from plants.common.validation import require_in_range, require_positive

SPECIMEN_TYPES = ("full_body", "bust", "head")


@dc.dataclass
class Params:
    """What the study runs.

    Attributes:
        attempts_per_mannequin: attempts per mannequin (Table 5.1: 20).
        mannequin_provider, cadaver_provider: skill level (providers.yaml).
        specimens: cadavers per specimen type (Table 5.2: 22 full bodies by
            its dated rows, 3 busts, 6 heads).
        window_half_cm: the depth tolerance the sizes are built for (1.5 cm).
        coverage_target: share of adults the sizes must cover (3 sigma).
        itg_draws: population draws for the sizing.
        spread_factors: scalings of the ITG spread for the coverage curve.
        window_sweep_cm: [from, to, step] of branch offsets swept in
            trucorp_normal to measure the depth window.
        fast_bench_attempts: surrogate attempts timed for its throughput.
        record: write the Meshcat replays.
    """

    attempts_per_mannequin: int = 20
    mannequin_provider: str = "expert"
    cadaver_provider: str = "expert"
    specimens: dict[str, int] = dc.field(
        default_factory=lambda: {"full_body": 22, "bust": 3, "head": 6})
    window_half_cm: float = 1.5
    coverage_target: float = 0.997
    itg_draws: int = 200000
    spread_factors: list[float] = dc.field(default_factory=lambda: [0.6, 0.8, 1.0, 1.2, 1.4, 1.6])
    window_sweep_cm: list[float] = dc.field(default_factory=lambda: [-2.5, 2.0, 0.25])
    fast_bench_attempts: int = 5000
    record: bool = True


def validate(p: Params) -> None:
    """Checks every parameter up front; errors name the YAML key, value and domain."""
    for key in ("attempts_per_mannequin", "itg_draws", "fast_bench_attempts"):
        value = getattr(p, key)
        if int(value) != value or value < 1:
            raise ValueError(f"{key} must be an integer >= 1, got {value!r}")
    for kind, count in p.specimens.items():
        if kind not in SPECIMEN_TYPES:
            raise ValueError(f"specimens: unknown specimen type {kind!r}; allowed "
                             f"{SPECIMEN_TYPES}")
        if int(count) != count or count < 0:
            raise ValueError(f"specimens.{kind} must be an integer >= 0, got {count!r}")
    if sum(p.specimens.values()) < 1:
        raise ValueError("specimens: give at least one cadaver")
    require_positive("window_half_cm", p.window_half_cm)
    require_in_range("coverage_target", p.coverage_target, 0.5, 1.0)
    require_positive("spread_factors", p.spread_factors)
    if len(p.window_sweep_cm) != 3 or not p.window_sweep_cm[0] < p.window_sweep_cm[1] \
            or p.window_sweep_cm[2] <= 0:
        raise ValueError(f"window_sweep_cm must be [from, to, step] with from < to and "
                         f"step > 0, got {p.window_sweep_cm!r}")
