import dataclasses as dc

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from plants.arm.excitation import gaussian_inputs, step_inputs
from plants.arm.muscles import (
    braid_angle,
    flow_pair_pressure,
    muscle_tension,
    regulator_setpoint,
    valve_pressure,
)
from plants.arm.params import ArmParams, MuscleParams, load_arm, validate_arm
from plants.arm.plant import AddPneumaticArm, capped_targets, collapse_moment, first_mode
from plants.arm.sensors import MarkerParams, MarkerSensor
from plants.arm.simulation import ArmSimulation, ArmSimulationError
from plants.arm.training import step_episode

ROBOT1 = dc.replace(load_arm("robot1"), segment_count=6)
MARKERS = MarkerParams(count=3, noise_mm=0.0)


def test_braid_angle_and_tension_hand_values():
    # cos(theta_0) = 1 / (sqrt 3 * 0.65) for a 35 % free contraction.
    theta = braid_angle(0.35)
    assert np.cos(theta) == pytest.approx(1 / (np.sqrt(3) * 0.65))
    area = np.pi * 0.0125**2 / 4
    shape = 3 / np.tan(theta) ** 2 - 1 / np.sin(theta) ** 2
    assert muscle_tension(1e5, 0.0, 0.0125, 0.35) == pytest.approx(1e5 * area * shape)
    assert muscle_tension(1e5, 0.0, 0.0125, 0.35, 0.5) == pytest.approx(0.5e5 * area * shape)
    assert muscle_tension(1e5, 0.35, 0.0125, 0.35) == pytest.approx(0.0, abs=1e-9)
    assert muscle_tension(1e5, 0.5, 0.0125, 0.35) == 0.0
    assert muscle_tension(0.0, 0.1, 0.0125, 0.35) == 0.0
    forces = muscle_tension(1e5, np.linspace(0, 0.35, 8), 0.0125, 0.35)
    assert np.all(np.diff(forces) < 0)


def test_bad_pressure_for_tension():
    with pytest.raises(ValueError, match="pressure"):
        muscle_tension(-1.0, 0.0, 0.0125, 0.35)


def test_strap_pulls_a_stretched_muscle_at_any_pressure():
    # 2 % stretch at k_s = 300 N: 6 N unpressurised; a contracted muscle at zero
    # pressure pulls nothing; under pressure the strap adds to the McKibben pull.
    assert muscle_tension(0.0, -0.02, 0.0125, 0.35, strap_stiffness=300.0) == pytest.approx(6.0)
    assert muscle_tension(0.0, 0.1, 0.0125, 0.35, strap_stiffness=300.0) == 0.0
    inflated = muscle_tension(1e5, -0.02, 0.0125, 0.35)
    assert muscle_tension(1e5, -0.02, 0.0125, 0.35, strap_stiffness=300.0) == pytest.approx(
        inflated + 6.0)
    with pytest.raises(ValueError, match="strap_stiffness"):
        muscle_tension(0.0, -0.02, 0.0125, 0.35, strap_stiffness=-1.0)


def test_regulator_setpoint_hand_values():
    # VEAB D2: 1 kPa to 200 kPa over the command [0, 1], clipped outside it.
    p = regulator_setpoint([-0.1, 0.0, 0.25, 0.5, 1.0, 1.2], [0.0, 1.0], 1e3, 2e5)
    np.testing.assert_allclose(p, [1e3, 1e3, 50750.0, 100500.0, 2e5, 2e5])


def test_regulator_floor_is_its_lowest_set_point_not_the_vacuum():
    robot2 = load_arm("robot2")
    assert robot2.valve == "regulator" and robot2.exhaust_pressure < 0
    # The exhaust on vacuum only speeds the venting: at the bottom of the
    # command the muscle sits at the range's 1 kPa, not at -80 kPa.
    assert valve_pressure(0.0, robot2) == pytest.approx(1e3)
    below = dc.replace(robot2, regulator_min_kpa=-90.0)
    with pytest.raises(ValueError, match="regulator_min_kpa"):
        validate_arm(below)


