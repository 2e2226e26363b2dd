"""Study ``catch-throw``: catching a swinging ball and throwing it into fixed bins (Sec. 4.3.3)."""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from controllers.arm_tasks import (
    CatchSettings,
    CatchTrial,
    SwingSpread,
    ThrowSettings,
    catch_trials,
    design_arm_controller,
    random_swing,
    reach_bound,
    replay_catch,
    replay_throw,
    run_catch,
    run_throw,
    summarize_catches,
    summarize_throws,
    throw_trials,
)
from controllers.arm_tasks.catch import HoldSurface
from plants.arm.data import EpisodeJob, episodes, training_episodes
from plants.arm.station import held_ball_offset
from plants.common.parallel import process_map
from studies.catch_throw.figures import (
    catch_figure,
    first_miss_figure,
    reach_figure,
    throw_figure,
)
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
        """``--quick``: one swing per direction, one throw per bin with two corrections (the
        second is the first to use a measured landing gain), no retrained-model throws, one
        throw replay, shorter plans, a minute of training."""
        scenario = dc.replace(
            params.scenario,
            training=dc.replace(params.scenario.training, steps=8, hold_s=10.0, settle_s=0.5),
            controller=dc.replace(params.scenario.controller, training_minutes=0.8))
        return dc.replace(params, catch_trials=1, throw_trials=1, retrain_trials=0,
                          max_corrections=2, horizon_steps=24, throw_replays=1,
                          scenario=scenario)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        scenario = self.p.scenario
        start = time.perf_counter()
        self.arm, self.markers = scenario.load_arm(), scenario.markers
        records = training_episodes(self.arm, self.markers, scenario.training,
                                    scenario.training_seeds, scenario.rate_hz)
        self.design = design_arm_controller(self.arm, records, scenario.controller,
                                            scenario.rate_hz)
        self.records = records
        self.bowl = self.design.bowl
        p = self.p
        # Fixed before any throw: how far this arm can throw at all.
        self.reach = reach_bound(records, p.bin_height_m)
        self.setup_s = time.perf_counter() - start
        self.rng = np.random.default_rng(seed)
        self.catch_settings = CatchSettings(
            p.ball, p.visible_radius_m, p.ball_noise_mm, p.window_s, p.reach_radius_m,
            p.reach_tolerance_m, held_ball_offset(self.arm, p.ball), p.lead_s, p.span_s,
            p.hold_s, p.catch_s, p.refits)
        self.throw_settings = ThrowSettings(p.ball, p.bin_height_m, p.bin_radius_m,
                                            p.horizon_steps, p.max_corrections)
        self.spread = SwingSpread(tuple(p.catch_annulus), tuple(p.catch_lift_m),
                                  tuple(p.swing_deg))
        self.throw_results = []

    def differences(self) -> str:
        return differences({k: m.value for k, m in self.metrics.items()}, self.p)

    def catches(self):
        p = self.p
        jobs = catch_trials(self.arm, self.markers, self.design, self.catch_settings, self.spread,
                            p.catch_trials, self.rng)
        results = process_map(run_catch, jobs, "catches", "trial")
        catches = [r for r in results if r.mode == "intercept"]
        held = (f"held within {p.ball.capture_radius_cm:g} cm of the magnet's face for "
                f"{p.hold_s:g} s")
        swings = (f"lowest point uniform over {p.catch_annulus[0]:g}-{p.catch_annulus[1]:g} of "
                  f"the {p.reach_radius_m:g} m reach radius, {p.swing_deg[0]:g}-"
                  f"{p.swing_deg[1]:g} deg, let go out of view")
        for direction in (1, 2):
            s = summarize_catches([r for r in catches if r.label.startswith(f"dir{direction}")])
            self.metric(f"catch_success_rate_dir{direction}", s.success_rate, "",
                        f"catches, swing along {'y' if direction == 1 else 'x'}",
                        f"{s.trials} swings ({swings}), each one attempt; a catch is the ball "
                        f"{held}" + (f"; failures: {'; '.join(s.failures)}" if s.failures else ""))
            self.metric(f"catch_time_median_dir{direction}_s", s.capture_time_median_s, "s",
                        "median time from the start of the swing to the hold", "")
            self.metric(f"catch_tip_speed_median_dir{direction}_mps", s.tip_speed_median_mps,
                        "m/s", "median tip speed when the hold began", "")
        base = summarize_catches([r for r in results if r.mode == "static"])
        self.metric("catch_baseline_success_rate", base.success_rate, "",
                    "static-hold baseline: tip at the predicted lowest point, no timing",
                    f"the same {base.trials} swings, both directions"
                    + (f"; failures: {'; '.join(base.failures)}" if base.failures else ""))
        estimated = [r for r in catches if r.pivot_error_mm is not None]
        for key, struck, which in (("", False, "swings that did not strike the arm in view"),
                                   ("_struck", True, "swings that struck the arm in view "
                                    "while it watched")):
            errors = [r.pivot_error_mm for r in estimated if r.struck_in_view == struck]
            self.metric(f"catch_pivot_error{key}_mm_median",
                        float(np.median(errors)) if errors else None, "mm",
                        f"median distance of the estimated pivot from the true one, {which}",
                        f"the last estimate_pendulum before the arm set off, on {p.window_s:g} "
                        f"s of ball positions in view or, refit, up to "
                        f"{(1 + p.refits) * p.window_s:g} s ({p.ball_noise_mm:g} mm noise); "
                        f"{len(errors)} of the "
                        f"{len(estimated)} estimates of {len(catches)} swings")
        missed = [r for r in catches if not r.success and r.tracking_error_mm is not None]
        for key, name in (("tracking", "tip"), ("prediction", "ball")):
            errors = [getattr(r, f"{key}_error_mm") for r in missed]
            self.metric(f"catch_miss_{key}_error_mm_median",
                        float(np.median(errors)) if errors else None, "mm",
                        f"missed catches: the {name}'s distance from the intercept point when "
                        "the plan expected the ball there (median)",
                        f"{len(errors)} missed catches with an intercept plan")
        self.metric("catch_ball_arm_contact_trials",
                    sum(r.contact_steps > 0 for r in catches), "",
                    "catches in which the ball touched the arm (or another body)",
                    f"of {len(catches)}; point contact of the ball's collision sphere against "
                    "every body with collision geometry, other than a held ball's seat on the "
                    "magnet's face")
        planned = [r for r in catches if r.clear_approach is not None]
        self.metric("catch_clear_approach_trials", sum(bool(r.clear_approach) for r in planned),
                    "", "intercepts chosen where the predicted ball reaches the magnet before "
                    "touching the arm",
                    f"of {len(planned)} intercept plans; the catcher's model of its arm's end "
                    "(the last contact spheres along the tip's axis, the magnet's face on the "
                    "last) against the predicted path over the lead time; the rest meet the "
                    "ball at the point chosen without it")
        for key, rows, which in (("", catches, "intercept catches"),
                                 ("_baseline", [r for r in results if r.mode == "static"],
                                  "static-hold baseline")):
            self.metric(f"catch{key}_struck_before_magnet_trials",
                        sum(bool(r.struck_before_magnet) for r in rows), "",
                        f"{which} in which the ball struck the arm before it came within the "
                        "capture radius of the magnet's face (after the estimate)",
                        f"of {len(rows)}")
        free = [r.free_prediction_error_mm for r in catches
                if r.free_prediction_error_mm is not None]
        self.metric("catch_free_prediction_error_mm_median",
                    float(np.median(free)) if free else None, "mm",
                    "the prediction's error while the ball swings free (median)",
                    f"{len(free)} intercept plans; the predicted ball against the ball at the "
                    "last sample up to the planned intercept at which it had touched nothing "
                    "since the estimate")
        self.metric("catch_struck_in_view_trials", sum(r.struck_in_view for r in catches), "",
                    "catches in which the ball struck the arm while observed, before the arm "
                    "set off",
                    f"of {len(catches)}; each contact restarts the observation window, so the "
                    "swing is estimated from observations after the last one")
        self.figures.append(catch_figure(self.out_dir, results))

    def throws(self):
        p = self.p
        r = self.reach
        distances = [float(np.hypot(*b)) for b in p.bins]
        numbers = [b for b, d in enumerate(distances, start=1) if d <= r.bound_m]
        reachable = [p.bins[b - 1] for b in numbers]
        self.metric("throw_bins", len(p.bins), "", "bins fixed in the parameter file",
                    f"centres {', '.join(f'({b[0]:g}, {b[1]:g})' for b in p.bins)} m, radius "
                    f"{100 * p.bin_radius_m:g} cm, rim at z = {p.bin_height_m:g} m; "
                    f"{len(reachable)} within the reach bound")
        self.metric("throw_reach_bound_m", r.bound_m, "m",
                    "ballistic reach bound (farthest tip radius + best-angle flight)",
                    f"peak tip speed {r.peak_speed_mps:.2f} m/s in training, from the highest tip "
                    f"z = {r.top_m:.2f} m: flight {r.flight_m:.2f} m beyond the farthest tip "
                    f"radius {r.radius_m:.2f} m")
        self.figures.append(reach_figure(self.out_dir, r, p.bins, p.bin_radius_m))
        radius = p.bin_radius_m
        # The default execution tracks each plan with Koopman-LQR; the first plan of each
        # throw is also run open loop, the baseline the tracking is measured against.
        jobs = throw_trials(self.arm, self.markers, self.design.model, self.throw_settings,
                            reachable, p.throw_trials, self.rng, tracking=self.design,
                            numbers=numbers, bowl=self.bowl, open_loop_baseline=True)
        if p.retrain_trials:
            retrained = self.retrained_design()
            jobs += throw_trials(self.arm, self.markers, retrained.model,
                                 dc.replace(self.throw_settings, max_corrections=0), reachable,
                                 p.retrain_trials, self.rng, tracking=retrained,
                                 prefix="retrained", numbers=numbers, bowl=self.bowl,
                                 open_loop_baseline=True)
        results = process_map(run_throw, jobs, "throws", "trial")
        tracked = [x for x in results if x.label.startswith("bin")]
        retrained = [x for x in results if x.label.startswith("retrained")]
        self.throw_results = [(job.bin_xy, x) for job, x in zip(jobs, results)
                              if x.label.startswith("bin")]
        for b, centre in enumerate(p.bins, start=1):
            if b not in numbers:
                self.metric(f"throw_success_rate_bin{b}", None, "",
                            f"throws into bin {b} at {tuple(centre)} m",
                            f"not thrown: {distances[b - 1]:.2f} m from the axis, beyond the "
                            f"reach bound {r.bound_m:.2f} m")
                continue
            s = summarize_throws([x for x in tracked if x.label.startswith(f"bin{b}[")])
            self.metric(f"throw_success_rate_bin{b}", s.success_rate, "",
                        f"throws into bin {b} at {tuple(centre)} m",
                        f"{s.trials} trials tracked by Koopman-LQR, at most "
                        f"{p.max_corrections} corrections"
                        + (f"; failures: {'; '.join(s.failures)}" if s.failures else ""))
        centres = {x.label: job.bin_xy for job, x in zip(jobs, results)}
        self.first_throw_metrics("", [(centres[x.label], x.attempts[0]) for x in tracked
                                      if x.attempts], len(tracked), len(reachable),
                                 "the plan tracked by Koopman-LQR (the default)")
        self.first_throw_metrics("_open_loop", [(centres[x.label], x.open_loop) for x in tracked
                                                if x.open_loop is not None], len(tracked),
                                 len(reachable), "the same plans run open loop")
        s = summarize_throws(tracked)
        self.metric("throw_success_rate_after_corrections",
                    s.success_rate if tracked else None, "",
                    f"throws in the bin after at most {p.max_corrections} corrections",
                    f"{s.trials} throws tracked by Koopman-LQR"
                    + (f"; failures: {'; '.join(s.failures)}" if s.failures else ""))
        self.metric("throw_corrections_max", max(s.iterations) if s.iterations else None, "",
                    "most corrections a successful throw needed",
                    f"the cap is {p.max_corrections}; each correction moves the aim by the last "
                    "miss over the measured landing gain (secant) and plans again")
        k = [x.first_success(radius) for x in tracked]
        self.metric("throw_klqr_tracking_success_rate", float(np.mean(k)) if k else None, "",
                    "first throws in the bin, planned tip path tracked by Koopman-LQR",
                    f"{len(k)} throws (no correction), a throw without a plan counted as a "
                    "miss: the study's default execution, so the same throws as "
                    "throw_first_attempt_success_rate, which leaves plan-less throws out")
        for key, attempts, how in (
                ("", [x.attempts[0] for x in retrained if x.attempts], "tracked by its own "
                 "Koopman-LQR"),
                ("_open_loop", [x.open_loop for x in retrained if x.open_loop is not None],
                 "run open loop")):
            k = [a.error <= radius for a in attempts]
            self.metric(f"throw_retrained{key}_first_attempt_success_rate",
                        float(np.mean(k)) if k else None, "",
                        "first throws in the bin, planned on a model retrained on throw-like "
                        f"data, {how}",
                        f"{len(k)} throws (no correction); the model adds "
                        f"{len(p.retrain_seeds)} x {p.retrain_duration_s:g} s of fast "
                        "Gaussian-sum inputs to the training" if k else
                        "not run (retrain_trials = 0, as in --quick)")
        self.figures.append(first_miss_figure(self.out_dir, {
            "open loop": [(x.label, x.open_loop) for x in tracked],
            "Koopman-LQR tracking": [(x.label, x.attempts[0] if x.attempts else None)
                                     for x in tracked],
            "retrained, tracked": [(x.label, x.attempts[0] if x.attempts else None)
                                   for x in retrained]},
            numbers, p.bin_radius_m))
        median = s.median_landing_error_m
        self.metric("throw_landing_error_mm_median",
                    1000 * median if np.isfinite(median) else None, "mm",
                    "median landing error after the last correction",
                    "distance from the bin's centre at its rim height, over all "
                    f"{s.trials} tracked throws; {s.never_landed} never came down to the rim "
                    "(counted as the worst misses)")
        self.metric("throw_optimization_s", float(np.median(s.plan_s)) if s.plan_s else None,
                    "s", "median time of one throw plan (all release steps tried)",
                    f"CasADi Opti with IPOPT, {p.horizon_steps} steps; statuses: "
                    f"{', '.join(s.statuses)}")
        self.figures.append(throw_figure(self.out_dir, tracked, p.bins, numbers, p.bin_radius_m,
                                         p.bin_height_m))

    def first_throw_metrics(self, key: str, attempts, throws: int, bins: int, how: str):
        """The first-attempt metrics ``throw{key}_...`` of ``attempts`` ((bin centre, attempt)
        pairs, one per throw that made a plan) out of ``throws`` throws into ``bins`` bins."""
        radius = self.p.bin_radius_m
        firsts = [a.error <= radius for _, a in attempts]
        self.metric(f"throw{key}_first_attempt_success_rate",
                    float(np.mean(firsts)) if firsts else None, "",
                    f"first throws in the bin (no correction), {how}",
                    f"{len(firsts)} of {throws} throws into the {bins} reachable bins, {how}")
        misses = [a.error for _, a in attempts]
        self.metric(f"throw{key}_first_miss_mm_median",
                    1000 * float(np.median(misses)) if misses else None, "mm",
                    f"median miss of the first throws, {how}",
                    "distance from the bin's centre at its rim height; inf: never came down")
        speeds = [a.velocity_error_mps for _, a in attempts if a.velocity_error_mps is not None]
        self.metric(f"throw{key}_release_velocity_error_mps_median",
                    float(np.median(speeds)) if speeds else None, "m/s",
                    f"first throws, {how}: the tip's velocity at the release off the plan's "
                    "(median)",
                    f"the Drake arm's against the Koopman model's, {how}")
        ranges = [float(np.dot(a.landing, c) / np.dot(c, c)) for c, a in attempts
                  if a.landing is not None]
        self.metric(f"throw{key}_first_range_ratio_median",
                    float(np.median(ranges)) if ranges else None, "",
                    f"first throws, {how}: how far the ball came down along the bin's "
                    "direction, over the bin's distance (median)",
                    f"{len(ranges)} first throws that came down; 1 is on range, above 1 "
                    "the ball flew farther than the Koopman model planned")

    def retrained_design(self):
        """Koopman-LQR refit on the training plus throw-like data (fast Gaussian sums).

        The throw-like records come first, so that the training minutes taken
        from the records are those records and then the same step data as the
        study's design.
        """
        p = self.p
        scenario = p.scenario
        jobs = [EpisodeJob(self.arm, self.markers, "gaussian", seed,
                           {"duration_s": p.retrain_duration_s, "rate_hz": scenario.rate_hz,
                            "gaussians": p.retrain_gaussians}) for seed in p.retrain_seeds]
        extra = episodes(jobs, desc="throw-like data")
        minutes = scenario.controller.training_minutes + len(jobs) * p.retrain_duration_s / 60
        return design_arm_controller(self.arm, extra + list(self.records),
                                     dc.replace(scenario.controller, training_minutes=minutes),
                                     scenario.rate_hz)

    def recordings(self):
        """Meshcat replays: one catch, and the last plan of the first throw into each of the
        first ``throw_replays`` thrown bins, tracked by Koopman-LQR as the throws were."""
        from pydrake.geometry import Meshcat

        p = self.p
        links = []
        surface = HoldSurface(self.bowl, self.catch_settings.hold_offset_m)
        pivot, start, velocity = random_swing(self.rng, surface,
                                              p.ball.string_length_cm * 1e-2, self.spread, 1,
                                              p.reach_radius_m, p.visible_radius_m)
        meshcat = Meshcat()
        catch = replay_catch(meshcat, CatchTrial(self.arm, self.markers, self.design,
                                                 self.catch_settings, pivot, start, velocity,
                                                 self.seed, "recorded"))
        (self.out_dir / "catch.html").write_text(meshcat.StaticHtml())
        links.append("one catch (direction 1; the ball's path in orange, the tip's in blue, "
                     f"{'caught' if catch.success else 'missed: ' + catch.reason}): "
                     "[catch.html](catch.html)")
        shown = set()
        for centre, result in self.throw_results:
            b = result.label.split("[")[0]
            if b in shown or len(shown) == p.throw_replays:
                continue
            shown.add(b)
            if result.plan is None:
                links.append(f"{b}: no plan to replay ({result.reason})")
                continue
            meshcat = Meshcat()
            replay_throw(meshcat, self.arm, self.markers, self.throw_settings, result.plan,
                         centre, self.seed, design=self.design)
            (self.out_dir / f"throw_{b}.html").write_text(meshcat.StaticHtml())
            links.append(f"a throw into {b}, tracked by Koopman-LQR (the bin's rim in green, the "
                         f"ball's flight in orange): [throw_{b}.html](throw_{b}.html)")
        self.sections.append(("Replays", "- " + "\n- ".join(links)))
