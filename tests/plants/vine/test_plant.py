import dataclasses as dc

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from plants.common.units import KPA
from plants.vine.path import PathSection, PathSpec
from plants.vine.plant import REEL_CODES, AddVineRobot, initial_bends
from plants.vine.plant_params import (
    Command,
    Obstacle,
    Scenario,
    SrmParams,
    VinePlantParams,
    validate_plant_params,
    validate_scenario,
)
from plants.vine.simulation import VineSimulation, VineSimulationError

ROBOT = VinePlantParams(segment_count=12, segment_length_cm=2.0, time_step_ms=2.0)
SRM_ROBOT = dc.replace(ROBOT, reel="srm", srm=SrmParams(proximal_cm=4.0, distal_cm=4.0))


def straight(length_cm):
    return Scenario(initial_path=PathSpec(sections=[PathSection(length_cm=length_cm)]),
                    hold_initial_shape=False)


class Fixture:
    """A robot's actuation system evaluated through CalcOutput, no Simulator."""

    def __init__(self, params, scenario):
        builder = DiagramBuilder()
        self.robot = AddVineRobot(builder, params, scenario)
        builder.ExportInput(self.robot.actuation.get_input_port(0), "pressure")
        self.diagram = builder.Build()
        self.context = self.diagram.CreateDefaultContext()
        self.plant_context = self.robot.plant.GetMyMutableContextFromRoot(self.context)
        self.act_context = self.robot.actuation.GetMyMutableContextFromRoot(self.context)
        self.params = params

    def set(self, pressure_kpa, bends=(), tip=0, **mode):
        self.diagram.get_input_port(0).FixValue(self.context, [pressure_kpa * KPA])
        q = np.zeros(self.robot.plant.num_positions())
        for joint, angle in zip(self.robot.bend_joints, bends):
            q[joint.position_start()] = angle
        self.robot.plant.SetPositions(self.plant_context, q)
        self.robot.actuation.set_mode(self.act_context, tip=tip, **mode)

    def force_on(self, joint):
        tau = self.robot.actuation.get_output_port(0).Eval(self.act_context)
        return tau[joint.velocity_start()]


def test_growth_force_follows_pressure_yield_and_capstan():
    f = Fixture(ROBOT, straight(10.0))
    bends = [0.0, 0.4, -0.3, 0.2]
    f.set(8.0, bends, tip=3, reel=REEL_CODES["out"])
    tension = ROBOT.hold_tension_n * np.exp(ROBOT.capstan_mu * 0.9)
    expected = (8.0 * KPA - ROBOT.yield_pressure) * ROBOT.area - tension
    assert f.force_on(f.robot.grow_joints[3]) == pytest.approx(expected)
    # Every other joint gets no growth force.
    assert f.force_on(f.robot.grow_joints[2]) == 0.0


def test_no_growth_force_below_the_threshold():
    f = Fixture(ROBOT, straight(10.0))
    f.set(ROBOT.yield_pressure_kpa, tip=2, reel=REEL_CODES["out"])
    assert f.force_on(f.robot.grow_joints[2]) == 0.0


def test_srm_tail_skips_bends_behind_the_srm():
    f = Fixture(SRM_ROBOT, straight(10.0))
    bends = [0.5, 0.5, 0.5, 0.1, 0.2]
    # Joints sit at 0, 2, 4, 6, 8 cm; with the SRM front at 5 cm only 6 and 8 count.
    f.set(8.0, bends, tip=4, reel=REEL_CODES["out"], srm_front=0.05)
    tension = ROBOT.hold_tension_n * np.exp(ROBOT.capstan_mu * 0.3)
    expected = (8.0 * KPA - ROBOT.yield_pressure) * ROBOT.area - tension
    assert f.force_on(f.robot.grow_joints[4]) == pytest.approx(expected)


