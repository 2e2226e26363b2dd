"""Every robot value passed to vine-sim in --params is used or refused, and the
sequence scenario is checked when it loads, before anything is simulated (issue 18, item 7)."""

import dataclasses as dc
import json
import re
from pathlib import Path

import numpy as np
import pytest

from plants.common.units import KPA
from plants.vine import simulation
from plants.vine.body import load_calibrated_tail
from plants.vine.plant_params import load_scenario, load_vine_robot
from studies.cli import EXIT_BAD_INPUT, main
from studies.framework import study_class
from studies.vine_sim.params import Params, robots

SEQUENCE = Path(__file__).parents[2] / "studies/params/vine_scenarios/fig3_2_sequence.yaml"
# One wrap of pi rad (``--quick`` keeps every other entry) and 7 bisection steps, which
# resolve the onset to 0.6 %.
WRAP_ONLY = "wrap: {wraps_pi: [1.0, 3.0], iterations: 12}\n"


@pytest.fixture
def wrap_only(monkeypatch):
    """vine-sim reduced to its growth-onset part, whose onset depends on Y, C and mu_c."""
    study = study_class("vine-sim")
    monkeypatch.setattr(study, "PARTS", ("wrap",))
    monkeypatch.setattr(study, "differences", lambda self: None)


@pytest.fixture
def no_simulation(monkeypatch):
    """Records every VineSimulation built; a bad input must be refused before any."""
    built = []
    original = simulation.VineSimulation.__init__

    def record(self, *args, **kwargs):
        built.append(args)
        original(self, *args, **kwargs)

    monkeypatch.setattr(simulation.VineSimulation, "__init__", record)
    return built


def _run(tmp_path: Path, params_text: str) -> tuple[int, Path]:
    params = tmp_path / "params.yaml"
    params.write_text(params_text)
    out = tmp_path / "out"
    return main(["run", "vine-sim", "--quick", "--params", str(params), "--out", str(out)]), out


def _closed_onsets(note: str) -> list[float]:
    return [float(v) for v in re.findall(r"-?\d+\.\d+", note.split("closed form:")[1])]


@pytest.mark.parametrize("robot_values", [
    {"yield_pressure_kpa": 6.0},
    {"capstan_mu": 0.3, "hold_tension_n": 0.2},
])
def test_ldpe_tail_values_from_params_are_used(tmp_path, wrap_only, robot_values):
    body = ", ".join(f"{k}: {v}" for k, v in robot_values.items())
    code, out = _run(tmp_path, f"ldpe_robot: {{{body}}}\n" + WRAP_ONLY)
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    for key, value in robot_values.items():
        assert summary["params"]["ldpe_robot"][key] == value
    # The robot the run used: the calibrated tail, with the user's values in place.
    used = dc.replace(load_calibrated_tail().apply(load_vine_robot("ldpe")), **robot_values)
    default = load_calibrated_tail().apply(load_vine_robot("ldpe"))
    expected, before = (r.threshold_pressure(np.pi) / KPA for r in (used, default))
    assert abs(expected - before) > 0.1   # the override matters to the onset
    onset = summary["metrics"]["growth_onset_sim_kpa"]
    assert _closed_onsets(onset["note"]) == [pytest.approx(expected, abs=1e-3)]
    # The simulated onset follows the user's body, not the calibrated one.
    assert onset["value"][0] == pytest.approx(expected, rel=0.02)


def test_robots_keep_only_values_the_user_changed():
    params = Params()
    tail = params.tail
    ldpe, srm = robots(params)
    assert (ldpe.capstan_mu, srm.hold_tension_n) == (tail.capstan_mu, tail.hold_tension_n)
    assert srm.yield_pressure_kpa == pytest.approx(tail.yield_force_n / srm.area / KPA)
    params.srm_robot.yield_pressure_kpa = 0.5
    params.srm_robot.diameter_cm = 5.0
    ldpe, srm = robots(params)
    assert srm.yield_pressure_kpa == 0.5
    assert srm.capstan_mu == tail.capstan_mu
    params.ldpe_robot.diameter_cm = 5.0   # Y follows the diameter when the user left it
    ldpe, _ = robots(params)
    assert ldpe.yield_pressure_kpa == pytest.approx(tail.yield_force_n / ldpe.area / KPA)
    params.tail_constants_from_chapter2 = False
    ldpe, _ = robots(params)
    assert ldpe.capstan_mu == load_vine_robot("ldpe").capstan_mu


def test_apply_refuses_an_unknown_field_to_keep():
    with pytest.raises(ValueError, match="diameter_cm"):
        load_calibrated_tail().apply(load_vine_robot("ldpe"), keep=["diameter_cm"])


def test_unused_tail_is_refused(tmp_path, no_simulation, capsys):
    code, out = _run(tmp_path, "tail_constants_from_chapter2: false\n"
                               "tail: {capstan_mu: 0.3}\n")
    assert code == EXIT_BAD_INPUT
    assert ("tail.capstan_mu = 0.3 would not be used: tail_constants_from_chapter2 is false"
            in capsys.readouterr().err)
    assert not out.exists() and not no_simulation


