"""Study ``vine-environment``: vine robots in constrained paths (Haggerty 2023, Ch. 2).

Reproduces, from the closed-form models in ``plants.vine``: the capstan fit
of the wrap test (Table 2.1, Fig. 2.4), the transverse-buckling condition
(Fig. 2.5), the axial-buckling pressure calibrated to Table 2.2 (Fig. 2.6),
the composite model along a tortuous path with the yield-pressure band
(Fig. 2.7), and the three design insights of Sec. 2.5 (scale, rolled tail,
membrane compliance).
"""

import dataclasses as dc
from pathlib import Path

import numpy as np

from plants.common.units import CM, GRAM, KPA, MPA, STANDARD_GRAVITY, UM
from plants.vine.body import CalibratedTail, EvertingBody, load_calibrated_tail
from plants.vine.buckling import critical_pressure, critical_pressure_root, theta_min
from plants.vine.calibration import (
    AxialFit,
    WrapTestFit,
    calibrate_wrap_test,
    fit_membrane_stiffness,
    fit_wall_thickness,
    wrap_test_pressure,
)
from plants.vine.eversion import threshold_pressure
from plants.vine.membrane import off_axis_stiffness
from plants.vine.path import (
    PathGeometry,
    VineProperties,
    axial_contacts,
    body_curvature,
    centerline,
    compile_path,
    concentric_wrap_path,
    evaluation_positions,
    required_pressure,
    tail_tension,
)
from studies.framework import Study, register
from studies.plotting import new_figure, save
from studies.report import load_dissertation_numbers
from studies.vine_environment import text
from studies.vine_environment.params import Params, validate

NAME = "vine-environment"


@dc.dataclass
class Calibration:
    """What the wrap and axial fits hand to the path models (SI)."""

    wrap: WrapTestFit
    axial: AxialFit
    yield_pressure: float
    wall_thickness: float


TAIL_SOURCE = "Ch. 2 wrap-test fit and mean yield of vine-environment's defaults"


def tail_from_fit(fit: WrapTestFit, yield_pressure: float, robot: EvertingBody) -> CalibratedTail:
    """The calibrated tail (``plants/vine/tail.yaml``) that this study's wrap fit gives.

    Args:
        fit: the wrap-test fit.
        yield_pressure: the mean measured Y (Pa) at the robot's diameter.
        robot: the robot whose yield force F_y = Y A carries over.
    """
    return CalibratedTail(capstan_mu=fit.mu_mean, hold_tension_n=fit.hold_tension,
                          yield_force_n=yield_pressure * robot.area,
                          source=TAIL_SOURCE)


