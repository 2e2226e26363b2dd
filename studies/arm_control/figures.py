"""The figures of the ``arm-control`` study."""

from pathlib import Path

import numpy as np

from studies.plotting import new_figure, save
from studies.report import Figure


def _circles_in_turn(grid, dt: float):
    """(row, time axis, run) of each finished circle: one row per radius, its frequencies laid
    end to end in time with 0.5 s between them (``grid``: a CircleGrid; ``dt``: period, s)."""
    for i, R in enumerate(grid.radii_mm):
        t0 = 0.0
        for f in grid.frequencies_hz:
            run = grid.runs[(R, f)]
            if run.record.diverged:
                continue
            t = t0 + np.arange(len(run.reference)) * dt
            yield i, t, run
            t0 = t[-1] + 0.5


def circles_figure(out_dir: Path, grid, dt: float, mid: float) -> Figure:
    """Fig. 4.9: per radius, tip x against its reference and muscle 1's input split, with
    the frequencies in turn (``grid``: a CircleGrid; ``dt``: the period, s; ``mid``: the
    middle of the command range, about which the dynamic input is drawn)."""
    radii, frequencies = grid.radii_mm, grid.frequencies_hz
    fig, axes = new_figure(ncols=2, nrows=len(radii), width=6.5, height=2.4)
    for i, t, run in _circles_in_turn(grid, dt):
        rec = run.record
        axes[i, 0].plot(t, 1000 * run.reference[:, 0], color="tab:blue", lw=0.8)
        axes[i, 0].plot(t, 1000 * rec.tip[:, 0], color="tab:red", lw=0.8)
        axes[i, 1].plot(t, rec.duty[:, 0], color="tab:blue", lw=0.7)
        axes[i, 1].plot(t, rec.u_static[:, 0], color="goldenrod", lw=0.7)
        axes[i, 1].plot(t, mid + rec.u_dynamic[:, 0], color="tab:red", lw=0.7)
    for i, R in enumerate(radii):
        axes[i, 0].set_ylabel(f"R = {R:g} mm\ntip x (mm)")
        axes[i, 1].set_ylabel("muscle 1 input")
    axes[0, 0].set_title("reference (blue), tip (red); frequencies in turn")
    axes[0, 1].set_title(f"total (blue), static G z_ref (yellow), {mid:g} + dynamic (red)")
    axes[-1, 0].set_xlabel("time (s)")
    return save(fig, out_dir, "circles.png", "Fig. 4.9 analogue: circles in the X-Y plane at "
                f"{frequencies} Hz, the dissertation's controller")


def circle_grid_figure(out_dir: Path, grids: dict) -> Figure:
    """The RMS error (% of the radius) over the grid, one panel per controller's CircleGrid."""
    fig, axes = new_figure(ncols=len(grids), width=5.0, height=3.6)
    for ax, (name, grid) in zip(axes[0], grids.items()):
        radii, frequencies = grid.radii_mm, grid.frequencies_hz
        pct = grid.pct_radius()
        values = np.array([[pct[(R, f)] for f in frequencies] for R in radii])
        im = ax.imshow(values, cmap="viridis_r", aspect="auto", vmin=0)
        for (i, j), value in np.ndenumerate(values):
            ax.text(j, i, f"{value:.0f}", ha="center", va="center", color="w", fontsize=8)
        ax.set_xticks(range(len(frequencies)), frequencies)
        ax.set_yticks(range(len(radii)), radii)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("radius (mm)")
        ax.set_title(f"{name}: RMS error, % of radius", fontsize=9)
        fig.colorbar(im, ax=ax)
    return save(fig, out_dir, "circle_grid.png", "RMS tip error over the circle grid: the "
                "dissertation's controller and the improved reference")


def sweep_figure(out_dir: Path, delays: dict, minutes: dict, training_minutes: float,
                 base_delays: int) -> Figure:
    """Fig. 4.13B: the steady pointing error (PointingError per setting) against the delays
    and the training minutes."""
    fig, axes = new_figure(ncols=2, width=5.0, height=3.6)
    axes[0, 0].plot(list(delays), [1000 * v.steady_m for v in delays.values()], "o-")
    axes[0, 0].set_xlabel("delays")
    axes[0, 0].set_ylabel("mean steady pointing error (mm)")
    axes[0, 1].plot(list(minutes), [1000 * v.steady_m for v in minutes.values()], "o-")
    axes[0, 1].set_xlabel("training minutes")
    return save(fig, out_dir, "delays_minutes_closed_loop.png", "Fig. 4.13B analogue: "
                f"closed-loop pointing error vs delays ({training_minutes:g} min) and training "
                f"minutes ({base_delays} delays); missing points diverged")


