"""Outcome categories: a solver failure and a device that cannot be placed are no clinical outcome.

Both are counted apart from the failure modes and left out of every rate; their
fractions are taken over all attempts.
"""

import dataclasses as dc

import numpy as np
import pandas as pd
import pytest

from airway import analysis, batches
from airway.attempt import OUTCOMES, UNSCORED, Provider, condition, not_attempted, run_attempt
from airway.device import Device, load_devices, make_device
from airway.sweep import attempt_setup, cell_key, cells, parse_sweep, run_batch, table_tally
from airway.tissue import mannequin
from plants.vine.simulation import VineSimulation, VineSimulationError

STEADY = Provider(depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0)


@pytest.fixture(scope="module")
def devices():
    return load_devices()


def diverge_first_simulation(monkeypatch, at_s: float) -> None:
    """The first ``VineSimulation`` advanced from now on raises once its clock passes ``at_s``;
    every later one runs as usual (a divergence injected into one attempt)."""
    original = VineSimulation.advance
    victim = []

    def advance(self, duration_s):
        original(self, duration_s)
        if not victim:
            victim.append(self)
        t = self.context.get_time()
        if self is victim[0] and t >= at_s:
            raise VineSimulationError(f"t = {t:.3f} s: injected divergence")

    monkeypatch.setattr(VineSimulation, "advance", advance)


def row(mode, **labels):
    return dict(labels, success=mode == "success", failure_mode=mode, time_to_intubate_s=10.0,
                peak_pressure_kpa=20.0, growth_time_s=1.0)


def test_the_unscored_categories_are_not_clinical_outcomes():
    assert set(UNSCORED) == {"solver_failed", "not_attempted"}
    assert not set(UNSCORED) & set(OUTCOMES)


def test_a_solver_failure_while_seating_design2s_tools_is_solver_failed(devices, monkeypatch):
    import airway.attempt as attempt

    def fail(*args, **kwargs):
        raise RuntimeError("injected: SAP did not converge")

    monkeypatch.setattr(attempt, "seat_design2_tools", fail)
    out = run_attempt(mannequin("trucorp_normal"), make_device("design2", None, devices),
                      STEADY, condition("clean"), 0)
    assert out.failure_mode == "solver_failed" and not out.scored
    assert "seating the design-2 tools: injected" in out.solver_error


def test_a_divergence_of_design2s_sheath_is_solver_failed(monkeypatch):
    # Design 2 on the wide-open trucorp_normal ends at the wrong depth before its
    # sheath grows, so this uses a sampled cadaver whose sheath does grow.
    sweep = parse_sweep(dict(name="d2", fidelity="drake", attempts_per_cell=1, batch_size=1,
                             seed=4, base={"design": "design2"},
                             factors={"provider": ["novice"]}))
    specimen, device, who, where, seed = attempt_setup(sweep, cells(sweep)[0], 0)
    assert run_attempt(specimen, device, who, where, seed).growth_time_s > 0.1
    diverge_first_simulation(monkeypatch, 0.05)
    out = run_attempt(specimen, device, who, where, seed)
    assert out.failure_mode == "solver_failed" and "injected divergence" in out.solver_error
    assert np.isfinite(out.design2_lift_deg)  # the tools' reading is kept


@pytest.mark.parametrize("design", ["design1"])
def test_a_divergence_is_solver_failed_with_its_time_and_cause(devices, monkeypatch, design):
    spec = mannequin("trucorp_normal")
    device = make_device(design, "medium" if design == "design1" else None, devices)
    diverge_first_simulation(monkeypatch, 0.05)
    out = run_attempt(spec, device, STEADY, condition("clean"), 0)
    assert out.failure_mode == "solver_failed" and not out.success and not out.scored
    assert "injected divergence" in out.solver_error
    assert out.solver_error_time_s == pytest.approx(0.05, abs=0.011)
    assert out.growth_time_s == pytest.approx(out.solver_error_time_s)
    # The next attempt runs on: one failure does not spoil the batch.
    again = run_attempt(spec, device, STEADY, condition("clean"), 0)
    assert again.failure_mode in OUTCOMES and again.solver_error == ""


