"""The same HDMDc fit through peer libraries, for cross-checks and the bench.

PyDMD (``DMDc``) has no delays with control, so it is given our lifted
snapshots and told not to truncate (svd_rank=-1, svd_rank_omega=-1; its
default keeps far fewer singular values). pykoop lifts delays itself and
handles episodes through its episode-feature column. Both are optional:
each function raises ImportError when its library is missing.
"""

import numpy as np

from controllers.koopman.observables import Observables


def pydmd_ab(episodes, observables: Observables):
    """(A, B) from PyDMD's DMDc on our lifted data (a single episode)."""
    from pydmd import DMDc

    if len(episodes) != 1 or observables.order != 1:
        raise ValueError("the PyDMD cross-check takes one episode and delays only")
    e = episodes[0]
    Z = observables.lift(e.states)
    dmd = DMDc(svd_rank=-1, svd_rank_omega=-1).fit(Z.T, e.inputs[observables.delays:-1].T)
    basis = dmd.basis
    A = (basis @ dmd.operator.as_numpy_array @ basis.conj().T).real
    return A, np.asarray(dmd.B).real


def pykoop_ab(episodes, observables: Observables):
    """(A, B) from pykoop's Dmdc behind its own delay lifting, episodes kept apart."""
    import pykoop

    if observables.order != 1:
        raise ValueError("the pykoop cross-check takes delays only")
    data = np.vstack([np.hstack([np.full((e.length, 1), float(i)), e.states, e.inputs])
                      for i, e in enumerate(episodes)])
    pipeline = pykoop.KoopmanPipeline(
        lifting_functions=[("delay", pykoop.DelayLiftingFn(n_delays_state=observables.delays,
                                                           n_delays_input=0))],
        regressor=pykoop.Dmdc())
    pipeline.fit(data, n_inputs=episodes[0].input_dim, episode_feature=True)
    AB = pipeline.regressor_.coef_.T
    m = observables.dimension(episodes[0].state_dim)
    return AB[:, :m], AB[:, m:]
