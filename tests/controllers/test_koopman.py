import dataclasses as dc
import warnings

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers.koopman import (
    Episode,
    KoopmanModel,
    Observables,
    RankDeficientWarning,
    fit_hdmdc,
    fit_static_operator,
    from_arm_record,
    length_normalized_rms_pct,
    reduce_model,
    select_modes,
    snapshot_matrices,
    solve_least_squares,
    solve_normal_equations,
    spectrum,
    split_samples,
    step_normalized_rms,
)


def linear_system(seed=0, n=3, p=3):
    """A stable, oscillatory discrete system with a second-order memory."""
    rng = np.random.default_rng(seed)
    A0 = 0.6 * np.linalg.qr(rng.normal(size=(n, n)))[0]
    A1 = 0.3 * np.diag(rng.uniform(-1, 1, n))
    B = rng.normal(size=(n, p))
    return A0, A1, B


def run(system, inputs, x0=None):
    """x[k+1] = A0 x[k] + A1 x[k-1] + B u[k]."""
    A0, A1, B = system
    n = len(A0)
    x = np.zeros((len(inputs), n))
    x[0] = 0 if x0 is None else x0
    prev = np.zeros(n)
    for k in range(len(inputs) - 1):
        x[k + 1] = A0 @ x[k] + A1 @ prev + B @ inputs[k]
        prev = x[k]
    return x


def episodes_of(system, count=3, T=200, seed=1):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        u = rng.normal(size=(T, system[2].shape[1]))
        out.append(Episode(run(system, u, rng.normal(size=len(system[0]))), u, name=f"e{i}"))
    return out


def test_exact_recovery_of_a_delayed_linear_system():
    system = linear_system()
    A0, A1, B = system
    # The first sample of each episode has x[-1] = 0; one delay makes the
    # system exactly linear in z = [x_k, x_{k-1}] from sample 1 on.
    model = fit_hdmdc(episodes_of(system), Observables(delays=1), dt=0.1)
    n = len(A0)
    np.testing.assert_allclose(model.A[:n], np.hstack([A0, A1]), atol=1e-10)
    np.testing.assert_allclose(model.B[:n], B, atol=1e-10)
    # The delay block is the exact shift.
    np.testing.assert_allclose(model.A[n:], np.hstack([np.eye(n), np.zeros((n, n))]),
                               atol=1e-10)
    np.testing.assert_allclose(model.B[n:], 0.0, atol=1e-10)
    assert model.info.rank == model.info.unknowns and np.isfinite(model.info.condition)


def test_state_only_model_cannot_recover_the_delay():
    system = linear_system()
    model = fit_hdmdc(episodes_of(system), Observables(delays=0), dt=0.1)
    pred, actual, _ = model.one_step(episodes_of(system, seed=5))
    assert np.abs(pred - actual).max() > 1e-3


def test_lifting_never_mixes_episodes():
    a = Episode(np.arange(10.0)[:, None], np.zeros((10, 1)), name="a")
    b = Episode(100 + np.arange(6.0)[:, None], np.ones((6, 1)), name="b")
    Z, Zn, U, ids = snapshot_matrices([a, b], Observables(delays=2))
    assert len(Z) == (10 - 3) + (6 - 3)
    # Each row's entries come from one episode: values < 100 or all >= 100.
    rows = np.hstack([Z, Zn])
    assert np.all((rows < 100).all(axis=1) | (rows >= 100).all(axis=1))
    np.testing.assert_array_equal(Z[0], [2.0, 1.0, 0.0])
    np.testing.assert_array_equal(Zn[0], [3.0, 2.0, 1.0])
    np.testing.assert_array_equal(U[ids == 1], 1.0)


@settings(max_examples=30, deadline=None)
@given(lengths=st.lists(st.integers(min_value=1, max_value=12), min_size=1, max_size=5),
       delays=st.integers(min_value=0, max_value=4), order=st.integers(min_value=1, max_value=3))