def disturbance_figure(out_dir: Path, record, recovery, starts, dt: float,
                       tolerance_mm: float) -> Figure:
    """Fig. A.5: the tip error (ImpulseRecovery) with the impulses marked, and the effort
    split of muscle 1 (``record``: the LoopRecord)."""
    fig, axes = new_figure(nrows=2, width=8.0, height=2.6)
    t = np.arange(len(recovery.error)) * dt
    axes[0, 0].plot(t, 1000 * recovery.error)
    axes[0, 0].axhline(tolerance_mm, color="0.5", ls="--", lw=0.8)
    axes[0, 0].set_ylabel("tip error (mm)")
    for s in starts:
        axes[0, 0].axvline(s * dt, color="tab:red", lw=0.6)
    axes[1, 0].plot(t, record.u_static[:, 0], color="goldenrod", label="static")
    axes[1, 0].plot(t, record.u_dynamic[:, 0], color="tab:red", label="dynamic")
    axes[1, 0].set_ylabel("muscle 1 input")
    axes[1, 0].set_xlabel("time (s)")
    axes[1, 0].legend(fontsize=7)
    return save(fig, out_dir, "disturbance.png", "Fig. A.5 analogue: three tip impulses (red "
                "lines) under a static reference; the effort split")


def moving_figure(out_dir: Path, names, references, records, speed_mps: float) -> Figure:
    """Fig. 4.10: the moving target and the tip (top view), one panel per arm."""
    fig, axes = new_figure(ncols=len(names), width=4.5, height=4.5)
    for ax, name, reference, rec in zip(axes[0], names, references, records):
        if rec.diverged:
            continue
        ax.plot(reference[:, 0], reference[:, 1], color="tab:blue", lw=0.8, label="target")
        ax.plot(rec.tip[:, 0], rec.tip[:, 1], color="tab:red", lw=0.8, label="tip")
        ax.set_aspect("equal")
        ax.set_title(name)
        ax.legend(fontsize=7)
    return save(fig, out_dir, "moving_target.png", "Fig. 4.10 analogue: tracking a target "
                f"moved through the workspace at up to {speed_mps:g} m/s")


def yz_figure(out_dir: Path, grid, dt: float) -> Figure:
    """Fig. A.3: per radius, the tip's y and z against their references, frequencies in turn."""
    radii, frequencies = grid.radii_mm, grid.frequencies_hz
    fig, axes = new_figure(ncols=2, nrows=len(radii), width=6.5, height=2.4)
    for i, t, run in _circles_in_turn(grid, dt):
        for j in (0, 1):
            axes[i, j].plot(t, 1000 * run.reference[:, j + 1], "--", color="tab:blue", lw=0.8)
            axes[i, j].plot(t, 1000 * run.record.tip[:, j + 1], color="tab:red", lw=0.8)
    for i, R in enumerate(radii):
        axes[i, 0].set_ylabel(f"R = {R:g} mm\ntip y (mm)")
        axes[i, 1].set_ylabel("tip z (mm)")
    axes[0, 0].set_title("Y: reference (dashed), tip (solid)")
    axes[0, 1].set_title("Z: reference (dashed), tip (solid)")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    return save(fig, out_dir, "circles_yz.png", "Fig. A.3 analogue: the Y and Z components of "
                f"the circles at {frequencies} Hz, the dissertation's controller")


def workspace_figure(out_dir: Path, holds: dict, tolerance_mm: float) -> Figure:
    """Movies S1/S5: per arm, the held tip angle and error at each workspace target."""
    fig, axes = new_figure(ncols=2, width=4.2, height=3.4)
    for name, h in holds.items():
        axes[0, 0].plot(h.target_angle_deg, h.angle_deg, "o-", label=name)
        axes[0, 1].plot(h.target_angle_deg, 1000 * h.error_m, "o-", label=name)
    top = max([1.0] + [float(np.nanmax(h.target_angle_deg)) for h in holds.values()])
    axes[0, 0].plot([0, top], [0, top], ":", color="grey", label="target")
    axes[0, 1].axhline(tolerance_mm, ls=":", color="grey", label="tolerance")
    axes[0, 0].set_xlabel("target's tip angle in training (deg)")
    axes[0, 0].set_ylabel("held tip angle (deg)")
    axes[0, 1].set_xlabel("target's tip angle in training (deg)")
    axes[0, 1].set_ylabel("held tip error (mm)")
    for ax in axes[0]:
        ax.legend(fontsize=8)
    return save(fig, out_dir, "workspace_tour.png", "Movies S1/S5 analogue: targets across the "
                "workspace from low to high deflection; each arm under its own controller "
                "(the dissertation's unless `arm_controllers` sets one)")
