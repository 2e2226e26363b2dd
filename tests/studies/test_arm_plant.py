import json

import numpy as np
import pytest

from studies.arm_plant.data import load_episode
from studies.cli import main
from tests.studies.arm_inputs import THIRD_ARM

REQUIRED = [
    "r1_max_curvature_deg", "r2_max_curvature_deg", "r1_first_mode_hz", "r2_first_mode_hz",
    "r1_time_to_max_deflection_s", "r1_static_map_linear_r2", "r1_peak_tip_accel_mps2",
    "training_samples_5min", "rtf_robot1", "rtf_robot2", "valve_model",
    "r2_static_map_linear_r2", "r1_static_map_linear_r2_flow_pair", "self_penetration_mm_max",
    "r2_max_curvature_any_input_deg", "r2_min_tip_distance_over_length",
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
    # Under the regulators (App. A) the static map is nearly linear; the flow
    # valves of Sec. 4.2.4 bend it further from a line.
    assert m["valve_model"] == "regulator"
    assert m["r1_static_map_linear_r2_flow_pair"] < m["r1_static_map_linear_r2"]
    # Issue 20's acceptance: no passing through itself, "approximately 180 deg".
    assert m["self_penetration_mm_max"] <= 1.0
    assert m["r2_max_curvature_any_input_deg"] <= 200.0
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


def test_grid_arms_must_be_studied(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("arms: [robot1]\n")
    assert main(["run", "arm-plant", "--quick", "--out", str(tmp_path / "o"),
                 "--params", str(params)]) == 2
    assert "grid_arms" in capsys.readouterr().err


def test_bad_co_contraction(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("training:\n  co_contraction: sometimes\n")
    assert main(["run", "arm-plant", "--quick", "--out", str(tmp_path / "o"),
                 "--params", str(params)]) == 2
    assert "training.co_contraction" in capsys.readouterr().err


def test_third_arm_end_to_end(tmp_path):
    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    params = tmp_path / "p.yaml"
    params.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n"
                      "grid_arms: [robot3]\n")
    out = tmp_path / "out"
    assert main(["run", "arm-plant", "--quick", "--out", str(out), "--params", str(params)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in ("robot3_max_curvature_deg", "robot3_first_mode_hz", "robot3_static_map_linear_r2",
                "robot3_time_to_max_deflection_s", "rtf_robot3", "rtf_robot3_gaussian",
                "robot3_max_curvature_any_input_deg", "robot3_static_map_linear_r2_flow_pair"):
        assert m[key] is not None, key
    assert not any(k.startswith(("r1_", "r2_")) for k in m)
    episode, meta = load_episode(out / "training_robot3.npz")
    assert meta["arm"] == "robot3"
    # Default markers: a backbone marker every third segment, at least two.
    assert episode["markers"].shape[1] == 6
    assert "robot3" in (out / "report.md").read_text().split("Where we differ")[1]
