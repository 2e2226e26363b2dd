"""Koopman-LQR with the static Koopman pregain (Sec. 4.3.5, eq. 4.31) as a Drake LeafSystem.

    u = -K (z - z_ref) + G z_ref

K is the discrete LQR gain of the lifted model (A, B) with diagonal Q on the
lifted state and R = r I; G = U_static X_static^+ is the static Koopman
operator. A tip reference becomes a lifted reference in two steps:

1. x_ref = M(p_ref): the full marker configuration for a tip position, a
   polynomial in the tip's (x, y, z) fitted by least squares to the settled
   training poses (each held step's mean), so that a reference lies on the
   arm's own family of steady shapes. The height is needed past about 90 deg
   of bend, where the tip swings back toward the axis and (x, y) alone no
   longer tells two poses apart (``reference_inputs: xy`` keeps the map of
   (x, y) only);
2. z_ref for the LQR: either the reference's own recent history in the
   delay slots, [x_ref(t), x_ref(t - dt), ...] (``history``, the default),
   or x_ref repeated (``tiled``). With ``tiled`` a moving reference looks
   stationary to the LQR, which then damps the motion it is asked for.

The pregain always sees the settled lift of x_ref(t), x_ref repeated: G is
learned from settled poses, whose delay slots are equal, so how it splits
its weight between the slots is fixed only by noise, and a lift with
unequal slots would read that noise out.

Baselines share the interface: ``pregain: false`` (LQR only), an integral
weight > 0 (LQI on the tip error, the design the dissertation rejected as
noise sensitive), and ``lqr: false`` (the static pregain alone).
"""

import dataclasses as dc
import itertools
import time
import warnings

import numpy as np
from pydrake.systems.controllers import DiscreteTimeLinearQuadraticRegulator
from pydrake.systems.framework import BasicVector, LeafSystem

from controllers.koopman import (
    Observables,
    RankDeficientWarning,
    fit_hdmdc,
    fit_static_operator,
    static_data,
)
from controllers.koopman.hdmdc import solve_least_squares

REFERENCES = ("history", "tiled")


@dc.dataclass
class KoopmanLqrParams:
    """Design choices of the controller (YAML).

    Attributes:
        delays: time delays of the lifted state (Sec. 4.3.5: 2).
        training_minutes: minutes of step data to learn from (5).
        q_tip: Q weight on the current tip marker's coordinates (m^-2).
        q_other: Q weight on every other lifted coordinate.
        r: R = r I on the duty cycles.
        pregain: add the static Koopman pregain G z_ref.
        lqr: use the LQR term (false: the pregain alone).
        integral_weight: > 0 adds integrators of the tip's x-y error (LQI) with this
            weight (x-y only: the tip's height follows from them on the arm's bowl).
        reference: ``history`` or ``tiled`` (module docstring).
        reference_degree: degree of the polynomial tip -> configuration map. On
            Robot 1's settled poses a quadratic in (x, y, z) holds targets to
            108 deg of bend within 30 mm, a cubic to 131 deg but off its poses (the
            circles on the fitted bowl) it bends away: 16 % of the radius on a
            180 mm circle against 7 %; a cubic in (x, y) stops at 98 deg.
        reference_inputs: ``xyz`` or ``xy``, the tip coordinates that map.
        duty_range: [low, high] the output is clipped to; None: the range of
            the training inputs (``design_arm_controller``: the arm's).
    """

    delays: int = 2
    training_minutes: float = 5.0
    q_tip: float = 1.0
    q_other: float = 0.0
    r: float = 1.0
    pregain: bool = True
    lqr: bool = True
    integral_weight: float = 0.0
    reference: str = "history"
    reference_degree: int = 2
    reference_inputs: str = "xyz"
    duty_range: list[float] | None = None


REFERENCE_INPUTS = ("xyz", "xy")


