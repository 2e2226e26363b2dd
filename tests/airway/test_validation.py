"""The surrogate's held-out validation: scoring two tables, pooling maps, the held-out sweeps."""

import dataclasses as dc

import numpy as np
import pandas as pd
import pytest

from airway import analysis, stats, validation
from airway.sweep import cell_key, cells, parse_sweep, run_batch


def table(modes, start=0):
    """A sweep table of ``modes`` with ids a/00000, a/00001, ... from ``start``."""
    return pd.DataFrame(dict(id=[f"a/{k:05d}" for k in range(start, start + len(modes))],
                             success=[m == "success" for m in modes], failure_mode=modes))


def test_score_counts_the_attempts_both_scored_with_wilson_bounds():
    drake = table(["success", "success", "wrong_depth", "esophageal", "solver_failed",
                   "not_attempted"])
    fast = table(["success", "wrong_depth", "stuck_pressure_limit", "esophageal", "success",
                  "not_attempted", "success"])  # one id more: the surrogate's sweep is larger
    s = validation.score(drake, fast)
    assert (s.attempts, s.success_agree, s.mode_agree, s.left_out) == (4, 3, 2, 2)
    assert s.success_agreement == 0.75 and s.mode_agreement == 0.5
    assert s.success_interval == stats.wilson(3, 4) and s.mode_interval == stats.wilson(2, 4)
    assert not s.validated and s.drake_table is None
    with pytest.raises(ValueError, match="missing 1"):
        validation.score(drake, fast.iloc[1:])


def test_a_map_is_validated_when_the_lower_bound_reaches_085():
    # Wilson lower bounds: 40/40 -> 0.912, 38/40 -> 0.835.
    agree = validation.score(table(["success"] * 40), table(["success"] * 40))
    assert agree.validated and agree.success_interval[0] >= validation.VALIDATED_AT
    near = validation.score(table(["success"] * 40), table(["success"] * 38 + ["wrong_depth"] * 2))
    assert near.success_agree == 38 and near.success_interval[0] < validation.VALIDATED_AT
    assert not near.validated
    empty = validation.score(table([]), table(["success"]))
    assert empty.attempts == 0 and not empty.validated and np.isnan(empty.success_agreement)


def test_pooling_and_the_maps_to_hatch():
    scores = {"a": validation.MapScore(40, 40, 30), "b": validation.MapScore(10, 5, 5),
              "c": validation.MapScore(0, 0, 0, left_out=3)}
    p = validation.pooled(scores)
    assert p.attempts == 50 and p.success_agreement == pytest.approx(45 / 50)
    assert p.mode_agreement == pytest.approx(35 / 50)
    assert p.lower95_min == pytest.approx(stats.wilson(5, 10)[0])  # "c" has none to bound
    assert p.not_validated == ["b", "c"]
    assert validation.unvalidated_maps(scores, ["a", "b", "d"]) == {"b", "d"}  # d: no score
    assert validation.unvalidated_maps({}) == set(analysis.MAP_SWEEPS)


def test_the_heldout_seed_is_the_study_seeds_own_and_none_of_the_tuning_seeds():
    assert validation.heldout_seed(0) == validation.heldout_seed(0)
    assert validation.heldout_seed(0) != validation.heldout_seed(1)
    assert validation.heldout_seed(0) not in (0, 1)
    with pytest.raises(ValueError, match="attempts_per_map"):
        validation.heldout_maps(0, 0, "unused")


def test_the_surrogate_runs_the_very_attempts_of_the_ids():
    base, factors = {"design": "design2"}, {"provider": ["expert", "novice"]}
    spec = parse_sweep(dict(name="s", fidelity="fast", attempts_per_cell=3, seed=7, base=base,
                            factors=factors))
    ids = [f"{cell_key(c)}/{r:05d}" for c in cells(spec) for r in (0, 2)]
    direct = pd.DataFrame(run_batch(dc.asdict(spec), ids))
    again = validation.surrogate_on(direct[["id"]], "other name", base, factors, 3, 7)
    columns = [c for c in direct.columns if c != "wall_s"]
    pd.testing.assert_frame_equal(direct[columns], again[columns])
    moved = validation.surrogate_on(direct[["id"]], "s", base, factors, 3, 8)
    assert not moved["bmi"].equals(direct["bmi"])  # another seed draws other specimens


