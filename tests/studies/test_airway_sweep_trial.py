"""The airway-sweep and airway-trial studies, quick."""

import json

import numpy as np
import pandas as pd
import pytest

from airway.analysis import MAP_SWEEPS
from studies.airway_sweep import figures as sweep_figures
from studies.airway_sweep import text as sweep_text
from studies.airway_sweep.params import Params as SweepParams
from studies.airway_sweep.params import validate as validate_sweep
from studies.airway_trial import text as trial_text
from studies.airway_trial.params import Params as TrialParams
from studies.airway_trial.params import validate as validate_trial
from studies.cli import main


def test_bad_params_name_the_key():
    with pytest.raises(ValueError, match="settings"):
        validate_sweep(SweepParams(settings={"or": ["expert", "clean"]}))
    with pytest.raises(ValueError, match="attempts_per_cell"):
        validate_sweep(SweepParams(attempts_per_cell=0))
    with pytest.raises(ValueError, match="alpha"):
        validate_trial(TrialParams(alpha=0.7))


def test_quick_sweep_study(tmp_path, monkeypatch):
    monkeypatch.setenv("SOFTROBOTS_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "sweep"
    assert main(["run", "airway-sweep", "--quick", "--out", str(out)]) == 0
    m = json.loads((out / "summary.json").read_text())["metrics"]
    for key in ("weighted_average_fps_target", "device_weighted_fps", "resume_lost_attempts",
                "resume_duplicate_attempts", "worker_count_invariant",
                "attempts_per_s_fast_sweep", "odds_ratio_soiled"):
        assert key in m, key
    assert m["weighted_average_fps_target"]["value"] == pytest.approx(0.930, abs=5e-4)
    assert m["resume_lost_attempts"]["value"] == 0
    assert m["resume_duplicate_attempts"]["value"] == 0
    assert m["worker_count_invariant"]["value"] is True
    assert 0.0 < m["device_weighted_fps"]["value"] <= 1.0
    # The Drake sweeps: 2 attempts in each of the 32 subgroup cells, and design 1's trends.
    assert m["drake_sweep_attempts"]["value"] == 64
    # Held out: one Drake attempt per cell of the five maps (75) and the subgroup design's 64.
    assert 64 < m["surrogate_heldout_attempts"]["value"] <= 64 + 75
    assert 0.0 <= m["surrogate_heldout_agreement"]["value"] <= 1.0
    lows = [m[f"surrogate_heldout_agreement_{name}_lower95"]["value"]
            for name in (*MAP_SWEEPS, "subgroups")]
    assert m["surrogate_heldout_agreement_lower95_min"]["value"] == pytest.approx(min(lows))
    assert m["maps_surrogate_outside_validation"]["value"] == sum(lo < 0.85 for lo in lows)
    for factor in ("male", "tall", "high_bmi", "old", "soiled"):
        lo, hi = m[f"design2_or_{factor}_ci"]["value"]
        assert lo <= m[f"design2_or_{factor}"]["value"] <= hi
    assert len(m["design1_fps_vs_collapse"]["value"]) == 4
    assert len(m["design1_fps_vs_neck_mobility"]["value"]) == 3
    # only files: a folder in the output could not replace a previous run's on publishing
    assert all(p.is_file() for p in out.iterdir())


def test_quick_trial_study(tmp_path):
    out = tmp_path / "trial"
    assert main(["run", "airway-trial", "--quick", "--out", str(out)]) == 0
    m = json.loads((out / "summary.json").read_text())["metrics"]
    for key in ("trial_power_32v32", "trial_attempts_for_80pct_power",
                "provider_gap_traditional_pp", "provider_gap_device_pp"):
        assert key in m, key
    assert 0.0 <= m["trial_power_32v32"]["value"] <= 1.0
    assert m["provider_gap_traditional_pp"]["value"] > 0


SWEEP = {"device_weighted_fps": 0.874, "weighted_average_fps_target": 0.93,
         "fps_design2_clean": 0.883, "fps_design2_soiled": 0.892, "odds_ratio_male": 1.26,
         "odds_ratio_tall": 2.05, "odds_ratio_high_bmi": 1.1, "odds_ratio_old": 2.42,
         "odds_ratio_soiled": 0.79,
         "drake_sweep_attempts": 416, "design1_fps_vs_collapse": [0.0, 0.0, 0.0, 0.0],
         "design1_fps_vs_neck_mobility": [0.0, 0.0, 0.0],
         **{f"design2_or_{f}": 1.0 for f in ("male", "tall", "high_bmi", "old", "soiled")},
         **{f"design2_or_{f}_ci": [0.5, 3.0] for f in ("male", "tall", "high_bmi", "old",
                                                        "soiled")},
         "solver_failed_fraction": 0.0, "not_attempted_fraction": 0.01,
         "surrogate_heldout_attempts": 741, "surrogate_heldout_agreement": 0.55,
         "surrogate_heldout_agreement_lower95_min": 0.5,
         **{f"surrogate_heldout_agreement_{m}_lower95": 0.5 for m in (*MAP_SWEEPS, "subgroups")},
         "surrogate_heldout_agreement_placement_lower95": 0.9}
TRIAL = {"trial_device_fps": 0.906, "trial_traditional_fps": 0.781, "trial_power_32v32": 0.1,
         "trial_attempts_for_80pct_power": None, "provider_gap_traditional_pp": 17.5,
         "provider_gap_device_pp": 3.1}


@pytest.mark.parametrize("study, key, value, before, after", [
    (sweep_text, "device_weighted_fps", 0.95, "falls short of the target", "meets the target"),
    (sweep_text, "fps_design2_soiled", 0.5, "no loss at this sample size", "loses first passes"),
    (sweep_text, "surrogate_heldout_agreement_condition_lower95", 0.9,
     "not validated on design 2's condition map (agreement lower bound 0.50",
     "target 0.930 by 5.6 points.\n- Soiling"),
    (sweep_text, "odds_ratio_tall", 1.0, "tall (2.05)", "Near 1 (0.8-1.25) here: tall, high_bmi"),
    (sweep_text, "odds_ratio_high_bmi", 3.0, "here: high_bmi", "high_bmi (3.00)"),
    (sweep_text, "design2_or_tall_ci", [2.5, 6.0], "Drake ratio's 95 % interval for male, tall,",
     "outside for tall (surrogate 2.05, Drake 1.00)"),
    (sweep_text, "surrogate_heldout_agreement_placement_lower95", 0.5,
     "It is validated on placement, not on size_vs_itg, placement_design1,",
     "No map is validated, so the maps figure hatches every panel"),
    (sweep_text, "surrogate_heldout_agreement_subgroups_lower95", 0.9,
     "odds ratios are not validated either: take the Drake odds ratios above",
     "It is validated on placement, subgroups, not on size_vs_itg,"),
    (sweep_text, "surrogate_heldout_agreement", 0.97, "on success in 55 % of them",
     "on success in 97 % of them"),
    (sweep_text, "design1_fps_vs_collapse", [0.6, 0.5, 0.3, 0.1], "It fails at every level",
     "does not rise as the lumen collapses"),
    (sweep_text, "design1_fps_vs_collapse", [0.1, 0.2, 0.3, 0.4], "It fails at every level",
     "higher with the lumen collapsed than open"),
    (sweep_text, "design1_fps_vs_collapse", [0.5, 0.9, 0.4, 0.0], "It fails at every level",
     "rises at a partial collapse and falls by the last level"),
    (sweep_text, "not_attempted_fraction", 0.075, "1.0% could not be placed, both within",
     "7.5% could not be placed: the attempts not placed are more than the 2% we accept; a map "
     "cell where no attempt"),
    (sweep_text, "solver_failed_fraction", 0.03, "Here 0.0% failed in the solver",
     "placed: the solver failures are more than the 2% we accept ("),
    (trial_text, "trial_device_fps", 0.5, "the device ahead, as there", "traditional tools ahead"),
    (trial_text, "trial_power_32v32", 0.9, "short of 80%", "enough for the protocol's purpose"),
    (trial_text, "trial_attempts_for_80pct_power", 256.0, "None of the sizes tried (up to 256",
     "256 attempts per arm reach 80%"),
    (trial_text, "provider_gap_device_pp", 25.0, "the gap narrows", "the gap does not narrow"),
])
def test_differences_follow_the_metrics(study, key, value, before, after):
    values, params = {sweep_text: (SWEEP, SweepParams()), trial_text: (TRIAL, TrialParams())}[study]
    ours = study.differences(values, params)
    contradicting = study.differences(dict(values, **{key: value}), params)
    assert before in ours and before not in contradicting
    assert after in contradicting and after not in ours


def test_sweep_differences_render_without_metrics():
    text = sweep_text.differences({}, SweepParams())
    for sentence in ("This run has no weighted rate to set against the target.",
                     "from nan clean to nan soiled: no loss",
                     "(male, age, BMI) are not built in.\n",
                     "This run counted no sweep attempts."):
        assert sentence in text, sentence
    assert "Near 1" not in text and "Away from 1" not in text
    assert len(text.splitlines()) == 5


def test_trial_differences_render_without_metrics():
    text = trial_text.differences({}, TrialParams())
    for sentence in ("gives nan% against nan%: traditional tools ahead", "short of 80%.",
                     "None of the sizes tried (up to 256 attempts per arm) reaches 80%.",
                     "the gap does not narrow in this emulation."):
        assert sentence in text, sentence
    assert len(text.splitlines()) == 5


def test_sweep_differences_say_when_every_map_is_validated():
    every = dict(SWEEP, **{f"surrogate_heldout_agreement_{m}_lower95": 0.9
                           for m in (*MAP_SWEEPS, "subgroups")})
    text = sweep_text.differences(every, SweepParams())
    assert "That validates it on every map (size_vs_itg, placement," in text
    assert "not validated" not in text
    assert "not validated" in sweep_text.differences(SWEEP, SweepParams())


def map_table(x, y, xs, ys, **fixed):
    """A surrogate map table: one successful attempt per cell of ``xs`` by ``ys``."""
    rows = [dict({x: a, y: b, "success": True, "failure_mode": "success"}, **fixed)
            for a in xs for b in ys]
    return pd.DataFrame(rows)


@pytest.mark.parametrize("unvalidated, hatched", [
    (set(), []),
    ({"tissue"}, [3]),
    ({"condition", "size_vs_itg"}, [0, 4, 5]),  # the condition map is two panels
    (set(MAP_SWEEPS), [0, 1, 2, 3, 4, 5]),
])
def test_the_maps_figure_hatches_exactly_the_maps_not_validated(unvalidated, hatched):
    import matplotlib.pyplot as plt

    place = map_table("f_placement_scale", "f_provider", [1.0, 2.0], ["expert", "novice"])
    tables = dict(size_vs_itg=map_table("f_itg_cm", "f_size", [10.0, 12.0], ["small"]),
                  placement_design1=place, placement=place,
                  tissue=map_table("f_epiglottis_modulus_scale", "f_tongue_stiffness_scale",
                                   [1.0, 10.0], [0.5, 1.0]),
                  condition=pd.concat([map_table("f_friction_scale", "f_condition", [0.5, 1.0],
                                                 ["clean", "soiled"], f_provider=who)
                                       for who in ("expert", "novice")]))
    fig, axs = plt.subplots(2, 3)
    sweep_figures.draw_maps(axs, tables, unvalidated)
    marked = [i for i, ax in enumerate(np.ravel(axs))
              if any(t.get_text() == sweep_figures.NOT_VALIDATED for t in ax.texts)]
    striped = [i for i, ax in enumerate(np.ravel(axs)) if any(p.get_hatch() for p in ax.patches)]
    plt.close(fig)
    assert marked == hatched and striped == hatched
