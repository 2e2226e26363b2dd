"""The figures of the ``arm-koopman`` study."""

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from controllers.koopman import KoopmanSpectrum, Observables
from controllers.koopman.evaluation import SegmentReconstruction
from studies.plotting import new_figure, save
from studies.report import Figure


def sweep_figure(out_dir: Path, who: str, state_dim: int, counts,
                 families: dict[str, list[Observables]], errors: dict[str, np.ndarray]) -> Figure:
    """Figs. 4.4-4.5: error against training samples, one panel per family of observables.

    Args:
        errors: per family, (len(observables), len(counts)) one-step errors.
    """
    fig, axes = new_figure(ncols=2, width=5.6)
    dims = sorted({o.dimension(state_dim) for fam in families.values() for o in fam})
    cmap = plt.get_cmap("viridis")
    colour = {c: cmap(i / max(1, len(dims) - 1)) for i, c in enumerate(dims)}
    for ax, (family, choices) in zip(axes[0], families.items()):
        for obs, row in zip(choices, errors[family]):
            m = obs.dimension(state_dim)
            ax.semilogy(counts, row, "o-", color=colour[m], label=f"{obs.label()} (m = {m})")
        ax.set_xlabel("training samples")
        ax.set_ylabel("one-step e_RMS (Sec. 4.2.6)")
        ax.set_title(f"{who}: {family}")
        ax.legend(fontsize=6)
    return save(fig, out_dir, "observables_sweep.png",
                "Figs. 4.4-4.5 analogue: one-step error vs training samples for monomials (left) "
                "and time delays (right); one colour per observable count")


def early_eigenvalues_figure(out_dir: Path, dt: float, spec: KoopmanSpectrum, power, chosen,
                             title: str) -> Figure:
    """Fig. 4.6: eigenvalues sized by mean mode power, the reduced model's in green."""
    fig, axes = new_figure(ncols=2, width=5.2, height=5.0)
    sizes = 400 * power / power.max()
    lam = spec.eigenvalues
    for ax, zoom in zip(axes[0], (False, True)):
        _unit_circle(ax, dt, rays=False)
        ax.scatter(lam.real, lam.imag, s=sizes, facecolor="none", edgecolor="0.5", lw=0.6,
                   label="all")
        ax.scatter(lam[chosen].real, lam[chosen].imag, s=sizes[chosen], facecolor="none",
                   edgecolor="tab:green", lw=1.2, label=f"{len(chosen)} most powerful")
        if zoom:
            ax.set_xlim(0.8, 1.02)
            ax.set_ylim(-0.25, 0.25)
        ax.set_title("zoom" if zoom else title)
        ax.legend(fontsize=7, loc="lower left")
    return save(fig, out_dir, "eigenvalues_early.png",
                "Fig. 4.6 analogue: Koopman eigenvalues sized by mean mode power; green, the "
                "modes of the reduced model")


def control_eigenvalues_figure(out_dir: Path, dt: float,
                               panels: list[tuple[str, KoopmanSpectrum, np.ndarray]]) -> Figure:
    """Fig. 4.8A-B: (title, spectrum, log10 max mode power) per panel, rays at 1-5 Hz."""
    fig, axes = new_figure(ncols=len(panels), width=5.2, height=5.0)
    for ax, (title, spec, log_power) in zip(axes[0], panels):
        _unit_circle(ax, dt, rays=True)
        sc = ax.scatter(spec.eigenvalues.real, spec.eigenvalues.imag, c=log_power,
                        cmap="magma_r", s=18)
        fig.colorbar(sc, ax=ax, label="log10 max mode power")
        ax.set_title(title)
    return save(fig, out_dir, "eigenvalues_control.png",
                "Fig. 4.8A-B analogue: state only (left) and two delays (right); rays mark 1-5 Hz")


def delays_minutes_figure(out_dir: Path, who: str, minutes, delays, table: np.ndarray,
                          control_minutes: float, control: dict, monomials: dict) -> Figure:
    """Fig. 4.13A: error against training minutes per delay count; delays vs monomials.

    Args:
        table: (len(delays), len(minutes)) errors (% of the arm length).
        control, monomials: error by delay count and by monomial order at ``control_minutes``.
    """
    fig, axes = new_figure(ncols=2, width=5.6)
    for d, row in zip(delays, table):
        axes[0, 0].plot(minutes, row, "o-", label=f"{d} delays")
    axes[0, 0].set_xlabel("training minutes")
    axes[0, 0].set_ylabel("one-step e_RMS (% of arm length, eq. A.2)")
    axes[0, 0].set_yscale("log")
    axes[0, 0].legend(fontsize=7)
    axes[0, 0].set_title(f"{who} on the circles")
    axes[0, 1].plot(list(control), list(control.values()), "o-", label="time delays")
    axes[0, 1].plot([q - 1 for q in monomials], list(monomials.values()), "s--",
                    label="monomials to order q (plotted at q - 1)")
    axes[0, 1].set_xlabel("delays")
    axes[0, 1].set_yscale("log")
    axes[0, 1].set_title(f"{control_minutes:g} training minutes")
    axes[0, 1].legend(fontsize=7)
    return save(fig, out_dir, "delays_minutes.png",
                "Fig. 4.13A analogue: one-step error on the circle runs vs training minutes and "
                "delays; monomials for comparison")


