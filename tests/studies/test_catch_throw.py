import json

import pytest

from studies.catch_throw.study import _Run
from studies.catch_throw.text import differences
from studies.cli import main

REQUIRED = ["catch_success_rate_dir1", "catch_success_rate_dir2", "catch_baseline_success_rate",
            "catch_pivot_error_mm_median", "catch_ball_arm_contact_trials",
            "catch_struck_in_view_trials", "throw_bins",
            "throw_reach_bound_m", "throw_first_attempt_success_rate",
            "throw_success_rate_after_corrections", "throw_corrections_max",
            "throw_klqr_tracking_success_rate", "throw_optimization_s"]
RATES = ["catch_success_rate_dir1", "catch_success_rate_dir2", "catch_baseline_success_rate",
         "throw_first_attempt_success_rate", "throw_success_rate_after_corrections"]


def test_quick_catch_and_throw_run_end_to_end(tmp_path):
    out = tmp_path / "out"
    # Two of the four bins keep the test short; the study's own --quick throws into all four.
    params = tmp_path / "p.yaml"
    params.write_text("bins: [[0.30, 0.0], [0.0, -0.30]]\n")
    assert main(["run", "catch-throw", "--quick", "--out", str(out), "--params",
                 str(params)]) == 0
    metrics = json.loads((out / "summary.json").read_text())["metrics"]
    for key in REQUIRED:
        assert key in metrics, key
    for key in RATES:
        assert 0.0 <= metrics[key]["value"] <= 1.0, key
    assert metrics["throw_bins"]["value"] == 2
    assert metrics["throw_reach_bound_m"]["value"] > 0.45
    assert metrics["throw_optimization_s"]["value"] > 0
    assert "Solve_Succeeded" in metrics["throw_optimization_s"]["note"]
    for name in ("catch.html", "catches.png", "throws.png", "reach.png"):
        assert (out / name).exists(), name


