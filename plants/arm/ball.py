"""A magnetic ball for the arm to catch and throw (Sec. 4.3.3, Figs. 4.11-4.12).

The dissertation's ball is a ping pong ball with a small magnet, caught by a
magnet at the arm's tip. Here:

- the ball is a free body in the arm's plant (``AddBall``);
- ``TipMagnet`` captures it when its centre comes within the capture radius
  of the magnet's face, then holds it against the face (its centre one ball
  radius beyond the face, along the tip's axis) with a stiff spring-damper
  between ball and tip (equal and opposite forces), and lets go for good when
  its ``release`` input goes above 0.5. The face is where the tip's collision
  geometry ends along its axis (``plants.arm.station.magnet_face_offset``), so
  a ball can reach the magnet and a held ball rests on the arm instead of
  sinking into it and fighting the magnet;
- ``PendulumString`` hangs the ball from a pivot on a string: a tension-only
  spring-damper that goes slack when the ball is closer than the string's
  length, and is cut once the magnet holds the ball;
- the ball has a collision sphere with a point-contact material (stiffness,
  Hunt-Crossley dissipation, Coulomb friction), so it strikes any body that
  has collision geometry; ``BallContactMonitor`` counts the plant steps on
  which the ball touches another body, from the plant's contact results,
  other than the held ball's seat on the tip.

Forces are explicit (computed from the state at the start of each step), so
the spring stiffness is kept under m / dt^2 of the ball.
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import AddContactMaterial, ProximityProperties, Sphere
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce, SpatialVelocity
from pydrake.multibody.plant import ContactResults, CoulombFriction, ExternallyAppliedSpatialForce
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import BasicVector, LeafSystem

from plants.common.validation import require_nonnegative, require_positive


@dc.dataclass
class BallParams:
    """The ball, the tip magnet and the string (units in the names).

    Attributes:
        mass_g: ping pong ball (2.7 g) and its magnet (chosen: 1 g).
        diameter_cm: a ping pong ball's 4 cm.
        capture_radius_cm: the magnet captures a ball centre this close to its face.
        hold_stiffness_n_per_m, hold_damping_ratio: the captured ball's spring to the tip.
        string_length_cm, string_stiffness_n_per_m, string_damping_ratio: the pendulum.
        contact_stiffness_n_per_m: the ball's point-contact stiffness (chosen: a
            4 cm celluloid shell on the soft arm sinks ~0.1 mm under its weight).
        contact_dissipation_s_per_m: Hunt-Crossley dissipation (chosen: a
            ping pong ball bounces, a shell on fabric little).
        friction: Coulomb coefficient, static and dynamic (chosen).
    """

    mass_g: float = 3.7
    diameter_cm: float = 4.0
    capture_radius_cm: float = 3.0
    hold_stiffness_n_per_m: float = 300.0
    hold_damping_ratio: float = 0.7
    string_length_cm: float = 60.0
    string_stiffness_n_per_m: float = 300.0
    string_damping_ratio: float = 0.3
    contact_stiffness_n_per_m: float = 400.0
    contact_dissipation_s_per_m: float = 5.0
    friction: float = 0.5

    @property
    def mass(self) -> float:
        return self.mass_g * 1e-3

    @property
    def radius(self) -> float:
        return self.diameter_cm * 1e-2 / 2


def validate_ball(p: BallParams, time_step_s: float) -> None:
    for key in ("mass_g", "diameter_cm", "capture_radius_cm", "hold_stiffness_n_per_m",
                "string_length_cm", "string_stiffness_n_per_m", "contact_stiffness_n_per_m"):
        require_positive(key, getattr(p, key))
    for key in ("hold_damping_ratio", "string_damping_ratio", "contact_dissipation_s_per_m",
                "friction"):
        require_nonnegative(key, getattr(p, key))
    limit = 0.5 * p.mass / time_step_s**2
    for key in ("hold_stiffness_n_per_m", "string_stiffness_n_per_m"):
        if getattr(p, key) > limit:
            raise ValueError(f"{key} = {getattr(p, key):g} N/m is too stiff for explicit forces "
                             f"at a {1e3 * time_step_s:g} ms step: keep it under {limit:.0f} N/m")


def ball_contact_properties(params: BallParams) -> ProximityProperties:
    """The ball's point-contact material (stiffness, dissipation, friction)."""
    props = ProximityProperties()
    AddContactMaterial(params.contact_dissipation_s_per_m, params.contact_stiffness_n_per_m,
                       CoulombFriction(params.friction, params.friction), props)
    return props