def test_a_failure_in_the_branch_stage_keeps_the_primary_stage(devices, monkeypatch):
    spec = mannequin("trucorp_normal")
    device = make_device("design1", "medium", devices)
    original = VineSimulation.advance
    made = []

    def advance(self, duration_s):
        original(self, duration_s)
        if self not in made:
            made.append(self)
        if len(made) == 2 and self is made[1]:  # the secondary body's stage
            raise VineSimulationError(f"t = {self.context.get_time():.3f} s: injected")

    monkeypatch.setattr(VineSimulation, "advance", advance)
    out = run_attempt(spec, device, STEADY, condition("clean"), 0)
    assert out.failure_mode == "solver_failed" and "injected" in out.solver_error
    # the time reached: the primary stage's growth plus the secondary's until it failed
    primary, secondary = (sim.context.get_time() for sim in made)
    assert secondary > 0
    assert out.solver_error_time_s == pytest.approx(primary + secondary)
    assert out.peak_pressure_kpa > 0  # the primary stage's peak is kept


def test_a_size_that_cannot_be_placed_is_not_attempted(devices):
    spec = mannequin("trucorp_normal")
    # A branch past the end of the primary body (20 cm + the 1.5 cm exit) cannot be placed.
    d1 = dc.replace(devices.design1, sizes={"probe": 25.0})
    device = Device("design1", "probe", dc.replace(devices, design1=d1))
    out = not_attempted(device, spec)
    assert out.failure_mode == "not_attempted"
    assert "beyond the primary body's reach" in out.placement_error
    assert not_attempted(make_device("design1", "medium", devices), spec) is None
    job = batches.AttemptJob(spec, device, STEADY, condition("clean"), 0, "fast",
                             dict(group="mannequin", design="design1"))
    r = batches.run_job(job)  # no ValueError: a row, not an error
    assert r["failure_mode"] == "not_attempted" and not r["success"] and r["group"] == "mannequin"


def test_tally_rates_leave_the_unscored_out_and_fractions_count_them():
    rows = ([row("success")] * 6 + [row("esophageal")] * 2 + [row("solver_failed")]
            + [row("not_attempted")])
    t = batches.tally(rows)
    assert (t.successes, t.attempts, t.total) == (6, 8, 10)
    assert t.rate == 0.75  # 6/8, not 6/10
    assert t.solver_failed_fraction == 0.1 and t.not_attempted_fraction == 0.1
    assert set(t.modes) == set(OUTCOMES) and t.modes["esophageal"] == 2
    assert "1 solver_failed" in t.counts() and t.counts().startswith("6/8")
    with pytest.raises(ValueError, match="failure_mode must be one of"):
        batches.tally([row("crashed")])


def test_confusion_leaves_out_pairs_without_a_clinical_outcome():
    drake = [row("success"), row("solver_failed"), row("esophageal"), row("not_attempted")]
    fast = [row("success"), row("success"), row("wrong_depth"), row("not_attempted")]
    c = batches.confusion(drake, fast)
    assert c.matrix.sum() == 2 and c.agreement == 0.5 and c.binary_agreement == 1.0
    assert c.left_out == {"solver_failed": 1, "not_attempted": 1}
    with pytest.raises(ValueError, match="no attempt was scored"):
        batches.confusion([row("solver_failed")], [row("success")])


def test_examples_never_show_an_unscored_attempt(devices):
    spec = mannequin("trucorp_normal")
    device = make_device("design1", "medium", devices)
    jobs = [batches.AttemptJob(spec, device, STEADY, condition("clean"), k) for k in range(2)]
    rows = [row("solver_failed", design="design1", group="cadaver"),
            row("esophageal", design="design1", group="mannequin")]
    assert batches.example_job(jobs, rows, "design1", False) is jobs[1]


def sweep_table(modes, **columns):
    success = [m == "success" for m in modes]
    return pd.DataFrame(dict(columns, success=success, failure_mode=modes,
                             time_to_intubate_s=np.arange(len(modes), dtype=float),
                             bmi=np.full(len(modes), 30.0)))


