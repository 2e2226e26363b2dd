"""Motion-capture markers along the arm's backbone, sampled at 60 Hz with noise and latency.

Robot 1 carries four tracker sets evenly spaced along the backbone (App. A);
Robot 2 fifteen LEDs, five along each muscle (Sec. 4.2.5). A marker sits at a
point of a segment (segment index and an offset in its frame); the sensor
samples all markers every 1/rate seconds, adds Gaussian noise from its own
seeded generator and delivers the sample ``latency_samples`` periods late.
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem

from plants.common.validation import require_nonnegative, require_positive


@dc.dataclass
class MarkerParams:
    """Where the markers are and how they are sampled.

    Attributes:
        layout: ``backbone`` (markers on the axis at evenly spaced segment
            ends) or ``muscles`` (markers on each muscle line).
        count: markers on the backbone, or per muscle.
        rate_hz: sampling rate.
        noise_mm: standard deviation of the position noise.
        latency_samples: delay of the output in sampling periods.
    """

    layout: str = "backbone"
    count: int = 4
    rate_hz: float = 60.0
    noise_mm: float = 0.5
    latency_samples: int = 0


def marker_points(arm, markers: MarkerParams) -> list[tuple[int, np.ndarray]]:
    """(segment index, offset in the segment frame) of every marker."""
    count = arm.segment_count
    length = arm.segment_length
    if markers.count < 1:
        raise ValueError(f"markers.count must be >= 1, got {markers.count}")
    # Evenly spaced along the body, the last at the tip.
    ends = np.rint(np.linspace(count / markers.count, count, markers.count)).astype(int) - 1
    if markers.layout == "backbone":
        return [(int(k), np.array([0.0, 0.0, -length])) for k in ends]
    if markers.layout == "muscles":
        points = []
        for muscle in arm.muscles:
            radius = arm.body_radius + muscle.diameter_cm * 1e-2 / 2
            for k in ends:
                s = (k + 1) * length
                angle = np.deg2rad(muscle.angle_deg + muscle.helix_deg * s / arm.length)
                points.append((int(k), np.array([radius * np.cos(angle), radius * np.sin(angle),
                                                 -length])))
        return points
    raise ValueError(f"markers.layout must be 'backbone' or 'muscles', got {markers.layout!r}")


class MarkerSensor(LeafSystem):
    """Samples marker positions (m, world) at a fixed rate.

    Input port ``body_poses`` (the plant's). Output port ``markers``: the
    latest delivered sample, flattened (x1, y1, z1, x2, ...).

    The discrete state is the delay line of the last ``latency_samples + 1``
    samples. Its initialization event fills every slot with the true,
    noise-free marker positions at the initial time, so the output is the
    initial pose (not zeros) until the first sample is delivered. It is an
    unrestricted update: the Simulator handles those before the discrete-update
    initialization events, so a controller's initialization reads this pose.
    It draws no noise, so the sample at t = k / rate carries the k-th draw of
    the seeded generator.
    """

    def __init__(self, arm, markers: MarkerParams, segment_body_indices, seed: int = 0):
        super().__init__()
        require_positive("markers.rate_hz", markers.rate_hz)
        require_nonnegative("markers.noise_mm", markers.noise_mm)
        if markers.latency_samples < 0:
            raise ValueError(f"markers.latency_samples must be >= 0, got "
                             f"{markers.latency_samples}")
        self._points = marker_points(arm, markers)
        self._bodies = [int(segment_body_indices[k]) for k, _ in self._points]
        self._noise = markers.noise_mm * 1e-3
        self._rng = np.random.default_rng(seed)
        size = 3 * len(self._points)
        self._delay = markers.latency_samples
        self.period = 1.0 / markers.rate_hz
        self._poses = self.DeclareAbstractInputPort("body_poses",
                                                    AbstractValue.Make([RigidTransform()]))
        self._buffer = self.DeclareDiscreteState(size * (self._delay + 1))
        self._size = size
        self.DeclareInitializationUnrestrictedUpdateEvent(self._fill)
        self.DeclarePeriodicDiscreteUpdateEvent(self.period, 0.0, self._sample)
        self.DeclareVectorOutputPort("markers", size, self._output,
                                     {self.xd_ticket()})

    @property
    def marker_count(self) -> int:
        return len(self._points)

    def true_positions(self, context) -> np.ndarray:
        poses = self._poses.Eval(context)
        return np.concatenate([poses[b].multiply(p) for b, (_, p) in zip(self._bodies,
                                                                        self._points)])

    def _fill(self, context, state):
        state.get_mutable_discrete_state(self._buffer).SetFromVector(
            np.tile(self.true_positions(context), self._delay + 1))

    def _sample(self, context, state):
        sample = self.true_positions(context) + self._noise * self._rng.standard_normal(self._size)
        buffer = context.get_discrete_state(self._buffer).get_value()
        state.set_value(self._buffer, np.concatenate([sample, buffer[: -self._size]])
                        if self._delay else sample)

    def _output(self, context, output):
        buffer = context.get_discrete_state(self._buffer).get_value()
        output.SetFromVector(buffer[self._delay * self._size:])


def tip_tangent_angle_deg(markers: np.ndarray) -> np.ndarray:
    """Angle (deg) of the last marker segment against the hanging axis (-z), per sample.

    ``markers`` (T, 3 M), backbone markers in order, the last at the tip: the
    direction from the second-last to the last marker is the tip's tangent,
    and for a constant-curvature bend its angle is the total bend.
    """
    p = np.asarray(markers, dtype=float).reshape(len(markers), -1, 3)
    if p.shape[1] < 2:
        raise ValueError(f"need at least two markers for a tangent, got {p.shape[1]}")
    tangent = p[:, -1] - p[:, -2]
    cos = -tangent[:, 2] / np.linalg.norm(tangent, axis=1)
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def validate_markers(m: MarkerParams, key: str = "markers") -> None:
    """Raises ValueError naming ``key``'s field when a marker setting is out of its domain."""
    if m.layout not in ("backbone", "muscles"):
        raise ValueError(f"{key}.layout must be 'backbone' or 'muscles', got {m.layout!r}")
    if int(m.count) != m.count or m.count < 1:
        raise ValueError(f"{key}.count must be an integer >= 1, got {m.count!r}")
    require_positive(f"{key}.rate_hz", m.rate_hz)
    require_nonnegative(f"{key}.noise_mm", m.noise_mm)
    if int(m.latency_samples) != m.latency_samples or m.latency_samples < 0:
        raise ValueError(f"{key}.latency_samples must be an integer >= 0, "
                         f"got {m.latency_samples!r}")
