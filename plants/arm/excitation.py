"""Training inputs for the soft arms (Sec. 4.2.5, 4.3.5): held random steps, Gaussian sums.

Steps: each muscle's duty cycle jumps to a random level that is held long
enough for the transients to die out (the dissertation: about 50 steps in
5 minutes). The last ``settle_s`` of every hold is marked settled; those
samples train the static Koopman operator.

Co-contraction: with independent random inputs a settled pose does not fix
how hard the antagonists co-contract, which biases a static map when the
force law has thresholds. ``complementary`` sets each antagonist to the
mirror of its partner within the duty range; ``floor`` keeps one muscle of
each pair at the floor.

Sector steps: each step draws a bending direction uniformly around the
axis and a magnitude uniformly in [0, 1] ("steps of randomly distributed
magnitude" read on the bend rather than on each muscle). The two muscles
either side of the direction pull in the shares whose sum of pulls points
along it, the larger at ``magnitude`` of the range above a co-contraction
floor that every muscle shares, drawn uniformly in what the magnitude leaves
of the range. Every point of the duty range is some direction, magnitude and
floor; uniform duty cycles draw the same floor given the magnitude, but the
magnitude (the spread of the duty cycles) with density 6 m (1 - m) on three
muscles, so one muscle high with the others low, the arm's most bent poses,
is rare: a corner of the input cube.

Gaussian sum: 150 Gaussians of random centre, width and sign superimposed
per muscle and scaled into the duty range, a smooth signal that explores the
configuration space without overshoot (Sec. 4.2.5).

Holds: ``fixed`` holds every step for ``hold_s``; ``settle`` (Sec. 4.3.5 as
the brief reads it) holds each step until the simulated tip has moved slower
than ``settle_speed_mps`` for ``settle_s``, at most ``hold_s``, and draws new
steps until the episode has run ``steps`` x ``hold_s`` (the same minutes).

``StepTraining`` holds the settings of the held steps (a YAML ``training:``
block) and ``validate_step_training`` checks them.
"""

import dataclasses as dc

import numpy as np

from plants.common.validation import require_positive

CO_CONTRACTION = ("independent", "complementary", "floor")
LEVELS = ("duty", "pressure", "sector")
HOLDS = ("fixed", "settle")


@dc.dataclass
class StepTraining:
    """Held random steps (Sec. 4.3.5); one episode lasts ``steps`` x ``hold_s``.

    Attributes:
        steps: steps per episode (with ``hold: settle``, the episode's length
            in caps: more, shorter steps fit).
        hold_s: how long each step is held (``settle``: at most).
        settle_s: the last part of each hold that counts as settled
            (``settle``: how long the tip must stay slow).
        co_contraction: ``independent``, ``complementary`` or ``floor``.
        levels: ``duty`` (uniform duty cycles, the dissertation),
            ``pressure`` (uniform steady pressures) or ``sector`` (a uniform
            bending direction and magnitude, module docstring).
        hold: ``fixed`` or ``settle`` (module docstring).
        settle_speed_mps: the tip speed (m/s) below which ``settle`` calls
            the arm at rest.
    """

    steps: int = 50
    hold_s: float = 6.0
    settle_s: float = 1.0
    co_contraction: str = "complementary"
    levels: str = "duty"
    hold: str = "fixed"
    settle_speed_mps: float = 0.01

    def options(self, rate_hz: float) -> dict:
        """Keyword arguments of ``plants.arm.training.step_episode``."""
        options = dict(steps=self.steps, hold_s=self.hold_s, rate_hz=rate_hz,
                       settle_s=self.settle_s, co_contraction=self.co_contraction)
        # Defaults stay out, so cached episodes keep their keys.
        if self.levels != "duty":
            options["levels"] = self.levels
        if self.hold != "fixed":
            options.update(hold=self.hold, settle_speed_mps=self.settle_speed_mps)
        return options


def validate_step_training(t: StepTraining, key: str = "training") -> None:
    """Raises ValueError naming ``key``'s field when a setting is out of its domain."""
    if int(t.steps) != t.steps or t.steps < 1:
        raise ValueError(f"{key}.steps must be an integer >= 1, got {t.steps}")
    require_positive(f"{key}.hold_s", t.hold_s)
    if not 0 <= t.settle_s < t.hold_s:
        raise ValueError(f"{key}.settle_s must lie in [0, hold_s), got {t.settle_s}")
    if t.co_contraction not in CO_CONTRACTION:
        raise ValueError(f"{key}.co_contraction must be one of {CO_CONTRACTION}, "
                         f"got {t.co_contraction!r}")
    if t.levels not in LEVELS:
        raise ValueError(f"{key}.levels must be one of {LEVELS}, got {t.levels!r}")
    if t.hold not in HOLDS:
        raise ValueError(f"{key}.hold must be one of {HOLDS}, got {t.hold!r}")
    require_positive(f"{key}.settle_speed_mps", t.settle_speed_mps)
    if t.hold == "settle" and not t.settle_s > 0:
        raise ValueError(f"{key}.settle_s must be > 0 with hold: settle (how long the tip "
                         f"must stay slow), got {t.settle_s}")


