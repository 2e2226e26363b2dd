"""Fabric pneumatic muscles: force law, valve lag, and their forces on the arm.

Force law. A fabric pneumatic artificial muscle (fPAM, Naclerio and Hawkes,
RA-L 2020) shortens like a McKibben muscle when inflated. We use the
McKibben law of Chou and Hannaford (IEEE TRA 1996) for a braid angle theta_0
at rest:

    F = eta P (pi D^2 / 4) [3 (1 - eps)^2 cot^2(theta_0) - csc^2(theta_0)],

tension only (F >= 0). theta_0 is set by the muscle's free contraction
eps_max (zero force): cos(theta_0) = 1 / (sqrt(3) (1 - eps_max)); the
dissertation gives eps_max = 35 % (Sec. 4.3.5). eta, the share of the ideal
force that a fabric muscle delivers, is not given and is fitted per arm.

Strap. The law above pulls nothing when the muscle is stretched
(eps < 0) and unpressurised, but a fabric muscle stretched past its rest
length is a strap along its threads: it pulls k_s (-eps) whatever its
pressure (``ArmParams.muscle_strap_stiffness_n``). Without it a muscle on
the outside of a bend stretches freely and two muscles fold the body
through itself.

Valves. Each muscle's pressure follows its valves' steady pressure with a
first-order lag. Two valve models (``ArmParams.valve``):

- ``regulator``: a proportional pressure regulator per muscle, as the
  K-LQR arms of Sec. 4.3.5 / App. A ran (Festo VEAB-L-26-D2-Q4-V1-1R1: a
  0.01-2 bar range, response under 10 ms, exhaust port on vacuum). Its set
  point is linear in the command over the duty range, from the range's
  lowest set point to its highest; with the exhaust on vacuum, venting is
  as fast as filling, so one lag serves both directions, and the pressure
  never goes below the set point's floor (it regulates, it does not pump
  the muscle down to vacuum).
- ``flow_pair``: an inlet and an exhaust proportional flow valve per
  muscle, as in Sec. 4.2.4 (Clippard DV-2M-12, one input-exhaust pair per
  muscle, exhaust command v = 1 - u, exhaust to vacuum). Each valve is
  driven by a duty cycle, open that share of the time, so its mean orifice
  is proportional to its command. With turbulent orifice flow
  q = a sqrt(2 dp / rho) through both, the muscle settles where inflow
  equals outflow:

      u^2 (P_s - P) = (1 - u)^2 (P - P_v)
      P = (u^2 P_s + (1 - u)^2 P_v) / (u^2 + (1 - u)^2),

  with P_s the supply and P_v the exhaust (vacuum) gauge pressure. P moves
  over the whole active region u in [0.3, 0.85] of Sec. 4.2.4 (-37 kPa to
  192 kPa for 200 kPa supply and -80 kPa vacuum), crossing atmospheric at
  u = 1 / (1 + sqrt(P_s / -P_v)); below atmospheric the fabric muscle is
  flat and pulls nothing.

Forces. A muscle runs along the body at a radius, from its anchor on the
mount through attachment points at the bottom of every segment (the last is
the tip); between two successive points it pulls both with its tension,
equal and opposite. The anchor is fixed, so the first piece also bends the
mount joint. A helical muscle's attachment angle turns along the body, so
its pull also twists the arm.

On the plant. ``MuscleActuation`` gives the muscles' generalized force in
one numpy pass from the joint angles. By virtual work a muscle of tension T
and path length L(q) exerts tau = -T dL/dq. Piece k runs from point k (on
the mount for k = 0, else at the bottom of segment k - 1) to point k + 1 at
the bottom of segment k, and depends only on segment k's joint angles q_k:
in the frame of point k's owner it is d = R(q_k) p_{k+1} + h_k, with p the
attachment points in their segments and h_k the hinge of segment k seen
from point k, which is (-p_k,x, -p_k,y, 0) for every k. For a joint with
axis u through the hinge, d|d|/dq = u . ((R p) x d) / |d|
= u . ((R p) x h_k) / |d|. So every joint's torque is local, with no chain
kinematics and no Jacobian; R p and u are written out for the plant's
revolutes about x, y (and z). Only an external tip force needs the whole
chain (``ChainKinematics``). ``SpatialMuscleReference`` is the same force
as ExternallyAppliedSpatialForce objects on the segments from the plant's
body poses: slower, kept as an independent reference for the tests and the
bench.

Rates. At ``muscle_update_ms == time_step_ms`` the generalized force is
computed from the current state at every plant step. At a slower update it
is a discrete state held between updates (zero-order hold), and no Python
runs at the plant steps in between. A held force computed from the state at
t_k acts at the plant steps t_k + h, ..., t_k + T (T the update period, h
the plant step), on average (T + h) / 2 later; the update evaluates the
force at that mid-hold time, with the pressure advanced along its own lag
(exact for the held duty) and the joint angles advanced by their rates. A
settled arm (v = 0, pressures at their targets) feels exactly the
full-rate force.
"""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from plants.common.validation import require_in_range, require_nonnegative, require_positive