@pytest.mark.parametrize("robot, message", [
    ("{srm: {motor_torque_nm: 3.0}}", "ldpe_robot.srm.motor_torque_nm = 3.0 would not be used"),
    ("{base_pull_n: 5.0}", "ldpe_robot.base_pull_n = 5.0 would not be used"),
    ("{reel: srm}", "ldpe_robot.reel must be 'base'"),
    ("{yield_pressure_kpa: 16.0}", r"transverse.pressure_kpa \(15.0\) must exceed the yield"),
])
def test_unread_or_unfit_ldpe_values_are_refused(tmp_path, no_simulation, capsys, robot,
                                                   message):
    code, out = _run(tmp_path, f"ldpe_robot: {robot}\n")
    assert code == EXIT_BAD_INPUT
    assert re.search(message, capsys.readouterr().err)
    assert not out.exists() and not no_simulation


def _bad_sequence(tmp_path: Path, old: str, new: str) -> Path:
    text = SEQUENCE.read_text()
    assert old in text
    path = tmp_path / "sequence.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("old, new, message", [
    ("pressure_kpa: 0.80", "pressure_kpa: -0.80", r"commands\[1\]\.pressure_kpa.*-0\.8"),
    ("pressure_kpa: 0.80", "pressure_kpa: .nan", r"commands\[1\]\.pressure_kpa.*nan"),
    ("duration_s: 1.5", "duration_s: 0.0", r"commands\[1\]\.duration_s"),
    ("reel: lock}", "reel: hold}", r"commands\[1\]\.reel.*hold"),
    ("srm_position_cm: 30.0", "srm_position_cm: 30.0\nsrm_speed: 1.0", "srm_speed"),
    ("hinge_deg: 60.0}", "hinge_deg: 160.0}", r"commands\[2\]\.hinge_deg.*160"),
])
def test_bad_sequence_fails_before_any_simulation(tmp_path, no_simulation, capsys, old, new,
                                                  message):
    path = _bad_sequence(tmp_path, old, new)
    code, out = _run(tmp_path, f"sequence_scenario: {path}\n")
    assert code == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert re.search(message, err), err
    assert "sequence_scenario" in err and str(path) in err
    assert not out.exists()
    assert not no_simulation


def test_load_scenario_checks_as_it_loads(tmp_path):
    scenario = load_scenario(SEQUENCE, load_vine_robot("srm"))
    assert len(scenario.commands) == 5
    path = _bad_sequence(tmp_path, "pressure_kpa: 0.42", "pressure_kpa: -1.0")
    with pytest.raises(ValueError, match=r"commands\[0\]\.pressure_kpa"):
        load_scenario(path)   # robot-free checks need no robot
    empty = tmp_path / "empty.yaml"
    empty.write_text("base_x_cm: 0.0\ncommands: []\n")
    with pytest.raises(ValueError, match="at least 1"):
        load_scenario(empty)
    assert load_scenario(empty, min_commands=0).commands == []
    inf = tmp_path / "inf.yaml"
    inf.write_text("base_y_cm: .inf\n")
    with pytest.raises(ValueError, match="base_y_cm"):
        load_scenario(inf, min_commands=0)


def test_sequence_needs_two_commands(tmp_path, no_simulation, capsys):
    one = tmp_path / "one.yaml"
    one.write_text("commands:\n  - {duration_s: 1.0, pressure_kpa: 0.4, reel: out}\n")
    code, _ = _run(tmp_path, f"sequence_scenario: {one}\n")
    assert code == EXIT_BAD_INPUT
    assert "at least 2" in capsys.readouterr().err
    assert not no_simulation


def test_srm_tail_from_params_is_used(tmp_path):
    """srm shares the calibrated tail: a tail: block reaches its peg-course eq. 3.1."""
    params = tmp_path / "params.yaml"
    params.write_text("tail: {capstan_mu: 0.3, hold_tension_n: 0.2, yield_force_n: 2.0}\n")
    ratios = []
    for name, given in (("default", []), ("tail", ["--params", str(params)])):
        out = tmp_path / name
        assert main(["run", "srm", "--quick", *given, "--out", str(out)]) == 0
        summary = json.loads((out / "summary.json").read_text())
        ratios.append(summary["metrics"]["peg_pressure_ratio_base_630deg"])
    assert summary["params"]["tail"]["capstan_mu"] == 0.3
    assert ratios[1]["note"].startswith("mu_c = 0.300, C = 0.200 N, yield force 2.00 N")
    # A larger mu_c makes the base reel's pressure climb faster over the bends.
    assert ratios[1]["value"] > ratios[0]["value"]


def test_a_bad_navigation_scenario_fails_before_any_simulation(tmp_path, no_simulation, capsys):
    navigation = SEQUENCE.with_name("fig3_1_navigation.yaml")
    text = navigation.read_text()
    assert "pressure_kpa: 0.42" in text
    path = tmp_path / "navigation.yaml"
    path.write_text(text.replace("pressure_kpa: 0.42", "pressure_kpa: -0.42", 1))
    code, out = _run(tmp_path, f"navigation_scenario: {path}\n")
    assert code == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert "navigation_scenario" in err and re.search(r"commands\[1\]\.pressure_kpa.*-0\.42", err)
    assert not out.exists() and not no_simulation
