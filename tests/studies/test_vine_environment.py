import json

import numpy as np
import pytest

from studies.cli import main
from studies.report import load_dissertation_numbers

REQUIRED = [
    "capstan_mu_15g", "capstan_mu_20g", "capstan_mu_mean", "tail_tension_0g_n",
    "wrap_rmse_kpa", "wrap_test_diameter_cm", "axial_pcr_mape_measured", "axial_pcr_25cm_kpa",
    "theta_min_deg_15cm_mu", "scale_lowest_pressure_diameter_cm",
    "scale_4p86_bursts_at_first_buckle", "inverted_tail_burst_revolutions",
    "rolled_tail_max_revolutions", "compliance_peak_pressure_ratio",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("vine") / "out"
    assert main(["run", "vine-environment", "--quick", "--out", str(out), "--seed", "3"]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_summary_schema(quick_run):
    _, summary = quick_run
    assert summary["study"] == "vine-environment"
    assert summary["quick"] is True and summary["seed"] == 3
    assert summary["params"]["transverse"]["wall_mu"] == 0.3
    for key in REQUIRED:
        metric = summary["metrics"][key]
        assert set(metric) == {"value", "paper", "unit", "note"}
        assert metric["value"] is not None, key


def test_paper_column_comes_from_the_data_file(quick_run):
    _, summary = quick_run
    numbers = load_dissertation_numbers("vine-environment")
    for key, entry in numbers.items():
        assert summary["metrics"][key]["paper"] == entry["paper"]
    assert summary["metrics"]["capstan_mu_mean"]["paper"] == 0.234


def test_values_are_physical(quick_run):
    _, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    assert 0 < m["capstan_mu_15g"] < 1 and 0 < m["capstan_mu_20g"] < 1
    assert m["capstan_mu_mean"] == pytest.approx((m["capstan_mu_15g"] + m["capstan_mu_20g"]) / 2)
    assert 0.5 < m["wrap_test_diameter_cm"] < 6
    # eq. 2.6 at 2.4 cm, 15.24 cm and mu = 0.3 (hand value in test_buckling).
    assert m["theta_min_deg_15cm_mu"] == pytest.approx(21.2014, abs=1e-3)
    assert abs(m["axial_pcr_25cm_kpa"] - 27.689) < 0.1 * 27.689
    assert m["axial_eq29_vs_root_max_rel_error"] < 1e-9
    assert m["rolled_tail_max_revolutions"] > m["inverted_tail_burst_revolutions"]
    assert m["compliance_peak_pressure_ratio"] > 1


def test_report_and_figures(quick_run):
    out, summary = quick_run
    report = (out / "report.md").read_text()
    assert "| quantity | dissertation | this package | unit | note |" in report
    for key in REQUIRED:
        assert f"`{key}`" in report
    pngs = sorted(p.name for p in out.glob("*.png"))
    assert len(pngs) == 7
    for name in pngs:
        assert f"]({name})" in report
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(out.glob(".*"))


def test_params_override_changes_the_result(tmp_path):
    params = tmp_path / "p.yaml"
    params.write_text("wrap_test:\n  diameter_cm: 2.4\ntransverse:\n  wall_mu: 0.0\n")
    out = tmp_path / "out"
    assert main(["run", "vine-environment", "--quick", "--out", str(out),
                 "--params", str(params)]) == 0
    m = json.loads((out / "summary.json").read_text())["metrics"]
    assert m["wrap_test_diameter_cm"]["value"] == 2.4
    assert m["theta_min_deg_15cm_mu"]["value"] == pytest.approx(np.rad2deg(np.arctan(1.2 / 15.24)))
