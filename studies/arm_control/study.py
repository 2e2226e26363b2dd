"""Study ``arm-control``: Koopman-LQR with the static pregain on the simulated arms (Sec. 4.3)."""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from controllers.arm_tasks import (
    ArmLoop,
    LoopRun,
    circle,
    design_arm_controller,
    moving_path,
    pointing,
    run_loops,
)
from controllers.linearized_lqr import LinearizedLqr, linearize_arm
from plants.arm.data import EpisodeJob, episodes
from plants.arm.params import ARM_PARAMS_FILE, default_markers, load_arm
from plants.arm.sensors import tip_tangent_angle_deg
from plants.arm.station import DrawPath, SetArmCamera
from studies.arm_control.params import Params, validate
from studies.arm_control.text import differences
from studies.framework import Study, register
from studies.plotting import new_figure, save, write_diagram

NAME = "arm-control"


def _worst(values) -> tuple[float | None, str]:
    """(largest value, "") or, when any run diverged (NaN), (None, a note saying how many)."""
    values = np.asarray(list(values), dtype=float)
    diverged = int(np.isnan(values).sum())
    if diverged:
        return None, f"; {diverged} of {len(values)} runs diverged: no worst case"
    return float(values.max()), ""


# Circle radii (and the pointing targets' outer radius) as fractions of an arm's reach,
# when the parameters give none; Robot 1's printed radii are about these of its reach.
REACH_FRACTIONS = (0.45, 0.8, 1.0)
POINTING_FRACTIONS = (0.2, 0.9)


def metric_prefix(arm_name: str) -> str:
    """Robot 1's metric keys are unprefixed, Robot 2's start ``r2_``, any other arm's its name."""
    return {"robot1": "", "robot2": "r2_"}.get(arm_name, f"{arm_name}_")


def episode_count(p: Params, arm_name: str) -> int:
    return p.training_episodes.get(arm_name, 1)


def training_seeds(seed: int, index: int, count: int) -> list[int]:
    """Training seeds of the ``index``-th arm from one stream of the study's seed.

    The first arm takes the stream's first ``count`` words; arm i > 0 the last
    ``count`` of the i-th block of eight (the two-robot study's seeds, so its
    cached episodes keep their keys).
    """
    end = count if index == 0 else 8 * index
    words = np.random.SeedSequence([seed, 7]).generate_state(end)
    return [int(w) for w in words[end - count:end]]


