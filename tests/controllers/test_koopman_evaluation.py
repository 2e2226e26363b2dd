import warnings

import numpy as np
import pytest

from controllers.koopman import (
    Episode,
    KoopmanModel,
    Observables,
    fit_hdmdc,
    fit_static_operator,
    select_modes,
    spectrum,
)
from controllers.koopman.evaluation import (
    budget_sweep,
    check_reduced_model,
    first_within,
    fit_quietly,
    held_out_static_error,
    observables_errors,
    oscillatory_modes_in_band,
    pod_miss_median,
    reconstruct,
    relative_difference,
    sample_sweep,
    split_by_step,
    steady_output,
)


def delayed_system(seed=0, n=3):
    """x[k+1] = A0 x[k] + A1 x[k-1] + B u[k]: one delay makes it exactly linear."""
    rng = np.random.default_rng(seed)
    A0 = 0.6 * np.linalg.qr(rng.normal(size=(n, n)))[0]
    A1 = 0.3 * np.diag(rng.uniform(-1, 1, n))
    return A0, A1, rng.normal(size=(n, n))


def episodes(system, count=3, T=150, seed=1):
    A0, A1, B = system
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        u = rng.normal(size=(T, B.shape[1]))
        x = np.zeros((T, len(A0)))
        x[0] = rng.normal(size=len(A0))
        prev = np.zeros(len(A0))
        for k in range(T - 1):
            x[k + 1] = A0 @ x[k] + A1 @ prev + B @ u[k]
            prev = x[k]
        out.append(Episode(x, u, name=f"e{i}"))
    return out


def rotation_model(dt=0.05):
    """A hand-made state-only model with pairs at 2 Hz (radius 0.95) and 8 Hz (0.9)."""
    blocks = []
    for f, r in ((2.0, 0.95), (8.0, 0.9)):
        a = 2 * np.pi * f * dt
        blocks.append(r * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]))
    A = np.zeros((4, 4))
    A[:2, :2], A[2:, 2:] = blocks
    return KoopmanModel(A, np.eye(4), np.eye(4), Observables(0, 1), dt)


def test_sample_sweep_delays_recover_the_system_and_small_budgets_are_nan():
    system = delayed_system()
    train, valid = episodes(system), episodes(system, count=1, seed=9)
    errors = sample_sweep(train, valid, [Observables(0, 1), Observables(1, 1)], [6, 400],
                          dt=0.1, floor=0.0)
    assert errors.shape == (2, 2)
    # 6 samples hold no more pairs than the unknowns per row (state dimension + inputs).
    assert np.isnan(errors[:, 0]).all()
    assert errors[1, 1] < 1e-8 < errors[0, 1]


def test_budget_sweep_and_observables_errors_agree_on_the_same_fit():
    system = delayed_system(2)
    train, evaluation = episodes(system), episodes(system, count=1, seed=5)
    table = budget_sweep(train, evaluation, [0, 1], [450], dt=0.1, length=2.0)
    again = observables_errors(train, evaluation, [Observables(0, 1), Observables(1, 1)], 0.1,
                               2.0)
    np.testing.assert_allclose(table[:, 0], again, rtol=1e-12)
    assert table[1, 0] < 1e-6 < table[0, 0]


def test_first_within():
    assert first_within([1, 2, 3, 4], [10.0, 5.2, 5.0, 5.1], 0.05) == 2
    assert first_within([1, 2, 3], [10.0, 5.2, 5.0], 0.0) == 3
    with pytest.raises(ValueError, match="same non-zero length"):
        first_within([1, 2], [1.0], 0.05)
    with pytest.raises(ValueError, match="within"):
        first_within([1], [1.0], -0.1)


def test_oscillatory_modes_in_band_counts_pairs_once_and_only_strong_ones():
    spec = spectrum(rotation_model())
    flat = np.zeros(4)
    assert oscillatory_modes_in_band(spec, flat, 1.0, 5.0) == 1
    assert oscillatory_modes_in_band(spec, flat, 1.0, 9.0) == 2
    weak_fast = np.where(spec.frequency_hz > 5, -5.0, 0.0)
    assert oscillatory_modes_in_band(spec, weak_fast, 1.0, 9.0, decades=3.0) == 1
    assert oscillatory_modes_in_band(spec, weak_fast, 1.0, 9.0, decades=6.0) == 2


