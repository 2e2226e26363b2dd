import json

import pytest

from studies.cli import main

REQUIRED = [
    "growth_onset_error_pct_max", "transverse_agreement", "peg_base_exp_fit_r2",
    "peg_srm_spread_pct", "srm_threshold_sim_kpa", "retraction_srm_full_length",
    "retraction_base_reel_buckles", "prp_tip_error_mm_max", "rtf_30_segments",
    "rtf_100_segments",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("vine_sim") / "out"
    assert main(["run", "vine-sim", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_targets_of_the_issue(quick_run):
    _, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in REQUIRED:
        assert m[key] is not None, key
    assert m["growth_onset_error_pct_max"] <= 2.0
    assert m["transverse_agreement"] >= 14
    assert m["peg_base_exp_fit_r2"] >= 0.95
    assert m["peg_srm_spread_pct"] <= 10.0
    assert m["retraction_srm_full_length"] is True
    assert m["retraction_base_reel_buckles"] is True
    assert m["prp_tip_error_mm_max"] < 10.0
    assert m["rtf_30_segments"] > m["rtf_100_segments"] > 0


def test_replay_and_diagram(quick_run):
    out, _ = quick_run
    html = (out / "peg_course_replay.html").read_text()
    assert "<html" in html.lower() and len(html) > 100_000
    assert "vine_actuation" in (out / "diagram.dot").read_text()
    assert len(list(out.glob("*.png"))) == 6


def test_bad_workspace_sample(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("workspace:\n  samples: [[50.0, 150.0]]\n")
    assert main(["run", "vine-sim", "--quick", "--out", str(tmp_path / "o"),
                 "--params", str(params)]) == 2
    assert "workspace.samples[0] hinge_deg" in capsys.readouterr().err
