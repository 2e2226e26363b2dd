import json

import numpy as np
import pytest

from controllers.koopman import KoopmanModel
from studies.cli import main
from tests.studies.arm_inputs import THIRD_ARM

REQUIRED = [
    "erms_state_only_pct", "erms_delay2_pct", "erms_delay5_pct", "erms_delay10_pct",
    "delay_error_monotone_to_5", "monomial_best_gain_pct", "minutes_to_converge",
    "rom35_error_ratio", "fit_time_s", "pipeline_time_s", "pydmd_rel_diff", "pykoop_rel_diff",
    "training_saturated_fraction", "reconstruction_error_pct_length_max", "e_rms_full_model",
    "e_rms_no_motion_baseline", "rom35_error_ratio_best", "rom_lqr_final_error_mm",
    "e_rms_noise_floor", "rom_lqr_pregain_only_error_mm", "reconstruction_worst_offset_pct",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("koopman") / "out"
    assert main(["run", "arm-koopman", "--quick", "--out", str(out), "--seed", "1"]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_summary(quick_run):
    out, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in REQUIRED:
        assert m[key] is not None, key
    assert m["pydmd_rel_diff"] < 1e-10 and m["pykoop_rel_diff"] < 1e-10
    # Even on the quick run's half minute of data, delays beat the state only on Robot 2.
    assert m["r2_delays_help"] is True
    assert m["fit_time_s"] > 0 and m["pipeline_time_s"] > 0
    assert summary["metrics"]["minutes_to_converge"]["paper"] == 1
    model = KoopmanModel.load(out / "robot1_koopman.npz")
    assert model.observables.delays == 2 and model.A.shape == (36, 36)
    assert np.isfinite(model.A).all()
    assert len(list(out.glob("*.png"))) == 8
    # Predicting no motion scores 1 on the Sec. 4.2.6 error by its definition.
    assert m["e_rms_no_motion_baseline"] == 1.0
    assert 0 < m["e_rms_noise_floor"] < 1  # the data move more than their noise
    assert 0 <= m["training_saturated_fraction"] <= 1
    # The best reduced model is no worse than the text's modal-coordinate one.
    assert m["rom35_error_ratio_best"] <= m["rom35_error_ratio"]
    report = (out / "report.md").read_text()
    assert "Where we differ" in report and "Fig. A.2" in report


def test_bad_params(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("minutes: [1, 50]\n")
    assert main(["run", "arm-koopman", "--quick", "--out", str(tmp_path / "o"), "--params",
                             str(params)]) == 2
    assert "minutes" in capsys.readouterr().err


def test_sec42_arm_must_be_in_the_arms_file(tmp_path, capsys):
    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    params = tmp_path / "p.yaml"
    params.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n"
                      "sec42_arm: helical\n")
    assert main(["run", "arm-koopman", "--quick", "--out", str(tmp_path / "o"), "--params",
                 str(params)]) == 2
    assert "sec42_arm 'helical'" in capsys.readouterr().err


def test_third_arm_end_to_end(tmp_path):
    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    params = tmp_path / "p.yaml"
    params.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\nsec42_arm: null\n"
                      "circle_amplitudes: {high: 0.5}\n")
    out = tmp_path / "out"
    assert main(["run", "arm-koopman", "--quick", "--out", str(out), "--params", str(params)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in ("robot3_erms_state_only", "robot3_delays_help", "robot3_modes_1_5hz_state_only",
                "erms_delay2_pct", "circle_deflection_high_deg", "rom35_error_ratio",
                "rom_lqr_final_error_mm", "sec42_training_saturated_fraction"):
        assert m[key] is not None, key
    assert not any(k.startswith(("r1_", "r2_")) for k in m)
    model = KoopmanModel.load(out / "robot3_koopman.npz")
    assert model.input_dim == 2 and model.state_dim == 6
