"""The four arm studies' "where we differ" prose follows the numbers it sits next to.

Each test feeds metrics that contradict a claim the reports used to print
whatever the numbers, and checks that the sentence changes with them.
"""

import dataclasses as dc

import pytest

from studies.arm_control.params import Params as ControlParams
from studies.arm_control.text import differences as control_text
from studies.arm_koopman.params import Params as KoopmanParams
from studies.arm_koopman.text import differences as koopman_text
from studies.arm_plant.params import Params as PlantParams
from studies.arm_plant.text import differences as plant_text
from studies.catch_throw.params import Params as CatchParams
from studies.catch_throw.text import differences as catch_text

PLANT = dict(r1_max_curvature_deg=109.5, r2_max_curvature_deg=180.2, r1_static_map_linear_r2=0.9,
             r1_first_mode_hz=4.53, r2_first_mode_hz=1.24, r1_time_to_max_deflection_s=0.16,
             r2_time_to_max_deflection_s=0.46, r1_peak_tip_accel_mps2=132.0)

KOOPMAN = dict(
    r2_erms_state_only=5.16, r2_erms_best_monomial=6.49, r2_erms_delay10=1.81,
    erms_state_only_pct=6.03, erms_delay2_pct=10.9, erms_delay5_pct=8.33, erms_delay10_pct=10.7,
    delay_error_monotone_to_5=False, monomial_best_gain_pct=-42.9, minutes_to_converge=1.0,
    rom35_error_ratio=30.2, rom35_lsq_error_ratio=5.73, rom35_state_reconstruction_pct=183.0,
    rom35_mode_matrix_condition=3.09e3, reconstruction_amplitude_ratio_fastest=0.84,
    model_straight_tip_height_error_cm=22.8, fit_time_s=0.005, pipeline_time_s=0.007)

CONTROL = dict(
    circle_rms_pct_radius_max=40.0, improved_circle_rms_pct_radius_max=20.0,
    peak_tip_speed_mps=1.6, peak_tip_accel_mps2=12.0, speed_to_length_per_s=3.6,
    max_curvature_closed_loop_deg=72.0, lqr_share_rises_with_frequency=True,
    pregain_steady_state_improvement=2.2, lqi_rms_ratio=1.5, linearization_lqr_stable=False,
    zero_delays_stable=False, delays_needed=2, training_minutes_needed=5.0,
    pointing_jitter_mm=1.3, zero_delays_jitter_mm=3.4, r2_circle_rms_pct_radius_max=80.0,
    moving_target_contact_fraction=0.6, r2_moving_target_contact_fraction=0.3,
    first_mode_hz=4.53, r2_first_mode_hz=1.24)

CATCH = dict(
    catch_success_rate_dir1=0.5, catch_success_rate_dir2=0.25, catch_time_median_dir1_s=1.2,
    catch_tip_speed_median_dir1_mps=0.05, catch_tip_speed_median_dir2_mps=0.08,
    catch_baseline_success_rate=0.5, catch_pivot_error_mm_median=4.0,
    catch_ball_arm_contact_trials=1, catch_miss_tracking_error_mm_median=80.0,
    catch_miss_prediction_error_mm_median=9.0, throw_bins=4, throw_reach_bound_m=2.0,
    throw_first_attempt_success_rate=0.25, throw_first_miss_mm_median=120.0,
    throw_release_velocity_error_mps_median=0.5, throw_success_rate_after_corrections=0.75,
    throw_corrections_max=2, throw_klqr_tracking_success_rate=0.25,
    throw_retrained_first_attempt_success_rate=0.0)


def _with(base, **changes):
    return {**base, **changes}


# arm-plant ------------------------------------------------------------------

def test_plant_curvature_follows_the_fit():
    params = PlantParams()
    assert "no longer holds" not in plant_text(PLANT, params)
    text = plant_text(_with(PLANT, r1_max_curvature_deg=72.0), params)
    assert "Robot 1 72 deg against the stated 110" in text and "no longer holds" in text


