import dataclasses as dc

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator

from plants.arm.ball import BallParams, validate_ball
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.station import ArmScenario, MakeArmStation, set_ball

ARM = load_arm("robot1")
# A 10 m string from the mount never tightens: the ball moves freely near the arm.
SLACK = BallParams(string_length_cm=1000.0)


def scene(ball=SLACK, pivot=(0.0, 0.0, 0.0)):
    parts = MakeArmStation(ArmScenario(markers=MarkerParams(count=4, noise_mm=0.0), ball=ball,
                                       pivot_m=list(pivot)), arm=ARM)
    sim = Simulator(parts.diagram)
    context = sim.get_mutable_context()
    parts.diagram.GetInputPort("duty").FixValue(context, np.full(4, 0.575))
    parts.diagram.GetInputPort("tip_force").FixValue(context, np.zeros(3))
    parts.diagram.GetInputPort("release").FixValue(context, [0.0])
    return parts, sim, context


def out(parts, context, name):
    return parts.diagram.GetOutputPort(name).Eval(context).copy()


def test_magnet_captures_inside_its_radius_and_holds():
    parts, sim, context = scene()
    tip = out(parts, context, "tip_state")[:3]
    set_ball(parts, context, tip + [0.0, 0.0, -0.02])      # 2 cm < 3 cm capture radius
    sim.Initialize()
    sim.AdvanceTo(0.5)
    assert out(parts, context, "captured")[0] == 1.0
    # Held against the tip's face: its centre one ball radius (2 cm) past the tip point,
    # within a few millimetres, after half a second under gravity.
    assert out(parts, context, "gap")[0] == pytest.approx(BallParams().radius, abs=0.005)
    tip = out(parts, context, "tip_state")[:3]
    assert out(parts, context, "ball_state")[2] < tip[2]       # below the hanging tip


def test_magnet_ignores_a_ball_outside_and_releases_on_command():
    parts, sim, context = scene()
    tip = out(parts, context, "tip_state")[:3]
    set_ball(parts, context, tip + [0.0, 0.0, -0.05])      # 5 cm: outside
    sim.Initialize()
    sim.AdvanceTo(0.1)
    assert out(parts, context, "captured")[0] == 0.0
    ball = out(parts, context, "ball_state")
    assert ball[2] < tip[2] - 0.05 and ball[5] < -0.5        # falling freely
    parts, sim, context = scene()
    tip = out(parts, context, "tip_state")[:3]
    set_ball(parts, context, tip + [0.0, 0.0, -0.01])
    sim.Initialize()
    sim.AdvanceTo(0.2)
    assert out(parts, context, "captured")[0] == 1.0
    parts.diagram.GetInputPort("release").FixValue(context, [1.0])
    sim.AdvanceTo(0.5)
    assert out(parts, context, "captured")[0] == 0.0
    assert out(parts, context, "gap")[0] > 0.1               # gone, not caught again


def test_pendulum_string_swings_at_its_period():
    ball = BallParams(string_length_cm=40.0)
    pivot = np.array([0.6, 0.0, 0.0])                          # away from the arm
    parts, sim, context = scene(ball, pivot)
    angle = np.radians(10)
    start = pivot + 0.4 * np.array([np.sin(angle), 0.0, -np.cos(angle)])
    set_ball(parts, context, start)
    sim.Initialize()
    times, xs = [], []
    for k in range(1, 301):
        sim.AdvanceTo(k * 0.005)
        times.append(k * 0.005)
        xs.append(out(parts, context, "ball_state")[0] - pivot[0])
    xs = np.array(xs)
    crossings = np.array(times)[1:][np.diff(np.sign(xs)) != 0]
    period = 2 * np.mean(np.diff(crossings))
    assert period == pytest.approx(2 * np.pi * np.sqrt(0.4 / 9.81), rel=0.05)
    distance = np.linalg.norm(out(parts, context, "ball_state")[:3] - pivot)
    assert distance == pytest.approx(0.4, abs=0.01)


def test_bad_ball_params():
    with pytest.raises(ValueError, match="mass_g"):
        validate_ball(dc.replace(BallParams(), mass_g=0.0), 1e-3)
    with pytest.raises(ValueError, match="too stiff"):
        validate_ball(dc.replace(BallParams(), hold_stiffness_n_per_m=1e5), 1e-3)


def test_contact_monitor_counts_the_steps_a_ball_rests_on_a_body():
    """A ball dropped on a fixed box of our own touches it; one held above it never does.

    Named as the tip body, the box is the held ball's seat on the magnet: its
    contact counts only while the magnet does not hold the ball.
    """
    from pydrake.geometry import Box
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
    from pydrake.systems.framework import DiagramBuilder

    from plants.arm.ball import AddBall, BallContactMonitor, ball_contact_properties

    def drop(height_m, held=False):
        dt = 1e-3
        builder = DiagramBuilder()
        plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=dt,
                                                          discrete_contact_approximation="lagged"),
                                     builder)
        params = BallParams()
        plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform([0, 0, -0.05]),
                                        Box(0.2, 0.2, 0.1), "floor",
                                        ball_contact_properties(params))
        ball = AddBall(plant, params)
        plant.Finalize()
        monitor = builder.AddSystem(BallContactMonitor(ball.index(), plant.world_body().index(),
                                                       dt))
        builder.Connect(plant.get_contact_results_output_port(),
                        monitor.GetInputPort("contact_results"))
        diagram = builder.Build()
        sim = Simulator(diagram)
        context = sim.get_mutable_context()
        monitor.GetInputPort("captured").FixValue(monitor.GetMyMutableContextFromRoot(context),
                                                  [1.0 if held else 0.0])
        plant.SetFreeBodyPose(plant.GetMyMutableContextFromRoot(context), ball,
                              RigidTransform([0.0, 0.0, height_m]))
        sim.AdvanceTo(0.5)
        steps = monitor.GetOutputPort("contact_steps").Eval(
            monitor.GetMyContextFromRoot(context))[0]
        z = plant.GetFreeBodyPose(plant.GetMyContextFromRoot(context), ball).translation()[2]
        return steps, z

    # From 5 cm the ball lands after 0.1 s and rests on the box for most of the rest.
    steps, z = drop(0.07)
    assert 200 < steps <= 500
    # It rests on the box's top (z = 0) on its 2 cm radius, sunk by about m g / k.
    assert z == pytest.approx(0.02, abs=1e-3)
    # Far above the box it falls freely for 0.5 s and touches nothing.
    steps, z = drop(2.0)
    assert steps == 0 and z < 2.0 - 1.0
    # The same rest on the tip body while held is the magnet's seat, not a touch.
    steps, z = drop(0.07, held=True)
    assert steps == 0 and z == pytest.approx(0.02, abs=1e-3)


def test_bad_contact_material():
    with pytest.raises(ValueError, match="friction"):
        validate_ball(dc.replace(BallParams(), friction=-0.1), 1e-3)
    with pytest.raises(ValueError, match="contact_stiffness_n_per_m"):
        validate_ball(dc.replace(BallParams(), contact_stiffness_n_per_m=0.0), 1e-3)
