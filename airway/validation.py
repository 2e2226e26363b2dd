"""The surrogate scored against held-out Drake attempts, one success map at a time.

Each map of ``analysis.MAP_SWEEPS`` gets a Drake sweep of its own grid
(``heldout_maps``), about ``attempts_per_map`` attempts spread evenly over
its cells, cached and resumable like every sweep (``analysis.run_named_sweep``),
so two studies asking for the same sweep share one run. Its seed,
``heldout_seed``, is the study seed spawned at ``HELDOUT_KEY``: no attempt
that fast.yaml's constants were read from (the mannequin and cadaver
attempts of ``airway-attempt``, drawn from ``batches.seed_for(seed, 0..4)``,
and the other sweeps, seeded with the study seed itself) shares its draws.
The surrogate then runs exactly the same attempt ids: an id (cell key /
replicate) and the sweep's seed fix the specimen and the placement
(``airway.sweep.attempt_setup``), so both fidelities meet the same attempt.

``score`` compares two tables of the same ids on the attempts both scored
(a clinical outcome, ``airway.sweep.scored``): agreement on success and on
the failure mode, each with its Wilson 95 % interval. A map is validated
when the success agreement's lower bound reaches ``VALIDATED_AT``.
"""

import dataclasses as dc
import math

import numpy as np

from airway import stats
from airway.analysis import (
    MAP_SWEEPS,
    named_sweep,
    pending_attempts,
    run_named_sweep,
    shared_cluster,
)
from airway.sweep import parse_sweep, run_batch, scored, table_tally

# Spawn key of the held-out seed (issue 19, item 5); no other seed of the project uses it.
HELDOUT_KEY = 5019
# Lowest Wilson 95 % lower bound of the success agreement that validates a map (issue 19).
VALIDATED_AT = 0.85
# Drake attempts per Dask task: a few, so two workers share a small map evenly.
_DRAKE_BATCH = 4


def heldout_seed(study_seed: int) -> int:
    """The held-out sweeps' seed: ``study_seed`` spawned at ``HELDOUT_KEY``, as a 32-bit int."""
    return int(np.random.SeedSequence(study_seed, spawn_key=(HELDOUT_KEY,)).generate_state(1)[0])


@dc.dataclass
class MapScore:
    """The surrogate against Drake on one map's attempts.

    Attributes:
        attempts: attempts both fidelities scored (the denominator).
        success_agree: of those, attempts where both agree on success or failure.
        mode_agree: of those, attempts with the same failure mode (or both succeed).
        left_out: attempts without a clinical outcome in either fidelity (a Drake
            solver failure, a device that cannot be placed).
        drake_table: the Drake sweep's table (``airway.sweep.load_results``), or None.
    """

    attempts: int
    success_agree: int
    mode_agree: int
    left_out: int = 0
    drake_table: object = None

    @property
    def success_agreement(self) -> float:
        """Share agreeing on success (NaN with no attempt)."""
        return self.success_agree / self.attempts if self.attempts else float("nan")

    @property
    def mode_agreement(self) -> float:
        """Share agreeing on the failure mode (NaN with no attempt)."""
        return self.mode_agree / self.attempts if self.attempts else float("nan")

    @property
    def success_interval(self) -> tuple[float, float]:
        """Wilson 95 % interval of the success agreement (NaNs with no attempt)."""
        return _interval(self.success_agree, self.attempts)

    @property
    def mode_interval(self) -> tuple[float, float]:
        """Wilson 95 % interval of the failure-mode agreement (NaNs with no attempt)."""
        return _interval(self.mode_agree, self.attempts)

    @property
    def validated(self) -> bool:
        """Whether the success agreement's lower bound reaches ``VALIDATED_AT``."""
        return self.attempts > 0 and self.success_interval[0] >= VALIDATED_AT


def _interval(k: int, n: int) -> tuple[float, float]:
    return stats.wilson(k, n) if n else (float("nan"), float("nan"))


def score(drake, fast, drake_table: bool = False) -> MapScore:
    """The ``MapScore`` of a Drake and a surrogate table over the ids they share.

    Args:
        drake: Drake sweep table (one row per attempt, ``id``, ``success``,
            ``failure_mode``).
        fast: surrogate table holding (at least) the same ids.
        drake_table: keep ``drake`` on the score (for its tally).

    Raises:
        ValueError: if some Drake id has no surrogate row.
    """
    if len(drake) == 0:
        return MapScore(0, 0, 0, 0, drake if drake_table else None)
    missing = sorted(set(drake["id"]) - set(fast["id"]))
    if missing:
        raise ValueError(f"fast must hold every attempt id of drake; missing {len(missing)}, "
                         f"e.g. {missing[0]!r}")
    both = drake[["id", "success", "failure_mode"]].merge(
        fast[["id", "success", "failure_mode"]], on="id", suffixes=("_drake", "_fast"))
    ok = both[both["id"].isin(scored(drake)["id"]) & both["id"].isin(scored(fast)["id"])]
    return MapScore(attempts=len(ok),
                    success_agree=int((ok["success_drake"] == ok["success_fast"]).sum()),
                    mode_agree=int((ok["failure_mode_drake"] == ok["failure_mode_fast"]).sum()),
                    left_out=len(both) - len(ok), drake_table=drake if drake_table else None)


