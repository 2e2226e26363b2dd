"""Study ``airway-trial``: the protocol of Sec. 5.2.6 emulated and replicated.

Sixteen cadavers, one per cell of the full 2^4 design of Table 5.3 (male,
tall > 5'7", BMI > 30, age > 50), eight clean and eight soiled (300 cc of
vomit simulant and a C-collar); four anesthesiologists and four paramedics in
four doctor-medic groups; each group takes four cadavers (two clean, two
soiled) and each of its providers intubates each of them with traditional
tools first, then with the device (design 2). 32 + 32 attempts.

The device's attempts are the closed-form surrogate of the Drake attempt
(airway/fast.py) on the cadaver as the earlier attempts left it (tissue
drains). The traditional arm is not simulated: its first-pass success by
provider and airway, and its time, are literature anchors
(airway/params/anchors.yaml).
"""

import dataclasses as dc
import sys
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from airway import stats
from airway.anatomy import load_population, sample_conditioned
from airway.attempt import load_providers
from airway.device import load_devices, make_device
from airway.fast import fast_attempt, load_fast_params
from airway.tissue import load_cadaver_set, sample_cadaver
from studies.airway_trial import figures
from studies.airway_trial.params import Params, validate
from studies.airway_trial.text import differences
from studies.framework import Study, register

NAME = "airway-trial"
ANCHORS = Path(__file__).parents[2] / "airway" / "params" / "anchors.yaml"
CLASSES = [(m, t, b, o) for m in (True, False) for t in (True, False) for b in (True, False)
           for o in (True, False)]  # Table 5.3: the full 2^4 design


class Trial:
    """Everything one emulated trial needs, loaded once."""

    def __init__(self, p: Params):
        self.p = p
        self.anchors = yaml.safe_load(ANCHORS.read_text())
        self.people = load_providers()
        self.device = make_device("design2", None, load_devices())
        self.cadavers = load_cadaver_set()
        self.priors = load_population()
        self.fast = load_fast_params()

    def run(self, seed_seq: np.random.SeedSequence, copies: int = 1) -> list[dict]:
        """One trial (``copies`` times the design): a row per provider-cadaver pair."""
        rng = np.random.default_rng(seed_seq)
        rows = []
        for copy in range(copies):
            specimens = []
            for k, (male, tall, high_bmi, old) in enumerate(CLASSES):
                anatomy = sample_conditioned(rng, self.priors, male=male, tall=tall,
                                             high_bmi=high_bmi, old=old)
                specimens.append(dict(
                    specimen=sample_cadaver(rng, "full_body", self.cadavers, anatomy=anatomy,
                                            name=f"cadaver_{copy}_{k:02d}"),
                    male=male, tall=tall, high_bmi=high_bmi, old=old))
            order = rng.permutation(16)
            clean, soiled = order[:8], order[8:]
            for group in range(4):
                mine = [(i, "clean") for i in clean[2 * group:2 * group + 2]] + \
                       [(i, "soiled") for i in soiled[2 * group:2 * group + 2]]
                rng.shuffle(mine)
                for i, where in mine:
                    rows += self._cadaver(rng, specimens[i], where, group + 4 * copy)
        return rows

    def _cadaver(self, rng, entry: dict, where: str, group: int) -> list[dict]:
        """Both providers of a group on one cadaver: traditional first, then the device."""
        spec = entry["specimen"]
        attempts = 0
        trad = {}
        for who in rng.permutation(["expert", "novice"]):
            p = self.anchors["trial_traditional"][who][where]
            tries = rng.random(self.p.max_attempts) < p
            t = self.anchors["trial_traditional_time_s"][who]
            first = int(np.argmax(tries)) if tries.any() else self.p.max_attempts - 1
            time_s = float(np.sum(t["median"] * np.exp(t["log_sd"]
                                                       * rng.standard_normal(first + 1))))
            trad[who] = dict(fps=bool(tries[0]), overall=bool(tries.any()), time=time_s)
            attempts += first + 1
        out = []
        for who in rng.permutation(["expert", "novice"]):
            outcomes = []
            for _ in range(self.p.max_attempts):
                seed = np.random.SeedSequence(int(rng.integers(2**63)))
                o = fast_attempt(dc.replace(spec, attempt=attempts), self.device,
                                 self.people.providers[who], self.people.conditions[where],
                                 seed, self.fast)
                attempts += 1
                outcomes.append(o)
                if o.success:
                    break
            out.append(dict(group=group, cadaver=spec.name, provider=who, condition=where,
                            male=entry["male"], tall=entry["tall"],
                            high_bmi=entry["high_bmi"], old=entry["old"],
                            device_fps=outcomes[0].success,
                            device_overall=any(o.success for o in outcomes),
                            device_time=float(sum(o.time_to_intubate_s for o in outcomes)),
                            trad_fps=trad[who]["fps"], trad_overall=trad[who]["overall"],
                            trad_time=trad[who]["time"]))
        return out


