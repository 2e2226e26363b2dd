"""Tip references for the arm tasks, placed on the arm's reachable surface (the design's bowl).

Each returns a (T, 3) reference at ``rate_hz`` (m, world) and, where the
task scores only part of it, a mask of the scored samples.
"""

import dataclasses as dc

import numpy as np

from controllers.koopman.hdmdc import solve_least_squares
from controllers.koopman_lqr import Bowl, poly_features
from plants.arm.sensors import tip_tangent_angle_deg
from plants.arm.simulation import ArmSimulation


def circle(bowl, radius: float, frequency_hz: float, rate_hz: float, hold_s: float = 2.0,
           min_s: float = 5.0):
    """A circle about the arm's axis at the bowl's height for ``radius``.

    The reference holds the start point for ``hold_s``, then circles for one
    revolution or ``min_s``, whichever is longer.

    Returns:
        (reference (T, 3), mask (T,) of the circling samples).
    """
    dt = 1.0 / rate_hz
    length = max(1.0 / frequency_hz, min_s)
    t = np.arange(int(round((hold_s + length) * rate_hz))) * dt
    phase = 2 * np.pi * frequency_hz * np.clip(t - hold_s, 0.0, None)
    ref = np.stack([radius * np.cos(phase), radius * np.sin(phase),
                    np.full_like(t, bowl(radius))], axis=1)
    return ref, t >= hold_s


def pointing(bowl, seed: int, targets: int, hold_s: float, rate_hz: float,
             radii_m=(0.05, 0.2)):
    """Random static targets on the bowl, each held for ``hold_s``.

    Returns:
        (reference (T, 3), mask (T,) of each target's last second).
    """
    rng = np.random.default_rng(seed)
    r = rng.uniform(*radii_m, targets)
    angle = rng.uniform(0, 2 * np.pi, targets)
    points = np.stack([r * np.cos(angle), r * np.sin(angle), bowl(r)], 1)
    per = int(round(hold_s * rate_hz))
    return np.repeat(points, per, axis=0), np.tile(np.arange(per) >= per - int(rate_hz),
                                                   targets)


def moving_path(bowl, seed: int, seconds: float, peak_speed_mps: float, rate_hz: float,
                half_width_m: float = 0.18):
    """A smooth random path on the bowl (a moved pole) with the given peak speed (m/s).

    Two sums of three sines in x and y, scaled to ``half_width_m`` and then
    slowed or sped in time until their peak speed is ``peak_speed_mps``.
    """
    rng = np.random.default_rng(seed)
    dt = 1.0 / rate_hz
    t = np.arange(int(round(seconds * rate_hz))) * dt
    freqs = rng.uniform(0.15, 0.5, size=(2, 3))
    phases = rng.uniform(0, 2 * np.pi, size=(2, 3))
    amps = rng.uniform(0.5, 1.0, size=(2, 3))

    def path(scale):
        xy = (amps[..., None] * np.sin(2 * np.pi * scale * freqs[..., None] * t
                                       + phases[..., None])).sum(axis=1).T
        return half_width_m * xy / np.abs(xy).max()

    xy = path(1.0)
    speed = np.linalg.norm(np.diff(xy, axis=0), axis=1).max() / dt
    xy = path(peak_speed_mps / speed)
    return np.column_stack([xy, bowl(np.hypot(xy[:, 0], xy[:, 1]))])


def settled_reach(records) -> float:
    """The farthest settled tip from the arm's axis over training records (m).

    Args:
        records: ``plants.arm.data`` records, each with ``tip`` (T, 3) and the
            ``settled`` (T,) mask of samples at rest.
    """
    settled = [r["tip"][r["settled"]] for r in records]
    if not settled:
        raise ValueError("records must hold at least one training record, got none")
    tips = np.concatenate(settled)
    return float(np.hypot(tips[:, 0], tips[:, 1]).max())


def workspace_tour(records, targets: int, hold_s: float, ramp_s: float, rate_hz: float,
                   beyond=None):
    """Held targets across the arm's whole workspace, from low to high deflection (Movie S1).

    The targets are settled tip positions of the training records (poses the
    arm reached), picked at evenly spaced tip angles from the least to the
    most bent settled pose, then any ``beyond`` poses more bent than that;
    the reference moves between them along straight lines for ``ramp_s`` and
    holds each for ``hold_s``.

    Args:
        records: ``plants.arm.data`` records with ``tip``, ``markers`` and ``settled``.
        targets: how many targets from the records (>= 2).
        hold_s, ramp_s: the hold at each target and the move between two (s).
        rate_hz: the reference's rate.
        beyond: optional (tips (K, 3), tip angles (K,)) of further poses (``static_poses``);
            those no more bent than the most bent settled pose are left out.

    Returns:
        (reference (T, 3), mask (T,) of each hold's last second, the targets'
        training tip angles (deg)).
    """
    if targets < 2:
        raise ValueError(f"targets must be at least 2, got {targets}")
    if hold_s < 1.0:
        raise ValueError(f"hold_s must be at least 1 s (the scored last second), got {hold_s}")
    records = [r for r in records if np.any(r["settled"])]
    if not records:
        raise ValueError("records must hold settled samples, got none")
    tips = np.concatenate([r["tip"][r["settled"]] for r in records])
    angles = np.concatenate([tip_tangent_angle_deg(r["markers"][r["settled"]])
                             for r in records])
    levels = np.linspace(angles.min(), angles.max(), targets)
    picks = [int(np.argmin(np.abs(angles - level))) for level in levels]
    if beyond is not None:
        extra_tips, extra_angles = (np.asarray(v, dtype=float) for v in beyond)
        keep = np.argsort(extra_angles)
        keep = keep[extra_angles[keep] > angles.max()]
        picks += list(len(tips) + np.arange(len(keep)))
        tips = np.concatenate([tips, extra_tips[keep].reshape(-1, 3)])
        angles = np.concatenate([angles, extra_angles[keep]])
    per, move = int(round(hold_s * rate_hz)), int(round(ramp_s * rate_hz))
    pieces, masks = [], []
    previous = tips[picks[0]]
    for i, k in enumerate(picks):
        if i and move:
            s = (np.arange(1, move + 1) / move)[:, None]
            pieces.append(previous + s * (tips[k] - previous))
            masks.append(np.zeros(move, bool))
        pieces.append(np.repeat(tips[k][None], per, axis=0))
        masks.append(np.arange(per) >= per - int(rate_hz))
        previous = tips[k]
    return np.concatenate(pieces), np.concatenate(masks), angles[picks]


