import dataclasses as dc

import numpy as np
import pytest

from plants.arm import data
from plants.arm.excitation import StepTraining
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.training import step_episode

ARM = load_arm("robot1")
MARKERS = MarkerParams(count=4)
SHORT = StepTraining(steps=2, hold_s=0.5, settle_s=0.2)


def test_training_episodes_simulate_once_then_come_from_the_cache(tmp_path):
    (first,) = data.training_episodes(ARM, MARKERS, SHORT, 11, cache=tmp_path, workers=1)
    files = list((tmp_path / "arm-episodes").glob("robot1-steps-*.npz"))
    assert len(files) == 1
    direct = step_episode(ARM, MARKERS, 11, **SHORT.options(60.0))
    for key in data.EPISODE_ARRAYS:
        np.testing.assert_array_equal(first[key], direct[key])
    # A second call reads the file: change it and the change shows.
    with np.load(files[0]) as stored:
        arrays = {k: stored[k] for k in stored.files}
    arrays["tip"] = arrays["tip"] + 1.0
    np.savez_compressed(files[0], **arrays)
    (again,) = data.training_episodes(ARM, MARKERS, SHORT, [11], cache=tmp_path)
    np.testing.assert_array_equal(again["tip"], first["tip"] + 1.0)


def test_job_keys_follow_every_field_and_default_levels_stay_out():
    job = data.EpisodeJob(ARM, MARKERS, "steps", 3, SHORT.options(60.0))
    assert "levels" not in SHORT.options(60.0)
    assert "levels" in dc.replace(SHORT, levels="pressure").options(60.0)
    assert job.key() == data.EpisodeJob(ARM, MARKERS, "steps", 3, SHORT.options(60.0)).key()
    for changed in (dc.replace(job, seed=4), dc.replace(job, markers=MarkerParams(count=5)),
                    dc.replace(job, arm=dc.replace(ARM, length_cm=ARM.length_cm + 1.0))):
        assert changed.key() != job.key()


def test_bad_jobs_and_training_are_refused(tmp_path):
    with pytest.raises(ValueError, match="kind"):
        data.episodes([data.EpisodeJob(ARM, MARKERS, "ramp", 0, {})], cache=tmp_path)
    with pytest.raises(ValueError, match="training.hold_s"):
        data.training_episodes(ARM, MARKERS, dc.replace(SHORT, hold_s=0.0), 0, cache=tmp_path)
    with pytest.raises(ValueError, match="seeds"):
        data.training_episodes(ARM, MARKERS, SHORT, [], cache=tmp_path)
