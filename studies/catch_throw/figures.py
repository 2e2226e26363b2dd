"""The figures of the ``catch-throw`` study."""

from pathlib import Path

from studies.plotting import new_figure, save
from studies.report import Figure


def catch_figure(out_dir: Path, results) -> Figure:
    """Top view of the ball's and the tip's paths of the first five swings per direction."""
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
    return save(fig, out_dir, "catches.png", "Fig. 4.11 analogue: ball and tip paths (top view) "
                "of the first five swings per direction")


def throw_figure(out_dir: Path, results, bins, bin_radius_m: float,
                 bin_height_m: float) -> Figure:
    """Side view of the planned and executed tip paths and the ball's flight, per bin."""
    fig, axes = new_figure(ncols=2, width=5.5, height=4.2)
    for b in (1, 2):
        ax = axes[0, b - 1]
        rows = [r for r in results if r.label.startswith(f"bin{b}") and r.attempts]
        for r in rows[:3]:
            h = r.attempts[-1]
            if h.tip is None:
                continue
            ax.plot(h.planned_tip[:, 0], h.planned_tip[:, 2], "--", color="tab:green", lw=0.8)
            ax.plot(h.tip[:, 0], h.tip[:, 2], color="tab:blue", lw=0.8)
            ax.plot(h.ball[:, 0], h.ball[:, 2], color="tab:orange", lw=0.8)
        centre = bins[b - 1]
        ax.plot([centre[0] - bin_radius_m, centre[0] + bin_radius_m], [bin_height_m] * 2,
                color="k", lw=3)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"bin {b}: planned tip (green), tip (blue), ball (orange)", fontsize=8)
    return save(fig, out_dir, "throws.png", "Fig. 4.12 analogue: planned and executed tip paths "
                "and the ball's flight (side view, x-z), last correction")
