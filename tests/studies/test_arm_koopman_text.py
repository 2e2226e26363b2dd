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


def test_reduced_lqr_sentence_follows_the_final_error_and_its_cause():
    params = Params()
    text = differences(VALUES, params)
    assert "leaves the tip 45 mm from it" in text and "60 % of the samples" in text
    assert "a median 150 mm from where the arm settled" in text
    assert "within 16 mm of the target" in text and "the miss is the model's" in text
    text = differences(_with(rom_lqr_target_input_replay_error_mm=90.0), params)
    assert "leaves the tip\n90 mm away" not in text and "90 mm away" in text
    assert "the miss is the model's" not in text
    text = differences(_with(rom_lqr_saturated_fraction=0.0, rom_steady_tip_error_mm_median=5.0),
                       params)
    assert "end of the duty range in" not in text
    assert "where the arm settled" not in text
    text = differences(_with(rom_lqr_final_error_mm=8.0), params)
    assert "closely aligned with the target as in Fig. 4.1" in text
    assert "where the arm settled" not in text


def test_fig_a2_cells_are_compared_with_holding_still():
    params = Params()
    text = differences(VALUES, params)
    assert "28 % of the arm length" in text and "in 50 % of the cells holding the arm" in text
    text = differences(_with(reconstruction_cells_beating_no_motion=1.0), params)
    assert "beats holding the arm still in every cell" in text