def test_srm_retraction_pull_acts_on_the_tip_joint_only():
    f = Fixture(SRM_ROBOT, straight(10.0))
    f.set(2.0, tip=4, reel=REEL_CODES["in"])
    resist = 0.5 * 2.0 * KPA * ROBOT.area + SRM_ROBOT.srm.inversion_force_n
    pull = SRM_ROBOT.retraction_margin * resist
    assert f.force_on(f.robot.grow_joints[4]) == pytest.approx(resist - pull)
    spatial = f.robot.actuation.get_output_port(1).Eval(f.act_context)
    assert np.allclose(spatial[0].F_Bq_W.translational(), 0.0)


def test_base_reel_pull_is_a_spatial_force_on_the_tip_body():
    f = Fixture(ROBOT, straight(10.0))
    f.set(2.0, bends=[0.0, np.pi / 2], tip=1, reel=REEL_CODES["in"])
    resist = 0.5 * 2.0 * KPA * ROBOT.area + ROBOT.srm.inversion_force_n
    spatial = f.robot.actuation.get_output_port(1).Eval(f.act_context)[0]
    assert spatial.body_index == f.robot.segment_bodies[1].index()
    # Pulled back along the tip segment, which points along +y.
    np.testing.assert_allclose(spatial.F_Bq_W.translational(),
                               [0.0, -ROBOT.retraction_margin * resist, 0.0], atol=1e-12)
    assert f.force_on(f.robot.grow_joints[1]) == pytest.approx(resist)


def test_hinge_motor_torque_is_limited():
    f = Fixture(SRM_ROBOT, straight(10.0))
    f.set(2.0, tip=4, reel=REEL_CODES["lock"], hinge=2, hinge_cmd=np.pi / 2)
    torque = f.force_on(f.robot.bend_joints[2])
    assert 0.0 < torque <= SRM_ROBOT.srm.motor_torque_nm
    desired = f.robot.actuation.get_output_port(2).Eval(f.act_context)
    assert desired[2] == pytest.approx(np.pi / 2)
    assert np.all(desired[[0, 1, 3]] == 0.0)
    # A passive hinge (NaN command) gets no motor torque and keeps the rest shape.
    f.set(2.0, tip=4, reel=REEL_CODES["lock"], hinge=2, hinge_cmd=np.nan)
    assert f.force_on(f.robot.bend_joints[2]) == 0.0
    assert f.robot.actuation.get_output_port(2).Eval(f.act_context)[2] == 0.0


def test_wrinkling_cap_is_the_actuator_limit():
    f = Fixture(ROBOT, straight(4.0))
    actuator = f.robot.plant.get_joint_actuator(
        f.robot.plant.GetJointActuatorIndices(f.robot.model)[0])
    assert actuator.effort_limit() == pytest.approx(
        np.pi * ROBOT.wrinkling_pressure_kpa * KPA * ROBOT.radius**3)


def test_initial_bends_follow_the_path():
    spec = PathSpec(sections=[PathSection(length_cm=4.0, turn_deg=90.0),
                              PathSection(length_cm=4.0)])
    bends, length = initial_bends(Scenario(initial_path=spec), ROBOT)
    assert length == pytest.approx(0.08)
    assert bends.sum() == pytest.approx(np.pi / 2)


def test_growth_speed_matches_eq_2_1():
    sim = VineSimulation(ROBOT, straight(4.0), chunk_s=0.01)
    threshold = ROBOT.yield_pressure + ROBOT.hold_tension_n / ROBOT.area
    excess = 100.0  # Pa above the threshold: 3 cm/s
    sim.set_pressure((threshold + excess) / KPA)
    sim.set_reel("out")
    sim.advance(0.5)
    log = sim.log.arrays()
    half = len(log["time"]) // 2
    speed = (log["length"][-1] - log["length"][half]) / (log["time"][-1] - log["time"][half])
    assert speed == pytest.approx(ROBOT.extensibility * excess, rel=0.05)
    # Growth moved the tip on; the full segments behind it are locked.
    assert sim.tip > 1
    assert sim.robot.grow_joints[0].is_locked(sim.plant_context)
    assert not sim.robot.grow_joints[sim.tip].is_locked(sim.plant_context)


