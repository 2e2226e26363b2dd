"""Batches of first-pass attempts and their tallies (Sec. 5.2.2-5.2.4).

An ``AttemptJob`` is one attempt as plain data (specimen, device, provider,
condition, seed, fidelity and the labels its row carries), so a batch can run
in worker processes (``plants.common.parallel.process_map(run_job, jobs)``).
The builders here make the batches of the dissertation's experiments: the
branch-window sweep of design 1, the five mannequins of Table 5.1 and the
cadaver mix of Table 5.2 with both designs. The tallies turn the rows back
into first-pass rates (with Wilson intervals), failure-mode counts, where the
failed tips ended against the epiglottis, and the surrogate-vs-Drake
confusion matrix. Rates count only attempts with a clinical outcome
(``airway.attempt.OUTCOMES``); a solver failure or a configuration that
cannot be placed (``airway.attempt.UNSCORED``) is counted apart.
"""

import dataclasses as dc
import functools

import numpy as np

from airway.anatomy import PopulationPriors, itg_estimate
from airway.attempt import (
    CATEGORIES,
    OUTCOMES,
    UNSCORED,
    Condition,
    Provider,
    not_attempted,
    run_attempt,
)
from airway.device import Device, DeviceSet, make_device
from airway.fast import FastParams, fast_attempt, load_fast_params
from airway.geometry import airway_geometry
from airway.sizing import nearest_size
from airway.stats import wilson
from airway.tissue import CadaverSet, Specimen, sample_cadaver
from plants.common.units import CM

FIDELITIES = ("drake", "fast")
DESIGNS = ("design1", "design2")
MANNEQUINS = ("trucorp_normal", "trucorp_difficult1", "trucorp_difficult2", "laerdal_normal",
              "laerdal_difficult")
# Successes out of 20 first passes per mannequin, Sec. 5.2.3.
PAPER_MANNEQUIN = {"trucorp_normal": 20, "trucorp_difficult1": 19, "trucorp_difficult2": 18,
                   "laerdal_normal": 18, "laerdal_difficult": 19}
# A peak at or above this (kPa) counts as the 35 kPa pump at its limit.
AT_LIMIT_KPA = 34.8


@dc.dataclass
class AttemptJob:
    """One attempt as plain data.

    Attributes:
        specimen: the airway attempted.
        device: the device and its size.
        provider: who places it.
        condition: clean or soiled airway.
        seed: seed of the attempt's placement draws (SeedSequence or int).
        fidelity: ``"drake"`` (``run_attempt``) or ``"fast"`` (the surrogate).
        labels: columns copied into the attempt's row (group, specimen, design...).
    """

    specimen: Specimen
    device: Device
    provider: Provider
    condition: Condition
    seed: object
    fidelity: str = "drake"
    labels: dict = dc.field(default_factory=dict)

    def __post_init__(self):
        if self.fidelity not in FIDELITIES:
            raise ValueError(f"fidelity must be one of {FIDELITIES}, got {self.fidelity!r}")


@functools.lru_cache(maxsize=None)
def _fast_params() -> FastParams:
    # the surrogate's constants, read once per process
    return load_fast_params()


def run_job(job: AttemptJob, **drake_options) -> dict:
    """Runs one attempt: its labels and the ``Outcome`` fields in one row.

    A device that cannot be placed gives a ``not_attempted`` row without
    running (``airway.attempt.not_attempted``).

    Args:
        job: the attempt.
        **drake_options: passed to ``run_attempt`` (``meshcat``, ``stages``); Drake
            jobs only.
    """
    if drake_options and job.fidelity != "drake":
        raise ValueError(f"drake_options {sorted(drake_options)} need a drake job, got "
                         f"fidelity {job.fidelity!r}")
    outcome = not_attempted(job.device, job.specimen)
    if outcome is None and job.fidelity == "drake":
        outcome = run_attempt(job.specimen, job.device, job.provider, job.condition, job.seed,
                              **drake_options)
    elif outcome is None:
        outcome = fast_attempt(job.specimen, job.device, job.provider, job.condition, job.seed,
                               _fast_params())
    return dict(job.labels, **outcome.row())


