"""Every sampled anatomy field acts on the Drake attempt; demographics act through the sampler."""

import dataclasses as dc

import numpy as np
import pytest

from airway import anatomy as A
from airway import effects as E
from airway.attempt import Condition, prepare_attempt, provider
from airway.tissue import Beta, load_cadaver_set, sample_cadaver


@pytest.fixture(scope="module")
def effects():
    return E.field_effects(seed=0, workers=2)


def test_every_sampled_field_changes_a_drake_quantity_by_five_percent(effects):
    # The acceptance test: each field alone, 5th to 95th percentile, same seeds.
    assert [e.field for e in effects] == list(E.FIELDS)
    quiet = {e.field: (e.largest, e.modes) for e in effects if not e.has_effect}
    assert not quiet
    for e in effects:
        assert e.low < e.high
        key, change = e.largest
        assert change >= E.EFFECT_THRESHOLD and key.split("/")[0] in E.PROBES
        # An end that could not be laid out is reported, never silently moved.
        assert (e.low_percentile, e.high_percentile) == E.PERCENTILES or e.error


def test_relative_change_handles_nan_zero_and_solver_noise():
    assert E.relative_change(2.0, 3.0, 0.01) == pytest.approx(1 / 3)
    assert E.relative_change(-1.0, 1.0, 0.01) == pytest.approx(2.0)
    assert E.relative_change(0.0, 0.0, 0.01) == 0.0
    assert E.relative_change(1.0, 1.005, 0.01) == 0.0  # below the resolution
    assert np.isnan(E.relative_change(float("nan"), 1.0, 0.01))
    effect = E.FieldEffect("x", 0.0, 1.0, 5.0, 95.0, {"a/q": float("nan"), "b/q": 0.04}, {})
    assert effect.largest == ("b/q", 0.04) and not effect.has_effect
    assert not E.FieldEffect("x", 0.0, 1.0, 5.0, 95.0, {"a/q": float("nan")}, {}).has_effect
    with pytest.raises(ValueError, match="fields"):
        E.field_jobs(0, ["sex"])


def test_an_end_that_cannot_be_laid_out_is_moved_toward_the_median_and_reported():
    jobs, ends = E.field_jobs(0, ["itg_cm"], draws=2000)
    end = ends[0]
    # The 5th-percentile ITG with the median oral depth puts the glottis above the turn.
    assert end["low_percentile"] > 5.0 and "p5 (itg_cm" in end["error"]
    assert len(jobs) == 2 * len(E.PROBES)
    low = [j for j in jobs if j.labels["end"] == "low"]
    assert {j.specimen.anatomy.itg_cm for j in low} == {end["low"]}
    free = [j for j in jobs if j.labels["probe"] == "design1_free_neck"]
    assert all(j.specimen.tissue.neck_mobility == 1.0 for j in free)


@pytest.mark.parametrize("change, moved", [
    (dict(sex="female"), {"trachea_diameter_cm": -1, "tongue_volume_cm3": -1,
                          "pharynx_gap_cm": -1, "epiglottis_length_cm": -1}),
    (dict(height_cm=190.0), {"itg_cm": +1, "oral_depth_cm": +1}),
    (dict(age_y=80.0), {"itg_cm": +1, "oral_depth_cm": +1}),
])
def test_sex_height_and_age_move_the_sampled_dimensions(change, moved):
    priors = A.load_population()
    base = dict(sex="male", height_cm=170.0, bmi=27.0, age_y=30.0)
    before = A.sample_anatomy(np.random.default_rng(11), priors, **base)
    after = A.sample_anatomy(np.random.default_rng(11), priors, **(base | change))
    for key, sign in moved.items():
        assert sign * (getattr(after, key) - getattr(before, key)) > 0, key
    p = priors.anatomy
    if "height_cm" in change:  # same normal variates: the ITG moves by its height term
        assert after.itg_cm - before.itg_cm == pytest.approx(p.itg_cm.height.coef * 20.0)
    if "age_y" in change:  # 0.01 cm a year above 40: 40 years above the hinge
        assert after.itg_cm - before.itg_cm == pytest.approx(p.itg_cm.age.coef * 40.0)
        assert after.oral_depth_cm - before.oral_depth_cm == pytest.approx(
            p.oral_depth_cm.itg.coef * p.itg_cm.age.coef * 40.0)


