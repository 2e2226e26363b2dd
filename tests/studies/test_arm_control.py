import json

import pytest

from studies.cli import main

REQUIRED = [
    "circle_rms_pct_radius_max", "circle_rms_mm", "peak_tip_speed_mps", "peak_tip_accel_mps2",
    "speed_to_length_per_s", "max_curvature_closed_loop_deg", "pregain_steady_state_improvement",
    "lqr_share_rises_with_frequency", "lqi_rms_ratio", "zero_delays_stable", "delays_needed",
    "training_minutes_needed", "disturbance_recovery_s", "moving_target_contact_fraction",
    "r2_circle_rms_pct_radius_max", "model_and_controller_build_s", "circle_yz_rms_mm_max",
    "r1_closed_loop_deflection_deg_max", "r2_closed_loop_deflection_deg_max",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("control") / "out"
    assert main(["run", "arm-control", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "summary.json").read_text())


def test_summary(quick_run):
    out, summary = quick_run
    m = {k: v["value"] for k, v in summary["metrics"].items()}
    for key in REQUIRED:
        assert key in m, key
    assert m["model_and_controller_build_s"] > 0
    # Even on the quick run's 48 s of training, the pregain lowers the steady error.
    assert m["pregain_steady_state_improvement"] > 1
    assert set(m["circle_rms_mm"]) == {"180mm_0.5Hz", "180mm_1.1Hz"}
    assert summary["metrics"]["peak_tip_speed_mps"]["paper"] == 1.52
    assert (out / "fastest_circle.html").exists() and (out / "diagram.dot").exists()
    assert len(list(out.glob("*.png"))) == 7
    # Robot 2 runs the whole circle grid (Fig. A.3 / Movie S5), not only the baselines.
    r2_note = summary["metrics"]["r2_circle_rms_pct_radius_max"]["note"]
    assert "2 circles at [0.5, 1.1] Hz" in r2_note
    # Robot 2's own controller is reported beside its first attempt, the dissertation's, and
    # its controller regulates the LED on a muscle, about 16 mm from the tip.
    for key in ("r2_first_attempt_circle_rms_pct_radius_max",
                "r2_first_attempt_circle_rms_pct_radius_slowest",
                "r2_model_plant_circle_rms_pct_radius_max", "r2_prediction_error_mm_fastest",
                "r2_beyond_training_error_mm_min"):
        assert key in m, key
    # The model's steady move against the plant's, near straight and bent: angles in [0, 180].
    for kind in ("mild", "bent"):
        assert 0 <= m[f"r2_model_move_angle_deg_{kind}"] <= 180
        assert m[f"r2_pregain_rest_error_mm_{kind}"] >= 0
    assert 10 < m["r2_tip_marker_offset_mm"] < 25
    assert "Baselines" in (out / "report.md").read_text()


def test_bad_params(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("improved: {r: -1.0}\n")
    assert main(["run", "arm-control", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "improved.r" in capsys.readouterr().err


def test_arms_come_from_the_parameters(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("arms: [robot1, robot9]\n")
    assert main(["run", "arm-control", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "robot9" in capsys.readouterr().err


def test_seeds_and_metric_keys_follow_the_arm_names():
    from studies.arm_control.study import metric_prefix, training_seeds

    # The first arm takes the stream's first words, the second the eighth: the seeds the
    # two-robot study always used, so cached episodes keep their keys.
    assert training_seeds(0, 0, 2) == [1369798745, 2153889110]
    assert training_seeds(0, 1, 1) == [3408867410]
    assert len(set(training_seeds(0, 2, 3) + training_seeds(0, 0, 2))) == 5
    assert (metric_prefix("robot1"), metric_prefix("robot2"), metric_prefix("arm3")) == (
        "", "r2_", "arm3_")


def test_robot2_design_parameters_are_checked():
    import dataclasses as dc

    from controllers.koopman_lqr import KoopmanLqrParams
    from studies.arm_control.params import Params, validate

    params = Params()
    validate(dc.replace(params, tip_map_degree={"robot2": 2},
                        arm_controllers={"robot2": KoopmanLqrParams(r=1.0)},
                        workspace_beyond_duty={"robot2": [[1.0, 0.0, 0.0]]}))
    with pytest.raises(ValueError, match="tip_map_degree.robot2"):
        validate(dc.replace(params, tip_map_degree={"robot2": 7}))
    with pytest.raises(ValueError, match="arm_controllers.robot2.r"):
        validate(dc.replace(params, arm_controllers={"robot2": KoopmanLqrParams(r=-1.0)}))
    with pytest.raises(ValueError, match="arm_controllers.robot2.training_minutes"):
        validate(dc.replace(params, arm_controllers={
            "robot2": KoopmanLqrParams(training_minutes=10.0)}))
    with pytest.raises(ValueError, match="workspace_beyond_duty.robot2"):
        validate(dc.replace(params, workspace_beyond_duty={"robot2": [[1.0, 0.0]]}))
    with pytest.raises(ValueError, match="workspace_beyond_duty.robot2"):
        validate(dc.replace(params, workspace_beyond_duty={"robot2": [[1.5, 0.0, 0.0]]}))
    good = {"mild": [[0.2, 0.0, 0.0], [0.35, 0.0, 0.0]], "bent": [[0.85, 0.0, 0.0],
                                                                [1.0, 0.0, 0.0]]}
    validate(dc.replace(params, gain_check_duty={"robot2": good}))
    for bad in ({"mild": good["mild"]}, {**good, "bent": [[0.85, 0.0, 0.0]] * 2},
                {**good, "mild": [[0.2, 0.0], [0.35, 0.0]]},
                {**good, "bent": [[0.85, 0.0, 0.0], [1.2, 0.0, 0.0]]}):
        with pytest.raises(ValueError, match="gain_check_duty.robot2"):
            validate(dc.replace(params, gain_check_duty={"robot2": bad}))


def test_training_levels_are_per_arm_and_checked():
    import dataclasses as dc

    from studies.arm_control.params import Params, validate
    from studies.arm_control.study import training_options

    params = Params(training_levels={"robot2": "sector"})
    validate(params)
    # Only the named arm's episodes change (and their cache keys); the rest keep theirs.
    assert training_options(params, "robot2")["levels"] == "sector"
    assert "levels" not in training_options(params, "robot1")
    with pytest.raises(ValueError, match="training_levels.robot2"):
        validate(dc.replace(params, training_levels={"robot2": "corners"}))
