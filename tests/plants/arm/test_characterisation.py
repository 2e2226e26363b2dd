import dataclasses as dc

import numpy as np
import pytest

from plants.arm.characterisation import (
    held_steps,
    input_grid,
    pose_inputs,
    second_muscle,
    self_penetration,
    static_map,
    steady_poses,
    step_response,
)
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams

ROBOT1 = dc.replace(load_arm("robot1"), segment_count=6)
ROBOT2 = load_arm("robot2")
MARKERS = MarkerParams(count=3, noise_mm=0.0)


def test_second_muscle_skips_the_antagonists_of_muscle_one():
    # Robot 1: pairs (1, 2) and (3, 4); muscle 3 pulls beside muscle 1.
    assert second_muscle(ROBOT1) == 2
    # Robot 2's helical muscles have no antagonists.
    assert second_muscle(ROBOT2) == 1
    single = dc.replace(ROBOT1, antagonist_pairs=[[0, 1]], muscles=ROBOT1.muscles[:2])
    assert second_muscle(single) is None


def test_pose_inputs():
    labels, duties = zip(*pose_inputs(ROBOT1))
    assert labels == ("muscle 1", "muscle 2", "muscle 3", "muscle 4", "two muscles", "rest")
    low, high = ROBOT1.duty_range
    np.testing.assert_allclose(duties[4], [high, low, high, low])
    np.testing.assert_allclose(duties[-1], np.full(4, low))


def test_steady_poses_bend_under_one_muscle_and_hang_straight_at_rest():
    poses = steady_poses(ROBOT1, settle_s=1.0)
    assert len(poses) == 6
    assert poses[0].bend_deg > 30.0
    assert poses[-1].bend_deg < 1.0
    np.testing.assert_allclose(poses[-1].backbone[0], 0.0)
    assert poses[-1].backbone[-1][2] == pytest.approx(-ROBOT1.length, abs=1e-3)
    with pytest.raises(ValueError, match="settle_s"):
        steady_poses(ROBOT1, settle_s=0.0)


def test_static_map_is_odd_about_mid_range():
    m = static_map(ROBOT1, points=3, settle_s=1.0)
    assert m.muscles == (0, 1)
    np.testing.assert_allclose(m.command, [-1.0, 0.0, 1.0])
    assert m.deflection[1] == pytest.approx(0.0, abs=1e-6)
    assert m.deflection[0] == pytest.approx(-m.deflection[2], rel=1e-6)
    assert m.deflection[2] > 0.02
    # Three points on an odd curve lie on a line through the middle one.
    assert m.r2 == pytest.approx(1.0, abs=1e-9)
    np.testing.assert_allclose(m.fitted, m.deflection, atol=1e-9)
    with pytest.raises(ValueError, match="points"):
        static_map(ROBOT1, points=1, settle_s=1.0)


def test_static_map_of_an_arm_without_pairs_drives_one_muscle():
    arm = dc.replace(ROBOT2, segment_count=6)
    m = static_map(arm, points=3, settle_s=1.0)
    assert m.muscles == (0,)
    # From the floor the tip hangs on the axis; it swings out as the muscle fills.
    assert m.deflection[0] == pytest.approx(0.0, abs=1e-3)
    assert 0.1 < m.deflection[1] < m.deflection[2]


def test_input_grid_covers_every_combination_from_rest():
    arm = dc.replace(ROBOT1, segment_count=6, muscles=ROBOT1.muscles[:2],
                     antagonist_pairs=[[0, 1]])
    grid = input_grid(arm, levels=2, settle_s=0.5, workers=1)
    low, high = arm.duty_range
    np.testing.assert_allclose(grid.duty, [[low, low], [low, high], [high, low], [high, high]])
    # Rest and equal antagonists hang straight; one muscle alone bends it,
    # the same from either side (each run starts from rest).
    assert grid.bend_deg[0] < 1.0 and grid.bend_deg[3] < 1.0
    assert grid.bend_deg[1] > 20.0
    assert grid.bend_deg[1] == pytest.approx(grid.bend_deg[2], rel=1e-6)
    assert grid.tip_distance[0] == pytest.approx(arm.length, rel=1e-6)


def test_self_penetration_is_zero_for_a_hanging_arm_and_reads_every_sample():
    arm = dc.replace(ROBOT2, segment_count=6, duty_range=[0.0, 0.05])
    assert self_penetration(arm, seconds=0.2, hold_s=0.1, rate_hz=60.0, seed=0) == 0.0
    with pytest.raises(ValueError, match="hold_s"):
        self_penetration(arm, seconds=0.2, hold_s=0.0, rate_hz=60.0, seed=0)


def test_step_response_moves_the_tip_and_differences_at_the_mocap_rate():
    r = step_response(ROBOT1, MARKERS, seed=0, duration_s=0.5, rate_hz=120.0)
    assert len(r.time) == 60 and len(r.acceleration) == 59
    # Every second sample at 60 Hz, differenced twice.
    assert len(r.mocap_acceleration) == 28
    assert r.displacement[0] == 0.0 and r.displacement.max() > 0.02
    assert 0.0 < r.time_to_peak_s <= r.time[-1]
    with pytest.raises(ValueError, match="mocap_hz"):
        step_response(ROBOT1, MARKERS, 0, 0.5, 120.0, mocap_hz=0.0)


def test_held_steps():
    inputs = held_steps(ROBOT1, seconds=1.5, rate_hz=60.0, seed=4)
    assert inputs.shape == (90, 4)
    assert len(np.unique(inputs, axis=0)) == 3
    low, high = ROBOT1.duty_range
    assert inputs.min() >= low and inputs.max() <= high
    np.testing.assert_array_equal(inputs, held_steps(ROBOT1, 1.5, 60.0, seed=4))
    with pytest.raises(ValueError, match="count"):
        held_steps(ROBOT1, 1.5, 60.0, seed=4, count=0)