def test_setting_rates_and_odds_divide_by_the_scored_attempts():
    table = sweep_table(["success", "success", "wrong_depth", "solver_failed", "not_attempted"])
    r = analysis.setting_rate(table)
    assert (r.successes, r.attempts, r.solver_failed, r.not_attempted) == (2, 3, 1, 1)
    t = table_tally(table)
    assert t.total == 5 and t.rate == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="scored attempt"):
        analysis.setting_rate(sweep_table(["solver_failed"]))
    rng = np.random.default_rng(1)
    n = 400
    flags = {f"f_{k}": rng.random(n) < 0.5 for k in ("male", "tall", "high_bmi", "old")}
    modes = rng.choice(["success", "wrong_depth", "solver_failed"], n, p=[0.7, 0.2, 0.1])
    fit = analysis.subgroup_odds(sweep_table(list(modes), f_condition=np.where(
        rng.random(n) < 0.5, "soiled", "clean"), **flags))
    assert fit.attempts == int(np.sum(modes != "solver_failed"))
    assert fit.left_out == int(np.sum(modes == "solver_failed"))


def test_a_sweep_row_says_not_placed_and_leaves_the_rate():
    sweep = parse_sweep(dict(name="reach", fidelity="fast", attempts_per_cell=4, batch_size=8,
                             seed=0, base={"design": "design1", "specimen": "trucorp_normal",
                                           "size": "large"},
                             factors={"branch_lead_cm": [1.8, -7.0]}))
    ids = [f"{cell_key(c)}/{r:05d}" for c in cells(sweep) for r in range(4)]
    rows = run_batch(dc.asdict(sweep), ids)
    # large (15.1 cm) with the branch 7 cm below its ITG: 22.1 cm, past the 21.5 cm of body
    far = [r for r in rows if r["f_branch_lead_cm"] == -7.0]
    assert all(r["failure_mode"] == "not_attempted" for r in far)
    assert all(r["status"].startswith("not placed: ") for r in far)
    near = [r for r in rows if r["f_branch_lead_cm"] == 1.8]
    assert all(r["failure_mode"] in OUTCOMES and r["status"] == "ok" for r in near)
    t = table_tally(pd.DataFrame(rows))
    assert t.not_attempted == 4 and t.attempts == 4 and t.not_attempted_fraction == 0.5
    assert t.rate == sum(r["success"] for r in near) / 4


def test_a_divergence_in_one_drake_sweep_attempt_is_solver_failed(monkeypatch):
    sweep = parse_sweep(dict(name="diverge", fidelity="drake", attempts_per_cell=2, batch_size=2,
                             seed=0, base={"design": "design1", "specimen": "trucorp_normal"},
                             factors={"provider": ["expert"]}))
    ids = [f"{cell_key(c)}/{r:05d}" for c in cells(sweep) for r in range(2)]
    diverge_first_simulation(monkeypatch, 0.05)
    rows = run_batch(dc.asdict(sweep), ids)
    assert rows[0]["failure_mode"] == "solver_failed"
    assert rows[0]["status"].startswith("solver failed: t = ")
    assert rows[0]["solver_error_time_s"] == pytest.approx(0.05, abs=0.011)
    assert rows[1]["failure_mode"] in OUTCOMES and rows[1]["status"] == "ok"
    t = table_tally(pd.DataFrame(rows))
    assert (t.attempts, t.solver_failed, t.total) == (1, 1, 2)
    assert t.rate == float(rows[1]["success"])


def test_the_sweep_command_prints_the_rate_over_the_scored_attempts(tmp_path, monkeypatch,
                                                                    capsys):
    import airway.sweep as sweep_module

    table = sweep_table(["success"] * 3 + ["wrong_depth", "not_attempted", "solver_failed"])
    monkeypatch.setattr(sweep_module, "run_sweep", lambda *args: table)
    spec = tmp_path / "s.yaml"
    spec.write_text("name: s\nfactors: {provider: [expert]}\n")
    assert sweep_module.main([str(spec), "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert out.startswith("6 attempts in ")
    assert "first-pass success 0.750 over the 4 scored" in out
    assert "solver_failed 1, not_attempted 1 (not in the rate)" in out
