"""arm-control's workspace tour and Fig. A.3 measures, and the prose that quotes them."""

import numpy as np
import pytest

from controllers.arm_tasks import LoopRecord, workspace_holds, workspace_tour, yz_rms_mm
from controllers.arm_tasks.evaluation import CircleRun
from studies.arm_control.params import Params
from studies.arm_control.text import differences

RATE = 60.0


def bent_markers(angles_deg):
    """Two markers per sample whose tangent makes ``angles_deg`` with -z."""
    a = np.radians(np.asarray(angles_deg, dtype=float))
    tip = np.stack([np.sin(a), np.zeros_like(a), -np.cos(a)], axis=1)
    return np.concatenate([np.zeros_like(tip), tip], axis=1)


def training_record(angles_deg):
    angles = np.asarray(angles_deg, dtype=float)
    tip = np.stack([0.1 * np.arange(len(angles)), np.zeros(len(angles)), -0.4 + 0 * angles], 1)
    return {"tip": tip, "markers": bent_markers(angles), "settled": np.ones(len(angles), bool)}


def test_tour_runs_from_the_least_to_the_most_bent_settled_pose():
    rec = training_record([50.0, 5.0, 120.0, 80.0, 31.0])
    rec["settled"][2] = False  # 120 deg never settled: not a target
    ref, last, angles = workspace_tour([rec], targets=3, hold_s=2.0, ramp_s=0.5, rate_hz=RATE)
    np.testing.assert_allclose(angles, [5.0, 50.0, 80.0])
    per, move = int(2.0 * RATE), int(0.5 * RATE)
    assert len(ref) == 3 * per + 2 * move and last.sum() == 3 * int(RATE)
    # Each hold sits on its training tip; the ramps run between them.
    np.testing.assert_allclose(ref[per - 1], rec["tip"][1])
    np.testing.assert_allclose(ref[-1], rec["tip"][3])
    assert 0.0 < ref[per + move // 2, 0] < 0.1  # halfway from the 5 deg tip to the 50 deg one
    with pytest.raises(ValueError, match="targets"):
        workspace_tour([rec], targets=1, hold_s=2.0, ramp_s=0.5, rate_hz=RATE)
    with pytest.raises(ValueError, match="hold_s"):
        workspace_tour([rec], targets=2, hold_s=0.5, ramp_s=0.5, rate_hz=RATE)
    unsettled = {**rec, "settled": np.zeros(5, bool)}
    with pytest.raises(ValueError, match="settled samples"):
        workspace_tour([unsettled], targets=2, hold_s=2.0, ramp_s=0.5, rate_hz=RATE)


def test_holds_read_the_angle_and_error_and_count_only_reached_targets():
    rec = training_record([10.0, 90.0, 150.0])
    ref, last, angles = workspace_tour([rec], targets=3, hold_s=1.0, ramp_s=0.0, rate_hz=RATE)
    # The loop reaches the first two targets but holds the third 50 mm off, at 120 deg.
    tip = ref.copy()
    tip[-int(RATE):, 2] += 0.05
    held = np.repeat([10.0, 90.0, 120.0], int(RATE))
    run = LoopRecord(tip=tip, markers=bent_markers(held))
    h = workspace_holds(run, ref, last, angles)
    np.testing.assert_allclose(h.angle_deg, [10.0, 90.0, 120.0], atol=1e-6)
    np.testing.assert_allclose(h.error_m, [0.0, 0.0, 0.05], atol=1e-12)
    assert h.max_deflection_deg(0.03) == pytest.approx(90.0)
    assert h.max_deflection_deg(0.06) == pytest.approx(120.0)
    assert h.max_deflection_deg(-1.0) == 0.0
    gone = workspace_holds(LoopRecord(error="diverged"), ref, last, angles)
    assert np.isnan(gone.angle_deg).all()


def test_yz_rms_is_per_component():
    t = np.arange(120) / RATE
    ref = np.stack([np.cos(t), np.sin(t), np.full_like(t, -0.3)], axis=1)
    tip = ref + np.array([0.05, 0.003, -0.004])
    run = CircleRun(100.0, 0.5, ref, np.ones(len(t), bool), LoopRecord(tip=tip))
    assert yz_rms_mm(run) == pytest.approx((3.0, 4.0))


def test_prose_compares_each_arm_with_its_own_deflection():
    params = Params()
    text = differences({"r1_closed_loop_deflection_deg_max": 72.0,
                        "r2_closed_loop_deflection_deg_max": 178.0}, params)
    assert "Robot 1 holds at most 72 deg at a reached target, short of the dissertation's 110" \
        in text
    assert "Robot 2 holds at most 178 deg at a reached target, as the dissertation's 180" in text
    text = differences({"r1_closed_loop_deflection_deg_max": 112.0,
                        "r2_closed_loop_deflection_deg_max": 100.0}, params)
    assert "at most 112 deg at a reached target, as the" in text
    assert "at most 100 deg at a reached target, short of the dissertation's 180" in text
    assert "Across the workspace" not in differences({}, params)
    assert "Y and Z" in differences({"circle_yz_rms_mm_max": 12.0}, params)


def test_training_prose_names_a_deviation_from_the_text():
    import dataclasses as dc

    params = Params()
    assert "the dissertation's recipe (Sec. 4.3.5)" in differences({}, params)
    fixed = dc.replace(params, training=dc.replace(params.training, hold="fixed",
                                                   levels="pressure"))
    text = differences({}, fixed)
    assert "A deviation" in text and "steady muscle pressure" in text and "held 10 s" in text


def test_robot2_prose_says_whether_its_error_grows_with_frequency():
    params = Params()
    base = {"r2_circle_rms_pct_radius_max": 24.0, "circle_rms_pct_radius_max": 10.0,
            "r2_workspace_hold_error_mm_median": 21.0, "workspace_hold_error_mm_median": 8.0}
    text = differences({**base, "r2_circle_rms_pct_radius_slowest": 6.0,
                        "r2_first_attempt_circle_rms_pct_radius_slowest": 19.0}, params)
    assert "grows with the circle frequency: at 0.1 Hz it is at worst 6 % (the first attempt: " \
        "19 % on its circle)" in text
    assert "misses by a median 21 mm (Robot 1: 8 mm)" in text
    assert "worse than Robot 1's 10 %" in text
    text = differences({**base, "r2_circle_rms_pct_radius_slowest": 23.5,
                        "r2_circle_rms_pct_radius_max": 9.8}, params)
    assert "already 23.5 %: the error does not come from the circles' speed" in text
    assert "grows with" not in text and "no worse than Robot 1's 10 %" in text


FIRST = {"r2_first_attempt_circle_rms_pct_radius_max": 64.0,
         "r2_first_attempt_circle_rms_pct_radius_slowest": 14.0,
         "r2_model_plant_circle_rms_pct_radius_max": 72.0,
         "r2_model_plant_circle_rms_pct_radius_slowest": 22.0,
         "r2_prediction_error_mm_slowest": 20.0, "r2_prediction_error_mm_fastest": 35.0}


def test_robot2_first_attempt_names_the_cause_the_model_plant_run_shows():
    params = Params()
    text = differences(FIRST, params)
    assert "first attempt) its error on the 180 mm circle is at worst 64 % of the radius over " \
        "0.1, 1.1 Hz, rising from 14 % at the slowest" in text
    assert "the same controller does 72 % (22 % at the slowest): it lags the circles" in text
    assert "comes from the controller itself (a tiled reference and R = 3)" in text
    assert "20 mm at the slowest and 35 mm at the fastest: the model also degrades" in text
    # The controller tracks well on its model: the model's mismatch is to blame.
    text = differences({**FIRST, "r2_model_plant_circle_rms_pct_radius_max": 20.0,
                        "r2_prediction_error_mm_fastest": 20.5}, params)
    assert "far better, so most of the error comes from the model's mismatch" in text
    assert "controller itself" not in text and "the model does not degrade with speed" in text
    # As bad on the model but flat with frequency there: neither explanation alone.
    text = differences({**FIRST, "r2_model_plant_circle_rms_pct_radius_slowest": 71.0}, params)
    assert "neither explains it alone" in text and "controller itself" not in text


def test_robot2_tip_map_and_beyond_training_targets_follow_the_numbers():
    params = Params()
    values = {"r2_tip_marker_offset_mm": 16.0, "r2_closed_loop_deflection_deg_max": 115.0,
              "r2_beyond_training_error_mm_min": 45.0}
    text = differences(values, params)
    assert "last LED, 16 mm from the tip on a muscle, so it is handed" in text
    assert "it reaches none: the nearest is missed by 45 mm" in text
    text = differences({**values, "r2_tip_marker_offset_mm": None,
                        "r2_beyond_training_error_mm_min": 12.0}, params)
    assert "last LED" not in text
    assert "it reaches at least one (within 12 mm)" in text and "reaches none" not in text


def test_robot2_model_move_angles_follow_the_numbers():
    params = Params()
    values = {"r2_closed_loop_deflection_deg_max": 115.0, "r2_model_move_angle_deg_mild": 12.0,
              "r2_model_move_angle_deg_bent": 120.0}
    text = differences(values, params)
    assert "moves Robot 2's tip marker 12 deg off the plant's move near the straight pose and " \
        "120 deg off it at a strongly bent one: there its feedback drives the tip away" in text
    text = differences({**values, "r2_model_move_angle_deg_bent": 60.0}, params)
    assert "it errs more where the arm is bent, but by less than 90 deg" in text
    assert "drives the tip away" not in text
    text = differences({**values, "r2_model_move_angle_deg_bent": 20.0}, params)
    assert "the model's direction is no worse at the bent pose" in text
    assert "errs more" not in text and "drives the tip away" not in text
    assert "tip marker" not in differences({**values, "r2_model_move_angle_deg_bent": None},
                                           params)
    # The pregain's steady input at the same rest poses.
    text = differences({**values, "r2_pregain_rest_error_mm_mild": 12.0,
                        "r2_pregain_rest_error_mm_bent": 260.0}, params)
    assert "the plant rests 12 mm from it near the straight pose and 260 mm at the bent " \
        "one: the steady input the controller starts from is wrong where the arm is bent" in text
    text = differences({**values, "r2_pregain_rest_error_mm_mild": 12.0,
                        "r2_pregain_rest_error_mm_bent": 20.0}, params)
    assert "and 20 mm at the bent one." in text and "starts from is wrong" not in text


def test_steady_move_angle_compares_the_model_with_the_plant():
    from controllers.arm_tasks.evaluation import steady_move_angle_deg
    from controllers.koopman.hdmdc import KoopmanModel
    from controllers.koopman.observables import Observables

    # One marker (3 states), no delays: z+ = 0.5 z + B u, steady move 2 B du.
    B = np.array([[0.1, 0.0], [0.0, 0.0], [0.0, 0.1]])
    model = KoopmanModel(0.5 * np.eye(3), B, np.eye(3), Observables(delays=0), 1 / RATE)
    tip = slice(0, 3)
    # The plant moves along +x for muscle 1 as the model does: 0 deg.
    assert steady_move_angle_deg(model, tip, [0, 0], [0.5, 0], [0, 0, 0], [0.1, 0, 0]) \
        == pytest.approx(0.0, abs=1e-6)
    # The plant curls back (-x, +z) where the model goes +x: 135 deg.
    assert steady_move_angle_deg(model, tip, [0, 0], [0.5, 0], [0, 0, 0], [-0.1, 0, 0.1]) \
        == pytest.approx(135.0)
    with pytest.raises(ValueError, match="nonzero"):
        steady_move_angle_deg(model, tip, [0, 0], [0.5, 0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="no steady state"):
        steady_move_angle_deg(KoopmanModel(np.eye(3), B, np.eye(3), Observables(delays=0),
                                           1 / RATE), tip, [0, 0], [0.5, 0], [0, 0, 0],
                              [0.1, 0, 0])
