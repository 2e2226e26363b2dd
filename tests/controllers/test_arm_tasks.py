import numpy as np
import pytest

from controllers.arm_tasks import LoopRecord, circle, design_arm_controller, moving_path, pointing
from controllers.koopman import Observables, from_arm_record, static_data
from controllers.koopman_lqr import Bowl, KoopmanLqrParams
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.training import step_episode

BOWL = Bowl(length=0.45, a=1.5, b=-2.0)


def test_circle_holds_then_circles_on_the_bowl():
    ref, mask = circle(BOWL, 0.1, 0.5, 60.0, hold_s=1.0, min_s=3.0)
    assert ref.shape == (60 * 3 + 60, 3) and mask.sum() == 180
    np.testing.assert_allclose(ref[~mask], np.tile([0.1, 0.0, BOWL(0.1)], (60, 1)))
    np.testing.assert_allclose(np.hypot(ref[:, 0], ref[:, 1]), 0.1)
    np.testing.assert_allclose(ref[:, 2], BOWL(0.1))
    # 0.5 Hz for 3 s is one and a half turns: the angle advances by 3 pi.
    angle = np.unwrap(np.arctan2(ref[mask, 1], ref[mask, 0]))
    assert angle[-1] - angle[0] == pytest.approx(3 * np.pi * 179 / 180, rel=1e-9)


def test_pointing_targets_are_held_and_scored_in_their_last_second():
    ref, last = pointing(BOWL, 5, targets=3, hold_s=2.0, rate_hz=60.0)
    assert ref.shape == (360, 3) and last.sum() == 180
    targets = ref.reshape(3, 120, 3)
    assert np.all(targets == targets[:, :1])
    r = np.hypot(targets[:, 0, 0], targets[:, 0, 1])
    assert np.all((r >= 0.05) & (r <= 0.2))
    np.testing.assert_allclose(targets[:, 0, 2], BOWL(r))
    np.testing.assert_array_equal(pointing(BOWL, 5, 3, 2.0, 60.0)[0], ref)


def test_moving_path_reaches_its_peak_speed_on_the_bowl():
    ref = moving_path(BOWL, 2, seconds=10.0, peak_speed_mps=0.5, rate_hz=60.0)
    speed = np.linalg.norm(np.diff(ref[:, :2], axis=0), axis=1) * 60.0
    assert speed.max() == pytest.approx(0.5, rel=0.02)
    assert np.abs(ref[:, :2]).max() == pytest.approx(0.18)
    np.testing.assert_allclose(ref[:, 2], BOWL(np.hypot(ref[:, 0], ref[:, 1])))


def test_design_arm_controller_holds_the_bowl_of_all_records():
    arm, markers = load_arm("robot1"), MarkerParams(count=4)
    records = [step_episode(arm, markers, s, steps=10, hold_s=1.5, rate_hz=60.0, settle_s=0.5,
                            co_contraction="complementary", levels="pressure") for s in (1, 2)]
    # The design learns from the first record only; the bowl sees both.
    params = KoopmanLqrParams(training_minutes=10 * 1.5 / 60, reference_degree=2)
    design = design_arm_controller(arm, records, params)
    tips = static_data([from_arm_record(r) for r in records], Observables(0, 1))[0][:, -3:]
    expected = Bowl.fit(tips, arm.length)
    assert (design.bowl.a, design.bowl.b) == pytest.approx((expected.a, expected.b))
    assert design.bowl(0.0) == pytest.approx(-arm.length)


def test_loop_record_diverged_follows_its_error():
    assert not LoopRecord(tip=np.zeros((2, 3))).diverged
    assert LoopRecord(error="t = 1 s: diverged").diverged
