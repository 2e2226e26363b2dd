"""Study ``airway-sweep``: success maps, odds ratios and setting-weighted success (Ch. 5)."""

import dataclasses as dc
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from airway import stats
from airway.sweep import load_results, parse_sweep, run_sweep
from studies.airway_sweep import figures
from studies.airway_sweep.params import Params, validate
from studies.airway_sweep.text import differences
from studies.framework import Study, register
from studies.timing import best_time

NAME = "airway-sweep"
ANCHORS = Path(__file__).parents[2] / "airway" / "params" / "anchors.yaml"
SLOW_S = 180.0  # the time-to-intubate mark of p_time_over_180s (its key names it)


def cache_root() -> Path:
    return Path(os.environ.get("SOFTROBOTS_CACHE", Path("results") / ".cache")) / "airway-sweeps"


@register(NAME)
class _Run(Study):
    TITLE = "Airway success-rate sweeps: device size, placement, tissue, setting (Ch. 5)"
    Params = Params
    PARTS = ("maps", "odds", "settings", "engine")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: fewer attempts per cell, setting, resume and speed-up check."""
        return dc.replace(params, attempts_per_cell=20, setting_attempts=100,
                          resume_attempts=400, speedup_attempts=4)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.anchors = yaml.safe_load(ANCHORS.read_text())
        self.fast_time = 0.0
        self.fast_count = 0

    def differences(self) -> str:
        return _differences(self)

    def sweep(self, name: str, base: dict, factors: dict, attempts: int, fidelity="fast",
              batch=200, workers=None):
        spec = parse_sweep(dict(name=name, fidelity=fidelity, attempts_per_cell=attempts,
                                batch_size=batch, seed=self.seed, base=base,
                                factors=factors), name)
        folder = cache_root() / f"{name}-{spec.definition_hash()}"
        t0 = time.perf_counter()
        table = run_sweep(spec, folder, self.p.scheduler, workers or self.p.workers)
        if fidelity == "fast":
            self.fast_time += time.perf_counter() - t0
            self.fast_count += len(table)
        return table

    # ----------------------------------------------------------- maps
    def maps(self):
        n = self.p.attempts_per_cell
        size = self.sweep("size_vs_itg", {"design": "design1", "specimen": "trucorp_normal"},
                          {"size": ["small", "medium", "large"],
                           "itg_cm": [float(x) for x in np.arange(8.0, 16.01, 1.0)]}, n)
        place = self.sweep("placement", {"design": "design2"},
                           {"placement_scale": [0.5, 1.0, 2.0, 3.0, 4.0],
                            "provider": ["expert", "novice"]}, n)
        place1 = self.sweep("placement_design1", {"design": "design1",
                                                  "specimen": "trucorp_normal"},
                            {"placement_scale": [0.5, 1.0, 2.0, 3.0, 4.0],
                             "provider": ["expert", "novice"]}, n)
        tissue = self.sweep("tissue", {"design": "design2"},
                            {"tongue_stiffness_scale": [0.5, 1.0, 2.0, 4.0],
                             "epiglottis_modulus_scale": [1.0, 10.0, 100.0, 1000.0]}, n)
        soiled = self.sweep("condition", {"design": "design2"},
                            {"condition": ["clean", "soiled"], "provider": ["expert", "novice"],
                             "friction_scale": [0.5, 1.0, 2.0]}, n)
        self.figures.append(figures.maps_figure(self.out_dir, size, place1, place, tissue,
                                                soiled))
        by_size = size.groupby("f_size")["success"].mean()
        self.metric("fps_design1_by_size_mannequin", {k: round(float(v), 3)
                                                      for k, v in by_size.items()}, "",
                    "design 1 first-pass success per size over ITG 8-16 cm (trucorp_normal)",
                    "each size succeeds only within its window of ITG")
        for label, frame in (("clean", soiled[soiled["f_condition"] == "clean"]),
                             ("soiled", soiled[soiled["f_condition"] == "soiled"])):
            self.metric(f"fps_design2_{label}", float(frame["success"].mean()), "",
                        f"design 2 first-pass success, {label} (all providers and frictions)",
                        f"{len(frame)} attempts")

    # ----------------------------------------------------------- odds ratios
    def odds(self):
        n = max(self.p.attempts_per_cell // 4, 10)
        table = self.sweep("subgroups", {"design": "design2"},
                           {"male": [True, False], "tall": [True, False],
                            "high_bmi": [True, False], "old": [True, False],
                            "condition": ["clean", "soiled"]}, n)
        frame = table.assign(male=table["f_male"].astype(int), tall=table["f_tall"].astype(int),
                             high_bmi=table["f_high_bmi"].astype(int),
                             old=table["f_old"].astype(int),
                             soiled=(table["f_condition"] == "soiled").astype(int),
                             y=table["success"].astype(int))
        fit = stats.logistic_odds_ratios(frame, "y", ["male", "tall", "high_bmi", "old",
                                                      "soiled"])
        lines = ["| factor | odds ratio | 95 % interval |", "| --- | --- | --- |"]
        for factor in ("male", "tall", "high_bmi", "old", "soiled"):
            ratio, lo, hi = fit[factor]
            lines.append(f"| {factor} | {ratio:.2f} | {lo:.2f}-{hi:.2f} |")
            self.metric(f"odds_ratio_{factor}", float(ratio), "",
                        f"odds ratio of design-2 first-pass success, {factor}",
                        f"{fit['method']}; 95 % interval {lo:.2f}-{hi:.2f}; "
                        f"{len(frame)} attempts over the 2^5 design")
        self.sections.append(("Odds ratios (design 2, cadavers, surrogate)",
                              f"Fit: {fit['method']}, {len(frame)} attempts.\n\n"
                              + "\n".join(lines)))

    # ----------------------------------------------------------- settings
    def settings(self):
        a = self.anchors
        target = stats.weighted_fps(a["weights"], a["target_first_pass"])
        self.metric("weighted_average_fps_target", target, "",
                    "eq. 5.1 with the dissertation's shares and first-pass rates",
                    "0.88 x 0.95 + 0.08 x 0.85 + 0.04 x 0.65")
        fps, times, bmis, lines = {}, [], [], []
        for setting, (who, where) in self.p.settings.items():
            frame = self.sweep(f"setting_{setting}", {"design": "design2", "provider": who,
                                                      "condition": where},
                               {"specimen_type": ["full_body"]}, self.p.setting_attempts)
            k, n = int(frame["success"].sum()), len(frame)
            fps[setting] = k / n
            lo, hi = stats.wilson(k, n)
            ok = frame[frame["success"]]
            times.append(ok["time_to_intubate_s"].to_numpy())
            bmis.append(ok["bmi"].to_numpy())
            lines.append(f"| {setting} | {who}, {where} | {k}/{n} = {k / n:.3f} "
                         f"({lo:.3f}-{hi:.3f}) | {a['target_first_pass'][setting]:.2f} |")
            self.metric(f"device_fps_{setting}", k / n, "",
                        f"design 2 first-pass success, {setting} ({who}, {where})",
                        f"Wilson 95 % {lo:.3f}-{hi:.3f}")
        weighted = stats.weighted_fps(a["weights"], fps)
        self.metric("device_weighted_fps", weighted, "",
                    "design 2, population-weighted first-pass success (eq. 5.1's shares)",
                    f"by setting {', '.join(f'{k} {v:.3f}' for k, v in fps.items())}")
        t = np.concatenate(times)
        b = np.concatenate(bmis)
        self.metric("p_time_over_180s", stats.exceedance(t, SLOW_S), "",
                    f"successes slower than {SLOW_S:g} s", f"{t.size} successes over the settings")
        self.metric("p_time_over_safe_apnoea", stats.exceedance(t, stats.safe_apnoea_s(b)), "",
                    "successes slower than the BMI-dependent safe apnoea time",
                    "Berthoud 1991: 595 s (BMI 25) to 196 s (BMI 45)")
        trad = a["traditional"]
        lines = ["| setting | stands for | device FPS (Wilson 95 %) | eq. 5.1 rate |",
                 "| --- | --- | --- | --- |"] + lines
        lines += ["", "Traditional intubation anchors:", ""] + [
            f"- {k}: {v['value']:.3f} ({v['source']})" for k, v in trad.items()]
        self.sections.append(("Settings: the device against eq. 5.1 and traditional "
                              "intubation", "\n".join(lines)))
        self.figures.append(figures.times_figure(self.out_dir, t, SLOW_S))

    # ----------------------------------------------------------- engine checks
    def engine(self):
        p = self.p
        spec = dict(name="resume_check", fidelity="fast", attempts_per_cell=p.resume_attempts // 4,
                    batch_size=20, seed=self.seed, base={"design": "design2"},
                    factors={"provider": ["expert", "novice"], "condition": ["clean", "soiled"]})
        # Scratch sweeps: a temporary folder, not the study's output (a folder there
        # could not replace the previous run's on publishing).
        self._scratch = tempfile.TemporaryDirectory(prefix="airway-engine-")
        work = Path(self._scratch.name)
        path = work / "sweep.yaml"
        path.write_text(yaml.safe_dump(spec))
        killed = work / "killed"
        proc = subprocess.Popen([sys.executable, "-m", "airway.sweep", str(path), "--out",
                                 str(killed), "--workers", "1"], start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 300
        shards = killed / "shards"
        while time.time() < deadline and proc.poll() is None and (
                not shards.exists() or len(list(shards.glob("part-*"))) < 3):
            time.sleep(0.05)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        before = len(load_results(killed))
        sweep = parse_sweep(spec)
        resumed = run_sweep(sweep, killed, workers=1, progress=False)
        whole = run_sweep(sweep, work / "whole", workers=1, progress=False)
        two = run_sweep(sweep, work / "two", workers=2, progress=False)
        expected = set(whole["id"])
        import pandas as pd

        raw = pd.concat([pd.read_parquet(s) for s in shards.glob("part-*.parquet")])
        drop = ["wall_s"]
        self.metric("resume_lost_attempts", len(expected - set(resumed["id"])), "",
                    "attempts lost by a SIGKILL part way and a resume",
                    f"killed after {before} of {len(expected)} attempts were on disk")
        self.metric("resume_duplicate_attempts", int(raw["id"].duplicated().sum()), "",
                    "attempts stored twice after the kill and the resume", "")
        self.metric("resume_table_identical", bool(
            resumed.drop(columns=drop).equals(whole.drop(columns=drop))), "",
                    "resumed table equals the uninterrupted one", "")
        self.metric("worker_count_invariant", bool(
            two.drop(columns=drop).equals(whole.drop(columns=drop))), "",
                    "one and two workers give the same table", f"{len(whole)} attempts")
        base = {"design": "design2"}
        timings = {}
        for workers in (1, 2):
            spec = parse_sweep(dict(name=f"speed_{workers}", fidelity="drake",
                                    attempts_per_cell=p.speedup_attempts, batch_size=1,
                                    seed=self.seed, base=base, factors={"provider": ["expert"]}))
            timings[workers] = best_time(lambda spec=spec, n=workers: run_sweep(
                spec, work / f"speed_{n}", workers=n, progress=False))
        self.metric("dask_speedup_2_workers", timings[1] / timings[2], "",
                    "Drake-attempt sweep: wall time on 1 worker / on 2",
                    f"{p.speedup_attempts} Drake attempts, batches of 1; {timings[1]:.1f} s vs "
                    f"{timings[2]:.1f} s, cluster start included; {os.cpu_count()} cores")
        self._scratch.cleanup()
        self.metric("attempts_per_s_fast_sweep", self.fast_count / max(self.fast_time, 1e-9),
                    "1/s", "surrogate attempts per second through the Dask sweeps",
                    f"{self.fast_count} attempts, cluster start and Parquet writes included")


def _differences(state: _Run) -> str:
    return differences({key: m.value for key, m in state.metrics.items()}, state.p)
