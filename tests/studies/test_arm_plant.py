import json

import numpy as np
import pytest

from studies.arm_plant.data import load_episode
from studies.cli import main

REQUIRED = [
    "r1_max_curvature_deg", "r2_max_curvature_deg", "r1_first_mode_hz", "r2_first_mode_hz",
    "r1_time_to_max_deflection_s", "r1_static_map_linear_r2", "r1_peak_tip_accel_mps2",
    "training_samples_5min", "rtf_robot1", "rtf_robot2",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("arm") / "out"
    assert main(["run", "arm-plant", "--quick", "--out", str(out), "--seed", "2"]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_summary(quick_run):
    _, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in REQUIRED:
        assert m[key] is not None, key
    assert abs(m["r1_max_curvature_deg"] - 110) < 15
    assert abs(m["r2_max_curvature_deg"] - 180) < 20
    assert 1 < m["r1_first_mode_hz"] < 5 and 1 < m["r2_first_mode_hz"] < 5
    assert m["r1_time_to_max_deflection_s"] < 0.5
    assert m["r1_static_map_linear_r2"] < 0.95  # sigmoidal: a straight line fits poorly
    assert m["r1_peak_tip_accel_mps2"] > 9.81
    assert m["training_samples_5min"] == 18000


def test_training_file_and_replay(quick_run):
    out, _ = quick_run
    episode, meta = load_episode(out / "training_robot1.npz")
    assert meta["seed"] == 2 and meta["arm"] == "robot1"
    assert episode["markers"].shape == (len(episode["time"]), 12)
    assert np.all(np.diff(episode["time"]) == pytest.approx(1 / 60))
    assert "<html" in (out / "training_replay.html").read_text().lower()
    assert len(list(out.glob("*.png"))) == 5


def test_bad_co_contraction(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("training:\n  co_contraction: sometimes\n")
    assert main(["run", "arm-plant", "--quick", "--out", str(tmp_path / "o"),
                 "--params", str(params)]) == 2
    assert "training.co_contraction" in capsys.readouterr().err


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
    code, err = _bad_input("arm-plant", tmp_path, capsys, "arms_file: {arms}\narms: [robot3]\n",
                           THIRD_ARM.replace("  segment_count: 4\n",
                                             "  segment_count: 4\n  stiffness: 3\n"))
    assert code == 2 and len(err.splitlines()) == 1
    assert "robot3.stiffness is not a parameter of ArmParams" in err


def test_missing_arms_file(tmp_path, capsys):
    code, err = _bad_input("arm-plant", tmp_path, capsys, "arms_file: {arms}\n")
    assert code == 2 and len(err.splitlines()) == 1
    assert "arms_file" in err and "no such file" in err


def test_arms_file_without_a_needed_arm(tmp_path, capsys):
    code, err = _bad_input("arm-plant", tmp_path, capsys, "arms_file: {arms}\n", THIRD_ARM)
    assert code == 2 and len(err.splitlines()) == 1
    assert "has no arm 'robot1'; it has: robot3" in err


def test_third_arm_end_to_end(tmp_path):
    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    params = tmp_path / "p.yaml"
    params.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n")
    out = tmp_path / "out"
    assert main(["run", "arm-plant", "--quick", "--out", str(out), "--params", str(params)]) == 0
    m = {k: v["value"] for k, v in json.loads((out / "summary.json").read_text())["metrics"].items()}
    for key in ("robot3_max_curvature_deg", "robot3_first_mode_hz", "robot3_static_map_linear_r2",
                "robot3_time_to_max_deflection_s", "rtf_robot3", "rtf_robot3_gaussian"):
        assert m[key] is not None, key
    assert not any(k.startswith(("r1_", "r2_")) for k in m)
    episode, meta = load_episode(out / "training_robot3.npz")
    assert meta["arm"] == "robot3"
    # Default markers: a backbone marker every third segment, at least two.
    assert episode["markers"].shape[1] == 6
    assert "robot3" in (out / "report.md").read_text().split("Where we differ")[1]
