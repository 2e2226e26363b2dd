"""The arm station in closed loop with Koopman-LQR, a runner for it, and parallel runs.

``ArmLoop`` builds ``MakeArmStation`` with a ``KoopmanLqrController`` (the
markers feed it, its duty cycles drive the valves) and steps it one control
period at a time under a tip reference; ``run`` returns a ``LoopRecord``.
``run_loops`` runs many ``LoopRun`` jobs in worker processes and reports a
diverged run in its record instead of raising. A loop given a ``tip_map``
(``references.TipMarkerMap``) hands the controller the marker position for
each tip reference; its record keeps the tip reference it was asked for.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.analysis import InitializeParams, Simulator

from controllers.koopman_lqr import KoopmanLqrController, KoopmanLqrDesign
from plants.arm.simulation import ArmSimulationError
from plants.arm.station import ArmScenario, MakeArmStation, set_ball
from plants.common.parallel import process_map

# A tip faster than this (m/s) has left any motion the arm can make.
DIVERGED_SPEED_MPS = 100.0


@dc.dataclass
class LoopRecord:
    """One closed-loop run, sampled at the controller's rate (SI units, world frame).

    Attributes:
        time: (T,) s.
        reference: (T, 3) tip reference.
        tip, tip_velocity: (T, 3) true tip position and velocity.
        markers: (T, 3 M) measured markers.
        duty, u_static, u_dynamic: (T, muscles) the command and its two parts.
        ball: (T, 6) ball position and velocity (ball scene only).
        captured: (T,) 1 while the magnet holds the ball (ball scene only).
        error: why the run stopped early (None: it ran to the end).
        clipped: controller samples clipped to the duty range.
    """

    time: np.ndarray | None = None
    reference: np.ndarray | None = None
    tip: np.ndarray | None = None
    tip_velocity: np.ndarray | None = None
    markers: np.ndarray | None = None
    duty: np.ndarray | None = None
    u_static: np.ndarray | None = None
    u_dynamic: np.ndarray | None = None
    ball: np.ndarray | None = None
    captured: np.ndarray | None = None
    error: str | None = None
    clipped: int = 0

    @property
    def diverged(self) -> bool:
        return self.error is not None


class ArmLoop:
    """The closed loop of one arm, ready to run under a sampled reference.

    Args:
        arm: the arm's parameters.
        markers: its marker set (must match the design's state).
        design: the Koopman-LQR design.
        seed: the marker noise seed.
        meshcat: optional Meshcat to draw into.
        ball, pivot: optional BallParams and string pivot (m): the catch scene.
        tip_map: optional tip -> tip-marker map applied to every reference row
            (None: the controller gets the tip reference as it is).
    """

    def __init__(self, arm, markers, design: KoopmanLqrDesign, seed: int = 0, meshcat=None,
                 ball=None, pivot=None, tip_map=None):
        self.arm = arm
        self.tip_map = tip_map
        self.has_ball = ball is not None
        controller = KoopmanLqrController(design, offset_s=arm.time_step_ms * 1e-3)
        controller.set_name("koopman_lqr")
        scenario = ArmScenario(arm=arm.name, markers=markers, seed=seed, ball=ball,
                               pivot_m=None if pivot is None else list(pivot))
        self.station = MakeArmStation(scenario, meshcat, arm=arm, controller=controller)
        self.controller = controller
        self.diagram = self.station.diagram
        self.simulator = Simulator(self.diagram)
        self.simulator.set_target_realtime_rate(0.0)
        self.context = self.simulator.get_mutable_context()
        self.dt = design.model.dt
        self._reference = self.diagram.GetInputPort("reference")
        self._tip_force = self.diagram.GetInputPort("tip_force")
        self._reference.FixValue(self.context, np.zeros(3))
        self._tip_force.FixValue(self.context, np.zeros(3))
        if self.has_ball:
            self.diagram.GetInputPort("release").FixValue(self.context, [0.0])
        self.simulator.Initialize()

    @property
    def visualizer(self):
        return self.station.visualizer

    def set_ball(self, position, velocity=(0.0, 0.0, 0.0)) -> None:
        """Places the ball (catch scene only) and re-initializes the simulator.

        The initialization events are suppressed: the sensor and the controller
        keep their state, so a ball placed mid-run does not restart the loop.
        """
        set_ball(self.station, self.context, position, velocity)
        self.simulator.Initialize(InitializeParams(suppress_initialization_events=True))

    def output(self, name: str) -> np.ndarray:
        """A copy of the diagram's output port ``name`` now."""
        return self.diagram.GetOutputPort(name).Eval(self.context).copy()

    def clipped_count(self) -> int:
        return self.controller.clipped_count(self.controller.GetMyContextFromRoot(self.context))

    def run(self, reference, tip_force=None, release=None, periods=None) -> LoopRecord:
        """Holds each row of ``reference`` for one period and records the loop.

        A run from t = 0 first re-initializes the simulator with the first row
        applied, so the controller starts as if that reference had always been held.

        Args:
            reference: (T, 3) tip reference, or a function ``f(k, loop) -> (3,)``
                called each period (for references that react, such as a catch).
            tip_force: optional (T, 3) external tip force (N).
            release: optional (T,) release command (catch scene).
            periods: how many periods to run a function reference for.

        Raises:
            ArmSimulationError: if the simulation fails or the tip runs away.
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
            source, periods = (lambda k, loop: reference[k]), len(reference)
        start = self.context.get_time()
        names = ("time", "reference", "tip", "tip_velocity", "markers", "duty", "u_static",
                 "u_dynamic") + (("ball", "captured") if self.has_ball else ())
        out = {k: [] for k in names}
        for k in range(periods):
            row = np.asarray(source(k, self), dtype=float)
            self._reference.FixValue(self.context,
                                     row if self.tip_map is None else self.tip_map(row))
            if release is not None:
                self.diagram.GetInputPort("release").FixValue(self.context, [release[k]])
            if tip_force is not None:
                self._tip_force.FixValue(self.context, tip_force[k])
            if k == 0 and start == 0.0:
                # A fresh loop starts from its first reference: the controller's
                # initialization event lifts it as if it had been held before t = 0.
                self.simulator.Initialize()
            t = start + (k + 1) * self.dt
            try:
                self.simulator.AdvanceTo(t)
            except (RuntimeError, ValueError) as err:
                raise ArmSimulationError(f"t = {self.context.get_time():.3f} s: the closed "
                                         f"loop failed: {err}") from err
            tip = self.output("tip_state")
            if not np.all(np.isfinite(tip)) or np.linalg.norm(tip[3:]) > DIVERGED_SPEED_MPS:
                raise ArmSimulationError(f"t = {t:.3f} s: the closed loop diverged (tip speed "
                                         f"{np.linalg.norm(tip[3:]):.3g} m/s)")
            out["time"].append(t)
            out["reference"].append(row)
            out["tip"].append(tip[:3])
            out["tip_velocity"].append(tip[3:])
            for name in ("markers", "duty", "u_static", "u_dynamic"):
                out[name].append(self.output(name))
            if self.has_ball:
                out["ball"].append(self.output("ball_state"))
                out["captured"].append(self.output("captured")[0])
        return LoopRecord(**{k: np.asarray(v) for k, v in out.items()},
                          clipped=self.clipped_count())


@dc.dataclass
class LoopRun:
    """One closed-loop run for ``run_loops`` (plain data: it crosses process boundaries).

    Attributes:
        arm, markers: the plant and its sensor.
        design: the controller's KoopmanLqrDesign.
        reference: (T, 3) tip reference at the controller's rate.
        tip_force: optional (T, 3) external tip force.
        seed: the marker noise seed.
        label: for results and messages.
        tip_map: optional tip -> tip-marker map of the reference (``ArmLoop``).
    """

    arm: object
    markers: object
    design: KoopmanLqrDesign
    reference: np.ndarray
    tip_force: np.ndarray | None = None
    seed: int = 0
    label: str = ""
    tip_map: object = None


def run_loop(job: LoopRun) -> LoopRecord:
    """The record of ``job``; a diverged run keeps only its error and clipped count."""
    loop = ArmLoop(job.arm, job.markers, job.design, job.seed, tip_map=job.tip_map)
    try:
        return loop.run(job.reference, job.tip_force)
    except ArmSimulationError as err:
        return LoopRecord(error=str(err), clipped=loop.clipped_count())


def run_loops(jobs, workers: int | None = None, desc: str = "closed loop") -> list[LoopRecord]:
    """Records of ``jobs`` in order, from worker processes (``run_loop`` each)."""
    return process_map(run_loop, jobs, desc, "run", workers)
