"""The sweeps of Ch. 5's success maps, subgroups and settings, and their analyses.

``MAP_SWEEPS`` holds the five heat maps (size against ITG, placement scatter
for both designs, tissue stiffness, airway condition), ``SUBGROUP_SWEEP`` the
2^5 design behind the odds ratios, ``setting_sweep`` the sweep that stands for
one clinical setting of eq. 5.1. ``run_named_sweep`` runs one of them through
``airway.sweep`` into a folder keyed by its definition under ``cache_root``,
which every study shares (so a finished sweep is read back, not rerun);
``shared_cluster`` gives a row of sweeps one cluster. ``subgroup_odds`` and
``setting_rate`` read the tables. Every rate and odds ratio counts only the attempts with a clinical
outcome (``airway.sweep.scored``); solver failures and devices that cannot
be placed are counted apart.
"""

import contextlib
import dataclasses as dc
import logging
import os
import time
from pathlib import Path

import numpy as np

from airway import stats
from airway.sweep import (
    Sweep,
    attempt_ids,
    done_ids,
    parse_sweep,
    quiet_dask_logs,
    run_sweep,
    scored,
    table_tally,
)

_SCALES = [0.5, 1.0, 2.0, 3.0, 4.0]
_PROVIDERS = ["expert", "novice"]
# name -> (base, factors) of each success map.
MAP_SWEEPS = {
    "size_vs_itg": ({"design": "design1", "specimen": "trucorp_normal"},
                    {"size": ["small", "medium", "large"],
                     "itg_cm": [float(x) for x in np.arange(8.0, 16.01, 1.0)]}),
    "placement": ({"design": "design2"},
                  {"placement_scale": _SCALES, "provider": _PROVIDERS}),
    "placement_design1": ({"design": "design1", "specimen": "trucorp_normal"},
                          {"placement_scale": _SCALES, "provider": _PROVIDERS}),
    "tissue": ({"design": "design2"},
               {"tongue_stiffness_scale": [0.5, 1.0, 2.0, 4.0],
                "epiglottis_modulus_scale": [1.0, 10.0, 100.0, 1000.0]}),
    "condition": ({"design": "design2"},
                  {"condition": ["clean", "soiled"], "provider": _PROVIDERS,
                   "friction_scale": [0.5, 1.0, 2.0]}),
}
SUBGROUPS = ("male", "tall", "high_bmi", "old", "soiled")
# The subgroup odds ratios' sweep: design 2 over the 2^4 cadaver classes, clean and soiled.
SUBGROUP_SWEEP = ({"design": "design2"},
                  {"male": [True, False], "tall": [True, False], "high_bmi": [True, False],
                   "old": [True, False], "condition": ["clean", "soiled"]})


# Design 1 in Drake against one tissue factor at a time, cadavers, every level on the
# same specimens and placements (the factor is paired): name -> (base, factors).
DESIGN1_TREND_SWEEPS = {
    "design1_vs_collapse": ({"design": "design1", "specimen_type": "full_body"},
                            {"collapse": [0.0, 0.25, 0.5, 0.75]}),
    "design1_vs_neck_mobility": ({"design": "design1", "specimen_type": "full_body"},
                                 {"neck_mobility": [0.3, 0.65, 1.0]}),
}


def cache_root() -> Path:
    """The folder of the sweeps' result folders: ``$SOFTROBOTS_CACHE/airway-sweeps``
    (``results/.cache/airway-sweeps`` without the variable), shared by every study."""
    return Path(os.environ.get("SOFTROBOTS_CACHE", Path("results") / ".cache")) / "airway-sweeps"


def setting_sweep(who: str, where: str) -> tuple[dict, dict]:
    """Base and factors of the design-2 sweep that stands for a setting (provider, condition)."""
    return ({"design": "design2", "provider": who, "condition": where},
            {"specimen_type": ["full_body"]})


@dc.dataclass
class SweepRun:
    """A sweep's table and the wall time it took.

    Attributes:
        table: one row per attempt (``airway.sweep.load_results``).
        seconds: wall time of the run (s), cluster start and Parquet writes included.
    """

    table: object
    seconds: float


def named_sweep(name: str, base: dict, factors: dict, attempts_per_cell: int, seed: int,
                fidelity: str = "fast", batch_size: int = 200,
                paired: list | None = None) -> Sweep:
    """The checked ``airway.sweep.Sweep`` of a named sweep (arguments as ``run_named_sweep``)."""
    return parse_sweep(dict(name=name, fidelity=fidelity, attempts_per_cell=attempts_per_cell,
                            batch_size=batch_size, seed=seed, base=base, factors=factors,
                            paired=list(paired or [])), name)


def sweep_folder(cache: Path, spec: Sweep) -> Path:
    """The result folder of ``spec`` under ``cache``: ``<name>-<definition hash>``."""
    return Path(cache) / f"{spec.name}-{spec.definition_hash()}"


def pending_attempts(cache: Path, spec: Sweep) -> int:
    """Attempts of ``spec`` not yet in its folder under ``cache``."""
    return len(set(attempt_ids(spec)) - done_ids(sweep_folder(cache, spec)))