def braid_angle(max_contraction):
    """theta_0 (rad) at which the Chou-Hannaford force vanishes at ``max_contraction``."""
    eps = require_in_range("max_contraction", max_contraction, 0.01, 1.0 - 1 / np.sqrt(3))
    return np.arccos(1.0 / (np.sqrt(3.0) * (1.0 - eps)))


def muscle_tension(pressure, contraction, diameter, max_contraction, force_factor=1.0,
                   strap_stiffness=0.0):
    """Tension (N) of a muscle at gauge ``pressure`` (Pa) and ``contraction`` (-).

    Args:
        pressure: muscle gauge pressure (Pa), >= 0.
        contraction: eps = 1 - length / rest length; negative when stretched.
        diameter: muscle diameter D (m).
        max_contraction: free contraction eps_max.
        force_factor: eta, share of the ideal McKibben force.
        strap_stiffness: k_s (N per unit strain), the pull of the stretched
            fabric (eps < 0) at any pressure.
    """
    pressure = np.asarray(pressure, dtype=float)
    if np.any(pressure < 0) or not np.all(np.isfinite(pressure)):
        raise ValueError(f"pressure must be finite and >= 0, got {pressure!r}")
    diameter = require_positive("diameter", diameter)
    force_factor = require_positive("force_factor", force_factor)
    strap_stiffness = require_nonnegative("strap_stiffness", strap_stiffness)
    theta = braid_angle(max_contraction)
    return _tension(pressure, contraction, force_factor * np.pi * diameter**2 / 4.0,
                    3.0 / np.tan(theta) ** 2, 1.0 / np.sin(theta) ** 2, strap_stiffness)


def _tension(pressure, contraction, area, cot2, csc2, strap):
    """The law above without argument checks: area = eta pi D^2 / 4, 3 cot^2, csc^2, k_s."""
    contraction = np.asarray(contraction, dtype=float)
    shape = cot2 * (1.0 - contraction) ** 2 - csc2
    return pressure * area * np.maximum(shape, 0.0) + strap * np.maximum(-contraction, 0.0)


def _cross(a, b):
    """Row-wise cross product over the last axis (faster than np.cross for small arrays)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def valve_opening(command, duty_range):
    """Share (0-1) of the way across the duty range at ``command``, clipped."""
    low, high = duty_range
    return np.clip((np.asarray(command, dtype=float) - low) / (high - low), 0.0, 1.0)


def regulator_setpoint(command, duty_range, min_pressure, max_pressure):
    """Regulator set point (Pa): linear from ``min_pressure`` to ``max_pressure`` over the range."""
    return min_pressure + (max_pressure - min_pressure) * valve_opening(command, duty_range)


def flow_pair_pressure(duty, supply_pressure, exhaust_pressure):
    """Steady gauge pressure (Pa) behind an inlet valve at ``duty`` and an exhaust at 1 - duty.

    Orifice flow balance with each valve's mean orifice proportional to its
    duty cycle (module docstring).
    """
    duty = np.clip(np.asarray(duty, dtype=float), 0.0, 1.0)
    inlet, outlet = duty**2, (1.0 - duty) ** 2
    return (inlet * supply_pressure + outlet * exhaust_pressure) / (inlet + outlet)


def valve_pressure(duty, arm):
    """Steady muscle pressure (Pa) the arm's valves settle to at ``duty``."""
    if arm.valve == "flow_pair":
        return flow_pair_pressure(duty, arm.muscle_pressure_max, arm.exhaust_pressure)
    return regulator_setpoint(duty, arm.duty_range, arm.regulator_min, arm.muscle_pressure_max)