def test_flow_pair_pressure_hand_values():
    # Supply 200 kPa, vacuum -80 kPa; orifices proportional to u and 1 - u.
    u = np.array([0.0, 0.3, 0.5, 0.85, 1.0])
    expected = [-8e4, (0.09 * 2e5 - 0.49 * 8e4) / 0.58, 6e4,
                (0.7225 * 2e5 - 0.0225 * 8e4) / 0.745, 2e5]
    np.testing.assert_allclose(flow_pair_pressure(u, 2e5, -8e4), expected)
    # Atmospheric where u / (1 - u) = sqrt(80 / 200).
    crossing = 1 / (1 + np.sqrt(2e5 / 8e4))
    assert flow_pair_pressure(crossing, 2e5, -8e4) == pytest.approx(0.0, abs=1e-6)
    # The pressure moves over the whole active region [0.3, 0.85] of Sec. 4.2.4.
    p = flow_pair_pressure(np.linspace(0.3, 0.85, 56), 2e5, -8e4)
    assert np.all(np.diff(p) > 0)


def test_sec42_arm_runs_the_flow_pair_and_the_k_lqr_arms_the_regulators():
    assert load_arm("helical_sec42").valve == "flow_pair"
    assert load_arm("helical_sec42").duty_range == [0.3, 0.85]
    assert load_arm("robot1").valve == load_arm("robot2").valve == "regulator"


class ArmFixture:
    def __init__(self, arm, muscle_forces="spatial_reference"):
        builder = DiagramBuilder()
        self.arm = AddPneumaticArm(builder, arm, muscle_forces=muscle_forces)
        builder.ExportInput(self.arm.muscles.GetInputPort("duty"), "duty")
        builder.ExportInput(self.arm.muscles.GetInputPort("tip_force"), "tip_force")
        self.diagram = builder.Build()
        self.context = self.diagram.CreateDefaultContext()
        self.muscle_context = self.arm.muscles.GetMyMutableContextFromRoot(self.context)
        self.diagram.get_input_port(0).FixValue(self.context, np.full(len(arm.muscles), 0.3))
        self.diagram.get_input_port(1).FixValue(self.context, np.zeros(3))

    def set_pressures(self, pressures):
        self.arm.muscles.set_pressures(self.muscle_context, pressures)

    def wrenches(self):
        return self.arm.muscles.segment_wrenches(self.muscle_context)


def test_muscle_forces_pull_against_the_mount_and_vanish_without_pressure():
    f = ArmFixture(ROBOT1)
    f.set_pressures([0, 0, 0, 0])
    assert np.allclose(f.wrenches(), 0.0)
    f.set_pressures([1.5e5, 0, 0, 0])
    w = f.wrenches()
    assert np.abs(w).max() > 1.0
    # Every piece pulls its two ends equally and oppositely, and the first end
    # is the anchor on the mount: the straight arm's segments are pulled up by
    # the tension, the mount down by as much.
    muscle = ROBOT1.muscles[0]
    tension = muscle_tension(1.5e5, 0.0, muscle.diameter_cm * 1e-2,
                             ROBOT1.muscle_max_contraction, ROBOT1.muscle_force_factor)
    np.testing.assert_allclose(w[:, 3:].sum(axis=0), [0.0, 0.0, tension], atol=1e-9)
    forces = f.arm.muscles.GetOutputPort("spatial_forces").Eval(f.muscle_context)
    assert len(forces) == ROBOT1.segment_count


def test_muscles_anchored_on_the_mount_bend_the_mount_joints():
    # The anchor is fixed to the mount, so the first piece turns segment 0:
    # muscle 1 (at +x) tilts it toward +x, about -y, and muscle 3 (+y) about +x.
    f = ArmFixture(dc.replace(ROBOT1, time_step_ms=1.0, muscle_update_ms=1.0), "generalized")
    f.set_pressures([1.5e5, 0, 4e4, 0])
    tau = f.arm.muscles.GetOutputPort("generalized_force").Eval(f.muscle_context)
    about_x, about_y = (tau[j.velocity_start()] for j in f.arm.joints[:2])
    assert about_y < -0.1 and about_x > 0.01
    assert about_y < 3 * -about_x


