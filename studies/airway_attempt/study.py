"""Study ``airway-attempt``: sizes, mannequin and cadaver first passes (Sec. 5.2.2-5.2.4)."""

import dataclasses as dc
from pathlib import Path

import numpy as np

from airway import batches, stats
from airway.anatomy import load_population, sample_itg
from airway.attempt import OUTCOMES, UNSCORED, condition, prepare_attempt, provider
from airway.device import load_devices
from airway.sizing import coverage, largest_covered_sd, spread_coverage, tile_centers
from airway.tissue import load_cadaver_set, load_mannequins
from plants.common.parallel import process_map
from plants.common.units import CM
from studies.airway_attempt import figures
from studies.airway_attempt.effects import effects_part
from studies.airway_attempt.heldout import heldout_part
from studies.airway_attempt.params import Params, validate
from studies.airway_attempt.text import differences
from studies.framework import Study, register
from studies.plotting import write_diagram
from studies.timing import best_time

NAME = "airway-attempt"


@register(NAME)
class _Run(Study):
    TITLE = ("Intubation attempts in a deformable-proxy airway: sizes, mannequins, cadavers "
             "(Ch. 5)")
    Params = Params
    PARTS = ("sizes", "window", "mannequins", "cadavers", "design2_cadavers", "effects",
             "unscored", "surrogate", "heldout", "pictures")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: three attempts per mannequin, five cadavers, fewer draws."""
        return dc.replace(params, attempts_per_mannequin=3,
                          specimens={"full_body": 3, "bust": 1, "head": 1}, itg_draws=20000,
                          design2_specimens=12, heldout_attempts_per_map=1,
                          effect_fields=["tongue_volume_cm3", "vallecula_depth_cm"],
                          window_sweep_cm=[-2.0, 1.5, 0.5], fast_bench_attempts=500)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.devices = load_devices()
        self.expert = provider(self.p.mannequin_provider)
        self.cadaver_provider = provider(self.p.cadaver_provider)
        self.clean = condition("clean")
        self.rows: list[dict] = []
        self.window_rows: list[dict] = []  # the window sweep's Drake attempts
        self.jobs: list[batches.AttemptJob] = []  # the Drake attempt behind each of ``rows``
        self.design2_rows: list[dict] = []  # design 2 on the large cadaver draw

    def differences(self) -> str:
        return _differences(self)

    # ----------------------------------------------------------- sizing
    def sizes(self):
        p = self.p
        itg = sample_itg(np.random.default_rng(batches.seed_for(self.seed, 0)), p.itg_draws,
                         load_population())
        centers = tile_centers(itg, p.window_half_cm)
        cov = coverage(itg, centers, p.window_half_cm)
        yaml_sizes = self.devices.design1.sizes
        cov_yaml = coverage(itg, list(yaml_sizes.values()), p.window_half_cm)
        self.metric("size_centers_cm", [round(float(c), 2) for c in centers], "cm",
                    "three size centres tiling +/-1.5 cm windows",
                    f"from {p.itg_draws} ITG draws of airway/params/population.yaml (mixture "
                    f"mean {itg.mean():.2f}, SD {itg.std():.2f} cm); the device file uses "
                    f"{sorted(yaml_sizes.values())} (coverage {cov_yaml:.4f})")
        self.metric("size_coverage", cov, "", "adults within a size's +/-1.5 cm window",
                    "share of the ITG draws; 3 sizes x 3 cm cover +/-4.5 cm")
        curve = spread_coverage(itg, p.spread_factors, p.window_half_cm)
        self.metric("itg_sd_limit_cm", largest_covered_sd(curve, p.coverage_target), "cm",
                    "largest ITG spread three sizes still cover to 99.7 %",
                    f"spread factors {p.spread_factors} of the prior's SD")
        self.figures.append(figures.sizes_figure(self.out_dir, itg, centers, p.window_half_cm,
                                                 cov, curve, p.coverage_target))

    # ----------------------------------------------------------- window
    def window(self):
        """Branch offsets swept in trucorp_normal with no placement scatter.

        A measurement reported beside the mannequin rates; the device file's
        branch lead is fixed from the design and never set from it.
        """
        lo, hi, step = self.p.window_sweep_cm
        steady = dc.replace(self.expert, depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0)
        jobs = batches.window_jobs(load_mannequins()["trucorp_normal"], self.devices, steady,
                                   self.clean, np.arange(lo, hi + 1e-9, step), self.seed)
        rows = process_map(batches.run_job, jobs, "airway window", "attempt")
        self.window_rows = [r for r in rows if r["fidelity"] == "drake"]
        half, centre = batches.window_half_width(rows, step)
        lead = self.devices.design1.branch_lead_cm
        self.metric("branch_window_half_cm", half, "cm",
                    "design 1 intubates within +/- this of its size's ITG (trucorp_normal)",
                    f"half the span of successful offsets, swept in {step:g} cm steps with the "
                    f"device's branch lead of {lead:g} cm (devices.yaml, from the secondary's "
                    "preformed turn; this sweep does not set it)")
        self.metric("branch_window_centre_cm", centre, "cm",
                    "centre of that window: size ITG minus the mannequin's (trucorp_normal)",
                    "the middle of the successful offsets; NaN when none succeeded")
        self.figures.append(figures.window_figure(self.out_dir, rows))

    # ----------------------------------------------------------- mannequins
    def mannequins(self):
        """Table 5.1: design 1 in the five mannequins, the expert's placement scatter."""
        mannequins = load_mannequins()
        jobs = batches.mannequin_jobs(mannequins, self.devices, self.expert, self.clean,
                                      self.p.attempts_per_mannequin, self.seed)
        rows = process_map(batches.run_job, jobs, "mannequin attempts", "attempt")
        self.rows += rows
        self.jobs += jobs
        rates = batches.mannequin_rates(rows)
        paper = batches.paper_mannequin_rates()
        for r in rates:
            size = next(row["size"] for row in rows if row["specimen"] == r.name)
            self.metric(f"mannequin_fps_{r.name}", r.rate, "",
                        f"first-pass success, {r.name} (design 1)",
                        f"{r.successes}/{r.attempts} (Wilson 95 % {r.low:.2f}-{r.high:.2f}), "
                        f"size {size}, lubricant renewed every 5 attempts")
        order = ", ".join(batches.MANNEQUINS)
        self.metric("mannequin_fps_per", [r.rate for r in rates], "",
                    "first-pass success per mannequin (design 1)",
                    f"in Table 5.1's order ({order}); {self.p.attempts_per_mannequin} attempts "
                    f"each by the {self.p.mannequin_provider}, with its placement scatter")
        self.metric("mannequin_fps_per_ci", [[r.low, r.high] for r in rates], "",
                    "95 % Wilson intervals of the five rates", "from the tallies, same order")
        pooled = batches.rate_with_interval("all", sum(r.successes for r in rates),
                                            sum(r.attempts for r in rates))
        text = batches.rate_with_interval("all", sum(r.successes for r in paper),
                                          sum(r.attempts for r in paper))
        self.metric("mannequin_fps_mean", float(np.mean([r.rate for r in rates])), "",
                    "first-pass success over the five mannequins",
                    f"mean of the five rates; pooled {pooled.successes}/{pooled.attempts}, "
                    f"Wilson 95 % {pooled.low:.3f}-{pooled.high:.3f} (Table 5.1's "
                    f"{text.successes}/{text.attempts}: {text.low:.3f}-{text.high:.3f})")
        self.metric("mannequin_fps_mean_ci", [pooled.low, pooled.high], "",
                    "95 % Wilson interval of the pooled mannequin attempts", "")
        self.metric("mannequin_epiglottis_cm",
                    [mannequins[n].anatomy.epiglottis_length_cm for n in batches.MANNEQUINS],
                    "cm", "epiglottis length of each mannequin (mannequins.yaml)",
                    "same order; trucorp_difficult2's elongated flap is chosen, see the file")
        states = {n: batches.failure_state(rows, mannequins[n]) for n in batches.MANNEQUINS}
        self.metric("mannequin_difficult2_failures", dc.asdict(states["trucorp_difficult2"]),
                    "", "trucorp_difficult2's failed attempts, read off their final state",
                    "modes, tips above the epiglottis hinge on the flap's lingual / laryngeal "
                    "side, "
                    "median tip height above the hinge (cm), flap tilt (deg), branch depth "
                    "below the glottis (cm)")
        self.sections.append(("Mannequins beside Table 5.1", _mannequin_table(
            rates, paper, mannequins, states)))
        ok = batches.success_times(rows)
        self.metric("median_time_s_mannequin", ok.median_s, "s",
                    "median time to intubate, mannequin successes",
                    "handling (provider file) + simulated eversion on the hand pump")
        self.metric("fastest_time_s_mannequin",
                    float(ok.times_s.min()) if ok.times_s.size else float("nan"), "s",
                    "fastest mannequin success", "")
        peak = np.median(ok.peak_pressure_kpa) if ok.times_s.size else float("nan")
        self.metric("successes_over_35kpa", ok.at_pump_limit, "",
                    "mannequin successes that needed the pump's full 35 kPa",
                    f"peak pressure of successes: median {peak:.1f} kPa; the pump cannot "
                    "exceed its limit, so this counts successes at it")
        self.figures.append(figures.mannequins_figure(self.out_dir, rates, paper, ok.times_s))

    # ----------------------------------------------------------- cadavers
    def cadavers(self):
        p = self.p
        jobs = batches.cadaver_jobs(load_cadaver_set(), load_population(), self.devices,
                                    self.cadaver_provider, self.clean, p.specimens, self.seed)
        rows = process_map(batches.run_job, jobs, "cadaver attempts", "attempt")
        self.rows += rows
        self.jobs += jobs
        kinds = ["| design | specimen type | successes | attempts |", "| --- | --- | --- | --- |"]
        # The unscored categories stand apart, after the clinical outcomes.
        columns = list(OUTCOMES) + [f"{m} (not scored)" for m in UNSCORED]
        modes = ["| design | " + " | ".join(columns) + " |", "| --- |" + " --- |" * len(columns)]
        keys = {"design1": "design1_cadaver_fps", "design2": "design2_cadaver_fps_31"}
        for design in batches.DESIGNS:
            t = batches.tally(rows, design=design)
            self.metric(keys[design], float(t.rate), "",
                        f"cadaver first-pass success, {design}",
                        f"{t.counts()} over the specimen mix {p.specimens}; modes "
                        + ", ".join(f"{k} {v}" for k, v in t.modes.items() if v))
            if t.attempts:
                lo, hi = stats.wilson(t.successes, t.attempts)
                self.metric(f"{keys[design]}_ci", [float(lo), float(hi)], "",
                            f"Wilson 95 % interval of that rate, {design}",
                            f"{t.attempts} scored attempts")
            for kind in p.specimens:
                part = batches.tally(rows, design=design, kind=kind)
                if part.attempts:
                    kinds.append(f"| {design} | {kind} | {part.successes} | {part.attempts} |")
            counts = [t.modes[m] for m in OUTCOMES] + [t.solver_failed, t.not_attempted]
            modes.append(f"| {design} | " + " | ".join(map(str, counts)) + " |")
        self.metric("median_time_s_design2", batches.success_times(rows, design="design2").median_s,
                    "s", "median time to intubate, design 2 cadaver successes",
                    "introducer handling (provider file) + the simulated pushes of introducer "
                    "and assembly + sheath eversion")
        self.sections.append(("Cadavers by specimen type and failure mode",
                              "\n".join(kinds + [""] + modes)))
        self.figures.append(figures.cadavers_figure(self.out_dir, rows))

    # ----------------------------------------------------------- design 2, many cadavers
    def design2_cadavers(self):
        """Design 2 on a new draw of ``design2_specimens`` cadavers in Table 5.2's mix."""
        p = self.p
        mix = batches.scale_mix(p.specimens, p.design2_specimens)
        jobs = batches.cadaver_jobs(load_cadaver_set(), load_population(), self.devices,
                                    self.cadaver_provider, self.clean, mix, self.seed,
                                    designs=("design2",), key=7, group="design2_cadavers")
        rows = self.design2_rows = process_map(batches.run_job, jobs, "design 2 cadavers",
                                               "attempt")
        t = batches.tally(rows)
        self.count("design2_cadaver_mix", mix)
        self.metric("design2_cadaver_specimens", len(rows), "",
                    "cadavers design 2 is tried on (a new draw, Table 5.2's mix)",
                    f"{mix}; the population sampler and cadaver.yaml, seed key 7")
        self.metric("design2_cadaver_fps", float(t.rate), "",
                    f"design 2 first-pass success over {len(rows)} drawn cadavers (Drake)",
                    f"{t.counts()}; modes "
                    + ", ".join(f"{k} {v}" for k, v in t.modes.items() if v))
        lo, hi = stats.wilson(t.successes, t.attempts) if t.attempts else (np.nan, np.nan)
        self.metric("design2_cadaver_fps_ci", [float(lo), float(hi)], "",
                    "Wilson 95 % interval of that rate", f"{t.attempts} scored attempts")
        small = self.p.specimens
        lines = ["| draw | specimens | successes / scored | rate | Wilson 95 % |",
                 "| --- | --- | --- | --- | --- |",
                 f"| new draw (this part) | {len(rows)} | {t.successes}/{t.attempts} | "
                 f"{t.rate:.3f} | {lo:.3f}-{hi:.3f} |"]
        one = batches.tally(self.rows, design="design2")
        if one.attempts:
            lo1, hi1 = stats.wilson(one.successes, one.attempts)
            lines.append(f"| Table 5.2's draw (the cadavers part) | {one.total} | "
                         f"{one.successes}/{one.attempts} | {one.rate:.3f} | "
                         f"{lo1:.3f}-{hi1:.3f} |")
        try:
            spread = batches.subsample_rates(rows, small, 2000, np.random.default_rng(
                batches.seed_for(self.seed, 9)))
            q5, q95 = np.percentile(spread, [5, 95])
            self.metric("design2_fps_31_draw_range", [float(q5), float(q95)], "",
                        f"5th-95th percentile of design 2's rate over {sum(small.values())}-"
                        "specimen subsets of the new draw", f"2000 subsets in the mix {small}")
            lines.append(f"| {sum(small.values())}-specimen subsets of the new draw (2000) | "
                         f"{sum(small.values())} | | 5th-95th percentile {q5:.3f}-{q95:.3f} | |")
        except ValueError as err:  # a quick run's draw is smaller than one subset
            lines.append(f"| subsets | | | not drawn: {err} | |")
        self._design2_mechanics(rows)
        lines += ["", self._design2_failures(jobs, rows), "", _design2_parameters(self.devices)]
        self.sections.append(("Design 2 over many cadavers, beside one 31-specimen draw",
                              "\n".join(lines)))

    def _design2_failures(self, jobs, rows) -> str:
        """Markdown: where design 2's failed attempts ended, read off their final state."""
        short, force = [], []
        for job, row in zip(jobs, rows):
            if row["failure_mode"] == "wrong_depth":  # the assembly off the fold: its tip
                g = prepare_attempt(job.specimen, job.provider, job.condition, job.seed)[2]
                short.append(g.a_hinge / CM - row["tip_depth_cm"])
                force.append(row["design2_tool_force_n"])
        t = batches.tally(rows)
        above = sum(x > 0 for x in short)
        self.metric("design2_failure_modes", {m: n for m, n in t.modes.items() if m != "success"},
                    "", "design 2's clinical failures over the new draw, by mode",
                    f"{t.attempts} scored attempts")
        self.metric("design2_stopped_above_hinge", above, "",
                    "design 2 attempts whose assembly stopped above the epiglottis hinge",
                    "wrong_depth attempts whose assembly tip ended above the hinge, off the fold")
        text = ("Failure modes over the new draw: "
                + (", ".join(f"{m} {n}" for m, n in t.modes.items() if n and m != "success")
                   or "none") + ".")
        if short:
            text += (f" In {above} of the {len(short)} wrong_depth attempts the assembly stopped "
                     f"above the epiglottis hinge (median {np.median(short):.2f} cm short of "
                     f"it), pushing at most {np.median(force):.1f} N (median) against the tongue "
                     f"base with the snap's {self.devices.design2.push_limit_n:g} N limit.")
        return text

    # ----------------------------------------------------------- unscored
    def unscored(self):
        """Drake attempts without a clinical outcome, as shares of all of the run's attempts."""
        everything = self.window_rows + self.rows + self.design2_rows
        t = batches.tally(everything)
        parts = {"window": batches.tally(self.window_rows),
                 "mannequins": batches.tally(self.rows, group="mannequin"),
                 "cadavers": batches.tally(self.rows, group="cadaver"),
                 "design 2 cadavers": batches.tally(self.design2_rows)}
        self.count("drake_attempts", {name: part.total for name, part in parts.items()})
        self.count("mannequins", sorted({r["specimen"] for r in self.rows
                                         if r["group"] == "mannequin"}))
        for mode, label, fraction in (
                ("solver_failed", "diverged or failed in the solver", t.solver_failed_fraction),
                ("not_attempted", "could not be placed", t.not_attempted_fraction)):
            split = ", ".join(f"{name} {getattr(part, mode)}/{part.total}"
                              for name, part in parts.items())
            self.metric(f"{mode}_fraction", float(fraction), "",
                        f"Drake attempts that {label} (not in any rate)",
                        f"{getattr(t, mode)} of all {t.total} Drake attempts of the run ({split})")
        failed = [r for r in everything if r["failure_mode"] == "solver_failed"]
        if failed:
            lines = ["| group | specimen | design | at (s of growth) | cause |",
                     "| --- | --- | --- | --- | --- |"]
            lines += [f"| {r['group']} | {r['specimen']} | {r['design']} | "
                      f"{r['solver_error_time_s']:.3f} | {r['solver_error']} |" for r in failed]
            self.sections.append(("Solver failures (not scored)", "\n".join(lines)))

    def _design2_mechanics(self, rows):
        """Design 2's seat and lift as the Drake tools found them in the cadavers."""
        two = [r for r in rows if r["design"] == "design2"]

        def column(key):
            return np.array([r[key] for r in two], float)

        lift, seat = column("design2_lift_deg"), column("design2_seat_depth_cm")
        gap = np.abs(seat - column("design2_seat_estimate_cm"))
        q1, median, q3 = np.nanpercentile(lift, [25, 50, 75]) if two else (np.nan,) * 3
        estimate = np.nanmedian(column("design2_lift_estimate_deg")) if two else np.nan
        on_fold = sum(r["failure_mode"] != "wrong_depth" for r in two)
        self.metric("design2_lift_deg_median", float(median), "deg",
                    "epiglottis lift by design 2's assembly (Drake, cadavers, median)",
                    f"rest tilt minus the flap's joint angle when the assembly stopped; "
                    f"{len(two)} attempts, {on_fold} with the assembly ending on the fold; "
                    f"the closed-form estimate's median is {estimate:.1f} deg")
        self.metric("design2_lift_deg_iqr", float(q3 - q1), "deg",
                    "spread (IQR) of that lift", f"quartiles {q1:.1f} and {q3:.1f} deg")
        self.metric("design2_seat_depth_cm_sd",
                    float(np.nanstd(seat, ddof=1)) if len(two) > 1 else float("nan"), "cm",
                    "spread (SD) of the introducer's seat depth (Drake, cadavers)",
                    f"median seat {np.median(seat) if two else np.nan:.2f} cm below the oral "
                    f"axis; largest gap to the closed-form stop "
                    f"{gap.max() if two else np.nan:.2f} cm")

    # ----------------------------------------------------------- surrogate
    def surrogate(self):
        fast_rows = [batches.run_job(job) for job in batches.with_fidelity(self.jobs, "fast")]
        c = batches.confusion(self.rows, fast_rows)
        left = ", ".join(f"{n} {m}" for m, n in c.left_out.items() if n)
        self.metric("fast_vs_drake_agreement", c.agreement, "",
                    "surrogate agrees with the Drake attempt on the outcome (failure mode)",
                    f"{int(c.matrix.sum())} attempts (every mannequin and cadaver attempt of this "
                    f"run{'; left out: ' + left if left else ''}); on success vs failure alone: "
                    f"{c.binary_agreement:.3f}")
        for group in ("mannequin", "cadaver"):
            mine = [i for i, r in enumerate(self.rows) if r["group"] == group]
            if mine:
                part = batches.confusion([self.rows[i] for i in mine],
                                         [fast_rows[i] for i in mine])
                self.metric(f"fast_vs_drake_agreement_{group}", part.agreement, "",
                            f"surrogate agrees with the Drake attempt, {group}s",
                            f"{len(mine)} attempts")
        lines = ["| Drake \\ surrogate | " + " | ".join(OUTCOMES) + " |",
                 "| --- |" + " --- |" * len(OUTCOMES)]
        for i, m in enumerate(OUTCOMES):
            lines.append(f"| {m} | " + " | ".join(str(v) for v in c.matrix[i]) + " |")
        self.sections.append(("Surrogate vs Drake: confusion matrix", "\n".join(lines)))
        ran = [r["wall_s"] for r in self.rows if r["failure_mode"] != "not_attempted"]
        self.metric("attempt_wall_s_drake", float(np.median(ran)) if ran else float("nan"),
                    "s", "wall time of one Drake attempt (median)", "both stages, one core")
        n = self.p.fast_bench_attempts
        bench = [batches.with_fidelity(self.jobs[:1], "fast", seed=k)[0] for k in range(n)]
        seconds = best_time(lambda: [batches.run_job(job) for job in bench])
        self.metric("attempts_per_s_fast", n / seconds, "1/s",
                    "surrogate attempts per second, one core", f"{n} attempts")

    def effects(self):
        """Each sampled anatomy field moved alone, 5th to 95th percentile, in Drake."""
        effects_part(self)

    def heldout(self):
        """The surrogate against held-out Drake attempts of airway-sweep's maps."""
        heldout_part(self)

    # ----------------------------------------------------------- pictures
    def pictures(self):
        """Sagittal drawings and Meshcat replays of one success and one failure per design."""
        from pydrake.geometry import Meshcat

        links, panels, diagram = [], [], None
        for ex in batches.examples(self.jobs, self.rows):
            tag = f"{ex.design}_{'success' if ex.success else 'failure'}"
            if ex.job is None:
                links.append(f"{ex.design}: no {'success' if ex.success else 'failure'} to show")
                continue
            stages = []
            meshcat = Meshcat() if self.p.record else None
            mode = batches.run_job(ex.job, meshcat=meshcat, stages=stages)["failure_mode"]
            name = ex.job.specimen.name
            if meshcat is not None:
                (self.out_dir / f"{tag}.html").write_text(meshcat.StaticHtml())
                links.append(f"{ex.design}, {mode} on {name}{ex.note}: [{tag}.html]({tag}.html)")
            if stages:
                panels.append((stages[-1], f"{ex.design}: {mode} ({name})"))
            if stages and ex.design == "design1" and ex.success and diagram is None:
                diagram = write_diagram(stages[-1].diagram, self.out_dir, "diagram")
        if panels:
            self.figures.append(figures.attempts_figure(self.out_dir, panels))
        text = "\n".join(f"- {line}" for line in links)
        text += f"\n- Drake diagram of a design-1 branch stage: {diagram}"
        self.sections.append(("Meshcat replays and the Drake diagram", text))


