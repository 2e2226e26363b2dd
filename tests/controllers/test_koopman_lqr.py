import dataclasses as dc

import numpy as np
import pytest
import scipy.linalg
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from controllers.arm_tasks import ArmLoop
from controllers.koopman import Episode, KoopmanModel, Observables, from_arm_record
from controllers.koopman_lqr import (
    KoopmanLqrController,
    KoopmanLqrDesign,
    KoopmanLqrParams,
    ReferenceMap,
    design_koopman_lqr,
)
from plants.arm.params import load_arm
from plants.arm.sensors import MarkerParams
from plants.arm.training import step_episode


def hand_design(K=None, G=None, reference="history", duty_range=(0.3, 0.85)):
    """A 3-state (one tip marker), 2-input design with 2 delays and hand-set gains."""
    n, d, p = 3, 2, 2
    m = n * (d + 1)
    model = KoopmanModel(0.9 * np.eye(m), np.ones((m, p)), Observables(d).output_matrix(n),
                         Observables(d), 1 / 60)
    # Features [1, y, x, y^2, x y, x^2] -> x_ref = (x, y, 0).
    identity = ReferenceMap(np.vstack([np.zeros(3), np.eye(3)[[1, 0]], np.zeros((3, 3))]), 2,
                            slice(0, 3), axes=2)
    params = KoopmanLqrParams(delays=d, reference=reference, duty_range=list(duty_range))
    return KoopmanLqrDesign(params, model, np.zeros((p, m)) if K is None else K, np.zeros((p, 2)),
                            np.zeros((p, m)) if G is None else G, identity, 0.0, 0.9)


def outputs(controller, context):
    return {name: controller.GetOutputPort(name).Eval(context).copy()
            for name in ("duty", "u_static", "u_dynamic")}


def initialize(controller, context, markers, reference):
    controller.GetInputPort("markers").FixValue(context, markers)
    controller.GetInputPort("reference").FixValue(context, reference)
    # The controller's initialization event, as Simulator.Initialize would run it.
    controller.ExecuteInitializationEvents(context)
    return outputs(controller, context)


def step(controller, context, markers, reference):
    controller.GetInputPort("markers").FixValue(context, markers)
    controller.GetInputPort("reference").FixValue(context, reference)
    # The controller's one periodic update, as the simulator would run it.
    context.SetDiscreteState(controller.EvalUniquePeriodicDiscreteUpdate(context))
    return outputs(controller, context)


def test_reference_map_of_the_hand_design_is_the_identity_in_xy():
    design = hand_design()
    np.testing.assert_allclose(design.reference_map([0.1, -0.2, 5.0]), [0.1, -0.2, 0.0])


def test_delay_buffer_shifts_and_parts_sum_to_the_output():
    rng = np.random.default_rng(0)
    K = 0.01 * rng.normal(size=(2, 9))
    G = 0.05 * rng.normal(size=(2, 9))
    controller = KoopmanLqrController(hand_design(K, G, duty_range=(-1.0, 0.5)))
    context = controller.CreateDefaultContext()
    samples = [np.array([0.01 * k, 0.02, -0.4]) for k in range(4)]
    refs = [np.array([0.05, 0.01 * k, 0.0]) for k in range(4)]
    # Until the first update the output sits at mid range.
    out = initialize(controller, context, samples[0], refs[0])
    np.testing.assert_allclose(out["duty"], -0.25)
    for x, r in zip(samples[1:], refs[1:]):
        out = step(controller, context, x, r)
    z = np.concatenate(samples[::-1][:3])          # [x_3, x_2, x_1]
    x_refs = [np.array([r[0], r[1], 0.0]) for r in refs]
    z_ref = np.concatenate(x_refs[::-1][:3])
    np.testing.assert_allclose(context.get_discrete_state(0).get_value(), z)
    np.testing.assert_allclose(out["u_static"], G @ np.tile(x_refs[-1], 3), atol=1e-12)
    np.testing.assert_allclose(out["u_dynamic"], -K @ (z - z_ref), atol=1e-12)
    np.testing.assert_allclose(out["duty"], out["u_static"] + out["u_dynamic"], atol=1e-12)


