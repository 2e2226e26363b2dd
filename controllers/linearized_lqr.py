"""The baseline the dissertation found unstable: LQR on a direct linearization of the plant.

``linearize_arm`` finite-differences the arm's 60 Hz sampled dynamics (all
joint angles and rates and the muscle pressures, duty cycles held over the
sample) about the straight pose at the middle input. ``LinearizedLqr``
regulates to the steady state of that linear model for a tip target, with
full-state feedback: it reads the true plant state, more than markers give,
so it is an optimistic version of this baseline. ``hold_targets`` runs it on
static targets and says which it held (``TargetHold``).
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.controllers import DiscreteTimeLinearQuadraticRegulator

from controllers.arm_tasks.loop import LoopRecord
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation, ArmSimulationError


class _StateAccess:
    """Reads and writes the full state x = [q, v, p] of an ArmSimulation."""

    def __init__(self, sim: ArmSimulation):
        self.sim = sim
        self.muscles = sim.station.arm.muscles
        self.muscle_context = self.muscles.GetMyMutableContextFromRoot(sim.context)
        self.nq = sim.plant.num_positions()
        self.nv = sim.plant.num_velocities()

    def get(self) -> np.ndarray:
        plant, ctx = self.sim.plant, self.sim.plant_context
        pressure = self.muscles.get_pressures(self.muscle_context)
        return np.concatenate([plant.GetPositions(ctx), plant.GetVelocities(ctx), pressure])

    def set(self, x: np.ndarray) -> None:
        plant, ctx = self.sim.plant, self.sim.plant_context
        plant.SetPositions(ctx, x[:self.nq])
        plant.SetVelocities(ctx, x[self.nq:self.nq + self.nv])
        self.muscles.set_pressures(self.muscle_context, x[self.nq + self.nv:])

    def tip(self) -> np.ndarray:
        return self.sim.outputs()["tip_state"][:3]


@dc.dataclass
class Linearization:
    """x+ = x0 + A (x - x0) + B (u - u0), tip = tip0 + C (x - x0)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    x0: np.ndarray
    u0: np.ndarray
    tip0: np.ndarray
    dt: float


def linearize_arm(arm, rate_hz: float = 60.0, settle_s: float = 3.0,
                  epsilon: float = 1e-5) -> Linearization:
    """Central differences of the sampled dynamics about the straight pose at mid input."""
    low, high = arm.duty_range
    u0 = np.full(len(arm.muscles), 0.5 * (low + high))
    dt = 1.0 / rate_hz
    sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
    sim.run(np.tile(u0, (int(round(settle_s * rate_hz)), 1)), rate_hz)
    access = _StateAccess(sim)
    x0, tip0 = access.get(), access.tip()
    t0 = sim.context.get_time()

    def step(x, u):
        sim.context.SetTime(t0)
        access.set(x)
        sim.diagram.GetInputPort("duty").FixValue(sim.context, u)
        sim.simulator.Initialize()
        sim.simulator.AdvanceTo(t0 + dt)
        return access.get()

    def tip_at(x):
        access.set(x)
        return access.tip()

    n, p = len(x0), len(u0)
    base = step(x0, u0)
    A, B, C = np.zeros((n, n)), np.zeros((n, p)), np.zeros((3, n))
    for i in range(n):
        e = np.zeros(n)
        scale = epsilon * (1e5 if i >= access.nq + access.nv else 1.0)  # pressures in Pa
        e[i] = scale
        A[:, i] = (step(x0 + e, u0) - step(x0 - e, u0)) / (2 * scale)
        C[:, i] = (tip_at(x0 + e) - tip_at(x0 - e)) / (2 * scale)
    for j in range(p):
        e = np.zeros(p)
        e[j] = 1e-4
        B[:, j] = (step(x0, u0 + e) - step(x0, u0 - e)) / 2e-4
    A_drift = base - x0
    if np.abs(A_drift).max() > 1e-3 * max(1.0, np.abs(x0).max()):
        raise ValueError("the arm is not at rest at the middle input; raise settle_s")
    return Linearization(A, B, C, x0, u0, tip0, dt)


class LinearizedLqr:
    """Full-state LQR on a Linearization, steering the tip to a fixed target."""

    def __init__(self, lin: Linearization, q_tip: float = 1.0, q_state: float = 1e-6,
                 r: float = 1.0):
        self.lin = lin
        n, p = lin.B.shape
        Q = q_tip * lin.C.T @ lin.C + q_state * np.eye(n)
        self.K, _ = DiscreteTimeLinearQuadraticRegulator(lin.A, lin.B, Q, r * np.eye(p))
        self.closed_loop_radius = float(np.abs(np.linalg.eigvals(lin.A - lin.B @ self.K)).max())

    def target(self, tip) -> tuple[np.ndarray, np.ndarray]:
        """(x*, u*): the linear model's steady state with its tip at ``tip`` (least norm)."""
        lin = self.lin
        n, p = lin.B.shape
        M = np.block([[lin.A - np.eye(n), lin.B], [lin.C, np.zeros((3, p))]])
        rhs = np.concatenate([np.zeros(n), np.asarray(tip, float) - lin.tip0])
        delta = np.linalg.lstsq(M, rhs, rcond=None)[0]
        return lin.x0 + delta[:n], lin.u0 + delta[n:]

    def hold(self, arm, tip, seconds: float) -> LoopRecord:
        """Runs the nonlinear arm under this controller; the record has ``tip`` and ``duty``."""
        sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
        rate = 1.0 / self.lin.dt
        sim.run(np.tile(self.lin.u0, (int(round(3.0 * rate)), 1)), rate)
        access = _StateAccess(sim)
        x_star, u_star = self.target(tip)
        low, high = arm.duty_range
        tips, duties, error = [], [], None
        for _ in range(int(round(seconds * rate))):
            u = np.clip(u_star - self.K @ (access.get() - x_star), low, high)
            try:
                record = sim.run(u[None], rate)
            except ArmSimulationError as err:
                error = str(err)
                break
            tips.append(record["tip"][-1])
            duties.append(u)
        return LoopRecord(tip=np.array(tips), duty=np.array(duties), error=error)


@dc.dataclass
class TargetHold:
    """How the nonlinear arm held one static tip target under ``LinearizedLqr``.

    Attributes:
        target: the tip target (m).
        held: the run did not diverge and the tip moved slower than the still speed
            over its last second.
        error_m: tip distance from the target at the end (m; NaN if diverged).
    """

    target: np.ndarray
    held: bool
    error_m: float


def hold_targets(controller: LinearizedLqr, arm, targets, seconds: float,
                 still_mps: float = 0.05) -> list[TargetHold]:
    """Holds each tip target for ``seconds`` (s) and judges the last second of each run.

    Args:
        controller: the regulator, whose linearization sets the rate.
        arm: the arm it was linearized on.
        targets: tip targets (m, world).
        seconds: how long each target is held (at least one second).
        still_mps: the tip is still when no step of the last second is faster (m/s).
    """
    if seconds < 1.0:
        raise ValueError(f"seconds must be >= 1 s to judge the last second, got {seconds}")
    dt = controller.lin.dt
    window = int(round(1.0 / dt))
    results = []
    for target in targets:
        target = np.asarray(target, dtype=float)
        record = controller.hold(arm, target, seconds)
        if record.diverged:
            results.append(TargetHold(target, False, float("nan")))
            continue
        last = record.tip[-window:]
        still = np.linalg.norm(np.diff(last, axis=0), axis=1).max() / dt < still_mps
        results.append(TargetHold(target, bool(still),
                                  float(np.linalg.norm(last[-1] - target))))
    return results
