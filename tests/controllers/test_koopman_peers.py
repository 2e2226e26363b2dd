"""Our HDMDc against PyDMD and pykoop on the same lifted data (test extras).

Recipes from the libraries' own APIs: PyDMD's DMDc without truncation
(svd_rank=-1, svd_rank_omega=-1) fitted to our lifted snapshots; pykoop's
Dmdc behind its own delay lifting. Both must agree to 1e-10 relative.
"""

import numpy as np
import pytest

from controllers.koopman import Episode, Observables, fit_hdmdc, snapshot_matrices


def nonlinear_data(T=3000, n=4, p=2, seed=0):
    """A damped chain with a cubic spring, sigmoid actuators and noise: not linear in z."""
    rng = np.random.default_rng(seed)
    x = np.zeros((T, n))
    v = np.zeros(n)
    u = np.repeat(rng.uniform(0, 1, size=(T // 50 + 1, p)), 50, axis=0)[:T]
    gain = rng.normal(size=(n, p))
    for k in range(T - 1):
        force = -4 * x[k] - 2 * x[k] ** 3 - 0.4 * v + gain @ np.tanh(3 * (u[k] - 0.5))
        force[1:] += 2 * (x[k, :-1] - x[k, 1:])
        v = v + 0.02 * force
        x[k + 1] = x[k] + 0.02 * v
    return x + 1e-4 * rng.normal(size=x.shape), u


def relative(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.fixture(scope="module")
def data():
    x, u = nonlinear_data()
    d = 2
    model = fit_hdmdc([Episode(x, u)], Observables(delays=d), dt=0.02)
    return x, u, d, model


def test_pydmd_dmdc_agrees(data):
    DMDc = pytest.importorskip("pydmd").DMDc
    x, u, d, model = data
    Z = Observables(delays=d).lift(x)
    dmd = DMDc(svd_rank=-1, svd_rank_omega=-1).fit(Z.T, u[d:-1].T)
    basis = dmd.basis
    A = (basis @ dmd.operator.as_numpy_array @ basis.conj().T).real
    B = np.asarray(dmd.B).real
    assert relative(model.A, A) < 1e-10
    assert relative(model.B, B) < 1e-10


def test_pykoop_dmdc_agrees(data):
    pykoop = pytest.importorskip("pykoop")
    x, u, d, model = data
    pipeline = pykoop.KoopmanPipeline(
        lifting_functions=[("delay", pykoop.DelayLiftingFn(n_delays_state=d, n_delays_input=0))],
        regressor=pykoop.Dmdc())
    pipeline.fit(np.hstack([x, u]), n_inputs=u.shape[1], episode_feature=False)
    AB = pipeline.regressor_.coef_.T
    m = model.lifted_dim
    assert relative(model.A, AB[:, :m]) < 1e-10
    assert relative(model.B, AB[:, m:]) < 1e-10


def test_pykoop_episode_feature_matches_our_episodes():
    pykoop = pytest.importorskip("pykoop")
    x, u = nonlinear_data(T=2400, seed=3)
    halves = [Episode(x[:1200], u[:1200], name="a"), Episode(x[1200:], u[1200:], name="b")]
    d = 3
    model = fit_hdmdc(halves, Observables(delays=d), dt=0.02)
    ids = np.repeat([0.0, 1.0], 1200)[:, None]
    pipeline = pykoop.KoopmanPipeline(
        lifting_functions=[("delay", pykoop.DelayLiftingFn(n_delays_state=d, n_delays_input=0))],
        regressor=pykoop.Dmdc())
    pipeline.fit(np.hstack([ids, x, u]), n_inputs=u.shape[1], episode_feature=True)
    AB = pipeline.regressor_.coef_.T
    assert relative(model.A, AB[:, :model.lifted_dim]) < 1e-10
    assert len(snapshot_matrices(halves, model.observables)[0]) == 2 * (1200 - d - 1)