def _pairs_ok(pairs, muscles: int):
    for pair in pairs:
        if len(pair) != 2 or not all(0 <= m < muscles for m in pair) or pair[0] == pair[1]:
            raise ValueError(f"antagonist pair {pair!r} must name two different muscles "
                             f"among {muscles}")


def sector_shares(rng: np.random.Generator, angles_deg, steps: int) -> np.ndarray:
    """Shares in [0, 1] of ``steps`` random bends, (steps, muscles) (module docstring).

    Args:
        angles_deg: each muscle's angle around the body (deg); the gap between
            neighbouring muscles must be under 180 deg, or some directions
            cannot be pulled towards.
    """
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    angles = np.mod(np.radians(np.asarray(angles_deg, dtype=float)), 2 * np.pi)
    order = np.argsort(angles)
    ring = angles[order]
    gaps = np.diff(np.concatenate([ring, ring[:1] + 2 * np.pi]))
    if len(ring) < 3 or not np.all((gaps > 0) & (gaps < np.pi)):
        raise ValueError(f"angles_deg must place muscles less than 180 deg apart all around "
                         f"the body (at least three, no two at one angle), got {list(angles_deg)}")
    direction = rng.uniform(0.0, 2 * np.pi, steps)
    magnitude = rng.uniform(0.0, 1.0, steps)
    # The muscle at or before each direction in the ring, and the one after it.
    before = (np.searchsorted(ring, direction, side="right") - 1) % len(ring)
    after = (before + 1) % len(ring)
    offset = np.mod(direction - ring[before], 2 * np.pi)
    gap = gaps[before]
    # Sine rule: a e(before) + b e(after) points along the direction.
    a, b = np.sin(gap - offset), np.sin(offset)
    scale = magnitude / np.maximum(a, b)
    shares = np.repeat(rng.uniform(0.0, 1.0 - magnitude)[:, None], len(ring), axis=1)
    rows = np.arange(steps)
    shares[rows, order[before]] += a * scale
    shares[rows, order[after]] += b * scale
    return shares


def step_levels(rng: np.random.Generator, muscles: int, steps: int, duty_range,
                co_contraction: str = "independent", pairs=(), level_map=None,
                sector_angles_deg=None) -> np.ndarray:
    """The duty cycles of ``steps`` random steps, (steps, muscles).

    Args:
        level_map: optional function from a uniform share s in [0, 1] to a
            duty cycle; None draws duty cycles uniformly over the range (the
            dissertation). With valves whose pressure is sigmoidal in the
            duty cycle, uniform duty cycles mostly land on the flat ends;
            mapping uniform pressures back to duty cycles spreads the steps
            over the workspace instead.
        sector_angles_deg: the muscles' angles around the body (deg) to draw
            sector steps (``sector_shares``, then ``level_map`` or linear
            into the range); None: each muscle on its own. Sector steps set
            every muscle, so they take no antagonist co-contraction rule.
    """
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    if co_contraction not in CO_CONTRACTION:
        raise ValueError(f"co_contraction must be one of {CO_CONTRACTION}, got {co_contraction!r}")
    _pairs_ok(pairs, muscles)
    low, high = duty_range
    if sector_angles_deg is None:
        levels = rng.uniform(low, high, size=(steps, muscles))
    else:
        if len(sector_angles_deg) != muscles:
            raise ValueError(f"sector_angles_deg must give one angle per muscle ({muscles}), "
                             f"got {list(sector_angles_deg)}")
        if pairs and co_contraction != "independent":
            raise ValueError(f"sector steps set every muscle from the bend; co_contraction must "
                             f"be 'independent' with antagonist pairs, got {co_contraction!r}")
        shares = sector_shares(rng, sector_angles_deg, steps)
        levels = low + (high - low) * shares
    if level_map is not None:
        levels = np.asarray(level_map((levels - low) / (high - low)), dtype=float)
    for a, b in pairs:
        if co_contraction == "complementary":
            levels[:, b] = low + high - levels[:, a]
        elif co_contraction == "floor":
            floor_a = rng.random(steps) < 0.5
            levels[floor_a, a] = low
            levels[~floor_a, b] = low
    return levels


