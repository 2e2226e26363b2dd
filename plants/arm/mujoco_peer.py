"""A MuJoCo arm of the same size as ours, the speed peer of the ``bench`` study.

Same size, not the same physics. The peer has what costs time in our arm:
the same segment count, the same bend hinges per joint (two, about x then y;
a third about the body axis for a twisting arm) with the same stiffness
(EI / segment length, GJ / segment length) and damping (``joint_damping_for``),
the same segment masses and inertias (a solid cylinder hanging from its top,
plus the tip mass), gravity -z, one spatial tendon per muscle through the
same attachment points (top of every segment and the tip), each pulled by a
tendon motor, and the arm's 1 ms step. It differs from ours in:

- MuJoCo's integrator (semi-implicit Euler, damping implicit) instead of
  Drake's SAP with implicit PD joints;
- no collapse moment: the joint springs are linear at any bend;
- the tendons pull with a commanded tension: no valves, pressures or
  McKibben force law;
- the tiny hinge bodies between a joint's hinges are lumped into the
  segment (the total mass is unchanged);
- no markers and no Python systems.

So its real-time factor says how fast a chain of this size can be stepped,
not what our arm's physics should cost. MuJoCo is an optional dependency
(the ``bench`` extra); it is imported only when a peer is built.
"""

import dataclasses as dc
import time

import numpy as np

from plants.arm.muscles import muscle_tension
from plants.arm.params import ArmParams, validate_arm
from plants.arm.plant import collapse_moment, joint_damping_for
from plants.common.validation import require_in_range, require_positive

_AXES = {"x": "1 0 0", "y": "0 1 0", "z": "0 0 1"}
_HINGE_MASS_SHARE = 1e-4  # the hinge bodies of plants.arm.plant, as a share of a segment


