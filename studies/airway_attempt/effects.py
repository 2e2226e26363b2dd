"""The ``effects`` part of ``airway-attempt``: does every sampled anatomy field act in Drake?

Each field is moved alone from its population's 5th to its 95th percentile in
a median full-body cadaver (``airway.effects.field_effects``); the part counts
the fields whose move changes no Drake-measured quantity by 5 % and tabulates
the largest change of each.
"""

from airway.effects import EFFECT_THRESHOLD, PERCENTILES, POPULATION_DRAWS, PROBES, field_effects


def _row(effect) -> str:
    key, change = effect.largest
    probe, quantity = key.split("/") if key else ("", "")
    modes = "; ".join(f"{p}: {lo} → {hi}" for p, (lo, hi) in effect.modes.items())
    ends = f"p{effect.low_percentile:g} / p{effect.high_percentile:g}"
    return (f"| {effect.field} | {effect.low:.3g} | {effect.high:.3g} | {ends} | {change:.1%} | "
            f"{quantity} ({probe}) | {modes} |")


def effects_part(study) -> None:
    """Runs the per-field Drake probes and reports ``anatomy_fields_without_effect``."""
    effects = field_effects(seed=study.seed, fields=study.p.effect_fields or None)
    quiet = [e.field for e in effects if not e.has_effect]
    narrowed = [e for e in effects if e.error]
    study.count("anatomy_effect_attempts", 2 * len(PROBES) * len(effects))
    study.count("anatomy_effect_population_draws", POPULATION_DRAWS)
    low, high = PERCENTILES
    study.metric(
        "anatomy_fields_without_effect", len(quiet), "",
        f"sampled anatomy fields whose p{low:g}-p{high:g} move changes no Drake quantity by "
        f"{EFFECT_THRESHOLD:.0%}",
        f"{len(effects)} fields ({', '.join(e.field for e in effects)}), each moved alone in a "
        f"median full-body cadaver of {POPULATION_DRAWS} population draws, same tissue and "
        f"placement seeds; probes {', '.join(PROBES)}"
        + (f"; without effect: {', '.join(quiet)}" if quiet else ""))
    lines = [
        f"Each field moved alone from the population's {low:g}th to its {high:g}th percentile "
        "in a median full-body cadaver (same tissue draw, same placement seed); the largest "
        "relative change, |x_high - x_low| / max(|x_low|, |x_high|), of a Drake-measured "
        f"quantity over the probes {', '.join(PROBES)}. A field acts at "
        f"{EFFECT_THRESHOLD:.0%} or more.",
        "",
        "| field | low | high | percentiles | largest change | quantity (probe) | "
        "outcome low → high |",
        "| --- | --- | --- | --- | --- | --- | --- |",
        *(_row(e) for e in effects),
        "",
        (f"{len(quiet)} field(s) changed nothing measured by {EFFECT_THRESHOLD:.0%}: "
         f"{', '.join(quiet)}." if quiet else
         f"Every field changed some Drake-measured quantity by {EFFECT_THRESHOLD:.0%} or more."),
    ]
    for e in narrowed:
        lines.append(f"- {e.field}: the ends were moved toward the median until the airway "
                     f"laid out ({e.error}).")
    study.sections.append(("Anatomy that acts", "\n".join(lines)))