def step_inputs(rng: np.random.Generator, muscles: int, steps: int, hold_s: float,
                rate_hz: float, duty_range, settle_s: float = 1.0,
                co_contraction: str = "independent", pairs=(), level_map=None,
                sector_angles_deg=None):
    """Held random steps at ``rate_hz``, each held ``hold_s`` (``step_levels`` draws them).

    Returns:
        (inputs (T, muscles), settled (T,) bool, step index (T,) int).
    """
    require_positive("hold_s", hold_s)
    require_positive("rate_hz", rate_hz)
    if not 0 <= settle_s < hold_s:
        raise ValueError(f"settle_s must lie in [0, hold_s), got {settle_s}")
    levels = step_levels(rng, muscles, steps, duty_range, co_contraction, pairs, level_map,
                         sector_angles_deg)
    per_step = int(round(hold_s * rate_hz))
    settled_from = per_step - int(round(settle_s * rate_hz))
    inputs = np.repeat(levels, per_step, axis=0)
    within = np.tile(np.arange(per_step), steps)
    return inputs, within >= settled_from, np.repeat(np.arange(steps), per_step)


def gaussian_inputs(rng: np.random.Generator, muscles: int, duration_s: float, rate_hz: float,
                    duty_range, gaussians: int = 150):
    """A smooth random signal per muscle: ``gaussians`` superimposed, scaled into the range."""
    require_positive("duration_s", duration_s)
    if gaussians < 1:
        raise ValueError(f"gaussians must be >= 1, got {gaussians}")
    t = np.arange(int(round(duration_s * rate_hz))) / rate_hz
    low, high = duty_range
    out = np.empty((t.size, muscles))
    for m in range(muscles):
        centres = rng.uniform(0.0, duration_s, gaussians)
        widths = rng.uniform(0.01, 0.05, gaussians) * duration_s
        signs = rng.normal(size=gaussians)
        signal = (signs[None] * np.exp(-0.5 * ((t[:, None] - centres[None]) / widths[None]) ** 2)
                  ).sum(axis=1)
        span = np.ptp(signal) or 1.0
        out[:, m] = low + (high - low) * (signal - signal.min()) / span
    return out


def circle_inputs(muscles: int, frequencies_hz, cycles: float, amplitude: float, rate_hz: float,
                  duty_range, pairs=(), lead_s: float = 3.0):
    """Sinusoidal inputs that swing the tip around a circle (App. A, Fig. A.2).

    A held step at the circle's starting point (``lead_s``), then ``cycles``
    revolutions at each frequency in turn. With antagonist pairs, the first
    pair is driven by cos and the second by sin, each antagonist the mirror
    of its partner; without pairs, the muscles are driven in equally spaced
    phases.

    Args:
        amplitude: half the swing of each duty cycle, as a share (0-1] of
            half the duty range, about its middle.

    Returns:
        (inputs (T, muscles), segment (T,) int: -1 for the lead step, else
        the index of the frequency).
    """
    require_positive("rate_hz", rate_hz)
    require_positive("cycles", cycles)
    if not 0.0 < amplitude <= 1.0:
        raise ValueError(f"amplitude must lie in (0, 1], got {amplitude!r}")
    freqs = [require_positive("frequencies_hz", f) for f in frequencies_hz]
    if not freqs:
        raise ValueError("frequencies_hz must list at least one frequency")
    _pairs_ok(pairs, muscles)
    low, high = duty_range
    mid, half = (low + high) / 2, amplitude * (high - low) / 2

    def duty(phase):
        u = np.full((len(phase), muscles), mid)
        if len(pairs) >= 2:
            for (a, b), wave in zip(pairs[:2], (np.cos(phase), np.sin(phase))):
                u[:, a], u[:, b] = mid + half * wave, mid - half * wave
        else:
            for m in range(muscles):
                u[:, m] = mid + half * np.cos(phase - 2 * np.pi * m / muscles)
        return u

    lead = int(round(lead_s * rate_hz))
    parts, labels = [duty(np.zeros(lead))], [np.full(lead, -1)]
    for i, f in enumerate(freqs):
        count = int(round(cycles / f * rate_hz))
        parts.append(duty(2 * np.pi * f * np.arange(count) / rate_hz))
        labels.append(np.full(count, i))
    return np.concatenate(parts), np.concatenate(labels)