def _axis_rotations(axis: str, angles) -> np.ndarray:
    """(S, 3, 3) rotations by ``angles`` (rad) about the unit axis ``axis`` (x, y or z)."""
    i = "xyz".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    c, s = np.cos(angles), np.sin(angles)
    out = np.zeros((len(angles), 3, 3))
    out[:, i, i] = 1.0
    out[:, j, j] = out[:, k, k] = c
    out[:, j, k] = -s
    out[:, k, j] = s
    return out


class ChainKinematics:
    """Segment frames and joint axes of the arm's serial chain, from the joint angles.

    Segment i hangs from the bottom of segment i - 1 (the mount for i = 0)
    through revolutes about its parent's axes in the order ``axes``; its frame
    origin is at its top and its body axis along -z. This is the chain
    ``plants.arm.plant`` builds, evaluated in numpy instead of through the
    plant's body poses.

    Args:
        axes: the revolutes of each segment, in order from the parent (``"xy"``
            or ``"xyz"``).
        segment_length: length of each segment (m).
        position_indices: (S, len(axes)) indices of those joints in the plant's q.
    """

    def __init__(self, axes, segment_length: float, position_indices):
        self._axes = list(axes)
        self._length = float(segment_length)
        self._q = np.asarray(position_indices, dtype=int)
        if self._q.ndim != 2 or self._q.shape[1] != len(self._axes):
            raise ValueError(f"position_indices must have shape (segments, {len(self._axes)}), "
                             f"got {self._q.shape}")
        self._units = np.eye(3)[["xyz".index(a) for a in self._axes]]

    @property
    def axes(self) -> str:
        """The revolutes of each segment, in order from the parent."""
        return "".join(self._axes)

    @property
    def position_indices(self) -> np.ndarray:
        """(S, A) indices of the chain's joints in the plant's q."""
        return self._q.copy()

    def local_frames(self, q):
        """Each segment's rotation from its parent (S, 3, 3) and joint axes in the parent (S, A, 3).

        Args:
            q: the plant's generalized positions (rad for the arm's joints).
        """
        angles = np.asarray(q, dtype=float)[self._q]
        segments = len(angles)
        axes = np.empty((segments, len(self._axes), 3))
        local = None
        for a, axis in enumerate(self._axes):
            # A revolute's axis is fixed in the frame it rotates out of.
            axes[:, a] = self._units[a] if local is None else local @ self._units[a]
            turn = _axis_rotations(axis, angles[:, a])
            local = turn if local is None else local @ turn
        return local, axes

    def frames(self, q):
        """Rotations R_WS (S, 3, 3), origins p_WSo (S, 3) and joint axes (S, A, 3), world.

        Args:
            q: the plant's generalized positions (rad for the arm's joints).
        """
        local, axes = self.local_frames(q)
        # R_i = L_0 L_1 ... L_i: a prefix product in log2(S) batched rounds.
        rotations = local.copy()
        shift = 1
        while shift < len(local):
            rotations[shift:] = rotations[:-shift] @ rotations[shift:]
            shift *= 2
        origins = np.zeros((len(local), 3))
        origins[1:] = -self._length * np.cumsum(rotations[:-1, :, 2], axis=0)
        parents = np.concatenate([np.eye(3)[None], rotations[:-1]])
        return rotations, origins, np.einsum("sij,saj->sai", parents, axes)


