"""The muscles' generalized forces against the spatial-force reference, and their schedules."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder

from plants.arm.muscles import valve_pressure
from plants.arm.params import load_arm, validate_arm
from plants.arm.plant import AddPneumaticArm
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation

# At full rate (muscles evaluated at every 1 ms step), as the reference runs.
ARMS = {name: dc.replace(load_arm(name), time_step_ms=1.0, muscle_update_ms=1.0)
        for name in ("robot1", "robot2")}


class Muscles:
    """One arm with either muscle path, inputs exported."""

    def __init__(self, arm, muscle_forces):
        builder = DiagramBuilder()
        self.handles = AddPneumaticArm(builder, arm, muscle_forces=muscle_forces)
        builder.ExportInput(self.handles.muscles.GetInputPort("duty"), "duty")
        builder.ExportInput(self.handles.muscles.GetInputPort("tip_force"), "tip_force")
        self.diagram = builder.Build()
        self.context = self.diagram.CreateDefaultContext()
        self.plant = self.handles.plant
        self.plant_context = self.plant.GetMyMutableContextFromRoot(self.context)
        self.muscles = self.handles.muscles
        self.muscle_context = self.muscles.GetMyMutableContextFromRoot(self.context)
        self.diagram.GetInputPort("duty").FixValue(self.context, np.full(len(arm.muscles), 0.5))

    def set(self, q, pressures, tip_force):
        self.plant.SetPositions(self.plant_context, q)
        self.muscles.set_pressures(self.muscle_context, pressures)
        self.diagram.GetInputPort("tip_force").FixValue(self.context, tip_force)

    def generalized_force(self):
        return self.muscles.GetOutputPort("generalized_force").Eval(self.muscle_context)

    def reference_generalized_force(self):
        """The reference's segment wrenches mapped through the plant's Jacobians: J^T F."""
        plant, world = self.plant, self.plant.world_frame()
        tau = np.zeros(plant.num_velocities())
        for body, wrench in zip(self.handles.segments,
                                self.muscles.segment_wrenches(self.muscle_context)):
            J = plant.CalcJacobianSpatialVelocity(self.plant_context, JacobianWrtVariable.kV,
                                                  body.body_frame(), np.zeros(3), world, world)
            tau += J.T @ wrench
        return tau


@pytest.mark.parametrize("name", ARMS)
def test_generalized_forces_equal_the_spatial_forces_through_the_jacobians(name):
    arm = ARMS[name]
    fast, reference = Muscles(arm, "generalized"), Muscles(arm, "spatial_reference")
    rng = np.random.default_rng(7)
    for _ in range(5):
        # Bends of up to ~30 deg per joint (the arm folds at 180 deg in total).
        q = rng.uniform(-0.5, 0.5, fast.plant.num_positions())
        pressures = rng.uniform(-5e4, 2e5, len(arm.muscles))
        tip_force = rng.normal(size=3)
        for system in (fast, reference):
            system.set(q, pressures, tip_force)
        expected = reference.reference_generalized_force()
        np.testing.assert_allclose(fast.generalized_force(), expected,
                                   rtol=0, atol=1e-9 * np.abs(expected).max())
        np.testing.assert_allclose(
            fast.muscles.GetOutputPort("contractions").Eval(fast.muscle_context),
            reference.muscles.GetOutputPort("contractions").Eval(reference.muscle_context),
            rtol=1e-12)


@pytest.mark.parametrize("name", ARMS)
def test_chain_kinematics_are_the_plants(name):
    fast = Muscles(ARMS[name], "generalized")
    q = np.random.default_rng(3).uniform(-0.6, 0.6, fast.plant.num_positions())
    fast.plant.SetPositions(fast.plant_context, q)
    rotations, origins, _ = fast.muscles.kinematics.frames(q)
    for body, R, p in zip(fast.handles.segments, rotations, origins):
        X = fast.plant.EvalBodyPoseInWorld(fast.plant_context, body)
        np.testing.assert_allclose(R, X.rotation().matrix(), atol=1e-12)
        np.testing.assert_allclose(p, X.translation(), atol=1e-12)


def test_a_settled_arm_feels_the_full_rate_force_when_held():
    arm = ARMS["robot1"]
    full = Muscles(arm, "generalized")
    held = Muscles(dc.replace(arm, muscle_update_ms=4.0), "generalized")
    q = np.random.default_rng(1).uniform(-0.3, 0.3, full.plant.num_positions())
    duty = np.array([0.6, 0.7, 0.5, 0.8])
    # At rest (v = 0) with the pressures at the valves' target, the mid-hold
    # force is the full-rate one.
    for system in (full, held):
        system.set(q, valve_pressure(duty, arm), np.zeros(3))
        system.diagram.GetInputPort("duty").FixValue(system.context, duty)
    held.diagram.ExecuteInitializationEvents(held.context)
    np.testing.assert_allclose(held.generalized_force(), full.generalized_force(), rtol=1e-12)
    assert np.abs(full.generalized_force()).max() > 0.01


@pytest.mark.parametrize("update_ms", [1.0, 4.0])
def test_valve_lag_decays_over_the_update_period(update_ms):
    arm = dc.replace(ARMS["robot1"], segment_count=4, muscle_update_ms=update_ms)
    sim = ArmSimulation(arm, MarkerParams(count=2, noise_mm=0.0))
    duty = [0.85, 0.3, 0.3, 0.3]
    sim.diagram.get_input_port(0).FixValue(sim.context, duty)
    # The regulators' set point at 0.85 (no longer the full supply, since the
    # regulator's command spans [0, 1]); the pressures start at zero.
    target = valve_pressure(np.array(duty), arm)[0]
    decay = np.exp(-update_ms / arm.valve_time_constant_ms)
    for updates in (1, 3, 6):
        # Updates at t = 0, T, 2T, ...: ``updates`` of them by the middle of the last period.
        sim.simulator.AdvanceTo((updates - 0.5) * update_ms * 1e-3)
        assert sim.outputs()["pressures"][0] == pytest.approx(target * (1 - decay**updates))


@pytest.mark.parametrize(
    "change, message",
    [
        (dict(muscle_update_ms=2.5), "whole multiple"),
        (dict(muscle_update_ms=0.5), "whole multiple"),
        (dict(time_step_ms=2.0, muscle_update_ms=3.0), "whole multiple"),
        (dict(muscle_update_ms=6.0), "half the valve time constant"),
        (dict(muscle_update_ms=0.0), "muscle_update_ms"),
        (dict(discrete_contact_approximation="tamsi"), "discrete_contact_approximation"),
    ],
)
def test_bad_schedules(change, message):
    with pytest.raises(ValueError, match=message):
        validate_arm(dc.replace(ARMS["robot1"], **change))


def test_bad_muscle_force_path():
    with pytest.raises(ValueError, match="muscle_forces"):
        AddPneumaticArm(DiagramBuilder(), ARMS["robot1"], muscle_forces="cable")
