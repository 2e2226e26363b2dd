"""Planar kinematics and workspace of the SRM vine robot (Haggerty 2023, Sec. 3.4.3).

The robot grows straight from its base, bends once at the SRM and grows
straight again: a prismatic-revolute-prismatic chain (eq. 3.10). Headings
are cumulative, so the tip orientation is phi = theta_1 + theta_2. Material
limits the two lengths: the body between the SRM and the tip is fed from the
SRM's reel through the inside of the body, so

    L1 in [0, L_max],   L2 in [0, (L_max - L1) / 2].

An obstacle that the body rests on holds a bend of the body (its support
angle) while the SRM moves on past it; with n obstacles the chain has n + 1
straight links (eq. 3.11) and the same constraint applies to the last link
with L1 the whole length up to the SRM.

``orientation_feasibility`` tells, for each workspace point and each tip
orientation on a grid, whether some configuration reaches the point with
that orientation: from it follow the orientation-range heat maps (Fig. 3.5),
``orientation_ranges`` over a ``workspace_grid``.
A constant-curvature vine robot, by contrast, reaches a point with a single
orientation (two near an obstacle): ``constant_curvature_orientations``.
"""

import dataclasses as dc

import numpy as np

from plants.common.validation import require_in_range, require_nonnegative, require_positive


@dc.dataclass(frozen=True)
class JointLimits:
    """Bend limits of the SRM hinge (rad): lower < 0 < upper, within [-pi, pi]."""

    lower: float
    upper: float

    def __post_init__(self):
        require_in_range("joint lower limit", self.lower, -np.pi, 0.0, closed_high=True)
        require_in_range("joint upper limit", self.upper, 0.0, np.pi, closed_high=True)
        if not self.lower < self.upper:
            raise ValueError(
                f"joint limits are inverted: lower {np.rad2deg(self.lower):g} deg must be below "
                f"upper {np.rad2deg(self.upper):g} deg"
            )

    @classmethod
    def from_degrees(cls, lower_deg: float, upper_deg: float) -> "JointLimits":
        return cls(np.deg2rad(lower_deg), np.deg2rad(upper_deg))

    @property
    def span(self) -> float:
        return self.upper - self.lower

    def contains(self, angle) -> np.ndarray:
        angle = np.asarray(angle)
        return (angle >= self.lower - 1e-12) & (angle <= self.upper + 1e-12)


@dc.dataclass(frozen=True)
class ObstacleSupport:
    """An obstacle the body rests on, at ``distance`` (m) along the base heading.

    The body can hold any bend in [support_min, support_max] (rad) at the
    obstacle, made by the SRM while it sat there; the obstacle takes the
    reaction, so the SRM is free to move on.
    """

    distance: float
    support_min: float
    support_max: float

    def __post_init__(self):
        require_positive("obstacle distance", self.distance)
        require_in_range("obstacle support_min", self.support_min, -np.pi, np.pi,
                         closed_high=True)
        require_in_range("obstacle support_max", self.support_max, -np.pi, np.pi,
                         closed_high=True)
        if not self.support_min <= self.support_max:
            raise ValueError(
                f"obstacle support angles are inverted: {self.support_min!r} > {self.support_max!r}"
            )


def check_lengths(l1, l2, total_length):
    """Raises unless L1 in [0, L_max] and L2 in [0, (L_max - L1) / 2] elementwise."""
    total_length = require_positive("total_length", total_length)
    l1 = require_nonnegative("L1", l1)
    l2 = require_nonnegative("L2", l2)
    tol = 1e-12 * total_length
    if np.any(np.asarray(l1) > total_length + tol):
        raise ValueError(f"L1 must be <= total_length {total_length:g}, got {np.max(l1):g}")
    excess = np.asarray(l2) - (total_length - np.asarray(l1)) / 2.0
    if np.any(excess > tol):
        raise ValueError(
            "L2 must be <= (total_length - L1) / 2: half the remaining material lies inside "
            f"the body; exceeded by {np.max(excess):g}"
        )


def chain_tip(lengths, bends, base=(0.0, 0.0), base_heading=0.0):
    """Tip position and orientation of a chain of straight links (eqs. 3.10-3.11).

    Args:
        lengths: link lengths (m), shape (..., n).
        bends: bend before each link (rad), relative to the previous link's
            heading, shape (..., n); the first is relative to ``base_heading``.
        base: position A of the base (m).
        base_heading: heading of the base (rad).

    Returns:
        (x, y, phi): tip position (m) and heading (rad), each of shape (...).
    """
    lengths = np.asarray(require_nonnegative("lengths", lengths))
    bends = np.asarray(bends, dtype=float)
    headings = base_heading + np.cumsum(bends, axis=-1)
    tip = complex(*base) + np.sum(lengths * np.exp(1j * headings), axis=-1)
    return tip.real, tip.imag, headings[..., -1]


