"""Study ``airway-attempt``: sizes, mannequin and cadaver first passes (Sec. 5.2.2-5.2.4)."""

import dataclasses as dc
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from airway.anatomy import itg_estimate, load_population, sample_itg
from airway.attempt import condition, provider, run_attempt
from airway.device import Device, load_devices, make_device
from airway.fast import fast_attempt
from airway.sizing import coverage, nearest_size, tile_centers
from airway.tissue import load_cadaver_set, load_mannequins, sample_cadaver
from studies.airway_attempt.drawing import draw_state
from studies.airway_attempt.params import Params
from plants.common.parallel import process_map
from studies.plotting import new_figure, save, write_diagram
from studies.report import ResultCollector, StudyResult

NAME = "airway-attempt"
TITLE = "Intubation attempts in a deformable-proxy airway: sizes, mannequins, cadavers (Ch. 5)"
MANNEQUINS = ("trucorp_normal", "trucorp_difficult1", "trucorp_difficult2", "laerdal_normal",
              "laerdal_difficult")
PAPER_MANNEQUIN = {"trucorp_normal": 20, "trucorp_difficult1": 19, "trucorp_difficult2": 18,
                   "laerdal_normal": 18, "laerdal_difficult": 19}
MODES = ("success", "esophageal", "epiglottis_folded", "stuck_pressure_limit", "wrong_depth",
         "timeout")
AT_LIMIT_KPA = 34.8


def shrink(params: Params, quick: bool) -> Params:
    if not quick:
        return params
    return dc.replace(params, attempts_per_mannequin=3,
                      specimens={"full_body": 3, "bust": 1, "head": 1}, itg_draws=20000,
                      window_sweep_cm=[-2.0, 1.5, 0.5], fast_bench_attempts=500)


def attempt_job(job: dict) -> dict:
    """One attempt from plain data (for worker processes): the outcome and the job's labels."""
    fn = run_attempt if job["fidelity"] == "drake" else fast_attempt
    outcome = fn(job["specimen"], job["device"], job["provider"], job["condition"], job["seed"])
    return dict(job["labels"], **outcome.row())