def test_plant_modes_and_speed_follow_the_numbers():
    params = PlantParams()
    assert "both within the 1-5 Hz" in plant_text(PLANT, params)
    text = plant_text(_with(PLANT, r1_first_mode_hz=8.0, r2_time_to_max_deflection_s=0.7,
                            r1_peak_tip_accel_mps2=5.0), params)
    assert "within the 1-5 Hz" not in text and "outside the 1-5 Hz" in text
    assert "under the text's 0.5 s" not in text and "Robot 2 is slower" in text
    assert "below the text's 11.6" in text and "uncontrolled full step" not in text


def test_plant_static_map_sigmoid_only_when_the_fit_is_poor():
    params = PlantParams()
    assert "the sigmoid of Fig. 4.8C" in plant_text(PLANT, params)
    text = plant_text(_with(PLANT, r1_static_map_linear_r2=0.99), params)
    assert "flat at both ends" not in text and "nearly linear" in text


def test_plant_regulator_map_is_called_linear_only_when_a_line_fits():
    params = PlantParams()
    text = plant_text(_with(PLANT, r1_static_map_linear_r2=0.99,
                            r1_static_map_linear_r2_flow_pair=0.94), params)
    assert "under its pressure regulators (App. A) the map is nearly linear" in text
    assert "R^2 = 0.940, further from a line" in text
    text = plant_text(_with(PLANT, r1_static_map_linear_r2=0.9,
                            r1_static_map_linear_r2_flow_pair=0.97), params)
    assert "nearly linear" not in text and "although its pressure regulators" in text
    assert "no further from a line" in text


def test_plant_valves_name_the_model_in_use():
    params = PlantParams()
    text = plant_text(_with(PLANT, valve_model="regulator"), params)
    assert "runs on proportional pressure regulators" in text
    assert "Valves" not in plant_text(PLANT, params)


def test_plant_self_contact_and_largest_bend_follow_the_numbers():
    params = PlantParams()
    held = _with(PLANT, self_penetration_mm_max=0.2, r2_max_curvature_any_input_deg=185.0,
                 r2_min_tip_distance_over_length=0.62)
    text = plant_text(held, params)
    assert "overlap at most 0.20 mm" in text and "does not pass through" in text
    assert "at most 185 deg, within" in text and "0.62 of its length" in text
    text = plant_text(_with(held, self_penetration_mm_max=12.0,
                            r2_max_curvature_any_input_deg=358.0), params)
    assert "does not pass through" not in text and "up to 12.0 mm, more than the 1 mm" in text
    assert "within the text's" not in text and "past the text's" in text
    # PLANT's one-muscle bend is 180 deg: at 185 deg the other muscles add little (a strap).
    assert "one muscle alone bends it 180 deg, so the other muscles add little" in \
        plant_text(held, params)
    text = plant_text(_with(held, r2_max_curvature_any_input_deg=120.0), params)
    assert "short of the text's" in text and "within the text's" not in text
    text = plant_text(_with(held, r2_max_curvature_any_input_deg=250.0), params)
    assert "the muscles together fold it further than one does" in text
    assert "add little" not in text


def test_plant_valves_quote_the_arms_regulator():
    params = PlantParams()
    text = plant_text(_with(PLANT, valve_model="regulator"), params)
    assert "modelled from 1 to 200 kPa with a 10 ms lag" in text


def test_plant_names_a_third_arm(tmp_path):
    arms = tmp_path / "arms.yaml"
    arms.write_text("robot3:\n  name: robot3\n  segment_count: 4\n"
                    "  muscles: [{angle_deg: 0.0}]\n")
    values = dict(robot3_max_curvature_deg=60.0, robot3_first_mode_hz=3.0,
                  robot3_time_to_max_deflection_s=0.1, robot3_peak_tip_accel_mps2=50.0)
    text = plant_text(values, PlantParams(arms_file=str(arms), arms=["robot3"]))
    assert "robot3 bends 60 deg" in text and "states no curvature" in text
    assert "Robot 1" not in text.split("**Valves.**")[0]


# arm-koopman ----------------------------------------------------------------

