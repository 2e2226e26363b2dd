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

Valves. Each muscle's pressure follows its valves' steady pressure with a
first-order lag. Two valve models (``ArmParams.valve``):

- ``flow_pair`` (default): an inlet and an exhaust proportional flow valve
  per muscle, as in Sec. 4.2.4 (Clippard DV-2M-12, one input-exhaust pair
  per muscle, exhaust command v = 1 - u, exhaust to vacuum). Each valve's
  orifice opens linearly over the active region [u_low, u_high] of its own
  command. With turbulent orifice flow q = a sqrt(2 dp / rho) through both,
  the muscle settles where inflow equals outflow:

      s_in^2 (P_s - P) = s_out^2 (P - P_v)
      P = (s_in^2 P_s + s_out^2 P_v) / (s_in^2 + s_out^2),

  with s_in = s(u), s_out = s(1 - u), P_s the supply and P_v the exhaust
  (vacuum) gauge pressure. P is sigmoidal in u: it stays at P_v until the
  inlet opens, rises once the inflow beats the vacuum, and reaches P_s when
  the exhaust closes (u >= 1 - u_low). Below atmospheric the fabric muscle
  is flat and pulls nothing.
- ``pressure``: a proportional pressure regulator (App. A: Festo VEAB),
  whose set point is u mapped linearly from [u_low, u_high] onto [0, P_s].

Forces. A muscle runs along the body at a radius, through attachment points
at the top of every segment and at the tip; between two successive points it
pulls both with its tension, equal and opposite. A helical muscle's
attachment angle turns along the body, so its pull also twists the arm.
"""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.framework import BasicVector, LeafSystem

from plants.common.validation import require_in_range, require_positive


def braid_angle(max_contraction):
    """theta_0 (rad) at which the Chou-Hannaford force vanishes at ``max_contraction``."""
    eps = require_in_range("max_contraction", max_contraction, 0.01, 1.0 - 1 / np.sqrt(3))
    return np.arccos(1.0 / (np.sqrt(3.0) * (1.0 - eps)))


def muscle_tension(pressure, contraction, diameter, max_contraction, force_factor=1.0):
    """Tension (N) of a muscle at gauge ``pressure`` (Pa) and ``contraction`` (-).

    Args:
        pressure: muscle gauge pressure (Pa), >= 0.
        contraction: eps = 1 - length / rest length; negative when stretched.
        diameter: muscle diameter D (m).
        max_contraction: free contraction eps_max.
        force_factor: eta, share of the ideal McKibben force.
    """
    pressure = np.asarray(pressure, dtype=float)
    if np.any(pressure < 0) or not np.all(np.isfinite(pressure)):
        raise ValueError(f"pressure must be finite and >= 0, got {pressure!r}")
    diameter = require_positive("diameter", diameter)
    force_factor = require_positive("force_factor", force_factor)
    theta = braid_angle(max_contraction)
    return _tension(pressure, contraction, force_factor * np.pi * diameter**2 / 4.0,
                    3.0 / np.tan(theta) ** 2, 1.0 / np.sin(theta) ** 2)


def _tension(pressure, contraction, area, cot2, csc2):
    """The law above without argument checks: area = eta pi D^2 / 4, 3 cot^2, csc^2."""
    shape = cot2 * (1.0 - contraction) ** 2 - csc2
    return pressure * area * np.maximum(shape, 0.0)


def _cross(a, b):
    """Row-wise cross product over the last axis (faster than np.cross for small arrays)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def pressure_setpoint(duty, duty_range, max_pressure):
    """Regulator set point (Pa) for duty cycles ``duty``: linear over the active region."""
    return max_pressure * valve_opening(duty, duty_range)


def valve_opening(command, duty_range):
    """Share (0-1) of a proportional valve's orifice open at ``command``."""
    low, high = duty_range
    return np.clip((np.asarray(command, dtype=float) - low) / (high - low), 0.0, 1.0)


def flow_pair_pressure(duty, duty_range, supply_pressure, exhaust_pressure):
    """Steady gauge pressure (Pa) behind an inlet valve at ``duty`` and an exhaust at 1 - duty.

    Orifice flow balance (module docstring). Needs duty_range[0] < 0.5, so
    that at least one valve is open for every command.
    """
    inlet = valve_opening(duty, duty_range) ** 2
    outlet = valve_opening(1.0 - np.asarray(duty, dtype=float), duty_range) ** 2
    return (inlet * supply_pressure + outlet * exhaust_pressure) / (inlet + outlet)


def valve_pressure(duty, arm):
    """Steady muscle pressure (Pa) the arm's valves settle to at ``duty``."""
    if arm.valve == "flow_pair":
        return flow_pair_pressure(duty, arm.duty_range, arm.muscle_pressure_max,
                                  arm.exhaust_pressure)
    return pressure_setpoint(duty, arm.duty_range, arm.muscle_pressure_max)