@register(NAME)
class _Run(Study):
    TITLE = "Koopman-LQR with the static Koopman pregain on the soft arms (Ch. 4)"
    Params = Params
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: every path on a minute of data."""
        t = dc.replace(params.training, steps=16, hold_s=3.0, settle_s=0.5)
        return dc.replace(
            params, training=t, training_episodes={params.arms[0]: 2},
            dissertation=dc.replace(params.dissertation, training_minutes=0.8),
            improved=dc.replace(params.improved, training_minutes=0.8),
            circle_radii_mm=[180], circle_frequencies_hz=[0.5, 1.1], circle_min_s=2.0,
            circle_hold_s=1.0, baseline_frequencies_hz=[1.1], pointing_targets=2,
            pointing_hold_s=2.0, sweep_delays=[0, 2], sweep_minutes=[0.4, 0.8],
            disturbance_gap_s=1.5, moving_duration_s=3.0)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        p = self.p
        arms_file = params.arms_file or ARM_PARAMS_FILE
        self.main, self.others = p.arms[0], p.arms[1:]
        self.arms = {name: load_arm(name, arms_file) for name in p.arms}
        self.markers = {name: p.markers.get(name) or default_markers(self.arms[name], p.rate_hz)
                        for name in p.arms}
        self.dt = 1.0 / p.rate_hz
        options = p.training.options(p.rate_hz)
        jobs = {name: [EpisodeJob(self.arms[name], self.markers[name], "steps", s, options)
                       for s in training_seeds(seed, i, episode_count(p, name))]
                for i, name in enumerate(p.arms)}
        records = iter(episodes([j for group in jobs.values() for j in group],
                                desc=f"{NAME} training data"))
        self.records = {name: [next(records) for _ in group] for name, group in jobs.items()}
        self.bowls = {}
        self.d_others = {}
        self.rng = np.random.default_rng(seed)

    def parts(self):
        others = [self.other_arms] if self.others else []
        return [self.designs, self.circles, self.baselines, self.linearization, self.sweep,
                self.disturbance, *others, self.moving, self.recording]

    def differences(self) -> str:
        return differences({k: m.value for k, m in self.metrics.items()}, self.p)

    def metric(self, key, value, unit="", label="", note="", *, arm=None):
        """Records ``key`` under the arm's prefix (default: the first arm's)."""
        super().metric(metric_prefix(arm or self.main) + key, value, unit, label, note)

    def radii_mm(self, arm_name) -> list[float]:
        """The circle radii: the parameters', else fractions of the arm's own reach."""
        if self.p.circle_radii_mm is not None:
            return list(self.p.circle_radii_mm)
        return [round(1000 * f * self.reach(arm_name)) for f in REACH_FRACTIONS]

    def reach(self, arm_name) -> float:
        """The farthest settled tip from the axis in the arm's training (m)."""
        settled = [r["tip"][r["settled"]] for r in self.records[arm_name]]
        tips = np.concatenate(settled)
        return float(np.hypot(tips[:, 0], tips[:, 1]).max())

    # Helpers ----------------------------------------------------------
    def design(self, arm_name, lqr_params):
        """A design from the arm's training records; its bowl places the arm's references."""
        design = design_arm_controller(self.arms[arm_name], self.records[arm_name], lqr_params,
                                       self.p.rate_hz)
        self.bowls.setdefault(arm_name, design.bowl)
        return design

    def circle(self, arm_name, radius, frequency):
        return circle(self.bowls[arm_name], radius, frequency, self.p.rate_hz,
                      self.p.circle_hold_s, self.p.circle_min_s)

    def job(self, arm_name, design, reference, force=None, label=""):
        return LoopRun(self.arms[arm_name], self.markers[arm_name], design, reference, force,
                       int(self.rng.integers(2**31)), label)

    @staticmethod
    def rms(record, reference, mask):
        if record.diverged:
            return float("nan")
        e = np.linalg.norm(record.tip[mask] - reference[mask], axis=1)
        return float(np.sqrt(np.mean(e**2)))

    # Parts --------------------------------------------------------------
    def designs(self):
        p = self.p
        start = time.perf_counter()
        self.d_diss = self.design(self.main, p.dissertation)
        self.build_s = time.perf_counter() - start
        self.d_best = self.design(self.main, p.improved)
        self.d_pregain = self.design(self.main, dc.replace(p.improved, lqr=False))
        self.d_lqr = self.design(self.main, dc.replace(p.improved, pregain=False))
        self.d_lqi = self.design(self.main, dc.replace(p.improved, pregain=False,
                                                      integral_weight=p.lqi_weight))
        self.metric("model_and_controller_build_s", self.build_s, "s",
                    "model, static operator, reference map and LQR gain from the data",
                    f"{p.dissertation.training_minutes:g} minutes of steps, "
                    f"{p.dissertation.delays} delays; one call of design_koopman_lqr")
        self.metric("closed_loop_spectral_radius", self.d_diss.closed_loop_radius, "",
                    "largest |eigenvalue| of A - B K (dissertation design)", "")

    def circles(self):
        """Fig. 4.9 / A.3: the circle grid with one controller, the dissertation's and ours."""
        p = self.p
        cells = [(R, f) for R in self.radii_mm(self.main) for f in p.circle_frequencies_hz]
        refs = [self.circle(self.main, R / 1000, f) for R, f in cells]
        jobs = [self.job(self.main, d, ref) for d in (self.d_diss, self.d_best)
                for ref, _ in refs]
        records = run_loops(jobs, desc="circle grid")
        n = len(cells)
        self.grid = {}
        for name, recs in (("dissertation", records[:n]), ("improved", records[n:])):
            table = {}
            for (R, f), (ref, mask), rec in zip(cells, refs, recs):
                table[(R, f)] = dict(rms=self.rms(rec, ref, mask), record=rec, ref=ref,
                                     mask=mask)
            self.grid[name] = table
        self._circle_metrics()
        self._circle_figures(cells)

    def _circle_metrics(self):
        p = self.p
        table = self.grid["dissertation"]
        pct = {k: 100 * v["rms"] / (k[0] / 1000) for k, v in table.items()}
        worst, diverged = _worst(pct.values())
        self.metric("circle_rms_pct_radius_max", worst, "%",
                    "worst RMS tip error over the circle grid, % of the radius",
                    "the dissertation's controller: tiled z_ref, Q on every lifted entry"
                    + diverged)
        self.metric("circle_rms_mm", {f"{R:g}mm_{f:g}Hz": round(1000 * v["rms"], 2)
                                      for (R, f), v in table.items()}, "mm",
                    "RMS 3-D tip error per radius and frequency", "dissertation's controller")
        best = {k: 100 * v["rms"] / (k[0] / 1000) for k, v in self.grid["improved"].items()}
        worst, diverged = _worst(best.values())
        self.metric("improved_circle_rms_pct_radius_max", worst,
                    "%", "worst RMS error, % of the radius, with the reference history and Q on "
                    "the tip",
                    "beyond the dissertation: z_ref holds the reference's own recent history"
                    + diverged)
        fastest = table[(max(self.radii_mm(self.main)), max(p.circle_frequencies_hz))]
        rec, mask = fastest["record"], fastest["mask"]
        if not rec.diverged:
            speed = np.linalg.norm(rec.tip_velocity[mask], axis=1)
            accel = np.linalg.norm(np.diff(rec.tip_velocity[mask], axis=0), axis=1) / self.dt
            arm = self.arms[self.main]
            self.metric("peak_tip_speed_mps", float(speed.max()), "m/s",
                        "peak tip speed, fastest and largest circle", "true tip velocity")
            self.metric("peak_tip_accel_mps2", float(accel.max()), "m/s^2",
                        "peak tip acceleration, same circle",
                        "difference of the tip velocity at 60 Hz")
            self.metric("speed_to_length_per_s", float(speed.max() / arm.length), "1/s",
                        "peak tip speed over the arm length", f"L = {arm.length:g} m")
        angles = [(tip_tangent_angle_deg(v["record"].markers[v["mask"]]).max()
                   if not v["record"].diverged else np.nan) for v in table.values()]
        worst, diverged = _worst(angles)
        self.metric("max_curvature_closed_loop_deg", worst, "deg",
                    "largest tip angle over the grid", "from the last two markers" + diverged)
        shares = []
        for f in p.circle_frequencies_hz:
            dyn = [np.sqrt(np.mean(table[(R, f)]["record"].u_dynamic[table[(R, f)]["mask"]]
                                   ** 2)) for R in self.radii_mm(self.main)
                   if not table[(R, f)]["record"].diverged]
            shares.append(float(np.mean(dyn)) if dyn else np.nan)
        self.shares = shares
        rises = bool(len(shares) > 1 and shares[-1] > shares[0]
                     and np.corrcoef(p.circle_frequencies_hz, shares)[0, 1] > 0)
        self.metric("lqr_share_rises_with_frequency", rises, "",
                    "the dynamic (LQR) input grows with the circle frequency",
                    "RMS of -K (z - z_ref) per frequency: " + ", ".join(
                        f"{f:g} Hz {s:.4f}" for f, s in zip(p.circle_frequencies_hz, shares)))

    def _circle_figures(self, cells):
        p = self.p
        radii = self.radii_mm(self.main)
        fig, axes = new_figure(ncols=2, nrows=len(radii), width=6.5, height=2.4)
        for i, R in enumerate(radii):
            t0 = 0.0
            for f in p.circle_frequencies_hz:
                v = self.grid["dissertation"][(R, f)]
                rec = v["record"]
                if rec.diverged:
                    continue
                t = t0 + np.arange(len(v["ref"])) * self.dt
                axes[i, 0].plot(t, 1000 * v["ref"][:, 0], color="tab:blue", lw=0.8)
                axes[i, 0].plot(t, 1000 * rec.tip[:, 0], color="tab:red", lw=0.8)
                axes[i, 1].plot(t, rec.duty[:, 0], color="tab:blue", lw=0.7)
                axes[i, 1].plot(t, rec.u_static[:, 0], color="goldenrod", lw=0.7)
                axes[i, 1].plot(t, 0.575 + rec.u_dynamic[:, 0], color="tab:red", lw=0.7)
                t0 = t[-1] + 0.5
            axes[i, 0].set_ylabel(f"R = {R:g} mm\ntip x (mm)")
            axes[i, 1].set_ylabel("muscle 1 input")
        axes[0, 0].set_title("reference (blue), tip (red); frequencies in turn")
        axes[0, 1].set_title("total (blue), static G z_ref (yellow), 0.575 + dynamic (red)")
        axes[-1, 0].set_xlabel("time (s)")
        self.figures.append(save(fig, self.out_dir, "circles.png",
                                 "Fig. 4.9 analogue: circles in the X-Y plane at "
                                 f"{p.circle_frequencies_hz} Hz, the dissertation's controller"))
        fig, axes = new_figure(ncols=2, width=5.0, height=3.6)
        for ax, name in zip(axes[0], ("dissertation", "improved")):
            grid = np.array([[100 * self.grid[name][(R, f)]["rms"] / (R / 1000)
                              for f in p.circle_frequencies_hz] for R in radii])
            im = ax.imshow(grid, cmap="viridis_r", aspect="auto", vmin=0)
            for (i, j), value in np.ndenumerate(grid):
                ax.text(j, i, f"{value:.0f}", ha="center", va="center", color="w", fontsize=8)
            ax.set_xticks(range(len(p.circle_frequencies_hz)), p.circle_frequencies_hz)
            ax.set_yticks(range(len(radii)), radii)
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel("radius (mm)")
            ax.set_title(f"{name}: RMS error, % of radius", fontsize=9)
            fig.colorbar(im, ax=ax)
        self.figures.append(save(fig, self.out_dir, "circle_grid.png",
                                 "RMS tip error over the circle grid: the dissertation's "
                                 "controller and the improved reference"))

    def pointing(self, arm_name=None):
        """Static targets across the workspace, each held; the reference for steady errors."""
        p = self.p
        arm_name = arm_name or self.main
        radii = (np.asarray(p.pointing_radii_mm) / 1000 if p.pointing_radii_mm is not None
                 else self.reach(arm_name) * np.asarray(POINTING_FRACTIONS))
        return pointing(self.bowls[arm_name], self.seed + 11, p.pointing_targets,
                        p.pointing_hold_s, p.rate_hz, tuple(radii))

    def pointing_error(self, record, ref, last):
        """(mean steady tip error (m), worst jitter (m), held) over the held targets.

        Jitter is the RMS distance of the tip from its own mean over the last
        second of a target; the loop holds the arm when it stays below
        ``hold_jitter_mm`` at every target.
        """
        if record.diverged:
            return float("nan"), float("nan"), False
        tips = record.tip[last].reshape(self.p.pointing_targets, -1, 3)
        error = np.linalg.norm(tips - ref[last].reshape(tips.shape), axis=2).mean()
        jitter = np.sqrt(((tips - tips.mean(axis=1, keepdims=True)) ** 2).sum(axis=2).mean(
            axis=1)).max()
        return float(error), float(jitter), bool(jitter < self.p.hold_jitter_mm / 1000)

    def baselines(self):
        p = self.p
        ref, last = self.pointing()
        designs = {"Koopman-LQR + pregain": self.d_diss, "improved": self.d_best,
                   "pregain only": self.d_pregain, "LQR only": self.d_lqr, "LQI": self.d_lqi}
        cells = [(R, f) for R in self.radii_mm(self.main) for f in p.baseline_frequencies_hz]
        circles = [self.circle(self.main, R / 1000, f) for R, f in cells]
        jobs = [self.job(self.main, d, ref) for d in designs.values()]
        jobs += [self.job(self.main, d, c) for d in list(designs.values())[2:] for c, _ in circles]
        records = run_loops(jobs, desc="baselines")
        steady = {name: self.pointing_error(rec, ref, last)[0]
                  for name, rec in zip(designs, records)}
        self.metric("pregain_steady_state_improvement",
                    steady["LQR only"] / steady["Koopman-LQR + pregain"], "",
                    "steady pointing error of LQR only over Koopman-LQR with the pregain",
                    f"{p.pointing_targets} held targets: " + ", ".join(
                        f"{k} {1000 * v:.1f} mm" for k, v in steady.items()))
        rest = records[len(designs):]
        table = {}
        for i, name in enumerate(list(designs)[2:]):
            for (R, f), (c, mask), rec in zip(cells, circles, rest[i * len(cells):]):
                table[(name, R, f)] = 100 * self.rms(rec, c, mask) / (R / 1000)
        for R, f in cells:
            table[("Koopman-LQR + pregain", R, f)] = 100 * self.grid["dissertation"].get(
                (R, f), {"rms": np.nan})["rms"] / (R / 1000)
        fast = (max(self.radii_mm(self.main)), max(p.baseline_frequencies_hz))
        self.metric("lqi_rms_ratio", table[("LQI",) + fast] / table[("Koopman-LQR + pregain",)
                                                                      + fast], "",
                    f"LQI's RMS error over Koopman-LQR's at {fast[0]:g} mm, {fast[1]:g} Hz",
                    f"LQI integrates the tip's x-y error with weight {p.lqi_weight:g}")
        lines = ["| controller | " + " | ".join(f"{R:g} mm, {f:g} Hz" for R, f in cells)
                 + " | steady pointing error |", "|" + " --- |" * (len(cells) + 2)]
        for name in designs:
            if name == "improved":
                row = [100 * self.grid["improved"][(R, f)]["rms"] / (R / 1000)
                       if (R, f) in self.grid["improved"] else np.nan for R, f in cells]
            else:
                row = [table.get((name, R, f), np.nan) for R, f in cells]
            lines.append(f"| {name} | " + " | ".join(f"{v:.1f} %" for v in row)
                         + f" | {1000 * steady[name]:.1f} mm |")
        self.sections.append(("Baselines", "RMS tip error in % of the radius on the circles, "
                              "and the mean steady error over held targets. NaN: the run "
                              "diverged.\n\n" + "\n".join(lines)))

    def sweep(self):
        """Fig. 4.13B: closed-loop pointing error vs delays and training minutes."""
        p = self.p
        ref, last = self.pointing()
        base = p.dissertation
        combos = [(d, base.training_minutes) for d in p.sweep_delays]
        combos += [(base.delays, m) for m in p.sweep_minutes if m != base.training_minutes]
        designs, ok = [], []
        for d, m in combos:
            try:
                designs.append(self.design(self.main, dc.replace(base, delays=d,
                                                                training_minutes=m)))
                ok.append(True)
            except ValueError:
                designs.append(None)
                ok.append(False)
        records = run_loops([self.job(self.main, d, ref) for d in designs if d is not None],
                            desc="delays x minutes")
        it = iter(records)
        result = {}
        for (d, m), good in zip(combos, ok):
            result[(d, m)] = (self.pointing_error(next(it), ref, last) if good
                              else (np.nan, np.nan, False))
        delays = {d: result[(d, base.training_minutes)] for d in p.sweep_delays}
        minutes = {m: result[(base.delays, m)] for m in sorted(set(p.sweep_minutes)
                                                                | {base.training_minutes})
                   if (base.delays, m) in result}
        def text(values):
            return ", ".join(f"{k:g}: {1000 * v[0]:.1f} mm, jitter {1000 * v[1]:.1f} mm"
                             for k, v in values.items())

        if 0 in delays:
            self.metric("zero_delays_stable", bool(delays[0][2]), "",
                        "zero delays hold the arm at the targets",
                        f"steady error {1000 * delays[0][0]:.1f} mm, jitter "
                        f"{1000 * delays[0][1]:.1f} mm (held: under {p.hold_jitter_mm:g} mm)")
        errors = np.array([v[0] if v[2] else np.inf for v in delays.values()])
        needed = [d for d, e in zip(delays, errors) if np.isfinite(e) and e <= 1.1 * errors.min()]
        self.metric("delays_needed", int(needed[0]) if needed else None, "",
                    "fewest delays that hold the arm within 10 % of the best steady error",
                    "delays " + text(delays))
        merrors = np.array([v[0] if v[2] else np.inf for v in minutes.values()])
        mneeded = [m for m, e in zip(minutes, merrors)
                   if np.isfinite(e) and e <= 1.1 * merrors.min()]
        self.metric("training_minutes_needed", float(mneeded[0]) if mneeded else None, "min",
                    "fewest training minutes that hold the arm within 10 % of the best error",
                    "minutes " + text(minutes))
        self._sweep_figure(delays, minutes)

    def _sweep_figure(self, delays, minutes):
        base = self.p.dissertation
        fig, axes = new_figure(ncols=2, width=5.0, height=3.6)
        axes[0, 0].plot(list(delays), [1000 * v[0] for v in delays.values()], "o-")
        axes[0, 0].set_xlabel("delays")
        axes[0, 0].set_ylabel("mean steady pointing error (mm)")
        axes[0, 1].plot(list(minutes), [1000 * v[0] for v in minutes.values()], "o-")
        axes[0, 1].set_xlabel("training minutes")
        self.figures.append(save(fig, self.out_dir, "delays_minutes_closed_loop.png",
                                 "Fig. 4.13B analogue: closed-loop pointing error vs delays "
                                 f"({base.training_minutes:g} min) and training minutes "
                                 f"({base.delays} delays); missing points diverged"))

    def linearization(self):
        """LQR on a direct (finite-difference) linearization of the plant, full-state feedback."""
        arm = self.arms[self.main]
        lin = linearize_arm(arm, self.p.rate_hz)
        ctrl = LinearizedLqr(lin, q_tip=self.p.improved.q_tip, r=self.p.improved.r)
        results = []
        for radius in (0.12, 0.2):
            target = np.array([radius, 0.0, float(self.bowls[self.main](radius))])
            rec = ctrl.hold(arm, target, 2.0 if self.quick else 4.0)
            if rec.diverged:
                results.append((radius, False, np.nan))
                continue
            last = rec.tip[-int(self.p.rate_hz):]
            still = np.linalg.norm(np.diff(last, axis=0), axis=1).max() / self.dt < 0.05
            results.append((radius, bool(still), float(np.linalg.norm(last[-1] - target))))
        self.metric("linearization_lqr_stable", all(ok for _, ok, _ in results), "",
                    "LQR on a direct linearization holds static targets",
                    f"{lin.A.shape[0]} states (joint angles, rates, pressures) linearized at the "
                    f"straight pose, full-state feedback; closed-loop radius "
                    f"{ctrl.closed_loop_radius:.3f}; " + ", ".join(
                        f"{100 * r:g} cm target: {'held' if ok else 'not held'}, error "
                        f"{1000 * e:.0f} mm" for r, ok, e in results))

    def disturbance(self):
        """Fig. A.5: three tip impulses under a static reference; recovery and effort split."""
        p = self.p
        target = np.array([0.12, 0.0, float(self.bowls[self.main](0.12))])
        gap, width = p.disturbance_gap_s, p.disturbance_duration_s
        T = int(round((4 * gap) * p.rate_hz))
        ref = np.tile(target, (T, 1))
        force = np.zeros((T, 3))
        starts = [int(round(k * gap * p.rate_hz)) for k in (1, 2, 3)]
        directions = np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0]])
        span = max(1, int(round(width * p.rate_hz)))
        for s, direction in zip(starts, directions):
            force[s:s + span] = p.disturbance_force_n * direction
        (rec,) = run_loops([self.job(self.main, self.d_diss, ref, force)], workers=1,
                           desc="disturbance")
        if rec.diverged:
            self.metric("disturbance_recovery_s", None, "s", "recovery after tip impulses",
                        rec.error)
            return
        error = np.linalg.norm(rec.tip - ref, axis=1)
        tol = p.recovery_tolerance_mm / 1000
        recovery, dyn, stat = [], [], []
        for s in starts:
            end = s + span
            window = slice(end, min(T, end + int(round(gap * p.rate_hz)) - span))
            outside = np.nonzero(error[window] > tol)[0]
            recovery.append((outside[-1] + 1 if outside.size else 0) * self.dt)
            dyn.append(np.sqrt(np.mean(rec.u_dynamic[window] ** 2)))
            stat.append(np.sqrt(np.mean((rec.u_static[window] - rec.u_static[0]) ** 2)))
        self.metric("disturbance_recovery_s", float(np.mean(recovery)), "s",
                    f"time after each {p.disturbance_force_n:g} N, {width:g} s tip impulse until "
                    f"the tip stays within {p.recovery_tolerance_mm:g} mm",
                    "mean of three impulses; " + ", ".join(f"{r:.2f} s" for r in recovery))
        self.metric("disturbance_dynamic_share", float(np.mean(dyn)), "duty",
                    "RMS of the LQR input while recovering", "the pregain does not move: its "
                    f"RMS change is {np.mean(stat):.2g}")
        self._disturbance_figure(rec, error, starts)

    def _disturbance_figure(self, rec, error, starts):
        p = self.p
        T = len(error)
        fig, axes = new_figure(nrows=2, width=8.0, height=2.6)
        t = np.arange(T) * self.dt
        axes[0, 0].plot(t, 1000 * error)
        axes[0, 0].axhline(p.recovery_tolerance_mm, color="0.5", ls="--", lw=0.8)
        axes[0, 0].set_ylabel("tip error (mm)")
        for s in starts:
            axes[0, 0].axvline(s * self.dt, color="tab:red", lw=0.6)
        axes[1, 0].plot(t, rec.u_static[:, 0], color="goldenrod", label="static")
        axes[1, 0].plot(t, rec.u_dynamic[:, 0], color="tab:red", label="dynamic")
        axes[1, 0].set_ylabel("muscle 1 input")
        axes[1, 0].set_xlabel("time (s)")
        axes[1, 0].legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "disturbance.png",
                                 "Fig. A.5 analogue: three tip impulses (red lines) under a "
                                 "static reference; the effort split"))

    def moving_path(self, arm_name, seconds):
        """A smooth random path through the workspace with the set peak speed (a moved pole)."""
        return moving_path(self.bowls[arm_name], self.seed + 23, seconds,
                           self.p.moving_speed_mps, self.p.rate_hz)

    def moving(self):
        """Fig. 4.10: a pole tip moved through the workspace; time within contact."""
        p = self.p
        names = [self.main] + self.others
        designs = {self.main: self.d_diss, **self.d_others}
        jobs = [self.job(name, designs[name], self.moving_path(name, p.moving_duration_s))
                for name in names]
        records = run_loops(jobs, desc="moving target")
        for name, job, rec in zip(names, jobs, records):
            key = "moving_target_contact_fraction"
            if rec.diverged:
                self.metric(key, None, "", f"{name}: share of time within contact",
                            rec.error, arm=name)
                continue
            skip = int(p.rate_hz)
            error = np.linalg.norm(rec.tip[skip:] - job.reference[skip:], axis=1)
            speed = np.linalg.norm(np.diff(job.reference, axis=0), axis=1) / self.dt
            self.metric(key, float(np.mean(error < p.contact_radius_mm / 1000)), "",
                        f"{name}: share of time the tip is within {p.contact_radius_mm:g} mm of "
                        "the moving target", f"target peak speed {speed.max():.2f} m/s, mean "
                        f"{speed.mean():.2f} m/s; first second left out", arm=name)
        self._moving_figure(names, jobs, records)

    def _moving_figure(self, names, jobs, records):
        fig, axes = new_figure(ncols=len(names), width=4.5, height=4.5)
        for ax, name, job, rec in zip(axes[0], names, jobs, records):
            if rec.diverged:
                continue
            ax.plot(job.reference[:, 0], job.reference[:, 1], color="tab:blue", lw=0.8,
                    label="target")
            ax.plot(rec.tip[:, 0], rec.tip[:, 1], color="tab:red", lw=0.8, label="tip")
            ax.set_aspect("equal")
            ax.set_title(name)
            ax.legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "moving_target.png",
                                 "Fig. 4.10 analogue: tracking a target moved through the "
                                 f"workspace at up to {self.p.moving_speed_mps:g} m/s"))

    def other_arms(self):
        """Movie S5: every further arm (Robot 2) with only its parameter set changed."""
        p = self.p
        for name in self.others:
            start = time.perf_counter()
            self.d_others[name] = self.design(name, p.dissertation)
            build = time.perf_counter() - start
            cells = [(R, f) for R in self.radii_mm(name) for f in p.baseline_frequencies_hz]
            circles = [self.circle(name, R / 1000, f) for R, f in cells]
            records = run_loops([self.job(name, self.d_others[name], c) for c, _ in circles],
                                desc=f"{name} circles")
            pct = [100 * self.rms(rec, c, mask) / (R / 1000)
                   for (R, f), (c, mask), rec in zip(cells, circles, records)]
            cells_text = ", ".join(f"{R:g} mm/{f:g} Hz {v:.1f} %"
                                   for (R, f), v in zip(cells, pct))
            worst, diverged = _worst(pct)
            self.metric("circle_rms_pct_radius_max", worst, "%",
                        f"{name}: worst RMS circle error, % of the radius",
                        f"{len(cells)} circles at {p.baseline_frequencies_hz} Hz; the controller "
                        f"built in {build:.2f} s from its own "
                        f"{p.dissertation.training_minutes:g} minutes of steps; {cells_text}"
                        + diverged, arm=name)

    def recording(self):
        """Meshcat replay of the fastest circle and the closed-loop diagram."""
        from pydrake.geometry import Meshcat

        p = self.p
        meshcat = Meshcat()
        R, f = max(self.radii_mm(self.main)), max(p.circle_frequencies_hz)
        ref, _ = self.circle(self.main, R / 1000, f)
        arm = self.arms[self.main]
        sim = ArmLoop(arm, self.markers[self.main], self.d_diss, self.seed, meshcat=meshcat)
        SetArmCamera(meshcat, arm)
        DrawPath(meshcat, "reference", ref)
        visualizer = sim.visualizer
        visualizer.StartRecording()
        record = sim.run(ref[: int(round(4 * p.rate_hz))])
        visualizer.StopRecording()
        visualizer.PublishRecording()
        DrawPath(meshcat, "tip", record.tip, rgba=(0.9, 0.2, 0.1, 1.0), line_width=2.0)
        (self.out_dir / "fastest_circle.html").write_text(meshcat.StaticHtml())
        svg = write_diagram(sim.diagram, self.out_dir)
        self.sections.append(("Replay and diagram", (
            f"- Meshcat replay of Robot 1 on the {R:g} mm, {f:g} Hz circle (first 4 s; the "
            "reference circle in blue, the tip's path in red): "
            "[fastest_circle.html](fastest_circle.html).\n"
            f"- Closed-loop Drake diagram: {svg}; Graphviz source [diagram.dot](diagram.dot).")))