def test_tip_force_reaches_the_tip_body():
    f = ArmFixture(ROBOT1)
    f.set_pressures([0, 0, 0, 0])
    f.diagram.get_input_port(1).FixValue(f.context, [1.0, 0.0, 0.0])
    w = f.wrenches()
    # atol: the straight arm's contraction is zero up to round-off, which the
    # strap turns into ~1e-13 N along z.
    np.testing.assert_allclose(w[-1, 3:], [1.0, 0.0, 0.0], atol=1e-9)
    assert np.allclose(w[:-1], 0.0)


def test_tip_pose_at_rest():
    out = ArmSimulation(ROBOT1, MARKERS).outputs()
    np.testing.assert_allclose(out["tip_pose"], [0, 0, -ROBOT1.length, 1, 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(out["tip_state"], [0, 0, -ROBOT1.length, 0, 0, 0], atol=1e-9)


def test_symmetric_inputs_keep_the_arm_straight_and_antagonists_bend_it_apart():
    straight = ArmSimulation(ROBOT1, MARKERS).run(np.full((30, 4), 0.6), 60.0)
    np.testing.assert_allclose(straight["tip"][-1][:2], 0.0, atol=1e-6)
    left = ArmSimulation(ROBOT1, MARKERS).run(np.tile([0.85, 0.3, 0.3, 0.3], (30, 1)), 60.0)
    right = ArmSimulation(ROBOT1, MARKERS).run(np.tile([0.3, 0.85, 0.3, 0.3], (30, 1)), 60.0)
    assert left["tip"][-1][0] > 0.05
    assert right["tip"][-1][0] == pytest.approx(-left["tip"][-1][0], rel=1e-6)


def test_sensor_samples_at_exactly_60_hz_with_latency():
    builder = DiagramBuilder()
    arm = AddPneumaticArm(builder, ROBOT1)
    sensor = MarkerSensor(ROBOT1, MarkerParams(count=2, latency_samples=2, noise_mm=0.0),
                          [b.index() for b in arm.segments])
    attribute = sensor.GetUniquePeriodicDiscreteUpdateAttribute()
    assert attribute.period_sec() == pytest.approx(1 / 60)
    assert sensor.marker_count == 2


def sensor_and_context(sim):
    sensor = sim.station.sensor
    return sensor, sensor.GetMyContextFromRoot(sim.context)


def test_sensor_starts_from_the_true_initial_pose_in_every_latency_slot():
    sim = ArmSimulation(ROBOT1, MarkerParams(count=3, latency_samples=2, noise_mm=0.5))
    sensor, context = sensor_and_context(sim)
    pose = sensor.true_positions(context)
    assert np.linalg.norm(pose) > 0.1
    # Noise-free: the initialization draws nothing from the noise generator.
    np.testing.assert_array_equal(context.get_discrete_state(0).get_value(), np.tile(pose, 3))
    np.testing.assert_array_equal(sim.output("markers"), pose)
    # Two periods of latency: the first two outputs are still the initial pose.
    record = sim.run(np.full((3, 4), 0.3), 60.0)
    np.testing.assert_array_equal(record["markers"][:2], np.tile(pose, (2, 1)))
    assert not np.array_equal(record["markers"][2], pose)


def test_sensor_noise_is_the_seeded_sequence_at_each_sample_time():
    seed, noise_mm, samples = 11, 0.5, 6
    sim = ArmSimulation(ROBOT1, MarkerParams(count=3, noise_mm=noise_mm), seed=seed)
    sensor, context = sensor_and_context(sim)
    draws = np.random.default_rng(seed).standard_normal((samples, 9))
    period = 1 / 60
    for k in range(samples):
        # The sample of t = k / rate reads the pose there and is delivered by the next period.
        sim.simulator.AdvanceTo(k * period)
        truth = sensor.true_positions(context)
        sim.simulator.AdvanceTo((k + 1) * period)
        np.testing.assert_allclose(sim.output("markers") - truth, noise_mm * 1e-3 * draws[k],
                                   rtol=0, atol=1e-15)


def test_same_seed_same_data():
    a = step_episode(ROBOT1, MarkerParams(count=2), seed=4, steps=2, hold_s=0.5, rate_hz=60.0,
                     settle_s=0.2)
    b = step_episode(ROBOT1, MarkerParams(count=2), seed=4, steps=2, hold_s=0.5, rate_hz=60.0,
                     settle_s=0.2)
    c = step_episode(ROBOT1, MarkerParams(count=2), seed=5, steps=2, hold_s=0.5, rate_hz=60.0,
                     settle_s=0.2)
    for key in ("inputs", "markers", "tip"):
        np.testing.assert_array_equal(a[key], b[key])
    assert not np.array_equal(a["inputs"], c["inputs"])
    assert a["settled"].sum() == 2 * 12 and len(a["time"]) == 60


def test_out_of_range_inputs_are_clipped_and_counted():
    sim = ArmSimulation(ROBOT1, MARKERS)
    # The regulators' command range is [0, 1].
    sim.run(np.tile([1.2, -0.1, 0.5, 0.5], (3, 1)), 60.0)
    assert sim.clipped_inputs() > 0
    with pytest.raises(ValueError, match="finite"):
        sim.run(np.full((2, 4), np.nan), 60.0)


def test_divergence_is_reported_with_time():
    sim = ArmSimulation(ROBOT1, MARKERS)
    q = sim.plant.GetPositions(sim.plant_context)
    q[0] = 3.5
    sim.plant.SetPositions(sim.plant_context, q)
    with pytest.raises(ArmSimulationError, match=r"t = 0\.017 s: a joint passed 180 deg"):
        sim.run(np.full((1, 4), 0.3), 60.0)


def test_first_mode_in_the_dissertations_band():
    for name in ("robot1", "robot2"):
        omega, zeta, second = first_mode(load_arm(name))
        assert 1.0 < omega / (2 * np.pi) < 5.0
        assert zeta == pytest.approx(load_arm(name).damping_ratio, rel=1e-6)
        assert second > omega


def test_collapse_moment():
    assert collapse_moment(ROBOT1) == pytest.approx(np.pi * 1e5 * 0.01625**3)


def test_step_and_gaussian_inputs():
    rng = np.random.default_rng(0)
    u, settled, step = step_inputs(rng, 4, 3, 1.0, 60.0, [0.3, 0.85], 0.25, "complementary",
                                   [[0, 1], [2, 3]])
    assert u.shape == (180, 4) and settled.sum() == 3 * 15
    np.testing.assert_allclose(u[:, 0] + u[:, 1], 1.15)
    assert np.all((u >= 0.3) & (u <= 0.85))
    u, _, _ = step_inputs(rng, 4, 10, 1.0, 60.0, [0.3, 0.85], 0.25, "floor", [[0, 1], [2, 3]])
    assert np.all(np.minimum(u[:, 0], u[:, 1]) == 0.3)
    g = gaussian_inputs(rng, 3, 10.0, 60.0, [0.3, 0.85])
    assert g.shape == (600, 3) and g.min() == pytest.approx(0.3) and g.max() == pytest.approx(0.85)
    with pytest.raises(ValueError, match="co_contraction"):
        step_inputs(rng, 4, 3, 1.0, 60.0, [0.3, 0.85], 0.25, co_contraction="mixed")


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(muscles=[]), "muscles"),
        (dict(length_cm=0.0), "length_cm"),
        (dict(body_mass_g=-1.0), "body_mass_g"),
        (dict(membrane_stiffness_n_per_m=0.0), "membrane_stiffness_n_per_m"),
        (dict(segment_count=1), "segment_count"),
        (dict(muscles=[MuscleParams(diameter_cm=0.0)]), r"muscles\[0\].diameter_cm"),
        (dict(antagonist_pairs=[[0, 7]]), "antagonist_pairs"),
        (dict(valve="solenoid"), "valve"),
        (dict(exhaust_pressure_kpa=-120.0), "exhaust_pressure_kpa"),
        (dict(duty_range=[0.9, 0.5]), "duty_range"),
        (dict(regulator_min_kpa=300.0), "regulator_min_kpa"),
        (dict(contact_diameter_cm=0.0), "contact_diameter_cm"),
        (dict(muscle_strap_stiffness_n=-1.0), "muscle_strap_stiffness_n"),
        (dict(body_moment_cap="sometimes"), "body_moment_cap"),
    ],
)
def test_bad_arm_params(change, field):
    with pytest.raises(ValueError, match=field):
        validate_arm(dc.replace(ROBOT1, **change))


