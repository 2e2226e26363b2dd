"""The airway studies: attempts without a clinical outcome, and what a --quick run records."""

import dataclasses as dc
import json

import pytest

from airway.batches import Tally
from studies.airway_attempt.params import Params as AttemptParams
from studies.airway_attempt.study import _Run as AttemptRun
from studies.airway_sweep.params import Params as SweepParams
from studies.airway_sweep.study import _Run as SweepRun
from studies.cli import main
from studies.framework import study_class


def row(mode, group, **labels):
    return dict(labels, group=group, specimen="s", design="design1", success=mode == "success",
                failure_mode=mode, solver_error="t = 0.2 s: diverged" * (mode == "solver_failed"),
                solver_error_time_s=0.2)


def test_attempt_fractions_are_over_every_drake_attempt(tmp_path):
    run = AttemptRun(AttemptParams(), quick=True, seed=0, out_dir=tmp_path)
    run.window_rows = [row("success", "window"), row("solver_failed", "window")]
    run.rows = ([row("success", "mannequin")] * 5 + [row("not_attempted", "cadaver")]
                + [row("esophageal", "cadaver")] * 2)
    run.design2_rows = [row("solver_failed", "design2_cadavers"),
                        row("success", "design2_cadavers")]
    run.unscored()
    m = run.metrics
    assert m["solver_failed_fraction"].value == pytest.approx(2 / 12)
    assert m["not_attempted_fraction"].value == pytest.approx(1 / 12)
    assert ("window 1/2, mannequins 0/5, cadavers 0/3, design 2 cadavers 1/2"
            in m["solver_failed_fraction"].note)
    assert run.counts["drake_attempts"] == {"window": 2, "mannequins": 5, "cadavers": 3,
                                            "design 2 cadavers": 2}
    heading, body = run.sections[-1]
    assert heading.startswith("Solver failures") and "t = 0.2 s: diverged" in body


def test_sweep_fractions_are_over_every_sweep_attempt(tmp_path):
    run = SweepRun(SweepParams(), quick=True, seed=0, out_dir=tmp_path)
    modes = dict.fromkeys(("success", "esophageal", "epiglottis_folded", "stuck_pressure_limit",
                           "wrong_depth", "timeout"), 0)
    run.tallies = {"size_vs_itg": Tally(10, 30, modes, 0, 10),
                   "placement": Tally(50, 59, modes, 1, 0)}
    run.unscored()
    m = run.metrics
    assert m["not_attempted_fraction"].value == pytest.approx(10 / 100)
    assert m["solver_failed_fraction"].value == pytest.approx(1 / 100)
    assert "size_vs_itg 10/40" in m["not_attempted_fraction"].note
    assert "| placement | 59 | 1 | 0 |" in run.sections[-1][1]


def test_a_quick_run_records_the_params_and_counts_it_used(tmp_path, monkeypatch):
    """airway-trial --quick: summary.json's params are the shrunk ones its parts were given."""
    import studies.airway_trial.study as trial_study

    used = {}
    real_replicate, real_curve = trial_study.replicate, trial_study.power_curve

    def replicate(trial, seed, key, replicates, alpha, progress):
        used["replicates"], used["alpha"] = replicates, alpha
        used["max_attempts"] = trial.max_attempts
        return real_replicate(trial, seed, key, replicates, alpha, progress)

    def power_curve(trial, seed, factors, replicates, alpha):
        used["scale_factors"], used["scale_replicates"] = list(factors), replicates
        return real_curve(trial, seed, factors, replicates, alpha)

    monkeypatch.setattr(trial_study, "replicate", replicate)
    monkeypatch.setattr(trial_study, "power_curve", power_curve)
    out = tmp_path / "trial"
    assert main(["run", "airway-trial", "--quick", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    cls = study_class("airway-trial")
    given = dc.asdict(cls.default_params())
    shrunk = dc.asdict(cls.shrink(cls.default_params()))
    assert summary["quick"] is True
    assert summary["params"] == shrunk and shrunk != given
    assert used == {k: summary["params"][k] for k in used}
    assert summary["shrunk_from"] == {k: v for k, v in given.items() if shrunk[k] != v}
    assert summary["counts"]["attempts_per_arm"] == 32
    assert summary["counts"]["power_curve_attempts_per_arm"] == [
        32 * f for f in summary["params"]["scale_factors"]]
    assert "Replaced by --quick: replicates" in (out / "report.md").read_text()
