"""The head-to-head cadaver trial of Sec. 5.2.6, emulated and replicated.

Sixteen cadavers, one per cell of the full 2^4 design of Table 5.3 (male,
tall > 5'7", BMI > 30, age > 50), eight clean and eight soiled (300 cc of
vomit simulant and a C-collar); four anesthesiologists and four paramedics in
four doctor-medic groups; each group takes four cadavers (two clean, two
soiled) and each of its providers intubates each of them with traditional
tools first, then with the device (design 2). 32 + 32 attempts.

The device's attempts are the closed-form surrogate of the Drake attempt
(``airway.fast``) on the cadaver as the earlier attempts left it (tissue
drains). The traditional arm is not simulated: its first-pass success by
provider and airway, and its time, are literature anchors
(``airway/params/anchors.yaml``).
"""

import dataclasses as dc
import sys

import numpy as np
from tqdm import tqdm

from airway import stats
from airway.anatomy import load_population, sample_conditioned
from airway.attempt import load_providers
from airway.device import load_devices, make_device
from airway.fast import fast_attempt, load_fast_params
from airway.tissue import load_cadaver_set, sample_cadaver

# Table 5.3: the full 2^4 design of (male, tall, high_bmi, old).
CLASSES = [(m, t, b, o) for m in (True, False) for t in (True, False) for b in (True, False)
           for o in (True, False)]
ATTEMPTS_PER_ARM = 32  # one trial: 16 cadavers x 2 providers per arm


class HeadToHeadTrial:
    """Everything one emulated trial needs, loaded once.

    Args:
        max_attempts: attempts a provider is allowed for overall success (>= 1).
        anchors: the literature anchors (``stats.load_anchors()`` when None).
    """

    def __init__(self, max_attempts: int = 3, anchors: dict | None = None):
        if int(max_attempts) != max_attempts or max_attempts < 1:
            raise ValueError(f"max_attempts must be an integer >= 1, got {max_attempts!r}")
        self.max_attempts = int(max_attempts)
        self.anchors = stats.load_anchors() if anchors is None else anchors
        self.people = load_providers()
        self.device = make_device("design2", None, load_devices())
        self.cadavers = load_cadaver_set()
        self.priors = load_population()
        self.fast = load_fast_params()

    def run(self, seed_seq: np.random.SeedSequence, copies: int = 1) -> list[dict]:
        """One trial (``copies`` times the design): a row per provider-cadaver pair.

        Each row holds group, cadaver, provider (expert or novice), condition,
        the four subgroup flags, and per arm (``device_``/``trad_``) ``fps``
        (first pass), ``overall`` (within ``max_attempts``) and ``time`` (s,
        summed over the attempts).
        """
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

    def _traditional(self, rng, who: str, where: str) -> tuple[dict, int]:
        """One provider's traditional attempts from the anchors, and how many were made."""
        tries = rng.random(self.max_attempts) < self.anchors["trial_traditional"][who][where]
        t = self.anchors["trial_traditional_time_s"][who]
        first = int(np.argmax(tries)) if tries.any() else self.max_attempts - 1
        time_s = float(np.sum(t["median"] * np.exp(t["log_sd"] * rng.standard_normal(first + 1))))
        return dict(fps=bool(tries[0]), overall=bool(tries.any()), time=time_s), first + 1

    def _cadaver(self, rng, entry: dict, where: str, group: int) -> list[dict]:
        """Both providers of a group on one cadaver: traditional first, then the device."""
        spec = entry["specimen"]
        attempts = 0
        trad = {}
        for who in rng.permutation(["expert", "novice"]):
            trad[who], made = self._traditional(rng, who, where)
            attempts += made
        out = []
        for who in rng.permutation(["expert", "novice"]):
            outcomes = []
            for _ in range(self.max_attempts):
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


@dc.dataclass
class TrialSummary:
    """What one emulated trial shows.

    Attributes:
        device_fps: device first-pass success.
        trad_fps: traditional first-pass success.
        p: exact McNemar p of the paired first passes.
        shows_value: p < alpha with the device ahead.
        gap_device: expert minus novice first-pass success, device (fraction).
        gap_trad: the same, traditional.
        n: provider-cadaver pairs (attempts per arm).
    """

    device_fps: float
    trad_fps: float
    p: float
    shows_value: bool
    gap_device: float
    gap_trad: float
    n: int


