"""Reduced Koopman models: mode rankings, the error-vs-modes curve, no-motion baselines, LQR."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from controllers.koopman import (
    Episode,
    KoopmanSpectrum,
    Observables,
    fit_hdmdc,
    output_weighted_power,
    reduce_model,
    select_modes,
    spectrum,
)
from controllers.koopman.errors import step_normalized_rms
from controllers.koopman.evaluation import (
    affine_steady_map,
    mode_curve,
    no_motion_errors,
    noise_floor_error,
    reconstruct,
    scored_fraction,
    settled_poses,
)
from controllers.koopman.reduced_lqr import ReducedLqrController, design_reduced_lqr
from controllers.koopman.static import StaticOperator
from tests.controllers.test_koopman_evaluation import delayed_system, episodes


def test_output_weighting_drops_a_mode_the_output_cannot_see():
    spec = KoopmanSpectrum(np.array([0.9, 0.5]), np.eye(2), np.eye(2), 0.1)
    C = np.array([[1.0, 0.0]])
    np.testing.assert_allclose(output_weighted_power(spec, np.array([1.0, 3.0]), C), [1.0, 0.0])
    with pytest.raises(ValueError, match="power"):
        output_weighted_power(spec, np.ones(3), C)


def noisy(eps, seed, sigma=0.01):
    rng = np.random.default_rng(seed)
    return [Episode(e.states + sigma * rng.normal(size=e.states.shape), e.inputs, name=e.name)
            for e in eps]


def test_mode_curve_reaches_the_full_model_with_every_mode():
    # Noise keeps the full model's error away from zero, so the ratios are defined.
    system = delayed_system(4)
    train = noisy(episodes(system), 0)
    model = fit_hdmdc(train, Observables(1, 1), dt=0.1)
    spec = spectrum(model)
    valid = noisy(episodes(system, count=1, seed=3), 1)
    curve = mode_curve(model, spec, train, valid, [1, 3, model.lifted_dim], 0.0)
    assert set(curve.errors) == {(s, p) for s in ("power", "output")
                                 for p in ("biorthogonal", "pseudo_inverse")}
    for key, ratio in curve.ratio(model.lifted_dim).items():
        assert ratio == pytest.approx(1.0, abs=1e-6), key
        assert curve.orders[key][-1] == model.lifted_dim
    # One mode (or a pair) of a six-state system predicts worse than all of them.
    assert all(r > 1.01 for r in curve.ratio(1).values())
    with pytest.raises(ValueError, match="counts"):
        mode_curve(model, spec, train, valid, [0], 0.0)


def test_pseudo_inverse_projection_is_the_texts_formula():
    system = delayed_system(6)
    model = fit_hdmdc(episodes(system), Observables(1, 1), dt=0.1)
    spec = spectrum(model)
    kept = select_modes(spec, np.abs(spec.eigenvalues), 2)
    rom = reduce_model(model, spec, kept, "pseudo_inverse")
    T = rom.basis
    P = np.linalg.pinv(T)
    np.testing.assert_allclose(rom.projection, P, atol=1e-12)
    np.testing.assert_allclose(rom.A, P @ model.A @ T, atol=1e-12)
    np.testing.assert_allclose(rom.B, P @ model.B, atol=1e-12)


def test_no_motion_baselines_hand_values():
    x = np.outer(np.arange(20) * 0.01, [1.0, 0.0, 0.0])  # 1 cm per sample along x
    e = Episode(x, np.zeros((20, 1)), name="ramp")
    step, pct = no_motion_errors([e], Observables(2, 1), 0.0, length=0.5)
    assert step == pytest.approx(1.0) and pct == pytest.approx(2.0)


def test_reconstruction_still_baseline_holds_the_starting_state():
    system = delayed_system(5)
    model = fit_hdmdc(episodes(system), Observables(1, 1), dt=0.1)
    run = episodes(system, count=1, T=40, seed=8)[0]
    seg = reconstruct(model, run, length=2.0)
    held = run.states[1:] - run.states[1]  # one delay: the rollout starts at sample 1
    expected = 100 * np.sqrt(np.mean(np.sum(held**2, axis=1))) / 2.0
    assert seg.still_pct == pytest.approx(expected)
    assert seg.error_pct < 1e-6 < seg.still_pct


def exact_pregain(system):
    """u = B^-1 (I - A0 - A1) x of a settled x, as a static operator on [x; x_prev]."""
    A0, A1, B = system
    G = np.hstack([np.linalg.solve(B, np.eye(3) - A0 - A1), np.zeros((3, 3))])
    return StaticOperator(G, Observables(1, 1), columns=0, rank=3, condition=1.0)


def exact_design(duty_range=(-50.0, 50.0), input_scale=1.0):
    """The LQR on the full-order model; ``input_scale`` scales the model's B (a wrong model)."""
    system = delayed_system(7)
    model = fit_hdmdc(episodes(system), Observables(1, 1), dt=0.1)
    rom = reduce_model(model, spectrum(model), range(model.lifted_dim), "pseudo_inverse")
    rom = dc.replace(rom, B=input_scale * rom.B)
    return system, design_reduced_lqr(rom, exact_pregain(system), duty_range, q_tip=10.0,
                                      r=0.1)


def run_loop(system, design, target, steps=300):
    A0, A1, B = system
    x, prev = np.zeros(3), np.zeros(3)
    for _ in range(steps):
        u = design.control(np.concatenate([x, prev]), target)
        x, prev = A0 @ x + A1 @ prev + B @ u, x
    return x