def seed_for(seed: int, *key: int) -> np.random.SeedSequence:
    """The seed of one experiment's part: ``seed`` spawned at ``key``."""
    return np.random.SeedSequence(seed, spawn_key=tuple(key))


def window_jobs(mannequin: Specimen, devices: DeviceSet, who: Provider, where: Condition,
                offsets_cm, seed: int) -> list[AttemptJob]:
    """Design 1 with its size set ``offset`` cm from the mannequin's ITG, in Drake and surrogate.

    Args:
        mannequin: the specimen (its ``anatomy.itg_cm`` is the reference).
        devices: the device set whose design 1 is probed.
        who: the provider (usually with no placement scatter).
        where: the airway condition.
        offsets_cm: size minus ITG (cm), one Drake and one surrogate attempt each.
        seed: the run's seed (each offset ``i`` draws from ``seed_for(seed, 1, i)``).

    Returns:
        Jobs labelled group ("window"), specimen, design, ``offset`` (cm) and ``fidelity``.
    """
    jobs = []
    for i, off in enumerate(offsets_cm):
        d1 = dc.replace(devices.design1, sizes={"probe": mannequin.anatomy.itg_cm + off})
        device = Device("design1", "probe", dc.replace(devices, design1=d1))
        for fidelity in FIDELITIES:
            jobs.append(AttemptJob(mannequin, device, who, where, seed_for(seed, 1, i), fidelity,
                                   dict(group="window", specimen=mannequin.name,
                                        design="design1", offset=float(off),
                                        fidelity=fidelity)))
    return jobs


def window_half_width(rows: list[dict], step_cm: float) -> tuple[float, float]:
    """Half width and centre (cm) of the offsets where the Drake attempts succeeded.

    The half width is half the span of successful offsets plus one step (each
    offset stands for a ``step_cm`` wide bin); with no success it is 0 and the
    centre NaN.
    """
    good = np.array([r["offset"] for r in rows if r["fidelity"] == "drake" and r["success"]])
    if not good.size:
        return 0.0, float("nan")
    return float((good.max() - good.min() + step_cm) / 2), float((good.max() + good.min()) / 2)


def mannequin_jobs(mannequins: dict[str, Specimen], devices: DeviceSet, who: Provider,
                   where: Condition, attempts: int, seed: int,
                   names=MANNEQUINS) -> list[AttemptJob]:
    """``attempts`` Drake first passes of design 1 on each mannequin, sized to its ITG.

    Attempt ``k`` on mannequin ``m`` draws from ``seed_for(seed, 2, m, k)``; the
    specimen carries ``attempt=k`` (the lubricant's state). Rows are labelled
    group, specimen, design, size, attempt.
    """
    jobs = []
    for m, name in enumerate(names):
        man = mannequins[name]
        size = nearest_size(devices.design1.sizes, man.anatomy.itg_cm)
        device = make_device("design1", size, devices)
        for k in range(attempts):
            jobs.append(AttemptJob(dc.replace(man, attempt=k), device, who, where,
                                   seed_for(seed, 2, m, k), "drake",
                                   dict(group="mannequin", specimen=name, design="design1",
                                        size=size, attempt=k)))
    return jobs


