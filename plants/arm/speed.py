"""How fast the arm plant runs, and what a cheaper schedule costs in accuracy.

``timed_step_response`` builds the arm alone (``AddPneumaticArm``: plant and
muscles, no sensors), steps muscle 1 from the floor to the top of its duty
range with the others at the floor, logs the plant state in C++ (a
``VectorLogSink``, so logging runs no Python), and returns the tip's path with
the process CPU time and wall time of the simulation. ``Schedule`` names a
plant step, muscle update and discrete solver; ``compare_schedules`` runs each
against the 1 ms full-rate reference and reports its real-time factor and tip
error; ``timed_plant_only`` steps the MultibodyPlant with no Python system, the
bound the full arm is measured against. The ``bench`` study orchestrates
these; the numbers belong there, not in tests.
"""

import dataclasses as dc
import time

import numpy as np
from pydrake.multibody.plant import AddMultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput

from plants.arm.calibration import full_actuation
from plants.arm.params import ArmParams, validate_arm
from plants.arm.plant import (
    AddPneumaticArm,
    arm_plant_config,
    build_structure,
    collapse_moment,
    joint_damping_for,
)
from plants.common.validation import require_positive


@dc.dataclass
class TimedRun:
    """A simulated step response and what it cost.

    Attributes:
        time: sample times (s).
        tip: (T, 3) tip point (m, world) at those times.
        cpu_s: process CPU time of the simulation (s), building excluded.
        wall_s: its wall time (s).
    """

    time: np.ndarray
    tip: np.ndarray
    cpu_s: float
    wall_s: float

    @property
    def duration_s(self) -> float:
        return float(self.time[-1])

    @property
    def rtf_cpu(self) -> float:
        """Simulated seconds per CPU second."""
        return self.duration_s / self.cpu_s

    @property
    def rtf_wall(self) -> float:
        """Simulated seconds per wall second."""
        return self.duration_s / self.wall_s


def timed_step_response(arm: ArmParams, duration_s: float = 2.0, sample_hz: float = 100.0,
                        muscle_forces: str = "generalized") -> TimedRun:
    """Muscle 1's full step response of the arm alone, timed.

    Args:
        arm: the arm, with its step, muscle update and solver.
        duration_s: simulated time (s).
        sample_hz: rate of the logged state; its period should be a whole
            multiple of every plant step compared, so that samples fall on steps.
        muscle_forces: ``generalized`` or ``spatial_reference``
            (``plants.arm.plant.AddPneumaticArm``).
    """
    validate_arm(arm)
    require_positive("duration_s", duration_s)
    require_positive("sample_hz", sample_hz)
    builder = DiagramBuilder()
    handles = AddPneumaticArm(builder, arm, muscle_forces=muscle_forces)
    plant = handles.plant
    logger = LogVectorOutput(plant.get_state_output_port(), builder, 1.0 / sample_hz)
    builder.ExportInput(handles.muscles.GetInputPort("duty"), "duty")
    builder.ExportInput(handles.muscles.GetInputPort("tip_force"), "tip_force")
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    diagram.GetInputPort("duty").FixValue(context, full_actuation(arm))
    diagram.GetInputPort("tip_force").FixValue(context, np.zeros(3))
    simulator.Initialize()
    cpu, wall = time.process_time(), time.perf_counter()
    simulator.AdvanceTo(duration_s)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    log = logger.FindLog(context)
    plant_context = plant.CreateDefaultContext()
    tip_body, offset = handles.segments[-1], [0.0, 0.0, -arm.segment_length]
    tips = []
    for x in log.data().T:
        plant.SetPositions(plant_context, x[:plant.num_positions()])
        tips.append(plant.EvalBodyPoseInWorld(plant_context, tip_body).multiply(offset))
    return TimedRun(log.sample_times().copy(), np.array(tips), cpu, wall)


def tip_errors(run: TimedRun, reference: TimedRun) -> tuple[float, float]:
    """(RMS, largest) distance (m) of ``run``'s tip from ``reference``'s at the same times."""
    if run.time.shape != reference.time.shape or not np.allclose(run.time, reference.time):
        raise ValueError(f"the runs must share their sample times, got {run.time.size} and "
                         f"{reference.time.size} samples")
    distance = np.linalg.norm(run.tip - reference.tip, axis=1)
    return float(np.sqrt(np.mean(distance**2))), float(distance.max())


@dc.dataclass
class Schedule:
    """A plant step, muscle update period and discrete solver for the arm.

    Attributes:
        name: a label (used in metric keys).
        time_step_ms: the plant step.
        muscle_update_ms: the valves' and muscle force's update period.
        discrete_contact_approximation: the plant's discrete solver model.
    """

    name: str
    time_step_ms: float
    muscle_update_ms: float
    discrete_contact_approximation: str = "lagged"

    @classmethod
    def of(cls, arm: ArmParams, name: str = "adopted") -> "Schedule":
        """The schedule ``arm`` runs on (its arms-file fields)."""
        return cls(name, arm.time_step_ms, arm.muscle_update_ms,
                   arm.discrete_contact_approximation)

    def apply(self, arm: ArmParams) -> ArmParams:
        """``arm`` on this schedule (validated)."""
        scheduled = dc.replace(arm, time_step_ms=self.time_step_ms,
                               muscle_update_ms=self.muscle_update_ms,
                               discrete_contact_approximation=self.discrete_contact_approximation)
        validate_arm(scheduled)
        return scheduled