@pytest.mark.parametrize("input_scale", [1.0, 1.4])
def test_reduced_lqr_drives_the_system_to_a_reachable_target(input_scale):
    # With the pregain, the target is the loop's equilibrium even when the model's
    # steady gain is wrong (its B 40 % too large).
    system, design = exact_design(input_scale=input_scale)
    A0, A1, B = system
    u_star = np.array([0.4, -0.3, 0.2])
    target = np.linalg.solve(np.eye(3) - A0 - A1, B @ u_star)
    np.testing.assert_allclose(run_loop(system, design, target), target, atol=1e-6)
    z_ref, u_ref = design.reference(target)
    np.testing.assert_allclose(z_ref, np.tile(target, 2))
    np.testing.assert_allclose(u_ref, u_star, atol=1e-9)
    if input_scale != 1.0:  # the model's own steady state under u_star is elsewhere
        steady = design.rom.C @ design.steady @ u_star
        assert np.linalg.norm(steady - target) > 0.1 * np.linalg.norm(target)


def test_reduced_lqr_reference_input_respects_the_duty_range():
    (A0, A1, B), design = exact_design(duty_range=(0.0, 0.1))
    far = np.linalg.solve(np.eye(3) - A0 - A1, B @ np.array([5.0, 5.0, 5.0]))
    _, u = design.reference(far)
    assert np.all((u >= 0.0) & (u <= 0.1))
    assert np.all(design.control(np.zeros(6), far) <= 0.1)
    with pytest.raises(ValueError, match="target_pose"):
        design.reference(far[:2])


def test_reduced_lqr_controller_lifts_the_measurements_it_is_given():
    _, design = exact_design()
    controller = ReducedLqrController(design)
    context = controller.CreateDefaultContext()
    x0, target = np.array([0.1, -0.2, 0.05]), np.array([0.3, 0.0, -0.1])
    controller.GetInputPort("markers").FixValue(context, x0)
    controller.GetInputPort("reference").FixValue(context, target)
    simulator = Simulator(controller, context)
    simulator.Initialize()
    np.testing.assert_allclose(controller.GetOutputPort("duty").Eval(context), 0.0)  # mid range
    simulator.AdvanceTo(design.rom.dt + 2e-3)
    np.testing.assert_allclose(controller.GetOutputPort("duty").Eval(context),
                               design.control(np.tile(x0, 2), target))


def test_reduced_lqr_pregain_must_match_the_model():
    system, design = exact_design()
    wrong = dc.replace(exact_pregain(system), observables=Observables(2, 1))
    with pytest.raises(ValueError, match="observables"):
        design_reduced_lqr(design.rom, wrong, (0.0, 1.0))
    short = dc.replace(exact_pregain(system), G=np.zeros((3, 4)))
    with pytest.raises(ValueError, match="shape"):
        design_reduced_lqr(design.rom, short, (0.0, 1.0))


def test_reduced_lqr_needs_delay_observables_and_positive_weights():
    system = delayed_system(7)
    model = fit_hdmdc(episodes(system), Observables(0, 2), dt=0.1)
    rom = reduce_model(model, spectrum(model), range(model.lifted_dim), "pseudo_inverse")
    with pytest.raises(ValueError, match="monomials"):
        design_reduced_lqr(rom, exact_pregain(system), (0.0, 1.0))
    _, design = exact_design()
    with pytest.raises(ValueError, match="q_tip"):
        design_reduced_lqr(design.rom, design.pregain, (0.0, 1.0), q_tip=0.0)


def test_noise_floor_matches_a_predictor_that_knows_the_noise_free_pose():
    # A still arm seen through noise: the oracle predicts the true (constant) pose, and its
    # error is the noise of x+ over the noisy step; E[1 / chi^2_n] = 1 / (n - 2) gives
    # e_RMS^2 = n / (2 (n - 2)).
    n, sigma, T = 45, 5e-4, 4000
    rng = np.random.default_rng(0)
    truth = np.tile(rng.normal(size=n), (T, 1))
    noisy = truth + sigma * rng.normal(size=(T, n))
    episode = [Episode(noisy, np.zeros((T, 1)), name="still")]
    floor = noise_floor_error(episode, Observables(0, 1), sigma, 0.0)
    assert floor == pytest.approx(np.sqrt(n / (2 * (n - 2))), rel=0.02)
    oracle = step_normalized_rms(truth[1:], noisy[1:], noisy[:-1])
    assert floor == pytest.approx(oracle, rel=0.03)
    assert scored_fraction(episode, Observables(0, 1), 0.0) == 1.0
    assert scored_fraction(episode, Observables(0, 1), 1.0) == 0.0
    with pytest.raises(ValueError, match="noise_std"):
        noise_floor_error(episode, Observables(0, 1), -1.0, 0.0)


def test_affine_steady_map_recovers_an_affine_static_map():
    rng = np.random.default_rng(2)
    W = rng.normal(size=(3, 4))  # two inputs and a constant -> four coordinates
    steps, hold = 12, 5
    u = np.repeat(rng.uniform(size=(steps, 2)), hold, axis=0)
    x = np.hstack([u, np.ones((len(u), 1))]) @ W
    label = np.repeat(np.arange(steps), hold)
    settled = np.tile(np.arange(hold) >= 2, steps)
    episode = Episode(x, u, settled=settled, step=label)
    np.testing.assert_allclose(affine_steady_map([episode]), W, atol=1e-10)
    poses, inputs = settled_poses([episode])
    assert poses.shape == (steps, 4) and inputs.shape == (steps, 2)
    with pytest.raises(ValueError, match="settled"):
        settled_poses([Episode(x, u)])