@pytest.mark.parametrize("reference", ["history", "tiled"])
def test_initialization_lifts_the_first_measurement_and_reference(reference):
    controller = KoopmanLqrController(hand_design(reference=reference))
    context = controller.CreateDefaultContext()
    out = initialize(controller, context, np.array([1.0, 2.0, 3.0]), np.array([0.1, 0.2, 0.0]))
    np.testing.assert_allclose(context.get_discrete_state(0).get_value(), np.tile([1, 2, 3], 3))
    np.testing.assert_allclose(context.get_discrete_state(1).get_value(),
                               np.tile([0.1, 0.2, 0.0], 3))
    np.testing.assert_allclose(out["duty"], 0.575)
    np.testing.assert_allclose(out["u_dynamic"], 0.0)
    # The first update shifts the held measurement and reference into the delay slots.
    step(controller, context, np.array([4.0, 5.0, 6.0]), np.array([0.3, 0.4, 0.0]))
    np.testing.assert_allclose(context.get_discrete_state(0).get_value(),
                               [4, 5, 6, 1, 2, 3, 1, 2, 3])
    np.testing.assert_allclose(context.get_discrete_state(1).get_value(),
                               [0.3, 0.4, 0, 0.1, 0.2, 0, 0.1, 0.2, 0] if reference == "history"
                               else np.tile([0.3, 0.4, 0.0], 3))


def test_simulator_initialize_runs_the_initialization_event():
    # Default state is zeros and mid-range outputs: only the event puts the measurement in z.
    controller = KoopmanLqrController(hand_design())
    builder = DiagramBuilder()
    builder.AddSystem(controller)
    markers = builder.AddSystem(ConstantVectorSource([0.1, -0.2, -0.4]))
    reference = builder.AddSystem(ConstantVectorSource([0.05, 0.03, -0.4]))
    builder.Connect(markers.get_output_port(), controller.GetInputPort("markers"))
    builder.Connect(reference.get_output_port(), controller.GetInputPort("reference"))
    simulator = Simulator(builder.Build())
    context = controller.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    context.SetDiscreteState(4, [7.0])
    simulator.Initialize()
    assert context.get_time() == 0.0
    np.testing.assert_allclose(context.get_discrete_state(0).get_value(),
                               np.tile([0.1, -0.2, -0.4], 3))
    np.testing.assert_allclose(context.get_discrete_state(1).get_value(),
                               np.tile([0.05, 0.03, 0.0], 3))
    np.testing.assert_allclose(context.get_discrete_state(2).get_value(), 0.0)
    np.testing.assert_allclose(controller.GetOutputPort("duty").Eval(context), 0.575)
    assert controller.clipped_count(context) == 0


def test_outputs_are_clipped_and_counted():
    G = np.zeros((2, 9))
    G[0, 0] = 100.0    # a huge pregain on the x coordinate
    controller = KoopmanLqrController(hand_design(G=G))
    context = controller.CreateDefaultContext()
    initialize(controller, context, np.zeros(3), np.array([0.1, 0.0, 0.0]))
    out = step(controller, context, np.zeros(3), np.array([0.1, 0.0, 0.0]))
    assert out["duty"][0] == 0.85 and out["duty"][1] == 0.3
    assert out["u_static"][0] == pytest.approx(10.0)
    assert controller.clipped_count(context) == 2
    step(controller, context, np.zeros(3), np.array([0.1, 0.0, 0.0]))
    assert controller.clipped_count(context) == 4
    # Initialization starts the count again.
    controller.ExecuteInitializationEvents(context)
    assert controller.clipped_count(context) == 0


