"""The speed module's timed runs and schedules (figures only in the bench, never asserted)."""

import dataclasses as dc

import numpy as np
import pytest

from plants.arm.data import EpisodeJob
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.speed import REFERENCE, Schedule, compare_schedules, timed_step_response, tip_errors

SMALL = REFERENCE.apply(dc.replace(load_arm("robot1"), segment_count=4))


def test_the_spatial_reference_follows_the_same_path():
    fast = timed_step_response(SMALL, duration_s=0.2)
    reference = timed_step_response(SMALL, duration_s=0.2, muscle_forces="spatial_reference")
    assert fast.tip.shape == (21, 3) and fast.cpu_s > 0 and fast.wall_s > 0
    assert np.linalg.norm(fast.tip[-1] - fast.tip[0]) > 0.01  # the step moved the tip
    rms, peak = tip_errors(fast, reference)
    assert peak < 1e-12 and rms <= peak


def test_compare_schedules_reports_the_error_against_the_reference():
    slow = Schedule("2ms_4ms", 2.0, 4.0)
    results = compare_schedules(SMALL, [REFERENCE, slow], duration_s=0.2, repeats=1)
    assert [r.schedule for r in results] == [REFERENCE, slow]
    assert results[0].tip_max_m == 0.0
    assert 0.0 < results[1].tip_rms_m <= results[1].tip_max_m < 0.01


def test_tip_errors_need_the_same_samples():
    run = timed_step_response(SMALL, duration_s=0.1)
    shorter = timed_step_response(SMALL, duration_s=0.05)
    with pytest.raises(ValueError, match="sample times"):
        tip_errors(run, shorter)


def test_bad_schedule_names_the_field():
    with pytest.raises(ValueError, match="muscle_update_ms"):
        Schedule("bad", 2.0, 3.0).apply(SMALL)


def test_a_changed_schedule_is_a_new_episode_key():
    job = EpisodeJob(SMALL, MarkerParams(count=2), "steps", 0, {})
    keys = {job.key()}
    for change in (dict(time_step_ms=2.0, muscle_update_ms=2.0), dict(muscle_update_ms=2.0),
                   dict(discrete_contact_approximation="sap")):
        keys.add(dc.replace(job, arm=dc.replace(SMALL, **change)).key())
    assert len(keys) == 4


def test_the_plant_alone_bends_toward_plus_x_under_its_constant_moments():
    from plants.arm.params import load_arm
    from plants.arm.speed import timed_plant_only

    arm = load_arm("robot1")
    cpu, wall, tip = timed_plant_only(arm, 0.3, 0.5)
    assert cpu > 0 and wall > 0
    assert tip[0] > 0.01  # bent toward +x
    assert tip[2] < 0  # still hanging below the base
    # No moment: the arm hangs straight at its full length.
    _, _, straight = timed_plant_only(arm, 0.3, 0.0)
    assert abs(straight[0]) < 1e-6 and abs(straight[2] + arm.length) < 1e-3