def _settled(records, key):
    parts = [r[key][r["settled"]] for r in records if np.any(r["settled"])]
    if not parts:
        raise ValueError("records must hold settled samples, got none")
    return np.concatenate(parts)


@dc.dataclass
class TipMarkerMap:
    """Where the controller's tip marker sits when the arm's tip is at a given point.

    Robot 2's LEDs run along its muscles (Sec. 4.2.5), so the last marker
    the controller regulates sits a muscle's offset (about 16 mm) from the
    tip on the axis. Asked for a tip point as it is, the loop would put the
    marker there and leave the tip that offset away. This map, a polynomial
    in the tip's (x, y, z) fitted by least squares to the settled training
    samples, turns a tip reference into the marker's.

    Attributes:
        coefficients: (terms, 3) of the monomials of the tip position.
        degree: the polynomial's degree.
        residual_m: RMS distance of the fit from the settled markers (m).
        offset_m: RMS distance of the settled markers from the tip (m).
    """

    coefficients: np.ndarray
    degree: int
    residual_m: float
    offset_m: float

    @classmethod
    def fit(cls, records, degree: int = 2) -> "TipMarkerMap":
        """From ``plants.arm.data`` records (``tip``, ``markers`` with the tip marker last,
        ``settled``)."""
        if int(degree) != degree or not 1 <= degree <= 4:
            raise ValueError(f"degree must be an integer in [1, 4], got {degree!r}")
        tips, marker = _settled(records, "tip"), _settled(records, "markers")[:, -3:]
        features = poly_features(tips, int(degree))
        if len(features) < 2 * features.shape[1]:
            raise ValueError(f"{len(features)} settled samples are too few for a degree-"
                             f"{degree} tip map ({features.shape[1]} terms)")
        coefficients = solve_least_squares(features, marker)[0]
        residual = np.linalg.norm(features @ coefficients - marker, axis=1)
        offset = np.linalg.norm(marker - tips, axis=1)
        return cls(coefficients, int(degree), float(np.sqrt(np.mean(residual**2))),
                   float(np.sqrt(np.mean(offset**2))))

    def __call__(self, tip) -> np.ndarray:
        """The marker reference for tip points (3,) or (T, 3) (m)."""
        tip = np.asarray(tip, dtype=float)
        out = poly_features(np.atleast_2d(tip), self.degree) @ self.coefficients
        return out[0] if tip.ndim == 1 else out


def tip_bowl(records, length: float) -> Bowl:
    """The tip's reachable surface fitted to the settled true tips of ``records`` (m)."""
    return Bowl.fit(_settled(records, "tip"), length)


def static_poses(arm, markers, duties, settle_s: float, rate_hz: float, seed: int = 0):
    """The arm's rest under each held command: the tip and its tip angle.

    Args:
        arm, markers: the plant and its sensor.
        duties: (K, muscles) commands, each held from the straight pose.
        settle_s: how long each is held (s); the last 0.5 s are averaged.
        rate_hz: the sampling rate.

    Returns:
        (tips (K, 3) m, tip angles (K,) deg from the last two markers, markers (K, n) m).
    """
    duties = np.atleast_2d(np.asarray(duties, dtype=float))
    if duties.shape[1] != len(arm.muscles):
        raise ValueError(f"duties must have {len(arm.muscles)} columns (one per muscle), got "
                         f"{duties.shape[1]}")
    if settle_s < 1.0:
        raise ValueError(f"settle_s must be at least 1 s, got {settle_s}")
    samples, tail = int(round(settle_s * rate_hz)), int(round(0.5 * rate_hz))
    tips, angles, rests = [], [], []
    for duty in duties:
        run = ArmSimulation(arm, markers, seed).run(np.tile(duty, (samples, 1)), rate_hz)
        tips.append(run["tip"][-tail:].mean(axis=0))
        rests.append(run["markers"][-tail:].mean(axis=0))
        angles.append(float(tip_tangent_angle_deg(rests[-1][None])[0]))
    return np.array(tips), np.array(angles), np.array(rests)
