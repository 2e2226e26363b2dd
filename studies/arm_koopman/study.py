"""Study ``arm-koopman``: Koopman models of the simulated soft arms (Sec. 4.2.6, 4.3, App. A).

The first arm of ``arms`` takes Robot 1's part, and ``sec42_arm`` (default:
the last of ``arms``) the Sec. 4.2 parts (see ``Params``); in the code ``r1``
and ``s42`` name those parts, and the metric keys carry the arm's short name
(``r1``, ``r2`` or the arm's own).
"""

import dataclasses as dc
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator

from controllers.koopman import (
    Observables,
    fit_hdmdc,
    fit_static_operator,
    from_arm_record,
    output_weighted_power,
    peers,
    reduce_model,
    select_modes,
    skip_samples,
    snapshot_matrices,
    spectrum,
    split_samples,
)
from controllers.koopman.episodes import Episode
from controllers.koopman.errors import length_normalized_rms_pct
from controllers.koopman.evaluation import (
    affine_steady_map,
    budget_sweep,
    check_reduced_model,
    first_within,
    fit_quietly,
    held_out_static_error,
    mode_curve,
    no_motion_errors,
    noise_floor_error,
    observables_errors,
    oscillatory_modes_in_band,
    pod_miss_median,
    reconstruct,
    relative_difference,
    sample_sweep,
    scored_fraction,
    settled_poses,
    split_by_step,
    steady_output,
)
from controllers.koopman.pipeline import model_pipeline
from controllers.koopman.reduced_lqr import ReducedLqrController, design_reduced_lqr
from plants.arm import data as arm_data
from plants.arm.data import EpisodeJob
from plants.arm.params import default_markers, display_name, load_arms, short_name
from plants.arm.sensors import tip_tangent_angle_deg
from plants.arm.simulation import ArmSimulation
from plants.arm.station import ArmScenario, MakeArmStation
from plants.arm.training import saturated_samples
from studies.arm_koopman.figures import (
    control_eigenvalues_figure,
    coverage_figure,
    delays_minutes_figure,
    early_eigenvalues_figure,
    mode_curve_figure,
    reconstruction_figure,
    rom_lqr_figure,
    sweep_figure,
)
from studies.arm_koopman.params import Params, sec42_arm, study_arms, validate
from studies.arm_koopman.text import differences
from studies.framework import Study, register
from studies.timing import best_time

NAME = "arm-koopman"


def role_arms(params: Params) -> tuple:
    """(name, arm, markers) of the arm in Robot 1's part, the last of ``arms``, the Sec. 4.2 arm."""
    arms = load_arms(study_arms(params), params.arms_file)
    return tuple((name, arms[name], params.markers.get(name)
                  or default_markers(arms[name], params.rate_hz))
                 for name in (params.arms[0], params.arms[-1], sec42_arm(params)))


