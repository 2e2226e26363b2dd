"""The airway-attempt study, quick."""

import json

import pytest

from studies.airway_attempt.params import Params, validate
from studies.cli import main


def test_bad_study_params_raise_naming_the_key():
    with pytest.raises(ValueError, match="specimens"):
        validate(Params(specimens={"torso": 3}))
    with pytest.raises(ValueError, match="window_sweep_cm"):
        validate(Params(window_sweep_cm=[1.0, 0.0, 0.5]))


def test_quick_study_writes_every_metric(tmp_path):
    out = tmp_path / "aa"
    assert main(["run", "airway-attempt", "--quick", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    m = summary["metrics"]
    for key in ("size_centers_cm", "size_coverage", "mannequin_fps_trucorp_normal",
                "mannequin_fps_trucorp_difficult1", "mannequin_fps_trucorp_difficult2",
                "mannequin_fps_laerdal_normal", "mannequin_fps_laerdal_difficult",
                "mannequin_fps_mean", "cadaver_fps_design1", "cadaver_fps_design2",
                "median_time_s_mannequin", "median_time_s_design2", "successes_over_35kpa",
                "fast_vs_drake_agreement", "attempt_wall_s_drake", "attempts_per_s_fast",
                "branch_window_half_cm"):
        assert key in m, key
    assert m["size_coverage"]["value"] > 0.99
    assert m["mannequin_fps_trucorp_normal"]["value"] > 0.5
    assert m["cadaver_fps_design2"]["value"] >= m["cadaver_fps_design1"]["value"]
    assert m["mannequin_fps_mean"]["paper"] == 0.94
    assert (out / "report.md").read_text().count("Where we differ") == 1
    assert (out / "design1_success.html").exists()
