"""Study ``airway-attempt``: sizes, mannequin and cadaver first passes (Sec. 5.2.2-5.2.4)."""

import dataclasses as dc
from pathlib import Path

import numpy as np

from airway.anatomy import itg_estimate, load_population, sample_itg
from airway.attempt import OUTCOMES, condition, provider, run_attempt
from airway.device import Device, load_devices, make_device
from airway.fast import fast_attempt
from airway.sizing import coverage, nearest_size, tile_centers
from airway.tissue import load_cadaver_set, load_mannequins, sample_cadaver
from plants.common.parallel import process_map
from studies.airway_attempt import figures
from studies.airway_attempt.params import Params, validate
from studies.airway_attempt.text import differences
from studies.framework import Study, register
from studies.plotting import write_diagram
from studies.timing import best_time

NAME = "airway-attempt"
MANNEQUINS = ("trucorp_normal", "trucorp_difficult1", "trucorp_difficult2", "laerdal_normal",
              "laerdal_difficult")
PAPER_MANNEQUIN = {"trucorp_normal": 20, "trucorp_difficult1": 19, "trucorp_difficult2": 18,
                   "laerdal_normal": 18, "laerdal_difficult": 19}
AT_LIMIT_KPA = 34.8


def attempt_job(job: dict) -> dict:
    """One attempt from plain data (for worker processes): the outcome and the job's labels."""
    fn = run_attempt if job["fidelity"] == "drake" else fast_attempt
    outcome = fn(job["specimen"], job["device"], job["provider"], job["condition"], job["seed"])
    return dict(job["labels"], **outcome.row())


def _seed(seed: int, *key: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(seed, spawn_key=tuple(key))


@register(NAME)
class _Run(Study):
    TITLE = ("Intubation attempts in a deformable-proxy airway: sizes, mannequins, cadavers "
             "(Ch. 5)")
    Params = Params
    PARTS = ("sizes", "window", "mannequins", "cadavers", "surrogate", "pictures")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: three attempts per mannequin, five cadavers, fewer draws."""
        return dc.replace(params, attempts_per_mannequin=3,
                          specimens={"full_body": 3, "bust": 1, "head": 1}, itg_draws=20000,
                          window_sweep_cm=[-2.0, 1.5, 0.5], fast_bench_attempts=500)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.devices = load_devices()
        self.expert = provider(self.p.mannequin_provider)
        self.cadaver_provider = provider(self.p.cadaver_provider)
        self.clean = condition("clean")
        self.rows: list[dict] = []
        self.jobs: list[dict] = []  # the Drake attempt behind each of ``rows``

    def differences(self) -> str:
        return _differences(self)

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
        self.figures.append(figures.sizes_figure(self.out_dir, itg, centers, p.window_half_cm,
                                                 cov, curve, p.coverage_target))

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
        self.figures.append(figures.window_figure(self.out_dir, rows))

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
        self.jobs += jobs
        rates = {}
        for name in MANNEQUINS:
            sel = [r for r in rows if r["specimen"] == name]
            rate = np.mean([r["success"] for r in sel])
            rates[name] = rate
            self.metric(f"mannequin_fps_{name}", float(rate), "",
                        f"first-pass success, {name} (design 1)",
                        f"{sum(r['success'] for r in sel)}/{len(sel)}, size "
                        f"{sel[0]['size']}, lubricant renewed every 5 attempts")
        self.metric("mannequin_fps_mean", float(np.mean(list(rates.values()))), "",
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
        self.figures.append(figures.mannequins_figure(
            self.out_dir, rates, {n: k / 20 for n, k in PAPER_MANNEQUIN.items()}, times))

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
        self.jobs += jobs
        table = []
        for design in ("design1", "design2"):
            sel = [r for r in rows if r["design"] == design]
            rate = np.mean([r["success"] for r in sel])
            modes = {m: sum(r["failure_mode"] == m for r in sel) for m in OUTCOMES}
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
        lines.append("| design | " + " | ".join(OUTCOMES) + " |")
        lines.append("| --- |" + " --- |" * len(OUTCOMES))
        for design, kind, modes, _ in table:
            if kind == "modes":
                lines.append(f"| {design} | " + " | ".join(str(modes[m]) for m in OUTCOMES)
                             + " |")
        self.sections.append(("Cadavers by specimen type and failure mode", "\n".join(lines)))
        self.figures.append(figures.cadavers_figure(self.out_dir, rows))

    # ----------------------------------------------------------- surrogate
    def surrogate(self):
        fast_rows = [attempt_job(dict(job, fidelity="fast")) for job in self.jobs]
        agree = np.mean([a["failure_mode"] == b["failure_mode"]
                         for a, b in zip(self.rows, fast_rows)])
        binary = np.mean([a["success"] == b["success"] for a, b in zip(self.rows, fast_rows)])
        self.metric("fast_vs_drake_agreement", float(agree), "",
                    "surrogate agrees with the Drake attempt on the outcome (failure mode)",
                    f"{len(fast_rows)} attempts (every mannequin and cadaver attempt of this "
                    f"run); on success vs failure alone: {binary:.3f}")
        matrix = np.zeros((len(OUTCOMES), len(OUTCOMES)), int)
        for a, b in zip(self.rows, fast_rows):
            matrix[OUTCOMES.index(a["failure_mode"]), OUTCOMES.index(b["failure_mode"])] += 1
        lines = ["| Drake \\ surrogate | " + " | ".join(OUTCOMES) + " |",
                 "| --- |" + " --- |" * len(OUTCOMES)]
        for i, m in enumerate(OUTCOMES):
            lines.append(f"| {m} | " + " | ".join(str(v) for v in matrix[i]) + " |")
        self.sections.append(("Surrogate vs Drake: confusion matrix", "\n".join(lines)))
        walls = [r["wall_s"] for r in self.rows]
        self.metric("attempt_wall_s_drake", float(np.median(walls)), "s",
                    "wall time of one Drake attempt (median)", "both stages, one core")
        job = self.jobs[0]
        n = self.p.fast_bench_attempts
        seconds = best_time(lambda: [attempt_job(dict(job, fidelity="fast", seed=k))
                                     for k in range(n)])
        self.metric("attempts_per_s_fast", n / seconds, "1/s",
                    "surrogate attempts per second, one core", f"{n} attempts")

    # ----------------------------------------------------------- pictures
    def _forced_failure(self, design: str):
        """A failure in Drake to show when the run had none: a cadaver with cords 50x stiffer."""
        job = next((j for j, r in zip(self.jobs, self.rows)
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

        links, panels, diagram = [], [], None
        for design in ("design1", "design2"):
            for want in (True, False):
                # one with a Drake stage to show (not a rigid-tool failure)
                found = [(j, r) for j, r in zip(self.jobs, self.rows) if r["design"] == design
                         and r["success"] == want and r["growth_time_s"] > 0]
                found.sort(key=lambda jr: jr[1]["group"] != "cadaver")
                pick = found[0][0] if found else None
                note = ""
                if pick is None and not want:
                    pick, note = self._forced_failure(design)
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
                if stages and design == "design1" and want and diagram is None:
                    diagram = write_diagram(stages[-1].diagram, self.out_dir, "diagram")
        if panels:
            self.figures.append(figures.attempts_figure(self.out_dir, panels))
        text = "\n".join(f"- {line}" for line in links)
        text += f"\n- Drake diagram of a design-1 branch stage: {diagram}"
        self.sections.append(("Meshcat replays and the Drake diagram", text))


def _differences(state: _Run) -> str:
    return differences({key: m.value for key, m in state.metrics.items()}, state.p)