@register(NAME)
class _Run(Study):
    """State shared by the parts of one study run."""

    TITLE = "Vine robots in constrained paths (Ch. 2)"
    Params = Params
    PARTS = ("calibrate", "transverse", "tortuous_path", "scale", "tail", "compliance")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: five times coarser path steps, every other shear ratio."""
        def coarse(case):
            return dc.replace(case, step_cm=5.0 * case.step_cm)

        c = params.compliance
        return dc.replace(
            params, tortuous_path=coarse(params.tortuous_path),
            all_axial_path=coarse(params.all_axial_path),
            compliance=dc.replace(c, shear_ratio_sweep=c.shear_ratio_sweep[::2]))

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.cal: Calibration | None = None
        self.diag: dict = {}

    def calibrate(self):
        """The wrap-test and axial-buckling fits the path models use (``self.cal``)."""
        wrap = self.wrap_test()
        axial, thickness = self.axial_buckling()
        wall = self.p.robot.wall_thickness_um
        self.cal = Calibration(
            wrap=wrap, axial=axial,
            yield_pressure=self.p.yield_pressure.mean_kpa * KPA,
            wall_thickness=thickness.thickness if wall is None else wall * UM)

    def step(self, path_step_cm: float) -> float:
        return path_step_cm * CM

    # ------------------------------------------------------------------ fits
    def wrap_test(self):
        w = self.p.wrap_test
        angles = np.asarray(w.wrap_angle_pi) * np.pi
        loaded = np.asarray(w.loaded_pressure_kpa) * KPA
        tensions = np.asarray(w.loaded_mass_g) * GRAM * STANDARD_GRAVITY
        unloaded = np.asarray(w.unloaded_pressure_kpa) * KPA
        radius = None if w.diameter_cm is None else w.diameter_cm * CM / 2
        y = self.p.yield_pressure.mean_kpa * KPA
        fit = calibrate_wrap_test(angles, loaded, tensions, unloaded, y, radius=radius)
        at_stated = calibrate_wrap_test(
            angles, loaded, tensions, unloaded, y, radius=self.p.robot.diameter_cm * CM / 2
        )
        scan_d = np.linspace(0.8, 2.6, 10 if self.quick else 37)
        scan = [calibrate_wrap_test(angles, loaded, tensions, unloaded, y, radius=d * CM / 2)
                for d in scan_d]
        self.diag["wrap_scan_diameter_cm"] = scan_d.tolist()
        self.diag["wrap_scan_mu"] = [f.mu_mean for f in scan]
        self.diag["wrap_scan_rmse_kpa"] = [f.rmse / KPA for f in scan]
        tail = tail_from_fit(fit, y, self.p.robot)
        packaged = load_calibrated_tail()
        self.diag["tail_file_matches_fit"] = bool(np.allclose(
            [tail.capstan_mu, tail.hold_tension_n, tail.yield_force_n],
            [packaged.capstan_mu, packaged.hold_tension_n, packaged.yield_force_n],
            rtol=1e-9, atol=0.0))
        masses = list(w.loaded_mass_g)
        for mass, mu in zip(masses, fit.mu_loaded):
            key = f"capstan_mu_{mass:g}g"
            self.metric(key, mu, "", f"capstan mu_c, {mass:g} g row",
                        "least squares in pressure with T_hold = m g and Y = mean yield")
        self.metric("capstan_mu_mean", fit.mu_mean, "", "capstan mu_c, mean of loaded rows",
                    f"at a {self.p.robot.diameter_cm:g} cm robot the same fit gives "
                    f"{at_stated.mu_mean:.3f}; the report scans the assumed diameter")
        self.metric("tail_tension_0g_n", fit.hold_tension, "N", "T_hold with no added mass",
                    "fitted to the 0 g row with the mean mu_c")
        self.metric("wrap_rmse_kpa", fit.rmse / KPA, "kPa", "wrap-test fit RMSE, 12 points",
                    f"at D = {self.p.robot.diameter_cm:g} cm the RMSE is "
                    f"{at_stated.rmse / KPA:.2f} kPa")
        self.metric("wrap_test_diameter_cm", 2 * fit.radius / CM, "cm",
                    "wrap-test robot diameter",
                    "fitted: minimises the 12-point RMSE of the whole procedure"
                    if fit.radius_fitted else "chosen in the parameter file")
        fig = wrap_test_figure(angles, loaded, tensions, unloaded, y, fit, masses, scan_d,
                               self.diag["wrap_scan_mu"], self.diag["wrap_scan_rmse_kpa"])
        self.figures.append(save(fig, self.out_dir, "wrap_test.png",
                                 "Fig. 2.4 analogue: Table 2.1 (dots) and the capstan fits"))
        return fit

    def axial_buckling(self):
        a = self.p.axial
        radius = a.diameter_cm * CM / 2
        lengths = np.asarray(a.buckle_length_cm) * CM
        measured = np.asarray(a.measured_kpa) * KPA
        printed = np.asarray(a.printed_predicted_kpa) * KPA
        e, g = a.youngs_modulus_mpa * MPA, a.shear_modulus_mpa * MPA
        two = fit_membrane_stiffness(radius, lengths, measured)
        one = fit_wall_thickness(radius, lengths, measured, e, g)
        printed_one = fit_wall_thickness(radius, lengths, printed, e, g)
        printed_two = fit_membrane_stiffness(radius, lengths, printed)
        roots = np.array([critical_pressure_root(radius, L, two.axial_stiffness,
                                                 two.shear_stiffness) for L in lengths])
        root_error = np.max(np.abs(roots / two.predicted - 1.0))

        def slope(p):
            return float(np.polyfit(np.log(lengths), np.log(p), 1)[0])

        self.metric("axial_pcr_mape_measured", two.mape, "%",
                    "eq. 2.9 fit to measured P_cr, MAPE",
                    f"fitted membrane E t = {two.axial_stiffness:.0f} N/m "
                    f"(+/- {100 * two.relative_std[0]:.0f} %), G t = {two.shear_stiffness:.0f} N/m "
                    f"(+/- {100 * two.relative_std[1]:.0f} %); one wall thickness with the "
                    f"literature moduli fits at {one.mape:.1f} %")
        self.metric("axial_pcr_25cm_kpa", float(two.predicted[0] / KPA), "kPa",
                    f"P_cr at {a.buckle_length_cm[0]:g} cm", "calibrated eq. 2.9")
        self.metric("axial_pcr_printed_25cm_kpa", float(one.predicted[0] / KPA), "kPa",
                    f"P_cr at {a.buckle_length_cm[0]:g} cm, one thickness, literature moduli",
                    f"thickness fitted to the measured row: {one.thickness / UM:.1f} um")
        self.metric("axial_wall_thickness_um", one.thickness / UM, "um",
                    "wall thickness fitted with E = 303 MPa, G = 206 MPa",
                    "used for the burst pressure of the design studies")
        self.metric("axial_printed_row_one_thickness_mape", printed_one.mape, "%",
                    "best one-thickness eq. 2.9 vs the printed predicted row",
                    f"best t = {printed_one.thickness / UM:.1f} um; even two free stiffnesses "
                    f"leave {printed_two.mape:.1f} %: the printed row is not eq. 2.9")
        self.metric("axial_loglog_slope_measured", slope(measured), "",
                    "log-log slope of measured P_cr vs L",
                    f"printed row {slope(printed):.2f}; eq. 2.9 with G t >> E t / L^2 gives -2")
        self.metric("axial_eq29_vs_root_max_rel_error", float(root_error), "",
                    "eq. 2.9 closed form vs direct root of eq. 2.8", "brentq on eq. 2.8")

        self.figures.append(save(axial_figure(radius, lengths, measured, printed, two, one,
                                              a.diameter_cm),
                                 self.out_dir, "axial_buckling.png",
                                 "Fig. 2.6 analogue: eq. 2.9 calibrated to Table 2.2"))
        values = {k: m.value for k, m in self.metrics.items()}
        self.sections.append(("Axial buckling: the printed prediction row", text.axial_section(
            values, slope(printed), two.shear_stiffness / (g * one.thickness) * 100)))
        return two, one

    # ------------------------------------------------------------ buckling
    def transverse(self):
        t = self.p.transverse
        radius = t.diameter_cm * CM / 2
        lengths = np.asarray(t.free_length_cm) * CM
        incidences = np.deg2rad(t.incidence_deg)
        first = theta_min(radius, lengths[0], t.wall_mu)
        self.metric("theta_min_deg_15cm_mu", float(np.rad2deg(first)), "deg",
                    f"theta_min at L = {t.free_length_cm[0]:g} cm, mu = {t.wall_mu:g}",
                    "eq. 2.6 in closed form: atan(R/L) + atan(mu); wall friction chosen")
        grid = incidences[None, :] > theta_min(radius, lengths, t.wall_mu)[:, None]
        self.metric("transverse_grid_buckles", grid.astype(int).tolist(), "",
                    "predicted buckle (1) per free length (rows) and angle (columns)",
                    f"angles {t.incidence_deg} deg are chosen; the tested ones are only drawn")
        fig = transverse_figure(radius, lengths, incidences, grid, t.wall_mu, t.diameter_cm,
                                60 if self.quick else 300)
        self.figures.append(save(fig, self.out_dir, "transverse_buckling.png",
                                 "Fig. 2.5 analogue: theta_min (eq. 2.6) and the test grid"))

    # ------------------------------------------------------------ paths
    def yield_at(self, diameter_cm: float) -> float:
        """Y (Pa) at ``diameter_cm``, scaled from the robot's measured Y."""
        ratio = self.p.robot.diameter_cm / diameter_cm
        return self.cal.yield_pressure * ratio**self.p.scale.yield_scaling_exponent

    def body_at(self, diameter_cm: float) -> EvertingBody:
        """The robot at ``diameter_cm`` with the fitted tail and the scaled yield."""
        return dc.replace(self.p.robot, diameter_cm=diameter_cm,
                          yield_pressure_kpa=self.yield_at(diameter_cm) / KPA,
                          hold_tension_n=self.cal.wrap.hold_tension,
                          capstan_mu=self.cal.wrap.mu_mean)

    def burst_at(self, diameter_cm: float) -> float:
        return self.body_at(diameter_cm).burst_pressure(self.cal.wall_thickness)

    def vine(self, diameter_cm: float, material_length: float, **overrides) -> VineProperties:
        values = dict(
            body=self.body_at(diameter_cm),
            wall_mu=self.p.transverse.wall_mu,
            axial_stiffness=self.cal.axial.axial_stiffness,
            shear_stiffness=self.cal.axial.shear_stiffness,
            material_length=material_length,
        )
        values.update(overrides)
        return VineProperties(**values)

    def tortuous_path(self):
        case = self.p.tortuous_path
        geometry = compile_path(case.path)
        d = self.p.robot.diameter_cm
        vine = self.vine(d, case.material_length_cm * CM)
        s = evaluation_positions(geometry, self.step(case.step_cm))
        pressure = required_pressure(s, geometry, vine)
        y = self.p.yield_pressure
        band = {}
        for name, value in (("sd_low", y.mean_kpa - y.sd_kpa), ("sd_high", y.mean_kpa + y.sd_kpa),
                            ("min", y.min_kpa), ("max", y.max_kpa)):
            body = dc.replace(vine.body, yield_pressure_kpa=value)
            band[name] = required_pressure(s, geometry, dc.replace(vine, body=body))
        axial = axial_contacts(geometry, vine)
        per_bend = required_pressure(s, geometry, dc.replace(vine, capstan_model="per_bend"))
        self.metric("tortuous_peak_pressure_kpa", float(pressure.max() / KPA), "kPa",
                    "peak pressure along the representative path",
                    f"yield +/- 1 SD gives {band['sd_low'].max() / KPA:.2f}-"
                    f"{band['sd_high'].max() / KPA:.2f} kPa")
        self.metric("tortuous_end_pressure_kpa", float(pressure[-1] / KPA), "kPa",
                    "pressure at the end of the path",
                    "eq. 2.10's printed per-bend capstan sum differs from the compounded capstan "
                    f"by at most {np.max(np.abs(per_bend - pressure)) / KPA:.3f} kPa on this path")
        self.metric("tortuous_axial_buckles", int(axial.sum()), "", "axial buckles on the path",
                    f"of {axial.size} wall contacts; the rest buckle sideways")
        self.figures.append(save(path_figure(geometry, vine, s, pressure, band), self.out_dir,
                                 "tortuous_path.png",
                                 "Fig. 2.7 analogue: pressure to grow along a tortuous path"))

    # ------------------------------------------------------------ design
    def scale(self):
        case = self.p.all_axial_path
        geometry = compile_path(case.path)
        s = evaluation_positions(geometry, self.step(case.step_cm))
        rows, curves = [], []
        for d in self.p.scale.diameters_cm:
            vine = self.vine(d, case.material_length_cm * CM)
            pressure = required_pressure(s, geometry, vine)
            burst = self.burst_at(d)
            over = np.nonzero(pressure >= burst)[0]
            reach = s[over[0]] if over.size else geometry.length
            axial = geometry.contact_position[axial_contacts(geometry, vine)]
            at_first = required_pressure(axial[:1], geometry, vine)
            rows.append(dict(diameter=d, peak=pressure.max(), burst=burst, completes=not over.size,
                             bursts_first=bool(np.any(at_first >= burst)),
                             fraction=pressure.max() / burst))
            shown = s <= reach
            curves.append((s[shown], pressure[shown]))
        self.figures.append(save(scale_figure(rows, curves), self.out_dir, "scale.png",
                                 "Fig. 2.9 analogue: three diameters vs their burst pressures"))
        self.diag["scale_rows"] = [{k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v))
                                    for k, v in r.items()} for r in rows]
        done = [r for r in rows if r["completes"]]
        lowest = min(done, key=lambda r: r["peak"])["diameter"] if done else None
        self.metric("scale_lowest_pressure_diameter_cm", lowest, "cm",
                    "diameter that traverses at the lowest peak pressure",
                    "peaks: " + ", ".join(f"{r['diameter']:g} cm {r['peak'] / KPA:.1f} kPa "
                                          f"(burst {r['burst'] / KPA:.1f})" for r in rows))
        big = [r for r in rows if np.isclose(r["diameter"], 4.86)]
        self.metric("scale_4p86_bursts_at_first_buckle",
                    bool(big[0]["bursts_first"]) if big else None, "",
                    "4.86 cm robot bursts at its first axial buckle",
                    "burst from hoop stress with the fitted thickness and chosen strength")
        small = [r for r in rows if r["completes"] and not np.isclose(r["diameter"], 4.86)]
        self.metric("scale_fraction_of_burst_1p62_2p4", [float(r["fraction"]) for r in small], "",
                    "peak pressure / burst pressure of the robots that complete",
                    "Y ~ 1/D^2 (constant yield force), P_cr from the calibrated eq. 2.9, "
                    "burst ~ 1/D")

    def tail(self):
        t = self.p.tail
        d = self.p.robot.diameter_cm
        turn_length = 2 * np.pi * t.mean_radius_cm * CM
        geometry = compile_path(concentric_wrap_path(t.mean_radius_cm, t.revolutions,
                                                     t.bends_per_revolution))
        s = evaluation_positions(geometry, turn_length / (40 if self.quick else 400))
        burst = self.burst_at(d)
        inverted = self.vine(d, t.inverted_material_revolutions * turn_length)
        rolled = self.vine(d, t.revolutions * turn_length, tail="tip_store",
                           tip_tail_length=t.rolled_inverted_length_cm * CM,
                           tip_store_extra_pressure=t.rolled_extra_pressure_kpa * KPA)
        revs = s / turn_length
        out, curves = {}, {}
        for name, vine in (("inverted", inverted), ("rolled", rolled)):
            pressure = required_pressure(s, geometry, vine)
            over = np.nonzero(pressure >= burst)[0]
            out[name] = (pressure, float(revs[over[0]]) if over.size else None)
            shown = revs <= (revs[over[0]] if over.size else revs[-1])
            curves[name] = (revs[shown], pressure[shown])
        self.figures.append(save(tail_figure(curves, burst, d), self.out_dir, "tail.png",
                                 "Fig. 2.11 analogue: concentric-cylinder wrap"))
        burst_rev = out["inverted"][1]
        # What-if with the text's capstan friction, to separate its share of the difference.
        paper_mu = load_dissertation_numbers(NAME)["capstan_mu_mean"]["paper"]
        burst_rev_paper_mu = self._burst_revolutions(inverted, paper_mu, burst)
        self.diag["inverted_tail_burst_revolutions_paper_mu"] = burst_rev_paper_mu
        self.metric("inverted_tail_burst_revolutions", burst_rev, "rev",
                    "revolutions at which the inverted-tail robot bursts",
                    f"capstan with fitted mu_c = {self.cal.wrap.mu_mean:.3f}; burst "
                    f"{burst / KPA:.1f} kPa; with mu_c = {paper_mu} it would burst at "
                    f"{burst_rev_paper_mu:.2f} rev")
        rolled_pressure, rolled_burst = out["rolled"]
        reached = rolled_burst if rolled_burst is not None else float(revs[-1])
        self.diag["rolled_tail_pressure_kpa"] = [float(rolled_pressure.min() / KPA),
                                                 float(rolled_pressure.max() / KPA)]
        self.metric("rolled_tail_max_revolutions", reached, "rev",
                    "revolutions the rolled-tail robot reaches",
                    f"pressure {rolled_pressure.min() / KPA:.2f}-{rolled_pressure.max() / KPA:.2f} "
                    "kPa; the path ends at the robot's full length")

    def _burst_revolutions(self, vine: VineProperties, mu: float, burst: float) -> float:
        """Wrap (rev) at which Y + C exp(mu theta) / A reaches ``burst``."""
        body = vine.body
        excess = (burst - body.yield_pressure) * body.area / body.hold_tension_n
        return float(np.log(excess) / mu / (2 * np.pi))

    def compliance(self):
        c = self.p.compliance
        case = self.p.all_axial_path
        geometry = compile_path(case.path)
        s = evaluation_positions(geometry, self.step(case.step_cm))

        def peaks(shear_12):
            result = {}
            for name, angle in (("rigid", c.rigid_thread_angle_deg),
                                ("compliant", c.compliant_thread_angle_deg)):
                axial, shear = off_axis_stiffness(c.thread_stiffness_n_per_m,
                                                  c.thread_stiffness_n_per_m, shear_12,
                                                  c.poisson_ratio, np.deg2rad(angle))
                vine = self.vine(c.diameter_cm, case.material_length_cm * CM,
                                 axial_stiffness=axial, shear_stiffness=shear)
                result[name] = (vine, required_pressure(s, geometry, vine))
            return result

        base = peaks(c.weave_shear_stiffness_n_per_m)
        rigid_peak = base["rigid"][1].max()
        compliant_vine, compliant_pressure = base["compliant"]
        ratio = rigid_peak / compliant_pressure.max()
        body = compliant_vine.body
        sideways = threshold_pressure(body.yield_pressure, body.radius,
                                      tail_tension(s, geometry, compliant_vine))
        sweep = np.asarray(c.shear_ratio_sweep)
        ratios = []
        for r in sweep:
            p = peaks(r * c.thread_stiffness_n_per_m)
            ratios.append(p["rigid"][1].max() / p["compliant"][1].max())
        self.metric("compliance_peak_pressure_ratio", float(ratio), "",
                    "peak pressure, rigid / compliant body, all-axial path",
                    "orthotropic fabric rotated 0 vs 45 deg, then Fichter eq. 2.9; "
                    f"if the compliant body's walls all turned into transverse buckles the "
                    f"ratio would be {rigid_peak / sideways.max():.1f}")
        self.metric("compliance_ratio_vs_shear_ratio", [float(v) for v in ratios], "",
                    "peak ratio for G_12 / E_1 in the sweep",
                    f"G_12 / E_1 = {sweep.tolist()}; chosen fabric at "
                    f"{c.weave_shear_stiffness_n_per_m / c.thread_stiffness_n_per_m:g}")
        self.figures.append(save(compliance_figure(s, base, sweep, ratios), self.out_dir,
                                 "compliance.png",
                                 "Fig. 2.8 analogue: rigid vs bias-cut compliant fabric"))

    def differences(self) -> str:
        """Report text explaining where and why our numbers differ from the text's."""
        return text.differences({**{k: m.value for k, m in self.metrics.items()}, **self.diag},
                                self.p)