def validate_lqr_params(p: KoopmanLqrParams, prefix: str = "") -> None:
    if int(p.delays) != p.delays or p.delays < 0:
        raise ValueError(f"{prefix}delays must be an integer >= 0, got {p.delays!r}")
    for key in ("training_minutes", "r"):
        if not getattr(p, key) > 0:
            raise ValueError(f"{prefix}{key} must be > 0, got {getattr(p, key)!r}")
    for key in ("q_tip", "q_other", "integral_weight"):
        if not getattr(p, key) >= 0:
            raise ValueError(f"{prefix}{key} must be >= 0, got {getattr(p, key)!r}")
    if p.q_tip == 0 and p.q_other == 0 and p.lqr:
        raise ValueError(f"{prefix}q_tip and q_other are both 0: Q would be zero")
    if p.reference not in REFERENCES:
        raise ValueError(f"{prefix}reference must be one of {REFERENCES}, got {p.reference!r}")
    if int(p.reference_degree) != p.reference_degree or not 1 <= p.reference_degree <= 5:
        raise ValueError(f"{prefix}reference_degree must be an integer in [1, 5], "
                         f"got {p.reference_degree!r}")
    if p.reference_inputs not in REFERENCE_INPUTS:
        raise ValueError(f"{prefix}reference_inputs must be one of {REFERENCE_INPUTS}, "
                         f"got {p.reference_inputs!r}")
    if p.duty_range is not None and (
            len(p.duty_range) != 2 or not 0 <= p.duty_range[0] < p.duty_range[1] <= 1):
        raise ValueError(f"{prefix}duty_range must be [low, high] in [0, 1], got {p.duty_range}")


def poly_features(points: np.ndarray, degree: int) -> np.ndarray:
    """Every monomial of the columns of ``points`` (2 or 3) up to ``degree``."""
    points = np.atleast_2d(points)
    powers = [e for e in itertools.product(range(degree + 1), repeat=points.shape[1])
              if sum(e) <= degree]
    powers.sort(key=lambda e: (sum(e), e))
    return np.stack([np.prod(points ** np.array(e), axis=1) for e in powers], axis=1)


@dc.dataclass
class ReferenceMap:
    """x_ref = M(p_tip): settled marker configurations as a polynomial in the tip's position.

    Attributes:
        coefficients: (terms, n) of the monomials of the tip coordinates used.
        degree: the polynomial's degree.
        tip: the state coordinates of the tip marker.
        axes: how many tip coordinates map: 3 (x, y, z) or 2 (x, y).
    """

    coefficients: np.ndarray
    degree: int
    tip: slice
    axes: int = 3

    @classmethod
    def fit(cls, settled_states: np.ndarray, degree: int, tip: slice,
            axes: int = 3) -> "ReferenceMap":
        features = poly_features(settled_states[:, tip][:, :axes], degree)
        if len(features) < features.shape[1]:
            raise ValueError(f"{len(features)} settled poses cannot fit a degree-{degree} "
                             f"reference map ({features.shape[1]} terms)")
        coefficients = solve_least_squares(features, settled_states)[0]
        return cls(coefficients, degree, tip, axes)

    def __call__(self, tip_position) -> np.ndarray:
        point = np.asarray(tip_position, float)[:self.axes][None]
        return (poly_features(point, self.degree) @ self.coefficients)[0]


@dc.dataclass
class Bowl:
    """The tip's height over its distance from the axis, fitted to settled poses:
    z = -L + a r^2 + b r^4 (through the straight pose, even in r)."""

    length: float
    a: float
    b: float

    @classmethod
    def fit(cls, settled_tips: np.ndarray, length: float) -> "Bowl":
        r = np.hypot(settled_tips[:, 0], settled_tips[:, 1])
        coef = np.linalg.lstsq(np.stack([r**2, r**4], 1), settled_tips[:, 2] + length,
                               rcond=None)[0]
        return cls(float(length), float(coef[0]), float(coef[1]))

    def __call__(self, radius):
        r2 = np.square(radius)
        return -self.length + self.a * r2 + self.b * r2**2


@dc.dataclass
class KoopmanLqrDesign:
    """Everything the controller needs, built from data by ``design_koopman_lqr``."""

    params: KoopmanLqrParams
    model: object
    K: np.ndarray
    Ki: np.ndarray
    G: np.ndarray
    reference_map: ReferenceMap
    build_seconds: float
    closed_loop_radius: float
    bowl: Bowl | None = None

    @property
    def state_dim(self) -> int:
        return self.model.state_dim


def _stabilizable(A, B, tol=1e-9) -> tuple[bool, float]:
    """PBH test on the eigenvalues with |lambda| >= 1; returns (ok, largest unstable |lambda|)."""
    lam = np.linalg.eigvals(A)
    worst = 0.0
    for value in lam[np.abs(lam) >= 1 - 1e-12]:
        pencil = np.hstack([A - value * np.eye(len(A)), B])
        s = np.linalg.svd(pencil, compute_uv=False)
        if s[-1] < tol * max(1.0, s[0]):
            return False, abs(value)
        worst = max(worst, abs(value))
    return True, worst