def prp_tip(l1, l2, theta2, total_length, theta1=0.0, base=(0.0, 0.0)):
    """Eq. 3.10: tip of the PRP chain, after checking the material constraint.

    Args:
        l1: length from the base to the SRM (m).
        l2: length from the SRM to the tip (m).
        theta2: SRM bend (rad), relative to the first link.
        total_length: L_max (m).
        theta1: heading of the first link (rad).
        base: base position A (m).
    """
    check_lengths(l1, l2, total_length)
    l1, l2, theta2 = np.broadcast_arrays(np.asarray(l1, float), np.asarray(l2, float),
                                         np.asarray(theta2, float))
    lengths = np.stack([l1, l2], axis=-1)
    bends = np.stack([np.full_like(l1, theta1), theta2], axis=-1)
    return chain_tip(lengths, bends, base)


def cascade_last_length_limit(supported_lengths, total_length):
    """Largest last link (m) after links of ``supported_lengths``: (L_max - sum) / 2."""
    supported_lengths = require_nonnegative("supported_lengths", supported_lengths)
    total_length = require_positive("total_length", total_length)
    used = float(np.sum(supported_lengths))
    if used > total_length:
        raise ValueError(
            f"supported_lengths sum to {used:g}, more than total_length {total_length:g}"
        )
    return (total_length - used) / 2.0


def _free_feasible(dx, dy, phi, used, total_length, limits, heading, min_last):
    """Points reachable by one straight link, a bend and a last link (broadcast)."""
    theta2 = phi - heading
    s = np.sin(theta2)
    safe = np.where(np.abs(s) > 1e-9, s, np.nan)
    c_h, s_h = np.cos(heading), np.sin(heading)
    c_p, s_p = np.cos(phi), np.sin(phi)
    first = (dx * s_p - dy * c_p) / safe
    last = (c_h * dy - s_h * dx) / safe
    tol = 1e-12 * total_length
    ok = ((first >= -tol) & (last >= min_last - tol)
          & (used + first + 2.0 * last <= total_length + tol))
    return ok & limits.contains(theta2)


def orientation_feasibility(points, phi_grid, total_length, limits: JointLimits,
                            obstacle: ObstacleSupport | None = None, min_last_length=0.0,
                            support_steps: int = 36, chunk: int = 2048):
    """Which tip orientations reach each point.

    Args:
        points: (N, 2) positions (m), base at the origin heading along +x.
        phi_grid: (K,) tip orientations (rad) to test.
        total_length: L_max (m).
        limits: SRM hinge limits.
        obstacle: optional obstacle support on the base line.
        min_last_length: shortest link beyond the SRM hinge (m): the SRM's
            rigid distal segment keeps the tip at least this far out.
        support_steps: samples of the obstacle's support range.
        chunk: points per vectorised block (memory bound).

    Returns:
        (N, K) boolean array.
    """
    points = np.asarray(points, dtype=float)
    phi = np.asarray(phi_grid, dtype=float)[None, :]
    total_length = require_positive("total_length", total_length)
    min_last = require_nonnegative("min_last_length", min_last_length)
    out = np.zeros((len(points), phi.shape[1]), dtype=bool)
    if obstacle is not None:
        steps = 1 if obstacle.support_min == obstacle.support_max else support_steps
        supports = np.linspace(obstacle.support_min, obstacle.support_max, steps)
    for start in range(0, len(points), chunk):
        block = points[start:start + chunk]
        dx, dy = block[:, :1], block[:, 1:]
        ok = _free_feasible(dx, dy, phi, 0.0, total_length, limits, 0.0, min_last)
        if obstacle is not None and obstacle.distance < total_length:
            for support in supports:
                ok |= _free_feasible(dx - obstacle.distance, dy, phi, obstacle.distance,
                                     total_length, limits, support, min_last)
        out[start:start + chunk] = ok
    return out


def orientation_range(feasible, phi_grid) -> np.ndarray:
    """Measure (rad) of the feasible orientations per point, from a uniform grid."""
    step = float(np.mean(np.diff(phi_grid)))
    return np.asarray(feasible).sum(axis=-1) * step


