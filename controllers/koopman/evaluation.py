"""Evaluating Koopman models: error sweeps, mode counts, reduced models, reconstructions.

The evaluations behind Figs. 4.4-4.6, 4.8A-B, 4.13A and A.2 of Haggerty
2023, on ``Episode`` lists: one-step errors against the training budget and
the observables, oscillatory modes in a frequency band, the reduced model
against the full one, multi-step reconstructions, the model's steady output,
the static operator on held-out steps, and agreement with a peer fit.

Errors are the two of ``controllers.koopman.errors``: Sec. 4.2.6 (relative to
the step taken, dimensionless) and App. A (percent of the arm length).
"""

import dataclasses as dc
import sys
import warnings

import numpy as np
from tqdm import tqdm

from controllers.koopman.episodes import Episode, split_samples
from controllers.koopman.errors import length_normalized_rms_pct, step_normalized_rms
from controllers.koopman.hdmdc import (
    KoopmanModel,
    RankDeficientWarning,
    fit_hdmdc,
    snapshot_matrices,
)
from controllers.koopman.observables import Observables
from controllers.koopman.spectrum import (
    KoopmanSpectrum,
    output_weighted_power,
    reduce_model,
    select_modes,
)
from controllers.koopman.static import StaticOperator, static_data


def fit_quietly(episodes, observables: Observables, dt: float) -> KoopmanModel:
    """``fit_hdmdc`` without the rank-deficiency warning.

    Sweeps fit many models on small budgets, where a rank-deficient
    ``[X_lift; U]`` is expected (the minimum-norm solution is used); the
    model's ``info`` still records the rank.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RankDeficientWarning)
        return fit_hdmdc(episodes, observables, dt)


def step_error(model, episodes, floor: float) -> float:
    """One-step e_RMS of Sec. 4.2.6 of ``model`` (full or reduced) over ``episodes``.

    Args:
        floor: steps shorter than this (m) are left out.
    """
    pred, actual, prev = model.one_step(episodes)
    return step_normalized_rms(pred, actual, prev, floor)


def no_motion_errors(episodes, observables: Observables, floor: float,
                     length: float) -> tuple[float, float]:
    """The errors of predicting no motion, x+ = x, on the samples a model is scored on.

    The baseline next to every one-step e_RMS: a model that does not beat it
    has learned nothing about where the arm goes next.

    Returns:
        (Sec. 4.2.6 error, which is 1 by its definition whenever a sample
        moved more than ``floor`` (m); App. A error in percent of ``length``).
    """
    Z, Zn, _, _ = snapshot_matrices(episodes, observables)
    n = episodes[0].state_dim
    previous, actual = Z[:, :n], Zn[:, :n]
    return (step_normalized_rms(previous, actual, previous, floor),
            length_normalized_rms_pct(previous, actual, length))


def noise_floor_error(episodes, observables: Observables, noise_std: float,
                      floor: float) -> float:
    """The Sec. 4.2.6 e_RMS of a predictor that knew the noise-free next state, estimated.

    Such a predictor still misses the measured x+ by that sample's marker
    noise, whose squared norm is n sigma^2 in expectation (n coordinates,
    each with standard deviation ``noise_std``), while the error divides by
    the measured step. So e_i^2 ~ n sigma^2 / ||x+ - x||^2 over the samples a
    model is scored on: no model scores below this on noisy data.

    Args:
        noise_std: the markers' noise standard deviation (m).
        floor: steps shorter than this (m) are left out, as in ``step_error``.
    """
    if not noise_std >= 0:
        raise ValueError(f"noise_std must be >= 0 (m), got {noise_std!r}")
    Z, Zn, _, _ = snapshot_matrices(episodes, observables)
    n = episodes[0].state_dim
    step = np.linalg.norm(Zn[:, :n] - Z[:, :n], axis=1)
    keep = step > floor
    if not keep.any():
        raise ValueError(f"no sample moved more than floor = {floor} m")
    return float(np.sqrt(np.mean(n * noise_std**2 / step[keep] ** 2)))


def scored_fraction(episodes, observables: Observables, floor: float) -> float:
    """The share of snapshot pairs whose measured step is longer than ``floor`` (m).

    Those are the samples the Sec. 4.2.6 error scores (``step_error``).
    """
    Z, Zn, _, _ = snapshot_matrices(episodes, observables)
    n = episodes[0].state_dim
    return float(np.mean(np.linalg.norm(Zn[:, :n] - Z[:, :n], axis=1) > floor))


def settled_poses(episodes) -> tuple[np.ndarray, np.ndarray]:
    """Each settled step of ``episodes``: its mean state (K, n) and its held input (K, p)."""
    poses, inputs = [], []
    for e in episodes:
        if e.settled is None:
            continue
        for label in np.unique(e.step[e.settled]):
            mine = e.settled & (e.step == label)
            poses.append(e.states[mine].mean(axis=0))
            inputs.append(e.inputs[mine].mean(axis=0))
    if not poses:
        raise ValueError("no episode has settled samples (Episode.settled)")
    return np.array(poses), np.array(inputs)


def affine_steady_map(episodes) -> np.ndarray:
    """W (p + 1, n): the least-squares affine map x = [u, 1] W of held inputs to settled states.

    The best steady map any model linear in its inputs (with a constant) can
    have on these settled steps; a Koopman model's C (I - A)^-1 B u is one.
    """
    poses, inputs = settled_poses(episodes)
    return np.linalg.lstsq(np.hstack([inputs, np.ones((len(inputs), 1))]), poses,
                           rcond=None)[0]


def length_error_pct(model, episodes, length: float) -> float:
    """One-step e_RMS of App. A (percent of ``length``, m) of ``model`` over ``episodes``."""
    pred, actual, _ = model.one_step(episodes)
    return length_normalized_rms_pct(pred, actual, length)


def split_by_step(episode: Episode) -> list[Episode]:
    """The episode cut at each change of its step label; samples labelled < 0 are dropped.

    A circle record labels each frequency with its own step and its lead-in
    with -1, so this gives one episode per frequency.
    """
    if episode.step is None:
        raise ValueError(f"episode {episode.name!r} has no step labels to split at")
    out = []
    for label in np.unique(episode.step):
        if label < 0:
            continue
        keep = episode.step == label
        out.append(Episode(episode.states[keep], episode.inputs[keep],
                           name=f"{episode.name}/{label}"))
    return out


def sample_sweep(train, valid, observables: list[Observables], counts, dt: float,
                 floor: float, min_length: int = 2) -> np.ndarray:
    """Figs. 4.4-4.5: Sec. 4.2.6 error on ``valid`` against training samples and observables.

    Each model is fitted on the first ``count`` samples of ``train``.

    Args:
        observables: the liftings to compare (rows of the result).
        counts: training budgets in samples (columns of the result).
        dt: sample period (s).
        floor: the step floor of the error (m).
        min_length: training pieces shorter than this are dropped.

    Returns:
        errors (len(observables), len(counts)); NaN where the budget holds no
        more snapshot pairs than the model has unknowns per row.
    """
    n, p = train[0].state_dim, train[0].input_dim
    errors = np.full((len(observables), len(counts)), np.nan)
    for i, obs in enumerate(tqdm(observables, desc="observables sweep", file=sys.stderr,
                                 leave=False, disable=None)):
        for j, count in enumerate(counts):
            if count - obs.delays * len(train) <= obs.dimension(n) + p:
                continue
            model = fit_quietly(split_samples(train, count, min_length), obs, dt)
            errors[i, j] = step_error(model, valid, floor)
    return errors


def budget_sweep(train, evaluation, delays, samples, dt: float, length: float,
                 min_length: int = 2) -> np.ndarray:
    """Fig. 4.13A: App. A error on ``evaluation`` against delays and training samples.

    Args:
        delays: delay counts (rows), each with the state itself as observable.
        samples: training budgets in samples (columns).
        length: the arm length the error is relative to (m).

    Returns:
        errors in percent of ``length``, (len(delays), len(samples)).
    """
    table = np.empty((len(delays), len(samples)))
    for i, d in enumerate(tqdm(delays, desc="delays x budgets", file=sys.stderr, leave=False,
                               disable=None)):
        for j, count in enumerate(samples):
            model = fit_quietly(split_samples(train, count, min_length), Observables(d, 1), dt)
            table[i, j] = length_error_pct(model, evaluation, length)
    return table


def observables_errors(train, evaluation, observables: list[Observables], dt: float,
                       length: float) -> list[float]:
    """App. A error (percent of ``length``, m) on ``evaluation`` of one fit per lifting."""
    return [length_error_pct(fit_quietly(train, obs, dt), evaluation, length)
            for obs in observables]


def first_within(values, errors, within: float):
    """The first of ``values`` whose error is within ``within`` (a fraction) of the smallest.

    E.g. the training minutes at which the error has converged.
    """
    errors = np.asarray(errors, dtype=float)
    if len(values) != len(errors) or not len(errors):
        raise ValueError(f"values and errors must have the same non-zero length, got "
                         f"{len(values)} and {len(errors)}")
    if not within >= 0:
        raise ValueError(f"within must be >= 0, got {within!r}")
    ok = errors <= (1 + within) * errors.min()
    return np.asarray(values)[ok][0]


def oscillatory_modes_in_band(spec: KoopmanSpectrum, log_power: np.ndarray, low_hz: float,
                              high_hz: float, decades: float = 3.0) -> int:
    """Conjugate pairs with frequency in [low_hz, high_hz] (Hz) among the strong modes.

    A mode is strong when its ``log_power`` (log10 mode power) lies within
    ``decades`` of the largest. Each pair is counted once (positive imaginary part).
    """
    f = spec.frequency_hz
    strong = log_power >= log_power.max() - decades
    return int(np.count_nonzero((f >= low_hz) & (f <= high_hz) & strong
                                & (spec.eigenvalues.imag > 0)))


@dc.dataclass
class ReducedModelCheck:
    """A reduced model on chosen modes against the full model.

    Attributes:
        order: states of the reduced model.
        full_error: Sec. 4.2.6 one-step error of the full model.
        modal_error: the same of the reduced model lifted by modal coordinates V^-1 z.
        least_squares_error: the same, lifted by least squares T^+ z.
        reconstruction_pct: RMS error of x from the reduced coordinates, percent of the length.
        span_miss_median: median distance of x from its least-squares rebuild in the
            kept modes' span (m), the least any lift onto these modes misses it by.
        mode_matrix_condition: condition number of the full model's mode matrix V.
    """

    order: int
    full_error: float
    modal_error: float
    least_squares_error: float
    reconstruction_pct: float
    span_miss_median: float
    mode_matrix_condition: float


def check_reduced_model(model: KoopmanModel, spec: KoopmanSpectrum, modes, valid,
                        floor: float, length: float) -> ReducedModelCheck:
    """Sec. 4.2.6: the reduced model on ``modes`` against ``model`` on ``valid``.

    Args:
        modes: indices into ``spec``, closed under conjugate pairs.
        floor: the step floor of the error (m).
        length: the arm length for the reconstruction error (m).
    """
    rom = reduce_model(model, spec, modes)
    lsq = reduce_model(model, spec, modes, "least_squares")
    Z = snapshot_matrices(valid, model.observables)[0]
    x = Z[:, :model.state_dim]
    back = Z @ rom.projection.T @ rom.C.T
    span = Z @ lsq.projection.T @ lsq.C.T
    return ReducedModelCheck(
        rom.order, step_error(model, valid, floor), step_error(rom, valid, floor),
        step_error(lsq, valid, floor), length_normalized_rms_pct(back, x, length),
        float(np.median(np.linalg.norm(span - x, axis=1))), float(np.linalg.cond(spec.modes)))


def pod_miss_median(train, valid, observables: Observables, count: int) -> float:
    """Median distance (m) of x in ``valid`` from its rebuild in ``count`` POD directions.

    The directions are the leading right singular vectors of the training
    lift: the best ``count``-dimensional subspace for the training data, a
    yardstick for the span of as many Koopman modes.
    """
    Z = snapshot_matrices(train, observables)[0]
    if not 1 <= count <= Z.shape[1]:
        raise ValueError(f"count must be in [1, {Z.shape[1]}], got {count}")
    basis = np.linalg.svd(Z, full_matrices=False)[2][:count].T
    Zv = snapshot_matrices(valid, observables)[0]
    n = valid[0].state_dim
    return float(np.median(np.linalg.norm((Zv @ basis @ basis.T - Zv)[:, :n], axis=1)))


SELECTIONS = ("power", "output")


@dc.dataclass
class ModeCurve:
    """One-step error of reduced models against their mode count.

    Attributes:
        counts: the requested mode counts (a pick may add a conjugate partner).
        orders: the reduced models' actual orders, by (selection, projection).
        errors: their Sec. 4.2.6 errors on the evaluation data, by (selection, projection).
        full_error: the full model's error on the same data.
    """

    counts: list[int]
    orders: dict
    errors: dict
    full_error: float

    def ratio(self, count: int) -> dict:
        """Error over the full model's at ``count`` modes, by (selection, projection)."""
        i = self.counts.index(count)
        return {key: row[i] / self.full_error for key, row in self.errors.items()}


