"""The figures of the ``arm-plant`` study."""

from pathlib import Path

import numpy as np

from plants.arm.characterisation import StaticMap, SteadyPose, StepResponse
from plants.common.units import KPA
from studies.plotting import new_figure, save
from studies.report import Figure


def poses_figure(out_dir: Path, poses: dict[str, list[SteadyPose]]) -> Figure:
    """Side views (x, z) of each arm's steady poses, one panel per arm."""
    fig, axes = new_figure(ncols=len(poses), width=5.0, height=5.0)
    for ax, (name, arm_poses) in zip(axes[0], poses.items()):
        for pose in arm_poses:
            ax.plot(pose.backbone[:, 0], pose.backbone[:, 2], ".-",
                    label=f"{pose.label}: {pose.bend_deg:.0f} deg")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"{name}: steady poses")
        ax.legend(fontsize=7)
    return save(fig, out_dir, "poses.png", "Fig. 4.1 (top) analogue: steady poses, side view")


def static_map_figure(out_dir: Path, first: str, duty: np.ndarray,
                      pressures: dict[str, np.ndarray], maps: dict[str, StaticMap],
                      flow_map: StaticMap) -> Figure:
    """Valve pressure against the command under both valve models, then each arm's map.

    The first arm's map is drawn on its own valves and on the flow pair.
    """
    fig, axes = new_figure(ncols=1 + len(maps))
    for valve, pressure in pressures.items():
        axes[0, 0].plot(duty, pressure / KPA, label=valve)
    axes[0, 0].axhline(0.0, color="0.6", lw=0.8)
    axes[0, 0].set_xlabel("command u (flow pair: exhaust 1 - u)")
    axes[0, 0].set_ylabel("steady muscle pressure (kPa, gauge)")
    axes[0, 0].set_title("valve models")
    axes[0, 0].legend()
    for ax, (name, m) in zip(axes[0, 1:], maps.items()):
        pair = len(m.muscles) == 2
        # A pair's map is tip x (m, drawn in cm); one muscle's the tip's angle (rad, in deg).
        scale = 100.0 if pair else np.degrees(1.0)
        ax.plot(m.command, scale * m.deflection, "o-", label=f"Drake, steady (R^2 = {m.r2:.3f})")
        ax.plot(m.command, scale * m.fitted, "--", label="linear fit")
        if name == first:
            ax.plot(flow_map.command, scale * flow_map.deflection, "s-",
                    label=f"on the flow pair (R^2 = {flow_map.r2:.3f})")
        ax.set_xlabel("differential input (u1 - u2) / (u_high - u_low)" if pair else
                      "muscle 1 input, 2 (u - u_low) / (u_high - u_low) - 1")
        ax.set_ylabel("tip deflection x (cm)" if pair else "tip angle from the axis (deg)")
        ax.set_title(f"{name} static map")
        ax.legend(fontsize=7)
    return save(fig, out_dir, "static_map.png",
                "Fig. 4.8C analogue: valve pressure vs command under both valve models, and "
                "the static input-to-deflection maps")


def steps_figure(out_dir: Path, responses: dict[str, StepResponse]) -> Figure:
    """Tip displacement and acceleration after a full step, each arm one line."""
    fig, axes = new_figure(ncols=2)
    for name, r in responses.items():
        axes[0, 0].plot(r.time, 100 * r.displacement, label=name)
        axes[0, 1].plot(r.time[1:], r.acceleration, label=name)
    axes[0, 0].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("tip displacement (cm)")
    axes[0, 0].set_title("full step on one muscle")
    axes[0, 1].axhline(9.81, color="k", ls=":", label="g")
    axes[0, 1].set_xlabel("time (s)")
    axes[0, 1].set_ylabel("tip acceleration (m/s^2)")
    for ax in axes[0]:
        ax.legend()
    return save(fig, out_dir, "steps.png", "Step responses")


def modes_figure(out_dir: Path, modes: dict[str, tuple[np.ndarray, np.ndarray]]) -> Figure:
    """Each arm's mode shapes (``plants.arm.plant.mode_shapes``), lateral against height."""
    fig, axes = new_figure(ncols=len(modes), width=4.5, height=5.0)
    for ax, (name, (omegas, shapes)) in zip(axes[0], modes.items()):
        for omega, shape in zip(omegas, shapes):
            lateral = np.hypot(shape[:, 0], shape[:, 1]) * np.sign(
                shape[:, 0] + shape[:, 1] + 1e-12)
            ax.plot(lateral, shape[:, 2], ".-", label=f"{omega / (2 * np.pi):.2f} Hz")
        ax.set_xlabel("lateral displacement (m, scaled)")
        ax.set_ylabel("z (m)")
        ax.set_title(f"{name}: first modes at rest")
        ax.legend(fontsize=8)
    return save(fig, out_dir, "modes.png", "Bending (and twist) modes about the hanging rest pose")


def training_figure(out_dir: Path, steps_name: str, co_contraction: str, steps: dict,
                    smooth_name: str, smooth: dict, shown_s: float, rate_hz: float) -> Figure:
    """The first ``shown_s`` seconds of the step training inputs, and the Gaussian-sum inputs."""
    fig, axes = new_figure(ncols=2)
    ax = axes[0, 0]
    shown = min(len(steps["time"]), int(shown_s * rate_hz))
    ax.plot(steps["time"][:shown], steps["inputs"][:shown])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("duty cycle")
    ax.set_title(f"{steps_name} step training ({co_contraction} co-contraction)")
    ax = axes[0, 1]
    ax.plot(smooth["time"], smooth["inputs"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("duty cycle")
    ax.set_title(f"{smooth_name} Gaussian-sum signal")
    return save(fig, out_dir, "training_inputs.png", "Training excitations")
