"""Attempt batches, their tallies and the surrogate-vs-Drake confusion."""

import numpy as np
import pytest

from airway import batches
from airway.anatomy import load_population
from airway.attempt import OUTCOMES, Provider, condition
from airway.device import load_devices
from airway.fast import fast_attempt, load_fast_params
from airway.tissue import load_cadaver_set, load_mannequins

STEADY = Provider(depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0)


@pytest.fixture(scope="module")
def devices():
    return load_devices()


def row(success, mode, **labels):
    return dict(labels, success=success, failure_mode=mode, time_to_intubate_s=10.0,
                peak_pressure_kpa=20.0, growth_time_s=1.0)


def test_a_job_of_unknown_fidelity_is_refused(devices):
    man = load_mannequins()["trucorp_normal"]
    with pytest.raises(ValueError, match="fidelity must be one of"):
        batches.AttemptJob(man, None, STEADY, condition("clean"), 0, fidelity="exact")


def test_a_fast_job_is_the_surrogate_with_its_labels(devices):
    job = batches.mannequin_jobs(load_mannequins(), devices, STEADY, condition("clean"), 1,
                                 seed=5)[0]
    fast = batches.with_fidelity([job], "fast")[0]
    r = batches.run_job(fast)
    direct = fast_attempt(job.specimen, job.device, job.provider, job.condition, job.seed,
                          load_fast_params())
    assert r["specimen"] == "trucorp_normal" and r["group"] == "mannequin"
    assert r["failure_mode"] == direct.failure_mode
    assert r["time_to_intubate_s"] == direct.time_to_intubate_s
    with pytest.raises(ValueError, match="need a drake job"):
        batches.run_job(fast, stages=[])


def test_window_jobs_offset_the_size_from_the_itg(devices):
    man = load_mannequins()["trucorp_normal"]
    jobs = batches.window_jobs(man, devices, STEADY, condition("clean"), [-1.0, 0.5], seed=2)
    assert [(j.labels["offset"], j.fidelity) for j in jobs] == [
        (-1.0, "drake"), (-1.0, "fast"), (0.5, "drake"), (0.5, "fast")]
    probe = jobs[2].device.devices.design1.sizes["probe"]
    assert probe == pytest.approx(man.anatomy.itg_cm + 0.5)
    assert jobs[0].seed.spawn_key == (1, 0) and jobs[2].seed.spawn_key == (1, 1)


def test_window_half_width_spans_the_drake_successes():
    rows = [dict(offset=o, fidelity=f, success=ok) for o, f, ok in
            [(-1.0, "drake", False), (-0.5, "drake", True), (0.0, "drake", True),
             (0.5, "drake", True), (1.0, "drake", False), (1.0, "fast", True)]]
    assert batches.window_half_width(rows, 0.5) == pytest.approx((0.75, 0.0))
    assert batches.window_half_width(rows[:1], 0.5)[0] == 0.0


def test_mannequin_jobs_size_each_mannequin_and_count_attempts(devices):
    jobs = batches.mannequin_jobs(load_mannequins(), devices, STEADY, condition("clean"), 3,
                                  seed=0)
    assert len(jobs) == 3 * len(batches.MANNEQUINS)
    assert [j.specimen.attempt for j in jobs[:3]] == [0, 1, 2]
    assert {j.labels["size"] for j in jobs} <= set(devices.design1.sizes)
    assert all(j.fidelity == "drake" for j in jobs)


def test_cadaver_jobs_pair_the_designs_and_repeat_with_the_seed(devices):
    args = (load_cadaver_set(), load_population(), devices, STEADY, condition("clean"),
            {"full_body": 2, "head": 1})
    jobs = batches.cadaver_jobs(*args, seed=4)
    assert len(jobs) == 6
    assert [j.labels["design"] for j in jobs[:2]] == ["design1", "design2"]
    assert jobs[0].specimen is jobs[1].specimen
    assert [j.labels["kind"] for j in jobs[::2]] == ["full_body", "full_body", "head"]
    again = batches.cadaver_jobs(*args, seed=4)
    assert [j.labels["itg_cm"] for j in again] == [j.labels["itg_cm"] for j in jobs]
    other = batches.cadaver_jobs(*args, seed=5)
    assert [j.labels["itg_cm"] for j in other] != [j.labels["itg_cm"] for j in jobs]


def test_tally_and_success_times():
    rows = [row(True, "success", design="design2"), row(False, OUTCOMES[1], design="design2"),
            row(True, "success", design="design1")]
    rows[0]["peak_pressure_kpa"] = 35.0
    t = batches.tally(rows, design="design2")
    assert (t.successes, t.attempts, t.rate) == (1, 2, 0.5)
    assert t.modes["success"] == 1 and t.modes[OUTCOMES[1]] == 1
    assert np.isnan(batches.tally(rows, design="design3").rate)
    ok = batches.success_times(rows)
    assert ok.times_s.size == 2 and ok.median_s == 10.0 and ok.at_pump_limit == 1
    assert np.isnan(batches.success_times(rows, design="design3").median_s)


def test_confusion_counts_modes_by_fidelity():
    drake = [row(True, "success"), row(False, OUTCOMES[1]), row(False, OUTCOMES[2])]
    fast = [row(True, "success"), row(False, OUTCOMES[2]), row(True, "success")]
    c = batches.confusion(drake, fast)
    assert c.matrix.sum() == 3 and c.matrix[0, 0] == 1 and c.matrix[1, 2] == 1
    assert c.agreement == pytest.approx(1 / 3)
    assert c.binary_agreement == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="equally long"):
        batches.confusion(drake, fast[:2])


def test_examples_prefer_cadavers_and_skip_rigid_failures(devices):
    jobs = batches.mannequin_jobs(load_mannequins(), devices, STEADY, condition("clean"), 1, 0)
    rows = [row(False, OUTCOMES[1], design="design1", group="mannequin"),
            row(False, OUTCOMES[1], design="design1", group="cadaver"),
            row(True, "success", design="design1", group="mannequin")]
    rows[1]["growth_time_s"] = 0.0
    assert batches.example_job(jobs[:3], rows, "design1", False) is jobs[0]
    assert batches.example_job(jobs[:3], rows, "design1", True) is jobs[2]
    assert batches.example_job(jobs[:3], rows, "design2", True) is None
    stiff = batches.stiff_cord_failure(jobs[:3], rows, "design1")
    assert stiff.specimen.tissue.cord_stiffness_n_per_m == pytest.approx(
        50 * jobs[1].specimen.tissue.cord_stiffness_n_per_m)
    assert batches.stiff_cord_failure(jobs[:3], rows, "design2") is None


def test_examples_show_a_success_and_a_failure_per_design(devices):
    jobs = batches.mannequin_jobs(load_mannequins(), devices, STEADY, condition("clean"), 1, 0)
    rows = [row(True, "success", design="design1", group="mannequin"),
            row(True, "success", design="design1", group="cadaver")]
    shown = batches.examples(jobs[:2], rows)
    assert [(e.design, e.success) for e in shown] == [
        ("design1", True), ("design1", False), ("design2", True), ("design2", False)]
    assert shown[0].job is jobs[1] and shown[0].note == ""
    assert shown[1].job.specimen.tissue.cord_stiffness_n_per_m > \
        jobs[1].specimen.tissue.cord_stiffness_n_per_m and "stiffer" in shown[1].note
    assert shown[2].job is None and shown[3].job is None and shown[3].note == ""