def sample_configurations(rng: np.random.Generator, count: int, total_length,
                          limits: JointLimits, obstacle: ObstacleSupport | None = None):
    """Random feasible configurations and their tips (Fig. 3.4 workspaces).

    Without an obstacle the chain is (L1, theta2, L2); with one it is the
    supported length to the obstacle, the support bend, the free length to
    the SRM, the SRM bend and L2.

    Returns:
        dict with "lengths" (count, n), "bends" (count, n) and "tip" (count, 3)
        as (x, y, phi).
    """
    total_length = require_positive("total_length", total_length)
    theta2 = rng.uniform(limits.lower, limits.upper, count)
    if obstacle is None:
        l1 = rng.uniform(0.0, total_length, count)
        l2 = rng.uniform(0.0, 1.0, count) * (total_length - l1) / 2.0
        lengths = np.column_stack([l1, l2])
        bends = np.column_stack([np.zeros(count), theta2])
    else:
        free = rng.uniform(0.0, 1.0, count) * max(total_length - obstacle.distance, 0.0)
        l2 = rng.uniform(0.0, 1.0, count) * (total_length - obstacle.distance - free) / 2.0
        support = rng.uniform(obstacle.support_min, obstacle.support_max, count)
        lengths = np.column_stack([np.full(count, obstacle.distance), free, l2])
        bends = np.column_stack([np.zeros(count), support, theta2])
    x, y, phi = chain_tip(lengths, bends)
    return {"lengths": lengths, "bends": bends, "tip": np.column_stack([x, y, phi])}


def constant_curvature_orientations(points, total_length, max_bend,
                                    obstacle_distance: float | None = None) -> np.ndarray:
    """Tip orientations (rad) with which a constant-curvature robot reaches points.

    A body of uniform curvature from a base heading along +x reaches (x, y)
    only with phi = 2 atan2(y, x) (the chord bisects the arc's turn), over an
    arc length R |phi| <= L_max with |phi| <= ``max_bend``. Near an obstacle
    that holds the body straight up to ``obstacle_distance``, a second arc
    from the obstacle gives a second orientation.

    Returns:
        (N, 2) orientations; NaN where that family does not reach the point.
    """
    points = np.asarray(points, dtype=float)
    total_length = require_positive("total_length", total_length)
    max_bend = require_positive("max_bend", max_bend)

    def arc_family(dx, dy, budget):
        phi = 2.0 * np.arctan2(dy, dx)
        chord = np.hypot(dx, dy)
        half = np.abs(phi) / 2.0
        length = np.where(half > 1e-12, chord * half / np.where(half > 1e-12, np.sin(half), 1),
                          chord)
        ok = (np.abs(phi) <= max_bend) & (length <= budget) & (chord > 0)
        return np.where(ok, phi, np.nan)

    free = arc_family(points[:, 0], points[:, 1], total_length)
    if obstacle_distance is None or obstacle_distance >= total_length:
        held = np.full(len(points), np.nan)
    else:
        held = arc_family(points[:, 0] - obstacle_distance, points[:, 1],
                          total_length - obstacle_distance)
    return np.column_stack([free, held])


def workspace_grid(x_range, y_range, step):
    """A regular grid over the plane (m or fractions of L_max, as the ranges are given).

    Args:
        x_range: (low, high) of x, both included when ``step`` divides the span.
        y_range: (low, high) of y.
        step: grid spacing (> 0).

    Returns:
        (xs, ys, points): the axes and the (len(ys) * len(xs), 2) points, x fastest.
    """
    step = require_positive("step", step)
    xs = np.arange(x_range[0], x_range[1] + 1e-12, step)
    ys = np.arange(y_range[0], y_range[1] + 1e-12, step)
    return xs, ys, np.column_stack([g.ravel() for g in np.meshgrid(xs, ys)])


def orientation_ranges(points, phi_grid, total_length, limits: JointLimits,
                       obstacle: ObstacleSupport | None = None, min_last_length=0.0):
    """Measure (rad) of the tip orientations that reach each point (Fig. 3.5).

    ``orientation_feasibility`` on ``phi_grid`` followed by ``orientation_range``;
    the arguments are theirs.

    Returns:
        (N,) ranges (rad).
    """
    feasible = orientation_feasibility(points, phi_grid, total_length, limits, obstacle,
                                       min_last_length=min_last_length)
    return orientation_range(feasible, phi_grid)
