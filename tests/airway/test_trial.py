"""The emulated head-to-head trial of Sec. 5.2.6 and its power."""

import numpy as np
import pytest

from airway import stats
from airway.trial import (
    CLASSES,
    HeadToHeadTrial,
    arm_tallies,
    attempts_for_power,
    pool,
    replicate,
    summarize,
)


@pytest.fixture(scope="module")
def trial():
    return HeadToHeadTrial()


def test_table_5_3_is_the_full_factorial():
    assert len(set(CLASSES)) == 16 and all(len(c) == 4 for c in CLASSES)


def test_bad_max_attempts_is_refused():
    with pytest.raises(ValueError, match="max_attempts"):
        HeadToHeadTrial(max_attempts=0)


def test_one_trial_follows_the_protocol(trial):
    rows = trial.run(np.random.SeedSequence(0))
    assert len(rows) == 32
    cadavers = {r["cadaver"] for r in rows}
    assert len(cadavers) == 16
    for c in cadavers:
        assert sorted(r["provider"] for r in rows if r["cadaver"] == c) == ["expert", "novice"]
    assert sum(r["condition"] == "clean" for r in rows) == 16
    for g in range(4):
        mine = [r for r in rows if r["group"] == g]
        assert len({r["cadaver"] for r in mine}) == 4
        assert sum(r["condition"] == "soiled" for r in mine) == 4
    assert all(r["device_overall"] >= r["device_fps"] for r in rows)
    assert rows == trial.run(np.random.SeedSequence(0))
    assert len(trial.run(np.random.SeedSequence(1), copies=2)) == 64


def test_the_traditional_arm_follows_its_anchors():
    anchors = stats.load_anchors()
    sure = {who: {"clean": 1.0, "soiled": 1.0} for who in ("expert", "novice")}
    never = {who: {"clean": 0.0, "soiled": 0.0} for who in ("expert", "novice")}
    rows = HeadToHeadTrial(2, dict(anchors, trial_traditional=sure)).run(
        np.random.SeedSequence(3))
    assert all(r["trad_fps"] for r in rows)
    rows = HeadToHeadTrial(2, dict(anchors, trial_traditional=never)).run(
        np.random.SeedSequence(3))
    assert not any(r["trad_fps"] or r["trad_overall"] for r in rows)


def pair(who, device, trad):
    return dict(provider=who, device_fps=device, trad_fps=trad, device_overall=device,
                trad_overall=trad, device_time=10.0, trad_time=30.0)


def test_summary_of_a_trial():
    rows = [pair("expert", True, True)] * 10 + [pair("novice", True, False)] * 10
    s = summarize(rows, 0.05)
    assert (s.device_fps, s.trad_fps, s.n) == (1.0, 0.5, 20)
    assert s.gap_device == 0.0 and s.gap_trad == 1.0
    assert s.p == pytest.approx(2 * 0.5 ** 10) and s.shows_value
    assert not summarize(rows, 0.001).shows_value
    tallies = arm_tallies(rows)
    assert [(t.arm, t.provider) for t in tallies] == [
        ("trad", "expert"), ("trad", "novice"), ("device", "expert"), ("device", "novice")]
    assert (tallies[1].first_pass, tallies[1].attempts, tallies[1].median_time_s) == (0, 10, 30.0)


def test_replicates_differ_and_repeat(trial):
    runs = replicate(trial, 0, (1,), 3, 0.05)
    assert len(runs) == 3 and all(r.n == 32 for r in runs)
    assert runs == replicate(trial, 0, (1,), 3, 0.05)
    assert len({(r.device_fps, r.trad_fps, r.gap_device) for r in runs}) > 1


def test_attempts_for_power_is_the_first_size_above():
    curve = np.array([[32, 0.2], [64, 0.85], [96, 0.7], [128, 0.9]])
    assert attempts_for_power(curve, 0.8) == 64
    assert np.isnan(attempts_for_power(curve, 0.95))


def test_pooled_replicates():
    runs = [summarize([pair("expert", True, True)] * 10 + [pair("novice", True, False)] * 10,
                      0.05),
            summarize([pair("expert", False, True)] * 10 + [pair("novice", True, True)] * 10,
                      0.05)]
    pooled = pool(runs)
    assert pooled.power == 0.5 and pooled.replicates == 2
    assert pooled.device_fps == pytest.approx(0.75) and pooled.trad_fps == pytest.approx(0.75)
    assert pooled.gap_trad_pp == pytest.approx(50.0)
    assert pooled.gap_device_pp == pytest.approx(-50.0)
    with pytest.raises(ValueError, match="at least one trial"):
        pool([])