def cadaver_jobs(cadavers: CadaverSet, priors: PopulationPriors, devices: DeviceSet,
                 who: Provider, where: Condition, specimens: dict[str, int],
                 seed: int, designs=DESIGNS, key: int = 3,
                 group: str = "cadaver") -> list[AttemptJob]:
    """One Drake first pass per design on cadavers drawn per specimen type.

    Design 1 takes the size nearest the ITG estimated from the demographics
    (a provider cannot measure it); design 2 has one size. Cadavers are drawn
    from ``seed_for(seed, key)`` in the order of ``specimens``; cadaver ``i``'s
    attempts draw from ``seed_for(seed, key + 1, i)``.

    Args:
        specimens: specimen type -> number of cadavers.
        designs: the designs tried on every cadaver.
        key: the draw's key (3: Table 5.2's draw; another key, another set).
        group: the rows' ``group`` label.

    Returns:
        One job per cadaver and design labelled group, specimen, kind, design,
        size, attempt and itg_cm (cm).
    """
    unknown = [d for d in designs if d not in DESIGNS]
    if unknown or not designs:
        raise ValueError(f"designs must be a non-empty subset of {DESIGNS}, got {designs!r}")
    rng = np.random.default_rng(seed_for(seed, key))
    jobs = []
    index = 0
    for kind, count in specimens.items():
        for _ in range(count):
            specimen = sample_cadaver(rng, kind, cadavers, name=f"{kind}_{index:02d}",
                                      priors=priors)
            size = nearest_size(devices.design1.sizes, itg_estimate(specimen.anatomy, priors))
            for design in designs:
                device = make_device(design, size if design == "design1" else None, devices)
                jobs.append(AttemptJob(specimen, device, who, where,
                                       seed_for(seed, key + 1, index), "drake",
                                       dict(group=group, specimen=specimen.name, kind=kind,
                                            design=design, size=device.size, attempt=0,
                                            itg_cm=specimen.anatomy.itg_cm)))
            index += 1
    return jobs


def scale_mix(mix: dict[str, int], total: int) -> dict[str, int]:
    """``mix``'s proportions scaled to ``total`` (largest remainders; the sum is ``total``)."""
    weight = sum(mix.values())
    if weight < 1 or total < 0 or int(total) != total:
        raise ValueError(f"scale_mix needs a mix with a positive sum and an integer total >= 0, "
                         f"got {mix!r} and {total!r}")
    exact = {k: total * v / weight for k, v in mix.items()}
    out = {k: int(np.floor(x)) for k, x in exact.items()}
    order = sorted(exact, key=lambda k: exact[k] - out[k], reverse=True)
    for k in order[: total - sum(out.values())]:
        out[k] += 1
    return out


def subsample_rates(rows: list[dict], mix: dict[str, int], draws: int,
                    rng: np.random.Generator) -> np.ndarray:
    """First-pass rates of ``draws`` subsets drawn (without replacement, per kind) in ``mix``.

    How much one experiment of ``sum(mix)`` specimens varies: each subset takes
    ``mix[kind]`` of the scored rows of each kind.
    """
    by_kind = {k: [r["success"] for r in rows if r["kind"] == k and check_category(r) in OUTCOMES]
               for k in mix}
    for kind, n in mix.items():
        if len(by_kind[kind]) < n:
            raise ValueError(f"subsample_rates: {len(by_kind[kind])} scored rows of {kind!r}, "
                             f"fewer than the {n} a subset takes")
    rates = np.empty(draws)
    for i in range(draws):
        picked = [x for k, n in mix.items()
                  for x in rng.choice(by_kind[k], size=n, replace=False)]
        rates[i] = np.mean(picked)
    return rates


@dc.dataclass
class Tally:
    """First passes of one group of rows.

    Attributes:
        successes: successful attempts.
        attempts: attempts placed and simulated to a clinical outcome (the
            rate's denominator).
        modes: clinical outcome (``airway.attempt.OUTCOMES``) -> count.
        solver_failed: attempts whose simulation failed.
        not_attempted: attempts whose device could not be placed.
    """

    successes: int
    attempts: int
    modes: dict[str, int]
    solver_failed: int = 0
    not_attempted: int = 0

    @property
    def total(self) -> int:
        """Every attempt of the group, scored or not."""
        return self.attempts + self.solver_failed + self.not_attempted

    @property
    def rate(self) -> float:
        """First-pass success over the scored attempts (NaN for none)."""
        return self.successes / self.attempts if self.attempts else float("nan")

    @property
    def solver_failed_fraction(self) -> float:
        """Share of all attempts whose simulation failed (NaN for none)."""
        return self.solver_failed / self.total if self.total else float("nan")

    @property
    def not_attempted_fraction(self) -> float:
        """Share of all attempts that could not be placed (NaN for none)."""
        return self.not_attempted / self.total if self.total else float("nan")

    def counts(self) -> str:
        """``k/n`` with the unscored attempts named, for a report note."""
        text = f"{self.successes}/{self.attempts}"
        left = [f"{n} {m}" for m, n in (("solver_failed", self.solver_failed),
                                         ("not_attempted", self.not_attempted)) if n]
        return text + (f" (not counted: {', '.join(left)})" if left else "")