def AddBall(plant, params: BallParams, name: str = "ball"):
    """Adds the ball as a free body with its collision sphere (before ``plant.Finalize()``).

    Returns:
        The ball's body.
    """
    model = plant.AddModelInstance(name)
    body = plant.AddRigidBody(name, model,
                              SpatialInertia.SolidSphereWithMass(params.mass, params.radius))
    plant.RegisterVisualGeometry(body, RigidTransform(), Sphere(params.radius), name,
                                 np.array([1.0, 0.55, 0.1, 1.0]))
    plant.RegisterCollisionGeometry(body, RigidTransform(), Sphere(params.radius), name,
                                    ball_contact_properties(params))
    return body


def ball_contact_count(results: ContactResults, ball_body_index, ignore=()) -> int:
    """Point contacts in ``results`` between the ball's body and any body not in ``ignore``."""
    count = 0
    for i in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(i)
        pair = (info.bodyA_index(), info.bodyB_index())
        if ball_body_index in pair:
            other = pair[1] if pair[0] == ball_body_index else pair[0]
            count += other not in ignore
    return count


class BallContactMonitor(LeafSystem):
    """Counts the plant steps on which the ball touches the arm or anything else, unheld.

    Sampled at every plant step (a bounce off the arm lasts a few of them,
    less than a control period), so no touch between two reads of the count
    is missed. While the magnet holds the ball, its contact with the tip body
    is the ball's seat on the magnet's face (the hold's spring already stands
    for it) and is not counted; a held ball striking any other body is.

    Input ports: ``contact_results`` (the plant's), ``captured`` (1 while the
    magnet holds the ball). Output port: ``contact_steps`` (steps with at least
    one counted ball contact so far).
    """

    def __init__(self, ball_body_index, tip_body_index, time_step_s: float):
        super().__init__()
        require_positive("time_step_s", time_step_s)
        self._ball = ball_body_index
        self._tip = tip_body_index
        self._results = self.DeclareAbstractInputPort("contact_results",
                                                      AbstractValue.Make(ContactResults()))
        self._captured = self.DeclareVectorInputPort("captured", 1)
        self._steps = self.DeclareDiscreteState(1)
        self.DeclarePeriodicDiscreteUpdateEvent(time_step_s, 0.0, self._update)
        self.DeclareVectorOutputPort("contact_steps", BasicVector(1), self._calc_steps,
                                     {self.xd_ticket()})

    def _update(self, context, state):
        steps = context.get_discrete_state(self._steps).get_value()[0]
        ignore = (self._tip,) if self._captured.Eval(context)[0] > 0.5 else ()
        if ball_contact_count(self._results.Eval(context), self._ball, ignore):
            steps += 1.0
        state.set_value(self._steps, [steps])

    def _calc_steps(self, context, output):
        output.SetFromVector(context.get_discrete_state(self._steps).get_value())


def _damping(ratio, stiffness, mass):
    return 2.0 * ratio * np.sqrt(stiffness * mass)


def _point_velocity(V: SpatialVelocity, offset_W) -> np.ndarray:
    return V.translational() + np.cross(V.rotational(), offset_W)