# ----------------------------------------------------------------- figures
def wrap_test_figure(angles, loaded, tensions, unloaded, y, fit: WrapTestFit, masses, scan_d,
                     scan_mu, scan_rmse):
    """Table 2.1 with the capstan fits, and the fit against the assumed diameter."""
    fig, axes = new_figure(ncols=2)
    ax = axes[0, 0]
    fine = np.linspace(angles.min() * 0.8, angles.max() * 1.05, 200)
    rows = [*zip(masses, loaded, tensions, fit.mu_loaded),
            (0.0, unloaded, fit.hold_tension, fit.mu_mean)]
    for mass, data, tension, mu in rows:
        line = ax.plot(fine / np.pi, wrap_test_pressure(fine, tension, mu, y, fit.radius) / KPA,
                       label=f"{mass:g} g model (mu_c={mu:.3f})")
        ax.plot(angles / np.pi, data / KPA, "o", color=line[0].get_color())
    ax.set_xlabel("wrap angle (pi rad)")
    ax.set_ylabel("growth pressure (kPa)")
    ax.set_title(f"Wrap test, Table 2.1 (D = {2 * fit.radius / CM:.2f} cm)")
    ax.legend()
    ax = axes[0, 1]
    ax.plot(scan_d, scan_mu, "b-", label="mean mu_c")
    ax.set_xlabel("assumed wrap-test robot diameter (cm)")
    ax.set_ylabel("mean mu_c", color="b")
    twin = ax.twinx()
    twin.plot(scan_d, scan_rmse, "r--", label="12-point RMSE")
    twin.set_ylabel("12-point RMSE (kPa)", color="r")
    ax.axvline(2 * fit.radius / CM, color="k", lw=0.8)
    ax.set_title("the fit depends on the unstated diameter")
    return fig


