import json

from studies.cli import main

REQUIRED = ["catch_success_rate_dir1", "catch_success_rate_dir2", "throw_success_rate_bin1",
            "throw_success_rate_bin2", "throw_landing_error_mm_median", "throw_optimization_s",
            "throw_correction_iterations"]


def test_quick_catch_and_throw_run_end_to_end(tmp_path):
    out = tmp_path / "out"
    assert main(["run", "catch-throw", "--quick", "--out", str(out)]) == 0
    metrics = json.loads((out / "summary.json").read_text())["metrics"]
    for key in REQUIRED:
        assert key in metrics, key
    for key in REQUIRED[:4]:
        assert 0.0 <= metrics[key]["value"] <= 1.0
    assert metrics["throw_optimization_s"]["value"] > 0
    assert "Solve_Succeeded" in metrics["throw_optimization_s"]["note"]
    assert (out / "catch.html").exists() and (out / "catches.png").exists()
    assert (out / "throws.png").exists()


def test_a_swing_that_misses_the_workspace_is_rejected(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("catch_radius_m: 0.5\n")
    assert main(["run", "catch-throw", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "never enters the workspace" in capsys.readouterr().err


def test_a_bad_scenario_names_its_field(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("scenario: {arm: robot1, training_seeds: []}\n")
    assert main(["run", "catch-throw", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "scenario.training_seeds" in capsys.readouterr().err