def test_koopman_no_floor_claim_when_the_state_only_wins():
    params = KoopmanParams()
    text = koopman_text(KOOPMAN, params)
    assert "2 delays already reach the floor" not in text
    assert "delays do not help at all: the state only is best" in text


def test_koopman_floor_claim_when_two_delays_are_best():
    params = KoopmanParams()
    text = koopman_text(_with(KOOPMAN, erms_state_only_pct=12.0, erms_delay2_pct=6.0,
                              erms_delay5_pct=6.1, erms_delay10_pct=6.2), params)
    assert "2 delays already reach the floor" in text
    text = koopman_text(_with(KOOPMAN, erms_state_only_pct=12.0, erms_delay2_pct=9.0,
                              erms_delay5_pct=6.0, delay_error_monotone_to_5=True), params)
    assert "falls with every delay up to 5, as in the dissertation" in text


def test_koopman_robot2_sweep_follows_the_numbers():
    params = KoopmanParams()
    assert "delays help and monomials do not, as in the dissertation" in koopman_text(
        KOOPMAN, params)
    text = koopman_text(_with(KOOPMAN, r2_erms_delay10=7.0), params)
    assert "10 delays raise e_RMS" in text and "the dissertation found that delays help" in text


def test_koopman_reconstruction_and_minutes_follow_the_numbers():
    params = KoopmanParams()
    text = koopman_text(KOOPMAN, params)
    assert "22.8 cm too high" in text and "miss part of the swing" in text
    assert "5-delay error settles" in text and "may still be falling" not in text
    text = koopman_text(_with(KOOPMAN, model_straight_tip_height_error_cm=-5.0,
                              reconstruction_amplitude_ratio_fastest=1.3,
                              minutes_to_converge=10.0), params)
    assert "5.0 cm too low" in text and "overshoot the swing" in text
    assert "may still be falling" in text


def test_koopman_reduced_model_reason_needs_an_ill_conditioned_v():
    params = KoopmanParams()
    assert "condition number is 3.1e+03" in koopman_text(KOOPMAN, params)
    text = koopman_text(_with(KOOPMAN, rom35_mode_matrix_condition=50.0,
                              rom35_lsq_error_ratio=40.0), params)
    assert "still cancel" not in text and "only 50" in text and "does not help" in text


def test_koopman_timing_counts_the_samples_it_used():
    quick = dc.replace(KoopmanParams(), robot1_training_episodes=1,
                       training=dc.replace(KoopmanParams().training, steps=8, hold_s=3.0))
    assert "1,440 samples of 12 marker coordinates" in koopman_text(KOOPMAN, quick)
    assert "18,000 samples" in koopman_text(KOOPMAN, KoopmanParams())


# arm-control ----------------------------------------------------------------

def test_control_jitter_words_follow_the_measured_jitter():
    text = control_text(CONTROL, ControlParams())
    assert "centimetres" not in text and "jitters by 1.3 mm" in text
    assert "jitters by 3.4 mm" in text
    text = control_text(_with(CONTROL, zero_delays_jitter_mm=25.0), ControlParams())
    assert "jitters by centimetres (2.5 cm)" in text


def test_control_no_jitter_claim_without_a_jitter():
    values = {k: v for k, v in CONTROL.items() if "jitter" not in k}
    assert "jitter" not in control_text(values, ControlParams())


def test_control_deflection_is_compared_with_110_deg():
    text = control_text(CONTROL, ControlParams())
    assert "72 deg" in text and "more than here" in text
    assert "as here" in control_text(_with(CONTROL, max_curvature_closed_loop_deg=141.0),
                                     ControlParams())


def test_control_improved_reference_and_robot2_follow_the_numbers():
    params = ControlParams()
    text = control_text(CONTROL, params)
    assert "brings that down to 20 %" in text and "worse than Robot 1's 40 %" in text
    text = control_text(_with(CONTROL, improved_circle_rms_pct_radius_max=60.0,
                              r2_circle_rms_pct_radius_max=30.0), params)
    assert "brings that down" not in text and "does worse here: 60 %" in text
    assert "no worse than Robot 1's" in text