def axial_figure(radius, lengths, measured, printed, two, one: AxialFit, diameter_cm):
    """Table 2.2 with eq. 2.9 fitted two ways."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    fine = np.linspace(lengths.min() * 0.8, lengths.max() * 1.1, 200)
    ax.plot(lengths / CM, measured / KPA, "ko", label="measured (Table 2.2)")
    ax.plot(lengths / CM, printed / KPA, "rs", mfc="none", label="printed prediction")
    ax.plot(fine / CM, critical_pressure(radius, fine, two.axial_stiffness,
                                         two.shear_stiffness) / KPA,
            label=f"eq. 2.9, fitted E t, G t (MAPE {two.mape:.1f} %)")
    ax.plot(fine / CM, critical_pressure(radius, fine, one.axial_stiffness,
                                         one.shear_stiffness) / KPA, "--",
            label=f"eq. 2.9, t = {one.thickness / UM:.0f} um (MAPE {one.mape:.1f} %)")
    ax.set_xlabel("free length (cm)")
    ax.set_ylabel("critical pressure P_cr (kPa)")
    ax.set_title(f"Axial self-buckling, D = {diameter_cm:g} cm")
    ax.legend()
    return fig


def transverse_figure(radius, lengths, incidences, grid, wall_mu, diameter_cm, samples):
    """theta_min (eq. 2.6) for three frictions and the predicted grid."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    fine = np.linspace(lengths.min() * 0.5, lengths.max() * 1.2, samples)
    for mu in sorted({0.0, wall_mu, 2 * wall_mu}):
        ax.plot(fine / CM, np.rad2deg(theta_min(radius, fine, mu)),
                label=f"theta_min, mu={mu:g}")
    L, S = np.meshgrid(lengths, incidences, indexing="ij")
    ax.plot(L[grid] / CM, np.rad2deg(S[grid]), "go", label="predicted buckle")
    ax.plot(L[~grid] / CM, np.rad2deg(S[~grid]), "rx", label="predicted no buckle")
    ax.set_xlabel("unsupported length L (cm)")
    ax.set_ylabel("angle of incidence (deg)")
    ax.set_title(f"Transverse buckling, D = {diameter_cm:g} cm")
    ax.legend()
    return fig


