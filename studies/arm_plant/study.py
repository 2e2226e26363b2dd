"""Study ``arm-plant``: the two pneumatic soft arms in Drake (Haggerty 2023, Ch. 4).

Steady poses under single and paired muscle inputs (Fig. 4.1 top), the
static input-to-deflection map (Fig. 4.8C), step responses, the first
bending modes from the physical parameters, five minutes of step training
data (saved), a Gaussian-sum excitation, a Meshcat replay and the diagram.
"""

import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from plants.arm.calibration import full_actuation, steady_pose
from plants.arm.muscles import valve_pressure
from plants.arm.params import ARM_PARAMS_FILE, load_arm
from plants.arm.plant import first_mode, mode_shapes
from plants.arm.simulation import ArmSimulation
from plants.arm.training import gaussian_episode, step_episode
from plants.common.units import KPA
from studies.arm_plant.data import save_episode
from studies.arm_plant.params import Params
from studies.plotting import new_figure, save, write_diagram
from studies.report import ResultCollector, StudyResult

NAME = "arm-plant"
TITLE = "Pneumatic soft arms in Drake: plants, sensors, training data (Ch. 4)"
ROBOTS = ("robot1", "robot2")


class _Run(ResultCollector):
    def __init__(self, params: Params, quick: bool, seed: int, out_dir: Path):
        super().__init__(out_dir)
        self.p = params
        self.quick = quick
        self.seed = seed
        arms_file = params.arms_file or ARM_PARAMS_FILE
        self.arms = {name: load_arm(name, arms_file) for name in ROBOTS}
        self.markers = {"robot1": params.robot1_markers, "robot2": params.robot2_markers}
        self.settle = params.settle_s / (2 if quick else 1)

    def poses(self):
        fig, axes = new_figure(ncols=2, width=5.0, height=5.0)
        for ax, (name, arm) in zip(axes[0], self.arms.items()):
            n = len(arm.muscles)
            cases = [(f"muscle {m + 1}", full_actuation(arm, m)) for m in range(n)]
            both = full_actuation(arm, 0)
            both[1 if n == 3 else 2] = arm.duty_range[1]
            cases.append(("two muscles", both))
            cases.append(("rest", np.full(n, arm.duty_range[0])))
            bends = []
            for label, duty in cases:
                pose = steady_pose(arm, duty, self.settle)
                spine = np.vstack([[0.0, 0.0, 0.0], pose["backbone"]])
                ax.plot(spine[:, 0], spine[:, 2], ".-",
                        label=f"{label}: {pose['bend_deg']:.0f} deg")
                bends.append(pose["bend_deg"])
            key = "r1" if name == "robot1" else "r2"
            self.metric(f"{key}_max_curvature_deg", float(bends[0]), "deg",
                        f"{name}: total bending with one muscle at the top of the range",
                        f"the muscle force factor {arm.muscle_force_factor:g} was fitted to this "
                        "curvature (the text omits the muscles' force); the other muscles at the "
                        f"floor; two muscles give {bends[-2]:.0f} deg")
            ax.set_aspect("equal")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("z (m)")
            ax.set_title(f"{name}: steady poses")
            ax.legend(fontsize=7)
        self.figures.append(save(fig, self.out_dir, "poses.png",
                                 "Fig. 4.1 (top) analogue: steady poses, side view"))

    def static_map(self):
        arm = self.arms["robot1"]
        low, high = arm.duty_range
        mid, half = (low + high) / 2, (high - low) / 2
        points = max(5, self.p.static_map_points // (2 if self.quick else 1))
        differential = np.linspace(-1.0, 1.0, points)
        deflection = []
        for d in differential:
            duty = np.full(len(arm.muscles), low)
            duty[0], duty[1] = mid + d * half, mid - d * half
            deflection.append(steady_pose(arm, duty, self.settle)["tip"][0])
        deflection = np.array(deflection)
        fit = np.polyfit(differential, deflection, 1)
        residual = deflection - np.polyval(fit, differential)
        r2 = 1 - residual @ residual / np.sum((deflection - deflection.mean()) ** 2)
        self.metric("r1_static_map_linear_r2", float(r2), "",
                    "R^2 of a straight line through tip deflection vs differential input",
                    f"Robot 1, muscles 1 and 2 complementary about {mid:g}; {points} inputs")
        fig, axes = new_figure(ncols=2)
        duty = np.linspace(low, high, 200)
        axes[0, 0].plot(duty, valve_pressure(duty, arm) / KPA)
        axes[0, 0].axhline(0.0, color="0.6", lw=0.8)
        axes[0, 0].set_xlabel("duty cycle u (exhaust 1 - u)")
        axes[0, 0].set_ylabel("steady muscle pressure (kPa, gauge)")
        axes[0, 0].set_title(f"valves: {arm.valve}")
        ax = axes[0, 1]
        ax.plot(differential, 100 * deflection, "o-", label="Drake, steady")
        ax.plot(differential, 100 * np.polyval(fit, differential), "--", label="linear fit")
        ax.set_xlabel("differential input (u1 - u2) / (u_high - u_low)")
        ax.set_ylabel("tip deflection x (cm)")
        ax.set_title(f"Robot 1 static map (linear R^2 = {r2:.3f})")
        ax.legend()
        self.figures.append(save(fig, self.out_dir, "static_map.png",
                                 "Fig. 4.8C analogue: valve pressure vs duty, and the static "
                                 "input-to-deflection map"))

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
            key = "r1" if name == "robot1" else "r2"
            self.metric(f"{key}_time_to_max_deflection_s", float(record["time"][peak]), "s",
                        f"{name}: time to the largest tip displacement after a full step",
                        f"one muscle 0.3 to 0.85; recorded at {rate:g} Hz")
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
        fig, axes = new_figure(ncols=2, width=4.5, height=5.0)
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
            key = "r1" if name == "robot1" else "r2"
            self.metric(f"{key}_first_mode_hz", omega / (2 * np.pi), "Hz",
                        f"{name}: first bending mode about the hanging rest pose",
                        f"damping ratio {zeta:.2f}; second mode {second / (2 * np.pi):.2f} Hz; "
                        "from EI = E t pi r^3, the masses and gravity, not tuned")

    def training(self):
        t = self.p.training
        arm = self.arms["robot1"]
        steps = 5 if self.quick else t.steps
        hold = min(t.hold_s, 2.0) if self.quick else t.hold_s
        start = time.perf_counter()
        episode = step_episode(arm, self.markers["robot1"], self.seed, steps, hold, t.rate_hz,
                               min(t.settle_s, hold / 2), t.co_contraction)
        seconds = time.perf_counter() - start
        simulated = steps * hold
        save_episode(self.out_dir / "training_robot1.npz", episode, seed=self.seed,
                     arm="robot1", co_contraction=t.co_contraction)
        per_5min = len(episode["time"]) * 300.0 / simulated
        self.metric("training_samples_5min", int(round(per_5min)), "samples",
                    "samples in 5 minutes of step training at 60 Hz",
                    f"{steps} steps of {hold:g} s simulated ({len(episode['time'])} samples, "
                    f"{int(episode['settled'].sum())} settled); saved to training_robot1.npz")
        self.metric("rtf_robot1", simulated / seconds, "x real time",
                    "robot1 real-time factor during training", "1 ms SAP, muscles in Python")
        self.metric("training_clipped_inputs", int(episode["clipped"]), "",
                    "input samples outside the duty range (clipped)", "steps lie in the range")
        gauss_s = self.p.gaussian_s / (4 if self.quick else 1)
        start = time.perf_counter()
        smooth = gaussian_episode(self.arms["robot2"], self.markers["robot2"], self.seed,
                                  gauss_s, t.rate_hz)
        self.metric("rtf_robot2", gauss_s / (time.perf_counter() - start), "x real time",
                    "robot2 real-time factor on the Gaussian-sum signal", "")
        fig, axes = new_figure(ncols=2)
        ax = axes[0, 0]
        shown = min(len(episode["time"]), int(60 * t.rate_hz))
        ax.plot(episode["time"][:shown], episode["inputs"][:shown])
        ax.set_xlabel("time (s)")
        ax.set_ylabel("duty cycle")
        ax.set_title(f"Robot 1 step training ({t.co_contraction} co-contraction)")
        ax = axes[0, 1]
        ax.plot(smooth["time"], smooth["inputs"])
        ax.set_xlabel("time (s)")
        ax.set_ylabel("duty cycle")
        ax.set_title("Robot 2 Gaussian-sum signal")
        self.figures.append(save(fig, self.out_dir, "training_inputs.png",
                                 "Training excitations"))

    def recording(self):
        from pydrake.geometry import Meshcat

        arm = self.arms["robot1"]
        meshcat = Meshcat()
        sim = ArmSimulation(arm, self.markers["robot1"], self.seed, meshcat=meshcat)
        visualizer = sim.station.visualizer
        visualizer.StartRecording()
        rate = self.p.training.rate_hz
        seconds = self.p.recording_s / (3 if self.quick else 1)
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
            "- Meshcat replay of Robot 1 under three held steps: "
            "[training_replay.html](training_replay.html).\n"
            f"- Drake system diagram: {svg}; Graphviz source [diagram.dot](diagram.dot).\n"
            "- Step training episode: `training_robot1.npz` (time, inputs, markers, tip, "
            "pressures, settled, step; load with `studies.arm_plant.data.load_episode`).")))