def check_category(row: dict) -> str:
    """The row's outcome category, refusing one outside ``airway.attempt.CATEGORIES``."""
    mode = row["failure_mode"]
    if mode not in CATEGORIES:
        raise ValueError(f"failure_mode must be one of {CATEGORIES}, got {mode!r}")
    return mode


def tally(rows: list[dict], **where) -> Tally:
    """The ``Tally`` of the rows whose columns equal ``where`` (e.g. ``design="design2"``)."""
    sel = [r for r in rows if all(r.get(k) == v for k, v in where.items())]
    modes = [check_category(r) for r in sel]
    scored = [r for r, m in zip(sel, modes) if m in OUTCOMES]
    return Tally(sum(bool(r["success"]) for r in scored), len(scored),
                 {m: modes.count(m) for m in OUTCOMES}, modes.count("solver_failed"),
                 modes.count("not_attempted"))


@dc.dataclass
class Rate:
    """First-pass success of one group with its Wilson interval.

    Attributes:
        name: the group (e.g. a mannequin).
        successes: successful attempts.
        attempts: attempts.
        low, high: the 95 % Wilson score interval of ``successes / attempts``.
    """

    name: str
    successes: int
    attempts: int
    low: float
    high: float

    @property
    def rate(self) -> float:
        return self.successes / self.attempts


def rate_with_interval(name: str, successes: int, attempts: int) -> Rate:
    """``Rate`` of ``successes`` out of ``attempts`` (ValueError for no attempts)."""
    low, high = wilson(successes, attempts)
    rate = successes / attempts
    # statsmodels' bounds at 0/n and n/n miss 0 and 1 by a rounding error
    return Rate(name, int(successes), int(attempts), min(low, rate), max(high, rate))


def mannequin_rates(rows: list[dict], names=MANNEQUINS) -> list[Rate]:
    """Per mannequin, the ``Rate`` of its rows' tally (in the order of ``names``)."""
    out = []
    for name in names:
        t = tally(rows, specimen=name)
        out.append(rate_with_interval(name, t.successes, t.attempts))
    return out


def paper_mannequin_rates(names=MANNEQUINS) -> list[Rate]:
    """Table 5.1's 20 first passes per mannequin as ``Rate``s (``PAPER_MANNEQUIN``)."""
    return [rate_with_interval(n, PAPER_MANNEQUIN[n], 20) for n in names]


@dc.dataclass
class FailureState:
    """Where the failed attempts on one specimen ended, read off their final state.

    Attributes:
        attempts: the specimen's attempts.
        failures: failed attempts.
        modes: failure mode -> count (failures only).
        in_front: failures whose tip ended above the epiglottis hinge on the
            flap's lingual side (the face toward the tongue and vallecula; the
            upper face once the flap is folded down), at its final tilt.
        behind: failures whose tip ended above the hinge on the flap's
            laryngeal side.
        tip_above_hinge_cm: median height of the failed tips above the hinge
            (negative: below it), NaN without failures.
        tilt_deg: median final tilt of the epiglottis in those failures.
        branch_offset_cm: median depth of the branch point below the glottis
            (design 1, NaN when no branch was grown).
    """

    attempts: int
    failures: int
    modes: dict[str, int]
    in_front: int
    behind: int
    tip_above_hinge_cm: float
    tilt_deg: float
    branch_offset_cm: float


