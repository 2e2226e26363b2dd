"""Robot 2's closed-loop tools: the tip-marker map, the true-tip bowl, the controller on its
own model, the model's multi-step error, and rest poses beyond the training."""

import dataclasses as dc

import numpy as np
import pytest

from controllers.arm_tasks import LoopRecord, workspace_tour
from controllers.arm_tasks.evaluation import model_plant_tips, prediction_error_mm
from controllers.arm_tasks.references import TipMarkerMap, static_poses, tip_bowl
from controllers.koopman import KoopmanModel, Observables
from controllers.koopman_lqr import KoopmanLqrDesign, KoopmanLqrParams, ReferenceMap
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams

RATE = 60.0


def settled_records(tips, markers):
    return [{"tip": tips, "markers": markers, "settled": np.ones(len(tips), bool)}]


def test_tip_marker_map_recovers_a_known_offset_and_knows_its_fit():
    rng = np.random.default_rng(0)
    tips = rng.uniform(-0.3, 0.3, (60, 3))
    marker = tips + np.array([0.016, 0.0, 0.0]) + 0.2 * tips[:, [0]] ** 2
    records = settled_records(tips, np.hstack([np.zeros_like(tips), marker]))
    exact = TipMarkerMap.fit(records, degree=2)
    assert exact.residual_m < 1e-12
    assert exact.offset_m == pytest.approx(np.sqrt(np.mean(np.sum((marker - tips) ** 2, 1))))
    np.testing.assert_allclose(exact(tips[:5]), marker[:5], atol=1e-12)
    np.testing.assert_allclose(exact(tips[0]), marker[0], atol=1e-12)
    assert TipMarkerMap.fit(records, degree=1).residual_m > 1e-3  # a plane misses the bend
    with pytest.raises(ValueError, match="degree"):
        TipMarkerMap.fit(records, degree=0)
    with pytest.raises(ValueError, match="too few"):
        TipMarkerMap.fit(settled_records(tips[:12], marker[:12]), degree=2)


def test_tip_bowl_fits_the_true_tips():
    r = np.linspace(0.0, 0.3, 20)
    tips = np.stack([r, np.zeros_like(r), -0.45 + 1.5 * r**2], axis=1)
    bowl = tip_bowl(settled_records(tips, np.zeros((20, 3))), 0.45)
    assert bowl.a == pytest.approx(1.5) and bowl.b == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(ValueError, match="settled"):
        tip_bowl([{"tip": tips, "settled": np.zeros(20, bool)}], 0.45)


def first_order_design(duty_range=(-10.0, 10.0)):
    """x+ = 0.5 x + u on the tip marker alone, with the exact pregain G = 0.5 I and no LQR."""
    model = KoopmanModel(0.5 * np.eye(3), np.eye(3), Observables(0).output_matrix(3),
                         Observables(0), 1 / RATE)
    # Features [1, z, y, x] -> x_ref = (x, y, z).
    identity = ReferenceMap(np.vstack([np.zeros(3), np.eye(3)[[2, 1, 0]]]), 1, slice(0, 3))
    params = KoopmanLqrParams(delays=0, duty_range=list(duty_range))
    return KoopmanLqrDesign(params, model, np.zeros((3, 3)), np.zeros((3, 2)), 0.5 * np.eye(3),
                            identity, 0.0, 0.5)