def design_koopman_lqr(episodes, params: KoopmanLqrParams, dt: float,
                       tip: slice | None = None, *, arm_length: float | None = None,
                       bowl_episodes=None) -> KoopmanLqrDesign:
    """Model, static operator, reference map and gains from step episodes, in one call.

    Args:
        episodes: Episodes of held steps (with settled masks).
        params: the design choices.
        dt: sample period (s).
        tip: the state coordinates of the tip marker (default: the last three).
        arm_length: the arm's length (m); with it the design also holds the
            tip's reachable surface (``Bowl``), so references can be placed on it.
        bowl_episodes: the episodes whose settled tips fit the bowl (default:
            ``episodes``).

    Raises:
        ValueError: for bad parameters or an unstabilizable model.
    """
    validate_lqr_params(params)
    start = time.perf_counter()
    obs = Observables(int(params.delays), 1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RankDeficientWarning)
        model = fit_hdmdc(episodes, obs, dt)
    n, m, p = model.state_dim, model.lifted_dim, model.input_dim
    if n < 3:
        raise ValueError(f"the state must hold the tip marker's 3 coordinates, it has {n}")
    tip = tip if tip is not None else slice(n - 3, n)
    G = fit_static_operator(episodes, obs).G if params.pregain else np.zeros((p, m))
    settled = static_data(episodes, Observables(0, 1))[0]
    reference_map = ReferenceMap.fit(settled, int(params.reference_degree), tip,
                                     len(params.reference_inputs))
    if params.duty_range is None:
        inputs = np.concatenate([e.inputs for e in episodes])
        params = dc.replace(params, duty_range=[float(inputs.min()), float(inputs.max())])
    K = np.zeros((p, m))
    Ki = np.zeros((p, 2))
    radius = float(np.abs(np.linalg.eigvals(model.A)).max())
    if params.lqr:
        q = np.full(m, float(params.q_other))
        q[tip] = params.q_tip
        A, B, Q = model.A, model.B, np.diag(q)
        if params.integral_weight > 0:
            C_xy = np.zeros((2, m))
            C_xy[:, tip] = np.eye(3)[:2]
            A = np.block([[A, np.zeros((m, 2))], [C_xy, np.eye(2)]])
            B = np.vstack([B, np.zeros((2, p))])
            Q = np.diag(np.concatenate([q, np.full(2, float(params.integral_weight))]))
        ok, worst = _stabilizable(A, B)
        if not ok:
            raise ValueError(f"the lifted model is not stabilizable: a mode with |lambda| = "
                             f"{worst:.4f} is not reachable from the inputs")
        try:
            gain, _ = DiscreteTimeLinearQuadraticRegulator(A, B, Q, params.r * np.eye(p))
        except RuntimeError as err:
            raise ValueError(f"the Riccati equation has no stabilizing solution: {err}") from err
        K, Ki = gain[:, :m], gain[:, m:] if params.integral_weight > 0 else Ki
        radius = float(np.abs(np.linalg.eigvals(A - B @ gain)).max())
    bowl = None
    if arm_length is not None:
        tips = static_data(bowl_episodes if bowl_episodes is not None else episodes,
                           Observables(0, 1))[0][:, tip]
        bowl = Bowl.fit(tips, arm_length)
    return KoopmanLqrDesign(params, model, K, Ki, G, reference_map,
                            time.perf_counter() - start, radius, bowl)


