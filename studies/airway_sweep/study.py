"""Study ``airway-sweep``: success maps, odds ratios and setting-weighted success (Ch. 5)."""

import dataclasses as dc
import os
import tempfile
from pathlib import Path

from airway import analysis, stats, validation
from airway.sweep import scored, table_tally
from airway.sweep_check import kill_and_resume, resume_spec
from studies.airway_attempt import heldout
from studies.airway_sweep import figures
from studies.airway_sweep.params import Params, validate
from studies.airway_sweep.text import differences
from studies.framework import Study, register

NAME = "airway-sweep"
SLOW_S = 180.0  # the time-to-intubate mark of p_time_over_180s (its key names it)


@register(NAME)
class _Run(Study):
    TITLE = "Airway success-rate sweeps: device size, placement, tissue, setting (Ch. 5)"
    Params = Params
    PARTS = ("maps", "odds", "drake_odds", "validation", "drake_trends", "settings",
             "unscored", "engine")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: fewer attempts per cell, setting, resume and speed-up check; one
        held-out Drake attempt per map cell."""
        return dc.replace(params, attempts_per_cell=20, subgroup_attempts_per_cell=10,
                          setting_attempts=100, resume_attempts=400,
                          drake_subgroup_attempts=2, drake_trend_attempts=2,
                          heldout_attempts_per_map=1)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        # The LocalCluster's size when the parameters leave it open (airway.sweep's default).
        if self.p.scheduler is None:
            self.count("workers", self.p.workers or os.cpu_count() or 1)
        self.anchors = stats.load_anchors()
        self.fast_time = 0.0
        self.fast_count = 0
        self.tallies = {}  # sweep name -> airway.batches.Tally of its table
        self.map_tables = {}  # success map -> its surrogate table

    def differences(self) -> str:
        return _differences(self)

    def sweep(self, name: str, base: dict, factors: dict, attempts: int):
        """One surrogate sweep of the study, its time and attempts counted for the rate."""
        run = analysis.run_named_sweep(name, base, factors, attempts, self.seed,
                                       analysis.cache_root(), self.p.scheduler, self.p.workers)
        self.fast_time += run.seconds
        self.fast_count += len(run.table)
        self.tallies[name] = table_tally(run.table)
        self.count(f"attempts_{name}", len(run.table))
        return run.table

    # ----------------------------------------------------------- maps
    def maps(self):
        t = self.map_tables = {name: self.sweep(name, base, factors, self.p.attempts_per_cell)
                               for name, (base, factors) in analysis.MAP_SWEEPS.items()}
        size = t["size_vs_itg"]
        by_size = scored(size).groupby("f_size")["success"].mean()
        unplaced = size[size["failure_mode"] == "not_attempted"].groupby("f_size").size()
        self.metric("fps_design1_by_size_mannequin", {k: round(float(v), 3)
                                                      for k, v in by_size.items()}, "",
                    "design 1 first-pass success per size over ITG 8-16 cm (trucorp_normal)",
                    "each size succeeds only within its window of ITG; over the placed "
                    "attempts (not placed, a branch beyond the primary body: "
                    + (", ".join(f"{k} {v}" for k, v in unplaced.items()) or "none") + ")")
        soiled = t["condition"]
        for label in ("clean", "soiled"):
            frame = table_tally(soiled[soiled["f_condition"] == label])
            self.metric(f"fps_design2_{label}", float(frame.rate), "",
                        f"design 2 first-pass success, {label} (all providers and frictions)",
                        f"successes/scored attempts {frame.counts()}")

    # ----------------------------------------------------------- odds ratios
    def odds(self):
        self.subgroup_table = self.sweep("subgroups", *analysis.SUBGROUP_SWEEP,
                                         self.p.subgroup_attempts_per_cell)
        fit = analysis.subgroup_odds(self.subgroup_table)
        lines = ["| factor | odds ratio | 95 % interval |", "| --- | --- | --- |"]
        for factor, (ratio, lo, hi) in fit.ratios.items():
            lines.append(f"| {factor} | {ratio:.2f} | {lo:.2f}-{hi:.2f} |")
            self.metric(f"odds_ratio_{factor}", float(ratio), "",
                        f"odds ratio of design-2 first-pass success, {factor}",
                        f"{fit.method}; 95 % interval {lo:.2f}-{hi:.2f}; "
                        f"{fit.attempts} scored attempts over the 2^5 design "
                        f"({fit.left_out} without a clinical outcome left out)")
        self.sections.append(("Odds ratios (design 2, cadavers, surrogate)",
                              f"Fit: {fit.method}, {fit.attempts} scored attempts "
                              f"({fit.left_out} left out).\n\n"
                              + "\n".join(lines)))

    def drake_sweep(self, name: str, base: dict, factors: dict, attempts: int,
                    paired: list | None = None):
        """One sweep of Drake attempts (cached and resumable like the surrogate's)."""
        run = analysis.run_named_sweep(name, base, factors, attempts, self.seed,
                                       analysis.cache_root(), self.p.scheduler, self.p.workers,
                                       fidelity="drake", batch_size=4, paired=paired)
        self.tallies[name] = table_tally(run.table)
        self.count(f"attempts_{name}", len(run.table))
        return run.table

    # ----------------------------------------------------------- Drake sweeps
    def drake_odds(self):
        table = self.drake_sweep("subgroups_drake", *analysis.SUBGROUP_SWEEP,
                                 self.p.drake_subgroup_attempts)
        fit = analysis.subgroup_odds(table)
        tally = table_tally(table)
        self.metric("drake_sweep_attempts", len(table), "",
                    "Drake attempts of design 2 over the 2^5 subgroup design",
                    f"{self.p.drake_subgroup_attempts} per cell; first-pass success "
                    f"{tally.rate:.3f} over the {tally.attempts} scored")
        lines = ["| factor | odds ratio | 95 % interval |", "| --- | --- | --- |"]
        for factor, (ratio, lo, hi) in fit.ratios.items():
            lines.append(f"| {factor} | {ratio:.2f} | {lo:.2f}-{hi:.2f} |")
            self.metric(f"design2_or_{factor}", float(ratio), "",
                        f"odds ratio of design-2 first-pass success, {factor} (Drake)",
                        f"{fit.method}; {fit.attempts} Drake attempts")
            self.metric(f"design2_or_{factor}_ci", [float(lo), float(hi)], "",
                        f"95 % interval of that odds ratio, {factor} (Drake)", fit.method)
        self.subgroup_drake_table = table
        self.sections.append(("Odds ratios (design 2, cadavers, Drake)",
                              f"Fit: {fit.method}, {fit.attempts} Drake attempts.\n\n"
                              + "\n".join(lines)))

    # ----------------------------------------------------------- validation
    def validation(self):
        """The surrogate against held-out Drake attempts, per map; hatches the maps it fails.

        The five maps' Drake sweeps (``airway.validation.heldout_maps``) are the
        ones airway-attempt ran with the same seed, read back from the cache; the
        subgroup map adds this study's Drake attempts of the 2^5 design, whose
        seed no tuning used either, scored against the surrogate on the same ids
        (the same attempts).
        """
        scores = validation.heldout_maps(self.p.heldout_attempts_per_map, self.seed,
                                         analysis.cache_root(), self.p.scheduler, self.p.workers)
        for name, s in scores.items():
            tally = self.tallies[f"heldout_{name}"] = validation.drake_tally(s)
            self.count(f"attempts_heldout_{name}", tally.total)
        drake = self.subgroup_drake_table
        scores["subgroups"] = validation.score(drake, validation.surrogate_on(
            drake, "subgroups_drake", *analysis.SUBGROUP_SWEEP, self.p.drake_subgroup_attempts,
            self.seed))
        total = heldout.report(self, scores, heldout.heldout_note(self.seed)
                               + "; subgroups: the Drake attempts of the 2^5 design above "
                               "(the study seed)")
        self.metric("maps_surrogate_outside_validation", len(total.not_validated), "",
                    "surrogate maps without a validated held-out agreement",
                    f"of {len(scores)} ({', '.join(scores)}): "
                    + (", ".join(total.not_validated) or "none")
                    + "; the maps figure hatches them")
        t = self.map_tables
        self.figures.append(figures.maps_figure(
            self.out_dir, t["size_vs_itg"], t["placement_design1"], t["placement"],
            t["tissue"], t["condition"], validation.unvalidated_maps(scores)))

    def drake_trends(self):
        for name, (base, factors) in analysis.DESIGN1_TREND_SWEEPS.items():
            factor = next(iter(factors))
            table = self.drake_sweep(name, base, factors, self.p.drake_trend_attempts,
                                     paired=[factor])
            rates = scored(table).groupby(f"f_{factor}")["success"].mean()
            levels = [float(x) for x in factors[factor]]
            self.metric(f"design1_fps_vs_{factor}",
                        [float(rates.get(x, float("nan"))) for x in levels], "",
                        f"design 1 cadaver first-pass success per {factor} level (Drake)",
                        f"levels {levels}; {self.p.drake_trend_attempts} attempts each, the "
                        "same specimens and placements at every level")

    # ----------------------------------------------------------- settings
    def settings(self):
        a = self.anchors
        self.metric("weighted_average_fps_target",
                    stats.weighted_fps(a["weights"], a["target_first_pass"]), "",
                    "eq. 5.1 with the dissertation's shares and first-pass rates",
                    "0.88 x 0.95 + 0.08 x 0.85 + 0.04 x 0.65")
        rates, lines = {}, []
        for setting, (who, where) in self.p.settings.items():
            r = rates[setting] = analysis.setting_rate(self.sweep(
                f"setting_{setting}", *analysis.setting_sweep(who, where),
                self.p.setting_attempts))
            lo, hi = r.interval
            lines.append(f"| {setting} | {who}, {where} | {r.successes}/{r.attempts} = "
                         f"{r.rate:.3f} ({lo:.3f}-{hi:.3f}) | "
                         f"{a['target_first_pass'][setting]:.2f} |")
            self.metric(f"device_fps_{setting}", r.rate, "",
                        f"design 2 first-pass success, {setting} ({who}, {where})",
                        f"Wilson 95 % {lo:.3f}-{hi:.3f}")
        fps = {k: r.rate for k, r in rates.items()}
        self.metric("device_weighted_fps", stats.weighted_fps(a["weights"], fps), "",
                    "design 2, population-weighted first-pass success (eq. 5.1's shares)",
                    f"by setting {', '.join(f'{k} {v:.3f}' for k, v in fps.items())}")
        risk = analysis.time_risk(list(rates.values()), SLOW_S)
        self.metric("p_time_over_180s", risk.over_limit, "", f"successes slower than {SLOW_S:g} s",
                    f"{risk.times_s.size} successes over the settings")
        self.metric("p_time_over_safe_apnoea", risk.over_safe_apnoea, "",
                    "successes slower than the BMI-dependent safe apnoea time",
                    "Berthoud 1991: 595 s (BMI 25) to 196 s (BMI 45)")
        lines = ["| setting | stands for | device FPS (Wilson 95 %) | eq. 5.1 rate |",
                 "| --- | --- | --- | --- |"] + lines
        lines += ["", "Traditional intubation anchors:", ""] + [
            f"- {k}: {v['value']:.3f} ({v['source']})" for k, v in a["traditional"].items()]
        self.sections.append(("Settings: the device against eq. 5.1 and traditional "
                              "intubation", "\n".join(lines)))
        self.figures.append(figures.times_figure(self.out_dir, risk.times_s, SLOW_S))

    # ----------------------------------------------------------- unscored
    def unscored(self):
        """Attempts without a clinical outcome, as shares of every attempt the sweeps ran."""
        total = sum(t.total for t in self.tallies.values())
        lines = ["| sweep | scored | solver_failed | not_attempted |", "| --- | --- | --- | --- |"]
        lines += [f"| {name} | {t.attempts} | {t.solver_failed} | {t.not_attempted} |"
                  for name, t in self.tallies.items()]
        for mode, label in (("solver_failed", "diverged or failed in the solver"),
                            ("not_attempted", "could not be placed")):
            count = sum(getattr(t, mode) for t in self.tallies.values())
            where = ", ".join(f"{name} {getattr(t, mode)}/{t.total}"
                              for name, t in self.tallies.items() if getattr(t, mode))
            self.metric(f"{mode}_fraction", count / total if total else float("nan"), "",
                        f"sweep attempts that {label} (not in any rate)",
                        f"{count} of all {total} attempts of the study's sweeps"
                        + (f" ({where})" if where else ""))
        self.sections.append(("Attempts without a clinical outcome (in no rate)",
                              "\n".join(lines)))

    # ----------------------------------------------------------- engine checks
    def engine(self):
        p = self.p
        # Scratch sweeps: a temporary folder, not the study's output (a folder there
        # could not replace the previous run's on publishing).
        with tempfile.TemporaryDirectory(prefix="airway-engine-") as work:
            check = kill_and_resume(resume_spec(p.resume_attempts, self.seed), Path(work))
        self.metric("resume_lost_attempts", check.lost, "",
                    "attempts lost by a SIGKILL part way and a resume",
                    f"killed after {check.on_disk_at_kill} of {check.attempts} attempts were on "
                    "disk")
        self.metric("resume_duplicate_attempts", check.duplicates, "",
                    "attempts stored twice after the kill and the resume", "")
        self.metric("resume_table_identical", check.resumed_identical, "",
                    "resumed table equals the uninterrupted one", "")
        self.metric("worker_count_invariant", check.workers_identical, "",
                    "one and two workers give the same table", f"{check.attempts} attempts")
        self.metric("attempts_per_s_fast_sweep", self.fast_count / max(self.fast_time, 1e-9),
                    "1/s", "surrogate attempts per second through the Dask sweeps",
                    f"{self.fast_count} attempts, cluster start and Parquet writes included")


def _differences(state: _Run) -> str:
    return differences({key: m.value for key, m in state.metrics.items()}, state.p)