def mode_curve(model: KoopmanModel, spec: KoopmanSpectrum, train, evaluation, counts,
               floor: float, projections=("biorthogonal", "pseudo_inverse")) -> ModeCurve:
    """Reduced models on 1 ... all modes, chosen on ``train``, scored on ``evaluation``.

    Modes are ranked by their mean power over the training lift (``power``)
    or by that power times their size in the output (``output``,
    ``output_weighted_power``); each ranking is reduced with each of
    ``projections`` (``reduce_model``).

    Args:
        counts: mode counts, each in [1, lifted dimension].
        floor: the step floor of the error (m).
    """
    counts = [int(c) for c in counts]
    if not counts or not all(1 <= c <= model.lifted_dim for c in counts):
        raise ValueError(f"counts must lie in [1, {model.lifted_dim}], got {counts}")
    power = spec.mode_power(snapshot_matrices(train, model.observables)[0], "mean")
    rankings = {"power": power, "output": output_weighted_power(spec, power, model.C)}
    # One lift of the evaluation data serves every reduced model (as ReducedModel.one_step).
    Z, Zn, U, _ = snapshot_matrices(evaluation, model.observables)
    actual, previous = Zn @ model.C.T, Z @ model.C.T
    orders, errors = {}, {}
    for selection, ranking in rankings.items():
        chosen = [select_modes(spec, ranking, c) for c in counts]
        for projection in projections:
            roms = [reduce_model(model, spec, modes, projection) for modes in chosen]
            orders[selection, projection] = [rom.order for rom in roms]
            errors[selection, projection] = np.array([step_normalized_rms(
                (Z @ rom.projection.T @ rom.A.T + U @ rom.B.T) @ rom.C.T, actual, previous,
                floor) for rom in roms])
    return ModeCurve(counts, orders, errors, step_error(model, evaluation, floor))