@dc.dataclass
class PeerRun:
    """A timed step response of the MuJoCo peer.

    Attributes:
        cpu_seconds: process CPU time of the stepping (model building excluded).
        wall_seconds: wall time of the same.
        simulated_seconds: simulated time.
        positions: joint angles at the end (rad), MuJoCo's qpos.
        tip: tip position at the end (m, world frame).
    """

    cpu_seconds: float
    wall_seconds: float
    simulated_seconds: float
    positions: np.ndarray
    tip: np.ndarray

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per CPU second."""
        return self.simulated_seconds / self.cpu_seconds


def _mujoco():
    try:
        import mujoco
    except ImportError as err:
        raise ImportError("the MuJoCo peer needs the mujoco package: pip install "
                          "'soft-robot-studies[bench]' (or pip install mujoco)") from err
    return mujoco


def _hinges(arm: ArmParams) -> list[str]:
    return ["x", "y", "z"] if arm.twist else ["x", "y"]


def _lumped_inertia(arm: ArmParams, last: bool) -> tuple[float, float, np.ndarray]:
    """(mass kg, COM height z m, inertia (3,) about the COM) of one segment with its hinges.

    All parts lie on the segment's axis, so the inertia stays diagonal.
    """
    m, length, radius = arm.segment_mass, arm.segment_length, arm.body_radius
    hinge = _HINGE_MASS_SHARE * m
    # (mass, z of its COM, diagonal inertia about its own COM)
    parts = [(m, -length / 2, np.array([m * (3 * radius**2 + length**2) / 12] * 2
                                       + [m * radius**2 / 2]))]
    parts += [(hinge, 0.0, np.full(3, 0.4 * hinge * (radius / 4) ** 2))] * (len(_hinges(arm)) - 1)
    if last and arm.tip_mass_g > 0:
        parts.append((arm.tip_mass_g * 1e-3, -length, np.zeros(3)))
    mass = sum(p[0] for p in parts)
    z = sum(p[0] * p[1] for p in parts) / mass
    inertia = sum(p[2] + p[0] * (p[1] - z) ** 2 * np.array([1.0, 1.0, 0.0]) for p in parts)
    return mass, z, inertia


def _attachments(arm: ArmParams) -> np.ndarray:
    """(muscles, segments + 1, 3) attachment points, each in its segment's frame.

    Point k < N is at the top of segment k; the last point is the tip, on the
    last segment's bottom (as in ``plants.arm.muscles``).
    """
    count, length = arm.segment_count, arm.segment_length
    s = np.append(np.arange(count) * length, arm.length)
    radius = arm.body_radius + np.array([m.diameter_cm for m in arm.muscles]) * 1e-2 / 2
    angles = np.deg2rad([[m.angle_deg + m.helix_deg * x / arm.length for x in s]
                         for m in arm.muscles])
    points = radius[:, None, None] * np.stack([np.cos(angles), np.sin(angles),
                                               np.zeros_like(angles)], axis=-1)
    points[:, -1, 2] = -length
    return points


def _f(values) -> str:
    return " ".join(f"{v:.12g}" for v in np.atleast_1d(values))


def mujoco_xml(arm: ArmParams) -> str:
    """The MJCF text of the peer of ``arm`` (see the module docstring for what differs).

    Bodies ``segment_i`` hang from the world origin; hinges ``joint_i_x``,
    ``joint_i_y`` (and ``joint_i_z`` for a twisting arm); tendons and their
    motors ``muscle_j``, whose control is the tension (N, 0 to the muscle's
    largest tension); site ``tip`` at the tip.
    """
    validate_arm(arm)
    length = arm.segment_length
    damping = joint_damping_for(arm)
    stiffness = {"x": arm.bending_stiffness / length, "y": arm.bending_stiffness / length,
                 "z": arm.torsional_stiffness / length}
    points = _attachments(arm)
    lines = [f'<mujoco model="{arm.name}_peer">',
             '  <compiler angle="radian" autolimits="true"/>',
             f'  <option timestep="{arm.time_step_ms * 1e-3:.12g}" gravity="0 0 -9.81" '
             'integrator="implicitfast"/>',
             "  <worldbody>"]
    for i in range(arm.segment_count):
        last = i == arm.segment_count - 1
        mass, z, inertia = _lumped_inertia(arm, last)
        pad = "  " * (i + 2)
        pos = "0 0 0" if i == 0 else f"0 0 {-length:.12g}"
        lines.append(f'{pad}<body name="segment_{i}" pos="{pos}">')
        for axis in _hinges(arm):
            lines.append(f'{pad}  <joint name="joint_{i}_{axis}" type="hinge" axis="{_AXES[axis]}" '
                         f'stiffness="{stiffness[axis]:.12g}" damping="{damping:.12g}"/>')
        lines.append(f'{pad}  <inertial pos="0 0 {z:.12g}" mass="{mass:.12g}" '
                     f'diaginertia="{_f(inertia)}"/>')
        lines.append(f'{pad}  <geom type="cylinder" fromto="0 0 0 0 0 {-length:.12g}" '
                     f'size="{arm.body_radius:.12g}" contype="0" conaffinity="0"/>')
        for j in range(len(arm.muscles)):
            lines.append(f'{pad}  <site name="m{j}_{i}" pos="{_f(points[j, i])}"/>')
        if last:
            for j in range(len(arm.muscles)):
                lines.append(f'{pad}  <site name="m{j}_tip" pos="{_f(points[j, -1])}"/>')
            lines.append(f'{pad}  <site name="tip" pos="0 0 {-length:.12g}"/>')
    for i in reversed(range(arm.segment_count)):
        lines.append("  " * (i + 2) + "</body>")
    lines += ["  </worldbody>", "  <tendon>"]
    for j in range(len(arm.muscles)):
        sites = [f"m{j}_{i}" for i in range(arm.segment_count)] + [f"m{j}_tip"]
        lines.append(f'    <spatial name="muscle_{j}">')
        lines += [f'      <site site="{s}"/>' for s in sites]
        lines.append("    </spatial>")
    lines += ["  </tendon>", "  <actuator>"]
    for j, muscle in enumerate(arm.muscles):
        largest = muscle_tension(arm.muscle_pressure_max, 0.0, muscle.diameter_cm * 1e-2,
                                 arm.muscle_max_contraction, arm.muscle_force_factor)
        # gear -1: a positive control is a tension, which shortens the tendon.
        lines.append(f'    <motor name="muscle_{j}" tendon="muscle_{j}" gear="-1" '
                     f'ctrlrange="0 {float(largest):.12g}"/>')
    lines += ["  </actuator>", "</mujoco>"]
    return "\n".join(lines) + "\n"


def mujoco_model(arm: ArmParams):
    """The compiled ``mujoco.MjModel`` of ``mujoco_xml(arm)``."""
    return _mujoco().MjModel.from_xml_string(mujoco_xml(arm))


def step_response(arm: ArmParams, duration_s: float, moment_fraction: float = 0.5,
                  model=None) -> PeerRun:
    """Steps the peer from hanging straight with muscle 0 pulling a constant tension.

    The tension bends each joint by ``moment_fraction`` of the body's collapse
    moment at rest (tension times the muscle's radius). Only the stepping is
    timed, in one call into MuJoCo.

    Args:
        arm: the arm's parameters.
        duration_s: simulated time (s).
        moment_fraction: the bend moment as a share of the collapse moment, in [0, 1].
        model: an ``MjModel`` from ``mujoco_model(arm)`` to reuse (built if None).
    """
    require_positive("duration_s", duration_s)
    require_in_range("moment_fraction", moment_fraction, 0.0, 1.0, closed_high=True)
    mujoco = _mujoco()
    model = mujoco_model(arm) if model is None else model
    data = mujoco.MjData(model)
    radius = arm.body_radius + arm.muscles[0].diameter_cm * 1e-2 / 2
    data.ctrl[0] = moment_fraction * collapse_moment(arm) / radius
    steps = int(round(duration_s / model.opt.timestep))
    cpu, wall = time.process_time(), time.perf_counter()
    mujoco.mj_step(model, data, nstep=steps)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    return PeerRun(cpu, wall, steps * model.opt.timestep, data.qpos.copy(),
                   data.site("tip").xpos.copy())
