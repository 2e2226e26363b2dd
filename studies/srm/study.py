"""Study ``srm``: the steering-reeling mechanism's closed-form models (Haggerty 2023, Ch. 3).

Spool capacity (eqs. 3.2-3.4), motor torques (eqs. 3.5-3.8), the SRM
movement condition (eq. 3.9) with its force uncertainty, base-reel vs tip-reel
pressure on the serpentine peg course (eq. 3.1), and the PRP workspace and
tip-orientation ranges (eqs. 3.10-3.11) against a constant-curvature robot.
"""

import dataclasses as dc
from pathlib import Path

import numpy as np

from plants.common.units import CM, KPA, MM, UM
from plants.vine.body import EvertingBody
from plants.vine.calibration import loglog_slope
from plants.vine.kinematics import (
    JointLimits,
    ObstacleSupport,
    constant_curvature_orientations,
    orientation_ranges,
    sample_configurations,
    workspace_grid,
)
from plants.vine.path import compile_path
from plants.vine.srm import (
    SrmContact,
    advance_pressure_samples,
    advance_pressure_spread,
    compare_reels,
    design_spool,
    retraction_torque,
    spool_length_as_printed,
    steering_torque,
    torque_scaling,
)
from studies.framework import Study, register
from studies.plotting import save
from studies.srm import figures, text
from studies.srm.params import Params, validate

NAME = "srm"


