"""Study ``arm-plant``: the pneumatic soft arms in Drake (Haggerty 2023, Ch. 4).

For each arm named in the parameters (Robot 1 and Robot 2 by default): steady
poses under single and paired muscle inputs (Fig. 4.1 top), the static
input-to-deflection map of its first antagonist pair (Fig. 4.8C), a step
response and the first bending modes from the physical parameters. Then five
minutes of step training data on the first arm (saved), a Gaussian-sum
excitation on the last, a Meshcat replay and the diagram.
"""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from plants.arm.calibration import full_actuation, steady_pose
from plants.arm.muscles import valve_pressure
from plants.arm.params import default_markers, load_arms, short_name
from plants.arm.plant import first_mode, mode_shapes
from plants.arm.simulation import ArmSimulation
from plants.arm.training import gaussian_episode, step_episode
from plants.common.units import KPA
from studies.arm_plant.data import save_episode
from studies.arm_plant.params import Params, validate
from studies.arm_plant.text import differences
from studies.framework import Study, register
from studies.plotting import new_figure, save, write_diagram

NAME = "arm-plant"


@register(NAME)
class _Run(Study):
    TITLE = "Pneumatic soft arms in Drake: plants, sensors, training data (Ch. 4)"
    Params = Params
    PARTS = ("modes", "poses", "static_map", "steps", "training", "recording")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: shorter settling, fewer map points and steps, shorter runs."""
        t = params.training
        return dc.replace(
            params, settle_s=params.settle_s / 2,
            static_map_points=max(5, params.static_map_points // 2),
            training=dc.replace(t, steps=5, hold_s=min(t.hold_s, 2.0)),
            gaussian_s=params.gaussian_s / 4, recording_s=params.recording_s / 3)

    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(params, quick, seed, out_dir)
        self.arms = load_arms(params.arms, params.arms_file)
        self.markers = {name: params.markers.get(name) or default_markers(arm,
                                                                          params.training.rate_hz)
                        for name, arm in self.arms.items()}
        # Step training on the first arm, the Gaussian-sum example on the last.
        self.trained, self.smooth = params.arms[0], params.arms[-1]
        self.settle = params.settle_s

    def differences(self) -> str:
        return _differences(self)

    def poses(self):
        fig, axes = new_figure(ncols=len(self.arms), width=5.0, height=5.0)
        for ax, (name, arm) in zip(axes[0], self.arms.items()):
            n = len(arm.muscles)
            cases = [(f"muscle {m + 1}", full_actuation(arm, m)) for m in range(n)]
            second = _second_muscle(arm)
            if second is not None:
                both = full_actuation(arm, 0)
                both[second] = arm.duty_range[1]
                cases.append(("two muscles", both))
            cases.append(("rest", np.full(n, arm.duty_range[0])))
            bends = []
            for label, duty in cases:
                pose = steady_pose(arm, duty, self.settle)
                spine = np.vstack([[0.0, 0.0, 0.0], pose["backbone"]])
                ax.plot(spine[:, 0], spine[:, 2], ".-",
                        label=f"{label}: {pose['bend_deg']:.0f} deg")
                bends.append(pose["bend_deg"])
            two = f"; two muscles give {bends[-2]:.0f} deg" if second is not None else ""
            self.metric(f"{short_name(name)}_max_curvature_deg", float(bends[0]), "deg",
                        f"{name}: total bending with one muscle at the top of the range",
                        f"the muscle force factor {arm.muscle_force_factor:g} was fitted to this "
                        "curvature (the text omits the muscles' force); the other muscles at the "
                        f"floor{two}")
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("z (m)")
            ax.set_title(f"{name}: steady poses")
            ax.legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "poses.png",
                                 "Fig. 4.1 (top) analogue: steady poses, side view"))

    def static_map(self):
        """Steady tip deflection against the differential input of each arm's first pair."""
        paired = {name: arm for name, arm in self.arms.items() if arm.antagonist_pairs}
        valves = next(iter(paired.values()), next(iter(self.arms.values())))
        fig, axes = new_figure(ncols=1 + len(paired))
        low, high = valves.duty_range
        duty = np.linspace(low, high, 200)
        axes[0, 0].plot(duty, valve_pressure(duty, valves) / KPA)
        axes[0, 0].axhline(0.0, color="0.6", lw=0.8)
        axes[0, 0].set_xlabel("duty cycle u (exhaust 1 - u)")
        axes[0, 0].set_ylabel("steady muscle pressure (kPa, gauge)")
        axes[0, 0].set_title(f"{valves.name} valves: {valves.valve}")
        for ax, (name, arm) in zip(axes[0, 1:], paired.items()):
            self._static_map(ax, name, arm)
        self.figures.append(save(fig, self.out_dir, "static_map.png",
                                 "Fig. 4.8C analogue: valve pressure vs duty, and the static "
                                 "input-to-deflection map"))

    def _static_map(self, ax, name, arm):
        low, high = arm.duty_range
        mid, half = (low + high) / 2, (high - low) / 2
        first, second = arm.antagonist_pairs[0]
        points = max(5, self.p.static_map_points)
        differential = np.linspace(-1.0, 1.0, points)
        deflection = []
        for d in differential:
            duty = np.full(len(arm.muscles), low)
            duty[first], duty[second] = mid + d * half, mid - d * half
            deflection.append(steady_pose(arm, duty, self.settle)["tip"][0])
        deflection = np.array(deflection)
        fit = np.polyfit(differential, deflection, 1)
        residual = deflection - np.polyval(fit, differential)
        r2 = 1 - residual @ residual / np.sum((deflection - deflection.mean()) ** 2)
        self.metric(f"{short_name(name)}_static_map_linear_r2", float(r2), "",
                    "R^2 of a straight line through tip deflection vs differential input",
                    f"{name}, muscles {first + 1} and {second + 1} complementary about {mid:g}; "
                    f"{points} inputs")
        ax.plot(differential, 100 * deflection, "o-", label="Drake, steady")
        ax.plot(differential, 100 * np.polyval(fit, differential), "--", label="linear fit")
        ax.set_xlabel("differential input (u1 - u2) / (u_high - u_low)")
        ax.set_ylabel("tip deflection x (cm)")
        ax.set_title(f"{name} static map (linear R^2 = {r2:.3f})")
        ax.legend()

    def steps(self):
        fig, axes = new_figure(ncols=2)
        rate = self.p.step_rate_hz
        for name, arm in self.arms.items():
            sim = ArmSimulation(arm, self.markers[name], seed=self.seed)
            steps = int(round(self.p.step_duration_s * rate))
            record = sim.run(np.tile(full_actuation(arm), (steps, 1)), rate)
            displacement = np.linalg.norm(record["tip"] - record["tip"][0], axis=1)
            accel = np.linalg.norm(np.diff(record["tip_velocity"], axis=0), axis=1) * rate
            # What 60 Hz motion capture sees: second differences of the tip position.
            stride = max(1, int(round(rate / 60.0)))
            mocap = record["tip"][::stride]
            mocap_accel = np.linalg.norm(np.diff(mocap, 2, axis=0), axis=1) * (rate / stride) ** 2
            peak = int(np.argmax(displacement))
            key = short_name(name)
            low, high = arm.duty_range
            self.metric(f"{key}_time_to_max_deflection_s", float(record["time"][peak]), "s",
                        f"{name}: time to the largest tip displacement after a full step",
                        f"one muscle {low:g} to {high:g}; recorded at {rate:g} Hz")
            self.metric(f"{key}_peak_tip_accel_mps2", float(mocap_accel.max()), "m/s^2",
                        f"{name}: peak tip acceleration in that step, as 60 Hz markers see it",
                        f"the simulated tip velocity at {rate:g} Hz peaks at "
                        f"{accel.max():.0f} m/s^2")
            axes[0, 0].plot(record["time"], 100 * displacement, label=name)
            axes[0, 1].plot(record["time"][1:], accel, label=name)
        axes[0, 0].set_xlabel("time (s)")
        axes[0, 0].set_ylabel("tip displacement (cm)")
        axes[0, 0].set_title("full step on one muscle")
        axes[0, 1].axhline(9.81, color="k", ls=":", label="g")
        axes[0, 1].set_xlabel("time (s)")
        axes[0, 1].set_ylabel("tip acceleration (m/s^2)")
        for ax in axes[0]:
            ax.legend()
        self.figures.append(save(fig, self.out_dir, "steps.png", "Step responses"))

    def modes(self):
        fig, axes = new_figure(ncols=len(self.arms), width=4.5, height=5.0)
        for ax, (name, arm) in zip(axes[0], self.arms.items()):
            omegas, shapes = mode_shapes(arm, 4)
            for omega, shape in zip(omegas, shapes):
                lateral = np.hypot(shape[:, 0], shape[:, 1]) * np.sign(
                    shape[:, 0] + shape[:, 1] + 1e-12)
                ax.plot(lateral, shape[:, 2], ".-", label=f"{omega / (2 * np.pi):.2f} Hz")
            ax.set_xlabel("lateral displacement (m, scaled)")
            ax.set_ylabel("z (m)")
            ax.set_title(f"{name}: first modes at rest")
            ax.legend(fontsize=8)
        self.figures.append(save(fig, self.out_dir, "modes.png",
                                 "Bending (and twist) modes about the hanging rest pose"))
        for name, arm in self.arms.items():
            omega, zeta, second = first_mode(arm)
            self.metric(f"{short_name(name)}_first_mode_hz", omega / (2 * np.pi), "Hz",
                        f"{name}: first bending mode about the hanging rest pose",
                        f"damping ratio {zeta:.2f}; second mode {second / (2 * np.pi):.2f} Hz; "
                        "from EI = E t pi r^3, the masses and gravity, not tuned")

    def training(self):
        t = self.p.training
        name = self.trained
        arm = self.arms[name]
        steps, hold = t.steps, t.hold_s
        start = time.perf_counter()
        episode = step_episode(arm, self.markers[name], self.seed, steps, hold, t.rate_hz,
                               min(t.settle_s, hold / 2), t.co_contraction)
        seconds = time.perf_counter() - start
        simulated = steps * hold
        save_episode(self.out_dir / f"training_{name}.npz", episode, seed=self.seed,
                     arm=name, co_contraction=t.co_contraction)
        per_5min = len(episode["time"]) * 300.0 / simulated
        self.metric("training_samples_5min", int(round(per_5min)), "samples",
                    "samples in 5 minutes of step training at 60 Hz",
                    f"{steps} steps of {hold:g} s simulated ({len(episode['time'])} samples, "
                    f"{int(episode['settled'].sum())} settled); saved to training_{name}.npz")
        self.metric(f"rtf_{name}", simulated / seconds, "x real time",
                    f"{name} real-time factor during training",
                    f"{arm.time_step_ms:g} ms SAP, muscles in Python")
        self.metric("training_clipped_inputs", int(episode["clipped"]), "",
                    "input samples outside the duty range (clipped)", "steps lie in the range")
        gauss_s = self.p.gaussian_s
        start = time.perf_counter()
        smooth = gaussian_episode(self.arms[self.smooth], self.markers[self.smooth], self.seed,
                                  gauss_s, t.rate_hz)
        # One arm in the study does both: its training key stays the plain one.
        key = f"rtf_{self.smooth}" + ("_gaussian" if self.smooth == name else "")
        self.metric(key, gauss_s / (time.perf_counter() - start), "x real time",
                    f"{self.smooth} real-time factor on the Gaussian-sum signal", "")
        fig, axes = new_figure(ncols=2)
        ax = axes[0, 0]
        shown = min(len(episode["time"]), int(60 * t.rate_hz))
        ax.plot(episode["time"][:shown], episode["inputs"][:shown])
        ax.set_xlabel("time (s)")
        ax.set_ylabel("duty cycle")
        ax.set_title(f"{name} step training ({t.co_contraction} co-contraction)")
        ax = axes[0, 1]
        ax.plot(smooth["time"], smooth["inputs"])
        ax.set_xlabel("time (s)")
        ax.set_ylabel("duty cycle")
        ax.set_title(f"{self.smooth} Gaussian-sum signal")
        self.figures.append(save(fig, self.out_dir, "training_inputs.png",
                                 "Training excitations"))

    def recording(self):
        from pydrake.geometry import Meshcat

        name = self.trained
        arm = self.arms[name]
        meshcat = Meshcat()
        sim = ArmSimulation(arm, self.markers[name], self.seed, meshcat=meshcat)
        visualizer = sim.station.visualizer
        visualizer.StartRecording()
        rate = self.p.training.rate_hz
        seconds = self.p.recording_s
        rng = np.random.default_rng(self.seed)
        low, high = arm.duty_range
        inputs = np.repeat(rng.uniform(low, high, size=(3, len(arm.muscles))),
                           int(round(seconds * rate / 3)), axis=0)
        sim.run(inputs, rate)
        visualizer.StopRecording()
        visualizer.PublishRecording()
        (self.out_dir / "training_replay.html").write_text(meshcat.StaticHtml())
        svg = write_diagram(sim.diagram, self.out_dir)
        self.sections.append(("Replay, diagram and data", (
            f"- Meshcat replay of {name} under three held steps: "
            "[training_replay.html](training_replay.html).\n"
            f"- Drake system diagram: {svg}; Graphviz source [diagram.dot](diagram.dot).\n"
            f"- Step training episode: `training_{name}.npz` (time, inputs, markers, tip, "
            "pressures, settled, step; load with `studies.arm_plant.data.load_episode`).")))


def _second_muscle(arm) -> int | None:
    """The first muscle after muscle 0 that does not oppose it (for the two-muscle pose)."""
    opposed = {m for pair in arm.antagonist_pairs if 0 in pair for m in pair}
    return next((m for m in range(1, len(arm.muscles)) if m not in opposed), None)


def _differences(state: _Run) -> str:
    return differences({k: m.value for k, m in state.metrics.items()}, state.p)