class _Muscles(LeafSystem):
    """What both muscle-force paths share: valves, attachment geometry, force law.

    Input ports ``duty`` (one per muscle) and ``tip_force`` (N, world, on the
    tip point); discrete state: the muscle pressures (Pa) and a count of
    clipped duty samples; output ``pressures``.

    Args:
        arm: the ArmParams.
        period_s: the valves' update period (s).
    """

    def __init__(self, arm, period_s: float):
        super().__init__()
        self._arm = arm
        self._n = len(arm.muscles)
        count = arm.segment_count
        self._length = arm.segment_length
        # The anchor on the mount (world frame, z = 0), then one point at the
        # bottom of each segment (z = -length in its frame); the last is the tip.
        s_points = np.arange(count + 1) * self._length
        radius = arm.body_radius + np.array([m.diameter_cm for m in arm.muscles]) * 1e-2 / 2
        angles = np.array([[np.deg2rad(m.angle_deg + m.helix_deg * s / arm.length)
                            for s in s_points] for m in arm.muscles])
        self._points = radius[:, None, None] * np.stack([np.cos(angles), np.sin(angles),
                                                         np.zeros_like(angles)], axis=-1)
        self._points[:, 1:, 2] = -self._length
        # Rest length: the path through the points with the arm hanging straight.
        straight = self._points.copy()
        straight[:, :, 2] = -s_points
        self._rest_length = np.linalg.norm(np.diff(straight, axis=1), axis=-1).sum(axis=1)
        diameters = np.array([m.diameter_cm for m in arm.muscles]) * 1e-2
        theta = braid_angle(arm.muscle_max_contraction)
        self._law = (arm.muscle_force_factor * np.pi * diameters**2 / 4.0,
                     3.0 / np.tan(theta) ** 2, 1.0 / np.sin(theta) ** 2,
                     arm.muscle_strap_stiffness_n)
        self._period = period_s
        self._decay = np.exp(-1e3 * period_s / arm.valve_time_constant_ms)
        self._duty_port = self.DeclareVectorInputPort("duty", self._n)
        self._tip_force_port = self.DeclareVectorInputPort("tip_force", 3)
        # The duty is sampled (60 Hz) more slowly than the valves update: the
        # target is recomputed only when the duty input changes.
        producer = ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros(self._n + 1)),
                                 calc=self._calc_valve_target)
        self._target = self.DeclareCacheEntry("valve_target", producer,
                                              {self._duty_port.ticket()})
        self._pressure = self.DeclareDiscreteState(self._n)
        self._clipped = self.DeclareDiscreteState(1)
        self.DeclareStateOutputPort("pressures", self._pressure)

    @property
    def rest_lengths(self) -> np.ndarray:
        return self._rest_length.copy()

    def clipped_count(self, context) -> int:
        return int(context.get_discrete_state(self._clipped).get_value()[0])

    def get_pressures(self, context) -> np.ndarray:
        """The muscles' gauge pressures (Pa) held in ``context``."""
        return context.get_discrete_state(self._pressure).get_value().copy()

    def set_pressures(self, context, pressures) -> None:
        """Sets the muscles' gauge pressures (Pa) in ``context``."""
        context.SetDiscreteState(self._pressure, np.asarray(pressures, dtype=float))

    def _valve_target(self, context):
        """(steady pressures the valves drive toward, duty samples clipped)."""
        value = self._target.Eval(context)
        return value[:-1], value[-1]

    def _calc_valve_target(self, context, value):
        duty = self._duty_port.Eval(context)
        if not np.all(np.isfinite(duty)):
            raise ValueError(f"duty must be finite, got {duty!r}")
        low, high = self._arm.duty_range
        clipped = np.count_nonzero((duty < low) | (duty > high))
        value.set_value(np.append(valve_pressure(np.clip(duty, low, high), self._arm), clipped))

    def _update_valves(self, context, state):
        self._advance_valves(context, state)

    def _advance_valves(self, context, state):
        """Advances the pressures one update period along their first-order lag.

        Returns the valves' target pressures (Pa).
        """
        target, clipped = self._valve_target(context)
        p = context.get_discrete_state(self._pressure).get_value()
        state.set_value(self._pressure, target + (p - target) * self._decay)
        count = context.get_discrete_state(self._clipped).get_value()
        state.set_value(self._clipped, count + clipped)
        return target


