"""Figures of the ``vine-environment`` study (Haggerty 2023, Figs. 2.4-2.11 analogues)."""

import numpy as np

from plants.common.units import CM, KPA, UM
from plants.vine.buckling import critical_pressure, theta_min
from plants.vine.calibration import AxialFit, WrapDiameterScan, WrapTestFit, wrap_test_pressure
from plants.vine.design import ComplianceResult, PathEvaluation, ScaleRow, TailComparison
from plants.vine.path import PathGeometry, VineProperties, body_curvature, centerline
from studies.plotting import new_figure


def wrap_test_figure(angles, loaded, tensions, unloaded, y, fit: WrapTestFit, masses,
                     scan: WrapDiameterScan):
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
    ax.plot(scan.diameter_cm, scan.mu_mean, "b-", label="mean mu_c")
    ax.set_xlabel("assumed wrap-test robot diameter (cm)")
    ax.set_ylabel("mean mu_c", color="b")
    twin = ax.twinx()
    twin.plot(scan.diameter_cm, scan.rmse / KPA, "r--", label="12-point RMSE")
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


def path_figure(geometry: PathGeometry, vine: VineProperties, ev: PathEvaluation):
    """The tortuous path with its contacts, and the pressure along it with the yield band."""
    fig, axes = new_figure(ncols=2)
    xy = centerline(geometry)
    ax = axes[0, 0]
    ax.plot(xy[:, 0] / CM, xy[:, 1] / CM, "k-", lw=3, alpha=0.4)
    axial, s, band = ev.axial, ev.positions, ev.band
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
    ax.plot(s / CM, ev.pressure / KPA, "b-", label="eq. 2.10, mean yield")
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


def scale_figure(rows: list[ScaleRow]):
    """Pressure along the all-axial path for each diameter, up to where it bursts."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    for row in rows:
        line = ax.plot(row.positions / CM, row.pressure / KPA, label=f"D = {row.diameter:g} cm"
                       + ("" if row.completes else " (bursts)"))
        ax.axhline(row.burst / KPA, color=line[0].get_color(), ls="--", lw=0.8)
    ax.set_xlabel("tip position along the path (cm)")
    ax.set_ylabel("required pressure (kPa); dashed: burst")
    ax.set_title("scale on an all-axial-buckle path")
    ax.legend()
    return fig


def tail_figure(tails: TailComparison, d: float):
    """Pressure against revolutions for the inverted and the rolled tail."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    for name in tails.pressure:
        revs, pressure = tails.until_burst(name)
        ax.plot(revs, pressure / KPA, label=f"{name} tail")
    ax.axhline(tails.burst / KPA, color="k", ls="--", label="burst")
    ax.set_xlabel("revolutions between the cylinders")
    ax.set_ylabel("required pressure (kPa)")
    ax.set_yscale("log")
    ax.set_title(f"rolled vs inverted tail, D = {d:g} cm")
    ax.legend()
    return fig


def compliance_figure(base: ComplianceResult, sweep, ratios):
    """Rigid vs compliant fabric along the path, and the ratio against the fabric shear."""
    fig, axes = new_figure(ncols=2)
    ax = axes[0, 0]
    for name, vine in base.vines.items():
        ax.plot(base.positions / CM, base.pressure[name] / KPA,
                label=f"{name} (E t = {vine.axial_stiffness:.0f}, "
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
