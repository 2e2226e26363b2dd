"""The surrogate's held-out validation in a study's report (``airway.validation``).

``heldout_part`` is airway-attempt's part: the held-out Drake sweeps of the
five success maps (shared through the sweep cache with airway-sweep, which
runs them with the same seed and sizes) and the surrogate's agreement on its
own tuning set, labelled in-sample. ``report`` writes the per-map table and
the ``surrogate_heldout_*`` metrics for any set of map scores; airway-sweep
calls it with one more map, the subgroup design's Drake attempts.
"""

from airway import analysis, batches, validation


def report(study, scores: dict[str, validation.MapScore], where: str) -> validation.Pooled:
    """Sets the ``surrogate_heldout_*`` metrics and the per-map table of ``scores`` on ``study``.

    Args:
        study: the running ``studies.framework.Study``.
        scores: map name -> its ``MapScore``.
        where: what the attempts are, for the notes (e.g. the sweeps' seed).

    Returns:
        The pooled figures.
    """
    lines = ["| map | attempts (scored in both) | success agreement | Wilson 95 % "
             "| failure-mode agreement | Wilson 95 % | validated |",
             "| --- |" + " --- |" * 6]
    for name, s in scores.items():
        (lo, hi), (mode_lo, mode_hi) = s.success_interval, s.mode_interval
        lines.append(f"| {name} | {s.attempts} | {s.success_agreement:.3f} | {lo:.3f}-{hi:.3f} "
                     f"| {s.mode_agreement:.3f} | {mode_lo:.3f}-{mode_hi:.3f} "
                     f"| {'yes' if s.validated else 'no'} |")
        left = f"; {s.left_out} without a clinical outcome left out" if s.left_out else ""
        study.metric(f"surrogate_heldout_agreement_{name}", s.success_agreement, "",
                     f"surrogate agrees with Drake on success, held out, map {name}",
                     f"{s.success_agree}/{s.attempts} (Wilson 95 % {lo:.3f}-{hi:.3f}){left}")
        study.metric(f"surrogate_heldout_agreement_{name}_lower95", lo, "",
                     f"Wilson 95 % lower bound of that agreement, map {name}",
                     f"the map is validated at >= {validation.VALIDATED_AT:g}")
        study.metric(f"surrogate_heldout_mode_agreement_{name}", s.mode_agreement, "",
                     f"surrogate agrees with Drake on the failure mode, held out, map {name}",
                     f"{s.mode_agree}/{s.attempts} (Wilson 95 % {mode_lo:.3f}-{mode_hi:.3f})")
    total = validation.pooled(scores)
    names = ", ".join(scores)
    study.metric("surrogate_heldout_attempts", total.attempts, "",
                 "held-out Drake attempts the surrogate is scored on",
                 f"maps {names}; {where}; the surrogate on the same attempt ids")
    study.metric("surrogate_heldout_agreement", total.success_agreement, "",
                 "surrogate agrees with Drake on success, held out (pooled over the maps)",
                 f"on the failure mode {total.mode_agreement:.3f} pooled")
    study.metric("surrogate_heldout_agreement_lower95_min", total.lower95_min, "",
                 "lowest per-map Wilson lower bound of that agreement",
                 f"a map is validated at >= {validation.VALIDATED_AT:g}; not validated: "
                 + (", ".join(total.not_validated) or "none"))
    study.sections.append(("Surrogate against held-out Drake attempts, per map",
                           f"{where}. A map is validated when the success agreement's "
                           f"Wilson lower bound is at least {validation.VALIDATED_AT:g}.\n\n"
                           + "\n".join(lines)))
    return total


def heldout_note(study_seed: int) -> str:
    """Where the held-out attempts come from, for the notes."""
    return (f"Drake sweeps heldout_<map> with seed {validation.heldout_seed(study_seed)} (the "
            f"study seed spawned at key {validation.HELDOUT_KEY}), which no tuning of "
            "fast.yaml used")


def heldout_part(study) -> None:
    """airway-attempt: the surrogate on held-out Drake attempts of the five maps, and in-sample.

    Reads ``study.p.heldout_attempts_per_map`` (Drake attempts per map), ``study.rows``
    and ``study.jobs`` (the run's mannequin and cadaver Drake attempts, fast.yaml's
    tuning set).
    """
    scores = validation.heldout_maps(study.p.heldout_attempts_per_map, study.seed,
                                     analysis.cache_root())
    study.count("heldout_drake_attempts", {name: validation.drake_tally(s).total
                                           for name, s in scores.items()})
    report(study, scores, heldout_note(study.seed))
    if study.rows:
        fast = [batches.run_job(job) for job in batches.with_fidelity(study.jobs, "fast")]
        c = batches.confusion(study.rows, fast)
        study.metric("surrogate_insample_agreement", c.binary_agreement, "",
                     "surrogate agrees with Drake on success, in-sample (its tuning set)",
                     f"{int(c.matrix.sum())} mannequin and cadaver Drake attempts of this run, "
                     "fast.yaml's tuning set: in-sample, not a validation")