def test_drake_and_scipy_gains_agree():
    rng = np.random.default_rng(1)
    episodes = []
    for i in range(3):
        u = np.repeat(rng.uniform(0.3, 0.85, size=(20, 2)), 15, axis=0)
        x = np.zeros((len(u), 3))
        for k in range(len(u) - 1):
            x[k + 1] = 0.9 * x[k] + 0.1 * np.array([u[k, 0], u[k, 1], u[k].sum()])
        x += 1e-4 * rng.normal(size=x.shape)
        settled = np.tile(np.arange(15) >= 10, 20)
        episodes.append(Episode(x, u, settled, np.repeat(np.arange(20), 15), name=f"e{i}"))
    params = KoopmanLqrParams(delays=1, q_tip=10.0, q_other=1.0, r=0.5, reference_degree=1)
    design = design_koopman_lqr(episodes, params, 1 / 60)
    A, B = design.model.A, design.model.B
    Q = np.diag(np.r_[np.full(3, 10.0), np.full(3, 1.0)])
    R = 0.5 * np.eye(2)
    X = scipy.linalg.solve_discrete_are(A, B, Q, R)
    K = np.linalg.solve(R + B.T @ X @ B, B.T @ X @ A)
    assert np.linalg.norm(design.K - K) / np.linalg.norm(K) < 1e-7
    assert design.closed_loop_radius < 1
    # LQI adds three integrator states and stays stable.
    lqi = design_koopman_lqr(episodes, dc.replace(params, integral_weight=1.0), 1 / 60)
    assert lqi.Ki.shape == (2, 2) and np.abs(lqi.Ki).max() > 0 and lqi.closed_loop_radius < 1



def test_unstabilizable_models_are_refused(monkeypatch):
    from controllers import koopman_lqr

    # PBH: an unstable mode the input cannot reach, and one it can.
    assert not koopman_lqr._stabilizable(np.diag([1.2, 0.5]), np.array([[0.0], [1.0]]))[0]
    assert koopman_lqr._stabilizable(np.diag([1.2, 0.5]), np.array([[1.0], [0.0]]))[0]
    # The design refuses such a model before any gain is computed.
    rng = np.random.default_rng(2)
    u = np.repeat(rng.uniform(0.3, 0.85, size=(20, 1)), 15, axis=0)
    x = np.cumsum(rng.normal(size=(len(u), 3)), axis=0) * 1e-3
    episode = Episode(x, u, np.tile(np.arange(15) >= 10, 20), np.repeat(np.arange(20), 15))
    monkeypatch.setattr(koopman_lqr, "_stabilizable", lambda A, B: (False, 1.2))
    with pytest.raises(ValueError, match="not stabilizable"):
        design_koopman_lqr([episode], KoopmanLqrParams(delays=0, reference_degree=1), 1 / 60)


@pytest.mark.parametrize("change, field", [
    (dict(r=0.0), "r"), (dict(q_tip=-1.0), "q_tip"), (dict(reference="ahead"), "reference"),
    (dict(delays=-1), "delays"), (dict(q_tip=0.0, q_other=0.0), "q_tip"),
])
def test_bad_params(change, field):
    with pytest.raises(ValueError, match=field):
        design_koopman_lqr([], dc.replace(KoopmanLqrParams(), **change), 1 / 60)


@pytest.fixture(scope="module")
def arm_design():
    arm = load_arm("robot1")
    markers = MarkerParams(count=4)
    # 50 s of steps: on the regulators the muscles span 0-200 kPa, and a 35 s model left the
    # held tip of test_closed_loop_holds_a_static_reference 3.0 cm off (2.5 cm with 50 s).
    record = step_episode(arm, markers, 3, steps=20, hold_s=2.5, rate_hz=60.0, settle_s=0.5,
                          co_contraction="complementary")
    design = design_koopman_lqr([from_arm_record(record)], KoopmanLqrParams(), 1 / 60)
    return arm, markers, design


def test_closed_loop_dimension_checks(arm_design):
    arm, markers, design = arm_design
    with pytest.raises(ValueError, match="marker coordinates"):
        ArmLoop(arm, dc.replace(markers, count=5), design)
    with pytest.raises(ValueError, match="muscles"):
        ArmLoop(load_arm("robot2"), MarkerParams(count=4), design)


def test_closed_loop_initializes_from_the_sensor_pose(arm_design):
    arm, markers, design = arm_design
    loop = ArmLoop(arm, markers, design, seed=4)
    sensor = loop.station.sensor
    pose = sensor.true_positions(sensor.GetMyContextFromRoot(loop.context))
    context = loop.controller.GetMyContextFromRoot(loop.context)
    # The sensor's initialization (unrestricted) ran before the controller's (discrete):
    # the controller holds the noise-free initial pose, not the sensor's zero default.
    assert np.linalg.norm(pose) > 0.1
    np.testing.assert_array_equal(context.get_discrete_state(0).get_value(), np.tile(pose, 3))
    np.testing.assert_array_equal(loop.output("duty"), np.mean(design.params.duty_range))
    # A run from t = 0 re-initializes with its first reference row.
    target = np.array([0.12, 0.05, -0.43])
    loop.run(target[None])
    z_ref = context.get_discrete_state(1).get_value()
    np.testing.assert_allclose(z_ref[-design.model.state_dim:], design.reference_map(target))