def test_a_third_arm_is_just_yaml(tmp_path):
    arms = tmp_path / "arms.yaml"
    arms.write_text(
        "robot3:\n  name: robot3\n  length_cm: 30\n  segment_count: 5\n"
        "  muscles: [{angle_deg: 0}, {angle_deg: 180}]\n")
    arm = load_arm("robot3", arms)
    assert isinstance(arm, ArmParams) and len(arm.muscles) == 2
    tip = ArmSimulation(arm, MarkerParams(count=1)).run(np.tile([0.85, 0.3], (20, 1)), 60.0)
    assert tip["tip"][-1][0] > 0


def test_tip_tangent_angle():
    from plants.arm.sensors import tip_tangent_angle_deg

    hanging = np.array([[0, 0, -0.1, 0, 0, -0.2]])
    sideways = np.array([[0, 0, -0.1, 0.1, 0, -0.1]])
    up = np.array([[0, 0, -0.1, 0, 0, 0.0]])
    np.testing.assert_allclose(tip_tangent_angle_deg(np.vstack([hanging, sideways, up])),
                               [0.0, 90.0, 180.0], atol=1e-9)
    with pytest.raises(ValueError, match="two markers"):
        tip_tangent_angle_deg(np.zeros((1, 3)))


def test_capped_targets_hold_the_moment_magnitude_at_collapse():
    # K = 2 N m/rad, M_c = 0.5 N m: the cap starts at |q| = 0.25 rad.
    bend = np.array([[0.1, 0.0], [0.3, 0.4], [0.0, -1.0]])
    targets = capped_targets(bend, 2.0, 0.5)
    # |q| = 0.5: the target moves 0.25 rad along the bend; |q| = 1: 0.75 rad.
    np.testing.assert_allclose(targets, [[0, 0], [0.15, 0.2], [0, -0.75]], atol=1e-12)
    moments = 2.0 * np.linalg.norm(bend - targets, axis=1)
    np.testing.assert_allclose(moments[1:3], 0.5)
    # On the diagonal, 0.283 rad: each axis alone is under the cap (0.4 N m) but
    # the magnitude is over it, so the target moves.
    diagonal = capped_targets([[0.2, 0.2]], 2.0, 0.5)
    assert np.linalg.norm(diagonal) == pytest.approx(np.hypot(0.2, 0.2) - 0.25)