@contextlib.contextmanager
def shared_cluster(scheduler: str | None, workers: int | None, needed: bool):
    """The scheduler address that several sweeps in a row share.

    Each ``run_sweep`` without a scheduler starts (and stops) its own
    LocalCluster, whose workers then import Drake anew; a row of small
    sweeps pays that start for each. This starts one LocalCluster, configured
    as ``run_sweep``'s (single-threaded worker processes, one BLAS thread),
    for all of them.

    Args:
        scheduler: an existing scheduler's address, yielded as it is.
        workers: LocalCluster workers (None: one per core).
        needed: whether any sweep has attempts to run; if not, no cluster starts
            and None is yielded (every sweep reads its folder back).
    """
    if scheduler or not needed:
        yield scheduler
        return
    from dask.distributed import LocalCluster

    with quiet_dask_logs(), LocalCluster(
            n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
            dashboard_address=None, silence_logs=logging.WARNING,
            env={"OMP_NUM_THREADS": "1"}) as cluster:
        yield cluster.scheduler_address


def run_named_sweep(name: str, base: dict, factors: dict, attempts_per_cell: int, seed: int,
                    cache: Path, scheduler: str | None = None, workers: int | None = None,
                    fidelity: str = "fast", batch_size: int = 200,
                    paired: list | None = None) -> SweepRun:
    """Runs (or reads back) one sweep in ``cache/<name>-<definition hash>``.

    Args:
        name: the sweep's name (also its folder's prefix).
        base: factor values held fixed.
        factors: factor -> values of the grid.
        attempts_per_cell: attempts per grid cell.
        seed: the sweep's seed.
        cache: folder holding the sweeps' result folders.
        scheduler: address of a Dask scheduler (None: a LocalCluster).
        workers: LocalCluster workers (None: one per core).
        fidelity: ``"fast"`` (surrogate) or ``"drake"``.
        batch_size: attempts per Dask task.
        paired: factors whose levels share each replicate's draws (``airway.sweep``).
    """
    spec = named_sweep(name, base, factors, attempts_per_cell, seed, fidelity, batch_size, paired)
    t0 = time.perf_counter()
    table = run_sweep(spec, sweep_folder(cache, spec), scheduler, workers)
    return SweepRun(table, time.perf_counter() - t0)


@dc.dataclass
class OddsFit:
    """Odds ratios of first-pass success per subgroup.

    Attributes:
        ratios: subgroup -> (odds ratio, low, high) of the 95 % interval.
        method: ``"logit"`` or the penalized fallback (``stats.logistic_odds_ratios``).
        attempts: attempts fitted (those with a clinical outcome).
        left_out: attempts of the table without one (solver failed, not placed).
    """

    ratios: dict[str, tuple[float, float, float]]
    method: str
    attempts: int
    left_out: int = 0


def subgroup_odds(table) -> OddsFit:
    """Odds ratios of success on the ``SUBGROUPS`` flags of a ``SUBGROUP_SWEEP`` table,
    fitted to its scored attempts."""
    ok = scored(table)
    frame = ok.assign(male=ok["f_male"].astype(int), tall=ok["f_tall"].astype(int),
                      high_bmi=ok["f_high_bmi"].astype(int), old=ok["f_old"].astype(int),
                      soiled=(ok["f_condition"] == "soiled").astype(int),
                      y=ok["success"].astype(int))
    fit = stats.logistic_odds_ratios(frame, "y", list(SUBGROUPS))
    return OddsFit({k: fit[k] for k in SUBGROUPS}, fit["method"], len(frame),
                   len(table) - len(frame))


@dc.dataclass
class SettingRate:
    """First passes of one setting's sweep.

    Attributes:
        successes: successful attempts.
        attempts: attempts with a clinical outcome (the rate's denominator).
        interval: Wilson 95 % interval of the rate.
        times_s: time to intubate of each success (s).
        bmi: BMI of each success's patient (kg/m^2).
        solver_failed: attempts whose simulation failed (not in the rate).
        not_attempted: attempts whose device could not be placed (not in the rate).
    """

    successes: int
    attempts: int
    interval: tuple[float, float]
    times_s: np.ndarray
    bmi: np.ndarray
    solver_failed: int = 0
    not_attempted: int = 0

    @property
    def rate(self) -> float:
        """First-pass success."""
        return self.successes / self.attempts


def setting_rate(table) -> SettingRate:
    """The ``SettingRate`` of a sweep table (at least one scored attempt)."""
    t = table_tally(table)
    if t.attempts == 0:
        raise ValueError(f"table must hold at least one scored attempt, got {len(table)} rows "
                         f"({t.solver_failed} solver_failed, {t.not_attempted} not_attempted)")
    ok = table[table["failure_mode"] == "success"]
    return SettingRate(t.successes, t.attempts, stats.wilson(t.successes, t.attempts),
                       ok["time_to_intubate_s"].to_numpy(), ok["bmi"].to_numpy(),
                       t.solver_failed, t.not_attempted)


@dc.dataclass
class TimeRisk:
    """How often successes take too long, pooled over settings.

    Attributes:
        times_s: time to intubate of every success (s).
        over_limit: share of successes slower than the fixed limit.
        over_safe_apnoea: share slower than the patient's BMI-dependent safe apnoea time.
    """

    times_s: np.ndarray
    over_limit: float
    over_safe_apnoea: float


def time_risk(rates: list[SettingRate], limit_s: float) -> TimeRisk:
    """The ``TimeRisk`` of the successes of ``rates`` against ``limit_s`` (s) and safe apnoea."""
    t = np.concatenate([r.times_s for r in rates])
    bmi = np.concatenate([r.bmi for r in rates])
    return TimeRisk(t, stats.exceedance(t, limit_s), stats.exceedance(t, stats.safe_apnoea_s(bmi)))