def reconstruction_figure(out_dir: Path, dt: float,
                          runs: dict[str, list[SegmentReconstruction]],
                          deflection_deg: dict[str, float], delays: int, freqs) -> Figure:
    """Fig. A.2: measured and predicted tip x of each level's segments, one row per level."""
    fig, axes = new_figure(nrows=len(runs), width=11.0, height=2.4)
    for i, (level, segments) in enumerate(runs.items()):
        t0 = 0.0
        for seg in segments:
            t = t0 + np.arange(len(seg.predicted)) * dt
            axes[i, 0].plot(t, 100 * seg.measured[:, -3], "--", color="tab:blue", lw=0.9)
            axes[i, 0].plot(t, 100 * seg.predicted[:, -3], color="tab:red", lw=0.9)
            t0 = t[-1] + dt
        axes[i, 0].set_ylabel("tip x (cm)")
        axes[i, 0].set_title(f"{level} deflection (tip up to {deflection_deg[level]:.0f} deg): "
                             "measured dashed, model red", fontsize=9)
    axes[-1, 0].set_xlabel("time in the run (s), restarted at each frequency")
    return save(fig, out_dir, "reconstruction.png",
                f"Fig. A.2 analogue: multi-step reconstruction of the circle runs with {delays} "
                f"delays; frequencies {freqs} Hz in turn")


def _unit_circle(ax, dt, rays):
    theta = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(theta), np.sin(theta), color="0.7", lw=0.8)
    if rays:
        for f in (1, 2, 3, 4, 5):
            angle = 2 * np.pi * f * dt
            for sign in (1, -1):
                ax.plot([0, np.cos(angle)], [0, sign * np.sin(angle)], "--", color="0.6", lw=0.6)
            ax.annotate(f"{f} Hz", (np.cos(angle), np.sin(angle)), fontsize=6)
    ax.set_aspect("equal")
    ax.set_xlabel("Re lambda")
    ax.set_ylabel("Im lambda")


def coverage_figure(out_dir: Path, tips: dict[str, np.ndarray]) -> Figure:
    """The simulated tip positions each training set visits: top view and side view."""
    fig, axes = new_figure(ncols=2, nrows=len(tips), width=4.2, height=3.8)
    for row, (label, tip) in zip(axes, tips.items()):
        for ax, (i, j, names) in zip(row, ((0, 1, "x, y"), (0, 2, "x, z"))):
            ax.plot(100 * tip[:, i], 100 * tip[:, j], ",", color="tab:blue", alpha=0.4)
            ax.set_xlabel(f"tip {names.split(', ')[0]} (cm)")
            ax.set_ylabel(f"tip {names.split(', ')[1]} (cm)")
            # The data limits give way, not the box: an arm that bends in one plane
            # visits a line, whose zero extent the box could not be fitted to.
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_title(f"{label}: {names}", fontsize=8)
    return save(fig, out_dir, "training_coverage.png",
                "Workspace coverage: the simulated tip positions of every training sample, from "
                "above (left) and from the side (right)")


def mode_curve_figure(out_dir: Path, who: str, curve, no_motion: float) -> Figure:
    """One-step error against the reduced model's mode count, per selection and projection."""
    fig, axes = new_figure(width=6.0)
    ax = axes[0, 0]
    for (selection, projection), row in curve.errors.items():
        ax.semilogy(curve.orders[selection, projection], row, "o-" if selection == "power"
                    else "s--", label=f"{selection} ranking, {projection}")
    ax.axhline(curve.full_error, color="k", lw=0.8, label="full model")
    ax.axhline(no_motion, color="0.5", ls=":", label="no motion (x+ = x)")
    ax.set_xlabel("states of the reduced model")
    ax.set_ylabel("one-step e_RMS, held out (Sec. 4.2.6)")
    ax.set_title(f"{who}: reduced models")
    ax.legend(fontsize=7)
    return save(fig, out_dir, "mode_curve.png",
                "Error against the number of Koopman modes kept: modes ranked on the training "
                "half, errors on the held-out half; the full model and the no-motion baseline "
                "for reference")


def rom_lqr_figure(out_dir: Path, who: str, run: dict, target, error) -> Figure:
    """Fig. 4.1 bottom: the tip's path to the target, the commanded inputs, the tip error."""
    fig, axes = new_figure(ncols=3, width=4.0, height=3.6)
    tip = 100 * run["marker"]
    ax = axes[0, 0]
    ax.plot(tip[:, 0], tip[:, 2], color="tab:orange", lw=1.0, label="tip marker path")
    ax.plot(*tip[0, [0, 2]], "o", color="tab:purple", label="initial")
    ax.plot(*tip[-1, [0, 2]], "o", color="tab:blue", label="final")
    ax.plot(100 * target[0], 100 * target[2], "x", color="tab:red", ms=9, label="target")
    ax.set_xlabel("tip marker x (cm)")
    ax.set_ylabel("tip marker z (cm)")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    ax.set_title(f"{who}: LQR on the reduced model", fontsize=9)
    axes[0, 1].plot(run["time"], run["duty"])
    axes[0, 1].set_xlabel("time (s)")
    axes[0, 1].set_ylabel("commanded duty cycle")
    axes[0, 2].plot(run["time"], 1e3 * np.asarray(error))
    axes[0, 2].set_xlabel("time (s)")
    axes[0, 2].set_ylabel("tip marker to target (mm)")
    return save(fig, out_dir, "rom_lqr.png",
                "Fig. 4.1 bottom analogue: LQR on the reduced Koopman model drives the arm from "
                "rest (purple) through a transient to its final pose (blue), next to the target "
                "(red); commanded inputs and tip error at right")
