"""Figures of the ``airway-sweep`` study, drawn from its sweep tables."""

from pathlib import Path

import numpy as np
from matplotlib.patches import Rectangle

from airway.attempt import OUTCOMES
from studies.plotting import new_figure, save
from studies.report import Figure


def _heat(ax, frame, xcol, ycol, xlabel, ylabel, title):
    """Mean success of ``frame`` over two factor columns, as a labelled heat map.

    The rate of a cell counts its attempts with a clinical outcome only; a
    cell with none (every attempt not placed or failed in the solver) is
    left blank and marked "n/a".
    """
    rate = frame["success"].astype(float).where(frame["failure_mode"].isin(OUTCOMES))
    table = rate.groupby([frame[ycol], frame[xcol]]).mean().unstack()
    im = ax.imshow(table.values, vmin=0, vmax=1, cmap="viridis", aspect="auto", origin="lower")
    ax.set_xticks(range(table.shape[1]), [f"{c:g}" if isinstance(c, float) else str(c)
                                          for c in table.columns], fontsize=7)
    ax.set_yticks(range(table.shape[0]), [str(r) for r in table.index], fontsize=7)
    for (i, j), v in np.ndenumerate(table.values):
        ax.text(j, i, "n/a" if np.isnan(v) else f"{v:.2f}", ha="center", va="center",
                fontsize=6, color="k" if np.isnan(v) else "w")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=8)
    ax.figure.colorbar(im, ax=ax, fraction=0.046)


# The maps figure's panels: (map, provider shown (None: all), x column, y column, x label,
# y label, title).
_PANELS = (
    ("size_vs_itg", None, "f_itg_cm", "f_size", "ITG (cm)", "size",
     "design 1 in trucorp_normal: size vs ITG"),
    ("placement_design1", None, "f_placement_scale", "f_provider", "placement SD x", "provider",
     "design 1 (mannequin): placement error"),
    ("placement", None, "f_placement_scale", "f_provider", "placement SD x", "provider",
     "design 2 (cadavers): placement error"),
    ("tissue", None, "f_epiglottis_modulus_scale", "f_tongue_stiffness_scale",
     "epiglottis modulus x", "tongue stiffness x", "design 2: tissue"),
    ("condition", "expert", "f_friction_scale", "f_condition", "friction x", "condition",
     "design 2, expert"),
    ("condition", "novice", "f_friction_scale", "f_condition", "friction x", "condition",
     "design 2, novice"),
)
NOT_VALIDATED = "surrogate not validated here"


def mark_not_validated(ax) -> None:
    """Hatches a map panel over its cells and writes ``NOT_VALIDATED`` across it."""
    ax.add_patch(Rectangle((0, 0), 1, 1, transform=ax.transAxes, fill=False, hatch="///",
                           edgecolor="0.85", linewidth=0, zorder=3))
    ax.text(0.5, 0.5, NOT_VALIDATED, transform=ax.transAxes, ha="center", va="center",
            fontsize=7, color="k", zorder=4,
            bbox=dict(boxstyle="round", facecolor="w", alpha=0.85, linewidth=0))


def draw_maps(axs, tables: dict, unvalidated: set[str]) -> None:
    """The six success-map panels of ``tables`` (map name -> sweep table) on a 2 x 3 grid.

    Every panel whose map is in ``unvalidated`` is hatched (``mark_not_validated``).
    """
    for ax, (name, who, x, y, xlabel, ylabel, title) in zip(
            [ax for row in axs for ax in row], _PANELS):
        frame = tables[name]
        if who is not None:
            frame = frame[frame["f_provider"] == who]
        _heat(ax, frame, x, y, xlabel, ylabel, title)
        if name in unvalidated:
            mark_not_validated(ax)


def maps_figure(out_dir: Path, size, place1, place, tissue, soiled,
                unvalidated: set[str]) -> Figure:
    """The six first-pass success maps from the sweeps' tables (one row per attempt).

    Args:
        out_dir: the study's output folder.
        size, place1, place, tissue, soiled: the tables of the maps size_vs_itg,
            placement_design1, placement, tissue and condition.
        unvalidated: the maps where the surrogate is not validated (hatched).
    """
    fig, axs = new_figure(3, 2, width=4.4, height=3.6)
    draw_maps(axs, dict(size_vs_itg=size, placement_design1=place1, placement=place,
                        tissue=tissue, condition=soiled), unvalidated)
    hatched = (f"; hatched where the surrogate is not validated against held-out Drake "
               f"attempts ({', '.join(sorted(unvalidated))})" if unvalidated
               else "; the surrogate is validated on every map")
    return save(fig, out_dir, "maps.png",
                "First-pass success maps (surrogate, cadavers unless noted); rates over the "
                "placed attempts, n/a where no attempt could be placed" + hatched)


def times_figure(out_dir: Path, times_s: np.ndarray, limit_s: float) -> Figure:
    """Histogram of the successes' times to intubate (s), with ``limit_s`` marked."""
    fig, axs = new_figure(1, 1, width=6.0, height=3.4)
    ax = axs[0][0]
    ax.hist(times_s, bins=40)
    ax.axvline(limit_s, color="k", ls="--", lw=0.8)
    ax.set_xlabel("time to intubate, successes (s)")
    return save(fig, out_dir, "times.png", "Design 2's time to intubate over the three settings")