class MuscleActuation(_Muscles):
    """Valve lag and the muscles' generalized forces on the arm's joints.

    Input ports:
        duty: valve duty cycles, one per muscle (clipped to the duty range;
            the number of clipped samples is counted).
        tip_force: an external force (N, world frame) on the tip point.
        state: the plant's state [q, v].
    Output ports:
        generalized_force: muscle pulls and the tip force on the plant's
            generalized velocities (N m for the arm's joints), for its
            ``applied_generalized_force`` input.
        pressures: muscle pressures (Pa), the discrete state.
        contractions: muscle contractions.

    At ``arm.muscle_update_ms == arm.time_step_ms`` the force is evaluated
    from the current state at every plant step; at a slower update it is held
    between updates (module docstring).

    Args:
        arm: the ArmParams.
        kinematics: the arm's ChainKinematics.
        velocity_indices: (S, joints per segment) indices of the arm's joints
            in the plant's v, in the kinematics' order.
        num_positions: size of the plant's q.
        num_velocities: size of the plant's v.
    """

    def __init__(self, arm, kinematics: ChainKinematics, velocity_indices, num_positions: int,
                 num_velocities: int):
        if kinematics.axes not in ("xy", "xyz"):
            raise ValueError(f"kinematics.axes must be 'xy' or 'xyz' (the arm's revolutes), "
                             f"got {kinematics.axes!r}")
        held = arm.muscle_update_ms > arm.time_step_ms
        super().__init__(arm, 1e-3 * (arm.muscle_update_ms if held else arm.time_step_ms))
        self._kinematics = kinematics
        self._twist = kinematics.axes == "xyz"
        self._v = np.asarray(velocity_indices, dtype=int)
        self._q = kinematics.position_indices
        self._nq, self._nv = num_positions, num_velocities
        # Each piece's far end p_{k+1} (x, y; z = -length in segment k), and
        # h_k = (-p_k,x, -p_k,y, 0), the hinge of segment k seen from point k.
        self._ends = self._points[:, 1:, :2].transpose(2, 0, 1).copy()
        self._hinge = (-self._points[:, :-1, 0], -self._points[:, :-1, 1])
        self._state_port = self.DeclareVectorInputPort("state", num_positions + num_velocities)
        if held:
            # The held force stands for the steps t + h ... t + T: evaluate it mid-hold.
            self._lead = 0.5e-3 * (arm.muscle_update_ms + arm.time_step_ms)
            self._lead_decay = np.exp(-1e3 * self._lead / arm.valve_time_constant_ms)
            self._force = self.DeclareDiscreteState(num_velocities)
            self.DeclarePeriodicDiscreteUpdateEvent(self._period, 0.0, self._update_held)
            self.DeclareInitializationDiscreteUpdateEvent(self._initialize_held)
            self.DeclareStateOutputPort("generalized_force", self._force)
        else:
            self.DeclarePeriodicDiscreteUpdateEvent(self._period, 0.0, self._update_valves)
            self.DeclareVectorOutputPort("generalized_force", num_velocities,
                                         self._calc_generalized_force)
        self.DeclareVectorOutputPort("contractions", BasicVector(self._n),
                                     self._calc_contractions)

    @property
    def kinematics(self) -> ChainKinematics:
        return self._kinematics

    def generalized_forces(self, q, pressures, tip_force) -> np.ndarray:
        """(nv,) generalized force of the muscles at ``pressures`` (Pa) and ``tip_force`` (N).

        Args:
            q: the plant's generalized positions.
            pressures: muscle gauge pressures (Pa).
            tip_force: external force on the tip point (N, world).
        """
        angles = np.asarray(q, dtype=float)[self._q]
        c, s = np.cos(angles), np.sin(angles)
        (mx, my, mz), lengths = self._pieces(c, s)
        contraction = 1.0 - lengths.sum(axis=1) / self._rest_length
        tension = _tension(np.maximum(np.asarray(pressures, dtype=float), 0.0), contraction,
                           *self._law)
        # C = -sum_m T_m (R p) x h / |d|, parent frame (h_z = 0); tau = u . C per joint.
        weight = -tension[:, None] / lengths
        hx, hy = self._hinge
        cx = (weight * (-mz * hy)).sum(axis=0)
        cy = (weight * (mz * hx)).sum(axis=0)
        cz = (weight * (mx * hy - my * hx)).sum(axis=0)
        # Axes in the parent frame: x; R_x(q_x) y; R_x(q_x) R_y(q_y) z.
        cos_x, sin_x, cos_y, sin_y = c[:, 0], s[:, 0], c[:, 1], s[:, 1]
        tau = np.zeros(self._nv)
        v = self._v
        tau[v[:, 0]] = cx
        tau[v[:, 1]] = cos_x * cy + sin_x * cz
        if self._twist:
            tau[v[:, 2]] = sin_y * cx - sin_x * cos_y * cy + cos_x * cos_y * cz
        tip_force = np.asarray(tip_force, dtype=float)
        if np.any(tip_force):
            rotations, origins, world_axes = self._kinematics.frames(q)
            tip = origins[-1] - self._length * rotations[-1][:, 2]
            tau[self._v] += np.einsum("sak,sk->sa", world_axes,
                                      _cross(tip - origins, tip_force))
        return tau

    def _pieces(self, c, s):
        """The pieces from point k to the bottom of segment k, for every segment k.

        Args:
            c, s: cos and sin of the joint angles of every segment (S, A).

        Returns:
            R p_{k+1} as its x, y, z arrays (M, S) in the frame of point k's
            owner, and the pieces' lengths |d| (M, S).
        """
        px, py = self._ends
        if self._twist:
            px, py = px * c[:, 2] - py * s[:, 2], px * s[:, 2] + py * c[:, 2]
        # R_x(q_x) R_y(q_y) (px, py, -length).
        pz = -self._length
        mx = px * c[:, 1] + pz * s[:, 1]
        lower = pz * c[:, 1] - px * s[:, 1]
        my = py * c[:, 0] - lower * s[:, 0]
        mz = py * s[:, 0] + lower * c[:, 0]
        hx, hy = self._hinge
        dx, dy = mx + hx, my + hy
        return (mx, my, mz), np.sqrt(dx * dx + dy * dy + mz * mz)

    def _pressures(self, context):
        return context.get_discrete_state(self._pressure).get_value()

    def _calc_generalized_force(self, context, output):
        x = self._state_port.Eval(context)
        output.SetFromVector(self.generalized_forces(
            x[:self._nq], self._pressures(context), self._tip_force_port.Eval(context)))

    def _mid_hold_force(self, context, target):
        """The force at the middle of the coming hold, from the state and valves now."""
        x = self._state_port.Eval(context)
        q = x[:self._nq].copy()
        q[self._q] += self._lead * x[self._nq:][self._v]
        pressure = target + (self._pressures(context) - target) * self._lead_decay
        return self.generalized_forces(q, pressure, self._tip_force_port.Eval(context))

    def _update_held(self, context, state):
        # The force reads the pressures in ``context``, from before this update.
        target = self._advance_valves(context, state)
        state.set_value(self._force, self._mid_hold_force(context, target))

    def _initialize_held(self, context, state):
        state.set_value(self._force, self._mid_hold_force(context, self._valve_target(context)[0]))

    def _calc_contractions(self, context, output):
        x = self._state_port.Eval(context)
        angles = x[:self._nq][self._q]
        lengths = self._pieces(np.cos(angles), np.sin(angles))[1]
        output.SetFromVector(1.0 - lengths.sum(axis=1) / self._rest_length)