def summarize(rows: list[dict], alpha: float) -> dict:
    d = np.array([r["device_fps"] for r in rows])
    t = np.array([r["trad_fps"] for r in rows])
    expert = np.array([r["provider"] == "expert" for r in rows])
    p = stats.mcnemar_p(d, t)
    return dict(device_fps=d.mean(), trad_fps=t.mean(), p=p,
                shows_value=bool(p < alpha and d.mean() > t.mean()),
                gap_device=d[expert].mean() - d[~expert].mean(),
                gap_trad=t[expert].mean() - t[~expert].mean(), n=len(rows))


@register(NAME)
class _Run(Study):
    TITLE = "The head-to-head cadaver trial of Sec. 5.2.6, emulated and replicated (Ch. 5)"
    Params = Params
    PARTS = ("headline", "power")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: fewer replicated trials and trial sizes."""
        return dc.replace(params, replicates=20, scale_factors=[1, 4], scale_replicates=10)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.trial = Trial(self.p)

    def differences(self) -> str:
        return _differences(self)

    def headline(self):
        rows = self.trial.run(np.random.SeedSequence(self.seed, spawn_key=(0,)))
        lines = ["| arm | provider | first pass | overall | median time (s) |",
                 "| --- | --- | --- | --- | --- |"]
        for arm in ("trad", "device"):
            for who in ("expert", "novice"):
                sel = [r for r in rows if r["provider"] == who]
                lines.append(f"| {'traditional' if arm == 'trad' else 'device (design 2)'} | "
                             f"{who} | {sum(r[f'{arm}_fps'] for r in sel)}/{len(sel)} | "
                             f"{sum(r[f'{arm}_overall'] for r in sel)}/{len(sel)} | "
                             f"{np.median([r[f'{arm}_time'] for r in sel]):.0f} |")
        self.sections.append(("One emulated trial (32 + 32 attempts)", "\n".join(lines)))
        s = summarize(rows, self.p.alpha)
        self.metric("trial_device_fps", float(s["device_fps"]), "", "device first-pass "
                    "success, one emulated trial", f"McNemar exact p = {s['p']:.3f}")
        self.metric("trial_traditional_fps", float(s["trad_fps"]), "",
                    "traditional first-pass success, one emulated trial",
                    "anchors by provider and airway (anchors.yaml)")

    def power(self):
        p = self.p
        runs = [summarize(self.trial.run(np.random.SeedSequence(self.seed, spawn_key=(1, r))),
                          p.alpha) for r in tqdm(range(p.replicates), desc="trials",
                                                 file=sys.stderr, leave=False, disable=None)]
        power = np.mean([r["shows_value"] for r in runs])
        self.metric("trial_power_32v32", float(power), "",
                    "power of the 32 + 32 trial to show the device better (McNemar, paired)",
                    f"{p.replicates} emulated trials, alpha {p.alpha}")
        gap_t = 100 * np.mean([r["gap_trad"] for r in runs])
        gap_d = 100 * np.mean([r["gap_device"] for r in runs])
        self.metric("provider_gap_traditional_pp", float(gap_t), "pp",
                    "anesthesiologist minus paramedic first-pass success, traditional", "")
        self.metric("provider_gap_device_pp", float(gap_d), "pp",
                    "anesthesiologist minus paramedic first-pass success, device",
                    "the expected value proposition: a gap that closes")
        dev = np.mean([r["device_fps"] for r in runs])
        trad = np.mean([r["trad_fps"] for r in runs])
        self.metric("trial_power_independent_32v32",
                    stats.power_two_proportions(dev, trad, 32, p.alpha), "",
                    "the same, for independent proportions at the mean rates (statsmodels)",
                    f"device {dev:.3f} vs traditional {trad:.3f}")
        curve = []
        for k in p.scale_factors:
            sub = [summarize(self.trial.run(np.random.SeedSequence(self.seed,
                                                                   spawn_key=(2, k, r)), k),
                             p.alpha)["shows_value"] for r in range(p.scale_replicates)]
            curve.append((32 * k, float(np.mean(sub))))
        curve = np.array(curve)
        above = curve[curve[:, 1] >= 0.8]
        needed = float(above[0, 0]) if above.size else float("nan")
        self.metric("trial_attempts_for_80pct_power", needed, "attempts per arm",
                    "smallest emulated trial with power >= 0.8",
                    f"sizes {curve[:, 0].astype(int).tolist()}, power "
                    f"{np.round(curve[:, 1], 2).tolist()}; independent-proportions "
                    f"formula: {stats.n_for_power(dev, trad, 0.8, p.alpha):.0f}")
        self.figures.append(figures.trial_figure(self.out_dir, curve,
                                                 [r["gap_trad"] * 100 for r in runs],
                                                 [r["gap_device"] * 100 for r in runs]))


def _differences(state: _Run) -> str:
    return differences({key: m.value for key, m in state.metrics.items()}, state.p)
