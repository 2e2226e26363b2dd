import json

import pytest

from studies.cli import main
from studies.srm.params import Params as SrmParams

REQUIRED = [
    "spool_length_m_42mm", "spool_length_eq34_as_printed_m", "spool_diameter_mm_for_2p4m",
    "reel_torque_nm", "steer_torque_nm", "max_operating_pressure_kpa",
    "srm_advance_threshold_kpa", "orientation_range_max_deg",
    "orientation_range_near_obstacle_deg", "orientation_range_away_deg",
    "constant_curvature_orientations_per_point", "peg_pressure_ratio_base_630deg",
    "peg_pressure_ratio_srm_630deg",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("srm") / "out"
    assert main(["run", "srm", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_summary(quick_run):
    out, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in REQUIRED:
        assert m[key] is not None, key
    assert summary["metrics"]["reel_torque_nm"]["paper"] == 0.30
    assert m["srm_regimes_check"] == ["holds", "creeps", "advances"]
    assert m["spool_length_eq34_as_printed_m"] > 50 * m["spool_length_m_42mm"]
    assert 1.9 < m["spool_length_scaling_exponent"] < 2.1
    assert m["steer_torque_scaling_exponent"] == pytest.approx(3.0)
    assert m["peg_pressure_ratio_base_630deg"] > m["peg_pressure_ratio_srm_630deg"] >= 1.0
    assert m["constant_curvature_orientations_per_point"] == 1
    assert len(list(out.glob("*.png"))) == 5


def test_bad_limits_are_rejected(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("workspace:\n  model_limits_deg: [105, -105]\n")
    assert main(["run", "srm", "--quick", "--out", str(tmp_path / "o"),
                 "--params", str(params)]) == 2
    assert "workspace.model_limits_deg" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_tail_override_reaches_the_peg_course(quick_run, tmp_path):
    _, summary = quick_run
    params = tmp_path / "p.yaml"
    params.write_text("tail:\n  capstan_mu: 0.4\n")
    out = tmp_path / "o"
    assert main(["run", "srm", "--quick", "--out", str(out), "--params", str(params)]) == 0
    changed = json.loads((out / "summary.json").read_text())["metrics"]
    before = summary["metrics"]["peg_pressure_ratio_base_630deg"]["value"]
    assert changed["peg_pressure_ratio_base_630deg"]["value"] > before
    report = (out / "report.md").read_text()
    assert "the tail set in the parameters" in report
    assert "the calibrated tail" in (quick_run[0] / "report.md").read_text()


def _srm_values(quick_run):
    _, summary = quick_run
    return {k: v["value"] for k, v in summary["metrics"].items()}


@pytest.mark.parametrize("change, before, after", [
    (dict(spool_length_m_42mm=3.5), "in line with its 'reel of up to 3 m'",
     "more than its 'reel of up to 3 m'"),
    (dict(reel_torque_nm=0.6), "so one pressure explains both", "so no single pressure"),
    (dict(reel_torque_scaling_exponent=3.2), "more slowly than r^3", "at least as fast as r^3"),
    (dict(peg_pressure_ratio_srm_630deg=9.0), "keeps the pressure nearly flat",
     "does not flatten the pressure"),
    (dict(peg_srm_growth_below_advance_threshold=False), "so the SRM can hold",
     "so the SRM would be pulled along"),
    (dict(constant_curvature_orientations_per_point=2), "One orientation per point",
     "2 orientations per point"),
    (dict(constant_curvature_max_orientations=1), "a point has up to 2 orientations",
     "no point gains a second orientation"),
])
def test_differences_follow_the_numbers(quick_run, change, before, after):
    from studies.srm.text import differences

    params = SrmParams()
    text = differences(_srm_values(quick_run), params)
    assert before in text and after not in text
    changed = differences({**_srm_values(quick_run), **change}, params)
    assert after in changed and before not in changed


def test_differences_render_the_rare_branches(quick_run):
    from studies.srm.text import differences

    params = SrmParams()
    params.tail.capstan_mu += 0.1
    text = differences({**_srm_values(quick_run), "spool_length_m_42mm": 1.8,
                        "spool_diameter_mm_for_2p4m": 48.0}, params)
    for sentence in ("holds 1.80 m, in line with", "a shortfall of about 25 % in length",
                     "these are the tail set in the parameters."):
        assert sentence in text, sentence