class MuscleActuation(LeafSystem):
    """Valve lag and muscle forces on the arm's segments.

    Input ports:
        duty: valve duty cycles, one per muscle (clipped to the duty range;
            the number of clipped samples is counted).
        body_poses: the plant's body poses.
        tip_force: an external force (N, world frame) on the tip body.
    Output ports:
        spatial_forces: muscle pulls and the tip force, for the plant.
        pressures: muscle pressures (Pa), the discrete state.
        contractions: muscle contractions.

    Args:
        arm: the ArmParams.
        segment_body_indices: body indices of the segments, mount to tip.
    """

    def __init__(self, arm, segment_body_indices):
        super().__init__()
        self._arm = arm
        self._bodies = list(segment_body_indices)
        self._body_ints = [int(b) for b in self._bodies]
        self._n = len(arm.muscles)
        count = arm.segment_count
        self._length = arm.segment_length
        # Attachment points on each segment's frame: at its top (z = 0), and
        # for the last segment also at its bottom (the tip).
        s_top = np.arange(count) * self._length
        radius = arm.body_radius + np.array([m.diameter_cm for m in arm.muscles]) * 1e-2 / 2
        self._radius = radius
        angles = np.array([[np.deg2rad(m.angle_deg + m.helix_deg * s / arm.length)
                            for s in np.append(s_top, arm.length)] for m in arm.muscles])
        self._points = radius[:, None, None] * np.stack([np.cos(angles), np.sin(angles),
                                                         np.zeros_like(angles)], axis=-1)
        self._points[:, -1, 2] = -self._length  # the tip point hangs at the last segment's end
        # Rest length: the path through the points with the arm hanging straight.
        straight = self._points.copy()
        straight[:, :, 2] = -np.append(s_top, arm.length)
        self._rest_length = np.linalg.norm(np.diff(straight, axis=1), axis=-1).sum(axis=1)
        self._diameters = np.array([m.diameter_cm for m in arm.muscles]) * 1e-2
        theta = braid_angle(arm.muscle_max_contraction)
        self._law = (arm.muscle_force_factor * np.pi * self._diameters**2 / 4.0,
                     3.0 / np.tan(theta) ** 2, 1.0 / np.sin(theta) ** 2)
        self._owner = np.minimum(np.arange(count + 1), count - 1)
        self._decay = np.exp(-arm.time_step_ms / arm.valve_time_constant_ms)
        self._duty_port = self.DeclareVectorInputPort("duty", self._n)
        self._poses_port = self.DeclareAbstractInputPort("body_poses",
                                                         AbstractValue.Make([RigidTransform()]))
        self._tip_force_port = self.DeclareVectorInputPort("tip_force", 3)
        self._pressure = self.DeclareDiscreteState(self._n)
        self._clipped = self.DeclareDiscreteState(1)
        self.DeclarePeriodicDiscreteUpdateEvent(arm.time_step_ms * 1e-3, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_spatial_forces)
        self.DeclareStateOutputPort("pressures", self._pressure)
        self.DeclareVectorOutputPort("contractions", BasicVector(self._n),
                                     self._calc_contractions)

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

    def _update(self, context, state):
        duty = self._duty_port.Eval(context)
        if not np.all(np.isfinite(duty)):
            raise ValueError(f"duty must be finite, got {duty!r}")
        low, high = self._arm.duty_range
        clipped = np.count_nonzero((duty < low) | (duty > high))
        target = valve_pressure(np.clip(duty, low, high), self._arm)
        p = context.get_discrete_state(self._pressure).get_value()
        state.set_value(self._pressure, target + (p - target) * self._decay)
        count = context.get_discrete_state(self._clipped).get_value()
        state.set_value(self._clipped, count + clipped)

    def _frames(self, context):
        """Rotations (S, 3, 3) and origins (S, 3) of the segments in the world."""
        poses = self._poses_port.Eval(context)
        matrices = np.array([poses[b].GetAsMatrix34() for b in self._body_ints])
        return matrices[:, :, :3], matrices[:, :, 3]

    def _geometry(self, context):
        rotations, origins = self._frames(context)
        owner = self._owner
        # r_k = R_owner(k) p_k, the attachment point's offset from its segment's origin.
        offsets = np.einsum("kij,mkj->mki", rotations[owner], self._points)
        world = offsets + origins[owner][None]
        pieces = np.diff(world, axis=1)
        lengths = np.sqrt(np.einsum("mki,mki->mk", pieces, pieces))
        contraction = 1.0 - lengths.sum(axis=1) / self._rest_length
        return offsets, rotations, pieces, lengths, contraction

    def _calc_contractions(self, context, output):
        output.SetFromVector(self._geometry(context)[4])

    def segment_wrenches(self, context):
        """(S, 6) wrenches [torque, force] (world frame, about each segment's origin).

        Each muscle piece pulls its two end points toward each other; the
        external tip force acts at the tip.
        """
        offsets, rotations, pieces, lengths, contraction = self._geometry(context)
        pressure = context.get_discrete_state(self._pressure).get_value()
        tension = _tension(np.maximum(pressure, 0.0), contraction, *self._law)
        pulls = tension[:, None, None] * pieces / lengths[..., None]
        net = np.zeros_like(offsets)
        net[:, :-1] += pulls
        net[:, 1:] -= pulls
        torques = _cross(offsets, net).sum(axis=0)
        forces = net.sum(axis=0)
        # Points 0..S-1 belong to segments 0..S-1; the last point (the tip) to S-1.
        wrench = np.concatenate([torques[:-1], forces[:-1]], axis=1)
        wrench[-1] += np.concatenate([torques[-1], forces[-1]])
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