def test_model_plant_tips_follow_the_law_on_the_model():
    target = np.array([0.1, -0.05, -0.3])
    ref = np.tile(target, (40, 1))
    tips = model_plant_tips(first_order_design(), ref, np.zeros(3))
    np.testing.assert_allclose(tips[0], 0.5 * target)  # one step of x+ = 0.5 x + 0.5 x_ref
    np.testing.assert_allclose(tips[-1], target, atol=1e-9)
    # With a tip map the model's marker goes where the map sends the reference.
    shifted = model_plant_tips(first_order_design(), ref, np.zeros(3),
                               tip_map=lambda p: p + np.array([0.016, 0.0, 0.0]))
    np.testing.assert_allclose(shifted[-1], target + [0.016, 0, 0], atol=1e-9)
    # Clipped commands stop it short: u <= 0.02 holds x at <= 0.04.
    clipped = model_plant_tips(first_order_design((-0.02, 0.02)), ref, np.zeros(3))
    assert clipped[-1, 0] == pytest.approx(0.04) and clipped[-1, 2] == pytest.approx(-0.04)
    # The law run here has no integrators, so an LQI design is refused, not misrepresented.
    lqi = first_order_design()
    lqi.params = dc.replace(lqi.params, integral_weight=0.01)
    with pytest.raises(ValueError, match="integral_weight"):
        model_plant_tips(lqi, ref, np.zeros(3))


def test_prediction_error_is_zero_for_the_true_model_and_grows_with_the_horizon():
    design = first_order_design()
    rng = np.random.default_rng(1)
    duty = rng.uniform(-0.1, 0.1, (200, 3))
    markers = np.zeros((200, 3))
    for k in range(199):
        markers[k + 1] = 0.5 * markers[k] + duty[k]
    run = LoopRecord(markers=markers, duty=duty)
    assert prediction_error_mm(design.model, run, 10) < 1e-9
    wrong = KoopmanModel(0.8 * np.eye(3), np.eye(3), design.model.C, Observables(0), 1 / RATE)
    short, long = prediction_error_mm(wrong, run, 1), prediction_error_mm(wrong, run, 10)
    assert 0 < short < long
    assert np.isnan(prediction_error_mm(wrong, LoopRecord(error="diverged"), 5))
    with pytest.raises(ValueError, match="horizon"):
        prediction_error_mm(wrong, run, 0)
    with pytest.raises(ValueError, match="too short"):
        prediction_error_mm(wrong, run, 250)


def test_tour_appends_only_poses_beyond_the_most_bent_settled_one():
    a = np.radians([5.0, 50.0, 120.0])
    tips = np.stack([0.1 * np.arange(3), np.zeros(3), np.full(3, -0.4)], axis=1)
    markers = np.hstack([np.zeros((3, 3)), np.stack([np.sin(a), 0 * a, -np.cos(a)], 1)])
    beyond = (np.array([[0.3, 0.0, -0.2], [0.2, 0.0, -0.3]]), np.array([150.0, 60.0]))
    ref, last, angles = workspace_tour(settled_records(tips, markers), 3, 1.0, 0.0, RATE,
                                       beyond=beyond)
    np.testing.assert_allclose(angles, [5.0, 50.0, 120.0, 150.0])
    np.testing.assert_allclose(ref[-1], [0.3, 0.0, -0.2])
    assert len(ref) == 4 * int(RATE) and last.sum() == 4 * int(RATE)


def test_static_poses_bend_under_a_muscle_and_check_their_commands():
    arm = load_arm("robot2")
    markers = MarkerParams(layout="muscles", count=2)
    rest_and_bent = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    tips, angles, rests = static_poses(arm, markers, rest_and_bent, 1.0, RATE)
    assert tips.shape == (2, 3) and angles[0] < 5.0 < 20.0 < angles[1]
    # The last marker sits on a muscle near the tip, so it follows the tip.
    assert rests.shape == (2, 3 * markers.count * len(arm.muscles))
    assert np.linalg.norm(rests[:, -3:] - tips, axis=1).max() < 0.03
    assert np.hypot(*tips[1, :2]) > np.hypot(*tips[0, :2]) + 0.05
    with pytest.raises(ValueError, match="columns"):
        static_poses(arm, markers, [[1.0, 0.0]], 1.0, RATE)
    with pytest.raises(ValueError, match="settle_s"):
        static_poses(arm, markers, rest_and_bent, 0.5, RATE)
