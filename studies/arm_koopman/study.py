"""Study ``arm-koopman``: Koopman models of the simulated soft arms (Sec. 4.2.6, 4.3, App. A).

The first arm of ``arms`` takes Robot 1's part and the last Robot 2's (see
``Params``); in the code ``r1`` and ``r2`` name those parts, and the metric keys
carry the arm's short name (``r1``, ``r2`` or the arm's own).
"""

import dataclasses as dc
import sys
import time
import warnings
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from tqdm import tqdm

from controllers.koopman import (
    Episode,
    Observables,
    RankDeficientWarning,
    fit_hdmdc,
    fit_static_operator,
    from_arm_record,
    length_normalized_rms_pct,
    peers,
    reduce_model,
    select_modes,
    skip_samples,
    snapshot_matrices,
    spectrum,
    split_samples,
    static_data,
    step_normalized_rms,
)
from controllers.koopman.pipeline import model_pipeline
from plants.arm import data as arm_data
from plants.arm.data import EpisodeJob
from plants.arm.params import default_markers, display_name, load_arms, short_name
from plants.arm.sensors import tip_tangent_angle_deg
from studies.arm_koopman.params import Params, validate
from studies.arm_koopman.text import differences
from studies.framework import Study, register
from studies.plotting import new_figure, save

NAME = "arm-koopman"


def role_arms(params: Params) -> tuple:
    """(name, arm, markers) of the arm in Robot 1's part, then of the one in Robot 2's."""
    arms = load_arms(params.arms, params.arms_file)
    return tuple((name, arms[name], params.markers.get(name)
                  or default_markers(arms[name], params.rate_hz))
                 for name in (params.arms[0], params.arms[-1]))


def data_jobs(params: Params, seed: int) -> dict[str, list[EpisodeJob]]:
    """Every simulated episode the study needs, by role."""
    (_, r1, m1), (_, r2, m2) = role_arms(params)
    t = params.training
    steps = t.options(params.rate_hz)
    seeds = np.random.SeedSequence(seed).generate_state(64)
    jobs = {
        "r1_train": [EpisodeJob(r1, m1, "steps", int(seeds[i]), steps)
                     for i in range(params.robot1_training_episodes)],
        "r2_train": [EpisodeJob(r2, m2, "steps", int(seeds[20 + i]), steps)
                     for i in range(params.robot2_training_episodes)],
        "r2_valid": [EpisodeJob(r2, m2, "gaussian", int(seeds[40]),
                                dict(duration_s=params.robot2_validation_s,
                                     rate_hz=params.rate_hz))],
        "r1_circles": [EpisodeJob(r1, m1, "circle", int(seeds[41 + i]),
                                  dict(frequencies_hz=list(params.circle_frequencies_hz),
                                       cycles=params.circle_cycles, amplitude=float(a),
                                       rate_hz=params.rate_hz, lead_s=params.circle_lead_s))
                       for i, a in enumerate(params.circle_amplitudes.values())],
    }
    return jobs


def load_data(params: Params, seed: int) -> dict[str, list[dict]]:
    jobs = data_jobs(params, seed)
    flat = [j for group in jobs.values() for j in group]
    records = iter(arm_data.episodes(flat, desc=f"{NAME} data"))
    return {role: [next(records) for _ in group] for role, group in jobs.items()}


def _episodes(records, name):
    return [from_arm_record(r, "markers", f"{name}[{i}]") for i, r in enumerate(records)]


def _segments(record, name):
    """The circle record cut at each frequency change (the reconstruction restarts there)."""
    episode = from_arm_record(record, "markers", name)
    out = []
    for label in np.unique(episode.step):
        if label < 0:
            continue
        keep = episode.step == label
        out.append(Episode(episode.states[keep], episode.inputs[keep], name=f"{name}/{label}"))
    return out


def _fit(episodes, obs, dt):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RankDeficientWarning)
        return fit_hdmdc(episodes, obs, dt)