def test_body_moment_cap_feeds_the_plant_its_targets():
    builder = DiagramBuilder()
    arm = dc.replace(ROBOT1, body_moment_cap="magnitude")
    handles = AddPneumaticArm(builder, arm)
    builder.ExportInput(handles.muscles.GetInputPort("duty"), "duty")
    builder.ExportInput(handles.muscles.GetInputPort("tip_force"), "tip_force")
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant = handles.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    q = np.zeros(plant.num_positions())
    # Segment 2 bent 0.3 rad about x and about y: 0.42 rad, past the cap.
    x_joint, y_joint = handles.joints[4], handles.joints[5]
    q[x_joint.position_start()] = q[y_joint.position_start()] = 0.3
    plant.SetPositions(plant_context, q)
    diagram.GetInputPort("duty").FixValue(context, np.zeros(4))
    diagram.GetInputPort("tip_force").FixValue(context, np.zeros(3))
    diagram.ExecuteInitializationEvents(context)
    cap = diagram.GetSubsystemByName("body_moment_cap")
    desired = cap.GetOutputPort("desired_state").Eval(cap.GetMyContextFromRoot(context))
    stiffness = arm.bending_stiffness / arm.segment_length
    expected = capped_targets([[0.3, 0.3]], stiffness, collapse_moment(arm))[0]
    np.testing.assert_allclose(desired[[4, 5]], expected)
    assert np.all(expected > 0)
    desired[[4, 5]] = 0.0
    assert not desired.any()
    # The per-axis cap (the default) keeps straight targets and SAP's limit.
    assert ROBOT1.body_moment_cap == "per_axis"
    straight = AddPneumaticArm(DiagramBuilder(), ROBOT1)
    limits = [straight.plant.get_joint_actuator(i).effort_limit()
              for i in straight.plant.GetJointActuatorIndices()]
    np.testing.assert_allclose(limits, collapse_moment(ROBOT1))