@dc.dataclass
class SegmentReconstruction:
    """A multi-step prediction of one episode from its first d + 1 states.

    Attributes:
        predicted, measured: x from sample d on, (T - d, n).
        error_pct: their App. A error (percent of the arm length).
        still_pct: the same error of the no-motion baseline, the arm held
            where the rollout starts (the measured state at sample d).
        swing_ratio: predicted over measured peak-to-peak swing of the tip's
            x and y (the last marker's first two coordinates, summed).
    """

    predicted: np.ndarray
    measured: np.ndarray
    error_pct: float
    still_pct: float
    swing_ratio: float


def reconstruct(model, episode: Episode, length: float) -> SegmentReconstruction:
    """Fig. A.2: the model rolled out over ``episode``; ``length`` (m) scales the error.

    The states must end with the tip marker (x, y, z).
    """
    pred, actual = model.simulate_episode(episode)
    tip_p, tip_a = pred[:, -3:-1], actual[:, -3:-1]
    swing = (np.ptp(tip_p[:, 0]) + np.ptp(tip_p[:, 1])) / (
        np.ptp(tip_a[:, 0]) + np.ptp(tip_a[:, 1]))
    still = np.broadcast_to(actual[0], actual.shape)
    return SegmentReconstruction(pred, actual, length_normalized_rms_pct(pred, actual, length),
                                 length_normalized_rms_pct(still, actual, length), float(swing))


