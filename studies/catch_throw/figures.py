"""The figures of the ``catch-throw`` study."""

from pathlib import Path

import numpy as np

from studies.plotting import new_figure, save
from studies.report import Figure


def catch_figure(out_dir: Path, results) -> Figure:
    """Top view of the ball's and the tip's paths of the first five catches per direction."""
    fig, axes = new_figure(ncols=2, width=5.0, height=4.2)
    for direction in (1, 2):
        rows = [r for r in results
                if r.label.startswith(f"dir{direction}") and r.mode == "intercept"]
        ax = axes[0, direction - 1]
        for r in rows[:5]:
            if r.ball is not None:
                ax.plot(r.ball[:, 0], r.ball[:, 1], color="tab:orange", lw=0.7)
                ax.plot(r.tip[:, 0], r.tip[:, 1], color="tab:blue", lw=0.7,
                        ls="-" if r.success else ":")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"direction {direction}: ball (orange), tip (blue; dotted: missed)",
                     fontsize=9)
    return save(fig, out_dir, "catches.png", "Fig. 4.11 analogue: ball and tip paths (top view) "
                "of the first five intercept catches per direction")


def reach_figure(out_dir: Path, reach, bins, bin_radius_m: float) -> Figure:
    """Top view of the fixed bins against the ballistic reach bound, drawn before any throw."""
    fig, axes = new_figure(width=5.0, height=4.6)
    ax = axes[0, 0]
    angle = np.linspace(0, 2 * np.pi, 181)
    for radius, style, label in ((reach.radius_m, ":", "farthest tip in training"),
                                 (reach.bound_m, "-", "reach bound")):
        ax.plot(radius * np.cos(angle), radius * np.sin(angle), "k", ls=style, lw=1.0,
                label=f"{label} ({radius:.2f} m)")
    for b, (x, y) in enumerate(bins, start=1):
        inside = np.hypot(x, y) <= reach.bound_m
        ax.plot(x + bin_radius_m * np.cos(angle), y + bin_radius_m * np.sin(angle),
                color="tab:green" if inside else "tab:red", lw=1.5)
        ax.annotate(f"bin {b}", (x, y), ha="center", va="center", fontsize=8)
    # Framed on the bins and the tip's reach; a bound far beyond them is drawn off the frame.
    span = 1.4 * max(max(np.hypot(x, y) for x, y in bins) + bin_radius_m, reach.radius_m)
    ax.set_xlim(-span, span)
    ax.set_ylim(-span, span)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"peak tip speed {reach.peak_speed_mps:.2f} m/s, bound {reach.bound_m:.2f} m"
                 f"{' (off the frame)' if reach.bound_m > span else ''}: bins within it green, "
                 "beyond it red", fontsize=8)
    return save(fig, out_dir, "reach.png", "The fixed bins and the ballistic reach bound (peak "
                "tip speed at the best angle from the highest tip), computed before any throw")


def throw_figure(out_dir: Path, results, bins, numbers, bin_radius_m: float,
                 bin_height_m: float) -> Figure:
    """Side view of the planned and executed tip paths and the ball's flight, per thrown bin.

    The view is along the bin's direction from the axis (x for a bin on the x axis).
    """
    fig, axes = new_figure(ncols=max(len(numbers), 1), width=4.0, height=4.0)
    for column, b in enumerate(numbers):
        ax = axes[0, column]
        centre = np.asarray(bins[b - 1], float)
        direction = centre / np.linalg.norm(centre) if np.any(centre) else np.array([1.0, 0.0])
        rows = [r for r in results if r.label.startswith(f"bin{b}[") and r.attempts]
        for r in rows[:3]:
            for attempt, style in ((r.attempts[0], ":"), (r.attempts[-1], "-")):
                if attempt.tip is None:
                    continue
                ax.plot(attempt.planned_tip[:, :2] @ direction, attempt.planned_tip[:, 2], "--",
                        color="tab:green", lw=0.8)
                ax.plot(attempt.tip[:, :2] @ direction, attempt.tip[:, 2], color="tab:blue",
                        lw=0.8, ls=style)
                ax.plot(attempt.ball[:, :2] @ direction, attempt.ball[:, 2],
                        color="tab:orange", lw=0.8, ls=style)
        along = float(np.linalg.norm(centre))
        ax.plot([along - bin_radius_m, along + bin_radius_m], [bin_height_m] * 2, color="k", lw=3)
        ax.set_xlabel("distance along the bin's bearing (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"bin {b}: first (dotted) and last throw", fontsize=8)
    return save(fig, out_dir, "throws.png", "Fig. 4.12 analogue: planned tip (green dashed), "
                "tip tracked by Koopman-LQR (blue) and the ball's flight (orange), first and "
                "last attempt")


def first_miss_figure(out_dir: Path, groups: dict, numbers, bin_radius_m: float) -> Figure:
    """First-attempt misses per bin, one bar per group.

    Args:
        groups: {name: [(label such as ``bin1[0]``, first ThrowAttempt or None), ...]}.
    """
    fig, axes = new_figure(width=6.0, height=3.8)
    ax = axes[0, 0]
    width = 0.8 / max(len(groups), 1)
    for g, (name, attempts) in enumerate(groups.items()):
        for column, b in enumerate(numbers):
            misses = [1000 * a.error for label, a in attempts
                      if label.split("[")[0].lstrip("abcdefghijklmnopqrstuvwxyz") == str(b)
                      and a is not None and np.isfinite(a.error)]
            if misses:
                ax.bar(column + (g - (len(groups) - 1) / 2) * width, np.median(misses), width,
                       color=f"C{g}", label=name if column == 0 else None)
    ax.axhline(1000 * bin_radius_m, color="k", ls="--", lw=1, label="bin radius")
    ax.set_xticks(range(len(numbers)), [f"bin {b}" for b in numbers])
    ax.set_ylabel("first-attempt miss (mm, median)")
    ax.legend(fontsize=7)
    return save(fig, out_dir, "first_misses.png", "First throws per bin, before any correction: "
                "the same plans on the Koopman model run open loop and tracked by Koopman-LQR, "
                "and plans on the model retrained on throw-like data, tracked")