def _seed(seed: int, *key: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(seed, spawn_key=tuple(key))


class _Run(ResultCollector):
    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(out_dir)
        self.p = shrink(params, quick)
        self.quick, self.seed = quick, seed
        self.devices = load_devices()
        self.expert = provider(self.p.mannequin_provider)
        self.cadaver_provider = provider(self.p.cadaver_provider)
        self.clean = condition("clean")
        self.rows: list[dict] = []
        self.examples: dict = {}

    # ----------------------------------------------------------- sizing
    def sizes(self):
        p = self.p
        priors = load_population()
        itg = sample_itg(np.random.default_rng(_seed(self.seed, 0)), p.itg_draws, priors)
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
        self.itg, self.centers = itg, centers
        mean = itg.mean()
        curve = []
        for f in p.spread_factors:
            scaled = mean + f * (itg - mean)
            curve.append((f * itg.std(), coverage(scaled, tile_centers(scaled, p.window_half_cm),
                                                  p.window_half_cm)))
        curve = np.array(curve)
        ok = curve[curve[:, 1] >= p.coverage_target, 0]
        self.metric("itg_sd_limit_cm", float(ok.max()) if ok.size else float("nan"), "cm",
                    "largest ITG spread three sizes still cover to 99.7 %",
                    f"spread factors {p.spread_factors} of the prior's SD")
        fig, axs = new_figure(2, 1, width=5.2)
        ax, ax2 = axs[0]
        ax.hist(itg, bins=120, density=True, color="#9bb7d4")
        for c in centers:
            ax.axvspan(c - p.window_half_cm, c + p.window_half_cm, alpha=0.15, color="C1")
            ax.axvline(c, color="C1", lw=1)
        ax.set_xlabel("incisor-to-glottis distance (cm)")
        ax.set_ylabel("density")
        ax.set_title(f"three sizes cover {cov:.2%} of adults", fontsize=9)
        ax2.plot(curve[:, 0], curve[:, 1], "o-")
        ax2.axhline(p.coverage_target, color="k", ls="--", lw=0.8)
        ax2.set_xlabel("population SD of ITG (cm)")
        ax2.set_ylabel("coverage of three +/-1.5 cm sizes")
        self.figures.append(save(fig, self.out_dir, "sizes.png",
                                 "Fig. 5.2 analogue: the ITG distribution of the population "
                                 "prior with three +/-1.5 cm sizes, and coverage as the spread "
                                 "grows"))

    # ----------------------------------------------------------- window
    def window(self):
        """Branch offsets swept in trucorp_normal with no placement scatter."""
        p = self.p
        man = load_mannequins()["trucorp_normal"]
        steady = dc.replace(self.expert, depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0)
        lo, hi, step = p.window_sweep_cm
        offsets = np.arange(lo, hi + 1e-9, step)
        jobs = []
        for i, off in enumerate(offsets):
            d1 = dc.replace(self.devices.design1, sizes={"probe": man.anatomy.itg_cm + off})
            device = Device("design1", "probe", dc.replace(self.devices, design1=d1))
            for fidelity in ("drake", "fast"):
                jobs.append(dict(specimen=man, device=device, provider=steady,
                                 condition=self.clean, seed=_seed(self.seed, 1, i),
                                 fidelity=fidelity, labels=dict(offset=float(off),
                                                                fidelity=fidelity)))
        rows = process_map(attempt_job, jobs, "airway window", "attempt")
        drake = [r for r in rows if r["fidelity"] == "drake"]
        good = np.array([r["offset"] for r in drake if r["success"]])
        half = (good.max() - good.min() + step) / 2 if good.size else 0.0
        centre = (good.max() + good.min()) / 2 if good.size else float("nan")
        self.metric("branch_window_half_cm", float(half), "cm",
                    "design 1 intubates within +/- this of its size's ITG (trucorp_normal)",
                    f"half the span of successful offsets, swept in {step:g} cm steps "
                    f"(centre {centre:+.2f} cm from the size's ITG; the device's branch lead "
                    f"{self.devices.design1.branch_lead_cm:g} cm was set from this sweep)")
        self.window_rows = rows
        fig, axs = new_figure(1, 1, width=6.0, height=3.0)
        ax = axs[0][0]
        for fidelity, marker in (("drake", "o"), ("fast", "x")):
            sel = [r for r in rows if r["fidelity"] == fidelity]
            ax.plot([r["offset"] for r in sel], [MODES.index(r["failure_mode"]) for r in sel],
                    marker, label=fidelity)
        ax.set_yticks(range(len(MODES)), MODES, fontsize=7)
        ax.set_xlabel("size ITG minus the mannequin's ITG (cm)")
        ax.legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "window.png",
                                 "Design 1's depth window in trucorp_normal: outcome vs how far "
                                 "the size is from the mannequin's ITG (Drake and surrogate)"))

    # ----------------------------------------------------------- mannequins
    def mannequins(self):
        p = self.p
        sets = load_mannequins()
        jobs = []
        for m, name in enumerate(MANNEQUINS):
            man = sets[name]
            size = nearest_size(self.devices.design1.sizes, man.anatomy.itg_cm)
            device = make_device("design1", size, self.devices)
            for k in range(p.attempts_per_mannequin):
                jobs.append(dict(specimen=dc.replace(man, attempt=k), device=device,
                                 provider=self.expert, condition=self.clean,
                                 seed=_seed(self.seed, 2, m, k), fidelity="drake",
                                 labels=dict(group="mannequin", specimen=name, design="design1",
                                             size=size, attempt=k)))
        rows = process_map(attempt_job, jobs, "mannequin attempts", "attempt")
        self.rows += rows
        rates = []
        for name in MANNEQUINS:
            sel = [r for r in rows if r["specimen"] == name]
            rate = np.mean([r["success"] for r in sel])
            rates.append(rate)
            self.metric(f"mannequin_fps_{name}", float(rate), "",
                        f"first-pass success, {name} (design 1)",
                        f"{sum(r['success'] for r in sel)}/{len(sel)}, size "
                        f"{sel[0]['size']}, lubricant renewed every 5 attempts")
        self.metric("mannequin_fps_mean", float(np.mean(rates)), "",
                    "first-pass success over the five mannequins", "mean of the five rates")
        ok = [r for r in rows if r["success"]]
        times = np.array([r["time_to_intubate_s"] for r in ok])
        self.metric("median_time_s_mannequin", float(np.median(times)) if ok else float("nan"),
                    "s", "median time to intubate, mannequin successes",
                    "handling (provider file) + simulated eversion on the hand pump")
        self.metric("fastest_time_s_mannequin", float(times.min()) if ok else float("nan"), "s",
                    "fastest mannequin success", "")
        self.metric("successes_over_35kpa", int(sum(r["peak_pressure_kpa"] >= AT_LIMIT_KPA
                                                    for r in ok)), "",
                    "mannequin successes that needed the pump's full 35 kPa",
                    f"peak pressure of successes: median "
                    f"{np.median([r['peak_pressure_kpa'] for r in ok]) if ok else float('nan'):.1f}"
                    " kPa; the pump cannot exceed its limit, so this counts successes at it")
        fig, axs = new_figure(2, 1, width=5.0)
        ax = axs[0][0]
        x = np.arange(len(MANNEQUINS))
        ax.bar(x - 0.2, rates, 0.4, label="this package")
        ax.bar(x + 0.2, [PAPER_MANNEQUIN[n] / 20 for n in MANNEQUINS], 0.4, label="Table 5.1")
        ax.set_xticks(x, [n.replace("_", "\n") for n in MANNEQUINS], fontsize=7)
        ax.set_ylabel("first-pass success")
        ax.legend(fontsize=7)
        ax = axs[0][1]
        ax.hist(times, bins=15)
        ax.set_xlabel("time to intubate, successes (s)")
        self.figures.append(save(fig, self.out_dir, "mannequins.png",
                                 "Table 5.1 analogue: first-pass success per mannequin (design "
                                 "1) and the time to intubate"))

    # ----------------------------------------------------------- cadavers
    def cadavers(self):
        p = self.p
        cadavers = load_cadaver_set()
        priors = load_population()
        rng = np.random.default_rng(_seed(self.seed, 3))
        jobs = []
        index = 0
        for kind, count in p.specimens.items():
            for _ in range(count):
                specimen = sample_cadaver(rng, kind, cadavers, name=f"{kind}_{index:02d}",
                                          priors=priors)
                size = nearest_size(self.devices.design1.sizes,
                                    itg_estimate(specimen.anatomy, priors))
                for design in ("design1", "design2"):
                    device = make_device(design, size if design == "design1" else None,
                                         self.devices)
                    jobs.append(dict(specimen=specimen, device=device,
                                     provider=self.cadaver_provider, condition=self.clean,
                                     seed=_seed(self.seed, 4, index), fidelity="drake",
                                     labels=dict(group="cadaver", specimen=specimen.name,
                                                 kind=kind, design=design, size=device.size,
                                                 attempt=0, itg_cm=specimen.anatomy.itg_cm)))
                index += 1
        rows = process_map(attempt_job, jobs, "cadaver attempts", "attempt")
        self.rows += rows
        table = []
        for design in ("design1", "design2"):
            sel = [r for r in rows if r["design"] == design]
            rate = np.mean([r["success"] for r in sel])
            modes = {m: sum(r["failure_mode"] == m for r in sel) for m in MODES}
            self.metric(f"cadaver_fps_{design}", float(rate), "",
                        f"cadaver first-pass success, {design}",
                        f"{sum(r['success'] for r in sel)}/{len(sel)} over the specimen mix "
                        f"{p.specimens}; modes " + ", ".join(f"{k} {v}" for k, v in modes.items()
                                                            if v))
            for kind in p.specimens:
                part = [r for r in sel if r["kind"] == kind]
                if part:
                    table.append((design, kind, sum(r["success"] for r in part), len(part)))
            table.append((design, "modes", modes, len(sel)))
        ok2 = [r for r in rows if r["design"] == "design2" and r["success"]]
        self.metric("median_time_s_design2",
                    float(np.median([r["time_to_intubate_s"] for r in ok2])) if ok2 else
                    float("nan"), "s", "median time to intubate, design 2 cadaver successes",
                    "introducer + assembly handling (provider file) + sheath eversion")
        lines = ["| design | specimen type | successes | attempts |", "| --- | --- | --- | --- |"]
        for design, kind, ok, n in table:
            if kind != "modes":
                lines.append(f"| {design} | {kind} | {ok} | {n} |")
        lines.append("")
        lines.append("| design | " + " | ".join(MODES) + " |")
        lines.append("| --- |" + " --- |" * len(MODES))
        for design, kind, modes, _ in table:
            if kind == "modes":
                lines.append(f"| {design} | " + " | ".join(str(modes[m]) for m in MODES) + " |")
        self.sections.append(("Cadavers by specimen type and failure mode", "\n".join(lines)))
        fig, axs = new_figure(1, 1, width=6.4, height=3.4)
        ax = axs[0][0]
        x = np.arange(len(MODES))
        for j, design in enumerate(("design1", "design2")):
            counts = [sum(r["failure_mode"] == m for r in rows if r["design"] == design)
                      for m in MODES]
            ax.bar(x + (j - 0.5) * 0.4, counts, 0.4, label=design)
        ax.set_xticks(x, [m.replace("_", "\n") for m in MODES], fontsize=7)
        ax.set_ylabel("cadaver attempts")
        ax.legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "cadavers.png",
                                 "Cadaver first passes by outcome: the mannequin design (1) "
                                 "against the redesign (2), Table 5.2's specimen mix"))

    # ----------------------------------------------------------- surrogate
    def surrogate(self):
        fast_rows = [attempt_job(dict(job, fidelity="fast")) for job in self._jobs_again()]
        agree = np.mean([a["failure_mode"] == b["failure_mode"]
                         for a, b in zip(self.rows, fast_rows)])
        binary = np.mean([a["success"] == b["success"] for a, b in zip(self.rows, fast_rows)])
        self.metric("fast_vs_drake_agreement", float(agree), "",
                    "surrogate agrees with the Drake attempt on the outcome (failure mode)",
                    f"{len(fast_rows)} attempts (every mannequin and cadaver attempt of this "
                    f"run); on success vs failure alone: {binary:.3f}")
        matrix = np.zeros((len(MODES), len(MODES)), int)
        for a, b in zip(self.rows, fast_rows):
            matrix[MODES.index(a["failure_mode"]), MODES.index(b["failure_mode"])] += 1
        lines = ["| Drake \\ surrogate | " + " | ".join(MODES) + " |",
                 "| --- |" + " --- |" * len(MODES)]
        for i, m in enumerate(MODES):
            lines.append(f"| {m} | " + " | ".join(str(v) for v in matrix[i]) + " |")
        self.sections.append(("Surrogate vs Drake: confusion matrix", "\n".join(lines)))
        walls = [r["wall_s"] for r in self.rows]
        self.metric("attempt_wall_s_drake", float(np.median(walls)), "s",
                    "wall time of one Drake attempt (median)", "both stages, one core")
        job = self._jobs_again()[0]
        n = self.p.fast_bench_attempts
        t0 = time.perf_counter()
        for k in range(n):
            attempt_job(dict(job, fidelity="fast", seed=k))
        self.metric("attempts_per_s_fast", n / (time.perf_counter() - t0), "1/s",
                    "surrogate attempts per second, one core", f"{n} attempts")

    def _jobs_again(self) -> list[dict]:
        """The jobs behind ``self.rows``, rebuilt from their labels (same seeds)."""
        if not hasattr(self, "_jobs"):
            self._jobs = []
            sets = load_mannequins()
            cadavers = load_cadaver_set()
            priors = load_population()
            rng = np.random.default_rng(_seed(self.seed, 3))
            specimens = {}
            index = 0
            for kind, count in self.p.specimens.items():
                for _ in range(count):
                    s = sample_cadaver(rng, kind, cadavers, name=f"{kind}_{index:02d}",
                                       priors=priors)
                    specimens[s.name] = (s, index)
                    index += 1
            for row in self.rows:
                device = make_device(row["design"], row["size"] if row["design"] == "design1"
                                     else None, self.devices)
                if row["group"] == "mannequin":
                    m = MANNEQUINS.index(row["specimen"])
                    spec = dc.replace(sets[row["specimen"]], attempt=row["attempt"])
                    seed, who = _seed(self.seed, 2, m, row["attempt"]), self.expert
                else:
                    spec, index = specimens[row["specimen"]]
                    seed, who = _seed(self.seed, 4, index), self.cadaver_provider
                self._jobs.append(dict(specimen=spec, device=device, provider=who,
                                       condition=self.clean, seed=seed, fidelity="drake",
                                       labels={}))
        return self._jobs

    # ----------------------------------------------------------- pictures
    def _forced_failure(self, design: str, jobs: list[dict]):
        """A failure in Drake to show when the run had none: a cadaver with cords 50x stiffer."""
        job = next((j for j, r in zip(jobs, self.rows)
                    if r["design"] == design and r["group"] == "cadaver"), None)
        if job is None:
            return None, ""
        spec = job["specimen"]
        tissue = dc.replace(spec.tissue,
                            cord_stiffness_n_per_m=50 * spec.tissue.cord_stiffness_n_per_m)
        return dict(job, specimen=dc.replace(spec, tissue=tissue)), " (its cords made 50x stiffer)"

    def pictures(self):
        """Sagittal drawings and Meshcat replays of one success and one failure per design."""
        from pydrake.geometry import Meshcat

        jobs = self._jobs_again()
        links, panels = [], []
        for design in ("design1", "design2"):
            for want in (True, False):
                # one with a Drake stage to show (not a rigid-tool failure)
                found = [(j, r) for j, r in zip(jobs, self.rows) if r["design"] == design
                         and r["success"] == want and r["growth_time_s"] > 0]
                found.sort(key=lambda jr: jr[1]["group"] != "cadaver")
                pick = found[0][0] if found else None
                note = ""
                if pick is None and not want:
                    pick, note = self._forced_failure(design, jobs)
                if pick is None:
                    links.append(f"{design}: no {'success' if want else 'failure'} to show")
                    continue
                stages = []
                meshcat = Meshcat() if self.p.record else None
                outcome = run_attempt(pick["specimen"], pick["device"], pick["provider"],
                                      pick["condition"], pick["seed"], meshcat=meshcat,
                                      stages=stages)
                tag = f"{design}_{'success' if want else 'failure'}"
                if meshcat is not None:
                    (self.out_dir / f"{tag}.html").write_text(meshcat.StaticHtml())
                    links.append(f"{design}, {outcome.failure_mode} on "
                                 f"{pick['specimen'].name}{note}: [{tag}.html]({tag}.html)")
                if stages:
                    panels.append((stages[-1], f"{design}: {outcome.failure_mode} "
                                               f"({pick['specimen'].name})"))
                if stages and design == "design1" and want and "diagram" not in self.examples:
                    self.examples["diagram"] = write_diagram(stages[-1].diagram, self.out_dir,
                                                             "diagram")
        if panels:
            fig, axs = new_figure(len(panels), 1, width=4.0, height=4.6)
            for ax, (sim, title) in zip(axs[0], panels):
                draw_state(ax, sim.plant, sim.plant_context, title)
            self.figures.append(save(fig, self.out_dir, "attempts.png",
                                     "Final states (sagittal plane): growing body (gold), "
                                     "design 1's grown primary (brown), tissue proxy (red), "
                                     "walls (grey)"))
        text = "\n".join(f"- {line}" for line in links)
        text += f"\n- Drake diagram of a design-1 branch stage: {self.examples.get('diagram')}"
        self.sections.append(("Meshcat replays and the Drake diagram", text))