@register(NAME)
class _Run(Study):
    """State shared by the parts of one study run."""

    TITLE = "Vine robot with a steering-reeling mechanism: closed-form models (Ch. 3)"
    Params = Params
    PARTS = ("spool", "torques", "movement", "peg_course", "workspace")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: a tenth of the Monte Carlo draws, a coarser workspace."""
        c, w = params.srm_contact, params.workspace
        return dc.replace(
            params,
            srm_contact=dc.replace(c, monte_carlo_samples=c.monte_carlo_samples // 10),
            workspace=dc.replace(w, grid_step=w.grid_step * 2.5, phi_step_deg=w.phi_step_deg * 2,
                                 samples=w.samples // 4))

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.rng = np.random.default_rng(seed)

    def differences(self) -> str:
        return _differences(self)

    def figure(self, fig, name: str, caption: str) -> None:
        self.figures.append(save(fig, self.out_dir, name, caption))

    # ---------------------------------------------------------------- spool
    def spool(self):
        d = self.p.design
        spool = design_spool(d.skin_diameter_mm * MM, d.srm_diameter_mm * MM,
                             d.skin_thickness_um * UM, d.packing_fraction,
                             d.reel_bar_diameter_mm * MM / 2)
        pitch, bar = spool.pitch, spool.bar_radius
        design_r = d.design_spool_diameter_mm * MM / 2
        needed_r = spool.radius_for(d.target_length_m)
        self.spool = spool
        self.metric("spool_layer_pitch_um", pitch / UM, "um", "spiral constant a (eq. 3.2)",
                    f"{spool.folds} fold(s) so the lay-flat tail fits the SRM; 4 t / 2 pi / "
                    f"{d.packing_fraction:g} packing")
        self.metric("spool_length_m_42mm", spool.length(design_r), "m",
                    f"tail on a {d.design_spool_diameter_mm:g} mm spool, exact eq. 3.3",
                    f"perfect packing would hold {spool.length(design_r, ideal=True):.2f} m")
        self.metric("spool_length_eq34_as_printed_m",
                    spool_length_as_printed(design_r, pitch, bar), "m",
                    "eq. 3.4 as printed, in SI",
                    "adds 1 to a squared length: not dimensionally consistent")
        self.metric("spool_diameter_mm_for_2p4m", 2 * needed_r / MM, "mm",
                    f"spool diameter for {d.target_length_m:g} m", "exact arc length, measured "
                    f"packing; the text's {d.design_spool_diameter_mm:g} mm spool holds "
                    f"{spool.length(design_r):.2f} m")
        robot_d = 2 * needed_r / MM + d.frame_allowance_mm
        self.metric("min_robot_diameter_mm", robot_d, "mm", "minimum robot diameter",
                    f"our spool plus the {d.frame_allowance_mm:g} mm frame allowance (chosen)")
        radii = np.linspace(5, 40, 8 if self.quick else 36) * MM
        self.metric("spool_length_scaling_exponent",
                    loglog_slope(radii[2:], spool.length(radii[2:])), "",
                    "log-log slope of length vs spool radius", "10-40 mm spools")
        fig = figures.spool_figure(radii, spool.length(radii, ideal=True), spool.length(radii),
                                   d, design_r)
        self.figure(fig, "spool.png", "Fig. 3.8 analogue: spool length vs radius")

    # -------------------------------------------------------------- torques
    def torques(self):
        d, c = self.p.design, self.p.srm_contact
        p_max = d.max_operating_pressure_kpa * KPA
        robot_r = d.design_robot_diameter_mm * MM / 2
        spool_r = d.design_spool_diameter_mm * MM / 2
        reel = retraction_torque(p_max, robot_r, spool_r, c.inversion_force_mean_n,
                                 c.friction_force_mean_n)
        steer = steering_torque(p_max, robot_r)
        self.metric("max_operating_pressure_kpa", d.max_operating_pressure_kpa, "kPa",
                    "maximum operating pressure P_max", "chosen: not stated in the text")
        self.metric("reel_torque_nm", reel, "N m", "reel motor torque (eq. 3.6)",
                    f"{d.design_robot_diameter_mm:g} mm robot, {d.design_spool_diameter_mm:g} mm "
                    f"spool, F_fric + F_I = {c.friction_force_mean_n + c.inversion_force_mean_n:g}"
                    f" N; the rated {d.motor_rated_torque_nm:g} N m motor has "
                    f"{d.motor_rated_torque_nm / reel:.1f}x margin")
        self.metric("steer_torque_nm", steer, "N m", "steering motor torque (eq. 3.8)",
                    f"pi P_max r^3; {d.motor_rated_torque_nm / steer:.1f}x margin on the motor")
        ratio = d.design_spool_diameter_mm / d.design_robot_diameter_mm
        scaled = torque_scaling(p_max, np.asarray(d.scaling_diameters_mm) * MM, ratio,
                                c.inversion_force_mean_n, c.friction_force_mean_n,
                                self.spool.pitch, self.spool.bar_radius)
        diameters = scaled.robot_diameter
        self.metric("reel_torque_scaling_exponent", loglog_slope(diameters, scaled.reel_torque),
                    "", "log-log slope of reel torque vs robot diameter",
                    "spool scaled with the robot; the constant forces pull it below 3 for "
                    "small robots")
        self.metric("steer_torque_scaling_exponent", loglog_slope(diameters, scaled.steer_torque),
                    "", "log-log slope of steering torque vs robot diameter", "pi P r^3")
        self.metric("length_vs_robot_diameter_exponent",
                    loglog_slope(diameters, scaled.spool_length),
                    "", "log-log slope of spool length vs robot diameter",
                    "the spool scaled with the robot")
        self.sections.append(("Torques and capacity vs scale", text.torque_section(
            scaled, d.max_operating_pressure_kpa, ratio)))

    # ------------------------------------------------------------- movement
    def movement(self):
        d, c = self.p.design, self.p.srm_contact
        area = np.pi * (d.skin_diameter_mm * MM / 2) ** 2
        contact = SrmContact(c.friction_force_mean_n, c.inversion_force_mean_n)
        advance, sd = advance_pressure_spread(c.friction_force_mean_n, c.friction_force_sd_n,
                                              c.inversion_force_mean_n, c.inversion_force_sd_n,
                                              area)
        hold = contact.hold_pressure(area)
        n = c.monte_carlo_samples
        samples = advance_pressure_samples(self.rng, c.friction_force_mean_n,
                                           c.friction_force_sd_n, c.inversion_force_mean_n,
                                           c.inversion_force_sd_n, area, n)
        low, high = np.percentile(samples, [2.5, 97.5])
        regimes = {p: contact.regime(p, area).value for p in
                   (0.5 * hold, 0.5 * (hold + advance), 1.5 * advance)}
        self.metric("srm_advance_threshold_kpa", advance / KPA, "kPa",
                    "pressure above which the SRM is pulled to the tip (eq. 3.9)",
                    f"{d.skin_diameter_mm:g} mm skin; Monte Carlo 95 % interval "
                    f"{low / KPA:.3f}-{high / KPA:.3f} kPa from the force SDs")
        self.metric("srm_advance_threshold_sd_kpa", sd / KPA, "kPa",
                    "SD of the threshold from the force uncertainty",
                    f"linear propagation; Monte Carlo ({n} samples) gives "
                    f"{np.std(samples) / KPA:.3f} kPa")
        self.metric("srm_hold_threshold_kpa", hold / KPA, "kPa",
                    "pressure below which the SRM holds and reeling retracts",
                    "between the two thresholds reeling drags the SRM forward")
        self.metric("srm_regimes_check", list(regimes.values()), "",
                    "regime at half the hold, mid-band and 1.5x advance pressure",
                    "expected: holds, creeps, advances")
        self.figure(figures.movement_figure(advance, area, samples, c, d.skin_diameter_mm),
                    "srm_movement.png", "SRM movement condition and its uncertainty")

    # ------------------------------------------------------------ peg course
    def peg_course(self):
        pc, d, tail = self.p.peg_course, self.p.design, self.p.tail
        body = tail.apply(EvertingBody(diameter_cm=d.skin_diameter_mm * MM / CM))
        reels = compare_reels(body, compile_path(pc.path(pc.max_pegs, body.diameter_cm)),
                              pc.srm_tip_gap_cm * CM, 20 if self.quick else 100)
        angles, peaks = reels.path_angle_deg, reels.peak_pressure
        base, srm = peaks["base reel"], peaks["SRM (tip reel)"]
        note = (f"mu_c = {tail.capstan_mu:.3f}, C = {tail.hold_tension_n:.3f} N, yield force "
                f"{tail.yield_force_n:.2f} N from {text.tail_source(tail)}; {pc.max_pegs} pegs")
        self.metric("peg_pressure_ratio_base_630deg", float(base[-1] / base[0]), "",
                    f"base-reel pressure at {angles[-1]:.0f} deg / at 0 deg", note)
        self.metric("peg_pressure_ratio_srm_630deg", float(srm[-1] / srm[0]), "",
                    f"SRM pressure at {angles[-1]:.0f} deg / at 0 deg",
                    f"tail only between the reel and the tip ({pc.srm_tip_gap_cm:g} cm)")
        self.metric("peg_srm_growth_below_advance_threshold",
                    bool(srm.max() < self.metrics["srm_advance_threshold_kpa"].value * KPA), "",
                    "SRM robot grows below its advance threshold",
                    "needed so that the SRM holds while it unreels")
        self.figure(figures.peg_course_figure(angles, peaks, d.skin_diameter_mm), "peg_course.png",
                    "Fig. 3.6 analogue: base reel vs SRM on the peg course")

    # ------------------------------------------------------------- workspace
    def workspace(self):
        w = self.p.workspace
        total = w.total_length
        model = JointLimits.from_degrees(*w.model_limits_deg)
        device = JointLimits.from_degrees(*w.device_limits_deg)
        obstacle = ObstacleSupport(w.obstacle_distance, np.deg2rad(w.obstacle_support_deg),
                                   np.deg2rad(w.obstacle_support_deg))
        xs, ys, grid = workspace_grid(w.x_range, w.y_range, w.grid_step)
        phi = np.deg2rad(np.arange(-180.0, 270.0, w.phi_step_deg))

        def ranges(points, limits, obs):
            return np.rad2deg(orientation_ranges(points, phi, total, limits, obs,
                                                 min_last_length=w.min_last_length))

        with_obstacle = ranges(grid, model, obstacle)
        free = ranges(grid, model, None)
        self.metric("orientation_range_max_deg", float(with_obstacle.max()), "deg",
                    "largest tip-orientation range, one obstacle, model limits",
                    f"limits {w.model_limits_deg} deg; the union of reaching past the obstacle "
                    f"and not using it; without the obstacle the largest is {free.max():.0f} deg")
        self.metric("orientation_range_max_free_deg",
                    float(ranges(grid, device, None).max()), "deg",
                    "largest tip-orientation range, no obstacle, device limits",
                    f"limits {w.device_limits_deg} deg")
        reachable = with_obstacle > 0
        self.metric("orientation_range_median_deg", float(np.median(with_obstacle[reachable])),
                    "deg", "median range over the reachable grid, one obstacle", "model limits")
        for key, point in (("near_obstacle", w.target_near), ("away", w.target_away),
                           ("extent", w.target_extent)):
            value = float(ranges(np.array([point]), device, obstacle)[0])
            self.metric(f"orientation_range_{key}_deg", value, "deg",
                        f"orientation range at the '{key.replace('_', ' ')}' target {point}",
                        f"device limits {w.device_limits_deg} deg; targets chosen in the YAML")
        cc_free = constant_curvature_orientations(grid, total,
                                                  np.deg2rad(w.constant_curvature_max_bend_deg))
        cc_obstacle = constant_curvature_orientations(
            grid, total, np.deg2rad(w.constant_curvature_max_bend_deg), w.obstacle_distance)
        count_free = np.isfinite(cc_free).sum(axis=1)
        count_obstacle = np.isfinite(cc_obstacle).sum(axis=1)
        self.metric("constant_curvature_orientations_per_point",
                    int(np.median(count_free[count_free > 0])), "",
                    "orientations per reachable point, constant curvature, no obstacle",
                    f"{int(np.max(count_free))} at most; checked against a brute-force arc "
                    "search in the tests")
        self.metric("constant_curvature_max_orientations", int(count_obstacle.max()), "",
                    "most orientations at a point, constant curvature with the obstacle",
                    f"{100 * np.mean(count_obstacle[count_obstacle > 0] == 2):.0f} % of its "
                    "reachable points have two")
        samples = w.samples
        free_tips = sample_configurations(self.rng, samples, total, model)["tip"]
        held_tips = sample_configurations(self.rng, samples, total, model, obstacle)["tip"]
        self.figure(figures.workspace_figure(w, total, model, obstacle, free_tips, held_tips),
                    "workspace.png", "Fig. 3.4 analogue: reachable workspace")
        self.figure(figures.heatmap_figure(w, xs, ys, with_obstacle, count_obstacle, obstacle),
                    "orientation_heatmap.png",
                    "Fig. 3.5 analogue: orientation ranges, SRM vs constant curvature")


def _differences(state: "_Run") -> str:
    """Report text explaining where and why our numbers differ from the text's."""
    return text.differences({k: m.value for k, m in state.metrics.items()}, state.p)
