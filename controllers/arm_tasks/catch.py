"""Catching a swinging ball: predict the pendulum, pick an intercept point the tip can reach.

The ball hangs on a string of known pivot. From one measured state the
prediction integrates the spherical pendulum (a taut string of the measured
length, RK4), and the intercept is the first predicted point, no sooner than
a lead time the arm needs to get there, that lies on the arm's reachable
surface: within ``max_radius`` of the axis and within ``tolerance`` of the
bowl height z(r) the tip reaches at that radius.

``run_catch`` is the supervisor of one swing in the Drake catch scene: the
arm waits at the neutral pose under Koopman-LQR, plans the intercept once the
ball comes into view (one noisy measurement of its state), goes there and
holds; the outcome is read off the magnet.
"""

import dataclasses as dc

import numpy as np

from controllers.arm_tasks.loop import ArmLoop
from plants.arm.ball import BallParams
from plants.arm.simulation import ArmSimulationError

GRAVITY = np.array([0.0, 0.0, -9.81])


def predict_pendulum(pivot, position, velocity, horizon_s: float, dt: float):
    """(times (K,), positions (K, 3)) of a ball on a taut string from ``pivot``."""
    pivot = np.asarray(pivot, float)
    r = np.asarray(position, float) - pivot
    v = np.asarray(velocity, float)
    length = np.linalg.norm(r)
    if length == 0:
        raise ValueError("the ball sits on the pivot")

    def accel(r, v):
        lam = (r @ GRAVITY + v @ v) / length**2
        return GRAVITY - lam * r

    steps = int(np.ceil(horizon_s / dt))
    out = np.empty((steps + 1, 3))
    out[0] = r
    for k in range(steps):
        k1v, k1r = accel(r, v), v
        k2v, k2r = accel(r + 0.5 * dt * k1r, v + 0.5 * dt * k1v), v + 0.5 * dt * k1v
        k3v, k3r = accel(r + 0.5 * dt * k2r, v + 0.5 * dt * k2v), v + 0.5 * dt * k2v
        k4v, k4r = accel(r + dt * k3r, v + dt * k3v), v + dt * k3v
        r = r + dt / 6 * (k1r + 2 * k2r + 2 * k3r + k4r)
        v = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        r *= length / np.linalg.norm(r)          # stay on the string
        v -= (v @ r) / length**2 * r
        out[k + 1] = r
    return np.arange(steps + 1) * dt, out + pivot


def intercept(times, positions, bowl, max_radius: float, tolerance: float, earliest: float):
    """(time, point) of the first predicted point on the reachable surface, or None."""
    radius = np.hypot(positions[:, 0], positions[:, 1])
    ok = ((times >= earliest) & (radius <= max_radius)
          & (np.abs(positions[:, 2] - bowl(radius)) <= tolerance))
    if not ok.any():
        return None
    i = int(np.argmax(ok))
    return float(times[i]), positions[i].copy()


@dc.dataclass
class CatchSettings:
    """How the catch supervisor sees and reaches (units in the names).

    Attributes:
        ball: the ball, magnet and string.
        visible_radius_m: the ball is seen within this distance of the axis.
        ball_noise_mm: noise of the one measured ball position.
        reach_radius_m, reach_tolerance_m: the reachable surface (see ``intercept``).
        lead_s: the arm's time to reach the intercept.
        catch_s: how long a swing is run.
    """

    ball: BallParams = dc.field(default_factory=BallParams)
    visible_radius_m: float = 0.5
    ball_noise_mm: float = 0.5
    reach_radius_m: float = 0.22
    reach_tolerance_m: float = 0.01
    lead_s: float = 0.4
    catch_s: float = 4.0


@dc.dataclass
class CatchTrial:
    """One swing: the arm, its controller (whose ``bowl`` is the reachable surface), the ball.

    Attributes:
        pivot, start, velocity: the string's pivot and the ball's initial state (m, m/s).
        seed: marker and measurement noise.
    """

    arm: object
    markers: object
    design: object
    settings: CatchSettings
    pivot: np.ndarray
    start: np.ndarray
    velocity: np.ndarray
    seed: int = 0
    label: str = ""


@dc.dataclass
class CatchResult:
    """The outcome of one swing, read off the simulated magnet.

    Attributes:
        success: the magnet captured the ball.
        reason: why not (empty on success).
        planned_time: when the plan expected the intercept (s; None without a plan).
        tip, ball: (T, 3) tip and ball positions (None if the loop diverged).
        capture_time, tip_speed: at capture (s, m/s; None without one).
    """

    label: str
    success: bool
    reason: str
    planned_time: float | None = None
    tip: np.ndarray | None = None
    ball: np.ndarray | None = None
    capture_time: float | None = None
    tip_speed: float | None = None


