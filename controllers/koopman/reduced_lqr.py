"""LQR on a reduced Koopman model (Sec. 4.2.6, Fig. 4.1 bottom) as a Drake LeafSystem.

The reduced model psi+ = A psi + B u, x = C psi, psi = P z (``ReducedModel``)
is driven to a static target pose x_ref (every marker coordinate, m) by

    u = u_ref - K (P z - P z_ref),   u_ref = G z_ref,

with z_ref the target lifted as a settled pose (x_ref in every delay slot),
K the discrete LQR gain of (A, B) for Q = q_tip C_tip^T C_tip (+ a small
weight on every reduced coordinate, so that Q is positive definite) and
R = r I, and G the static Koopman operator (eq. 4.30) of settled poses to
held inputs: the pregain of Sec. 4.3.5, u_ref clipped to the duty range.

Why a pregain and not the reduced model's own steady state (I - A)^-1 B u:
the reduced model's steady gain is a truncation of the full model's, whose
own steady map of a held input is linear in it, while the arm's is not; on
the Sec. 4.2 arm it misses held-out settled poses by far more than the
transient the LQR is there for. With u_ref from data and psi_ref the
target's own reduced coordinates, the target pose is an equilibrium of the
loop whenever the arm settles there under u_ref, whatever the reduced
model's steady gain. Sec. 4.2 does not say how its LQR set the steady input.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.controllers import DiscreteTimeLinearQuadraticRegulator
from pydrake.systems.framework import BasicVector, LeafSystem

from controllers.koopman.spectrum import ReducedModel
from controllers.koopman.static import StaticOperator


@dc.dataclass
class ReducedLqrDesign:
    """Gains of the reduced-model LQR.

    Attributes:
        rom: the reduced model.
        K: LQR gain on the reduced coordinates (p, r).
        pregain: the static operator u_ref = G z_ref, on the reduced model's lifting.
        steady: (I - A)^-1 B, the reduced model's steady coordinates per unit of
            held input (r, p); not used by the control law (module docstring).
        duty_range: [low, high] of the inputs.
        tip: the state coordinates of the tip marker.
    """

    rom: ReducedModel
    K: np.ndarray
    pregain: StaticOperator
    steady: np.ndarray
    duty_range: tuple[float, float]
    tip: slice

    def reference(self, target_pose) -> tuple[np.ndarray, np.ndarray]:
        """(z_ref, u_ref) for a target pose: its settled lift and the clipped pregain input."""
        pose = np.asarray(target_pose, dtype=float)
        n = self.rom.C.shape[0]
        if pose.shape != (n,):
            raise ValueError(f"target_pose must hold the {n} marker coordinates (m), got shape "
                             f"{pose.shape}")
        z_ref = self.rom.observables.lift_history(np.tile(pose, (self.rom.observables.delays
                                                                 + 1, 1)))
        return z_ref, np.clip(self.pregain(z_ref), *self.duty_range)

    def control(self, z: np.ndarray, target_pose) -> np.ndarray:
        """The clipped duty cycles for the lifted state ``z`` and the target pose (m)."""
        z_ref, u_ref = self.reference(target_pose)
        u = u_ref - self.K @ (self.rom.projection @ (np.asarray(z, dtype=float) - z_ref))
        if not np.all(np.isfinite(u)):
            raise ValueError(f"the controller's output is not finite: {u}")
        return np.clip(u, *self.duty_range)


def design_reduced_lqr(rom: ReducedModel, pregain: StaticOperator, duty_range,
                       q_tip: float = 1.0, r: float = 1.0, q_floor: float = 1e-6,
                       tip: slice | None = None) -> ReducedLqrDesign:
    """The LQR gain of ``rom`` with the static ``pregain`` (module docstring).

    Args:
        pregain: static operator fitted on the same observables as ``rom``.
        duty_range: [low, high] of the inputs.
        q_tip: Q weight on the tip marker's coordinates (m^-2).
        r: R = r I on the duty cycles.
        q_floor: Q weight on every reduced coordinate.
        tip: the state coordinates of the tip marker (default: the last three).

    Raises:
        ValueError: for bad weights, a pregain on other observables or of
            other shape, or when the Riccati equation has no stabilizing
            solution.
    """
    for key, value in (("q_tip", q_tip), ("r", r), ("q_floor", q_floor)):
        if not value > 0:
            raise ValueError(f"{key} must be > 0, got {value!r}")
    if rom.observables.order != 1:
        raise ValueError(f"the controller lifts by delays only; the model's observables have "
                         f"monomials to order {rom.observables.order}")
    if pregain.observables != rom.observables:
        raise ValueError(f"pregain's observables ({pregain.observables.label()}) must be the "
                         f"reduced model's ({rom.observables.label()})")
    p, m = rom.B.shape[1], rom.projection.shape[1]
    if pregain.G.shape != (p, m):
        raise ValueError(f"pregain.G must have shape ({p}, {m}) (inputs x lifted states), got "
                         f"{pregain.G.shape}")
    low, high = (float(v) for v in duty_range)
    if not low < high:
        raise ValueError(f"duty_range must be [low, high] with low < high, got {duty_range}")
    n = rom.C.shape[0]
    tip = tip if tip is not None else slice(n - 3, n)
    C_tip = rom.C[tip]
    Q = q_tip * C_tip.T @ C_tip + q_floor * np.eye(rom.order)
    try:
        K, _ = DiscreteTimeLinearQuadraticRegulator(rom.A, rom.B, Q, r * np.eye(p))
    except RuntimeError as err:
        raise ValueError(f"the Riccati equation of the reduced model has no stabilizing "
                         f"solution: {err}") from err
    steady = np.linalg.solve(np.eye(rom.order) - rom.A, rom.B)
    return ReducedLqrDesign(rom, K, pregain, steady, (low, high), tip)


class ReducedLqrController(LeafSystem):
    """The reduced-model LQR at the model's rate.

    Input ports:
        markers: the measured marker coordinates (n).
        reference: the target pose, every marker coordinate (n, m, world).
    Output ports:
        duty: valve duty cycles, clipped to the duty range.

    The discrete state holds the delay buffer of measurements and the
    output. An initialization event fills every delay slot with the
    measurement at the initial time and sets the output to mid range;
    updates run every dt, ``offset_s`` after the sensor's samples.
    """

    def __init__(self, design: ReducedLqrDesign, offset_s: float = 1e-3):
        super().__init__()
        self._design = design
        obs = design.rom.observables
        self._n = design.rom.C.shape[0]
        self._m = obs.dimension(self._n)
        self._p = design.rom.B.shape[1]
        self._d = obs.delays
        self._markers = self.DeclareVectorInputPort("markers", self._n)
        self._reference = self.DeclareVectorInputPort("reference", self._n)
        self._z = self.DeclareDiscreteState(self._m)
        self._out = self.DeclareDiscreteState(np.full(self._p, np.mean(design.duty_range)))
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclarePeriodicDiscreteUpdateEvent(design.rom.dt, offset_s, self._update)
        self.DeclareVectorOutputPort("duty", BasicVector(self._p), self._calc_duty,
                                     {self.xd_ticket()})

    def _calc_duty(self, context, output):
        output.SetFromVector(context.get_discrete_state(self._out).get_value())

    def _initialize(self, context, state):
        state.set_value(self._z, np.tile(self._markers.Eval(context), self._d + 1))
        state.set_value(self._out, np.full(self._p, np.mean(self._design.duty_range)))

    def _update(self, context, state):
        x = self._markers.Eval(context)
        z_old = context.get_discrete_state(self._z).get_value()
        z = np.concatenate([x, z_old[:self._m - self._n]])
        state.set_value(self._z, z)
        state.set_value(self._out, self._design.control(z, self._reference.Eval(context)))
