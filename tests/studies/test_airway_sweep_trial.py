"""The airway-sweep and airway-trial studies, quick."""

import json

import pytest

from studies.airway_sweep.params import Params as SweepParams
from studies.airway_sweep.params import validate as validate_sweep
from studies.airway_trial.params import Params as TrialParams
from studies.airway_trial.params import validate as validate_trial
from studies.airway_trial.study import CLASSES
from studies.cli import main


def test_bad_params_name_the_key():
    with pytest.raises(ValueError, match="settings"):
        validate_sweep(SweepParams(settings={"or": ["expert", "clean"]}))
    with pytest.raises(ValueError, match="attempts_per_cell"):
        validate_sweep(SweepParams(attempts_per_cell=0))
    with pytest.raises(ValueError, match="alpha"):
        validate_trial(TrialParams(alpha=0.7))


def test_table_5_3_is_the_full_factorial():
    assert len(set(CLASSES)) == 16 and all(len(c) == 4 for c in CLASSES)


def test_quick_sweep_study(tmp_path, monkeypatch):
    monkeypatch.setenv("SOFTROBOTS_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "sweep"
    assert main(["run", "airway-sweep", "--quick", "--out", str(out)]) == 0
    m = json.loads((out / "summary.json").read_text())["metrics"]
    for key in ("weighted_average_fps_target", "device_weighted_fps", "resume_lost_attempts",
                "resume_duplicate_attempts", "worker_count_invariant", "dask_speedup_2_workers",
                "attempts_per_s_fast_sweep", "odds_ratio_soiled"):
        assert key in m, key
    assert m["weighted_average_fps_target"]["value"] == pytest.approx(0.930, abs=5e-4)
    assert m["resume_lost_attempts"]["value"] == 0
    assert m["resume_duplicate_attempts"]["value"] == 0
    assert m["worker_count_invariant"]["value"] is True
    assert 0.0 < m["device_weighted_fps"]["value"] <= 1.0
    # only files: a folder in the output could not replace a previous run's on publishing
    assert all(p.is_file() for p in out.iterdir())


def test_quick_trial_study(tmp_path):
    out = tmp_path / "trial"
    assert main(["run", "airway-trial", "--quick", "--out", str(out)]) == 0
    m = json.loads((out / "summary.json").read_text())["metrics"]
    for key in ("trial_power_32v32", "trial_attempts_for_80pct_power",
                "provider_gap_traditional_pp", "provider_gap_device_pp"):
        assert key in m, key
    assert 0.0 <= m["trial_power_32v32"]["value"] <= 1.0
    assert m["provider_gap_traditional_pp"]["value"] > 0