def test_control_diverged_worst_case_is_not_a_number():
    text = control_text(_with(CONTROL, circle_rms_pct_radius_max=None), ControlParams())
    assert "has no worst-case error" in text and "at worst" not in text


def test_control_zero_delays_and_pregain_follow_the_numbers():
    params = ControlParams()
    assert "Zero delays do not hold the arm, as in" in control_text(CONTROL, params)
    text = control_text(_with(CONTROL, zero_delays_stable=True,
                              pregain_steady_state_improvement=0.9, lqi_rms_ratio=0.5), params)
    assert "Zero delays hold the arm, unlike" in text and "holds it;" not in text
    assert "the pregain does not lower it" in text and "better than the pregain" in text


# catch-throw ----------------------------------------------------------------

def test_catch_waits_only_when_something_was_caught_slowly():
    params = CatchParams()
    assert "waits there" in catch_text(CATCH, params)
    nothing = _with(CATCH, catch_success_rate_dir1=0.0, catch_success_rate_dir2=0.0,
                    catch_tip_speed_median_dir1_mps=None, catch_tip_speed_median_dir2_mps=None)
    text = catch_text(nothing, params)
    assert "waits there" not in text and "Nothing was caught" in text
    assert "None of the 10 swings per direction is caught" in text
    fast = catch_text(_with(CATCH, catch_tip_speed_median_dir1_mps=0.9), params)
    assert "waits there" not in fast and "still moving" in fast


def test_throw_follows_the_numbers():
    params = CatchParams()
    text = catch_text(CATCH, params)
    assert "25% short of the 50% goal" in text and "5% short of the 80% goal" in text
    met = catch_text(_with(CATCH, throw_first_attempt_success_rate=0.5,
                           throw_success_rate_after_corrections=0.8), params)
    assert "meeting the 50% goal" in met and "meeting the 80% goal" in met


@pytest.mark.parametrize("text, params", [(plant_text, PlantParams()),
                                          (koopman_text, KoopmanParams()),
                                          (control_text, ControlParams()),
                                          (catch_text, CatchParams())])
def test_empty_metrics_give_only_unconditional_bullets(text, params):
    out = text({}, params)
    assert "None" not in out and "nan" not in out


# The templates: a name a template does not define raises (StrictUndefined), so
# each test opens the branches that a metric the run did not produce takes.

def _each_missing(base, *, nan=False):
    """``base`` with each metric in turn left out, None (and NaN if ``nan``)."""
    for key in base:
        rest = {k: v for k, v in base.items() if k != key}
        yield rest
        yield {**rest, key: None}
        if nan:
            yield {**rest, key: float("nan")}


def test_plant_template_renders_with_any_metric_missing(tmp_path):
    arms = tmp_path / "arms.yaml"
    # The other valve model than the default regulators.
    arms.write_text("robot1:\n  name: robot1\n  segment_count: 4\n  valve: flow_pair\n"
                    "  muscles: [{angle_deg: 0.0}]\n")
    # With the valve, map, self-contact and grid metrics of issue 20.
    full = _with(PLANT, valve_model="regulator", r1_static_map_linear_r2_flow_pair=0.94,
                 r2_static_map_linear_r2=0.99, self_penetration_mm_max=0.1,
                 r2_max_curvature_any_input_deg=189.0, r2_min_tip_distance_over_length=0.62)
    for params in (PlantParams(), PlantParams(arms_file=str(arms), arms=["robot1"])):
        for values in _each_missing(full):
            assert "None" not in plant_text(values, params)


def test_koopman_template_renders_with_any_metric_missing():
    for values in _each_missing(KOOPMAN):
        assert "None" not in koopman_text(values, KoopmanParams())


def test_control_template_renders_with_any_metric_missing():
    duty = dc.replace(ControlParams(), training=dc.replace(ControlParams().training,
                                                           levels="duty"))
    for params in (ControlParams(), duty):
        for values in _each_missing(CONTROL, nan=True):
            assert "None" not in control_text(values, params)


def test_catch_template_renders_with_any_metric_missing():
    for values in _each_missing(CATCH, nan=True):
        text = catch_text(values, CatchParams())
        assert "None" not in text and "nan" not in text
