"""Figures of the ``srm`` study (Haggerty 2023, Figs. 3.4-3.8 analogues)."""

import numpy as np

from plants.common.units import KPA, MM
from plants.vine.srm import SrmRegime
from studies.plotting import new_figure


def spool_figure(radii, ideal_length, length, d, design_r):
    """Tail length on the spool against its radius, perfect and measured packing."""
    fig, axes = new_figure()
    ax = axes[0, 0]
    ax.plot(radii / MM, ideal_length, "m--", label="perfect packing")
    ax.plot(radii / MM, length, "b-",
            label=f"measured packing ({100 * d.packing_fraction:.1f} %)")
    ax.axhline(d.target_length_m, color="k", lw=0.8, label=f"{d.target_length_m:g} m target")
    ax.axvline(design_r / MM, color="gray", ls=":",
               label=f"the text's {d.design_spool_diameter_mm:g} mm spool")
    ax.set_xlabel("spool outer radius (mm)")
    ax.set_ylabel("tail length on the spool (m)")
    ax.set_title("Spool capacity, exact Archimedes arc length")
    ax.legend()
    return fig


def movement_figure(advance, area, samples, c, skin_diameter_mm):
    """The regimes of eq. 3.9 against pressure, and the Monte Carlo threshold spread."""
    fig, axes = new_figure(ncols=2)
    ax = axes[0, 0]
    pressure = np.linspace(0, 2 * advance, 200)
    ax.plot(pressure / KPA, pressure * area / 2, "k-", label="P A / 2")
    ax.axhspan(0, c.friction_force_mean_n - c.inversion_force_mean_n, color="g", alpha=0.2,
               label=SrmRegime.HOLDS.value)
    ax.axhspan(c.friction_force_mean_n - c.inversion_force_mean_n,
               c.friction_force_mean_n + c.inversion_force_mean_n, color="y", alpha=0.2,
               label=SrmRegime.CREEPS.value)
    ax.axhspan(c.friction_force_mean_n + c.inversion_force_mean_n,
               pressure[-1] * area / 2, color="r", alpha=0.15, label=SrmRegime.ADVANCES.value)
    ax.set_xlabel("body pressure (kPa)")
    ax.set_ylabel("force (N)")
    ax.set_title(f"SRM movement regimes (eq. 3.9), D = {skin_diameter_mm:g} mm")
    ax.legend()
    ax = axes[0, 1]
    ax.hist(samples / KPA, bins=40, color="gray")
    ax.axvline(advance / KPA, color="r", label="nominal threshold")
    ax.set_xlabel("advance threshold (kPa)")
    ax.set_ylabel("Monte Carlo samples")
    ax.set_title("threshold from F_fric, F_I uncertainty")
    ax.legend()
    return fig


def workspace_figure(w, total, limits, obstacle, free_tips, held_tips):
    """Fig. 3.4: PRP tips for three SRM positions, and sampled workspaces with an obstacle."""
    fig, axes = new_figure(ncols=2, width=5.5, height=5.0)
    ax = axes[0, 0]
    theta = np.linspace(limits.lower, limits.upper, 60)
    for fraction in w.l1_fractions:
        l1 = fraction * total
        l2 = np.linspace(w.min_last_length, (total - l1) / 2, 25)
        if l2[-1] < w.min_last_length:
            continue
        L2, TH = np.meshgrid(l2, theta)
        ax.plot((l1 + L2 * np.cos(TH)).ravel(), (L2 * np.sin(TH)).ravel(), ".", ms=3,
                label=f"L1 = {100 * fraction:.0f} %")
    ax.set_title("(A) no obstacle")
    ax = axes[0, 1]
    ax.plot(free_tips[:, 0], free_tips[:, 1], ".", ms=3, color="gray", label="W_o")
    ax.plot(held_tips[:, 0], held_tips[:, 1], ".", ms=3, color="tab:orange",
            label="W_1 (obstacle)")
    ax.plot([obstacle.distance], [0.0], "ks", ms=6, label="obstacle")
    ax.set_title("(B) with one obstacle")
    for ax in axes[0]:
        ax.set_aspect("equal")
        ax.set_xlabel("x (fraction of L_max)")
        ax.set_ylabel("y (fraction of L_max)")
        ax.legend(fontsize=8)
    return fig


def heatmap_figure(w, xs, ys, ranges, cc_counts, obstacle):
    """Fig. 3.5: orientation ranges of the SRM robot and of a constant-curvature one."""
    fig, axes = new_figure(ncols=2, width=5.5, height=5.0)
    extent = [xs[0], xs[-1], ys[0], ys[-1]]
    image = axes[0, 0].imshow(ranges.reshape(len(ys), len(xs)), origin="lower",
                              extent=extent, cmap="viridis")
    fig.colorbar(image, ax=axes[0, 0], label="tip-orientation range (deg)")
    axes[0, 0].set_title("SRM, one obstacle")
    image = axes[0, 1].imshow(cc_counts.reshape(len(ys), len(xs)), origin="lower",
                              extent=extent, cmap="magma", vmin=0, vmax=2)
    fig.colorbar(image, ax=axes[0, 1], label="number of orientations")
    axes[0, 1].set_title("constant curvature, one obstacle")
    for ax in axes[0]:
        ax.plot([obstacle.distance], [0.0], "ws", mec="k")
        for point in (w.target_near, w.target_away, w.target_extent):
            ax.plot(*point, "r+", ms=10)
        ax.set_xlabel("x (fraction of L_max)")
        ax.set_ylabel("y (fraction of L_max)")
    return fig


def peg_course_figure(angles, peaks: dict, skin_diameter_mm: float):
    fig, axes = new_figure()
    ax = axes[0, 0]
    for name, values in peaks.items():
        ax.plot(angles, values / KPA, "o-", label=name)
    ax.set_xlabel("path angle (deg)")
    ax.set_ylabel("pressure to grow (kPa)")
    ax.set_title(f"Serpentine peg course, D = {skin_diameter_mm:g} mm")
    ax.legend()
    return fig
