"""Runs the Drake vine robot: segment activation, SRM motion, commands, divergence checks.

``VineSimulation`` owns the diagram, its Simulator and context. It advances
time in short chunks; between chunks it does what a continuous eversion does
to a chain of fixed segments: lock a full tip segment and free the next (or,
retracting, the previous), hold the tip while the growth force cannot beat
the yield, move the SRM by eq. 3.9 and re-lock the joints inside it, and stop
with ``VineSimulationError`` (time and cause) if the state stops making sense.
"""

import dataclasses as dc

import numpy as np
from pydrake.geometry import MeshcatVisualizer
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from plants.common.units import CM, KPA
from plants.vine.plant import REEL_CODES, AddVineRobot, initial_bends
from plants.vine.plant_params import (
    Command,
    Scenario,
    VinePlantParams,
    validate_plant_params,
    validate_scenario,
)

_FULL = 0.995  # fraction of a segment at which it counts as full
_EMPTY = 0.005


class VineSimulationError(RuntimeError):
    """The simulation diverged or failed; the message names the time and the cause."""


@dc.dataclass
class VineLog:
    """Samples taken after each chunk."""

    time: list = dc.field(default_factory=list)
    pressure: list = dc.field(default_factory=list)
    length: list = dc.field(default_factory=list)
    tip_xy: list = dc.field(default_factory=list)
    srm_front: list = dc.field(default_factory=list)
    max_bend: list = dc.field(default_factory=list)

    def arrays(self) -> dict:
        return {k: np.asarray(v) for k, v in dc.asdict(self).items()}