def test_no_lifted_column_mixes_two_episodes(lengths, delays, order):
    lengths = [T for T in lengths if T >= delays + 2]
    if not lengths:
        return
    # Episode i's states lie in [1000 (i + 1), 1000 (i + 1) + 1): its owner is readable
    # from any lifted entry of power 1.
    episodes = [Episode(1000.0 * (i + 1) + np.arange(T, dtype=float)[:, None] / 100,
                        np.full((T, 1), float(i)), name=f"e{i}") for i, T in enumerate(lengths)]
    obs = Observables(delays=delays, order=order)
    Z, Zn, U, ids = snapshot_matrices(episodes, obs)
    assert len(Z) == sum(T - delays - 1 for T in lengths)
    first_power = np.hstack([Z, Zn])[:, ::order]  # x_k, x_{k-1}, ... of z and z+
    np.testing.assert_array_equal(np.floor(first_power / 1000.0) - 1,
                                  np.repeat(ids[:, None], first_power.shape[1], axis=1))
    np.testing.assert_array_equal(U[:, 0], ids)


def test_results_do_not_depend_on_episode_order():
    episodes = episodes_of(linear_system(3), count=4)
    obs = Observables(delays=2)
    a = fit_hdmdc(episodes, obs, dt=0.1)
    b = fit_hdmdc(episodes[::-1], obs, dt=0.1)
    np.testing.assert_allclose(a.A, b.A, atol=1e-10)
    np.testing.assert_allclose(a.B, b.B, atol=1e-10)


def test_observables_lift_and_output_matrix():
    obs = Observables(delays=1, order=2)
    x = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])
    z = obs.lift(x)
    np.testing.assert_array_equal(z[0], [3, 4, 9, 16, 1, 2, 1, 4])
    assert obs.dimension(2) == 8
    np.testing.assert_array_equal(z @ obs.output_matrix(2).T, x[1:])
    np.testing.assert_array_equal(obs.lift_history(x), z[-1])


def test_multi_step_simulation_matches_a_hand_loop():
    system = linear_system(4)
    episodes = episodes_of(system)
    model = fit_hdmdc(episodes, Observables(delays=1), dt=0.1)
    test = episodes_of(system, count=1, T=50, seed=9)[0]
    pred, actual = model.simulate_episode(test)
    z = np.concatenate([test.states[1], test.states[0]])
    for k in range(1, test.length):
        np.testing.assert_allclose(pred[k - 1], z[:3], atol=1e-9)
        z = model.A @ z + model.B @ test.inputs[k]
    # The system is exactly linear in z, so the whole rollout matches.
    np.testing.assert_allclose(pred, actual, atol=1e-8)


def test_error_measures_hand_values():
    pred = np.array([[1.0, 0.0], [0.0, 2.0]])
    actual = np.array([[0.0, 0.0], [0.0, 0.0]])
    previous = np.array([[0.0, 2.0], [0.0, 1.0]])
    # Errors 1 and 2, steps 2 and 1: e = 0.5 and 2.
    assert step_normalized_rms(pred, actual, previous) == pytest.approx(np.sqrt((0.25 + 4) / 2))
    assert length_normalized_rms_pct(pred, actual, 0.5) == pytest.approx(
        100 * np.sqrt((4 + 16) / 2))


def test_spectrum_biorthonormal_and_frequencies():
    model = fit_hdmdc(episodes_of(linear_system(5)), Observables(delays=2), dt=1 / 60)
    spec = spectrum(model)
    assert spec.biorthogonality_error() < 1e-10
    np.testing.assert_allclose(model.A @ spec.modes, spec.modes * spec.eigenvalues, atol=1e-10)
    # phi(A z) = lambda phi(z) without input.
    z = np.random.default_rng(0).normal(size=model.lifted_dim)
    np.testing.assert_allclose(spec.eigenfunctions(model.A @ z),
                               spec.eigenvalues * spec.eigenfunctions(z), atol=1e-10)
    lam = 0.9 * np.exp(1j * 2 * np.pi * 3 / 60)
    hand = dc.replace(spec, eigenvalues=np.array([lam]))
    assert hand.frequency_hz[0] == pytest.approx(3.0)
    s = np.log(lam)
    assert hand.damping_ratio[0] == pytest.approx(-s.real / abs(s))


def test_reduced_model_of_all_modes_equals_the_full_model():
    episodes = episodes_of(linear_system(6))
    model = fit_hdmdc(episodes, Observables(delays=2), dt=0.1)
    spec = spectrum(model)
    test = episodes_of(linear_system(6), count=1, T=60, seed=11)
    for projection in ("biorthogonal", "least_squares", "pseudo_inverse"):
        full = reduce_model(model, spec, range(model.lifted_dim), projection)
        for M in (full.A, full.B, full.C):
            assert np.isrealobj(M)
        np.testing.assert_allclose(full.one_step(test)[0], model.one_step(test)[0], atol=1e-9)
        np.testing.assert_allclose(full.simulate_episode(test[0])[0],
                                   model.simulate_episode(test[0])[0], atol=1e-8)
    with pytest.raises(ValueError, match="projection"):
        reduce_model(model, spec, [0], "oblique")