def path_figure(geometry: PathGeometry, vine: VineProperties, s, pressure, band):
    """The tortuous path with its contacts, and the pressure along it with the yield band."""
    fig, axes = new_figure(ncols=2)
    xy = centerline(geometry)
    ax = axes[0, 0]
    ax.plot(xy[:, 0] / CM, xy[:, 1] / CM, "k-", lw=3, alpha=0.4)
    axial = axial_contacts(geometry, vine)
    idx = np.clip(np.searchsorted(np.linspace(0, geometry.length, len(xy)),
                                  geometry.contact_position), 0, len(xy) - 1)
    for i, label in enumerate(geometry.labels):
        marker = "rs" if axial[i] else "g^"
        ax.plot(xy[idx[i], 0] / CM, xy[idx[i], 1] / CM, marker)
        ax.annotate(label, xy[idx[i]] / CM, textcoords="offset points", xytext=(4, 4),
                    fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_title("path (red: axial buckle, green: transverse)")
    ax = axes[0, 1]
    ax.fill_between(s / CM, band["min"] / KPA, band["max"] / KPA, alpha=0.15,
                    label="yield min-max")
    ax.fill_between(s / CM, band["sd_low"] / KPA, band["sd_high"] / KPA, alpha=0.3,
                    label="yield +/- 1 SD")
    ax.plot(s / CM, pressure / KPA, "b-", label="eq. 2.10, mean yield")
    ax.set_xlabel("tip position along the path (cm)")
    ax.set_ylabel("required pressure (kPa)")
    twin = ax.twinx()
    twin.plot(s / CM, np.rad2deg(body_curvature(s, geometry)), "k:",
              label="accumulated curvature")
    twin.set_ylabel("accumulated curvature (deg)")
    ax.legend(loc="upper left")
    twin.legend(loc="lower right")
    ax.set_title(f"composite model, D = {vine.body.diameter_cm:g} cm")
    return fig


def scale_figure(rows: list[dict], curves: list[tuple]):
    """Pressure along the all-axial path for each diameter, up to where it bursts."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    for row, (s, pressure) in zip(rows, curves):
        line = ax.plot(s / CM, pressure / KPA, label=f"D = {row['diameter']:g} cm"
                       + ("" if row["completes"] else " (bursts)"))
        ax.axhline(row["burst"] / KPA, color=line[0].get_color(), ls="--", lw=0.8)
    ax.set_xlabel("tip position along the path (cm)")
    ax.set_ylabel("required pressure (kPa); dashed: burst")
    ax.set_title("scale on an all-axial-buckle path")
    ax.legend()
    return fig


def tail_figure(curves: dict, burst: float, d: float):
    """Pressure against revolutions for the inverted and the rolled tail."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    for name, (revs, pressure) in curves.items():
        ax.plot(revs, pressure / KPA, label=f"{name} tail")
    ax.axhline(burst / KPA, color="k", ls="--", label="burst")
    ax.set_xlabel("revolutions between the cylinders")
    ax.set_ylabel("required pressure (kPa)")
    ax.set_yscale("log")
    ax.set_title(f"rolled vs inverted tail, D = {d:g} cm")
    ax.legend()
    return fig


def compliance_figure(positions, base: dict, sweep, ratios):
    """Rigid vs compliant fabric along the path, and the ratio against the fabric shear."""
    fig, axes = new_figure(ncols=2)
    ax = axes[0, 0]
    for name, (vine, pressure) in base.items():
        ax.plot(positions / CM, pressure / KPA, label=f"{name} (E t = {vine.axial_stiffness:.0f}, "
                                              f"G t = {vine.shear_stiffness:.0f} N/m)")
    ax.set_xlabel("tip position along the path (cm)")
    ax.set_ylabel("required pressure (kPa)")
    ax.set_title("membrane compliance on an all-axial path")
    ax.legend(fontsize=8)
    ax = axes[0, 1]
    ax.semilogx(sweep, ratios, "o-")
    ax.set_xlabel("weave shear / thread stiffness, G_12 / E_1")
    ax.set_ylabel("peak pressure ratio, rigid / compliant")
    ax.set_title("sensitivity to the unmeasured fabric shear")
    return fig