def failure_state(rows: list[dict], specimen: Specimen) -> FailureState:
    """The ``FailureState`` of ``specimen``'s failed Drake rows.

    The tip (``tip_depth_cm``, ``tip_anterior_cm``: pharynx coordinates) is
    placed against the epiglottis as the row's final tilt left it: the flap is
    the segment from the hinge toward its tip, and the sign of the cross
    product tells the lingual side from the laryngeal one.
    """
    g = airway_geometry(specimen.anatomy, specimen.tissue)
    mine = [r for r in rows if r.get("specimen") == specimen.name]
    failed = [r for r in mine if not r["success"]]
    modes: dict[str, int] = {}
    in_front = behind = 0
    above, tilts, branch = [], [], []
    for r in failed:
        modes[r["failure_mode"]] = modes.get(r["failure_mode"], 0) + 1
        a, b = r["tip_depth_cm"] * CM, r["tip_anterior_cm"] * CM
        tilt = np.deg2rad(r["epiglottis_tilt_deg"])
        tilts.append(r["epiglottis_tilt_deg"])
        branch.append(r.get("branch_offset_cm", np.nan))
        if not (np.isfinite(a) and np.isfinite(b)):
            continue
        above.append((g.a_hinge - a) / CM)
        if a < g.a_hinge:
            flap = g.epiglottis_tip(tilt) - np.array([g.a_hinge, g.b_hinge])
            tip = np.array([a - g.a_hinge, b - g.b_hinge])
            if flap[0] * tip[1] - flap[1] * tip[0] < 0:
                in_front += 1
            else:
                behind += 1

    def median(values):
        values = [v for v in values if np.isfinite(v)]
        return float(np.median(values)) if values else float("nan")

    return FailureState(len(mine), len(failed), modes, in_front, behind, median(above),
                        median(tilts), median(branch))


@dc.dataclass
class SuccessTimes:
    """Times and pressures of successful attempts.

    Attributes:
        times_s: time to intubate of each success (s).
        peak_pressure_kpa: peak pump pressure of each success (kPa).
    """

    times_s: np.ndarray
    peak_pressure_kpa: np.ndarray

    @property
    def median_s(self) -> float:
        """Median time to intubate (s), NaN without successes."""
        return float(np.median(self.times_s)) if self.times_s.size else float("nan")

    @property
    def at_pump_limit(self) -> int:
        """Successes whose peak pressure reached the pump's limit (``AT_LIMIT_KPA``)."""
        return int(np.sum(self.peak_pressure_kpa >= AT_LIMIT_KPA))


def success_times(rows: list[dict], **where) -> SuccessTimes:
    """``SuccessTimes`` of the successful rows whose columns equal ``where``."""
    ok = [r for r in rows if r["success"] and all(r.get(k) == v for k, v in where.items())]
    return SuccessTimes(np.array([r["time_to_intubate_s"] for r in ok], float),
                        np.array([r["peak_pressure_kpa"] for r in ok], float))


def with_fidelity(jobs: list[AttemptJob], fidelity: str, seed=None) -> list[AttemptJob]:
    """The same attempts at another fidelity (and, when given, another seed)."""
    return [dc.replace(j, fidelity=fidelity, seed=j.seed if seed is None else seed)
            for j in jobs]


@dc.dataclass
class Confusion:
    """Failure modes of the same attempts in Drake (rows) and in the surrogate (columns).

    Only attempts that both fidelities scored are compared: a Drake solver
    failure has no outcome to agree with, and a configuration that cannot
    be placed is refused by both alike.

    Attributes:
        matrix: counts, indexed like ``airway.attempt.OUTCOMES``.
        binary_agreement: share of attempts where both agree on success vs failure.
        left_out: attempt pairs not compared, by the unscored category of
            either side (``airway.attempt.UNSCORED``).
    """

    matrix: np.ndarray
    binary_agreement: float
    left_out: dict[str, int] = dc.field(default_factory=dict)

    @property
    def agreement(self) -> float:
        """Share of attempts with the same outcome (the diagonal)."""
        return float(np.trace(self.matrix) / self.matrix.sum())


