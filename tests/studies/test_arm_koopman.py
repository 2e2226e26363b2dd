import json

import numpy as np
import pytest

from controllers.koopman import KoopmanModel
from studies.cli import main

REQUIRED = [
    "erms_state_only_pct", "erms_delay2_pct", "erms_delay5_pct", "erms_delay10_pct",
    "delay_error_monotone_to_5", "monomial_best_gain_pct", "minutes_to_converge",
    "rom35_error_ratio", "fit_time_s", "pipeline_time_s", "pydmd_rel_diff", "pykoop_rel_diff",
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
    assert len(list(out.glob("*.png"))) == 5
    report = (out / "report.md").read_text()
    assert "Where we differ" in report and "Fig. A.2" in report


def test_bad_params(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("minutes: [1, 50]\n")
    assert main(["run", "arm-koopman", "--quick", "--out", str(tmp_path / "o"), "--params",
                             str(params)]) == 2
    assert "minutes" in capsys.readouterr().err


# A small third arm (four segments, one antagonistic pair) in its own arms file.
THIRD_ARM = """\
robot3:
  name: robot3
  length_cm: 30.0
  segment_count: 4
  body_diameter_cm: 3.0
  body_mass_g: 30.0
  muscles:
    - {angle_deg: 0.0, diameter_cm: 1.5}
    - {angle_deg: 180.0, diameter_cm: 1.5}
  antagonist_pairs: [[0, 1]]
  muscle_force_factor: 0.3
"""


def _bad_input(study, tmp_path, capsys, params_text, arms_text=None):
    if arms_text is not None:
        (tmp_path / "arms.yaml").write_text(arms_text)
    params = tmp_path / "p.yaml"
    params.write_text(params_text.format(arms=tmp_path / "arms.yaml"))
    out = tmp_path / "o"
    code = main(["run", study, "--quick", "--out", str(out), "--params", str(params)])
    err = capsys.readouterr().err.strip()
    assert not out.exists()
    return code, err


def test_unknown_key_in_arms_file(tmp_path, capsys):
    code, err = _bad_input("arm-koopman", tmp_path, capsys, "arms_file: {arms}\narms: [robot3]\n",
                           THIRD_ARM.replace("  segment_count: 4\n",
                                             "  segment_count: 4\n  stiffness: 3\n"))
    assert code == 2 and len(err.splitlines()) == 1
    assert "robot3.stiffness is not a parameter of ArmParams" in err


def test_missing_arms_file(tmp_path, capsys):
    code, err = _bad_input("arm-koopman", tmp_path, capsys, "arms_file: {arms}\n")
    assert code == 2 and len(err.splitlines()) == 1
    assert "arms_file" in err and "no such file" in err


def test_arms_file_without_a_needed_arm(tmp_path, capsys):
    code, err = _bad_input("arm-koopman", tmp_path, capsys, "arms_file: {arms}\n", THIRD_ARM)
    assert code == 2 and len(err.splitlines()) == 1
    assert "has no arm 'robot1'; it has: robot3" in err


def test_third_arm_end_to_end(tmp_path):
    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    params = tmp_path / "p.yaml"
    params.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n"
                      "circle_amplitudes: {high: 0.5}\n")
    out = tmp_path / "out"
    assert main(["run", "arm-koopman", "--quick", "--out", str(out), "--params", str(params)]) == 0
    m = {k: v["value"] for k, v in json.loads((out / "summary.json").read_text())["metrics"].items()}
    for key in ("robot3_erms_state_only", "robot3_delays_help", "robot3_modes_1_5hz_state_only",
                "erms_delay2_pct", "circle_deflection_high_deg", "rom35_error_ratio"):
        assert m[key] is not None, key
    assert not any(k.startswith(("r1_", "r2_")) for k in m)
    model = KoopmanModel.load(out / "robot3_koopman.npz")
    assert model.input_dim == 2 and model.state_dim == 6