def _differences(state: _Run) -> str:
    m = state.metrics
    get = lambda k: m[k].value if k in m else float("nan")  # noqa: E731
    return "\n".join([
        f"- **Depth window.** Our design 1 intubates trucorp_normal within "
        f"+/-{get('branch_window_half_cm'):.2f} cm of its size's ITG; the dissertation found "
        "+/-1.5 cm on average over its mannequins. Our window is set by the proxy's inlet: "
        "the branch must leave below the epiglottis hinge and cross the hypopharynx above the "
        "arytenoid step, about one inlet length less the branch's width. The sizes are built "
        "on the paper's +/-1.5 cm, so a narrower measured window costs first-pass success "
        "wherever a subject falls between sizes.",
        "- **Mannequin rates** come from placement scatter (providers.yaml), the lubricant's "
        "friction rising between renewals and each mannequin's geometry against the size "
        "picked for it; the dissertation's 20/19/18/18/19 are single samples of 20 "
        "(chi-square across mannequins p = 0.65: no evidence that they differ). The mannequin "
        "geometry is ours (the device was designed for these mannequins), and nothing else "
        "can go wrong in the model (no user error, no device defects), so an expert's 0.3 cm "
        "scatter inside a +/-0.9 cm window gives near-perfect rates. With the 3.8 cm epiglottis "
        "we first gave trucorp_difficult2, the flap reached the oral axis and design 1 "
        "landed in front of it every time; its file now uses 3.3 cm.",
        "- **Cadavers, design 1.** The dissertation reports only an early 4/6 for the "
        "mannequin design in cadavers and says the design did not carry over. Our cadaver "
        "proxy (collapsed pharynx, floppy epiglottis, rigor) stalls the primary body at the "
        "oropharyngeal turn or folds the epiglottis over the inlet, so design 1 does much "
        "worse than 4/6; the numbers behind it (tongue preload and stiffness, epiglottis "
        "modulus and tilt, the locked-neck turn) are chosen, not measured (cadaver.yaml).",
        "- **Cadavers, design 2.** Table 5.2 prints 16/18 full bodies but its dated rows sum "
        "to 20/22, and only 20/22 gives the 27/31 total; we use 22 full bodies. Its "
        "'success' is broadened (small modifications allowed); ours is a strict first pass.",
        "- **Pressure.** The pump cannot exceed 35 kPa here, so 'successes over 35 kPa' counts "
        "successes that needed the whole pump; the paper had no gauge.",
        "- **Time** is handling (chosen in providers.yaml) plus simulated eversion on a hand "
        "pump of 40 cm3/s; the paper tracked only the fastest mannequin success (6 s) and a "
        "< 30 s average deployment for design 2.",
        "- **Surrogate.** Its branch window, corner shortening and re-entrant-corner rule are "
        "read off the Drake model (airway/params/fast.yaml), not the dissertation. Eq. 2.6 "
        "alone lets design 1 past the turn of a locked neck, where the Drake chain buckles "
        "at its proximal joints against a wall that leans into it; the rule (turn above 92 "
        "deg with the tongue collapsed) stands in for that. Where the two still differ is in "
        "the confusion matrix above: a few locked-neck cadavers in which the Drake body does "
        "pass the turn and then folds the epiglottis.",
        "- **Chain hand-over.** The Drake body grows in 1 cm segments; each full segment idles "
        "a step before the next moves, so growth on the pump runs about 20 % below Q / A and "
        "the pressure a few kPa above the closed form Y + C / A + v / phi.",
    ])


def run(params: Params, *, quick: bool, seed: int, out_dir: Path) -> StudyResult:
    """Computes every metric, figure and file of the study into ``out_dir``."""
    state = _Run(params, quick, seed, out_dir)
    for part in tqdm([state.sizes, state.window, state.mannequins, state.cadavers,
                      state.surrogate, state.pictures], desc=NAME, file=sys.stderr,
                     leave=False, disable=None):
        part()
    state.sections.append(("Where we differ from the dissertation, and why",
                           _differences(state)))
    return state.result(NAME, TITLE, quick, seed, params)
