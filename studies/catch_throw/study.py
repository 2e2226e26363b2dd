"""Study ``catch-throw``: catching a swinging ball and throwing it into two bins (Sec. 4.3.3)."""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from controllers.arm_tasks import (
    CatchSettings,
    CatchTrial,
    SwingSpread,
    ThrowSettings,
    ThrowTrial,
    catch_trials,
    design_arm_controller,
    random_swing,
    replay_catch,
    replay_throw,
    run_catch,
    run_throw,
    summarize_catches,
    summarize_throws,
    throw_trials,
)
from plants.arm.data import training_episodes
from plants.common.parallel import process_map
from studies.catch_throw.figures import catch_figure, throw_figure
from studies.catch_throw.params import Params, validate
from studies.catch_throw.text import differences
from studies.framework import Study, register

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
        self.spread = SwingSpread(p.catch_radius_m, tuple(p.swing_deg), p.pivot_noise_mm)

    def differences(self) -> str:
        return differences({k: m.value for k, m in self.metrics.items()}, self.p)

    def catches(self):
        p = self.p
        jobs = catch_trials(self.arm, self.markers, self.design, self.catch_settings, self.spread,
                            p.catch_trials, self.rng)
        results = process_map(run_catch, jobs, "catches", "trial")
        for direction in (1, 2):
            s = summarize_catches([r for r in results if r.label.startswith(f"dir{direction}")])
            self.metric(f"catch_success_rate_dir{direction}", s.success_rate, "",
                        f"catches, swing along {'y' if direction == 1 else 'x'}",
                        f"{s.trials} randomized swings ({p.swing_deg[0]:g}-{p.swing_deg[1]:g} "
                        f"deg, random phase, pivot noise {p.pivot_noise_mm:g} mm)"
                        + (f"; failures: {'; '.join(s.failures)}" if s.failures else ""))
            self.metric(f"catch_time_median_dir{direction}_s", s.capture_time_median_s, "s",
                        "median time from the start of the swing to capture", "")
            self.metric(f"catch_tip_speed_median_dir{direction}_mps", s.tip_speed_median_mps,
                        "m/s", "median tip speed at capture", "")
        self.figures.append(catch_figure(self.out_dir, results))

    def throws(self):
        p = self.p
        jobs = throw_trials(self.arm, self.markers, self.design.model, self.throw_settings,
                            p.bins, p.throw_trials, p.bin_jitter_m, self.rng)
        results = process_map(run_throw, jobs, "throws", "trial")
        for b in range(1, len(p.bins) + 1):
            s = summarize_throws([r for r in results if r.label.startswith(f"bin{b}[")])
            self.metric(f"throw_success_rate_bin{b}", s.success_rate,
                        "", f"throws into bin {b} at {tuple(p.bins[b - 1])} m",
                        f"{s.trials} trials, bin moved by up to {100 * p.bin_jitter_m:g} cm, "
                        f"radius {100 * p.bin_radius_m:g} cm, rim at z = {p.bin_height_m:g} m"
                        + (f"; failures: {'; '.join(s.failures)}" if s.failures else ""))
        s = summarize_throws(results)
        median = s.median_landing_error_m
        self.metric("throw_landing_error_mm_median",
                    1000 * median if np.isfinite(median) else None, "mm",
                    "median landing error after the last correction",
                    "distance from the bin's centre at its rim height, over all "
                    f"{s.trials} throws; {s.never_landed} never came down to the rim (counted "
                    "as the worst misses)")
        self.metric("throw_optimization_s", float(np.median(s.plan_s)) if s.plan_s else None,
                    "s", "median time of one throw plan (all release steps tried)",
                    f"CasADi Opti with IPOPT, {p.horizon_steps} steps; statuses: "
                    f"{', '.join(s.statuses)}")
        self.metric("throw_correction_iterations", float(np.mean(s.iterations))
                    if s.iterations else None, "", "mean corrections of the successful throws",
                    "each correction moves the aim by the last miss over the measured "
                    "landing gain (secant) and plans again")
        self.figures.append(throw_figure(self.out_dir, results, p.bins, p.bin_radius_m,
                                         p.bin_height_m))

    def recordings(self):
        """Meshcat replays: one catch, and one throw per bin (the last corrected plan)."""
        from pydrake.geometry import Meshcat

        p = self.p
        links = []
        pivot, start, velocity = random_swing(self.rng, self.bowl,
                                              p.ball.string_length_cm * 1e-2, self.spread, 1)
        meshcat = Meshcat()
        catch = replay_catch(meshcat, CatchTrial(self.arm, self.markers, self.design,
                                                 self.catch_settings, pivot, start, velocity,
                                                 self.seed, "recorded"))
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
            replay_throw(meshcat, self.arm, self.markers, self.throw_settings, result.plan,
                         centre, self.seed, 1.0 / self.design.model.dt)
            (self.out_dir / f"throw_bin{b}.html").write_text(meshcat.StaticHtml())
            links.append(f"a throw into bin {b} (the bin's rim in green, the ball's flight in "
                         f"orange): [throw_bin{b}.html](throw_bin{b}.html)")
        self.sections.append(("Replays", "- " + "\n- ".join(links)))