class SpatialMuscleReference(_Muscles):
    """Reference path of the muscle force: spatial forces on the segments from the body poses.

    The same valves and force law as ``MuscleActuation`` at its full rate,
    written as one ExternallyAppliedSpatialForce per segment from the plant's
    body poses. It shares no kinematics with ``MuscleActuation``, so the
    tests and the bench hold the two against each other; it is several times
    slower and not used by the station.

    Input ports ``duty``, ``tip_force`` and ``body_poses`` (the plant's);
    output ports ``spatial_forces``, ``pressures`` and ``contractions``. The
    valves update at the plant step ``arm.time_step_ms``.

    Args:
        arm: the ArmParams.
        segment_body_indices: body indices of the segments, mount to tip.
    """

    def __init__(self, arm, segment_body_indices):
        super().__init__(arm, 1e-3 * arm.time_step_ms)
        self._bodies = list(segment_body_indices)
        self._body_ints = [int(b) for b in self._bodies]
        self._poses_port = self.DeclareAbstractInputPort("body_poses",
                                                         AbstractValue.Make([RigidTransform()]))
        self.DeclarePeriodicDiscreteUpdateEvent(self._period, 0.0, self._update_valves)
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_spatial_forces)
        self.DeclareVectorOutputPort("contractions", BasicVector(self._n),
                                     self._calc_contractions)

    def _points_in_world(self, rotations, origins):
        """Attachment offsets R p (M, S + 1, 3) from their owners' origins, and positions.

        The anchor's owner is the world (the mount); point k >= 1 is segment k - 1's.
        """
        rotations = np.concatenate([np.eye(3)[None], rotations])
        origins = np.concatenate([np.zeros((1, 3)), origins])
        offsets = np.einsum("kij,mkj->mki", rotations, self._points)
        return offsets, offsets + origins[None]

    def _pulls(self, world, pressure):
        """Net muscle force on every attachment point (M, S + 1, 3), N, and the contractions.

        Each piece between two points pulls both toward each other with the
        muscle's tension.
        """
        pieces = np.diff(world, axis=1)
        lengths = np.sqrt(np.einsum("mki,mki->mk", pieces, pieces))
        contraction = 1.0 - lengths.sum(axis=1) / self._rest_length
        tension = _tension(np.maximum(pressure, 0.0), contraction, *self._law)
        pulls = tension[:, None, None] * pieces / lengths[..., None]
        net = np.zeros_like(world)
        net[:, :-1] += pulls
        net[:, 1:] -= pulls
        return net, contraction

    def _frames(self, context):
        """Rotations (S, 3, 3) and origins (S, 3) of the segments in the world."""
        poses = self._poses_port.Eval(context)
        matrices = np.array([poses[b].GetAsMatrix34() for b in self._body_ints])
        return matrices[:, :, :3], matrices[:, :, 3]

    def _calc_contractions(self, context, output):
        _, world = self._points_in_world(*self._frames(context))
        output.SetFromVector(self._pulls(world, np.zeros(self._n))[1])

    def segment_wrenches(self, context):
        """(S, 6) wrenches [torque, force] (world frame, about each segment's origin).

        Each muscle piece pulls its two end points toward each other; the
        external tip force acts at the tip.
        """
        rotations, origins = self._frames(context)
        offsets, world = self._points_in_world(rotations, origins)
        pressure = context.get_discrete_state(self._pressure).get_value()
        net, _ = self._pulls(world, pressure)
        torques = _cross(offsets, net).sum(axis=0)
        forces = net.sum(axis=0)
        # Point k >= 1 belongs to segment k - 1; the anchor's pull goes into the mount.
        wrench = np.concatenate([torques[1:], forces[1:]], axis=1)
        tip_force = self._tip_force_port.Eval(context)
        if np.any(tip_force):
            tip_offset = rotations[-1] @ np.array([0.0, 0.0, -self._length])
            wrench[-1, :3] += _cross(tip_offset, np.asarray(tip_force, dtype=float))
            wrench[-1, 3:] += tip_force
        return wrench

    def _calc_spatial_forces(self, context, output):
        forces = []
        for body, w in zip(self._bodies, self.segment_wrenches(context)):
            force = ExternallyAppliedSpatialForce()
            force.body_index = body
            force.p_BoBq_B = np.zeros(3)
            force.F_Bq_W = SpatialForce(w[:3], w[3:])
            forces.append(force)
        output.set_value(forces)