def test_mode_selection_keeps_conjugate_pairs():
    model = fit_hdmdc(episodes_of(linear_system(7)), Observables(delays=2), dt=0.1)
    spec = spectrum(model)
    Z = snapshot_matrices(episodes_of(linear_system(7)), model.observables)[0]
    power = spec.mode_power(Z, "mean")
    assert np.all(spec.mode_power(Z, "max") >= power)
    for count in range(1, model.lifted_dim + 1):
        chosen = select_modes(spec, power, count)
        assert count <= len(chosen) <= count + 1
        chosen_lams = spec.eigenvalues[chosen]
        for lam in chosen_lams:
            assert np.min(np.abs(chosen_lams - np.conj(lam))) < 1e-9
        reduced = reduce_model(model, spec, chosen)
        assert reduced.order == len(chosen)
        np.testing.assert_allclose(reduced.projection @ reduced.basis, np.eye(reduced.order),
                                   atol=1e-9)


def test_static_operator_recovers_a_known_map():
    rng = np.random.default_rng(3)
    G_true = rng.normal(size=(2, 3))
    episodes = []
    for i in range(4):
        steps = rng.normal(size=(6, 3))
        x = np.repeat(steps, 10, axis=0)
        u = x @ G_true.T
        settled = np.tile(np.r_[np.zeros(5, bool), np.ones(5, bool)], 6)
        episodes.append(Episode(x, u, settled, np.repeat(np.arange(6), 10), name=f"s{i}"))
    op = fit_static_operator(episodes, Observables(delays=0))
    np.testing.assert_allclose(op.G, G_true, atol=1e-10)
    assert op.columns == 24
    # With delays the settled lift is the state repeated; G z still gives u.
    op2 = fit_static_operator(episodes, Observables(delays=2))
    z = np.tile(np.array([0.3, -0.2, 0.5]), 3)
    np.testing.assert_allclose(op2(z), G_true @ z[:3], atol=1e-9)


def test_save_and_load(tmp_path):
    model = fit_hdmdc(episodes_of(linear_system()), Observables(delays=1, order=2), dt=0.05)
    path = model.save(tmp_path / "model.npz")
    loaded = KoopmanModel.load(path)
    np.testing.assert_array_equal(loaded.A, model.A)
    np.testing.assert_array_equal(loaded.B, model.B)
    assert loaded.observables == model.observables and loaded.dt == 0.05
    assert loaded.info.rank == model.info.rank and loaded.info.path == model.info.path
    np.testing.assert_array_equal(loaded.info.singular_values, model.info.singular_values)


def test_tikhonov_and_rank_reporting():
    system = linear_system()
    episodes = episodes_of(system)
    ridge = fit_hdmdc(episodes, Observables(delays=1), dt=0.1, tikhonov=1e3)
    plain = fit_hdmdc(episodes, Observables(delays=1), dt=0.1)
    assert np.linalg.norm(ridge.A) < np.linalg.norm(plain.A)
    # A repeated input column makes the snapshot matrix rank deficient: said, not hidden.
    twin = [Episode(e.states, np.hstack([e.inputs, e.inputs[:, :1]]), name=e.name)
            for e in episodes]
    with pytest.warns(RankDeficientWarning, match="rank"):
        model = fit_hdmdc(twin, Observables(delays=1), dt=0.1)
    assert model.info.rank == model.info.unknowns - 1
    assert model.info.condition == float("inf")


def relative(X, reference):
    return np.linalg.norm(X - reference) / np.linalg.norm(reference)


def snapshot_problem(singular_values, rows=400, seed=0):
    """(omega with exactly these singular values, target)."""
    rng = np.random.default_rng(seed)
    n = len(singular_values)
    left = np.linalg.qr(rng.normal(size=(rows, n)))[0]
    right = np.linalg.qr(rng.normal(size=(n, n)))[0]
    omega = left @ np.diag(singular_values) @ right.T
    return omega, omega @ rng.normal(size=(n, 5)) + 1e-3 * rng.normal(size=(rows, 5))