def confusion(drake_rows: list[dict], fast_rows: list[dict]) -> Confusion:
    """The ``Confusion`` of two row lists of the same attempts, in the same order.

    Raises:
        ValueError: if the lists differ in length, are empty, or leave no
            attempt that both fidelities scored.
    """
    if len(drake_rows) != len(fast_rows) or not drake_rows:
        raise ValueError(f"drake_rows and fast_rows must be equally long and not empty, got "
                         f"{len(drake_rows)} and {len(fast_rows)}")
    matrix = np.zeros((len(OUTCOMES), len(OUTCOMES)), int)
    left_out = {m: 0 for m in UNSCORED}
    pairs = []
    for a, b in zip(drake_rows, fast_rows):
        modes = (check_category(a), check_category(b))
        unscored = next((m for m in modes if m in UNSCORED), None)
        if unscored is not None:
            left_out[unscored] += 1
            continue
        matrix[OUTCOMES.index(modes[0]), OUTCOMES.index(modes[1])] += 1
        pairs.append(a["success"] == b["success"])
    if not pairs:
        raise ValueError(f"no attempt was scored by both fidelities (left out: {left_out})")
    return Confusion(matrix, float(np.mean(pairs)), left_out)


def example_job(jobs: list[AttemptJob], rows: list[dict], design: str,
                success: bool) -> AttemptJob | None:
    """An attempt of ``design`` with the wanted outcome and a Drake stage to show.

    Rigid-tool failures (no growth) and attempts without a clinical outcome
    are skipped; cadavers come before mannequins. None when the batch has none.
    """
    found = [(j, r) for j, r in zip(jobs, rows) if r["design"] == design
             and r["failure_mode"] in OUTCOMES and r["success"] == success
             and r["growth_time_s"] > 0]
    found.sort(key=lambda jr: jr[1]["group"] != "cadaver")
    return found[0][0] if found else None


def stiff_cord_failure(jobs: list[AttemptJob], rows: list[dict], design: str,
                       factor: float = 50.0) -> AttemptJob | None:
    """The first cadaver attempt of ``design`` with its vocal cords ``factor`` times stiffer.

    A failure to show when a batch had none. None without a cadaver attempt.
    """
    job = next((j for j, r in zip(jobs, rows)
                if r["design"] == design and r["group"] == "cadaver"), None)
    if job is None:
        return None
    spec = job.specimen
    tissue = dc.replace(spec.tissue,
                        cord_stiffness_n_per_m=factor * spec.tissue.cord_stiffness_n_per_m)
    return dc.replace(job, specimen=dc.replace(spec, tissue=tissue))


@dc.dataclass
class Example:
    """An attempt picked to be shown.

    Attributes:
        design: ``"design1"`` or ``"design2"``.
        success: the outcome it stands for.
        job: the Drake attempt, None when the batch had none to show.
        note: how the attempt was changed to give the outcome ("" when it was not).
    """

    design: str
    success: bool
    job: AttemptJob | None
    note: str = ""


def examples(jobs: list[AttemptJob], rows: list[dict], designs=DESIGNS) -> list[Example]:
    """One success and one failure per design (``example_job``), in that order.

    A design without a failure in the batch shows ``stiff_cord_failure``'s cadaver.
    """
    out = []
    for design in designs:
        for success in (True, False):
            job, note = example_job(jobs, rows, design, success), ""
            if job is None and not success:
                job = stiff_cord_failure(jobs, rows, design)
                note = " (its cords made 50x stiffer)" if job is not None else ""
            out.append(Example(design, success, job, note))
    return out
