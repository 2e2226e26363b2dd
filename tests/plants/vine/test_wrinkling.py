"""The bend joints' wrinkling cap pi P r^3 (eq. 2.4) follows the live pressure."""

import dataclasses as dc

import numpy as np
import pytest

from plants.common.units import KPA
from plants.vine.experiments import wrinkling_moment_under_pressure_drop
from plants.vine.plant import VineRobot
from plants.vine.plant_params import load_vine_robot
from plants.vine.scenes import straight_scenario
from plants.vine.simulation import VineSimulation

ROBOT = dc.replace(load_vine_robot("ldpe"), segment_count=8)


def test_halving_the_pressure_halves_the_simulated_bend_moment():
    result = wrinkling_moment_under_pressure_drop(ROBOT, 10.0)
    # The wall holds the folded body, whose joints ask for far more than the
    # cap, so what the plant applies is the cap itself, in both phases.
    assert result["largest_demand_nm"] > 10 * result["full_nm"]
    # SAP clamps the PD impulse onto the effort limit exactly, so only the
    # solver's convergence tolerance separates the torque from pi P r^3.
    assert result["full_nm"] == pytest.approx(result["eq24_full_nm"], rel=1e-4)
    assert result["ratio"] == pytest.approx(0.5, rel=1e-4)


def test_a_cap_frozen_at_build_time_fails_the_halving(monkeypatch):
    # Without the live cap the moment stays at the build-time pi P_w r^3.
    monkeypatch.setattr(VineRobot, "set_wrinkling_pressure", lambda self, pressure: None)
    result = wrinkling_moment_under_pressure_drop(ROBOT, ROBOT.wrinkling_pressure_kpa)
    assert result["ratio"] == pytest.approx(1.0, rel=1e-4)


def test_set_pressure_moves_every_bend_cap():
    sim = VineSimulation(ROBOT, straight_scenario(4.0))
    sim.set_pressure(4.0)
    limits = [a.effort_limit() for a in sim.robot.bend_actuators]
    assert len(limits) == ROBOT.segment_count
    np.testing.assert_allclose(limits, np.pi * 4.0 * KPA * ROBOT.radius**3, rtol=1e-12)
    # At the robot's wrinkling pressure the cap is the one it was built with.
    sim.set_pressure(ROBOT.wrinkling_pressure_kpa)
    assert sim.robot.bend_actuators[-1].effort_limit() == pytest.approx(ROBOT.wrinkling_moment)
    # An empty body carries no moment (Drake wants the limit positive).
    sim.set_pressure(0.0)
    assert 0.0 < sim.robot.bend_actuators[0].effort_limit() < 1e-300


def test_wrinkling_pressure_must_be_finite_and_nonnegative():
    sim = VineSimulation(ROBOT, straight_scenario(4.0))
    for bad in (-1.0, np.nan):
        with pytest.raises(ValueError, match="pressure"):
            sim.robot.set_wrinkling_pressure(bad)


def test_pressure_drop_experiment_rejects_a_straight_body():
    with pytest.raises(ValueError, match="turn_deg"):
        wrinkling_moment_under_pressure_drop(ROBOT, 10.0, turn_deg=0.0)