class VineSimulation:
    """A vine robot in its scenario, ready to step.

    Args:
        params: the robot.
        scenario: base pose, initial shape, obstacles and commands.
        meshcat: optional Meshcat to draw into.
        chunk_s: simulated time between topology updates.
        add_bodies: passed to ``AddVineRobot`` (bodies of your own, such as an
            airway); its result is ``self.robot.extras``.
    """

    def __init__(self, params: VinePlantParams, scenario: Scenario, meshcat=None,
                 chunk_s: float = 0.005, add_bodies=None):
        validate_plant_params(params)
        validate_scenario(scenario, params)
        self.params, self.scenario = params, scenario
        self.chunk_s = chunk_s
        builder = DiagramBuilder()
        self.robot = AddVineRobot(builder, params, scenario, add_bodies)
        builder.ExportInput(self.robot.actuation.get_input_port(0), "pressure")
        self.visualizer = (MeshcatVisualizer.AddToBuilder(builder, self.robot.scene_graph,
                                                          meshcat) if meshcat else None)
        self.diagram = builder.Build()
        self.diagram.set_name("vine_robot")
        self.simulator = Simulator(self.diagram)
        self.simulator.set_target_realtime_rate(0.0)
        self.context = self.simulator.get_mutable_context()
        self.plant_context = self.robot.plant.GetMyMutableContextFromRoot(self.context)
        self.actuation_context = self.robot.actuation.GetMyMutableContextFromRoot(self.context)
        self.log = VineLog()
        self._pressure = 0.0
        self._reel = "out"
        self._hinge_target = None
        self.set_pressure(0.0)
        self._set_initial_state()
        self.simulator.Initialize()

    # ------------------------------------------------------------- state
    @property
    def plant(self):
        return self.robot.plant

    @property
    def tip(self) -> int:
        return int(self.robot.actuation.mode(self.actuation_context)[0])

    @property
    def srm_front(self) -> float:
        return float(self.robot.actuation.mode(self.actuation_context)[4])

    def positions(self) -> np.ndarray:
        return self.plant.GetPositions(self.plant_context)

    def bend_angles(self) -> np.ndarray:
        q = self.positions()
        return np.array([q[j.position_start()] for j in self.robot.bend_joints])

    def grow_lengths(self) -> np.ndarray:
        q = self.positions()
        return np.array([q[j.position_start()] for j in self.robot.grow_joints])

    def length(self) -> float:
        """Everted length (m): full segments plus the tip's extension."""
        return float(self.grow_lengths()[: self.tip + 1].sum())

    def tip_pose(self) -> tuple[float, float, float]:
        """Tip position (m) and heading (rad) in the world."""
        body = self.robot.segment_bodies[self.tip]
        X_WT = self.plant.EvalBodyPoseInWorld(self.plant_context, body)
        bends = self.bend_angles()[: self.tip + 1]
        heading = np.deg2rad(self.scenario.base_heading_deg) + bends.sum()
        return float(X_WT.translation()[0]), float(X_WT.translation()[1]), float(heading)

    def segment_positions(self) -> np.ndarray:
        """(tip + 1, 2) positions (m) of the grown segments' ends."""
        return np.array([self.plant.EvalBodyPoseInWorld(self.plant_context, b).translation()[:2]
                         for b in self.robot.segment_bodies[: self.tip + 1]])

    def net_growth_force(self) -> float:
        return self.robot.actuation.net_growth_force(self._pressure, self.positions(), self.tip,
                                                     self.srm_front)

    def tail_wrap(self) -> float:
        return self.robot.actuation.tail_wrap(self.positions(), self.tip, self.srm_front)

    # ---------------------------------------------------------- commands
    def set_pressure(self, pressure_kpa: float) -> None:
        if not np.isfinite(pressure_kpa) or pressure_kpa < 0:
            raise ValueError(f"pressure_kpa must be finite and >= 0, got {pressure_kpa!r}")
        self._pressure = pressure_kpa * KPA
        self.diagram.get_input_port(0).FixValue(self.context, [self._pressure])
        # The bend cap pi P r^3 follows the same internal pressure (eq. 2.4).
        self.robot.set_wrinkling_pressure(self._pressure)

    def set_reel(self, mode: str) -> None:
        if mode not in REEL_CODES:
            raise ValueError(f"reel must be one of {tuple(REEL_CODES)}, got {mode!r}")
        self._reel = mode
        self.robot.actuation.set_mode(self.actuation_context, reel=REEL_CODES[mode])
        self._update_locks()

    def set_hinge(self, hinge_deg: float | None) -> None:
        """Commands the SRM hinge (deg); None leaves it passive, following the body."""
        lower, upper = self.params.srm.hinge_limits_deg
        if self.params.reel != "srm":
            raise ValueError("hinge_deg needs an SRM robot (reel: srm)")
        if hinge_deg is None:
            self._hinge_target = None
            self.robot.actuation.set_mode(self.actuation_context, hinge_cmd=np.nan)
            return
        if not lower <= hinge_deg <= upper:
            raise ValueError(f"hinge_deg must lie within [{lower:g}, {upper:g}] deg, "
                             f"got {hinge_deg!r}")
        self._hinge_target = np.deg2rad(hinge_deg)
        current = self.robot.actuation.mode(self.actuation_context)[2]
        if not np.isfinite(current):
            hinge = int(self.robot.actuation.mode(self.actuation_context)[1])
            current = self.bend_angles()[hinge] if hinge >= 0 else 0.0
            self.robot.actuation.set_mode(self.actuation_context, hinge_cmd=current)

    def _slew_hinge(self) -> None:
        """Moves the hinge command toward its target at the servo's speed."""
        if self._hinge_target is None:
            return
        current = self.robot.actuation.mode(self.actuation_context)[2]
        step = np.deg2rad(self.params.srm.hinge_speed_deg_per_s) * self.chunk_s
        self.robot.actuation.set_mode(
            self.actuation_context,
            hinge_cmd=current + np.clip(self._hinge_target - current, -step, step))

    def run(self, commands: list[Command] | None = None) -> VineLog:
        """Runs ``commands`` (the scenario's by default) in order; returns the log."""
        for command in self.scenario.commands if commands is None else commands:
            self.set_pressure(command.pressure_kpa)
            self.set_reel(command.reel)
            if self.params.reel == "srm":
                self.set_hinge(command.hinge_deg)
            self.advance(command.duration_s)
        return self.log

    def advance(self, duration_s: float) -> None:
        """Simulates ``duration_s`` more seconds, updating the topology every chunk."""
        end = self.context.get_time() + duration_s
        while self.context.get_time() < end - 1e-12:
            target = min(end, self.context.get_time() + self.chunk_s)
            try:
                self.simulator.AdvanceTo(target)
            except RuntimeError as err:
                raise VineSimulationError(
                    f"t = {self.context.get_time():.3f} s: the solver failed: {err}") from err
            self._check_state()
            self._update_topology()
            self._slew_hinge()
            self._record()

    # ------------------------------------------------------------ internals
    def _set_initial_state(self) -> None:
        p = self.params
        for joint in (*self.robot.grow_joints, *self.robot.bend_joints):
            joint.Lock(self.plant_context)
        self._free_grow, self._free_bend = set(), set()
        bends, length = initial_bends(self.scenario, p)
        # Joints of other bodies (``add_bodies``) keep their default positions.
        q = self.plant.GetPositions(self.plant_context).copy()
        for joint in (*self.robot.grow_joints, *self.robot.bend_joints):
            q[joint.position_start()] = 0.0
        full = int(np.floor(length / p.segment_length + 1e-9))
        tip = min(max(int(np.ceil(length / p.segment_length - 1e-9)) - 1, 0), p.segment_count - 1)
        for i, joint in enumerate(self.robot.grow_joints[: tip + 1]):
            extension = p.segment_length if i < full else length - i * p.segment_length
            q[joint.position_start()] = extension
        for i, bend in enumerate(bends[: tip + 1]):
            q[self.robot.bend_joints[i].position_start()] = bend
        self.plant.SetPositions(self.plant_context, q)
        srm = self.scenario.srm_position_cm
        front = length if srm is None else min(srm * CM, length)
        self.robot.actuation.set_mode(self.actuation_context, tip=tip, srm_front=front)
        self._place_hinge()
        self._update_locks()

    def _srm_joints(self):
        """(locked joint indices, hinge joint index) of the SRM at its current place."""
        p = self.params
        if p.reel != "srm":
            return set(), -1
        front = self.srm_front
        hinge_s = front - p.srm.distal_cm * CM
        rear = hinge_s - p.srm.proximal_cm * CM
        joint_s = np.arange(p.segment_count) * p.segment_length
        hinge = int(np.argmin(np.abs(joint_s - hinge_s))) if hinge_s > 0 else -1
        inside = np.nonzero((joint_s > max(rear, 0.0) + 1e-9) & (joint_s < front - 1e-9))[0]
        return set(int(j) for j in inside if j != hinge), hinge

    def _place_hinge(self) -> None:
        _, hinge = self._srm_joints()
        self.robot.actuation.set_mode(self.actuation_context, hinge=hinge)

    def _update_locks(self) -> None:
        """Frees the tip's growth joint (while it can move) and the bends of the grown body.

        Only joints whose state changes are touched; a newly freed growth joint
        starts at the speed the previous tip had, as the everting skin does.
        """
        tip = self.tip
        rigid, hinge = self._srm_joints()
        growing = self._reel != "lock" and (self._reel == "in" or self.net_growth_force() > 0)
        free_grow = {tip} if growing else set()
        free_bend = {i for i in range(tip + 1) if (i not in rigid or i == hinge)
                     and i >= self.scenario.clamped_bends}
        speed = 0.0
        for i in self._free_grow - free_grow:
            speed = self.robot.grow_joints[i].get_translation_rate(self.plant_context)
            self.robot.grow_joints[i].Lock(self.plant_context)
        for i in free_grow - self._free_grow:
            joint = self.robot.grow_joints[i]
            joint.Unlock(self.plant_context)
            joint.set_translation_rate(self.plant_context, speed)
        for i in self._free_bend - free_bend:
            self.robot.bend_joints[i].Lock(self.plant_context)
        for i in free_bend - self._free_bend:
            self.robot.bend_joints[i].Unlock(self.plant_context)
        self._free_grow, self._free_bend = free_grow, free_bend

    def _update_topology(self) -> None:
        p = self.params
        tip = self.tip
        extension = self.grow_lengths()[tip]
        full = extension >= _FULL * p.segment_length
        if self._reel == "out" and full and tip + 1 < p.segment_count:
            self.robot.actuation.set_mode(self.actuation_context, tip=tip + 1)
        elif self._reel == "in" and extension <= _EMPTY * p.segment_length and tip > 0:
            self.robot.actuation.set_mode(self.actuation_context, tip=tip - 1)
        length = self.length()
        front = self.srm_front
        if p.reel == "srm":
            if self._reel == "lock":
                s = p.srm
                drive = (0.5 * self._pressure * p.area - s.friction_force_n - s.inversion_force_n)
                if drive > 0:
                    front += drive / s.advance_damping_n_s_per_m * self.chunk_s
            front = min(front, length)
            self.robot.actuation.set_mode(self.actuation_context, srm_front=front)
            self._place_hinge()
        self._update_locks()

    def _check_state(self) -> None:
        t = self.context.get_time()
        q = self.positions()
        v = self.plant.GetVelocities(self.plant_context)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(v))):
            raise VineSimulationError(f"t = {t:.3f} s: the state is not finite (NaN or inf)")
        grow = self.grow_lengths()
        ell = self.params.segment_length
        if np.any(grow < -0.2 * ell) or np.any(grow > 1.2 * ell):
            raise VineSimulationError(
                f"t = {t:.3f} s: a growth joint left [0, {ell / CM:g}] cm by more than 20 % "
                f"(range {grow.min() / CM:.2f} to {grow.max() / CM:.2f} cm)")
        bends = self.bend_angles()
        if np.any(np.abs(bends) > 1.5 * np.pi):
            raise VineSimulationError(
                f"t = {t:.3f} s: a bend joint passed 270 deg ({np.rad2deg(np.abs(bends).max()):.0f}"
                " deg): the body folded through itself")

    def _record(self) -> None:
        x, y, _ = self.tip_pose()
        self.log.time.append(self.context.get_time())
        self.log.pressure.append(self._pressure)
        self.log.length.append(self.length())
        self.log.tip_xy.append((x, y))
        self.log.srm_front.append(self.srm_front)
        self.log.max_bend.append(float(np.abs(self.bend_angles()[: self.tip + 1]).max()))
