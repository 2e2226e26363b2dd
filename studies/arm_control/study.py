"""Study ``arm-control``: Koopman-LQR with the static pregain on the simulated arms (Sec. 4.3)."""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from controllers.arm_tasks import (
    LoopRun,
    circle,
    contact_fraction,
    design_arm_controller,
    fewest_within,
    impulse_recovery,
    impulse_train,
    moving_path,
    path_speed,
    pointing,
    pointing_error,
    replay_tracking,
    rises_with,
    run_circle_grids,
    run_loops,
    run_pointing_sweep,
    settled_reach,
    workspace_holds,
    workspace_tour,
    worst_case,
    yz_rms_mm,
)
from controllers.arm_tasks.evaluation import (
    model_plant_tips,
    prediction_error_mm,
    steady_move_angle_deg,
)
from controllers.arm_tasks.references import TipMarkerMap, static_poses, tip_bowl
from controllers.linearized_lqr import LinearizedLqr, hold_targets, linearize_arm
from plants.arm.data import EpisodeJob, episodes
from plants.arm.params import ARM_PARAMS_FILE, default_markers, load_arm
from studies.arm_control.figures import (
    circle_grid_figure,
    circles_figure,
    disturbance_figure,
    moving_figure,
    sweep_figure,
    workspace_figure,
    yz_figure,
)
from studies.arm_control.params import Params, validate
from studies.arm_control.text import differences
from studies.framework import Study, register
from studies.plotting import write_diagram

NAME = "arm-control"


def diverged_note(diverged: int, runs: int) -> str:
    """The note's tail when a worst case has no value because runs diverged."""
    return f"; {diverged} of {runs} runs diverged: no worst case" if diverged else ""


# Circle radii (and the pointing targets' outer radius) as fractions of an arm's reach,
# when the parameters give none; Robot 1's printed radii are about these of its reach.
REACH_FRACTIONS = (0.45, 0.8, 1.0)
POINTING_FRACTIONS = (0.2, 0.9)


def metric_prefix(arm_name: str) -> str:
    """Robot 1's metric keys are unprefixed, Robot 2's start ``r2_``, any other arm's its name."""
    return {"robot1": "", "robot2": "r2_"}.get(arm_name, f"{arm_name}_")


def episode_count(p: Params, arm_name: str) -> int:
    return p.training_episodes.get(arm_name, 1)


