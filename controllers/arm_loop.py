"""The soft arm in closed loop with a Koopman-LQR controller, and a runner for it.

``MakeClosedLoopArm`` wires ``MakeArmDiagram`` (plant, muscles, markers)
and a ``KoopmanLqrController``: markers into the controller, its duty
cycles into the valves. The diagram's inputs are the tip ``reference``
(m, world) and an external ``tip_force`` (N); its outputs are ``tip_state``,
``markers``, ``duty``, ``u_static`` and ``u_dynamic``.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from controllers.koopman_lqr import KoopmanLqrController, KoopmanLqrDesign
from plants.arm.simulation import ArmSimulationError, MakeArmDiagram

OUTPUTS = ("tip_state", "markers", "duty", "u_static", "u_dynamic")
BALL_OUTPUTS = ("ball_state", "captured", "gap")


@dc.dataclass
class ClosedLoopArm:
    diagram: object
    arm: object
    controller: KoopmanLqrController
    visualizer: object = None
    scene: object = None


def MakeClosedLoopArm(arm, markers, design: KoopmanLqrDesign, seed: int = 0,
                      meshcat=None, ball=None, pivot=None) -> ClosedLoopArm:
    """The closed-loop diagram (ports in the module docstring).

    With ``ball`` (BallParams) and ``pivot``, the plant is the catch and throw
    scene of ``plants.arm.ball_scene``, and the diagram also has its
    ``release`` input and ``ball_state``, ``captured`` and ``gap`` outputs.
    """
    if design.state_dim != 3 * _marker_count(arm, markers):
        raise ValueError(f"the controller's model has {design.state_dim} states but the arm's "
                         f"markers give {3 * _marker_count(arm, markers)} coordinates")
    if design.model.input_dim != len(arm.muscles):
        raise ValueError(f"the controller's model has {design.model.input_dim} inputs but the "
                         f"arm has {len(arm.muscles)} muscles")
    builder = DiagramBuilder()
    if ball is not None:
        from plants.arm.ball_scene import MakeArmWithBall

        parts = MakeArmWithBall(arm, markers, ball, pivot, seed, meshcat)
    else:
        parts = MakeArmDiagram(arm, markers, seed, meshcat)
    plant = builder.AddSystem(parts.diagram)
    controller = builder.AddSystem(KoopmanLqrController(design, offset_s=arm.time_step_ms * 1e-3))
    controller.set_name("koopman_lqr")
    builder.Connect(plant.GetOutputPort("markers"), controller.get_input_port(0))
    builder.Connect(controller.GetOutputPort("duty"), plant.GetInputPort("duty"))
    builder.ExportInput(controller.get_input_port(1), "reference")
    builder.ExportInput(plant.GetInputPort("tip_force"), "tip_force")
    builder.ExportOutput(plant.GetOutputPort("tip_state"), "tip_state")
    builder.ExportOutput(plant.GetOutputPort("markers"), "markers")
    for name in ("duty", "u_static", "u_dynamic"):
        builder.ExportOutput(controller.GetOutputPort(name), name)
    if ball is not None:
        builder.ExportInput(plant.GetInputPort("release"), "release")
        for name in BALL_OUTPUTS:
            builder.ExportOutput(plant.GetOutputPort(name), name)
    diagram = builder.Build()
    diagram.set_name(f"{arm.name}_closed_loop")
    return ClosedLoopArm(diagram, plant, controller, parts.visualizer, parts)


def _marker_count(arm, markers) -> int:
    from plants.arm.sensors import marker_points

    return len(marker_points(arm, markers))


class ClosedLoopSimulation:
    """Runs the closed loop under a sampled reference (and tip force), recording at its rate."""

    def __init__(self, arm, markers, design: KoopmanLqrDesign, seed: int = 0, meshcat=None,
                 ball=None, pivot=None):
        self.arm = arm
        self.has_ball = ball is not None
        self.parts = MakeClosedLoopArm(arm, markers, design, seed, meshcat, ball, pivot)
        self.diagram = self.parts.diagram
        self.simulator = Simulator(self.diagram)
        self.simulator.set_target_realtime_rate(0.0)
        self.context = self.simulator.get_mutable_context()
        self.dt = design.model.dt
        self.diagram.GetInputPort("reference").FixValue(self.context, np.zeros(3))
        self.diagram.GetInputPort("tip_force").FixValue(self.context, np.zeros(3))
        if self.has_ball:
            self.diagram.GetInputPort("release").FixValue(self.context, [0.0])
        self.simulator.Initialize()

    def set_ball(self, position, velocity=(0.0, 0.0, 0.0)) -> None:
        """Places the ball (ball scene only) and re-initializes the simulator."""
        from plants.arm.ball_scene import set_ball

        set_ball(self.parts.scene, self.context, position, velocity)
        self.simulator.Initialize()

    def output(self, name: str) -> np.ndarray:
        return self.diagram.GetOutputPort(name).Eval(self.context).copy()

    def clipped_count(self) -> int:
        c = self.parts.controller
        return c.clipped_count(c.GetMyContextFromRoot(self.context))

    def run(self, reference, tip_force=None, release=None, periods=None) -> dict:
        """Holds each row of ``reference`` (T, 3) for one period; returns the records.

        Args:
            reference: (T, 3) tip reference, or a function ``f(k, sim) -> (3,)``
                called each period (for references that react, such as a catch).
            tip_force: optional (T, 3) external tip force.
            release: optional (T,) release command (ball scene).
            periods: how many periods to run a function reference for.

        Returns:
            dict: time (T,), reference, tip, tip_velocity (T, 3), markers, duty,
            u_static, u_dynamic, and in the ball scene ball (T, 6), captured (T,).
        """
        if callable(reference):
            if periods is None or periods < 1:
                raise ValueError(f"periods must be >= 1 with a function reference, got {periods}")
            source, periods = reference, int(periods)
        else:
            reference = np.asarray(reference, dtype=float)
            if (reference.ndim != 2 or reference.shape[1] != 3
                    or not np.all(np.isfinite(reference))):
                raise ValueError(f"reference must be a finite (T, 3) array, got "
                                 f"{reference.shape}")
            source, periods = (lambda k, sim: reference[k]), len(reference)
        start = self.context.get_time()
        names = ("time", "reference", "tip", "tip_velocity", "markers", "duty", "u_static",
                 "u_dynamic") + (("ball", "captured") if self.has_ball else ())
        out = {k: [] for k in names}
        for k in range(periods):
            row = np.asarray(source(k, self), dtype=float)
            self.diagram.GetInputPort("reference").FixValue(self.context, row)
            if release is not None:
                self.diagram.GetInputPort("release").FixValue(self.context, [release[k]])
            if tip_force is not None:
                self.diagram.GetInputPort("tip_force").FixValue(self.context, tip_force[k])
            t = start + (k + 1) * self.dt
            try:
                self.simulator.AdvanceTo(t)
            except (RuntimeError, ValueError) as err:
                raise ArmSimulationError(f"t = {self.context.get_time():.3f} s: the closed "
                                         f"loop failed: {err}") from err
            tip = self.diagram.GetOutputPort("tip_state").Eval(self.context)
            if not np.all(np.isfinite(tip)) or np.linalg.norm(tip[3:]) > 100.0:
                raise ArmSimulationError(f"t = {t:.3f} s: the closed loop diverged (tip speed "
                                         f"{np.linalg.norm(tip[3:]):.3g} m/s)")
            out["time"].append(t)
            out["reference"].append(row)
            out["tip"].append(tip[:3].copy())
            out["tip_velocity"].append(tip[3:].copy())
            for name in ("markers", "duty", "u_static", "u_dynamic"):
                out[name].append(self.output(name))
            if self.has_ball:
                out["ball"].append(self.output("ball_state"))
                out["captured"].append(self.output("captured")[0])
        return {k: np.asarray(v) for k, v in out.items()}
