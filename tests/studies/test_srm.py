import json

import pytest

from studies.cli import main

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