def test_normal_equations_give_the_svd_fit_when_well_conditioned():
    episodes = episodes_of(linear_system(8), count=4)
    obs = Observables(delays=2, order=2)
    model = fit_hdmdc(episodes, obs, dt=0.1)
    assert model.info.path == "normal"
    Z, Zn, U, _ = snapshot_matrices(episodes, obs)
    X, rank, condition, s = solve_least_squares(np.hstack([Z, U]), Zn)
    assert relative(model.A, X[:len(Z.T)].T) < 1e-6
    assert relative(model.B, X[len(Z.T):].T) < 1e-6
    # The info from the Gram matrix's eigenvalues is the SVD's.
    assert model.info.rank == rank == model.info.unknowns
    assert model.info.condition == pytest.approx(condition, rel=1e-6)
    assert model.info.effective_condition == pytest.approx(condition, rel=1e-6)
    np.testing.assert_allclose(model.info.singular_values, s, rtol=1e-6)
    # The ridge too: (G + lam I) X = omega^T target is the SVD's s / (s^2 + lam).
    ridge = fit_hdmdc(episodes, obs, dt=0.1, tikhonov=10.0)
    X_ridge = solve_least_squares(np.hstack([Z, U]), Zn, 10.0)[0]
    assert ridge.info.path == "normal" and relative(ridge.A, X_ridge[:len(Z.T)].T) < 1e-6


def test_refined_normal_equations_keep_the_svd_accuracy():
    # cond(G) = 1e8: the plain Cholesky solve is off by about eps cond(G) ~ 3e-9,
    # its refinement step brings it to the SVD's solution.
    omega, target = snapshot_problem(np.logspace(0, -4, 12))
    X, rank, condition, s, path = solve_normal_equations(omega, target)
    assert path == "normal" and rank == 12
    assert relative(X, solve_least_squares(omega, target)[0]) < 1e-10
    assert condition == pytest.approx(1e4, rel=1e-6)
    np.testing.assert_allclose(s, np.logspace(0, -4, 12), rtol=1e-6)


def test_rank_deficient_fit_falls_back_to_the_minimum_norm_svd():
    # Complementary antagonists, as in Robot 1: u3 = 1 - u1 and u4 = 1 - u2, so
    # u1 - u2 + u3 - u4 = 0 on every sample and one input direction is unidentified.
    system = linear_system(9, p=2)
    episodes = []
    for e in episodes_of(system):
        u = 1 / (1 + np.exp(-e.inputs))
        episodes.append(Episode(e.states, np.hstack([u, 1 - u]), name=e.name))
    obs = Observables(delays=1)
    with pytest.warns(RankDeficientWarning):
        model = fit_hdmdc(episodes, obs, dt=0.1)
    assert model.info.path == "svd"
    assert model.info.rank == model.info.unknowns - 1 and model.info.condition == float("inf")
    Z, Zn, U, _ = snapshot_matrices(episodes, obs)
    X = solve_least_squares(np.hstack([Z, U]), Zn)[0]
    np.testing.assert_array_equal(np.hstack([model.A, model.B]), X.T)
    # Minimum norm: no part of B along the unidentified direction.
    null = np.array([1.0, -1.0, 1.0, -1.0]) / 2
    assert np.abs(model.B @ null).max() < 1e-9 * np.abs(model.B).max()


def test_ill_conditioned_full_rank_problem_takes_the_svd():
    # cond(omega) = 1e6, so cond(G) = 1e12: above the normal equations' limit.
    omega, target = snapshot_problem(np.logspace(0, -6, 12))
    X, rank, condition, s, path = solve_normal_equations(omega, target)
    assert path == "svd" and rank == 12
    assert condition == pytest.approx(1e6, rel=1e-6)
    np.testing.assert_array_equal(X, solve_least_squares(omega, target)[0])
    # The limit decides: just above cond(G) the same problem is solved by Cholesky,
    # to the accuracy the normal equations have there (eps cond(G) ~ 1e-4).
    X_normal, _, _, _, path = solve_normal_equations(omega, target, max_gram_condition=2e12)
    assert path == "normal" and relative(X_normal, X) < 1e-3
    # And a fit whose states differ in scale by 1e6 (units) does the same.
    system = linear_system(10)
    scale = np.array([1.0, 1.0, 1e-6])
    episodes = [Episode(e.states * scale, e.inputs, name=e.name) for e in episodes_of(system)]
    model = fit_hdmdc(episodes, Observables(delays=1), dt=0.1)
    assert model.info.path == "svd" and model.info.rank == model.info.unknowns
    A0, A1, B = system
    np.testing.assert_allclose(model.B[:3] / scale[:, None], B, rtol=1e-6, atol=1e-9)


