"""arm-koopman's issue-20 prose (training, baselines, reduced models, Fig. 4.1 bottom) follows
the numbers: each test feeds values that contradict a sentence and checks that it changes."""

import dataclasses as dc

from studies.arm_koopman.params import Params
from studies.arm_koopman.text import differences
from tests.studies.test_arm_text import KOOPMAN

VALUES = dict(KOOPMAN, training_saturated_fraction=0.56, e_rms_full_model=0.973,
              e_rms_no_motion_baseline=1.0, rom35_error_ratio_best=4.6,
              rom_lqr_final_error_mm=45.0, rom_lqr_initial_error_mm=300.0,
              rom_lqr_saturated_fraction=0.6, rom_steady_tip_error_mm_median=150.0,
              rom_lqr_target_input_replay_error_mm=16.0,
              reconstruction_error_pct_length_max=28.0,
              reconstruction_cells_beating_no_motion=0.5)


def _with(**change):
    return dict(VALUES, **change)


def test_training_names_the_regime_and_reads_the_saturation():
    params = Params()
    text = differences(VALUES, params)
    assert "as the text ran them" in text and "56 % of the samples" in text
    assert "much of the record holds the arm" in text
    text = differences(_with(training_saturated_fraction=0.05), params)
    assert "the steps spread over the workspace" in text and "much of the record" not in text
    fixed = dc.replace(params, training=dc.replace(params.training, hold="fixed",
                                                   levels="pressure"))
    text = differences(VALUES, fixed)
    assert "A deviation from the text" in text and "of uniform steady pressure" in text
    assert "as the text ran them" not in text


def test_full_model_is_compared_with_standing_still():
    params = Params()
    text = differences(VALUES, params)
    assert "beats standing still, but by less than half" in text
    text = differences(_with(e_rms_full_model=1.2), params)
    assert "does no better than standing still" in text
    text = differences(_with(e_rms_full_model=0.3), params)
    assert "well beyond standing still" in text and "Robot 1's circles" not in text
    # Robot 1's circles, the other e_RMS with a no-motion baseline, are quoted beside a miss.
    text = differences(_with(erms_delay10_pct=1.1, erms_no_motion_pct=2.6), params)
    assert "0.42 of standing still's, so there the models do beat it" in text
    text = differences(_with(erms_delay10_pct=2.0, erms_no_motion_pct=2.6), params)
    assert "0.77 of standing still's." in text and "do beat it" not in text


def test_best_reduced_model_sentence_follows_its_ratio():
    params = Params()
    assert "35 modes do not carry the full model's prediction" in differences(VALUES, params)
    text = differences(_with(rom35_error_ratio_best=1.2), params)
    assert "close to the full model" in text and "do not carry" not in text


def test_step_floor_sentence_reads_how_many_samples_it_leaves_out():
    params = Params()
    text = differences(_with(e_rms_scored_fraction=1.0), params)
    assert "that leaves out none" in text and "every sample is scored" in text
    text = differences(_with(e_rms_scored_fraction=0.8), params)
    assert "that leaves out 20 % of the held-out half" in text and "leaves out none" not in text
    text = differences(VALUES, params)
    assert "how it handled them)." in text and "leaves out" not in text


def test_noise_floor_sentence_follows_the_floor():
    params = Params()
    text = differences(_with(e_rms_noise_floor=0.64), params)
    assert "would still score about 0.64" in text
    assert "no model reaches half of standing still's error" in text
    assert "1.52 times the floor" in text
    text = differences(_with(e_rms_noise_floor=0.25), params)
    assert "no model reaches half" not in text and "3.89 times the floor" in text
    assert "noise-free next pose" not in differences(VALUES, params)


def test_reduced_span_sentence_compares_with_pod():
    params = Params()
    text = differences(_with(rom35_span_miss_mm_median=13.4, rom35_pod_miss_mm_median=3.6), params)
    assert "misses the pose by a median 13.4 mm" in text and "3.6 mm" in text
    assert "the ranking, not the model's order" in text
    text = differences(_with(rom35_span_miss_mm_median=4.0, rom35_pod_miss_mm_median=3.6), params)
    assert "the model's order sets this error" in text and "the ranking" not in text
    assert "POD directions" not in differences(VALUES, params)


def test_reduced_lqr_sentence_follows_the_final_error_and_its_cause():
    params = Params()
    text = differences(VALUES, params)
    assert "leaves the tip marker 45 mm from it" in text and "60 % of the samples" in text
    assert "static operator of Sec. 4.3.5" in text
    assert "a median 150 mm from where the arm settled" in text
    assert "within 16 mm of the target" in text and "the miss is the controller's" in text
    text = differences(_with(rom_lqr_target_input_replay_error_mm=90.0), params)
    assert "90 mm away" in text and "the miss is the controller's" not in text
    text = differences(_with(rom_lqr_saturated_fraction=0.0, rom_steady_tip_error_mm_median=5.0),
                       params)
    assert "end of the duty range in" not in text
    assert "arm settled under" not in text
    text = differences(_with(rom_lqr_pregain_only_error_mm=61.0,
                             rom_pregain_input_rms_error=0.066), params)
    assert "alone (no feedback) leaves it 61 mm away, so the feedback takes off 16 mm" in text
    assert "an RMS of 0.07 duty" in text
    text = differences(_with(rom_lqr_pregain_only_error_mm=30.0), params)
    assert "does not help" in text and "takes off" not in text
    text = differences(_with(rom_lqr_final_error_mm=8.0, rom_lqr_pregain_only_error_mm=61.0),
                       params)
    assert "closely aligned with the target as in Fig. 4.1" in text
    assert "no feedback" not in text and "within 16 mm" not in text


def test_worst_cell_sentence_reads_its_offset_and_steady_maps():
    params = Params()
    worst = dict(reconstruction_worst_offset_pct=26.0, reconstruction_worst_steady_map_pct=32.2,
                 reconstruction_worst_affine_fit_pct=32.0)
    text = differences(_with(**worst), params)
    assert "26 % of the arm length, most of it" in text
    assert "the same: on these steps no model linear" in text
    text = differences(_with(**dict(worst, reconstruction_worst_offset_pct=5.0)), params)
    assert "most of it" not in text
    text = differences(_with(**dict(worst, reconstruction_worst_steady_map_pct=45.0)), params)
    assert "the same:" not in text and "steady map is worse than the best affine one" in text
    assert "the time-mean error" not in differences(VALUES, params)


def test_fig_a2_cells_are_compared_with_holding_still():
    params = Params()
    text = differences(VALUES, params)
    assert "28 % of the arm length" in text and "in 50 % of the cells holding the arm" in text
    text = differences(_with(reconstruction_cells_beating_no_motion=1.0), params)
    assert "beats holding the arm still in every cell" in text