def test_a_swing_let_go_in_view_is_rejected(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("swing_deg: [10.0, 20.0]\n")
    assert main(["run", "catch-throw", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "out of view" in capsys.readouterr().err


def test_a_bad_scenario_names_its_field(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("scenario: {arm: robot1, training_seeds: []}\n")
    assert main(["run", "catch-throw", "--quick", "--out", str(tmp_path / "o"), "--params",
                str(params)]) == 2
    assert "scenario.training_seeds" in capsys.readouterr().err


PARAMS = _Run.default_params()
MET = {"catch_success_rate_dir1": 0.9, "catch_success_rate_dir2": 0.85,
       "catch_baseline_success_rate": 0.4, "catch_pivot_error_mm_median": 4.0,
       "catch_ball_arm_contact_trials": 0, "catch_struck_in_view_trials": 0,
       "catch_pivot_error_struck_mm_median": None,
       "catch_miss_tracking_error_mm_median": 60.0,
       "catch_miss_prediction_error_mm_median": 10.0, "throw_bins": 4,
       "throw_reach_bound_m": 2.0, "throw_first_attempt_success_rate": 0.6,
       "throw_first_miss_mm_median": 40.0, "throw_release_velocity_error_mps_median": 0.1,
       "throw_success_rate_after_corrections": 0.9, "throw_corrections_max": 2,
       "throw_klqr_tracking_success_rate": 0.75,
       "throw_retrained_first_attempt_success_rate": 0.5,
       "throw_first_range_ratio_median": 1.3,
       "throw_open_loop_first_attempt_success_rate": 0.25,
       "throw_open_loop_first_miss_mm_median": 240.0,
       "throw_open_loop_release_velocity_error_mps_median": 0.5,
       "throw_open_loop_first_range_ratio_median": 1.6,
       "throw_retrained_open_loop_first_attempt_success_rate": 0.0,
       "catch_clear_approach_trials": 20, "catch_struck_before_magnet_trials": 2,
       "catch_baseline_struck_before_magnet_trials": 12,
       "catch_free_prediction_error_mm_median": 4.0}


def text(**changes):
    return differences({**MET, **changes}, PARAMS)


def test_the_catch_prose_follows_the_rates_and_the_baseline():
    met = text()
    assert "meeting the 80% goal in both" in met and "fewer than the intercept" in met
    short = text(catch_success_rate_dir2=0.5, catch_baseline_success_rate=0.8)
    assert "30% short of the 80% goal in the weaker direction" in short
    assert "catches more (80%, 10% above the intercept)" in short
    assert "catches as many (70%)" in text(catch_success_rate_dir2=0.5,
                                           catch_baseline_success_rate=0.7)
    assert "meeting" not in short.split("**Throw.**")[0]
    assert "None of the" in text(catch_success_rate_dir1=0.0, catch_success_rate_dir2=0.0)


def test_the_catch_prose_follows_the_approach_and_the_free_prediction():
    met = text()
    assert "Every swing had a point where the ball reaches the magnet first" in met
    assert "in 2 of the 20 intercepts, against 12 with the tip held still" in met
    assert "as often as" in text(catch_baseline_struck_before_magnet_trials=2)
    assert "more often than" in text(catch_baseline_struck_before_magnet_trials=1)
    some = text(catch_clear_approach_trials=14)
    assert "14 of the 20 swings had a point" in some and "Every swing" not in some
    assert "prediction is 4.0 mm off it" in met
    assert "a large part of the 3 cm" in text(catch_free_prediction_error_mm_median=20.0)
    # A miss's ball far beyond the free prediction's error was knocked off its swing.
    knocked = text(catch_miss_tracking_error_mm_median=5.0,
                   catch_miss_prediction_error_mm_median=40.0)
    assert "knocked off its swing" in knocked
    assert "prediction's error more than" in text(catch_miss_tracking_error_mm_median=5.0,
                                                  catch_free_prediction_error_mm_median=8.0)


def test_the_catch_prose_blames_what_was_measured():
    assert "tracking error more than the prediction's" in text()
    flipped = text(catch_miss_tracking_error_mm_median=5.0,
                   catch_free_prediction_error_mm_median=None)
    assert "prediction's error more than the arm's tracking" in flipped
    assert "struck" in text(catch_ball_arm_contact_trials=3)
    assert "struck the waiting arm" in text(catch_ball_arm_contact_trials=3,
                                            catch_struck_in_view_trials=2)
    assert "waiting arm" not in text(catch_ball_arm_contact_trials=3,
                                     catch_struck_in_view_trials=0)
    assert "In no catch" in text()
    assert "well inside the 3 cm capture radius" in text()
    assert "a large part of the 3 cm" in text(catch_pivot_error_mm_median=20.0)
    assert "more than the 3 cm" in text(catch_pivot_error_mm_median=40.0)
    worse = text(catch_pivot_error_struck_mm_median=80.0)
    assert "After a strike it lies 80.0 mm off" in worse
    assert "fixed less well than a free one" in worse
    assert "as well fixed" in text(catch_pivot_error_struck_mm_median=5.0)
    assert "After a strike" not in text(catch_pivot_error_struck_mm_median=None)


def test_the_throw_prose_follows_the_bound_and_the_rates():
    met = text()
    assert "rules out no bin" in met and "meeting the 50% goal" in met
    assert "Koopman-LQR tracks that path" in met and "a deviation" in met
    short = text(throw_first_attempt_success_rate=0.25, throw_success_rate_after_corrections=0.5,
                 throw_reach_bound_m=0.4)
    assert "25% short of the 50% goal" in short and "30% short of the 80% goal" in short
    assert "missing by 40 mm" in short and "0.10 m/s off" in short
    assert "2 bins lie beyond it" in short and "rules out no bin" not in short
    assert "No throw into bins 1, 2 landed" in text(throw_success_rate_bin1=0.0,
                                                    throw_success_rate_bin2=0.0,
                                                    throw_success_rate_bin3=1.0)
    assert "No throw into" not in text(throw_success_rate_bin1=0.5)
    assert "worse than the step-trained model" in met
    assert "better than the step-trained model" in text(
        throw_retrained_first_attempt_success_rate=0.75)
    assert "Retraining the model on throw-like data was not run" in text(
        throw_retrained_first_attempt_success_rate=None)


def test_the_throw_prose_sets_the_tracked_throws_against_the_same_plans_open_loop():
    met = text()
    assert "the same first plans land 25%, fewer than tracked" in met
    assert "miss by 240 mm" in met and "0.50 m/s off the plan's (the tracking brings it" in met
    assert "Open loop they come down 1.60 times" in met
    worse = text(throw_open_loop_first_attempt_success_rate=0.75,
                 throw_open_loop_release_velocity_error_mps_median=0.05)
    assert "land 75%, more than tracked" in worse and "brings it no closer" in worse
    assert "as many as tracked" in text(throw_open_loop_first_attempt_success_rate=0.6)
    assert "was not run here" in text(throw_open_loop_first_attempt_success_rate=None)
    assert "more than the step-trained model's open loop" in text(
        throw_retrained_open_loop_first_attempt_success_rate=0.5)
    assert "fewer than the step-trained model's open loop" in text()


def test_the_throw_prose_says_whether_first_throws_overshoot():
    assert "They come down 1.30 times the bin's distance out" in text()
    short = text(throw_first_range_ratio_median=0.7, throw_open_loop_first_range_ratio_median=0.8)
    assert "falls short" in short and "overshoot" not in short
    level = text(throw_first_range_ratio_median=1.02,
                 throw_open_loop_first_range_ratio_median=None)
    assert "on range, 1.02 times" in level and "overshoot" not in level
    assert "They come down" not in text(throw_first_range_ratio_median=None)
    assert "times the bin's distance" not in text(throw_first_range_ratio_median=None,
                                                  throw_open_loop_first_range_ratio_median=None)


@pytest.mark.parametrize("key", sorted(MET))
def test_a_missing_number_leaves_its_claim_out(key):
    assert isinstance(text(**{key: None}), str)
