"""Koopman models with control (Ch. 4): HDMDc, observables, spectra, reduced and static models.

Pure numpy / scipy. Start with ``Episode`` (data), ``Observables`` (the
lifting) and ``fit_hdmdc``; ``spectrum`` and ``reduce_model`` give modes and
reduced models, ``fit_static_operator`` the static pregain map, ``reduced_lqr`` an LQR on a
reduced model (Fig. 4.1 bottom).
``controllers.koopman.evaluation`` holds the evaluations of the dissertation's
figures (error sweeps over samples, observables and delays, mode counts in a
band, reduced-model and reconstruction checks); ``peers`` compares the fit
with PyDMD and pykoop, and ``synthetic`` makes the benchmark's chain data.
"""

from controllers.koopman import evaluation, peers, synthetic
from controllers.koopman.episodes import (
    Episode,
    check_episodes,
    from_arm_record,
    skip_samples,
    split_samples,
)
from controllers.koopman.errors import length_normalized_rms_pct, step_normalized_rms
from controllers.koopman.hdmdc import (
    FitInfo,
    KoopmanModel,
    RankDeficientWarning,
    fit_hdmdc,
    snapshot_matrices,
    solve_least_squares,
    solve_normal_equations,
)
from controllers.koopman.observables import Observables
from controllers.koopman.spectrum import (
    KoopmanSpectrum,
    ReducedModel,
    output_weighted_power,
    reduce_model,
    select_modes,
    spectrum,
)
from controllers.koopman.static import StaticOperator, fit_static_operator, static_data

__all__ = [
    "evaluation", "peers", "synthetic", "Episode", "check_episodes", "from_arm_record",
    "skip_samples", "split_samples",
    "length_normalized_rms_pct", "step_normalized_rms",
    "FitInfo", "KoopmanModel", "RankDeficientWarning", "fit_hdmdc", "snapshot_matrices",
    "solve_least_squares", "solve_normal_equations", "Observables",
    "KoopmanSpectrum", "ReducedModel", "output_weighted_power", "reduce_model", "select_modes",
    "spectrum",
    "StaticOperator", "fit_static_operator", "static_data",
]
