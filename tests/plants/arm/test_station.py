import dataclasses as dc

import numpy as np
import pytest

from plants.arm.ball import BallParams
from plants.arm.sensors import MarkerParams
from plants.arm.station import (
    ArmScenario,
    DrawPath,
    DrawPoint,
    LoadArmScenario,
    MakeArmStation,
    PointState,
    SetArmCamera,
    set_ball,
    validate_scenario,
)

MARKERS = MarkerParams(count=4, noise_mm=0.0)


def port_names(diagram, inputs: bool) -> set[str]:
    count = diagram.num_input_ports() if inputs else diagram.num_output_ports()
    get = diagram.get_input_port if inputs else diagram.get_output_port
    return {get(i).get_name() for i in range(count)}


def test_scenarios_file_loads_each_arm_and_validates():
    for name in ("robot1", "robot1_ball", "robot2"):
        scenario = LoadArmScenario(name)
        validate_scenario(scenario, scenario.load_arm())
    assert LoadArmScenario("robot1_ball").ball == BallParams()
    assert LoadArmScenario("robot2").markers.layout == "muscles"


def test_station_ports_without_and_with_the_ball():
    plain = MakeArmStation(ArmScenario(markers=MARKERS)).diagram
    assert port_names(plain, True) == {"duty", "tip_force"}
    assert port_names(plain, False) == {"markers", "pressures", "tip_state", "tip_pose"}
    ball = MakeArmStation(ArmScenario(markers=MARKERS, ball=BallParams(),
                                      pivot_m=[0.3, 0.0, 0.0])).diagram
    assert port_names(ball, True) == {"duty", "tip_force", "release"}
    assert port_names(ball, False) == {"markers", "pressures", "tip_state", "tip_pose",
                                       "ball_state", "captured", "gap", "ball_contact_steps"}


def test_station_needs_a_pivot_with_a_ball():
    with pytest.raises(ValueError, match="pivot_m"):
        MakeArmStation(ArmScenario(markers=MARKERS, ball=BallParams()))
    with pytest.raises(ValueError, match="set_ball"):
        station = MakeArmStation(ArmScenario(markers=MARKERS))
        set_ball(station, station.diagram.CreateDefaultContext(), [0, 0, 0])


def test_prebuild_callback_adds_and_exports_a_system():
    def observe(builder, station):
        assert station.diagram is None
        plant = station.arm.plant
        point = builder.AddSystem(PointState(station.arm.segments[0].index()))
        builder.Connect(plant.get_body_poses_output_port(), point.GetInputPort("body_poses"))
        builder.Connect(plant.get_body_spatial_velocities_output_port(),
                        point.GetInputPort("body_spatial_velocities"))
        builder.ExportOutput(point.GetOutputPort("state"), "first_segment")

    station = MakeArmStation(ArmScenario(markers=MARKERS), prebuild_callback=observe)
    context = station.diagram.CreateDefaultContext()
    state = station.diagram.GetOutputPort("first_segment").Eval(context)
    np.testing.assert_allclose(state, np.zeros(6), atol=1e-12)   # the mount's first body


def test_point_state_offsets_the_point_with_the_body_rotation():
    station = MakeArmStation(ArmScenario(markers=MARKERS))
    context = station.diagram.CreateDefaultContext()
    arm = station.arm
    plant_context = arm.plant.GetMyMutableContextFromRoot(context)
    # Hanging straight and still: the tip is one arm length below the mount.
    tip = station.diagram.GetOutputPort("tip_state").Eval(context)
    np.testing.assert_allclose(tip, [0, 0, -arm.params.length, 0, 0, 0], atol=1e-12)
    q = np.zeros(arm.plant.num_positions())
    q[0] = 0.3                                            # bend the first joint
    arm.plant.SetPositions(plant_context, q)
    point = PointState(arm.segments[0].index(), [0.0, 0.0, -1.0])
    point_context = point.CreateDefaultContext()
    poses = arm.plant.get_body_poses_output_port().Eval(plant_context)
    point.GetInputPort("body_poses").FixValue(point_context, poses)
    point.GetInputPort("body_spatial_velocities").FixValue(
        point_context, arm.plant.get_body_spatial_velocities_output_port().Eval(plant_context))
    pose = point.GetOutputPort("pose").Eval(point_context)
    X = poses[int(arm.segments[0].index())]
    np.testing.assert_allclose(pose[:3], X.translation() + X.rotation().multiply([0, 0, -1.0]))
    assert np.linalg.norm(pose[3:]) == pytest.approx(1.0)


def test_validate_scenario_names_the_field():
    scenario = ArmScenario(markers=MARKERS)
    arm = scenario.load_arm()
    with pytest.raises(ValueError, match="training_seeds"):
        validate_scenario(dc.replace(scenario, training_seeds=[]), arm)
    with pytest.raises(ValueError, match="rate_hz"):
        validate_scenario(dc.replace(scenario, rate_hz=0.0), arm)


def test_replay_helpers_draw_beside_the_arm():
    from pydrake.geometry import Meshcat

    meshcat = Meshcat()
    station = MakeArmStation(ArmScenario(markers=MARKERS), meshcat)
    SetArmCamera(meshcat, station.arm.params)
    DrawPath(meshcat, "reference", [[0.1, 0.0, -0.4], [0.0, 0.1, -0.4], [-0.1, 0.0, -0.4]])
    DrawPoint(meshcat, "target", [0.1, 0.0, -0.4])
    assert meshcat.HasPath("/paths/reference") and meshcat.HasPath("/targets/target")
    with pytest.raises(ValueError, match="points"):
        DrawPath(meshcat, "bad", [[0.0, 0.0, 0.0]])