def test_reduced_model_of_every_mode_matches_the_full_model():
    system = delayed_system(4)
    model = fit_hdmdc(episodes(system), Observables(1, 1), dt=0.1)
    spec = spectrum(model)
    valid = episodes(system, count=1, seed=3)
    check = check_reduced_model(model, spec, range(model.lifted_dim), valid, 0.0, 1.0)
    assert check.order == model.lifted_dim
    assert check.modal_error == pytest.approx(check.full_error, abs=1e-9)
    assert check.least_squares_error == pytest.approx(check.full_error, abs=1e-9)
    assert check.reconstruction_pct < 1e-8
    assert check.span_miss_median < 1e-10
    assert check.mode_matrix_condition >= 1.0
    few = select_modes(spec, np.arange(model.lifted_dim, 0, -1.0), 2)
    small = check_reduced_model(model, spec, few, valid, 0.0, 1.0)
    assert small.reconstruction_pct > 1e-3 and small.span_miss_median > 1e-3


def test_pod_miss_falls_with_its_directions_to_zero():
    system = delayed_system(4)
    train, valid = episodes(system), episodes(system, count=1, seed=3)
    obs = Observables(1, 1)
    assert pod_miss_median(train, valid, obs, 6) < 1e-10
    misses = [pod_miss_median(train, valid, obs, k) for k in (1, 3, 5)]
    assert misses[0] > misses[1] > misses[2] > 0
    with pytest.raises(ValueError, match="count"):
        pod_miss_median(train, valid, obs, 0)


def test_reconstruct_an_exact_model_and_split_by_step():
    system = delayed_system(5)
    model = fit_hdmdc(episodes(system), Observables(1, 1), dt=0.1)
    run = episodes(system, count=1, T=80, seed=7)[0]
    labelled = Episode(run.states, run.inputs, step=np.repeat([-1, 0, 1, 2], 20), name="c")
    parts = split_by_step(labelled)
    assert [p.length for p in parts] == [20, 20, 20]
    assert [p.name for p in parts] == ["c/0", "c/1", "c/2"]
    np.testing.assert_array_equal(parts[1].states, run.states[40:60])
    seg = reconstruct(model, parts[0], length=1.0)
    assert seg.predicted.shape == seg.measured.shape == (19, 3)
    assert seg.error_pct < 1e-6
    assert seg.swing_ratio == pytest.approx(1.0, abs=1e-6)
    with pytest.raises(ValueError, match="no step labels"):
        split_by_step(run)


def test_steady_output_hand_value():
    model = KoopmanModel(0.5 * np.eye(2), np.eye(2), np.eye(2), Observables(0, 1), 0.1)
    np.testing.assert_allclose(steady_output(model, [1.0, -2.0]), [2.0, -4.0])
    with pytest.raises(ValueError, match="inputs must have shape"):
        steady_output(model, [1.0])


def test_held_out_static_error_zero_on_an_exact_map_and_none_without_settled_steps():
    rng = np.random.default_rng(3)
    G = rng.normal(size=(2, 3))
    data = []
    for i in range(3):
        x = np.repeat(rng.normal(size=(4, 3)), 10, axis=0)
        settled = np.tile(np.r_[np.zeros(5, bool), np.ones(5, bool)], 4)
        data.append(Episode(x, x @ G.T, settled, np.repeat(np.arange(4), 10), name=f"s{i}"))
    op = fit_static_operator(data[:2], Observables(0, 1))
    error, steps = held_out_static_error(op, data[2:], Observables(0, 1))
    assert error < 1e-10 and steps == 4
    unsettled = Episode(data[2].states, data[2].inputs, np.zeros(40, bool), data[2].step)
    assert held_out_static_error(op, [unsettled], Observables(0, 1)) is None


def test_relative_difference_hand_value():
    model = KoopmanModel(np.eye(2), np.ones((2, 1)), np.eye(2), Observables(0, 1), 0.1)
    assert relative_difference(1.1 * np.eye(2), np.ones((2, 1)), model) == pytest.approx(0.1)
    assert relative_difference(np.eye(2), 0.7 * np.ones((2, 1)), model) == pytest.approx(0.3)


def test_fit_quietly_silences_only_the_rank_warning():
    x = np.cumsum(np.ones((40, 2)), axis=0)
    u = np.ones((40, 2))  # two identical inputs: [X; U] is rank deficient
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model = fit_quietly([Episode(x, u)], Observables(0, 1), 0.1)
    assert model.info.rank < model.info.unknowns
