"""Model and controller from data in one call: the pipeline the dissertation times (Movie S4)."""

import warnings

import numpy as np
from pydrake.systems.controllers import DiscreteTimeLinearQuadraticRegulator

from controllers.koopman.hdmdc import KoopmanModel, RankDeficientWarning, fit_hdmdc
from controllers.koopman.observables import Observables
from controllers.koopman.spectrum import spectrum
from controllers.koopman.static import fit_static_operator


def model_pipeline(episodes, obs: Observables, dt: float) -> KoopmanModel:
    """Lifts and fits HDMDc, computes the spectrum, fits the static operator and solves
    for the LQR gain (Q = I, R = 3 I); returns the model.

    Args:
        episodes: training ``Episode``s.
        obs: the observables.
        dt: sampling period (s).
    """
    # Complementary antagonists leave an input direction unidentified; the fit records
    # its rank in ``model.info``, so the warning would only repeat it.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RankDeficientWarning)
        model = fit_hdmdc(episodes, obs, dt)
    spectrum(model)
    fit_static_operator(episodes, obs)
    DiscreteTimeLinearQuadraticRegulator(model.A, model.B, np.eye(model.lifted_dim),
                                         3.0 * np.eye(model.input_dim))
    return model