def run_catch(trial: CatchTrial, meshcat=None) -> CatchResult:
    """One swing: wait at the neutral pose, plan an intercept once the ball is seen, hold it.

    With ``meshcat``, the swing is recorded and published there.
    """
    s = trial.settings
    if trial.design.bowl is None:
        raise ValueError("the design has no bowl: design it with the arm's length "
                         "(controllers.arm_tasks.design_arm_controller)")
    loop = ArmLoop(trial.arm, trial.markers, trial.design, trial.seed, meshcat, ball=s.ball,
                   pivot=trial.pivot)
    loop.set_ball(trial.start, trial.velocity)
    if meshcat is not None:
        loop.visualizer.StartRecording()
    rng = np.random.default_rng(trial.seed)
    dt = trial.design.model.dt
    neutral = np.array([0.0, 0.0, -trial.arm.length])
    plan = {"target": None, "time": None, "reason": "the ball never came into view"}

    def reference(k, loop):
        if plan["target"] is None:
            ball = loop.output("ball_state")
            if np.hypot(ball[0], ball[1]) <= s.visible_radius_m:
                seen = ball[:3] + s.ball_noise_mm * 1e-3 * rng.standard_normal(3)
                times, path = predict_pendulum(trial.pivot, seen, ball[3:], 3.0, dt / 4)
                hit = intercept(times, path, trial.design.bowl, s.reach_radius_m,
                                s.reach_tolerance_m, s.lead_s)
                if hit is None:
                    plan["reason"] = "the predicted swing never enters the reachable workspace"
                    plan["target"] = neutral
                else:
                    plan["target"], plan["time"], plan["reason"] = hit[1], k * dt + hit[0], ""
        return neutral if plan["target"] is None else plan["target"]

    try:
        record = loop.run(reference, periods=int(round(s.catch_s / dt)))
    except ArmSimulationError as err:
        return CatchResult(trial.label, False, str(err))
    if meshcat is not None:
        loop.visualizer.StopRecording()
        loop.visualizer.PublishRecording()
    caught = np.nonzero(record.captured > 0.5)[0]
    result = CatchResult(trial.label, bool(caught.size), plan["reason"] or (
        "" if caught.size else "the tip missed the ball"), plan["time"], record.tip,
        record.ball[:, :3])
    if caught.size:
        k = int(caught[0])
        result.capture_time = float(record.time[k])
        result.tip_speed = float(np.linalg.norm(record.tip_velocity[k]))
    return result


@dc.dataclass
class SwingSpread:
    """How the swings of a batch of catches are randomized (units in the names).

    Attributes:
        catch_radius_m: the swing's lowest point lies on the bowl at this distance
            from the arm's axis, on the x axis.
        swing_deg: (low, high) of the uniformly drawn swing amplitude.
        pivot_noise_mm: standard deviation of the pivot's horizontal offset.
    """

    catch_radius_m: float = 0.12
    swing_deg: tuple[float, float] = (15.0, 30.0)
    pivot_noise_mm: float = 5.0


def random_swing(rng: np.random.Generator, bowl, string_length_m: float, spread: SwingSpread,
                 direction: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A randomized planar swing whose lowest point lies on the reachable surface.

    The amplitude is uniform in ``spread.swing_deg`` and the phase uniform over
    the period; the string is taut, so the start state lies on the pendulum's
    small-angle orbit of that amplitude.

    Args:
        rng: draws, in order, the pivot offset (2), the amplitude and the phase.
        bowl: the tip's reachable surface z(r) (m).
        string_length_m: the string's length (m).
        spread: how the swing is randomized.
        direction: 1 swings along y, 2 along x.

    Returns:
        (pivot (3,), ball start (3,), ball velocity (3,)), m and m/s.
    """
    if direction not in (1, 2):
        raise ValueError(f"direction must be 1 (along y) or 2 (along x), got {direction}")
    length = string_length_m
    lowest = np.array([spread.catch_radius_m, 0.0, bowl(spread.catch_radius_m)])
    pivot = lowest + [0.0, 0.0, length]
    pivot[:2] += spread.pivot_noise_mm * 1e-3 * rng.standard_normal(2)
    amplitude = np.radians(rng.uniform(*spread.swing_deg))
    phase = rng.uniform(0, 2 * np.pi)
    omega = np.sqrt(9.81 / length)
    angle, rate = amplitude * np.cos(phase), -amplitude * omega * np.sin(phase)
    axis = np.array([0.0, 1.0, 0.0]) if direction == 1 else np.array([1.0, 0.0, 0.0])
    down = np.array([0.0, 0.0, -1.0])
    start = pivot + length * (np.cos(angle) * down + np.sin(angle) * axis)
    velocity = length * rate * (-np.sin(angle) * down + np.cos(angle) * axis)
    return pivot, start, velocity


def catch_trials(arm, markers, design, settings: CatchSettings, spread: SwingSpread,
                 trials: int, rng: np.random.Generator) -> list[CatchTrial]:
    """``trials`` random swings along y (labels ``dir1[i]``), then as many along x (``dir2[i]``).

    Each trial draws its swing (``random_swing``) and then its noise seed from ``rng``.
    """
    jobs = []
    for direction in (1, 2):
        for i in range(trials):
            pivot, start, velocity = random_swing(rng, design.bowl,
                                                  settings.ball.string_length_cm * 1e-2,
                                                  spread, direction)
            jobs.append(CatchTrial(arm, markers, design, settings, pivot, start, velocity,
                                   int(rng.integers(2**31)), f"dir{direction}[{i}]"))
    return jobs


@dc.dataclass
class CatchSummary:
    """The success measures of a batch of catches.

    Attributes:
        trials: swings in the batch.
        success_rate: share caught (NaN for an empty batch).
        capture_time_median_s: median time from the start of the swing to capture
            (None without a capture).
        tip_speed_median_mps: median tip speed at capture (m/s; None without one).
        failures: the distinct reasons of the misses, sorted.
    """

    trials: int
    success_rate: float
    capture_time_median_s: float | None
    tip_speed_median_mps: float | None
    failures: list[str]


def summarize_catches(results: list[CatchResult]) -> CatchSummary:
    """The success rate, median capture time and tip speed, and failure reasons of ``results``."""
    times = [r.capture_time for r in results if r.success]
    speeds = [r.tip_speed for r in results if r.success]
    return CatchSummary(
        len(results), float(np.mean([r.success for r in results])),
        float(np.median(times)) if times else None,
        float(np.median(speeds)) if speeds else None,
        sorted({r.reason for r in results if not r.success}))