def test_no_growth_below_threshold():
    sim = VineSimulation(ROBOT, straight(4.0), chunk_s=0.01)
    sim.set_pressure(ROBOT.yield_pressure_kpa)
    sim.set_reel("out")
    start = sim.length()
    sim.advance(0.2)
    assert sim.length() == pytest.approx(start, abs=1e-9)


def test_srm_advances_only_above_eq_3_9():
    threshold = 2 * (SRM_ROBOT.srm.friction_force_n + SRM_ROBOT.srm.inversion_force_n) / (
        SRM_ROBOT.area)
    scenario = dc.replace(straight(20.0), srm_position_cm=10.0)
    for factor, moves in ((0.9, False), (1.1, True)):
        sim = VineSimulation(SRM_ROBOT, scenario, chunk_s=0.01)
        sim.set_reel("lock")
        sim.set_pressure(factor * threshold / KPA)
        sim.advance(0.1)
        assert (sim.srm_front > 0.10 + 1e-9) is moves


def test_retraction_shortens_the_body():
    sim = VineSimulation(SRM_ROBOT, straight(20.0), chunk_s=0.01)
    sim.set_pressure(1.0)
    sim.set_reel("in")
    sim.advance(0.3)
    assert sim.length() < 0.19


def test_command_sequence_runs():
    scenario = dc.replace(straight(10.0), commands=[
        Command(duration_s=0.1, pressure_kpa=0.0, reel="lock", hinge_deg=30.0),
        Command(duration_s=0.1, pressure_kpa=5.0, reel="out")])
    sim = VineSimulation(SRM_ROBOT, scenario, chunk_s=0.01)
    log = sim.run()
    assert log.time[-1] == pytest.approx(0.2)
    assert log.length[-1] > log.length[0]


def test_nan_input_stops_with_a_clear_error():
    sim = VineSimulation(ROBOT, straight(4.0), chunk_s=0.01)
    sim.set_reel("out")
    sim.diagram.get_input_port(0).FixValue(sim.context, [np.nan])
    with pytest.raises(VineSimulationError, match=r"t = 0\.\d+ s: .*(not finite|solver)"):
        sim.advance(0.05)


def test_folded_body_is_reported():
    sim = VineSimulation(ROBOT, straight(10.0), chunk_s=0.01)
    q = sim.positions()
    q[sim.robot.bend_joints[2].position_start()] = np.deg2rad(300)
    sim.plant.SetPositions(sim.plant_context, q)
    with pytest.raises(VineSimulationError, match="passed 270 deg"):
        sim.advance(0.01)


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(segment_count=0), "segment_count"),
        (dict(segment_length_cm=-1.0), "segment_length_cm"),
        (dict(diameter_cm=0.0), "diameter_cm"),
        (dict(capstan_mu=2.5), "capstan_mu"),
        (dict(reel="middle"), "reel"),
        (dict(srm=SrmParams(hinge_limits_deg=[30.0, -30.0])), "hinge_limits_deg"),
    ],
)
def test_bad_plant_params(change, field):
    with pytest.raises(ValueError, match=field):
        validate_plant_params(dc.replace(ROBOT, **change))


def test_bad_scenarios():
    with pytest.raises(ValueError, match=r"obstacles\[0\] overlaps the base"):
        validate_scenario(Scenario(obstacles=[Obstacle(x_cm=1.0, radius_cm=2.0)]), ROBOT)
    with pytest.raises(ValueError, match=r"commands\[0\].hinge_deg must lie within"):
        validate_scenario(Scenario(commands=[Command(hinge_deg=150.0)]), SRM_ROBOT)
    with pytest.raises(ValueError, match=r"commands\[0\].pressure_kpa"):
        validate_scenario(Scenario(commands=[Command(pressure_kpa=-1.0)]), ROBOT)
    with pytest.raises(ValueError, match="initial_path is"):
        validate_scenario(straight(100.0), ROBOT)
    sim = VineSimulation(SRM_ROBOT, straight(4.0))
    with pytest.raises(ValueError, match="pressure_kpa"):
        sim.set_pressure(-1.0)
    with pytest.raises(ValueError, match="hinge_deg must lie within"):
        sim.set_hinge(-120.0)