REFERENCE = Schedule("1ms_full_rate", 1.0, 1.0)
# The schedules the bench compares (REFERENCE first, then cheaper ones). TAMSI
# is not among them: it diverges on the arms' stiff joints (see params).
CANDIDATES = (
    REFERENCE,
    Schedule("1ms_sap", 1.0, 1.0, "sap"),
    Schedule("1ms_similar", 1.0, 1.0, "similar"),
    Schedule("1ms_muscles_2ms", 1.0, 2.0),
    Schedule("1ms_muscles_5ms", 1.0, 5.0),
    Schedule("2ms_full_rate", 2.0, 2.0),
    Schedule("2ms_muscles_4ms", 2.0, 4.0),
    Schedule("2ms_muscles_4ms_sap", 2.0, 4.0, "sap"),
)


@dc.dataclass
class ScheduleResult:
    """One schedule's cost and accuracy on the step response.

    Attributes:
        schedule: the schedule.
        rtf_cpu: simulated seconds per CPU second (best of the repeats).
        rtf_wall: simulated seconds per wall second (the same run).
        tip_rms_m: RMS tip distance from the reference run (m).
        tip_max_m: largest tip distance from it (m).
    """

    schedule: Schedule
    rtf_cpu: float
    rtf_wall: float
    tip_rms_m: float
    tip_max_m: float


def best_run(arm: ArmParams, repeats: int, **options) -> TimedRun:
    """The ``timed_step_response`` of ``repeats`` with the least CPU time (others only add)."""
    runs = [timed_step_response(arm, **options) for _ in range(max(1, repeats))]
    return min(runs, key=lambda run: run.cpu_s)


def compare_schedules(arm: ArmParams, schedules, duration_s: float = 2.0, repeats: int = 3,
                      reference: TimedRun | None = None) -> list[ScheduleResult]:
    """Each schedule's real-time factor and tip error against ``REFERENCE`` on ``arm``.

    Args:
        arm: the arm (its own schedule fields are replaced by each schedule's).
        schedules: the Schedules to compare.
        duration_s: the step response's length (s).
        repeats: runs per schedule; the fastest counts.
        reference: the reference run, when already computed (else run here).
    """
    if reference is None:
        reference = best_run(REFERENCE.apply(arm), repeats, duration_s=duration_s)
    out = []
    for schedule in schedules:
        run = best_run(schedule.apply(arm), repeats, duration_s=duration_s)
        rms, peak = tip_errors(run, reference)
        out.append(ScheduleResult(schedule, run.rtf_cpu, run.rtf_wall, rms, peak))
    return out


def timed_plant_only(arm: ArmParams, seconds: float,
                     moment_fraction: float) -> tuple[float, float, np.ndarray]:
    """(CPU s, wall s, tip position m) of the arm's MultibodyPlant stepped on its own.

    The arm's structure (``plants.arm.plant``, with its self-contact geometry
    on a SceneGraph) in a diagram of its own, every plant input fixed:
    straight rest targets for its joint PD actuators, zero actuation, no
    spatial forces, and a constant generalized force bending each joint
    toward +x by ``moment_fraction`` of the collapse moment. No Python system
    runs during the stepping.
    """
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(arm_plant_config(arm), builder)
    model, segments, joints = build_structure(plant, scene_graph, arm, joint_damping_for(arm))
    plant.Finalize()
    diagram = builder.Build()
    root = diagram.CreateDefaultContext()
    context = plant.GetMyMutableContextFromRoot(root)
    actuated = plant.num_actuated_dofs()
    plant.get_desired_state_input_port(model).FixValue(context, np.zeros(2 * actuated))
    plant.get_actuation_input_port().FixValue(context, np.zeros(actuated))
    tau = np.zeros(plant.num_velocities())
    for joint in joints:
        if joint.name().endswith("_y"):
            # a rotation about -y swings the hanging body toward +x
            tau[joint.velocity_start()] = -moment_fraction * collapse_moment(arm)
    plant.get_applied_generalized_force_input_port().FixValue(context, tau)
    simulator = Simulator(diagram, root)
    simulator.Initialize()
    cpu, wall = time.process_time(), time.perf_counter()
    simulator.AdvanceTo(seconds)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    tip = plant.EvalBodyPoseInWorld(context, segments[-1]).multiply(
        [0.0, 0.0, -arm.segment_length])
    return cpu, wall, tip
