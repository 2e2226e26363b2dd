"""Study ``arm-plant``: the pneumatic soft arms in Drake (Haggerty 2023, Ch. 4).

For each arm named in the parameters (Robot 1 and Robot 2 by default): steady
poses under single and paired muscle inputs (Fig. 4.1 top), the static
input-to-deflection map (Fig. 4.8C) under the arm's valves and, for the
first arm, under the flow valves of Sec. 4.2 too, a step response and the
first bending modes from the physical parameters; the deepest self-overlap
under held random steps and, for the grid arms, the steady bend over every
input combination. Then five minutes of step training data on the first arm
(saved), a Gaussian-sum excitation on the last, a Meshcat replay and the
diagram.
"""

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from plants.arm.characterisation import (
    held_steps,
    input_grid,
    second_muscle,
    self_penetration,
    static_map,
    steady_poses,
    step_response,
)
from plants.arm.muscles import valve_pressure
from plants.arm.params import default_markers, load_arms, short_name
from plants.arm.plant import first_mode, mode_shapes
from plants.arm.simulation import ArmSimulation
from plants.arm.training import gaussian_episode, step_episode
from studies.arm_plant.data import save_episode
from studies.arm_plant.figures import (
    modes_figure,
    poses_figure,
    static_map_figure,
    steps_figure,
    training_figure,
)
from studies.arm_plant.params import Params, validate
from studies.arm_plant.text import differences
from studies.framework import Study, register
from studies.plotting import write_diagram

NAME = "arm-plant"