class KoopmanLqrController(LeafSystem):
    """The control law of eq. 4.31 at the model's rate.

    Input ports:
        markers: the measured marker coordinates (n).
        reference: the tip reference position (3, m, world).
    Output ports:
        duty: valve duty cycles, clipped to the duty range.
        u_static: the pregain G z_ref (z_ref settled: x_ref repeated).
        u_dynamic: the LQR part -K (z - z_ref) (and the integral term).

    The discrete state holds the delay buffer of measurements, the
    reference history, the tip-error integral, the outputs and a count of
    clipped samples. An initialization event lifts the measurement and the
    reference at the initial time as if they had been held forever (each
    repeated in every delay slot), zeroes the integral and the count and sets
    the outputs to mid range. It is a discrete update, so in a Simulator it
    sees a sensor whose own (unrestricted) initialization has already run
    (``MarkerSensor``). Updates run every dt, ``offset_s`` after the sensor's
    samples, so each update sees a fresh sample.
    """

    def __init__(self, design: KoopmanLqrDesign, offset_s: float = 1e-3):
        super().__init__()
        self._design = design
        model = design.model
        self._n, self._m, self._p = model.state_dim, model.lifted_dim, model.input_dim
        self._d = model.observables.delays
        self._tip = design.reference_map.tip
        self._low, self._high = design.params.duty_range
        self._markers = self.DeclareVectorInputPort("markers", self._n)
        self._reference = self.DeclareVectorInputPort("reference", 3)
        self._z = self.DeclareDiscreteState(self._m)
        self._zref = self.DeclareDiscreteState(self._m)
        self._integral = self.DeclareDiscreteState(2)
        self._out = self.DeclareDiscreteState(self._mid_outputs())
        self._clipped_samples = self.DeclareDiscreteState(1)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self.DeclarePeriodicDiscreteUpdateEvent(model.dt, offset_s, self._update)
        self.DeclareVectorOutputPort("duty", BasicVector(self._p),
                                     lambda c, o: self._slice(c, o, 0), {self.xd_ticket()})
        self.DeclareVectorOutputPort("u_static", BasicVector(self._p),
                                     lambda c, o: self._slice(c, o, 1), {self.xd_ticket()})
        self.DeclareVectorOutputPort("u_dynamic", BasicVector(self._p),
                                     lambda c, o: self._slice(c, o, 2), {self.xd_ticket()})

    @property
    def design(self) -> KoopmanLqrDesign:
        return self._design

    def clipped_count(self, context) -> int:
        """Output samples clipped to the duty range since initialization (one per input)."""
        return int(context.get_discrete_state(self._clipped_samples).get_value()[0])

    def _mid_outputs(self) -> np.ndarray:
        # duty and u_static at mid range, u_dynamic zero: the parts still sum to the duty.
        mid = np.full(self._p, 0.5 * (self._low + self._high))
        return np.concatenate([mid, mid, np.zeros(self._p)])

    def _slice(self, context, output, k):
        values = context.get_discrete_state(self._out).get_value()
        output.SetFromVector(values[k * self._p:(k + 1) * self._p])

    def control(self, z, z_ref, z_settled, integral):
        """(duty, u_static, u_dynamic, clipped) for the lifted state z, the LQR's reference
        z_ref and the settled lift of the reference z_settled."""
        d = self._design
        u_static = d.G @ z_settled
        u_dynamic = -d.K @ (z - z_ref) - d.Ki @ integral
        u = u_static + u_dynamic
        if not np.all(np.isfinite(u)):
            raise ValueError(f"the controller's output is not finite: {u}")
        clipped = int(np.count_nonzero((u < self._low) | (u > self._high)))
        return np.clip(u, self._low, self._high), u_static, u_dynamic, clipped

    def _initialize(self, context, state):
        x = self._markers.Eval(context)
        x_ref = self._design.reference_map(self._reference.Eval(context))
        state.set_value(self._z, np.tile(x, self._d + 1))
        state.set_value(self._zref, np.tile(x_ref, self._d + 1))
        state.set_value(self._integral, np.zeros(2))
        state.set_value(self._out, self._mid_outputs())
        state.set_value(self._clipped_samples, [0.0])

    def _update(self, context, state):
        x = self._markers.Eval(context)
        x_ref = self._design.reference_map(self._reference.Eval(context))
        z_old = context.get_discrete_state(self._z).get_value()
        z = np.concatenate([x, z_old[:self._m - self._n]])
        z_settled = np.tile(x_ref, self._d + 1)
        if self._design.params.reference == "history":
            zref_old = context.get_discrete_state(self._zref).get_value()
            z_ref = np.concatenate([x_ref, zref_old[:self._m - self._n]])
        else:
            z_ref = z_settled
        integral = context.get_discrete_state(self._integral).get_value() + (
            x[self._tip][:2] - x_ref[self._tip][:2])
        duty, u_static, u_dynamic, clipped = self.control(z, z_ref, z_settled, integral)
        state.set_value(self._z, z)
        state.set_value(self._zref, z_ref)
        state.set_value(self._integral, integral)
        state.set_value(self._out, np.concatenate([duty, u_static, u_dynamic]))
        state.set_value(self._clipped_samples,
                        context.get_discrete_state(self._clipped_samples).get_value() + clipped)