def test_closed_loop_holds_a_static_reference(arm_design):
    arm, markers, design = arm_design
    target = np.array([0.12, 0.05, -0.43])
    record = ArmLoop(arm, markers, design, seed=4).run(np.tile(target, (240, 1)))
    assert not record.diverged and record.tip.shape == (240, 3)
    error = np.linalg.norm(record.tip[-60:, :2] - target[:2], axis=1)
    # After 3 s, the last second stays within 3 cm of the target in x-y
    # (radius 13 cm; the model saw 50 s of steps).
    assert error.max() < 0.03
    low, high = arm.duty_range
    assert np.all((record.duty >= low) & (record.duty <= high))


def test_direct_linearization_and_its_lqr():
    from controllers.linearized_lqr import LinearizedLqr, linearize_arm

    arm = load_arm("robot1")
    lin = linearize_arm(arm)
    n = 2 * 2 * arm.segment_count + len(arm.muscles)
    assert lin.A.shape == (n, n) and lin.B.shape == (n, 4)
    # Hanging at rest with damping: the sampled linear dynamics are stable.
    assert np.abs(np.linalg.eigvals(lin.A)).max() < 1
    # Antagonists act in opposite directions on the tip.
    tip_gain = lin.C @ np.linalg.solve(np.eye(n) - lin.A, lin.B)
    assert tip_gain[0, 0] == pytest.approx(-tip_gain[0, 1], rel=1e-3) and abs(tip_gain[0, 0]) > 0
    controller = LinearizedLqr(lin)
    record = controller.hold(arm, [0.1, 0.0, -0.44], 3.0)
    assert not record.diverged
    assert np.linalg.norm(record.tip[-1, :2] - [0.1, 0.0]) < 0.01


def test_reference_map_tells_apart_poses_with_the_same_xy():
    """Past 90 deg the tip swings back toward the axis: two settled poses share (x, y) but not
    the height. A map of (x, y) alone averages them; with z it returns each."""
    low = np.array([0.0, 0.0, -0.4, 0.10, 0.0, -0.30])     # [mid marker, tip]
    high = np.array([0.1, 0.0, -0.3, 0.10, 0.0, -0.05])
    poses = []
    for dx, dy in [(0, 0), (0.01, 0), (0, 0.01), (-0.01, 0), (0, -0.01), (0.01, 0.01)]:
        shift = np.array([dx, dy, 0.0] * 2)
        poses += [low + shift, high + shift]
    settled = np.array(poses)
    tip = slice(3, 6)
    both = ReferenceMap.fit(settled, 1, tip)
    np.testing.assert_allclose(both(high[3:]), high, atol=1e-9)
    np.testing.assert_allclose(both(low[3:]), low, atol=1e-9)
    flat = ReferenceMap.fit(settled, 1, tip, axes=2)
    np.testing.assert_allclose(flat(high[3:]), (low + high) / 2, atol=1e-9)


def test_design_clips_to_the_training_inputs_unless_told():
    rng = np.random.default_rng(0)
    u = np.repeat(rng.uniform(0.2, 0.7, (12, 2)), 20, axis=0)
    x = np.column_stack([u @ [[0.1, 0.0], [0.0, 0.1]], -0.4 + 0.01 * u[:, :1]])
    episode = Episode(x, u, settled=np.tile(np.arange(20) >= 15, 12), step=np.repeat(
        np.arange(12), 20))
    design = design_koopman_lqr([episode], KoopmanLqrParams(delays=0, reference_degree=1), 1 / 60)
    assert design.params.duty_range == pytest.approx([u.min(), u.max()])
    told = design_koopman_lqr([episode], KoopmanLqrParams(delays=0, reference_degree=1,
                                                          duty_range=[0.0, 1.0]), 1 / 60)
    assert told.params.duty_range == [0.0, 1.0]
