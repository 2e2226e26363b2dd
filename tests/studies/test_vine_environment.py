import json

import numpy as np
import pytest

from studies.cli import main
from studies.framework import study_class
from studies.report import load_dissertation_numbers
from studies.vine_environment.params import Params as VineEnvironmentParams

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


def test_packaged_tail_is_this_studys_fit(quick_run):

    from plants.common.units import CM, GRAM, KPA, STANDARD_GRAVITY
    from plants.vine.body import load_calibrated_tail
    from plants.vine.calibration import calibrate_wrap_test, tail_from_wrap_fit
    from studies.vine_environment.study import TAIL_SOURCE

    params = study_class("vine-environment").default_params()
    w = params.wrap_test
    y = params.yield_pressure.mean_kpa * KPA
    fit = calibrate_wrap_test(
        np.asarray(w.wrap_angle_pi) * np.pi, np.asarray(w.loaded_pressure_kpa) * KPA,
        np.asarray(w.loaded_mass_g) * GRAM * STANDARD_GRAVITY,
        np.asarray(w.unloaded_pressure_kpa) * KPA, y,
        radius=None if w.diameter_cm is None else w.diameter_cm * CM / 2)
    fitted = tail_from_wrap_fit(fit, y, params.robot.area, TAIL_SOURCE)
    packaged = load_calibrated_tail()
    assert fitted == packaged
    out, _ = quick_run
    assert "(plants/vine/tail.yaml) is this fit." in (out / "report.md").read_text()


def _text_values():
    rows = [dict(diameter=1.62, peak=25e3, burst=79e3, completes=True, bursts_first=False,
                 fraction=0.3),
            dict(diameter=2.4, peak=26e3, burst=53e3, completes=True, bursts_first=False,
                 fraction=0.5),
            dict(diameter=4.86, peak=30e3, burst=26e3, completes=False, bursts_first=True,
                 fraction=1.1)]
    return {
        "capstan_mu_15g": 0.157, "capstan_mu_20g": 0.184, "wrap_rmse_kpa": 0.74,
        "wrap_test_diameter_cm": 1.2, "axial_printed_row_one_thickness_mape": 15.8,
        "axial_pcr_mape_measured": 2.9, "scale_lowest_pressure_diameter_cm": 1.62,
        "scale_4p86_bursts_at_first_buckle": True, "inverted_tail_burst_revolutions": 5.35,
        "rolled_tail_max_revolutions": 6.0, "compliance_peak_pressure_ratio": 4.4,
        "wrap_scan_diameter_cm": [0.8, 1.7, 2.6], "wrap_scan_mu": [0.1, 0.23, 0.3],
        "wrap_scan_rmse_kpa": [1.0, 1.2, 2.0], "scale_rows": rows,
        "inverted_tail_burst_revolutions_paper_mu": 3.9,
        "rolled_tail_pressure_kpa": [4.37, 4.42], "tail_file_matches_fit": True,
    }


@pytest.mark.parametrize("change, before, after", [
    (dict(axial_printed_row_one_thickness_mape=1.0), "is not eq. 2.9 with one thickness",
     "is eq. 2.9 with one thickness"),
    (dict(scale_4p86_bursts_at_first_buckle=False), "4.86 cm robot bursts at its first buckle",
     "4.86 cm robot does not burst at its first buckle"),
    (dict(scale_lowest_pressure_diameter_cm=2.4), "the 1.62 cm robot completes at the lowest",
     "the 2.4 cm robot completes at the lowest"),
    (dict(rolled_tail_pressure_kpa=[2.0, 9.0]), "at near-constant pressure",
     "with a pressure that still rises"),
    (dict(inverted_tail_burst_revolutions=None), "bursts after 5.35 revolutions",
     "does not burst within the path"),
    (dict(compliance_peak_pressure_ratio=9.0), "below the text's", "above the text's"),
    (dict(tail_file_matches_fit=False), "is this fit.", "is not this run's fit"),
])
def test_differences_follow_the_numbers(change, before, after):
    from studies.vine_environment.text import differences

    params = VineEnvironmentParams()
    text = differences(_text_values(), params)
    assert before in text and after not in text.replace(before, "")
    changed = differences({**_text_values(), **change}, params)
    assert after in changed and before not in changed


def test_differences_need_the_derived_numbers():
    from studies.vine_environment.text import differences

    values = _text_values()
    del values["scale_rows"]
    with pytest.raises(ValueError, match="scale_rows"):
        differences(values, VineEnvironmentParams())


def test_differences_render_the_rare_branches():
    from studies.vine_environment.text import differences

    params = VineEnvironmentParams()
    params.wrap_test.diameter_cm = 1.2
    rows = _text_values()["scale_rows"]
    text = differences({
        **_text_values(), "wrap_scan_mu": [0.5, 0.6, 0.7], "axial_pcr_mape_measured": 9.0,
        "scale_lowest_pressure_diameter_cm": None, "scale_4p86_bursts_at_first_buckle": None,
        "scale_rows": [dict(r, completes=False) for r in rows],
    }, params)
    for sentence in ("The parameter file sets it to 1.20 cm", "No diameter in the scan reproduces",
                     "fits only the measured row to 9.0 % MAPE",
                     "(bursts); 2.4 cm: peak 26.0 kPa", "Here no robot completes; the text"):
        assert sentence in text, sentence
    assert "The burst strength is chosen" not in text
    # The 1.62 and 2.4 cm robots at the peak ratio that equal burst fractions need.
    level = [dict(rows[0], peak=24e3), dict(rows[1], peak=24e3 * 1.62 / 2.4), rows[2]]
    text = differences({**_text_values(), "scale_rows": level}, params)
    assert "need a peak ratio of 1.48, while our models give 1.48." in text
    assert "would close it" not in text
    low = [rows[0], dict(rows[1], peak=10e3), rows[2]]
    assert "with a lower yield than" in differences({**_text_values(), "scale_rows": low}, params)