def summarize(rows: list[dict], alpha: float) -> TrialSummary:
    """The ``TrialSummary`` of one trial's rows at significance level ``alpha``."""
    d = np.array([r["device_fps"] for r in rows])
    t = np.array([r["trad_fps"] for r in rows])
    expert = np.array([r["provider"] == "expert" for r in rows])
    p = stats.mcnemar_p(d, t)
    return TrialSummary(device_fps=d.mean(), trad_fps=t.mean(), p=p,
                        shows_value=bool(p < alpha and d.mean() > t.mean()),
                        gap_device=d[expert].mean() - d[~expert].mean(),
                        gap_trad=t[expert].mean() - t[~expert].mean(), n=len(rows))


@dc.dataclass
class ArmTally:
    """One arm's results for one kind of provider in a trial.

    Attributes:
        arm: ``"trad"`` or ``"device"``.
        provider: ``"expert"`` or ``"novice"``.
        first_pass: first-pass successes.
        overall: successes within the allowed attempts.
        attempts: provider-cadaver pairs.
        median_time_s: median time over the pairs (s).
    """

    arm: str
    provider: str
    first_pass: int
    overall: int
    attempts: int
    median_time_s: float


def arm_tallies(rows: list[dict]) -> list[ArmTally]:
    """Traditional then device, expert then novice: the ``ArmTally`` of each."""
    out = []
    for arm in ("trad", "device"):
        for who in ("expert", "novice"):
            sel = [r for r in rows if r["provider"] == who]
            out.append(ArmTally(arm, who, sum(r[f"{arm}_fps"] for r in sel),
                                sum(r[f"{arm}_overall"] for r in sel), len(sel),
                                float(np.median([r[f"{arm}_time"] for r in sel]))))
    return out


def replicate(trial: HeadToHeadTrial, seed: int, key: tuple, replicates: int, alpha: float,
              copies: int = 1, progress: bool = False) -> list[TrialSummary]:
    """``replicates`` independent trials of ``copies`` times the design, summarized.

    Replicate ``r`` draws from ``SeedSequence(seed, spawn_key=key + (r,))``.
    """
    bar = tqdm(range(replicates), desc="trials", file=sys.stderr, leave=False,
               disable=None if progress else True)
    return [summarize(trial.run(np.random.SeedSequence(seed, spawn_key=tuple(key) + (r,)),
                                copies), alpha) for r in bar]


@dc.dataclass
class PowerSummary:
    """Replicated trials pooled.

    Attributes:
        power: share of trials that show the device better.
        device_fps: mean device first-pass success.
        trad_fps: mean traditional first-pass success.
        gap_device_pp: mean expert minus novice first-pass success, device (percentage points).
        gap_trad_pp: the same, traditional (percentage points).
        replicates: trials pooled.
    """

    power: float
    device_fps: float
    trad_fps: float
    gap_device_pp: float
    gap_trad_pp: float
    replicates: int


def pool(runs: list[TrialSummary]) -> PowerSummary:
    """The ``PowerSummary`` of replicated trials (at least one)."""
    if not runs:
        raise ValueError("runs must hold at least one trial, got none")
    return PowerSummary(power=float(np.mean([r.shows_value for r in runs])),
                        device_fps=float(np.mean([r.device_fps for r in runs])),
                        trad_fps=float(np.mean([r.trad_fps for r in runs])),
                        gap_device_pp=float(100 * np.mean([r.gap_device for r in runs])),
                        gap_trad_pp=float(100 * np.mean([r.gap_trad for r in runs])),
                        replicates=len(runs))


def power_curve(trial: HeadToHeadTrial, seed: int, scale_factors, replicates: int,
                alpha: float) -> np.ndarray:
    """Power of the paired test against trial size.

    Args:
        scale_factors: trial sizes in copies of the 16-cadaver design.
        replicates: trials per size (size ``k`` seeds at ``key=(2, k)``).

    Returns:
        An (n, 2) array: attempts per arm and the share of trials showing value.
    """
    return np.array([(ATTEMPTS_PER_ARM * k,
                      float(np.mean([s.shows_value for s in
                                     replicate(trial, seed, (2, k), replicates, alpha, k)])))
                     for k in scale_factors])


def attempts_for_power(curve: np.ndarray, power: float = 0.8) -> float:
    """The smallest size (attempts per arm) of a ``power_curve`` reaching ``power``; NaN if none."""
    above = curve[curve[:, 1] >= power]
    return float(above[0, 0]) if above.size else float("nan")