def data_jobs(params: Params, seed: int) -> dict[str, list[EpisodeJob]]:
    """Every simulated episode the study needs, by role."""
    (_, r1, m1), (name2, r2, m2), (_, s42, m42) = role_arms(params)
    steps = params.training.options(params.rate_hz)
    seeds = np.random.SeedSequence(seed).generate_state(64)
    second = name2 != params.arms[0]
    jobs = {
        "r1_train": [EpisodeJob(r1, m1, "steps", int(seeds[i]), steps)
                     for i in range(params.robot1_training_episodes)],
        "r2_train": [EpisodeJob(r2, m2, "steps", int(seeds[20 + i]), steps)
                     for i in range(params.robot2_training_episodes if second else 0)],
        "sec42_steps": [EpisodeJob(s42, m42, "steps", int(seeds[39]),
                                   params.sec42_steps.options(params.rate_hz))],
        "sec42_gaussian": [EpisodeJob(s42, m42, "gaussian", int(seeds[40]),
                                      dict(duration_s=params.sec42_gaussian_s,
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


def halves(episode: Episode) -> tuple[Episode, Episode]:
    """The first and the second half of ``episode`` in time (Sec. 4.2.5: train, validate)."""
    half = episode.length // 2
    return episode.head(half), skip_samples([episode], half)[0]


def run_reduced_lqr(arm, markers, design, target_pose, duration_s: float, rate_hz: float,
                    seed: int) -> dict:
    """Fig. 4.1 bottom: the arm under ``ReducedLqrController`` from rest toward ``target_pose``.

    ``target_pose`` holds every marker coordinate (m).

    Returns:
        dict of arrays sampled at ``rate_hz``: time (s), tip (simulated, m),
        marker (the measured tip marker, the last three coordinates of the
        pose the controller regulates, m), duty (the commanded inputs).
    """
    station = MakeArmStation(ArmScenario(arm=arm.name, markers=markers, seed=seed), arm=arm,
                             controller=ReducedLqrController(design))
    simulator = Simulator(station.diagram)
    context = simulator.get_mutable_context()
    station.diagram.GetInputPort("reference").FixValue(context,
                                                       np.asarray(target_pose, float))
    station.diagram.GetInputPort("tip_force").FixValue(context, np.zeros(3))
    simulator.Initialize()
    tip_port = station.diagram.GetOutputPort("tip_state")
    duty_port = station.diagram.GetOutputPort("duty")
    marker_port = station.diagram.GetOutputPort("markers")
    out = {"time": [], "tip": [], "marker": [], "duty": []}
    for k in range(1, int(round(duration_s * rate_hz)) + 1):
        simulator.AdvanceTo(k / rate_hz)
        out["time"].append(context.get_time())
        out["tip"].append(tip_port.Eval(context)[:3].copy())
        out["marker"].append(marker_port.Eval(context)[-3:].copy())
        out["duty"].append(duty_port.Eval(context).copy())
    return {key: np.asarray(v) for key, v in out.items()}


@register(NAME)
class _Run(Study):
    TITLE = "Koopman models of the soft arms: observables, modes, static operator (Ch. 4)"
    Params = Params
    PARTS = ("coverage", "observables_sweep", "spectra", "reduced", "rom_lqr",
             "delays_and_minutes", "reconstruction", "static_and_timing")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: every path on minutes of data."""
        t = dc.replace(params.training, steps=8, hold_s=3.0, settle_s=0.5)
        return dc.replace(
            params, training=t, sec42_gaussian_s=20.0,
            sec42_steps=dc.replace(params.sec42_steps, steps=8, hold_s=3.0, settle_s=0.5),
            sample_counts=[300, 600, 1200], monomial_orders=[1, 2, 3], delays=[0, 1, 2, 4],
            early_delays=4, reduced_modes=12, mode_counts=[4, 12, 30], rom_lqr_s=3.0,
            sweep_delays=[0, 1, 2, 3],
            minutes=[0.2, 0.4, 0.8], control_minutes=0.4,
            circle_frequencies_hz=[0.4, 1.1], circle_cycles=1.0, circle_lead_s=1.0)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        (self.name1, self.r1, self.markers1), (self.name2, self.r2, _), (
            self.name42, self.s42, self.markers42) = role_arms(self.p)
        self.key1, self.key2, self.key42 = (short_name(n) for n in (self.name1, self.name2,
                                                                    self.name42))
        self.who1, self.who2, self.who42 = (display_name(n) for n in (self.name1, self.name2,
                                                                      self.name42))
        self.dt = 1.0 / self.p.rate_hz
        self.data = data = load_data(self.p, seed)
        self.r1_train = _episodes(data["r1_train"], f"{self.name1} steps")
        # Sec. 4.2.5: half of the record trains, the other half validates.
        parts = [halves(e) for e in _episodes(data["sec42_steps"], f"{self.name42} steps")
                 + _episodes(data["sec42_gaussian"], f"{self.name42} gaussian")]
        self.s42_train = [first for first, _ in parts]
        self.s42_valid = [second for _, second in parts]
        levels = list(self.p.circle_amplitudes)
        self.circles = {lvl: from_arm_record(r, "markers", f"circle {lvl}")
                        for lvl, r in zip(levels, data["r1_circles"])}
        self.circle_segments = {lvl: split_by_step(c) for lvl, c in self.circles.items()}
        self.r1_samples = sum(e.length for e in self.r1_train)
        # Training pieces shorter than this hold no snapshot pair at the most delays.
        self.min_len = max([10, self.p.early_delays, *self.p.delays, *self.p.sweep_delays]) + 2
        per_minute = 60 * self.p.rate_hz
        self.control_samples = int(round(self.p.control_minutes * per_minute))
        self.control_train = split_samples(self.r1_train, self.control_samples, self.min_len)
        self.floor = self.p.step_floor_mm * 1e-3

    def differences(self) -> str:
        return _differences(self)

    def coverage(self):
        """Workspace coverage of the training data: saturated inputs, visited tip positions."""
        sets = [(f"{self.who1}, Sec. 4.3 steps", "training_saturated_fraction", self.r1,
                 self.data["r1_train"])]
        if self.data["r2_train"]:
            sets.append((f"{self.who2}, Sec. 4.3 steps",
                         f"{self.key2}_training_saturated_fraction", self.r2,
                         self.data["r2_train"]))
        sets.append((f"{self.who42}, Sec. 4.2 steps and Gaussians (training half)",
                     "sec42_training_saturated_fraction", self.s42,
                     [{k: r[k][:len(r["inputs"]) // 2] for k in ("inputs", "tip")}
                      for r in self.data["sec42_steps"] + self.data["sec42_gaussian"]]))
        t = self.p.training
        hold = (f"each held until the tip moved slower than {t.settle_speed_mps:g} m/s for "
                f"{t.settle_s:g} s, at most {t.hold_s:g} s" if t.hold == "settle"
                else f"each held {t.hold_s:g} s")
        maps = {}
        for label, key, arm, records in sets:
            inputs = np.concatenate([r["inputs"] for r in records])
            fraction = float(saturated_samples(inputs, arm).mean())
            self.metric(key, fraction, "", f"{label}: fraction of samples on a saturated input",
                        f"some input's steady valve pressure within 2 % of its span from an "
                        f"end of the duty range ({arm.valve} valves); {len(inputs)} samples"
                        + (f"; {hold}, levels uniform in {t.levels}" if "4.3" in label else ""))
            maps[label] = np.concatenate([r["tip"] for r in records])
        self.figures.append(coverage_figure(self.out_dir, maps))

    def observables_sweep(self):
        """Figs. 4.4-4.5: e_RMS vs training samples, monomials vs delays (Sec. 4.2 arm)."""
        available = sum(e.length for e in self.s42_train)
        counts = sorted({min(c, available) for c in self.p.sample_counts})
        families = {"monomials": [Observables(0, q) for q in self.p.monomial_orders],
                    "delays": [Observables(d, 1) for d in self.p.delays]}
        errors = {family: sample_sweep(self.s42_train, self.s42_valid, choices, counts, self.dt,
                                       self.floor, self.min_len)
                  for family, choices in families.items()}
        self.figures.append(sweep_figure(self.out_dir, self.who42, self.s42_train[0].state_dim,
                                         counts, families, errors))
        last = {(family, obs): row[-1] for family, choices in families.items()
                for obs, row in zip(choices, errors[family])}
        state = last[("delays", Observables(0, 1))]
        best_mono = min(last[("monomials", o)] for o in families["monomials"] if o.order > 1) \
            if len(families["monomials"]) > 1 else state
        most = max(self.p.delays)
        self.metric(f"{self.key42}_erms_state_only", float(state), "",
                    f"{self.who42}: e_RMS, state only",
                    f"{counts[-1]} training samples; validation: the second halves of the "
                    f"Sec. 4.2 record ({sum(e.length for e in self.s42_valid)} samples of steps "
                    f"and Gaussians); steps under {self.p.step_floor_mm:g} mm left out")
        self.metric(f"{self.key42}_erms_best_monomial", float(best_mono), "",
                    f"{self.who42}: e_RMS, best monomial order > 1",
                    f"orders {self.p.monomial_orders[1:]}")
        self.metric(f"{self.key42}_erms_delay{most}",
                    float(last[("delays", Observables(most, 1))]), "",
                    f"{self.who42}: e_RMS, {most} delays", "")
        delays_help = bool(last[("delays", Observables(most, 1))] < state)
        self.metric(f"{self.key42}_delays_help", delays_help, "",
                    f"{self.who42}: delays lower the error",
                    "the most delays against the state only, all training samples")
        self.metric(f"{self.key42}_monomials_help", bool(best_mono < state), "",
                    f"{self.who42}: monomials lower the error", "")

    def spectra(self):
        """Fig. 4.6 (Robot 2, 10 delays, mean mode power) and Fig. 4.8A-B (Robot 1)."""
        obs = Observables(self.p.early_delays, 1)
        model = fit_quietly(self.s42_train, obs, self.dt)
        spec = spectrum(model)
        power = spec.mode_power(snapshot_matrices(self.s42_train, obs)[0], "mean")
        chosen = select_modes(spec, power, self.p.reduced_modes)
        self.early = (model, spec, chosen)
        self.figures.append(early_eigenvalues_figure(
            self.out_dir, self.dt, spec, power, chosen,
            f"{self.who42}, {obs.label()}: {model.lifted_dim} eigenvalues"))
        # Fig. 4.8 A-B: Robot 1, state only vs two delays, shaded by log max power.
        panels, band = [], {}
        for d in (0, self.p.control_delays):
            obs = Observables(d, 1)
            spec = spectrum(fit_quietly(self.control_train, obs, self.dt))
            Z = snapshot_matrices(self.control_train, obs)[0]
            power = np.log10(spec.mode_power(Z, "max") + 1e-300)
            panels.append((f"{self.who1}, {obs.label()}", spec, power))
            band[d] = oscillatory_modes_in_band(spec, power, 1.0, 5.0, decades=3.0)
        self.figures.append(control_eigenvalues_figure(self.out_dir, self.dt, panels))
        self.metric(f"{self.key1}_modes_1_5hz_state_only", band[0], "",
                    f"{self.who1}, state only: oscillatory modes in 1-5 Hz",
                    "pairs within 3 decades of the largest max mode power")
        self.metric(f"{self.key1}_modes_1_5hz_delay{self.p.control_delays}",
                    band[self.p.control_delays], "",
                    f"{self.who1}, {self.p.control_delays} delays: oscillatory modes in 1-5 Hz",
                    "")

    def reduced(self):
        """The reduced model against the full model and the mode count (Sec. 4.2.6)."""
        model, spec, chosen = self.early
        length = self.s42.length
        c = check_reduced_model(model, spec, chosen, self.s42_valid, self.floor, length)
        still, still_pct = no_motion_errors(self.s42_valid, model.observables, self.floor,
                                            length)
        held_out = (f"{self.who42}, {model.observables.label()}, {model.lifted_dim} lifted "
                    f"states; held-out second halves of the Sec. 4.2 record")
        self.metric("e_rms_full_model", c.full_error, "",
                    "the full model's one-step e_RMS (Sec. 4.2.6) on held-out data", held_out)
        self.metric("e_rms_no_motion_baseline", still, "",
                    "e_RMS of predicting no motion (x+ = x) on the same samples",
                    f"1 by the error's definition; in % of the arm length {still_pct:.3g} %")
        self.metric("e_rms_scored_fraction",
                    scored_fraction(self.s42_valid, model.observables, self.floor), "",
                    "share of the held-out samples the e_RMS scores",
                    f"those whose measured step exceeds the {self.p.step_floor_mm:g} mm floor")
        noise_mm = self.markers42.noise_mm
        self.metric("e_rms_noise_floor",
                    noise_floor_error(self.s42_valid, model.observables, 1e-3 * noise_mm,
                                      self.floor), "",
                    "e_RMS of a predictor that knew the noise-free next pose, on the same samples",
                    f"estimated: each sample's error is the {noise_mm:g} mm marker noise of x+ "
                    f"({self.s42_valid[0].state_dim} coordinates) over the measured step")
        self.metric("rom35_error_ratio", c.modal_error / c.full_error, "",
                    f"{c.order}-mode model's one-step e_RMS over the full model's",
                    f"{held_out}; full {c.full_error:.3g}, reduced {c.modal_error:.3g}")
        self.metric("rom35_lsq_error_ratio", c.least_squares_error / c.full_error, "",
                    f"the same {c.order} modes, lifted by least squares: error over the full "
                    "model's", f"reduced {c.least_squares_error:.3g}; psi = T^+ z instead of the "
                    "modal coordinates V^-1 z")
        self.metric("rom35_state_reconstruction_pct", c.reconstruction_pct, "%",
                    f"RMS error of x from its {c.order} modal coordinates, % of the arm length",
                    f"the condition number of the mode matrix V is "
                    f"{c.mode_matrix_condition:.3g}")
        self.metric("rom35_span_miss_mm_median", 1e3 * c.span_miss_median, "mm",
                    f"x rebuilt by least squares from the {c.order} kept modes: median miss",
                    f"{held_out}; the least any lift onto these modes misses the pose by")
        self.metric("rom35_pod_miss_mm_median", 1e3 * pod_miss_median(
            self.s42_train, self.s42_valid, model.observables, c.order), "mm",
                    f"x rebuilt from {c.order} POD directions of the training lift: median miss",
                    "the best subspace of that size for the training data, for comparison")
        self.metric("rom35_mode_matrix_condition", c.mode_matrix_condition, "",
                    "condition number of the mode matrix V of the full model",
                    f"{self.who42}, {model.observables.label()}; large: dropped modes still "
                    "carry much of z")
        counts = sorted({min(k, model.lifted_dim) for k in self.p.mode_counts}
                        | {self.p.reduced_modes})
        curve = mode_curve(model, spec, self.s42_train, self.s42_valid, counts, self.floor)
        self.curve = curve
        ratios = curve.ratio(self.p.reduced_modes)
        # The variant is chosen on the training half (modes and errors both from it), so
        # that the held-out ratio reported for it is not itself picked on held-out data.
        fitted = mode_curve(model, spec, self.s42_train, self.s42_train,
                            [self.p.reduced_modes], self.floor).ratio(self.p.reduced_modes)
        best = min(fitted, key=fitted.get)
        self.rom_variant = best
        self.metric("rom35_error_ratio_best", float(ratios[best]), "",
                    f"{self.p.reduced_modes}-mode model over the full model, the selection "
                    "and projection best on the training half",
                    f"{held_out}; chosen on the training half: {best[0]}-ranked modes, "
                    f"{best[1]} projection; held out: " + ", ".join(
                        f"{sel}/{proj} {r:.3g}" for (sel, proj), r in ratios.items()))
        self.metric("rom35_pinv_error_ratio", float(ratios["power", "pseudo_inverse"]), "",
                    f"{self.p.reduced_modes} most powerful modes, the text's A~ = V^-1 A V, "
                    "B~ = V^-1 B read with the pseudo-inverse: error over the full model's",
                    held_out)
        self.metric("rom35_output_weighted_error_ratio",
                    float(min(ratios["output", p] for p in ("biorthogonal", "pseudo_inverse"))),
                    "", f"{self.p.reduced_modes} modes ranked by power times ||C v||: error over "
                    "the full model's, the better projection", held_out)
        self.figures.append(mode_curve_figure(self.out_dir, self.who42, curve, still))
        header = "| modes | " + " | ".join(f"{sel} / {proj}" for sel, proj in curve.errors) + " |"
        lines = [header, "|" + " --- |" * (len(curve.errors) + 1)]
        for i, count in enumerate(curve.counts):
            cells = [f"{row[i] / curve.full_error:.3g}" for row in curve.errors.values()]
            lines.append(f"| {count} | " + " | ".join(cells) + " |")
        self.sections.append((
            "Reduced model against its mode count (Sec. 4.2.6)",
            f"{held_out}. One-step e_RMS of each reduced model over the full model's "
            f"({curve.full_error:.3g}; predicting no motion: {still:.3g}). Modes ranked on the "
            "training half by mean power (`power`) or by power times their size in the output "
            "(`output`); lifted by the modal coordinates V^-1 z (`biorthogonal`) or by the "
            "text's formula read as a pseudo-inverse (`pseudo_inverse`).\n\n" + "\n".join(lines)))

    def rom_lqr(self):
        """Fig. 4.1 bottom: LQR on the reduced model drives the Sec. 4.2 arm to a target."""
        model, spec, _ = self.early
        selection, projection = self.rom_variant
        power = spec.mode_power(snapshot_matrices(self.s42_train, model.observables)[0], "mean")
        ranking = power if selection == "power" else output_weighted_power(spec, power, model.C)
        rom = reduce_model(model, spec, select_modes(spec, ranking, self.p.reduced_modes),
                           projection)
        # The pregain of Sec. 4.3.5: the static operator of the training half's settled steps.
        pregain = fit_static_operator(self.s42_train, model.observables)
        design = design_reduced_lqr(rom, pregain, self.s42.duty_range, self.p.rom_lqr_q_tip,
                                    self.p.rom_lqr_r)
        # The target: a settled pose of the held-out steps, the one of median tip reach.
        # Every distance below is the tip marker's (the pose's last three coordinates, the
        # point the controller regulates), not the axis tip's: on this arm's muscle LEDs
        # the two are about 16 mm apart.
        poses, held = settled_poses(self.s42_valid)
        targets = poses[:, -3:]
        rest = np.array([0.0, 0.0, -self.s42.length])      # ranks the targets' reach only
        reach = np.linalg.norm(targets - rest, axis=1)
        pick = np.argsort(reach)[len(reach) // 2]
        target = targets[pick]
        # Where the reduced model's own steady state puts the tip under each held-out input.
        steady_tips = (design.rom.C[design.tip] @ design.steady @ held.T).T
        self.metric("rom_steady_tip_error_mm_median",
                    1e3 * float(np.median(np.linalg.norm(steady_tips - targets, axis=1))), "mm",
                    "the reduced model's steady tip under a held-out step's input, distance to "
                    "where the arm settled (median)", f"{len(targets)} held-out settled steps; "
                    "C (I - A)^-1 B u of the reduced model, which the controller does not use")
        pregain_error, steps = held_out_static_error(pregain, self.s42_valid, model.observables)
        self.metric("rom_pregain_input_rms_error", pregain_error, "duty",
                    "the pregain's RMS input error on the held-out settled steps",
                    f"static operator (eq. 4.30) from {pregain.columns} training steps, "
                    f"{model.observables.label()}; tested on {steps} held-out steps; target "
                    f"step: {np.abs(design.reference(poses[pick])[1] - held[pick]).max():.3f} "
                    "duty off at most")
        samples = int(round(self.p.rom_lqr_s * self.p.rate_hz))
        last = np.arange(1, samples + 1) / self.p.rate_hz >= self.p.rom_lqr_s - 1.0
        run = run_reduced_lqr(self.s42, self.markers42, design, poses[pick], self.p.rom_lqr_s,
                              self.p.rate_hz, self.seed)
        error = np.linalg.norm(run["marker"] - target, axis=1)
        final_mm = 1e3 * float(error[last].mean())
        note = (f"{self.who42}, {rom.order}-state reduced model ({selection}-ranked modes, "
                f"{projection} projection), Q = {self.p.rom_lqr_q_tip:g} on the tip, "
                f"R = {self.p.rom_lqr_r:g} I, static pregain; target: a held-out settled pose "
                f"{1e3 * reach[pick]:.0f} mm from the rest tip")
        self.metric("rom_lqr_final_error_mm", final_mm, "mm",
                    "tip-marker distance to the target over the last second", note)
        self.metric("rom_lqr_initial_error_mm", 1e3 * float(error[0]), "mm",
                    "tip-marker distance to the target at the start", "")
        low, high = self.s42.duty_range
        pinned = np.any((run["duty"] <= low) | (run["duty"] >= high), axis=1)
        self.metric("rom_lqr_saturated_fraction", float(pinned.mean()), "",
                    "share of control samples with an input at an end of the duty range", "")
        # What the feedback adds: the same loop with K = 0 holds the pregain's input.
        alone = run_reduced_lqr(self.s42, self.markers42,
                                dc.replace(design, K=np.zeros_like(design.K)), poses[pick],
                                self.p.rom_lqr_s, self.p.rate_hz, self.seed)
        self.metric("rom_lqr_pregain_only_error_mm",
                    1e3 * float(np.linalg.norm(alone["marker"][last] - target, axis=1).mean()),
                    "mm", "the pregain's input alone (K = 0): tip-marker distance to the target "
                    "over the last second", "")
        # Is the target a function of the input? Hold the target step's own input from rest.
        replay = ArmSimulation(self.s42, self.markers42, seed=self.seed).run(
            np.tile(held[pick], (samples, 1)), self.p.rate_hz)
        replay_mm = 1e3 * float(np.linalg.norm(replay["markers"][last, -3:] - target,
                                               axis=1).mean())
        self.metric("rom_lqr_target_input_replay_error_mm", replay_mm, "mm",
                    "the target step's own input held from rest: tip-marker distance to the "
                    "target over the last second", f"held {self.p.rom_lqr_s:g} s from the straight "
                    "pose; a pose that depends on where the arm came from is out of any static "
                    "map's reach")
        self.figures.append(rom_lqr_figure(self.out_dir, self.who42, run, target, error))

    def delays_and_minutes(self):
        """Fig. 4.13A: one-step error on the circles vs delays and training minutes (Robot 1)."""
        circles, length = list(self.circles.values()), self.r1.length
        per_minute = 60 * self.p.rate_hz
        table = budget_sweep(self.r1_train, circles, self.p.sweep_delays,
                             [int(round(m * per_minute)) for m in self.p.minutes], self.dt,
                             length, self.min_len)
        delays = sorted(set(self.p.sweep_delays) | {0, 2, 5, 10})
        control = dict(zip(delays, observables_errors(
            self.control_train, circles, [Observables(d, 1) for d in delays], self.dt, length)))
        monomials = dict(zip((1, 2, 3, 4), observables_errors(
            self.control_train, circles, [Observables(0, q) for q in (1, 2, 3, 4)], self.dt,
            length)))
        self.figures.append(delays_minutes_figure(
            self.out_dir, self.who1, self.p.minutes, self.p.sweep_delays, table,
            self.p.control_minutes, control, monomials))
        note = (f"{self.who1}, {self.p.control_minutes:g} training minutes, one-step error over "
                f"the circle runs ({', '.join(self.circles)})")
        for d, key in ((0, "erms_state_only_pct"), (2, "erms_delay2_pct"),
                       (5, "erms_delay5_pct"), (10, "erms_delay10_pct")):
            self.metric(key, control[d], "%", f"e_RMS, {d} delays" if d else "e_RMS, state only",
                        note)
        still_pct = no_motion_errors(circles, Observables(0, 1), 0.0, length)[1]
        self.metric("erms_no_motion_pct", still_pct, "%",
                    "one-step e_RMS of predicting no motion on the circle runs", note)
        upto5 = [control[d] for d in sorted(control) if d <= 5]
        self.metric("delay_error_monotone_to_5", bool(np.all(np.diff(upto5) < 0)), "",
                    "error falls with every delay up to 5", note)
        gain = max(100 * (monomials[1] - monomials[q]) / monomials[1] for q in (2, 3, 4))
        self.metric("monomial_best_gain_pct", gain, "%",
                    "best error reduction of monomials (orders 2-4) over the state only",
                    note + "; <= 0 means no gain")
        d5 = max(d for d in self.p.sweep_delays if d <= 5)
        self.metric("minutes_to_converge", float(first_within(
            self.p.minutes, table[self.p.sweep_delays.index(d5)], self.p.converged_within)),
            "min", f"training minutes until the {d5}-delay error is within "
            f"{100 * self.p.converged_within:g} % of its best", "")

    def reconstruction(self):
        """Fig. A.2: multi-step reconstruction of the circle runs (Robot 1)."""
        d = max(d for d in self.p.sweep_delays if d <= 5)
        model = fit_quietly(self.control_train, Observables(d, 1), self.dt)
        freqs = self.p.circle_frequencies_hz
        runs = {level: [reconstruct(model, seg, self.r1.length) for seg in segments]
                for level, segments in self.circle_segments.items()}
        errors = np.array([[s.error_pct for s in run] for run in runs.values()])
        still = np.array([[s.still_pct for s in run] for run in runs.values()])
        swing = np.array([[s.swing_ratio for s in run] for run in runs.values()])
        deflection = {}
        for level, circle in self.circles.items():
            circling = circle.step >= 0  # the lead step overshoots
            deflection[level] = float(tip_tangent_angle_deg(circle.states[circling]).max())
            self.metric(f"circle_deflection_{level}_deg", deflection[level], "deg",
                        f"largest tip angle, {level} circles",
                        "from the last two markers, over the circles (not the lead step)")
        self.figures.append(reconstruction_figure(self.out_dir, self.dt, runs, deflection, d,
                                                  freqs))
        header = "| deflection | " + " | ".join(f"{f:g} Hz" for f in freqs) + " |"
        lines = [header, "|" + " --- |" * (len(freqs) + 1)]
        for level, e_row, s_row, b_row in zip(runs, errors, swing, still):
            cells = [f"{e:.1f} % ({s:.2f}; still {b:.1f} %)"
                     for e, s, b in zip(e_row, s_row, b_row)]
            lines.append(f"| {level} | " + " | ".join(cells) + " |")
        self.sections.append((
            "Multi-step reconstruction of the circles (Fig. A.2)",
            f"Model: {d} delays, {self.p.control_minutes:g} training minutes of steps. Each cell "
            "gives the multi-step e_RMS in % of the arm length, the rollout restarted from the "
            "measured history at each frequency, and in brackets the ratio of predicted to "
            "measured tip swing and the no-motion baseline (the arm held where the rollout "
            "starts).\n\n" + "\n".join(lines)))
        # Symmetric inputs hold the arm straight (the plant's tests check it); the tip
        # marker then hangs at z = -L. Where does the linear model put it?
        low, high = self.r1.duty_range
        tip_z = steady_output(model, np.full(model.input_dim, (low + high) / 2))[-1]
        self.metric("model_straight_tip_height_error_cm", 100 * float(tip_z + self.r1.length),
                    "cm", "the model's steady tip height at the middle input, minus the true -L",
                    "(I - A)^-1 B u for the input that holds the real arm straight")
        worst = np.unravel_index(np.argmax(errors), errors.shape)
        # Is the worst cell's error a constant offset, and is it the steady map's?
        cell = runs[list(runs)[worst[0]]][worst[1]]
        offset = np.linalg.norm((cell.predicted - cell.measured).mean(axis=0))
        self.metric("reconstruction_worst_offset_pct", 100 * float(offset) / self.r1.length, "%",
                    "the worst cell's time-mean error, % of the arm length",
                    "the part of the worst cell's error that is a constant offset")
        segment = self.circle_segments[list(runs)[worst[0]]][worst[1]]
        held = segment.inputs[d:]  # inputs[k] holds over the step from sample k
        steady = np.array([steady_output(model, u) for u in held])
        self.metric("reconstruction_worst_steady_map_pct",
                    length_normalized_rms_pct(steady, cell.measured, self.r1.length), "%",
                    "the model's steady state under the worst cell's inputs against the "
                    "measured circle, % of the arm length", "C (I - A)^-1 B u(t)")
        W = affine_steady_map(self.control_train)
        affine = np.hstack([held, np.ones((len(held), 1))]) @ W
        self.metric("reconstruction_worst_affine_fit_pct",
                    length_normalized_rms_pct(affine, cell.measured, self.r1.length), "%",
                    "the least-squares affine map of the training's held inputs to settled "
                    "poses, on the worst cell", f"{len(settled_poses(self.control_train)[0])} "
                    "settled training steps; the best steady map any model linear in the "
                    "inputs has on them")
        self.metric("reconstruction_error_pct_length_max", float(errors.max()), "%",
                    "worst multi-step reconstruction error over every Fig. A.2 cell",
                    f"{errors.size} cells ({len(runs)} deflections x {len(freqs)} frequencies); "
                    f"worst at {list(runs)[worst[0]]}, {freqs[worst[1]]:g} Hz")
        self.metric("reconstruction_no_motion_pct_max", float(still[worst]), "%",
                    "the no-motion baseline in the worst cell", "the arm held where the "
                    "rollout starts")
        self.metric("reconstruction_cells_beating_no_motion", float((errors < still).mean()), "",
                    "share of Fig. A.2 cells where the model beats holding still", "")
        self.metric("reconstruction_amplitude_ratio_fastest", float(swing[:, -1].mean()), "",
                    f"predicted over measured tip swing at {freqs[-1]:g} Hz, mean of levels",
                    "the dissertation: the reconstruction misses some amplitude when fast")

    def static_and_timing(self):
        """Static operator on held-out steps; fit and pipeline times; peers on the same data."""
        obs = Observables(self.p.control_delays, 1)
        op = fit_static_operator(self.control_train, obs)
        held_out = held_out_static_error(op, skip_samples(self.r1_train, self.control_samples),
                                         obs)
        if held_out is not None:
            error, count = held_out
            self.metric("static_input_rms_error", error, "duty",
                        "static operator: RMS duty error on held-out settled steps",
                        f"G from {op.columns} steps ({obs.label()}), tested on {count} "
                        "steps after the training minutes")
        samples = min(18000, self.r1_samples)
        data = split_samples(self.r1_train, samples)
        fit_s = best_time(lambda: fit_quietly(data, obs, self.dt), repeats=3)
        models = []
        pipe_s = best_time(lambda: models.append(model_pipeline(data, obs, self.dt)), repeats=3)
        model = models[-1]
        solve = {"svd": "the SVD", "normal": "the normal equations"}[model.info.path]
        self.metric("fit_time_s", fit_s, "s", f"HDMDc fit, {samples} samples, {obs.label()}",
                    f"lifting and the solve by {solve}, best of 3")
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
        peer_data = split_samples(self.s42_train[:1], samples, self.min_len)
        ours = fit_hdmdc(peer_data, obs, self.dt)
        for key, peer in (("pydmd_rel_diff", peers.pydmd_ab), ("pykoop_rel_diff",
                                                                peers.pykoop_ab)):
            try:
                A, B = peer(peer_data, obs)
            except ImportError as err:
                self.metric(key, None, "", f"{key[:-9]}: not installed", str(err))
                continue
            self.metric(key, relative_difference(A, B, ours), "",
                        f"relative difference of A, B vs {key[:-9]}",
                        f"{self.who42} steps, {ours.info.samples} samples, {obs.label()}, "
                        f"condition {ours.info.condition:.3g}")


def _differences(state: _Run) -> str:
    return differences({k: m.value for k, m in state.metrics.items()}, state.p)
