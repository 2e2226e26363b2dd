"""Study ``catch-throw``: catching a swinging ball and throwing it into two bins (Sec. 4.3.3)."""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from controllers.arm_tasks import (
    CatchSettings,
    CatchTrial,
    ThrowSettings,
    ThrowTrial,
    design_arm_controller,
    execute_throw,
    run_catch,
    run_throw,
)
from plants.arm.data import training_episodes
from plants.arm.station import DrawPath, DrawPoint, SetArmCamera
from plants.common.parallel import process_map
from studies.catch_throw.params import Params, validate
from studies.catch_throw.text import differences
from studies.framework import Study, register
from studies.plotting import new_figure, save

NAME = "catch-throw"


@register(NAME)
class _Run(Study):
    TITLE = "Catching a swinging ball and throwing it into bins with Koopman models (Ch. 4)"
    Params = Params
    PARTS = ("catches", "throws", "recordings")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: two catches, one throw, shorter plans, a minute of training."""
        scenario = dc.replace(
            params.scenario,
            training=dc.replace(params.scenario.training, steps=16, hold_s=3.0, settle_s=0.5),
            controller=dc.replace(params.scenario.controller, training_minutes=0.8))
        return dc.replace(params, catch_trials=2, throw_trials=1, catch_s=2.5, max_corrections=2,
                          horizon_steps=24, scenario=scenario)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        scenario = self.p.scenario
        start = time.perf_counter()
        self.arm, self.markers = scenario.load_arm(), scenario.markers
        records = training_episodes(self.arm, self.markers, scenario.training,
                                    scenario.training_seeds, scenario.rate_hz)
        self.design = design_arm_controller(self.arm, records, scenario.controller,
                                            scenario.rate_hz)
        self.bowl = self.design.bowl
        self.setup_s = time.perf_counter() - start
        self.rng = np.random.default_rng(seed)
        p = self.p
        self.catch_settings = CatchSettings(p.ball, p.visible_radius_m, p.ball_noise_mm,
                                            p.reach_radius_m, p.reach_tolerance_m, p.lead_s,
                                            p.catch_s)
        self.throw_settings = ThrowSettings(p.ball, p.bin_height_m, p.bin_radius_m,
                                            p.horizon_steps, p.max_corrections)


    def differences(self) -> str:
        return differences({k: m.value for k, m in self.metrics.items()}, self.p)

    def swing(self, direction: int):
        """Pivot, start position and velocity of a randomized swing (direction 1: along y,
        2: along x), whose lowest point lies on the reachable surface at catch_radius_m."""
        p = self.p
        length = p.ball.string_length_cm * 1e-2
        lowest = np.array([p.catch_radius_m, 0.0, self.bowl(p.catch_radius_m)])
        pivot = lowest + [0.0, 0.0, length]
        pivot[:2] += p.pivot_noise_mm * 1e-3 * self.rng.standard_normal(2)
        amplitude = np.radians(self.rng.uniform(*p.swing_deg))
        phase = self.rng.uniform(0, 2 * np.pi)
        omega = np.sqrt(9.81 / length)
        angle, rate = amplitude * np.cos(phase), -amplitude * omega * np.sin(phase)
        axis = np.array([0.0, 1.0, 0.0]) if direction == 1 else np.array([1.0, 0.0, 0.0])
        down = np.array([0.0, 0.0, -1.0])
        start = pivot + length * (np.cos(angle) * down + np.sin(angle) * axis)
        velocity = length * rate * (-np.sin(angle) * down + np.cos(angle) * axis)
        return pivot, start, velocity

    def catches(self):
        p = self.p
        jobs = []
        for direction in (1, 2):
            for i in range(p.catch_trials):
                pivot, start, velocity = self.swing(direction)
                jobs.append(CatchTrial(self.arm, self.markers, self.design,
                                       self.catch_settings, pivot, start, velocity,
                                       int(self.rng.integers(2**31)), f"dir{direction}[{i}]"))
        results = process_map(run_catch, jobs, "catches", "trial")
        self.catch_results = results
        for direction in (1, 2):
            rows = [r for r in results if r.label.startswith(f"dir{direction}")]
            rate = np.mean([r.success for r in rows])
            times = [r.capture_time for r in rows if r.success]
            speeds = [r.tip_speed for r in rows if r.success]
            failures = sorted({r.reason for r in rows if not r.success})
            self.metric(f"catch_success_rate_dir{direction}", float(rate), "",
                        f"catches, swing along {'y' if direction == 1 else 'x'}",
                        f"{len(rows)} randomized swings ({p.swing_deg[0]:g}-{p.swing_deg[1]:g} "
                        f"deg, random phase, pivot noise {p.pivot_noise_mm:g} mm)"
                        + (f"; failures: {'; '.join(failures)}" if failures else ""))
            self.metric(f"catch_time_median_dir{direction}_s",
                        float(np.median(times)) if times else None, "s",
                        "median time from the start of the swing to capture", "")
            self.metric(f"catch_tip_speed_median_dir{direction}_mps",
                        float(np.median(speeds)) if speeds else None, "m/s",
                        "median tip speed at capture", "")
        self._catch_figure(results)

    def _catch_figure(self, results):
        fig, axes = new_figure(ncols=2, width=5.0, height=4.2)
        for direction in (1, 2):
            rows = [r for r in results if r.label.startswith(f"dir{direction}")]
            ax = axes[0, direction - 1]
            for r in rows[:5]:
                if r.ball is not None:
                    ax.plot(r.ball[:, 0], r.ball[:, 1], color="tab:orange", lw=0.7)
                    ax.plot(r.tip[:, 0], r.tip[:, 1], color="tab:blue", lw=0.7)
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_title(f"direction {direction}: ball (orange), tip (blue)", fontsize=9)
        self.figures.append(save(fig, self.out_dir, "catches.png",
                                 "Fig. 4.11 analogue: ball and tip paths (top view) of the "
                                 "first five swings per direction"))

    def throws(self):
        p = self.p
        jobs = []
        for b, centre in enumerate(p.bins, start=1):
            for i in range(p.throw_trials):
                jitter = p.bin_jitter_m * self.rng.uniform(-1, 1, 2)
                jobs.append(ThrowTrial(self.arm, self.markers, self.design.model,
                                       self.throw_settings, np.asarray(centre) + jitter,
                                       int(self.rng.integers(2**31)), f"bin{b}[{i}]"))
        results = process_map(run_throw, jobs, "throws", "trial")
        self.throw_results = results
        errors, plan_s, iterations = [], [], []
        statuses = set()
        for r in results:
            if r.attempts:
                errors.append(r.attempts[-1].error)
                plan_s += [a.plan_s for a in r.attempts]
                statuses |= {a.status for a in r.attempts}
            if r.success:
                iterations.append(r.iterations)
        for b in (1, 2):
            rows = [r for r in results if r.label.startswith(f"bin{b}")]
            failures = sorted({r.reason for r in rows if not r.success})
            self.metric(f"throw_success_rate_bin{b}", float(np.mean([r.success for r in rows])),
                        "", f"throws into bin {b} at {tuple(p.bins[b - 1])} m",
                        f"{len(rows)} trials, bin moved by up to {100 * p.bin_jitter_m:g} cm, "
                        f"radius {100 * p.bin_radius_m:g} cm, rim at z = {p.bin_height_m:g} m"
                        + (f"; failures: {'; '.join(failures)}" if failures else ""))
        finite = [e for e in errors if np.isfinite(e)]
        self.metric("throw_landing_error_mm_median", 1000 * float(np.median(finite))
                    if finite else None, "mm", "median landing error after the last correction",
                    "distance from the bin's centre at its rim height")
        self.metric("throw_optimization_s", float(np.median(plan_s)) if plan_s else None, "s",
                    "median time of one throw plan (all release steps tried)",
                    f"CasADi Opti with IPOPT, {p.horizon_steps} steps; statuses: "
                    f"{', '.join(sorted(statuses))}")
        self.metric("throw_correction_iterations", float(np.mean(iterations))
                    if iterations else None, "", "mean corrections of the successful throws",
                    "each correction moves the aim by the last miss over the measured "
                    "landing gain (secant) and plans again")
        self._throw_figure(results)

    def _throw_figure(self, results):
        p = self.p
        fig, axes = new_figure(ncols=2, width=5.5, height=4.2)
        for b in (1, 2):
            ax = axes[0, b - 1]
            rows = [r for r in results if r.label.startswith(f"bin{b}") and r.attempts]
            for r in rows[:3]:
                h = r.attempts[-1]
                if h.tip is None:
                    continue
                ax.plot(h.planned_tip[:, 0], h.planned_tip[:, 2], "--", color="tab:green",
                        lw=0.8)
                ax.plot(h.tip[:, 0], h.tip[:, 2], color="tab:blue", lw=0.8)
                ax.plot(h.ball[:, 0], h.ball[:, 2], color="tab:orange", lw=0.8)
            centre = p.bins[b - 1]
            ax.plot([centre[0] - p.bin_radius_m, centre[0] + p.bin_radius_m],
                    [p.bin_height_m] * 2, color="k", lw=3)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("z (m)")
            ax.set_title(f"bin {b}: planned tip (green), tip (blue), ball (orange)", fontsize=8)
        self.figures.append(save(fig, self.out_dir, "throws.png",
                                 "Fig. 4.12 analogue: planned and executed tip paths and the "
                                 "ball's flight (side view, x-z), last correction"))

    def recordings(self):
        """Meshcat replays: one catch, and one throw per bin (the last corrected plan)."""
        from pydrake.geometry import Meshcat

        p = self.p
        links = []
        pivot, start, velocity = self.swing(1)
        meshcat = Meshcat()
        SetArmCamera(meshcat, self.arm)
        DrawPoint(meshcat, "pivot", pivot, 0.01, (0.2, 0.2, 0.2, 1.0))
        catch = run_catch(CatchTrial(self.arm, self.markers, self.design, self.catch_settings,
                                     pivot, start, velocity, self.seed, "recorded"), meshcat)
        if catch.ball is not None:
            DrawPath(meshcat, "ball", catch.ball, rgba=(1.0, 0.55, 0.0, 1.0))
            DrawPath(meshcat, "tip", catch.tip, rgba=(0.1, 0.3, 0.9, 1.0), line_width=2.0)
        (self.out_dir / "catch.html").write_text(meshcat.StaticHtml())
        links.append("one catch (direction 1; the ball's path in orange, the tip's in blue, "
                     f"{'caught' if catch.success else 'missed: ' + catch.reason}): "
                     "[catch.html](catch.html)")
        for b, centre in enumerate(p.bins, start=1):
            result = run_throw(ThrowTrial(self.arm, self.markers, self.design.model,
                                          self.throw_settings, np.asarray(centre, float),
                                          self.seed, f"bin {b}"))
            if result.plan is None:
                links.append(f"bin {b}: no plan to replay ({result.reason})")
                continue
            meshcat = Meshcat()
            SetArmCamera(meshcat, self.arm)
            angle = np.linspace(0, 2 * np.pi, 49)
            rim = np.column_stack([centre[0] + p.bin_radius_m * np.cos(angle),
                                   centre[1] + p.bin_radius_m * np.sin(angle),
                                   np.full_like(angle, p.bin_height_m)])
            DrawPath(meshcat, "bin", rim, rgba=(0.1, 0.6, 0.2, 1.0), line_width=4.0)
            throw = execute_throw(self.arm, self.markers, self.throw_settings, result.plan,
                                  self.seed, 1.0 / self.design.model.dt, meshcat)
            DrawPath(meshcat, "ball", throw.ball[:, :3], rgba=(1.0, 0.55, 0.0, 1.0))
            (self.out_dir / f"throw_bin{b}.html").write_text(meshcat.StaticHtml())
            links.append(f"a throw into bin {b} (the bin's rim in green, the ball's flight in "
                         f"orange): [throw_bin{b}.html](throw_bin{b}.html)")
        self.sections.append(("Replays", "- " + "\n- ".join(links)))