@register(NAME)
class _Run(Study):
    TITLE = "Pneumatic soft arms in Drake: plants, sensors, training data (Ch. 4)"
    Params = Params
    PARTS = ("modes", "poses", "static_map", "self_contact", "steps", "training", "recording")
    validate = staticmethod(validate)

    @staticmethod
    def shrink(params: Params) -> Params:
        """``--quick``: shorter settling, fewer map points, steps and grid levels, shorter runs."""
        t = params.training
        return dc.replace(
            params, settle_s=params.settle_s / 2,
            static_map_points=max(5, params.static_map_points // 2),
            training=dc.replace(t, steps=5, hold_s=min(t.hold_s, 2.0)),
            gaussian_s=params.gaussian_s / 4, recording_s=params.recording_s / 3,
            grid_levels=2, penetration_s=min(params.penetration_s, 4.0))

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
        poses = {name: steady_poses(arm, self.settle) for name, arm in self.arms.items()}
        for name, arm_poses in poses.items():
            arm = self.arms[name]
            two = (f"; two muscles give {arm_poses[-2].bend_deg:.0f} deg"
                   if second_muscle(arm) is not None else "")
            self.metric(f"{short_name(name)}_max_curvature_deg", arm_poses[0].bend_deg, "deg",
                        f"{name}: total bending with one muscle at the top of the range",
                        f"the muscle force factor {arm.muscle_force_factor:g} was fitted to this "
                        "curvature (the text omits the muscles' force); the other muscles at the "
                        f"floor{two}")
        self.figures.append(poses_figure(self.out_dir, poses))

    def static_map(self):
        """Steady tip deflection against the input, under each arm's valves (Fig. 4.8C).

        Each arm's first antagonist pair, complementary about mid-range (one
        muscle alone for an arm without pairs); the first arm also on the
        flow valves of Sec. 4.2.4, to compare the two valve models.
        """
        points = max(5, self.p.static_map_points)
        maps = {name: static_map(arm, points, self.settle) for name, arm in self.arms.items()}
        first = self.trained
        flow = dc.replace(self.arms[first], valve="flow_pair",
                          duty_range=list(self.p.flow_pair_duty_range))
        flow_map = static_map(flow, points, self.settle)
        valves = {name: arm.valve for name, arm in self.arms.items()}
        self.metric("valve_model", ", ".join(f"{n}: {v}" for n, v in valves.items())
                    if len(set(valves.values())) > 1 else next(iter(valves.values())), "",
                    "the valves of the studied arms (plants/arm/arms.yaml)",
                    "regulator: proportional pressure regulators (Festo VEAB, App. A); "
                    "flow_pair: inlet and exhaust flow valves (Clippard, Sec. 4.2.4)")
        for name, m in maps.items():
            arm = self.arms[name]
            low, high = arm.duty_range
            drive = (f"muscles {m.muscles[0] + 1} and {m.muscles[1] + 1} complementary about "
                     f"{(low + high) / 2:g}" if len(m.muscles) == 2 else
                     f"muscle {m.muscles[0] + 1} alone over [{low:g}, {high:g}]")
            self.metric(f"{short_name(name)}_static_map_linear_r2", m.r2, "",
                        "R^2 of a straight line through steady tip deflection vs input",
                        f"{name} on its {arm.valve} valves, {drive}; {points} inputs")
        self.metric(f"{short_name(first)}_static_map_linear_r2_flow_pair", flow_map.r2, "",
                    f"{first}: the same map on the flow valves of Sec. 4.2.4",
                    f"inlet at u, exhaust at 1 - u, over [{self.p.flow_pair_duty_range[0]:g}, "
                    f"{self.p.flow_pair_duty_range[1]:g}]; a deviation shown for comparison")
        reference = self.arms[first]
        duty = np.linspace(0.0, 1.0, 201)
        pressures = {"regulator": valve_pressure(duty, dc.replace(reference, valve="regulator")),
                     "flow_pair": valve_pressure(duty, flow)}
        self.figures.append(static_map_figure(self.out_dir, first, duty, pressures, maps,
                                              flow_map))

    def self_contact(self):
        """Self-overlap under held random steps, and the steady bend over an input grid."""
        hold = self.p.training.hold_s
        seconds = self.p.penetration_s
        worst = {name: self_penetration(arm, seconds, hold, self.p.training.rate_hz, self.seed)
                 for name, arm in self.arms.items()}
        deepest = max(worst, key=worst.get)
        self.metric("self_penetration_mm_max", 1e3 * worst[deepest], "mm",
                    "deepest overlap of non-adjacent segments' contact spheres",
                    f"{deepest}; {seconds:g} s of random steps held {hold:g} s per arm, read at "
                    f"every {self.p.training.rate_hz:g} Hz sample; spheres of the body's largest "
                    "diameter, point contact")
        levels = self.p.grid_levels
        for name in self.p.grid_arms:
            arm = self.arms[name]
            grid = input_grid(arm, levels, self.settle)
            key = short_name(name)
            top = int(np.argmax(grid.bend_deg))
            self.metric(f"{key}_max_curvature_any_input_deg", float(grid.bend_deg[top]), "deg",
                        f"{name}: the largest steady bend over an input grid",
                        f"{levels} levels per muscle ({len(grid.duty)} inputs), each held "
                        f"{self.settle:g} s from rest; largest at u = "
                        f"{np.round(grid.duty[top], 2).tolist()}")
            self.metric(f"{key}_min_tip_distance_over_length",
                        float(grid.tip_distance.min() / arm.length), "",
                        f"{name}: the closest the settled tip comes to the mount, over L",
                        "over the same grid")

    def steps(self):
        rate = self.p.step_rate_hz
        responses = {name: step_response(arm, self.markers[name], self.seed,
                                         self.p.step_duration_s, rate)
                     for name, arm in self.arms.items()}
        for name, r in responses.items():
            key = short_name(name)
            low, high = self.arms[name].duty_range
            self.metric(f"{key}_time_to_max_deflection_s", r.time_to_peak_s, "s",
                        f"{name}: time to the largest tip displacement after a full step",
                        f"one muscle {low:g} to {high:g}; recorded at {rate:g} Hz")
            self.metric(f"{key}_peak_tip_accel_mps2", float(r.mocap_acceleration.max()), "m/s^2",
                        f"{name}: peak tip acceleration in that step, as 60 Hz markers see it",
                        f"the simulated tip velocity at {rate:g} Hz peaks at "
                        f"{r.acceleration.max():.0f} m/s^2")
        self.figures.append(steps_figure(self.out_dir, responses))

    def modes(self):
        self.figures.append(modes_figure(self.out_dir, {name: mode_shapes(arm, 4)
                                                        for name, arm in self.arms.items()}))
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
                    f"{arm.schedule}, muscles in Python")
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
        self.figures.append(training_figure(self.out_dir, name, t.co_contraction, episode,
                                            self.smooth, smooth, 60.0, t.rate_hz))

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
        sim.run(held_steps(arm, seconds, rate, self.seed), rate)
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


def _differences(state: _Run) -> str:
    return differences({k: m.value for k, m in state.metrics.items()}, state.p)