def training_options(p: Params, arm_name: str) -> dict:
    """The arm's step-episode options: ``training`` with the arm's ``training_levels``."""
    levels = p.training_levels.get(arm_name, p.training.levels)
    return dc.replace(p.training, levels=levels).options(p.rate_hz)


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
        """``--quick``: every path on a minute or so of data (Robot 2's steps take ~5 s to
        settle, so 1.3 minutes give it the ten settled poses its reference map needs)."""
        t = dc.replace(params.training, steps=8, hold_s=10.0, settle_s=0.5)
        return dc.replace(
            params, training=t, training_episodes={params.arms[0]: 2},
            dissertation=dc.replace(params.dissertation, training_minutes=1.3),
            improved=dc.replace(params.improved, training_minutes=1.3),
            arm_controllers={name: dc.replace(c, training_minutes=1.3)
                             for name, c in params.arm_controllers.items()},
            circle_radii_mm=[180], circle_frequencies_hz=[0.5, 1.1], circle_min_s=2.0,
            circle_hold_s=1.0, baseline_frequencies_hz=[1.1], pointing_targets=2,
            pointing_hold_s=2.0, sweep_delays=[0, 2], sweep_minutes=[0.4, 0.8],
            disturbance_gap_s=1.5, moving_duration_s=3.0, workspace_targets=4,
            workspace_hold_s=2.0, workspace_ramp_s=0.5,
            workspace_beyond_duty={k: v[-1:] for k, v in params.workspace_beyond_duty.items()},
            first_attempt_frequencies_hz=[0.5, 1.1])

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        p = self.p
        arms_file = params.arms_file or ARM_PARAMS_FILE
        self.main, self.others = p.arms[0], p.arms[1:]
        self.arms = {name: load_arm(name, arms_file) for name in p.arms}
        self.markers = {name: p.markers.get(name) or default_markers(self.arms[name], p.rate_hz)
                        for name in p.arms}
        self.dt = 1.0 / p.rate_hz
        jobs = {name: [EpisodeJob(self.arms[name], self.markers[name], "steps", s,
                                  training_options(p, name))
                       for s in training_seeds(seed, i, episode_count(p, name))]
                for i, name in enumerate(p.arms)}
        records = iter(episodes([j for group in jobs.values() for j in group],
                                desc=f"{NAME} training data"))
        self.records = {name: [next(records) for _ in group] for name, group in jobs.items()}
        # An arm whose tip marker is off its axis (Robot 2's LEDs on the muscles): its
        # controller is handed the marker's position for each tip reference, and its
        # references lie on the surface of its true tips.
        self.tip_maps = {name: TipMarkerMap.fit(self.records[name], p.tip_map_degree[name])
                         for name in p.arms if name in p.tip_map_degree}
        self.bowls = {name: tip_bowl(self.records[name], self.arms[name].length)
                      for name in self.tip_maps}
        self.d_others = {}
        self.d_first = {}
        self.rng = np.random.default_rng(seed)

    def parts(self):
        others = [self.other_arms] if self.others else []
        return [self.designs, self.circles, self.baselines, self.linearization, self.sweep,
                self.disturbance, *others, self.moving, self.workspace, self.recording]

    def differences(self) -> str:
        # The prose quotes the radii the circles ran on (null radii: the reach's fractions).
        used = dc.replace(self.p, circle_radii_mm=self.radii_mm(self.main))
        return differences({k: m.value for k, m in self.metrics.items()}, used)

    def metric(self, key, value, unit="", label="", note="", *, arm=None):
        """Records ``key`` under the arm's prefix (default: the first arm's)."""
        super().metric(metric_prefix(arm or self.main) + key, value, unit, label, note)

    def radii_mm(self, arm_name) -> list[float]:
        """The circle radii: the parameters', else fractions of the arm's own reach."""
        if self.p.circle_radii_mm is not None:
            return list(self.p.circle_radii_mm)
        reach = settled_reach(self.records[arm_name])
        return [round(1000 * f * reach) for f in REACH_FRACTIONS]

    # Helpers ----------------------------------------------------------
    def design(self, arm_name, lqr_params):
        """A design from the arm's training records; its bowl places the arm's references."""
        design = design_arm_controller(self.arms[arm_name], self.records[arm_name], lqr_params,
                                       self.p.rate_hz)
        self.bowls.setdefault(arm_name, design.bowl)
        return design

    def job(self, arm_name, design, reference, force=None, label=""):
        """A loop run; an arm with a tip map hands its controller the marker's reference."""
        return LoopRun(self.arms[arm_name], self.markers[arm_name], design, reference, force,
                       int(self.rng.integers(2**31)), label, self.tip_maps.get(arm_name))

    def circle_grids(self, arm_name, designs, frequencies, desc):
        """Every design of ``designs`` on the arm's radii at ``frequencies``."""
        p = self.p
        cells = [(R, f) for R in self.radii_mm(arm_name) for f in frequencies]
        return run_circle_grids(self.arms[arm_name], self.markers[arm_name], designs,
                                self.bowls[arm_name], cells, p.rate_hz, p.circle_hold_s,
                                p.circle_min_s, self.rng, desc, self.tip_maps.get(arm_name))

    def pointing(self, arm_name=None):
        """Static targets across the workspace, each held; the reference for steady errors."""
        p = self.p
        arm_name = arm_name or self.main
        radii = (np.asarray(p.pointing_radii_mm) / 1000 if p.pointing_radii_mm is not None
                 else settled_reach(self.records[arm_name]) * np.asarray(POINTING_FRACTIONS))
        return pointing(self.bowls[arm_name], self.seed + 11, p.pointing_targets,
                        p.pointing_hold_s, p.rate_hz, tuple(radii))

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
        self.grid = self.circle_grids(
            self.main, {"dissertation": self.d_diss, "improved": self.d_best},
            p.circle_frequencies_hz, "circle grid")
        table = self.grid["dissertation"]
        worst, diverged = worst_case(table.pct_radius().values())
        self.metric("circle_rms_pct_radius_max", worst, "%",
                    "worst RMS tip error over the circle grid, % of the radius",
                    "the dissertation's controller: tiled z_ref, Q on every lifted entry"
                    + diverged_note(diverged, len(table.runs)))
        self.metric("circle_rms_mm", table.rms_mm(), "mm",
                    "RMS 3-D tip error per radius and frequency", "dissertation's controller")
        worst, diverged = self.grid["improved"].worst_pct_radius()
        self.metric("improved_circle_rms_pct_radius_max", worst,
                    "%", "worst RMS error, % of the radius, with the reference history and Q on "
                    "the tip",
                    "beyond the dissertation: z_ref holds the reference's own recent history"
                    + diverged_note(diverged, len(self.grid["improved"].runs)))
        motion = table.peak_motion(self.dt)
        if motion is not None:
            arm = self.arms[self.main]
            self.metric("peak_tip_speed_mps", motion.peak_speed_mps, "m/s",
                        "peak tip speed, fastest and largest circle", "true tip velocity")
            self.metric("peak_tip_accel_mps2", motion.peak_accel_mps2, "m/s^2",
                        "peak tip acceleration, same circle",
                        "difference of the tip velocity at 60 Hz")
            self.metric("speed_to_length_per_s", float(motion.peak_speed_mps / arm.length),
                        "1/s", "peak tip speed over the arm length", f"L = {arm.length:g} m")
        worst, diverged = table.worst_tip_angle_deg()
        self.metric("max_curvature_closed_loop_deg", worst, "deg",
                    "largest tip angle over the grid", "from the last two markers"
                    + diverged_note(diverged, len(table.runs)))
        shares = table.lqr_share()
        self.metric("lqr_share_rises_with_frequency",
                    rises_with(p.circle_frequencies_hz, shares), "",
                    "the dynamic (LQR) input grows with the circle frequency",
                    "RMS of -K (z - z_ref) per frequency: " + ", ".join(
                        f"{f:g} Hz {s:.4f}" for f, s in zip(p.circle_frequencies_hz, shares)))
        yz = {cell: yz_rms_mm(run) for cell, run in table.runs.items()}
        worst, diverged = worst_case([max(pair) for pair in yz.values()])
        self.metric("circle_yz_rms_mm_max", worst, "mm",
                    "worst RMS error of the tip's y or z alone over the circle grid (Fig. A.3)",
                    "the dissertation's controller; largest: " + ", ".join(
                        f"{R:g} mm/{f:g} Hz y {y:.1f}, z {z:.1f} mm"
                        for (R, f), (y, z) in sorted(yz.items(), key=lambda kv: -max(kv[1]))[:3])
                    + diverged_note(diverged, len(table.runs)))
        self.figures.append(circles_figure(self.out_dir, table, self.dt,
                                           float(np.mean(self.arms[self.main].duty_range))))
        self.figures.append(yz_figure(self.out_dir, table, self.dt))
        self.figures.append(circle_grid_figure(self.out_dir, self.grid))

    def baselines(self):
        p = self.p
        ref, last = self.pointing()
        designs = {"Koopman-LQR + pregain": self.d_diss, "improved": self.d_best,
                   "pregain only": self.d_pregain, "LQR only": self.d_lqr, "LQI": self.d_lqi}
        records = run_loops([self.job(self.main, d, ref) for d in designs.values()],
                            desc="baselines pointing")
        steady = {name: pointing_error(rec, ref, last, p.pointing_targets,
                                       p.hold_jitter_mm / 1000).steady_m
                  for name, rec in zip(designs, records)}
        self.metric("pregain_steady_state_improvement",
                    steady["LQR only"] / steady["Koopman-LQR + pregain"], "",
                    "steady pointing error of LQR only over Koopman-LQR with the pregain",
                    f"{p.pointing_targets} held targets: " + ", ".join(
                        f"{k} {1000 * v:.1f} mm" for k, v in steady.items()))
        grids = self.circle_grids(self.main, dict(list(designs.items())[2:]),
                                  p.baseline_frequencies_hz, "baselines circles")
        grids["Koopman-LQR + pregain"] = self.grid["dissertation"]
        grids["improved"] = self.grid["improved"]
        cells = [(R, f) for R in self.radii_mm(self.main) for f in p.baseline_frequencies_hz]
        table = {name: [grids[name].pct_radius().get(cell, np.nan) for cell in cells]
                 for name in designs}
        fast = cells.index((max(self.radii_mm(self.main)), max(p.baseline_frequencies_hz)))
        self.metric("lqi_rms_ratio", table["LQI"][fast] / table["Koopman-LQR + pregain"][fast],
                    "", f"LQI's RMS error over Koopman-LQR's at {cells[fast][0]:g} mm, "
                    f"{cells[fast][1]:g} Hz",
                    f"LQI integrates the tip's x-y error with weight {p.lqi_weight:g}")
        lines = ["| controller | " + " | ".join(f"{R:g} mm, {f:g} Hz" for R, f in cells)
                 + " | steady pointing error |", "|" + " --- |" * (len(cells) + 2)]
        lines += [f"| {name} | " + " | ".join(f"{v:.1f} %" for v in row)
                  + f" | {1000 * steady[name]:.1f} mm |" for name, row in table.items()]
        self.sections.append(("Baselines", "RMS tip error in % of the radius on the circles, "
                              "and the mean steady error over held targets. NaN: the run "
                              "diverged.\n\n" + "\n".join(lines)))

    def sweep(self):
        """Fig. 4.13B: closed-loop pointing error vs delays and training minutes."""
        p = self.p
        ref, last = self.pointing()
        base = p.dissertation
        sweep = run_pointing_sweep(self.arms[self.main], self.markers[self.main],
                                   self.records[self.main], base, p.sweep_delays,
                                   p.sweep_minutes, ref, last, p.pointing_targets,
                                   p.hold_jitter_mm / 1000, p.rate_hz, self.rng)
        delays, minutes = sweep.delays, sweep.minutes

        def text(values):
            return ", ".join(f"{k:g}: {1000 * v.steady_m:.1f} mm, jitter "
                             f"{1000 * v.jitter_m:.1f} mm" for k, v in values.items())

        if 0 in delays:
            self.metric("zero_delays_stable", delays[0].held, "",
                        "zero delays hold the arm at the targets",
                        f"steady error {1000 * delays[0].steady_m:.1f} mm, jitter "
                        f"{1000 * delays[0].jitter_m:.1f} mm (held: under "
                        f"{p.hold_jitter_mm:g} mm)")
        needed = fewest_within(delays)
        self.metric("delays_needed", None if needed is None else int(needed), "",
                    "fewest delays that hold the arm within 10 % of the best steady error",
                    "delays " + text(delays))
        needed = fewest_within(minutes)
        self.metric("training_minutes_needed", None if needed is None else float(needed), "min",
                    "fewest training minutes that hold the arm within 10 % of the best error",
                    "minutes " + text(minutes))
        self.figures.append(sweep_figure(self.out_dir, delays, minutes, base.training_minutes,
                                         base.delays))

    def linearization(self):
        """LQR on a direct (finite-difference) linearization of the plant, full-state feedback.

        The hold is as long in ``--quick`` as in a full run: a shorter one would judge a
        slowly settling arm "not held" (the verdict must not depend on the mode).
        """
        p = self.p
        arm = self.arms[self.main]
        lin = linearize_arm(arm, p.rate_hz)
        ctrl = LinearizedLqr(lin, q_tip=p.improved.q_tip, r=p.improved.r)
        targets = [np.array([r, 0.0, float(self.bowls[self.main](r))]) for r in (0.12, 0.2)]
        holds = hold_targets(ctrl, arm, targets, p.linearization_hold_s)
        self.metric("linearization_lqr_stable", all(h.held for h in holds), "",
                    "LQR on a direct linearization holds static targets",
                    f"{lin.A.shape[0]} states (joint angles, rates, pressures) linearized at the "
                    f"straight pose, full-state feedback; closed-loop radius "
                    f"{ctrl.closed_loop_radius:.3f}; " + ", ".join(
                        f"{100 * h.target[0]:g} cm target: {'held' if h.held else 'not held'}, "
                        f"error {1000 * h.error_m:.0f} mm" for h in holds))

    def disturbance(self):
        """Fig. A.5: three tip impulses under a static reference; recovery and effort split."""
        p = self.p
        target = np.array([0.12, 0.0, float(self.bowls[self.main](0.12))])
        train = impulse_train(p.rate_hz, p.disturbance_gap_s, p.disturbance_duration_s,
                              p.disturbance_force_n)
        ref = np.tile(target, (len(train.force), 1))
        (rec,) = run_loops([self.job(self.main, self.d_diss, ref, train.force)], workers=1,
                           desc="disturbance")
        if rec.diverged:
            self.metric("disturbance_recovery_s", None, "s", "recovery after tip impulses",
                        rec.error)
            return
        result = impulse_recovery(rec, ref, train, p.recovery_tolerance_mm / 1000, self.dt)
        self.metric("disturbance_recovery_s", float(np.mean(result.recovery_s)), "s",
                    f"time after each {p.disturbance_force_n:g} N, "
                    f"{p.disturbance_duration_s:g} s tip impulse until the tip stays within "
                    f"{p.recovery_tolerance_mm:g} mm",
                    "mean of three impulses; " + ", ".join(f"{r:.2f} s"
                                                            for r in result.recovery_s))
        self.metric("disturbance_dynamic_share", float(np.mean(result.dynamic_rms)), "duty",
                    "RMS of the LQR input while recovering", "the pregain does not move: its "
                    f"RMS change is {np.mean(result.static_rms_change):.2g}")
        self.figures.append(disturbance_figure(self.out_dir, rec, result, train.starts, self.dt,
                                               p.recovery_tolerance_mm))

    def moving(self):
        """Fig. 4.10: a pole tip moved through the workspace; time within contact."""
        p = self.p
        names = [self.main] + self.others
        designs = {self.main: self.d_diss, **self.d_others}
        paths = [moving_path(self.bowls[name], self.seed + 23, p.moving_duration_s,
                             p.moving_speed_mps, p.rate_hz) for name in names]
        records = run_loops([self.job(name, designs[name], path)
                             for name, path in zip(names, paths)], desc="moving target")
        key = "moving_target_contact_fraction"
        for name, path, rec in zip(names, paths, records):
            if rec.diverged:
                self.metric(key, None, "", f"{name}: share of time within contact",
                            rec.error, arm=name)
                continue
            speed = path_speed(path, self.dt)
            self.metric(key, contact_fraction(rec, path, p.contact_radius_mm / 1000,
                                              int(p.rate_hz)), "",
                        f"{name}: share of time the tip is within {p.contact_radius_mm:g} mm of "
                        "the moving target", f"target peak speed {speed.max():.2f} m/s, mean "
                        f"{speed.mean():.2f} m/s; first second left out", arm=name)
        self.figures.append(moving_figure(self.out_dir, names, paths, records,
                                          p.moving_speed_mps))

    def other_arms(self):
        """Movie S5: every further arm (Robot 2) with its own controller on the full circle
        grid; and its first attempt, the dissertation's controller handed the tip reference
        as it is, on the baseline frequencies, with the same law run on its own model."""
        p = self.p
        for name in self.others:
            lqr = p.arm_controllers.get(name, p.dissertation)
            start = time.perf_counter()
            self.d_others[name] = self.design(name, lqr)
            build = time.perf_counter() - start
            designs = {name: self.d_others[name]}
            if lqr != p.dissertation or name in self.tip_maps:
                self.d_first[name] = self.design(name, p.dissertation)
            grid = self.circle_grids(name, designs, p.circle_frequencies_hz,
                                     f"{name} circles")[name]
            tip_map = self.tip_maps.get(name)
            cells_text = ", ".join(f"{R:g} mm/{f:g} Hz {v:.1f} %"
                                   for (R, f), v in grid.pct_radius().items())
            worst, diverged = grid.worst_pct_radius()
            self.metric("circle_rms_pct_radius_max", worst, "%",
                        f"{name}: worst RMS circle error, % of the radius",
                        f"{len(grid.runs)} circles at {p.circle_frequencies_hz} Hz; delays "
                        f"{lqr.delays}, reference {lqr.reference}, q_other {lqr.q_other:g}, "
                        f"r {lqr.r:g}"
                        + ("" if tip_map is None else ", tip reference mapped to the tip marker")
                        + f"; built in {build:.2f} s from {lqr.training_minutes:g} minutes of "
                        f"steps; {cells_text}" + diverged_note(diverged, len(grid.runs)),
                        arm=name)
            slowest = min(p.circle_frequencies_hz)
            slow, diverged = worst_case(v for (_, f), v in grid.pct_radius().items()
                                        if f == slowest)
            self.metric("circle_rms_pct_radius_slowest", slow, "%",
                        f"{name}: worst RMS circle error at the slowest frequency, % of the radius",
                        f"{slowest:g} Hz, every radius"
                        + diverged_note(diverged, len(grid.radii_mm)), arm=name)
            if tip_map is not None:
                self.metric("tip_marker_offset_mm", 1000 * tip_map.offset_m, "mm",
                            f"{name}: RMS distance of the controller's tip marker from the tip",
                            "settled training samples; the tip map's fit: "
                            f"{1000 * tip_map.residual_m:.1f} mm RMS", arm=name)
            if name in self.d_first:
                self.first_attempt(name)

    def first_attempt(self, name):
        """The dissertation's controller on the arm, the tip reference as it is: its circle
        errors on the plant and on its own model, and its model's prediction error."""
        p = self.p
        design = self.d_first[name]
        # Its own noise seeds: the runs after it keep theirs.
        cells = [(p.first_attempt_radius_mm, f) for f in p.first_attempt_frequencies_hz]
        grid = run_circle_grids(self.arms[name], self.markers[name], {name: design},
                                self.bowls[name], cells, p.rate_hz, p.circle_hold_s,
                                p.circle_min_s, np.random.default_rng([self.seed, 31]),
                                f"{name} first attempt")[name]
        worst, diverged = grid.worst_pct_radius()
        self.metric("first_attempt_circle_rms_pct_radius_max", worst, "%",
                    f"{name}: worst RMS circle error of the first attempt, % of the radius",
                    f"the dissertation's controller, the tip reference handed to the tip "
                    f"marker as it is; {len(grid.runs)} circles: "
                    + ", ".join(f"{R:g} mm/{f:g} Hz {v:.1f} %"
                                for (R, f), v in grid.pct_radius().items())
                    + diverged_note(diverged, len(grid.runs)), arm=name)
        believed, horizon = {}, int(round(p.prediction_horizon_s * p.rate_hz))
        predicted = {}
        for (R, f), run in grid.runs.items():
            if run.record.diverged:
                continue
            tips = model_plant_tips(design, run.reference, run.record.markers[0])
            e = np.linalg.norm(tips[run.mask] - run.reference[run.mask], axis=1)
            believed[(R, f)] = float(100 * np.sqrt(np.mean(e**2)) / (R / 1000))
            predicted[(R, f)] = prediction_error_mm(design.model, run.record, horizon)
        if not believed:
            return
        fast, slow = max(p.first_attempt_frequencies_hz), min(p.first_attempt_frequencies_hz)

        def worst_at(values, f):
            at = [v for (_, g), v in values.items() if g == f and np.isfinite(v)]
            return max(at) if at else None

        self.metric("model_plant_circle_rms_pct_radius_max", max(believed.values()), "%",
                    f"{name}: the first attempt's worst circle error with its Koopman model as "
                    "the plant, % of the radius",
                    "what the controller believes it achieves on the same circles: "
                    + ", ".join(f"{R:g} mm/{f:g} Hz {v:.1f} %" for (R, f), v in believed.items()),
                    arm=name)
        self.metric("model_plant_circle_rms_pct_radius_slowest", worst_at(believed, slow), "%",
                    f"{name}: the same on its own model at {slow:g} Hz", "", arm=name)
        self.metric("first_attempt_circle_rms_pct_radius_slowest",
                    worst_at(grid.pct_radius(), slow), "%",
                    f"{name}: the first attempt's circle error at {slow:g} Hz", "on the plant",
                    arm=name)
        for key, f in (("slowest", slow), ("fastest", fast)):
            self.metric(f"prediction_error_mm_{key}", worst_at(predicted, f), "mm",
                        f"{name}: the model's {p.prediction_horizon_s:g} s ahead tip-marker "
                        f"error along the first attempt's {f:g} Hz circles",
                        f"{horizon} steps from each measured lift under the run's own commands",
                        arm=name)

    def workspace(self):
        """Movies S1 and S5: held targets from low to high deflection; the largest reached."""
        p = self.p
        names = [self.main] + self.others
        designs = {self.main: self.d_diss, **self.d_others}
        # Poses beyond the training's most bent settled one: the arm's rest under chosen
        # commands, asked of the same controller as every other target.
        beyond = {name: static_poses(self.arms[name], self.markers[name], duties,
                                     p.workspace_beyond_settle_s, p.rate_hz, self.seed)
                  for name, duties in p.workspace_beyond_duty.items() if name in names}
        tours = {name: workspace_tour(self.records[name], p.workspace_targets,
                                      p.workspace_hold_s, p.workspace_ramp_s, p.rate_hz,
                                      beyond[name][:2] if name in beyond else None)
                 for name in names}
        records = run_loops([self.job(name, designs[name], tours[name][0]) for name in names],
                            desc="workspace tour")
        tolerance = p.workspace_tolerance_mm / 1000
        holds = {}
        for name, rec in zip(names, records):
            ref, last, angles = tours[name]
            holds[name] = h = workspace_holds(rec, ref, last, angles)
            key = ("r1_" if name == "robot1" else metric_prefix(name)) \
                + "closed_loop_deflection_deg_max"
            if rec.diverged:
                super().metric(key, None, "deg", f"{name}: largest held tip angle", rec.error)
                continue
            extra = len(angles) - p.workspace_targets
            super().metric(
                key, h.max_deflection_deg(tolerance), "deg",
                f"{name}: largest tip angle held at a workspace target reached within "
                f"{p.workspace_tolerance_mm:g} mm",
                f"{len(angles)} targets from {angles.min():.0f} to {angles.max():.0f} deg "
                "(settled training poses"
                + (f", then {extra} rest pose(s) under held commands beyond them" if extra else "")
                + "); held angle / error: " + ", ".join(
                    f"{a:.0f} deg {1000 * e:.0f} mm" for a, e in zip(h.angle_deg, h.error_m)))
            if extra:
                self.metric("beyond_training_error_mm_min",
                            float(1000 * h.error_m[-extra:].min()), "mm",
                            f"{name}: smallest tip error at a target beyond the most bent "
                            "settled training pose", f"{extra} rest pose(s) under held commands, "
                            + ", ".join(f"{a:.0f} deg" for a in angles[-extra:])
                            + f"; the most bent settled target: {angles[-extra - 1]:.0f} deg",
                            arm=name)
            self.metric("workspace_hold_error_mm_median",
                        float(1000 * np.median(h.error_m[:p.workspace_targets])), "mm",
                        f"{name}: median tip error at the workspace tour's settled-pose targets",
                        f"mean distance over each hold's last second, {p.workspace_targets} "
                        "targets", arm=name)
        self.figures.append(workspace_figure(self.out_dir, holds, p.workspace_tolerance_mm))
        for name, pairs in p.gain_check_duty.items():
            if name in names:
                self.gain_check(name, designs[name], pairs)

    def gain_check(self, name, design, pairs):
        """Where the controller's model and pregain stop matching the plant: near straight, bent.

        For each pair of held commands, the plant's rest poses give (a) the angle between
        the model's and the plant's steady tip-marker move, and (b) how far the pregain's
        steady input for the second rest tip (the controller asked for that tip) is from
        the command that holds the plant there.
        """
        p = self.p
        tip, tip_map = design.reference_map.tip, self.tip_maps.get(name)
        delays = design.model.observables.delays
        low, high = design.params.duty_range
        for kind in ("mild", "bent"):
            duties = np.asarray(pairs[kind], dtype=float)
            tips, angles, rests = static_poses(self.arms[name], self.markers[name], duties,
                                               p.workspace_beyond_settle_s, p.rate_hz,
                                               self.seed)
            angle = steady_move_angle_deg(design.model, tip, duties[0], duties[1],
                                          rests[0][tip], rests[1][tip])
            where = "near straight" if kind == "mild" else "strongly bent"
            poses = (f"command {duties[0].tolist()} -> {duties[1].tolist()}, rest tip angles "
                     f"{angles[0]:.0f} -> {angles[1]:.0f} deg")
            self.metric(f"model_move_angle_deg_{kind}", angle, "deg",
                        f"{name}: angle between the model's and the plant's steady tip-marker "
                        f"move, {where}", f"{poses}; the model's move is C (I - A)^-1 B times "
                        "the command change", arm=name)
            target = tips[1] if tip_map is None else tip_map(tips[1])
            steady = np.clip(design.G @ np.tile(design.reference_map(target), delays + 1),
                             low, high)
            rest_tip, rest_angle, _ = static_poses(self.arms[name], self.markers[name],
                                                   steady[None], p.workspace_beyond_settle_s,
                                                   p.rate_hz, self.seed)
            self.metric(f"pregain_rest_error_mm_{kind}",
                        float(1000 * np.linalg.norm(rest_tip[0] - tips[1])), "mm",
                        f"{name}: where the pregain's steady input alone rests the tip, from "
                        f"the rest tip it was asked for, {where}",
                        f"{poses}; asked for the second, the pregain gives "
                        f"{np.round(steady, 2).tolist()}, which rests the tip at "
                        f"{rest_angle[0]:.0f} deg", arm=name)

    def recording(self):
        """Meshcat replay of the fastest circle and the closed-loop diagram."""
        from pydrake.geometry import Meshcat

        p = self.p
        meshcat = Meshcat()
        R, f = max(self.radii_mm(self.main)), max(p.circle_frequencies_hz)
        ref, _ = circle(self.bowls[self.main], R / 1000, f, p.rate_hz, p.circle_hold_s,
                        p.circle_min_s)
        _, loop = replay_tracking(meshcat, self.arms[self.main], self.markers[self.main],
                                  self.d_diss, ref, self.seed, int(round(4 * p.rate_hz)))
        (self.out_dir / "fastest_circle.html").write_text(meshcat.StaticHtml())
        svg = write_diagram(loop.diagram, self.out_dir)
        self.sections.append(("Replay and diagram", (
            f"- Meshcat replay of Robot 1 on the {R:g} mm, {f:g} Hz circle (first 4 s; the "
            "reference circle in blue, the tip's path in red): "
            "[fastest_circle.html](fastest_circle.html).\n"
            f"- Closed-loop Drake diagram: {svg}; Graphviz source [diagram.dot](diagram.dot).")))
