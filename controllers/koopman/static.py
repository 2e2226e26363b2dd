"""The static Koopman operator (Sec. 4.3.5, eq. 4.30): settled poses -> held inputs.

    G = U_static X_static^+

Columns of X_static are lifted settled states, those of U_static the inputs
held to reach them. By default each held step gives one column, the mean
of its settled samples' lifts (the text: "unique step inputs as the
columns"); ``per_step=False`` uses every settled sample.
"""

import dataclasses as dc

import numpy as np

from controllers.koopman.episodes import check_episodes
from controllers.koopman.hdmdc import solve_least_squares
from controllers.koopman.observables import Observables


@dc.dataclass
class StaticOperator:
    """u = G z for a settled lifted state z.

    Attributes:
        G: (p, m).
        observables: the lifting of z.
        columns: settled columns the fit used.
        rank, condition: of X_static.
    """

    G: np.ndarray
    observables: Observables
    columns: int
    rank: int
    condition: float

    def __call__(self, z: np.ndarray) -> np.ndarray:
        return np.asarray(z) @ self.G.T


def static_data(episodes, observables: Observables, per_step: bool = True):
    """(Z_static (N, m), U_static (N, p)) from the settled samples of the episodes."""
    check_episodes(episodes)
    d = observables.delays
    Zs, Us = [], []
    for e in episodes:
        if e.settled is None:
            continue
        lifted = observables.lift(e.states)
        mask = e.settled[d:]
        if not mask.any():
            continue
        Z, U = lifted[mask], e.inputs[d:][mask]
        if per_step:
            step = (e.step if e.step is not None else np.zeros(e.length, int))[d:][mask]
            for s in np.unique(step):
                Zs.append(Z[step == s].mean(axis=0, keepdims=True))
                Us.append(U[step == s].mean(axis=0, keepdims=True))
        else:
            Zs.append(Z)
            Us.append(U)
    if not Zs:
        raise ValueError("no episode has settled samples (Episode.settled); the static "
                         "operator needs held steps")
    return np.concatenate(Zs), np.concatenate(Us)


def fit_static_operator(episodes, observables: Observables, per_step: bool = True,
                        tikhonov: float = 0.0) -> StaticOperator:
    """G = U_static X_static^+ (eq. 4.30)."""
    Z, U = static_data(episodes, observables, per_step)
    X, rank, condition, _ = solve_least_squares(Z, U, tikhonov)
    return StaticOperator(X.T.copy(), observables, len(Z), rank, condition)
