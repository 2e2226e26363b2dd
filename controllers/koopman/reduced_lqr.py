"""LQR on a reduced Koopman model (Sec. 4.2.6, Fig. 4.1 bottom) as a Drake LeafSystem.

The reduced model psi+ = A psi + B u, x = C psi, psi = P z (``ReducedModel``)
is driven to a static tip target p_ref by

    u = u_ref - K (P z - psi_ref),   psi_ref = (I - A)^-1 B u_ref,

with K the discrete LQR gain of (A, B) for Q = q_tip C_tip^T C_tip (+ a small
weight on every reduced coordinate, so that Q is positive definite) and
R = r I, and u_ref the input in the duty range whose steady tip the reduced
model puts closest to p_ref (bounded least squares on the model's steady
gain). Sec. 4.2 has no static Koopman operator and no integral action: the
steady tip error is the reduced model's own steady error.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.controllers import DiscreteTimeLinearQuadraticRegulator
from pydrake.systems.framework import BasicVector, LeafSystem
from scipy.optimize import lsq_linear

from controllers.koopman.spectrum import ReducedModel


@dc.dataclass
class ReducedLqrDesign:
    """Gains of the reduced-model LQR.

    Attributes:
        rom: the reduced model.
        K: LQR gain on the reduced coordinates (p, r).
        steady: (I - A)^-1 B, reduced coordinates per unit of held input (r, p).
        duty_range: [low, high] of the inputs.
        tip: the state coordinates of the tip marker.
    """

    rom: ReducedModel
    K: np.ndarray
    steady: np.ndarray
    duty_range: tuple[float, float]
    tip: slice

    def reference_input(self, tip_target) -> np.ndarray:
        """u_ref in the duty range whose steady reduced-model tip is closest to ``tip_target``."""
        target = np.asarray(tip_target, dtype=float)
        if target.shape != (3,):
            raise ValueError(f"tip_target must be a 3-vector (m), got shape {target.shape}")
        gain = self.rom.C[self.tip] @ self.steady
        low, high = self.duty_range
        return lsq_linear(gain, target, bounds=(low, high)).x

    def control(self, z: np.ndarray, tip_target) -> np.ndarray:
        """The clipped duty cycles for the lifted state ``z`` and the tip target (m)."""
        u_ref = self.reference_input(tip_target)
        u = u_ref - self.K @ (self.rom.projection @ z - self.steady @ u_ref)
        if not np.all(np.isfinite(u)):
            raise ValueError(f"the controller's output is not finite: {u}")
        return np.clip(u, *self.duty_range)


def design_reduced_lqr(rom: ReducedModel, duty_range, q_tip: float = 1.0, r: float = 1.0,
                       q_floor: float = 1e-6, tip: slice | None = None) -> ReducedLqrDesign:
    """The LQR gain and steady map of ``rom`` (module docstring).

    Args:
        duty_range: [low, high] of the inputs.
        q_tip: Q weight on the tip marker's coordinates (m^-2).
        r: R = r I on the duty cycles.
        q_floor: Q weight on every reduced coordinate.
        tip: the state coordinates of the tip marker (default: the last three).

    Raises:
        ValueError: for bad weights or when the Riccati equation has no
            stabilizing solution.
    """
    for key, value in (("q_tip", q_tip), ("r", r), ("q_floor", q_floor)):
        if not value > 0:
            raise ValueError(f"{key} must be > 0, got {value!r}")
    if rom.observables.order != 1:
        raise ValueError(f"the controller lifts by delays only; the model's observables have "
                         f"monomials to order {rom.observables.order}")
    low, high = (float(v) for v in duty_range)
    if not low < high:
        raise ValueError(f"duty_range must be [low, high] with low < high, got {duty_range}")
    n = rom.C.shape[0]
    tip = tip if tip is not None else slice(n - 3, n)
    C_tip = rom.C[tip]
    Q = q_tip * C_tip.T @ C_tip + q_floor * np.eye(rom.order)
    try:
        K, _ = DiscreteTimeLinearQuadraticRegulator(rom.A, rom.B, Q, r * np.eye(rom.B.shape[1]))
    except RuntimeError as err:
        raise ValueError(f"the Riccati equation of the reduced model has no stabilizing "
                         f"solution: {err}") from err
    steady = np.linalg.solve(np.eye(rom.order) - rom.A, rom.B)
    return ReducedLqrDesign(rom, K, steady, (low, high), tip)


class ReducedLqrController(LeafSystem):
    """The reduced-model LQR at the model's rate.

    Input ports:
        markers: the measured marker coordinates (n).
        reference: the tip target (3, m, world).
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
        self._reference = self.DeclareVectorInputPort("reference", 3)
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