def _differences(state: _Run) -> str:
    v = {k: m.value for k, m in state.metrics.items()}
    return "\n".join([
        f"- **Curvature.** The text does not give the muscles' force, so one parameter per arm, "
        f"the share of the ideal McKibben force, is fitted to its stated curvature "
        f"({v['r1_max_curvature_deg']:.0f} and {v['r2_max_curvature_deg']:.0f} deg here); "
        "every other number below follows from the physical parameters in arms.yaml.",
        f"- **Static map.** A straight line fits Robot 1's steady deflection with R^2 = "
        f"{v['r1_static_map_linear_r2']:.3f}: the map is flat at both ends and steep in the "
        "middle, the sigmoid of Fig. 4.8C. It comes from the valves: each muscle has an inlet "
        "and an exhaust flow valve (exhaust command 1 - u, exhaust to vacuum, Sec. 4.2.4), and "
        "the orifice flow balance holds the muscle at vacuum (flat, no pull) until the inlet "
        "out-flows the exhaust and at the supply pressure once the exhaust shuts. The vacuum "
        f"level ({state.arms['robot1'].exhaust_pressure_kpa:g} kPa gauge) and the valves' "
        "linear opening over the active region are "
        "chosen; the text gives neither. App. A's Robot 1 used pressure regulators (Festo "
        "VEAB), which would give a linear pressure; we keep the valve pair of the command "
        "convention (exhaust at 1 - u) for both arms, and `valve: pressure` is the other "
        "option.",
        f"- **Modes.** Robot 1's first mode is {v['r1_first_mode_hz']:.1f} Hz, Robot 2's "
        f"{v['r2_first_mode_hz']:.2f} Hz, both within the 1-5 Hz the text reports. They come "
        "from the membrane bending stiffness, the masses and gravity with a chosen fabric "
        "stiffness and a 0.1 damping ratio.",
        f"- **Speed.** A full open-loop step reaches its largest deflection in "
        f"{v['r1_time_to_max_deflection_s']:.2f} s (Robot 1) and "
        f"{v['r2_time_to_max_deflection_s']:.2f} s (Robot 2), under the text's half second. "
        f"The step's peak tip acceleration as 60 Hz markers see it is "
        f"{v['r1_peak_tip_accel_mps2']:.0f} m/s^2 for Robot 1: an uncontrolled full step on "
        "a light arm. The text's 11.6 m/s^2 is a closed-loop figure, not comparable.",
    ])


def run(params: Params, *, quick: bool, seed: int, out_dir: Path) -> StudyResult:
    """Computes every metric, figure and file of the study into ``out_dir``."""
    state = _Run(params, quick, seed, out_dir)
    parts = [state.modes, state.poses, state.static_map, state.steps, state.training,
             state.recording]
    for part in tqdm(parts, desc=NAME, file=sys.stderr, leave=False, disable=None):
        part()
    state.sections.append(("Where we differ from the dissertation, and why",
                           _differences(state)))
    return state.result(NAME, TITLE, quick, seed, params)