def test_bmi_and_tongue_volume_act_on_the_cadaver_tissue_with_one_seed():
    cadavers = load_cadaver_set()

    def tissue(**anatomy):
        return sample_cadaver(np.random.default_rng(5), "full_body", cadavers,
                              anatomy=dc.replace(A.Anatomy(), **anatomy)).tissue

    lean, obese = tissue(bmi=20.0), tissue(bmi=40.0)
    # obesity collapses the pharynx further: a smaller rest opening, a heavier preload
    assert obese.lumen_open_fraction / lean.lumen_open_fraction == pytest.approx(
        np.exp(-cadavers.lumen_open_per_bmi * 20.0))
    assert obese.tongue_preload_n > lean.tongue_preload_n
    small, big = tissue(tongue_volume_cm3=50.0), tissue(tongue_volume_cm3=100.0)
    assert big.tongue_preload_n == pytest.approx(2.0 * small.tongue_preload_n)  # its weight
    assert big.tongue_stiffness_n_per_m == small.tongue_stiffness_n_per_m  # same draws
    assert big.neck_mobility == small.neck_mobility


def test_neck_mobility_is_drawn_per_specimen_after_the_other_draws():
    cadavers = load_cadaver_set()
    anatomy = A.Anatomy()
    for kind, shape in cadavers.specimen_types.items():
        necks = np.array([sample_cadaver(np.random.default_rng(i), kind, cadavers,
                                         anatomy=anatomy).tissue.neck_mobility
                          for i in range(400)])
        beta = shape.neck_mobility
        assert ((0.0 <= necks) & (necks <= 1.0)).all()
        assert necks.mean() == pytest.approx(beta.mean, abs=4 * beta.sd / 20)
        assert necks.std() == pytest.approx(beta.sd, rel=0.2)
    full = np.mean([sample_cadaver(np.random.default_rng(i), "full_body", cadavers,
                                   anatomy=anatomy).tissue.neck_mobility for i in range(400)])
    assert full < cadavers.specimen_types["head"].neck_mobility.mean  # the cut frees the neck
    # Fixing the neck changes no other draw: it is drawn last.
    fixed = dc.replace(cadavers, specimen_types={
        "full_body": dc.replace(cadavers.specimen_types["full_body"], neck_mobility=Beta(0.3))})
    a = sample_cadaver(np.random.default_rng(9), "full_body", cadavers, anatomy=anatomy).tissue
    b = sample_cadaver(np.random.default_rng(9), "full_body", fixed, anatomy=anatomy).tissue
    assert b.neck_mobility == 0.3 != a.neck_mobility
    assert dc.replace(a, neck_mobility=0.3) == b
    # The condition's factor (a C-collar) still scales the specimen's own draw.
    specimen = sample_cadaver(np.random.default_rng(9), "full_body", cadavers, anatomy=anatomy)
    _, tissue, _ = prepare_attempt(specimen, provider("expert"),
                                   Condition(neck_mobility_factor=0.5), 0)
    assert tissue.neck_mobility == pytest.approx(0.5 * a.neck_mobility)


@pytest.mark.parametrize("beta, match", [(Beta(0.0, 0.1), "mean"), (Beta(0.3, 0.5), "sd"),
                                         (Beta(0.3, -0.1), "sd")])
def test_bad_neck_distributions_are_rejected(beta, match):
    with pytest.raises(ValueError, match=f"neck_mobility.{match}"):
        beta.check("neck_mobility")