@register(NAME)
class _Run(Study):
    TITLE = "Koopman models of the soft arms: observables, modes, static operator (Ch. 4)"
    Params = Params
    PARTS = ("observables_sweep", "spectra", "reduced", "delays_and_minutes", "reconstruction",
             "static_and_timing")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: every path on minutes of data."""
        t = dc.replace(params.training, steps=8, hold_s=3.0, settle_s=0.5)
        return dc.replace(
            params, training=t, robot2_validation_s=20.0,
            sample_counts=[300, 600, 1400], monomial_orders=[1, 2, 3], delays=[0, 1, 2, 4],
            early_delays=4, reduced_modes=12, sweep_delays=[0, 1, 2, 3],
            minutes=[0.2, 0.4, 0.8], control_minutes=0.4,
            circle_frequencies_hz=[0.4, 1.1], circle_cycles=1.0, circle_lead_s=1.0)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        (self.name1, self.r1, self.markers1), (self.name2, self.r2, _) = role_arms(self.p)
        self.key1, self.key2 = short_name(self.name1), short_name(self.name2)
        self.who1, self.who2 = display_name(self.name1), display_name(self.name2)
        self.dt = 1.0 / self.p.rate_hz
        data = load_data(self.p, seed)
        self.r1_train = _episodes(data["r1_train"], f"{self.name1} steps")
        self.r2_train = _episodes(data["r2_train"], f"{self.name2} steps")
        self.r2_valid = _episodes(data["r2_valid"], f"{self.name2} gaussian")
        levels = list(self.p.circle_amplitudes)
        self.circles = {lvl: from_arm_record(r, "markers", f"circle {lvl}")
                        for lvl, r in zip(levels, data["r1_circles"])}
        self.circle_segments = {lvl: _segments(r, f"circle {lvl}")
                                for lvl, r in zip(levels, data["r1_circles"])}
        self.r1_samples = sum(e.length for e in self.r1_train)
        # Training pieces shorter than this hold no snapshot pair at the most delays.
        self.min_len = max([10, self.p.early_delays, *self.p.delays, *self.p.sweep_delays]) + 2
        per_minute = 60 * self.p.rate_hz
        self.control_samples = int(round(self.p.control_minutes * per_minute))
        self.control_train = split_samples(self.r1_train, self.control_samples, self.min_len)
        self.floor = self.p.step_floor_mm * 1e-3

    def differences(self) -> str:
        return _differences(self)

    # Sec. 4.2.6 error on Robot 2's validation data.
    def _early_error(self, model, valid=None):
        pred, actual, prev = model.one_step(valid or self.r2_valid)
        return step_normalized_rms(pred, actual, prev, self.floor)

    # App. A error (% of Robot 1's length) on the circles.
    def _circle_error(self, model):
        pred, actual, _ = model.one_step(list(self.circles.values()))
        return length_normalized_rms_pct(pred, actual, self.r1.length)

    def observables_sweep(self):
        """Figs. 4.4-4.5: e_RMS vs training samples, monomials vs delays (Robot 2)."""
        n, p = self.r2_train[0].state_dim, self.r2_train[0].input_dim
        available = sum(e.length for e in self.r2_train)
        counts = sorted({min(c, available) for c in self.p.sample_counts})
        families = {"monomials": [Observables(0, q) for q in self.p.monomial_orders],
                    "delays": [Observables(d, 1) for d in self.p.delays]}
        errors = {}
        for family, choices in families.items():
            for obs in tqdm(choices, desc=f"{family} sweep", file=sys.stderr, leave=False,
                            disable=None):
                row = []
                for count in counts:
                    if count - obs.delays * len(self.r2_train) <= obs.dimension(n) + p:
                        row.append(np.nan)
                        continue
                    row.append(self._early_error(_fit(split_samples(self.r2_train, count,
                                                                    self.min_len), obs,
                                                      self.dt)))
                errors[(family, obs)] = np.array(row)
        self.sweep = (counts, errors)
        fig, axes = new_figure(ncols=2, width=5.6)
        counts_all = sorted({o.dimension(n) for (_, o) in errors})
        cmap = plt.get_cmap("viridis")
        colour = {c: cmap(i / max(1, len(counts_all) - 1)) for i, c in enumerate(counts_all)}
        for ax, family in zip(axes[0], families):
            for (fam, obs), row in errors.items():
                if fam == family:
                    ax.semilogy(counts, row, "o-", color=colour[obs.dimension(n)],
                                label=f"{obs.label()} (m = {obs.dimension(n)})")
            ax.set_xlabel("training samples")
            ax.set_ylabel("one-step e_RMS (Sec. 4.2.6)")
            ax.set_title(f"{self.who2}: {family}")
            ax.legend(fontsize=6)
        self.figures.append(save(fig, self.out_dir, "observables_sweep.png",
                                 "Figs. 4.4-4.5 analogue: one-step error vs training samples for "
                                 "monomials (left) and time delays (right); one colour per "
                                 "observable count"))
        last = {k: v[-1] for k, v in errors.items()}
        state = last[("delays", Observables(0, 1))]
        best_mono = min(last[("monomials", o)] for o in families["monomials"] if o.order > 1) \
            if len(families["monomials"]) > 1 else state
        most = max(self.p.delays)
        self.metric(f"{self.key2}_erms_state_only", float(state), "",
                    f"{self.who2}: e_RMS, state only",
                    f"{counts[-1]} training samples; validation: {self.r2_valid[0].length} "
                    f"Gaussian-sum samples; steps under {self.p.step_floor_mm:g} mm left out")
        self.metric(f"{self.key2}_erms_best_monomial", float(best_mono), "",
                    f"{self.who2}: e_RMS, best monomial order > 1",
                    f"orders {self.p.monomial_orders[1:]}")
        self.metric(f"{self.key2}_erms_delay{most}",
                    float(last[("delays", Observables(most, 1))]), "",
                    f"{self.who2}: e_RMS, {most} delays", "")
        delays_help = bool(last[("delays", Observables(most, 1))] < state)
        self.metric(f"{self.key2}_delays_help", delays_help, "",
                    f"{self.who2}: delays lower the error",
                    "the most delays against the state only, all training samples")
        self.metric(f"{self.key2}_monomials_help", bool(best_mono < state), "",
                    f"{self.who2}: monomials lower the error", "")

    def spectra(self):
        """Fig. 4.6 (Robot 2, 10 delays, mean mode power) and Fig. 4.8A-B (Robot 1)."""
        obs = Observables(self.p.early_delays, 1)
        model = _fit(self.r2_train, obs, self.dt)
        spec = spectrum(model)
        Z = snapshot_matrices(self.r2_train, obs)[0]
        power = spec.mode_power(Z, "mean")
        chosen = select_modes(spec, power, self.p.reduced_modes)
        self.early = (model, spec, chosen)
        fig, axes = new_figure(ncols=2, width=5.2, height=5.0)
        sizes = 400 * power / power.max()
        for ax, zoom in zip(axes[0], (False, True)):
            _unit_circle(ax, self.dt, rays=False)
            ax.scatter(spec.eigenvalues.real, spec.eigenvalues.imag, s=sizes, facecolor="none",
                       edgecolor="0.5", lw=0.6, label="all")
            ax.scatter(spec.eigenvalues[chosen].real, spec.eigenvalues[chosen].imag,
                       s=sizes[chosen], facecolor="none", edgecolor="tab:green", lw=1.2,
                       label=f"{len(chosen)} most powerful")
            if zoom:
                ax.set_xlim(0.8, 1.02)
                ax.set_ylim(-0.25, 0.25)
            ax.set_title("zoom" if zoom else f"{self.who2}, {obs.label()}: {model.lifted_dim} "
                         "eigenvalues")
            ax.legend(fontsize=7, loc="lower left")
        self.figures.append(save(fig, self.out_dir, "eigenvalues_early.png",
                                 "Fig. 4.6 analogue: Koopman eigenvalues sized by mean mode "
                                 "power; green, the modes of the reduced model"))
        # Fig. 4.8 A-B: Robot 1, state only vs two delays, shaded by log max power.
        fig, axes = new_figure(ncols=2, width=5.2, height=5.0)
        band = {}
        for ax, d in zip(axes[0], (0, self.p.control_delays)):
            obs = Observables(d, 1)
            model = _fit(self.control_train, obs, self.dt)
            spec = spectrum(model)
            Z = snapshot_matrices(self.control_train, obs)[0]
            power = np.log10(spec.mode_power(Z, "max") + 1e-300)
            _unit_circle(ax, self.dt, rays=True)
            sc = ax.scatter(spec.eigenvalues.real, spec.eigenvalues.imag, c=power, cmap="magma_r",
                            s=18)
            fig.colorbar(sc, ax=ax, label="log10 max mode power")
            ax.set_title(f"{self.who1}, {obs.label()}")
            f = spec.frequency_hz
            strong = power >= power.max() - 3
            band[d] = int(np.count_nonzero((f >= 1) & (f <= 5) & strong
                                           & (spec.eigenvalues.imag > 0)))
        self.figures.append(save(fig, self.out_dir, "eigenvalues_control.png",
                                 "Fig. 4.8A-B analogue: state only (left) and two delays (right); "
                                 "rays mark 1-5 Hz"))
        self.metric(f"{self.key1}_modes_1_5hz_state_only", band[0], "",
                    f"{self.who1}, state only: oscillatory modes in 1-5 Hz",
                    "pairs within 3 decades of the largest max mode power")
        self.metric(f"{self.key1}_modes_1_5hz_delay{self.p.control_delays}",
                    band[self.p.control_delays], "",
                    f"{self.who1}, {self.p.control_delays} delays: oscillatory modes in 1-5 Hz",
                    "")

    def reduced(self):
        """The reduced model on the most powerful modes against the full model (Sec. 4.2.6)."""
        model, spec, chosen = self.early
        rom = reduce_model(model, spec, chosen)
        full_error = self._early_error(model)
        pred, actual, prev = rom.one_step(self.r2_valid)
        rom_error = step_normalized_rms(pred, actual, prev, self.floor)
        self.metric("rom35_error_ratio", rom_error / full_error, "",
                    f"{rom.order}-mode model's one-step e_RMS over the full model's",
                    f"{self.who2}, {model.observables.label()}, {model.lifted_dim} lifted states; "
                    f"full {full_error:.3g}, reduced {rom_error:.3g}")
        pred, actual, prev = reduce_model(model, spec, chosen, "least_squares").one_step(
            self.r2_valid)
        lsq_error = step_normalized_rms(pred, actual, prev, self.floor)
        self.metric("rom35_lsq_error_ratio", lsq_error / full_error, "",
                    f"the same {rom.order} modes, lifted by least squares: error over the full "
                    "model's", f"reduced {lsq_error:.3g}; psi = T^+ z instead of the modal "
                    "coordinates V^-1 z")
        condition = float(np.linalg.cond(spec.modes))
        recon = snapshot_matrices(self.r2_valid, model.observables)[0]
        back = recon @ rom.projection.T @ rom.C.T
        self.metric("rom35_state_reconstruction_pct", length_normalized_rms_pct(
            back, recon[:, :model.state_dim], self.r2.length), "%",
            f"RMS error of x from its {rom.order} modal coordinates, % of the arm length",
            f"the condition number of the mode matrix V is {condition:.3g}")
        self.metric("rom35_mode_matrix_condition", condition, "",
                    "condition number of the mode matrix V of the full model",
                    f"{self.who2}, {model.observables.label()}; large: dropped modes still "
                    "carry much of z")

    def delays_and_minutes(self):
        """Fig. 4.13A: one-step error on the circles vs delays and training minutes (Robot 1)."""
        per_minute = 60 * self.p.rate_hz
        table = {}
        for d in tqdm(self.p.sweep_delays, desc="delays x minutes", file=sys.stderr,
                      leave=False, disable=None):
            for minutes in self.p.minutes:
                train = split_samples(self.r1_train, int(round(minutes * per_minute)),
                                      self.min_len)
                table[(d, minutes)] = self._circle_error(_fit(train, Observables(d, 1), self.dt))
        control = {d: self._circle_error(_fit(self.control_train, Observables(d, 1), self.dt))
                   for d in sorted(set(self.p.sweep_delays) | {0, 2, 5, 10})}
        monomials = {q: self._circle_error(_fit(self.control_train, Observables(0, q), self.dt))
                     for q in (1, 2, 3, 4)}
        fig, axes = new_figure(ncols=2, width=5.6)
        for d in self.p.sweep_delays:
            axes[0, 0].plot(self.p.minutes, [table[(d, m)] for m in self.p.minutes], "o-",
                            label=f"{d} delays")
        axes[0, 0].set_xlabel("training minutes")
        axes[0, 0].set_ylabel("one-step e_RMS (% of arm length, eq. A.2)")
        axes[0, 0].set_yscale("log")
        axes[0, 0].legend(fontsize=7)
        axes[0, 0].set_title(f"{self.who1} on the circles")
        axes[0, 1].plot(list(control), list(control.values()), "o-", label="time delays")
        axes[0, 1].plot([q - 1 for q in monomials], list(monomials.values()), "s--",
                        label="monomials to order q (plotted at q - 1)")
        axes[0, 1].set_xlabel("delays")
        axes[0, 1].set_yscale("log")
        axes[0, 1].set_title(f"{self.p.control_minutes:g} training minutes")
        axes[0, 1].legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "delays_minutes.png",
                                 "Fig. 4.13A analogue: one-step error on the circle runs vs "
                                 "training minutes and delays; monomials for comparison"))
        note = (f"{self.who1}, {self.p.control_minutes:g} training minutes, one-step error over "
                f"the circle runs ({', '.join(self.circles)})")
        for d, key in ((0, "erms_state_only_pct"), (2, "erms_delay2_pct"),
                       (5, "erms_delay5_pct"), (10, "erms_delay10_pct")):
            self.metric(key, control[d], "%", f"e_RMS, {d} delays" if d else "e_RMS, state only",
                        note)
        upto5 = [control[d] for d in sorted(control) if d <= 5]
        self.metric("delay_error_monotone_to_5", bool(np.all(np.diff(upto5) < 0)), "",
                    "error falls with every delay up to 5", note)
        gain = max(100 * (monomials[1] - monomials[q]) / monomials[1] for q in (2, 3, 4))
        self.metric("monomial_best_gain_pct", gain, "%",
                    "best error reduction of monomials (orders 2-4) over the state only",
                    note + "; <= 0 means no gain")
        d5 = max(d for d in self.p.sweep_delays if d <= 5)
        row = np.array([table[(d5, m)] for m in self.p.minutes])
        within = row <= (1 + self.p.converged_within) * row.min()
        self.metric("minutes_to_converge", float(np.array(self.p.minutes)[within][0]), "min",
                    f"training minutes until the {d5}-delay error is within "
                    f"{100 * self.p.converged_within:g} % of its best", "")
        self.delay_table = table

    def reconstruction(self):
        """Fig. A.2: multi-step reconstruction of the circle runs (Robot 1)."""
        d = max(d for d in self.p.sweep_delays if d <= 5)
        model = _fit(self.control_train, Observables(d, 1), self.dt)
        freqs = self.p.circle_frequencies_hz
        levels = list(self.circle_segments)
        errors = np.zeros((len(levels), len(freqs)))
        amplitude = np.zeros_like(errors)
        fig, axes = new_figure(nrows=len(levels), width=11.0, height=2.4)
        for i, level in enumerate(levels):
            t0 = 0.0
            for j, seg in enumerate(self.circle_segments[level]):
                pred, actual = model.simulate_episode(seg)
                errors[i, j] = length_normalized_rms_pct(pred, actual, self.r1.length)
                tip_p, tip_a = pred[:, -3:-1], actual[:, -3:-1]
                amplitude[i, j] = (np.ptp(tip_p[:, 0]) + np.ptp(tip_p[:, 1])) / (
                    np.ptp(tip_a[:, 0]) + np.ptp(tip_a[:, 1]))
                t = t0 + np.arange(len(pred)) * self.dt
                axes[i, 0].plot(t, 100 * actual[:, -3], "--", color="tab:blue", lw=0.9)
                axes[i, 0].plot(t, 100 * pred[:, -3], color="tab:red", lw=0.9)
                t0 = t[-1] + self.dt
            circling = self.circles[level].step >= 0  # the lead step overshoots
            deflection = tip_tangent_angle_deg(self.circles[level].states[circling]).max()
            axes[i, 0].set_ylabel("tip x (cm)")
            axes[i, 0].set_title(f"{level} deflection (tip up to {deflection:.0f} deg): "
                                 "measured dashed, model red", fontsize=9)
            self.metric(f"circle_deflection_{level}_deg", float(deflection), "deg",
                        f"largest tip angle, {level} circles",
                        "from the last two markers, over the circles (not the lead step)")
        axes[-1, 0].set_xlabel("time in the run (s), restarted at each frequency")
        self.figures.append(save(fig, self.out_dir, "reconstruction.png",
                                 f"Fig. A.2 analogue: multi-step reconstruction of the circle runs "
                                 f"with {d} delays; frequencies {freqs} Hz in turn"))
        header = "| deflection | " + " | ".join(f"{f:g} Hz" for f in freqs) + " |"
        lines = [header, "|" + " --- |" * (len(freqs) + 1)]
        for i, level in enumerate(levels):
            cells = [f"{errors[i, j]:.1f} % ({amplitude[i, j]:.2f})" for j in range(len(freqs))]
            lines.append(f"| {level} | " + " | ".join(cells) + " |")
        self.sections.append((
            "Multi-step reconstruction of the circles (Fig. A.2)",
            f"Model: {d} delays, {self.p.control_minutes:g} training minutes of steps. Each cell "
            "gives the multi-step e_RMS in % of the arm length, the rollout restarted from the "
            "measured history at each frequency, and in brackets the ratio of predicted to "
            "measured tip swing.\n\n" + "\n".join(lines)))
        # Symmetric inputs hold the arm straight (the plant's tests check it); the tip
        # marker then hangs at z = -L. Where does the linear model put it?
        low, high = self.r1.duty_range
        u_mid = np.full(model.input_dim, (low + high) / 2)
        z_ss = np.linalg.solve(np.eye(model.lifted_dim) - model.A, model.B @ u_mid)
        self.metric("model_straight_tip_height_error_cm",
                    100 * float((model.C @ z_ss)[-1] + self.r1.length), "cm",
                    "the model's steady tip height at the middle input, minus the true -L",
                    "(I - A)^-1 B u for the input that holds the real arm straight")
        self.metric("reconstruction_rms_pct_max", float(errors.max()), "%",
                    "worst multi-step reconstruction error over levels and frequencies", "")
        self.metric("reconstruction_amplitude_ratio_fastest", float(amplitude[:, -1].mean()), "",
                    f"predicted over measured tip swing at {freqs[-1]:g} Hz, mean of levels",
                    "the dissertation: the reconstruction misses some amplitude when fast")

    def static_and_timing(self):
        """Static operator on held-out steps; fit and pipeline times; peers on the same data."""
        obs = Observables(self.p.control_delays, 1)
        op = fit_static_operator(self.control_train, obs)
        rest = [e for e in skip_samples(self.r1_train, self.control_samples)
                if e.length > obs.delays + 1 and e.settled is not None and e.settled.any()]
        if rest:
            Z, U = static_data(rest, obs)
            error = float(np.sqrt(np.mean((op(Z) - U) ** 2)))
            self.metric("static_input_rms_error", error, "duty",
                        "static operator: RMS duty error on held-out settled steps",
                        f"G from {op.columns} steps ({obs.label()}), tested on {len(Z)} "
                        "steps after the training minutes")
        samples = min(18000, self.r1_samples)
        data = split_samples(self.r1_train, samples)
        fit_s = _best_time(lambda: _fit(data, obs, self.dt))[0]
        self.metric("fit_time_s", fit_s, "s", f"HDMDc fit, {samples} samples, {obs.label()}",
                    "lifting and the SVD solve, best of 3")
        pipe_s, model = _best_time(lambda: model_pipeline(data, obs, self.dt))
        self.metric("pipeline_time_s", pipe_s, "s",
                    "lift, fit, spectrum, static operator and LQR gain",
                    "Drake DiscreteTimeLinearQuadraticRegulator, Q = I, R = 3 I; best of 3")
        model.save(self.out_dir / f"{self.name1}_koopman.npz")
        self.metric("fit_condition_number", model.info.effective_condition, "",
                    "condition number of [X_lift; U] over its numerical rank",
                    f"rank {model.info.rank} of {model.info.unknowns}" + (
                        ": complementary antagonists make u1 + u2 - u3 - u4 constant, so one "
                        "input direction is unidentified" if model.info.rank < model.info.unknowns
                        else ""))
        # Peers on Robot 2's steps: independent inputs, so [X_lift; U] has full rank and
        # the pseudo-inverse is unique (Robot 1's complementary antagonists are not).
        # PyDMD takes a single episode.
        peer_data = split_samples(self.r2_train[:1], samples, self.min_len)
        ours = fit_hdmdc(peer_data, obs, self.dt)
        for key, peer in (("pydmd_rel_diff", peers.pydmd_ab), ("pykoop_rel_diff",
                                                                peers.pykoop_ab)):
            try:
                A, B = peer(peer_data, obs)
            except ImportError as err:
                self.metric(key, None, "", f"{key[:-9]}: not installed", str(err))
                continue
            diff = max(np.linalg.norm(A - ours.A) / np.linalg.norm(ours.A),
                       np.linalg.norm(B - ours.B) / np.linalg.norm(ours.B))
            self.metric(key, float(diff), "", f"relative difference of A, B vs {key[:-9]}",
                        f"{self.who2} steps, {ours.info.samples} samples, {obs.label()}, "
                        f"condition {ours.info.condition:.3g}")

def _best_time(fn, repeats: int = 3):
    """(shortest wall time of ``repeats`` calls, the last result)."""
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - start)
    return best, result


def _unit_circle(ax, dt, rays):
    theta = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(theta), np.sin(theta), color="0.7", lw=0.8)
    if rays:
        for f in (1, 2, 3, 4, 5):
            angle = 2 * np.pi * f * dt
            for sign in (1, -1):
                ax.plot([0, np.cos(angle)], [0, sign * np.sin(angle)], "--", color="0.6", lw=0.6)
            ax.annotate(f"{f} Hz", (np.cos(angle), np.sin(angle)), fontsize=6)
    ax.set_aspect("equal")
    ax.set_xlabel("Re lambda")
    ax.set_ylabel("Im lambda")


def _differences(state: _Run) -> str:
    return differences({k: m.value for k, m in state.metrics.items()}, state.p)