class TipMagnet(LeafSystem):
    """Captures the ball near the tip, holds it, releases it on command.

    Input ports: ``body_poses``, ``body_spatial_velocities`` (the plant's),
    ``release`` (1: > 0.5 lets go, and the magnet will not catch again).
    Output ports: ``spatial_forces`` (on the ball and the tip body),
    ``captured`` (1 while holding), ``gap`` (distance from the ball centre to
    the magnet's face, m).

    Args:
        face_offset: from the tip body's origin to the centre of the magnet's
            face (m, tip body frame); the tip's axis points along it.
    """

    def __init__(self, params: BallParams, tip_body_index, face_offset, ball_body_index,
                 time_step_s: float):
        super().__init__()
        validate_ball(params, time_step_s)
        self._p = params
        self._tip_index, self._ball_index = tip_body_index, ball_body_index
        self._tip = int(tip_body_index)
        self._ball = int(ball_body_index)
        self._offset = np.asarray(face_offset, dtype=float)
        if not np.linalg.norm(self._offset) > 0:
            raise ValueError(f"face_offset must point from the tip body's origin to the "
                             f"magnet's face, got {face_offset}")
        # Where the held ball's centre sits, in the tip body's frame.
        self._hold = self._offset * (1 + params.radius / np.linalg.norm(self._offset))
        self._k = params.hold_stiffness_n_per_m
        self._c = _damping(params.hold_damping_ratio, self._k, params.mass)
        self._poses = self.DeclareAbstractInputPort("body_poses",
                                                    AbstractValue.Make([RigidTransform()]))
        self._velocities = self.DeclareAbstractInputPort(
            "body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self._release = self.DeclareVectorInputPort("release", 1)
        self._state = self.DeclareDiscreteState(2)  # [captured, released]
        self.DeclarePeriodicDiscreteUpdateEvent(time_step_s, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_forces)
        self.DeclareVectorOutputPort("captured", BasicVector(1), self._calc_captured,
                                     {self.xd_ticket()})
        self.DeclareVectorOutputPort("gap", BasicVector(1), self._calc_gap)

    def _points(self, context):
        """(face point, hold point, hold offset from the tip body's origin, ball centre), world."""
        poses = self._poses.Eval(context)
        X_tip, X_ball = poses[self._tip], poses[self._ball]
        hold_W = X_tip.rotation().multiply(self._hold)
        return (X_tip @ self._offset, X_tip.translation() + hold_W, hold_W,
                X_ball.translation())

    def _update(self, context, state):
        captured, released = context.get_discrete_state(self._state).get_value()
        if captured and self._release.Eval(context)[0] > 0.5:
            captured, released = 0.0, 1.0
        elif not captured and not released:
            tip, _, _, ball = self._points(context)
            if np.linalg.norm(ball - tip) < self._p.capture_radius_cm * 1e-2:
                captured = 1.0
        state.set_value(self._state, [captured, released])

    def captured(self, context) -> bool:
        return bool(context.get_discrete_state(self._state).get_value()[0])

    def _calc_captured(self, context, output):
        output.SetFromVector([context.get_discrete_state(self._state).get_value()[0]])

    def _calc_gap(self, context, output):
        tip, _, _, ball = self._points(context)
        output.SetFromVector([np.linalg.norm(ball - tip)])

    def _calc_forces(self, context, output):
        if not self.captured(context):
            output.set_value([])
            return
        _, hold, hold_W, ball = self._points(context)
        velocities = self._velocities.Eval(context)
        v_hold = _point_velocity(velocities[self._tip], hold_W)
        v_ball = velocities[self._ball].translational()
        force = self._k * (hold - ball) + self._c * (v_hold - v_ball)
        on_ball = ExternallyAppliedSpatialForce()
        on_ball.body_index = self._ball_index
        on_ball.p_BoBq_B = np.zeros(3)
        on_ball.F_Bq_W = SpatialForce(np.zeros(3), force)
        on_tip = ExternallyAppliedSpatialForce()
        on_tip.body_index = self._tip_index
        on_tip.p_BoBq_B = self._hold
        on_tip.F_Bq_W = SpatialForce(np.zeros(3), -force)
        output.set_value([on_ball, on_tip])


class PendulumString(LeafSystem):
    """The ball on a string from a fixed pivot, cut once the magnet holds the ball.

    Input ports: ``body_poses``, ``body_spatial_velocities``, ``cut`` (1: > 0.5
    cuts the string for good). Output port: ``spatial_forces`` (on the ball).
    """

    def __init__(self, params: BallParams, pivot, ball_body_index, time_step_s: float):
        super().__init__()
        validate_ball(params, time_step_s)
        self._pivot = np.asarray(pivot, dtype=float)
        self._length = params.string_length_cm * 1e-2
        self._k = params.string_stiffness_n_per_m
        self._c = _damping(params.string_damping_ratio, self._k, params.mass)
        self._ball_index = ball_body_index
        self._ball = int(ball_body_index)
        self._poses = self.DeclareAbstractInputPort("body_poses",
                                                    AbstractValue.Make([RigidTransform()]))
        self._velocities = self.DeclareAbstractInputPort(
            "body_spatial_velocities", AbstractValue.Make([SpatialVelocity()]))
        self._cut_port = self.DeclareVectorInputPort("cut", 1)
        self._cut = self.DeclareDiscreteState(1)
        self.DeclarePeriodicDiscreteUpdateEvent(time_step_s, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "spatial_forces", lambda: AbstractValue.Make([ExternallyAppliedSpatialForce()]),
            self._calc_forces)

    def _update(self, context, state):
        if self._cut_port.Eval(context)[0] > 0.5:
            state.set_value(self._cut, [1.0])

    def is_cut(self, context) -> bool:
        return bool(context.get_discrete_state(self._cut).get_value()[0])

    def _calc_forces(self, context, output):
        if self.is_cut(context):
            output.set_value([])
            return
        ball = self._poses.Eval(context)[self._ball].translation()
        velocity = self._velocities.Eval(context)[self._ball].translational()
        r = ball - self._pivot
        distance = np.linalg.norm(r)
        stretch = distance - self._length
        if stretch <= 0 or distance == 0:
            output.set_value([])
            return
        direction = r / distance
        tension = self._k * stretch + self._c * float(velocity @ direction)
        force = ExternallyAppliedSpatialForce()
        force.body_index = self._ball_index
        force.p_BoBq_B = np.zeros(3)
        force.F_Bq_W = SpatialForce(np.zeros(3), -max(tension, 0.0) * direction)
        output.set_value([force])