def _mannequin_table(rates, paper, mannequins, states) -> str:
    """Markdown: each mannequin's rate and Wilson interval beside Table 5.1's, and where its
    failures ended."""
    lines = ["| mannequin | epiglottis (cm) | ours | Wilson 95 % | Table 5.1 | Wilson 95 % "
             "| failure modes | tips on the flap's lingual / laryngeal side | tip above hinge (cm) "
             "| flap tilt (deg) |", "| --- |" + " --- |" * 9]
    for ours, text in zip(rates, paper):
        s = states[ours.name]
        modes = ", ".join(f"{m} {k}" for m, k in s.modes.items()) or "none"
        lines.append(
            f"| {ours.name} | {mannequins[ours.name].anatomy.epiglottis_length_cm:g} "
            f"| {ours.successes}/{ours.attempts} | {ours.low:.2f}-{ours.high:.2f} "
            f"| {text.successes}/{text.attempts} | {text.low:.2f}-{text.high:.2f} | {modes} "
            f"| {s.in_front} / {s.behind} | {s.tip_above_hinge_cm:.2f} | {s.tilt_deg:.0f} |")
    return "\n".join(lines)


def _design2_parameters(devices) -> str:
    """Markdown: design 2's parameters as this run used them (airway/params/devices.yaml)."""
    d = devices.design2
    rows = [f"| {f.name} | {getattr(d, f.name)} |" for f in dc.fields(d) if f.name != "sheath"]
    return ("Design 2's parameters (airway/params/devices.yaml; each value's comment there gives "
            "its reason, [U] marks a chosen value; none was set from a success rate):\n\n"
            "| parameter | value |\n| --- | --- |\n" + "\n".join(rows))


def _differences(state: _Run) -> str:
    return differences({key: m.value for key, m in state.metrics.items()}, state.p)