def test_heldout_maps_runs_each_map_in_drake_and_reads_it_back(tmp_path, monkeypatch):
    tiny = {"tiny": ({"design": "design2"}, {"provider": ["expert", "novice"]})}
    monkeypatch.setattr(validation, "MAP_SWEEPS", tiny)
    spec = analysis.named_sweep("heldout_tiny", *tiny["tiny"], 2, validation.heldout_seed(0),
                                "drake")
    assert analysis.pending_attempts(tmp_path, spec) == 4
    scores = validation.heldout_maps(3, 0, tmp_path, workers=1)  # ceil(3 / 2) = 2 per cell
    assert analysis.pending_attempts(tmp_path, spec) == 0  # so a second call starts no cluster
    s = scores["tiny"]
    assert len(s.drake_table) == 4 and s.attempts + s.left_out == 4
    assert set(s.drake_table["f_provider"]) == {"expert", "novice"}
    folders = [p.name for p in tmp_path.iterdir()]
    assert len(folders) == 1 and folders[0].startswith("heldout_tiny-")
    shards = sorted(tmp_path.glob("*/shards/part-*.parquet"))
    # A second call (another study asking for the same sweep) reads the cache: no new batch.
    back = validation.heldout_maps(3, 0, tmp_path, workers=1)["tiny"]
    assert sorted(tmp_path.glob("*/shards/part-*.parquet")) == shards
    pd.testing.assert_frame_equal(back.drake_table, s.drake_table)
    assert (back.attempts, back.success_agree, back.mode_agree) == (
        s.attempts, s.success_agree, s.mode_agree)


def test_the_report_part_sets_every_heldout_metric_and_the_insample_one(tmp_path, monkeypatch):
    from types import SimpleNamespace

    from airway import batches
    from airway.attempt import condition, provider
    from airway.device import load_devices
    from airway.tissue import load_mannequins
    from studies.airway_attempt import heldout
    from studies.framework import Study

    scores = {"a": validation.MapScore(40, 40, 36), "b": validation.MapScore(20, 12, 10)}
    asked = []
    monkeypatch.setattr(validation, "heldout_maps",
                        lambda n, seed, cache: asked.append((n, seed)) or scores)
    study = Study(SimpleNamespace(heldout_attempts_per_map=7), False, 3, tmp_path)
    jobs = batches.mannequin_jobs(load_mannequins(), load_devices(), provider("expert"),
                                  condition("clean"), 1, 0, names=["trucorp_normal"])
    # the surrogate's own rows stand for the Drake ones: it agrees with itself
    study.jobs = batches.with_fidelity(jobs, "fast")
    study.rows = [batches.run_job(j) for j in study.jobs]
    heldout.heldout_part(study)
    m = {k: v.value for k, v in study.metrics.items()}
    assert asked == [(7, 3)]
    assert m["surrogate_heldout_attempts"] == 60
    assert m["surrogate_heldout_agreement"] == pytest.approx(52 / 60)
    assert m["surrogate_heldout_agreement_lower95_min"] == pytest.approx(stats.wilson(12, 20)[0])
    assert m["surrogate_heldout_agreement_a"] == 1.0
    assert m["surrogate_heldout_mode_agreement_b"] == pytest.approx(0.5)
    assert m["surrogate_heldout_agreement_b_lower95"] < validation.VALIDATED_AT
    assert m["surrogate_insample_agreement"] == 1.0
    assert "in-sample" in study.metrics["surrogate_insample_agreement"].label
    title, table = study.sections[0]
    assert "held-out" in title and "| a | 40 |" in table and table.rstrip().endswith("| no |")
