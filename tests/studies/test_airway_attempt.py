"""The airway-attempt study, quick."""

import json

import pytest

from airway.stats import wilson
from studies.airway_attempt.params import Params, validate
from studies.cli import main


def test_bad_study_params_raise_naming_the_key():
    with pytest.raises(ValueError, match="specimens"):
        validate(Params(specimens={"torso": 3}))
    with pytest.raises(ValueError, match="window_sweep_cm"):
        validate(Params(window_sweep_cm=[1.0, 0.0, 0.5]))


def test_quick_study_writes_every_metric(tmp_path):
    out = tmp_path / "aa"
    assert main(["run", "airway-attempt", "--quick", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    m = summary["metrics"]
    for key in ("size_centers_cm", "size_coverage", "mannequin_fps_trucorp_normal",
                "mannequin_fps_trucorp_difficult1", "mannequin_fps_trucorp_difficult2",
                "mannequin_fps_laerdal_normal", "mannequin_fps_laerdal_difficult",
                "mannequin_fps_mean", "design1_cadaver_fps", "design2_cadaver_fps_31",
                "median_time_s_mannequin", "median_time_s_design2", "successes_over_35kpa",
                "fast_vs_drake_agreement", "attempt_wall_s_drake", "attempts_per_s_fast",
                "branch_window_half_cm", "design2_lift_deg_median", "design2_lift_deg_iqr",
                "design2_seat_depth_cm_sd", "branch_window_centre_cm", "mannequin_fps_per",
                "mannequin_fps_per_ci", "mannequin_fps_mean_ci", "mannequin_epiglottis_cm",
                "mannequin_difficult2_failures", "design2_cadaver_fps", "design2_cadaver_fps_ci",
                "design2_cadaver_specimens", "design2_failure_modes",
                "design2_stopped_above_hinge"):
        assert key in m, key
    assert m["mannequin_epiglottis_cm"]["value"][2] == 3.8
    assert m["mannequin_fps_per"]["paper"] == [1.0, 0.95, 0.90, 0.90, 0.95]
    for rate, (low, high) in zip(m["mannequin_fps_per"]["value"],
                                 m["mannequin_fps_per_ci"]["value"]):
        assert low <= rate <= high
    assert "this sweep does not set it" in m["branch_window_half_cm"]["note"]
    assert m["mannequin_difficult2_failures"]["value"]["attempts"] == 3
    assert m["size_coverage"]["value"] > 0.99
    assert m["design2_cadaver_fps_31"]["value"] >= m["design1_cadaver_fps"]["value"]
    assert m["mannequin_fps_mean"]["paper"] == 0.94
    assert (out / "report.md").read_text().count("Where we differ") == 1
    assert (out / "design1_success.html").exists()


NO_FAILURE = dict(attempts=3, failures=0, modes={}, in_front=0, behind=0,
                  tip_above_hinge_cm=float("nan"), tilt_deg=float("nan"),
                  branch_offset_cm=float("nan"))
IN_FRONT = dict(attempts=3, failures=2, modes={"wrong_depth": 2}, in_front=2, behind=0,
                tip_above_hinge_cm=0.8, tilt_deg=11.0, branch_offset_cm=-1.2)
BASE = {"branch_window_half_cm": 0.75, "branch_window_centre_cm": 0.0,
        "mannequin_fps_mean": 1.0, "design1_cadaver_fps": 0.0,
        "design2_cadaver_fps_31": 1.0, "successes_over_35kpa": 0,
        "design2_cadaver_fps": 0.95, "design2_cadaver_fps_ci": [0.92, 0.97],
        "design2_cadaver_specimens": 300, "surrogate_heldout_agreement": 0.95,
        "surrogate_heldout_agreement_lower95_min": 0.9, "surrogate_insample_agreement": 0.97,
        "surrogate_heldout_attempts": 325, "anatomy_fields_without_effect": 0,
        "design2_failure_modes": {"wrong_depth": 3, "epiglottis_folded": 9},
        "design2_stopped_above_hinge": 2,
        "fastest_time_s_mannequin": 2.8, "median_time_s_design2": 8.4,
        "fast_vs_drake_agreement": 0.96, "solver_failed_fraction": 0.0,
        "not_attempted_fraction": 0.0, "design2_lift_deg_median": 28.0,
        "design2_lift_deg_iqr": 12.0, "fast_vs_drake_agreement_mannequin": 1.0,
        "fast_vs_drake_agreement_cadaver": 0.9,
        "mannequin_epiglottis_cm": [2.8, 2.8, 3.8, 2.8, 2.8],
        "mannequin_difficult2_failures": NO_FAILURE}


@pytest.mark.parametrize("key, value, before, after", [
    ("branch_window_half_cm", 2.0, "narrower measured window costs", "at least the +/-1.5 cm"),
    ("mannequin_fps_mean", 0.5, "near-perfect rates", "0.50 is below the Wilson interval"),
    ("mannequin_fps_mean", 0.9, "near-perfect rates", "0.90 is inside the Wilson interval"),
    ("branch_window_centre_cm", 0.75, "sits in the middle of its window",
     "sits 0.75 cm off the middle of its window"),
    ("mannequin_difficult2_failures", IN_FRONT, "failed none of its attempts",
     "ended on the lingual side of the longer flap"),
    ("design1_cadaver_fps", 0.9, "worse than 4/6", "better than 4/6"),
    ("design1_cadaver_fps", 0.65, "worse than 4/6", "about the paper's 4/6"),
    ("design2_cadaver_fps", 0.5, "), above its 0.87", "), below its 0.87"),
    ("design2_cadaver_fps_ci", [0.45, 0.55], "0.87; the one 31-specimen",
     "interval lies below the"),
    ("successes_over_35kpa", 3, "None of our mannequin successes", "3 of our mannequin"),
    ("surrogate_heldout_agreement_lower95_min", 0.4, "every map is validated",
     "draws those maps hatched"),
    ("design2_failure_modes", {"wrong_depth": 9, "epiglottis_folded": 3},
     "failure over the large draw is epiglottis_folded (9 of 12",
     "is wrong_depth (9 of 12 failures); in 2 of those the assembly stopped above"),
    ("anatomy_fields_without_effect", 2, "every one changed some measured",
     "2 changed nothing measured by 5 %"),
    ("fastest_time_s_mannequin", 9.0, "faster than the paper's", "slower than the paper's"),
    ("median_time_s_design2", 45.0, "within its deployment", "longer than its deployment"),
    ("fast_vs_drake_agreement", 1.0, "agree on 96%", "agree on the outcome of every attempt"),
    ("solver_failed_fraction", 0.05, "both within the 2% we accept",
     "5.0% of the Drake attempts failed in the solver"),
    ("not_attempted_fraction", 0.03, "both within the 2% we accept",
     "3.0% could not be placed: the attempts not placed are more than the 2% we accept"),
    ("design2_lift_deg_median", 3.0, "lifted the epiglottis a median 28 deg",
     "rarely lifted the epiglottis (median 3 deg"),
    ("fast_vs_drake_agreement_mannequin", 0.5, "matrix above. In the cadavers",
     "In the mannequins they agree on 50%"),
    ("fast_vs_drake_agreement_cadaver", 1.0, "In the cadavers they agree on 90%",
     "matrix above.\n- **Surrogate, out of sample"),
])
def test_differences_follow_the_metrics(key, value, before, after):
    from studies.airway_attempt.text import differences

    params = Params()
    ours = differences(BASE, params)
    contradicting = differences(dict(BASE, **{key: value}), params)
    assert before in ours and before not in contradicting
    assert after in contradicting and after not in ours


def test_differences_state_the_measured_numbers():
    from studies.airway_attempt.text import differences

    text = differences(BASE, Params())
    assert "+/-0.75 cm of its size's ITG" in text and "+/-0.9 cm" not in text
    assert "our rate is 0.00" in text and "our rate is 0.95" in text
    assert "31-specimen draw of the cadavers part gives 1.00" in text


def test_differences_render_without_metrics():
    from studies.airway_attempt.text import differences

    text = differences({}, Params())
    for sentence in ("No offset of the sweep intubated", "This run has no mannequin rate.",
                     "This run did not attempt trucorp_difficult2.",
                     "our rate is nan, not measured in this run.", "is not measured against",
                     "This run had no mannequin success to count.",
                     "design 2 had no cadaver success to time.", "- **Chain hand-over.**",
                     "This run counted no Drake attempts.",
                     "This run had no design-2 attempt."):
        assert sentence in text, sentence
    assert len(text.splitlines()) == 10



def test_differences_state_the_failures_and_the_texts_interval():
    from studies.airway_attempt.text import differences

    text = differences(dict(BASE, mannequin_difficult2_failures=IN_FRONT,
                            mannequin_fps_mean=0.8), Params())
    low, high = wilson(94, 100)
    assert f"({low:.3f}-{high:.3f})" in text
    assert "failed 2 of its 3 attempts (wrong_depth the most common mode)" in text
    assert "2 of the failed tips ended above the epiglottis hinge on the flap's lingual" in text
    assert "a median 0.80 cm above the hinge" in text and "tilt of 11 deg" in text
    assert "elongated 3.8 cm epiglottis" in text
    assert "lingual side of the longer flap, outside the inlet" in text
    folded = dict(IN_FRONT, modes={"epiglottis_folded": 2})
    text = differences(dict(BASE, mannequin_difficult2_failures=folded), Params())
    assert "the secondary body meets its lingual face and pushes it down over the inlet" in text
    primary = dict(folded, branch_offset_cm=float("nan"))
    text = differences(dict(BASE, mannequin_difficult2_failures=primary), Params())
    assert "the primary body (it never reached the esophagus) meets its lingual face" in text
    assert "outside the inlet" not in text
    behind = dict(folded, in_front=0, behind=2)
    text = differences(dict(BASE, mannequin_difficult2_failures=behind), Params())
    assert "gets behind the longer flap but still folds it" in text
    assert "meets its lingual face" not in text