def surrogate_on(drake, name: str, base: dict, factors: dict, attempts_per_cell: int,
                 seed: int):
    """The surrogate's table of the very attempts (ids) of a Drake sweep, run in process.

    Args:
        drake: the Drake sweep's table.
        name, base, factors, attempts_per_cell, seed: that sweep's definition.
    """
    import pandas as pd

    spec = parse_sweep(dict(name=name, fidelity="fast", attempts_per_cell=attempts_per_cell,
                            seed=seed, base=base, factors=factors), name)
    return pd.DataFrame(run_batch(dc.asdict(spec), list(drake["id"])))


def cells_of(factors: dict) -> int:
    """Cells of a sweep's grid: the product of its factors' level counts."""
    return math.prod(len(levels) for levels in factors.values())


def heldout_maps(attempts_per_map: int, study_seed: int, cache, scheduler: str | None = None,
                 workers: int | None = None) -> dict[str, MapScore]:
    """Scores the surrogate on held-out Drake attempts of every map of ``MAP_SWEEPS``.

    Each map runs ``ceil(attempts_per_map / cells)`` Drake attempts per cell
    (sweep ``heldout_<map>``, seed ``heldout_seed(study_seed)``), read back
    from ``cache`` when another run already made it.

    Args:
        attempts_per_map: Drake attempts wanted per map (at least one per cell runs).
        study_seed: the study's seed.
        cache: folder of the sweeps' result folders (``analysis.cache_root()``).
        scheduler: address of a Dask scheduler (None: a LocalCluster).
        workers: LocalCluster workers (None: one per core).

    Returns:
        map name -> its ``MapScore``, the Drake table kept on it.
    """
    if isinstance(attempts_per_map, bool) or not isinstance(attempts_per_map, int) \
            or attempts_per_map < 1:
        raise ValueError(f"attempts_per_map must be an integer >= 1, got {attempts_per_map!r}")
    seed = heldout_seed(study_seed)
    specs = {name: named_sweep(f"heldout_{name}", base, factors,
                               math.ceil(attempts_per_map / cells_of(factors)), seed, "drake",
                               _DRAKE_BATCH) for name, (base, factors) in MAP_SWEEPS.items()}
    needed = any(pending_attempts(cache, spec) for spec in specs.values())
    scores = {}
    # One cluster for the five sweeps: each would otherwise start its own, its workers
    # importing Drake again.
    with shared_cluster(scheduler, workers, needed) as address:
        for name, spec in specs.items():
            base, factors = MAP_SWEEPS[name]
            drake = run_named_sweep(spec.name, base, factors, spec.attempts_per_cell, seed,
                                    cache, address, workers, "drake", _DRAKE_BATCH).table
            fast = surrogate_on(drake, spec.name, base, factors, spec.attempts_per_cell, seed)
            scores[name] = score(drake, fast, drake_table=True)
    return scores


@dc.dataclass
class Pooled:
    """Every map's held-out scores together.

    Attributes:
        attempts: attempts scored in both fidelities, over the maps.
        success_agreement: pooled share agreeing on success.
        mode_agreement: pooled share agreeing on the failure mode.
        lower95_min: the lowest per-map lower bound of the success agreement
            (maps with no scored attempt left out; NaN if none has one).
        not_validated: maps whose score does not validate them, in order.
    """

    attempts: int
    success_agreement: float
    mode_agreement: float
    lower95_min: float
    not_validated: list[str]


def pooled(scores: dict[str, MapScore]) -> Pooled:
    """The ``Pooled`` figures of per-map scores."""
    n = sum(s.attempts for s in scores.values())
    lows = [s.success_interval[0] for s in scores.values() if s.attempts]
    return Pooled(n, sum(s.success_agree for s in scores.values()) / n if n else float("nan"),
                  sum(s.mode_agree for s in scores.values()) / n if n else float("nan"),
                  min(lows) if lows else float("nan"),
                  [name for name, s in scores.items() if not s.validated])


def unvalidated_maps(scores: dict[str, MapScore], maps=tuple(MAP_SWEEPS)) -> set[str]:
    """The maps of ``maps`` to hatch: no score, or a score that does not validate them."""
    return {name for name in maps if name not in scores or not scores[name].validated}


def drake_tally(score: MapScore):
    """The ``airway.batches.Tally`` of a score's Drake table (empty without one)."""
    import pandas as pd

    return table_tally(score.drake_table if score.drake_table is not None else pd.DataFrame())