def steady_output(model: KoopmanModel, inputs) -> np.ndarray:
    """The model's steady state x = C (I - A)^-1 B u under constant ``inputs`` u."""
    u = np.asarray(inputs, dtype=float)
    if u.shape != (model.input_dim,):
        raise ValueError(f"inputs must have shape ({model.input_dim},), got {u.shape}")
    z = np.linalg.solve(np.eye(model.lifted_dim) - model.A, model.B @ u)
    return model.C @ z


def held_out_static_error(op: StaticOperator, episodes,
                          observables: Observables) -> tuple[float, int] | None:
    """RMS duty error of the static operator on the settled steps of ``episodes``.

    Episodes too short for the delays or without settled samples are skipped.

    Returns:
        (RMS error of the predicted inputs, number of steps), or None when no
        episode holds a settled step.
    """
    rest = [e for e in episodes
            if e.length > observables.delays + 1 and e.settled is not None and e.settled.any()]
    if not rest:
        return None
    Z, U = static_data(rest, observables)
    return float(np.sqrt(np.mean((op(Z) - U) ** 2))), len(Z)


def relative_difference(A, B, model: KoopmanModel) -> float:
    """max(|A - A_m| / |A_m|, |B - B_m| / |B_m|) in Frobenius norms, against ``model``."""
    return float(max(np.linalg.norm(A - model.A) / np.linalg.norm(model.A),
                     np.linalg.norm(B - model.B) / np.linalg.norm(model.B)))