def test_failed_cholesky_falls_back_to_the_svd(monkeypatch):
    omega, target = snapshot_problem(np.logspace(0, -1, 6))
    assert solve_normal_equations(omega, target)[-1] == "normal"

    def fail(*args, **kwargs):
        raise np.linalg.LinAlgError("not positive definite")

    monkeypatch.setattr(scipy.linalg, "cho_factor", fail)
    X, rank, _, _, path = solve_normal_equations(omega, target)
    assert path == "svd" and rank == 6
    np.testing.assert_array_equal(X, solve_least_squares(omega, target)[0])


@pytest.mark.parametrize("kwargs, match", [
    (dict(tikhonov=-1.0), "tikhonov"),
    (dict(max_gram_condition=0.5), "max_gram_condition"),
])
def test_normal_equations_reject_bad_settings(kwargs, match):
    omega, target = snapshot_problem(np.ones(3))
    with pytest.raises(ValueError, match=match):
        solve_normal_equations(omega, target, **kwargs)


def test_fit_info_names_its_path():
    info = fit_hdmdc(episodes_of(linear_system()), Observables(delays=1), dt=0.1).info
    with pytest.raises(ValueError, match="path"):
        dc.replace(info, path="qr")


def test_split_samples_budget():
    episodes = episodes_of(linear_system(), count=3, T=50)
    head = split_samples(episodes, 120)
    assert [e.length for e in head] == [50, 50, 20]


@pytest.mark.parametrize("make, match", [
    (lambda: Episode(np.full((5, 2), np.nan), np.zeros((5, 1))), "NaN"),
    (lambda: Episode(np.zeros((5, 2)), np.zeros((7, 1))), r"off by \+2"),
    (lambda: Episode(np.zeros((5, 2)), np.zeros((5, 1)), settled=np.zeros(4)), "settled"),
])
def test_bad_episodes(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_fits():
    short = Episode(np.zeros((3, 2)), np.zeros((3, 1)), name="short")
    with pytest.raises(ValueError, match=r"short has 3 samples.*short by 2"):
        fit_hdmdc([short], Observables(delays=3), dt=0.1)
    few = Episode(np.random.default_rng(0).normal(size=(6, 4)), np.zeros((6, 1)))
    with pytest.raises(ValueError, match=r"fewer than the \d+ unknowns.*short by"):
        fit_hdmdc([few], Observables(delays=1), dt=0.1)
    a = Episode(np.zeros((10, 2)), np.zeros((10, 1)), name="a")
    b = Episode(np.zeros((10, 3)), np.zeros((10, 1)), name="b")
    with pytest.raises(ValueError, match="dims"):
        fit_hdmdc([a, b], Observables(), dt=0.1)
    with pytest.raises(ValueError, match="delays"):
        Observables(delays=-1)
    with pytest.raises(ValueError, match="tikhonov"):
        fit_hdmdc(episodes_of(linear_system()), Observables(), dt=0.1, tikhonov=-1.0)
    with pytest.raises(ValueError, match="settled"):
        fit_static_operator(episodes_of(linear_system()), Observables())


def test_no_warning_on_a_well_posed_fit():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit_hdmdc(episodes_of(linear_system()), Observables(delays=2), dt=0.1)


def test_arm_records_line_up_inputs_with_the_motion_they_cause():
    from plants.arm.params import load_arm
    from plants.arm.sensors import MarkerParams
    from plants.arm.simulation import ArmSimulation

    arm = load_arm("robot1")
    inputs = np.tile([0.3, 0.3, 0.3, 0.3], (12, 1))
    inputs[5:, 0] = 0.85
    record = ArmSimulation(arm, MarkerParams(count=4, noise_mm=0.0)).run(inputs, 60.0)
    episode = from_arm_record(record)
    moved = np.linalg.norm(np.diff(episode.states, axis=0), axis=1)
    # inputs[k] acts between states[k] and states[k + 1]: nothing moves before the step.
    assert np.all(moved[:5] < 1e-9) and moved[5] > 1e-5
    assert episode.inputs[5, 0] == 0.85 and episode.inputs[4, 0] == 0.3
