"""Catching a swinging ball: estimate the pendulum, pick an intercept point the tip can reach.

The ball hangs on a string whose pivot the catcher is not told. It is seen,
with noise, only within a visible radius of the arm's axis; from a window of
those observations ``estimate_pendulum`` recovers the pivot, the string and
the ball's state, and the prediction integrates the spherical pendulum (RK4).
The intercept is the first predicted point, no sooner than a lead time the
arm needs to get there, that lies on the arm's reachable surface (within
``max_radius`` of the axis and within ``tolerance`` of the bowl height z(r)
the tip reaches at that radius) and that the ball reaches the magnet at
before it touches the arm (``ArmEnd``: the catcher's model of its own end,
the last contact spheres along the tip's axis with the magnet's face on the
last). The tip's axis leans out with the bowl's normal, so a ball moving
out along the lean comes at the magnet from behind and strikes the side of
the last segment; one moving in meets the face.

``run_catch`` is the supervisor of one swing in the Drake catch scene: the
arm waits at the neutral pose under Koopman-LQR, estimates the swing once the
window is full (and again on the grown window after each further window, up
to ``refits`` times, while it still waits), goes to the intercept (or, for
the static-hold baseline, to the predicted lowest point of the swing, with
no timing) and stays there. When an earlier pass of the swing would strike
the arm waiting at the intercept, it sets off only one lead time before. A
ball that strikes the arm while in view is no longer on its free swing, so
the window restarts after every contact: the estimate is made only from
observations since the last one. A catch is read off the simulated state:
the ball's centre stays within the magnet's capture radius of its face for
at least ``hold_s``.
"""

import dataclasses as dc

import numpy as np

from controllers.arm_tasks.loop import ArmLoop
from controllers.arm_tasks.pendulum_fit import estimate_pendulum, predict_pendulum
from plants.arm.ball import BallParams
from plants.arm.simulation import ArmSimulationError

MODES = ("intercept", "static")


class HoldSurface:
    """Where a held ball's centre can be: the tip's reachable surface pushed out by the hold.

    The magnet holds the ball ``offset_m`` past the tip point along the tip's
    axis, which is taken as the bowl's downward normal at the tip's radius (a
    constant-curvature tip moves nearly across its own axis: the two differ by
    a sixth of the bending angle). So a ball is caught below the tip, not at
    the tip point, and the tip is sent to the ball's point less the offset.

    Args:
        bowl: the tip's reachable surface z(r) (m).
        offset_m: the held ball's centre beyond the tip point (m, >= 0).
    """

    _STEP_M = 1e-3  # central difference for the bowl's slope

    def __init__(self, bowl, offset_m: float):
        if not offset_m >= 0:
            raise ValueError(f"offset_m must be >= 0 m, got {offset_m}")
        self.bowl, self.offset_m = bowl, float(offset_m)

    def _normal(self, radius):
        """(radial, vertical) parts of the bowl's unit downward normal at ``radius``."""
        radius = np.asarray(radius, float)
        slope = (self.bowl(radius + self._STEP_M) - self.bowl(radius - self._STEP_M)) \
            / (2 * self._STEP_M)
        norm = np.sqrt(1 + slope**2)
        return slope / norm, -1.0 / norm

    def __call__(self, radius):
        """The held ball's height (m) where its centre lies ``radius`` (m) from the axis."""
        radial, vertical = self._normal(radius)
        tip_radius = np.maximum(np.asarray(radius, float) - self.offset_m * radial, 0.0)
        return self.bowl(tip_radius) + self.offset_m * vertical

    def ball_radius(self, tip_radius: float) -> float:
        """The held ball's distance from the axis (m) with the tip ``tip_radius`` (m) from it."""
        radial, _ = self._normal(tip_radius)
        return float(tip_radius + self.offset_m * radial)

    def axis(self, ball) -> np.ndarray:
        """(3,) unit vector along the tip's axis, out of the magnet's face, for a ball held at
        ``ball`` (3,), m: the bowl's downward normal at the ball's radius."""
        ball = np.asarray(ball, float)
        radius = float(np.hypot(ball[0], ball[1]))
        radial, vertical = self._normal(radius)
        outward = ball[:2] / radius if radius > 0 else np.zeros(2)
        return np.array([*(radial * outward), vertical])

    def tip_for(self, ball) -> np.ndarray:
        """The tip point (3,) that holds a ball centred at ``ball`` (3,), m."""
        ball = np.asarray(ball, float)
        radius = float(np.hypot(ball[0], ball[1]))
        radial, vertical = self._normal(radius)
        outward = ball[:2] / radius if radius > 0 else np.zeros(2)
        return ball - self.offset_m * np.array([*(radial * outward), vertical])


@dc.dataclass
class ArmEnd:
    """The catcher's model of its own arm's end: what a ball must get past to reach the magnet.

    The arm's collision geometry near the tip is a row of spheres along the
    tip's axis (``plants.arm.plant``: one of the body's largest diameter at
    each segment's middle); the magnet's face is on the last one's surface,
    and a held ball's centre lies one ball radius out from the face. Straight
    along the axis over ``spheres`` segments stands in for the arc (the arm
    bends a few degrees per segment).

    Attributes:
        ball_radius_m: the ball's radius.
        capture_radius_m: the magnet captures a ball centre this close to its face.
        sphere_radius_m: the radius of the arm's contact spheres (0: no collision geometry).
        spacing_m: between the spheres' centres (the segment length).
        spheres: how many spheres back from the tip are checked.
    """

    ball_radius_m: float
    capture_radius_m: float
    sphere_radius_m: float = 0.0
    spacing_m: float = 0.0
    spheres: int = 3

    def clear(self, path, held, axis) -> bool:
        """Whether a ball on ``path`` ((K, 3), m, from outside the capture radius to the hold
        point ``held``) comes within the capture radius of the face before it touches the
        arm held with its tip's axis along ``axis`` (3,)."""
        path = np.asarray(path, float)
        face = np.asarray(held, float) - self.ball_radius_m * np.asarray(axis, float)
        inside = np.linalg.norm(path - face, axis=1) < self.capture_radius_m
        # A ball at the magnet when the path starts is one the arm comes down onto, from
        # wherever; a ball never there is not caught.
        if inside[0] or not inside.any():
            return False
        if self.sphere_radius_m == 0:
            return True
        before = path[:int(np.argmax(inside))]
        centres = face - np.outer(self.sphere_radius_m + self.spacing_m
                                  * np.arange(self.spheres), axis)
        gaps = np.linalg.norm(before[:, None] - centres[None], axis=2)
        return bool(gaps.min() >= self.sphere_radius_m + self.ball_radius_m)


def intercept(times, positions, bowl, max_radius: float, tolerance: float, earliest: float,
              span: float = 0.0, end: ArmEnd | None = None, approach_s: float = 0.0):
    """(time, point) of the predicted point to meet the ball at, or None if none is reachable.

    A point is reachable when it comes no sooner than ``earliest`` (s), lies
    within ``max_radius`` of the axis and within ``tolerance`` of ``bowl`` at
    its radius, and, given the arm's ``end`` (and ``bowl`` a ``HoldSurface``),
    the ball's predicted path over the ``approach_s`` (s) before it, while the
    arm comes in and waits there, reaches the magnet's capture radius without
    touching the arm (``ArmEnd.clear``): a ball that strikes the side of the
    last segment first bounces off. Of the reachable points within ``span``
    (s) of the first one, the one nearest the axis is chosen: the tip tracks
    best near the axis, and arriving early costs nothing when the arm waits
    there.
    """
    radius = np.hypot(positions[:, 0], positions[:, 1])
    ok = ((times >= earliest) & (radius <= max_radius)
          & (np.abs(positions[:, 2] - bowl(radius)) <= tolerance))
    if end is not None:
        back = int(np.ceil(approach_s / (times[1] - times[0]))) if times.size > 1 else 0
        for i in np.nonzero(ok)[0]:
            ok[i] = end.clear(positions[max(i - back, 0):i + 1], positions[i],
                              bowl.axis(positions[i]))
    if not ok.any():
        return None
    first = times[int(np.argmax(ok))]
    ok &= times <= first + span
    i = int(np.argmin(np.where(ok, radius, np.inf)))
    return float(times[i]), positions[i].copy()


def estimate_due(observations: int, window: int, refits: int) -> bool:
    """Whether the swing is (re-)estimated once the window holds ``observations``: when it
    first holds ``window`` of them, then after each further ``window``, ``refits`` times."""
    if window < 1 or refits < 0:
        raise ValueError(f"window must be >= 1 and refits >= 0, got {window} and {refits}")
    return observations > 0 and observations % window == 0 \
        and observations <= window * (1 + refits)


class SwingWindow:
    """The consecutive observations of a free swing that the estimate is made from.

    An observation out of view, or a contact of the ball with the arm (or
    anything else), ends the window: the next one starts afresh, since no
    observation before a contact belongs to the pendulum after it.

    Args:
        size: observations in a full window.
    """

    def __init__(self, size: int):
        if size < 1:
            raise ValueError(f"size must be >= 1 observation, got {size}")
        self.size = size
        self.times, self.positions = [], []
        self.struck_in_view = False

    def observe(self, time: float, position, visible: bool, struck: bool) -> bool:
        """Adds one observation; True once the window is full.

        Args:
            time: the observation's time (s).
            position: (3,) the observed ball centre (m).
            visible: the ball is in view.
            struck: the ball touched another body since the last observation.
        """
        if struck:
            self.struck_in_view |= bool(self.times)
        if struck or not visible:
            self.times.clear()
            self.positions.clear()
            return False
        self.times.append(time)
        self.positions.append(np.asarray(position, float))
        return len(self.times) >= self.size


@dc.dataclass
class CatchSettings:
    """How the catch supervisor sees, reaches and judges (units in the names).

    Attributes:
        ball: the ball, magnet and string.
        visible_radius_m: the ball is seen within this distance of the axis.
        ball_noise_mm: noise of each observed ball position.
        window_s: consecutive observations in view before the swing is estimated
            (a window cut short by the ball leaving view starts again).
        reach_radius_m, reach_tolerance_m: the reachable surface (see ``intercept``).
        hold_offset_m: the held ball's centre beyond the tip point, along the
            tip's axis (``plants.arm.station.held_ball_offset``): the ball is
            met there (``HoldSurface``).
        lead_s: the arm's time to reach the intercept.
        span_s: how long after the first reachable point others are weighed
            (``intercept``'s ``span``).
        hold_s: a catch holds the ball within the capture radius of the magnet's
            face this long.
        catch_s: the longest a swing is run.
        refits: while the arm still waits at the neutral pose, the swing is estimated
            again on the grown window each time another window of observations has come
            in, at most this many times per window: a contact empties the window, and the
            estimates then start over from the observations after it.
    """

    ball: BallParams = dc.field(default_factory=BallParams)
    visible_radius_m: float = 0.3
    ball_noise_mm: float = 0.5
    window_s: float = 0.3
    reach_radius_m: float = 0.22
    reach_tolerance_m: float = 0.01
    hold_offset_m: float = 0.0
    lead_s: float = 0.4
    span_s: float = 0.3
    hold_s: float = 1.0
    catch_s: float = 3.0
    refits: int = 2


@dc.dataclass
class CatchTrial:
    """One swing: the arm, its controller (whose ``bowl`` is the reachable surface), the ball.

    Attributes:
        pivot, start, velocity: the string's true pivot and the ball's initial
            state (m, m/s); the supervisor sees none of them.
        seed: marker and observation noise.
        mode: "intercept" (estimate, predict, go to the intercept) or "static"
            (the baseline: hold the tip at the predicted lowest point).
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
    mode: str = "intercept"


@dc.dataclass
class CatchResult:
    """The outcome of one swing, read off the simulated state.

    Attributes:
        success: the ball stayed within the capture radius of the tip for ``hold_s``.
        reason: why not (empty on success).
        planned_time: when the plan expected the intercept (s; None without a plan).
        pivot_error_mm: distance of the estimated pivot from the true one (None
            without an estimate).
        tip, ball: (T, 3) tip and ball positions (None if the loop diverged).
        capture_time, tip_speed: when the hold began and the tip's speed then
            (s, m/s; None without a catch).
        held_s: the longest the ball stayed within the capture radius (s).
        contact_steps: plant steps on which the ball touched another body (other
            than its seat on the magnet while held).
        struck_in_view: the ball touched the arm (or anything) while in view and
            while the arm still watched (before or after an estimate), which emptied
            the window.
        tracking_error_mm, prediction_error_mm: at the planned intercept time, the
            tip's distance from the tip point that holds a ball at the intercept
            point, and the ball's from the intercept point (None without an
            intercept plan inside the run).
        clear_approach: the intercept was chosen where the predicted ball reaches the
            magnet without touching the arm's end first (``ArmEnd``); False: no such
            point, so one the ball may strike the arm on the way to; None: no intercept
            plan.
        struck_before_magnet: after the estimate, the ball touched the arm before (or
            without) coming within the capture radius of the magnet's face (None without
            an estimate).
        free_prediction_error_mm: the predicted ball's distance from the ball at the last
            supervisor sample up to the planned intercept time at which the ball had
            touched nothing since the estimate (None without such a sample).
    """

    label: str
    success: bool
    reason: str
    planned_time: float | None = None
    pivot_error_mm: float | None = None
    tip: np.ndarray | None = None
    ball: np.ndarray | None = None
    capture_time: float | None = None
    tip_speed: float | None = None
    held_s: float = 0.0
    contact_steps: int = 0
    struck_in_view: bool = False
    mode: str = "intercept"
    tracking_error_mm: float | None = None
    prediction_error_mm: float | None = None
    clear_approach: bool | None = None
    struck_before_magnet: bool | None = None
    free_prediction_error_mm: float | None = None


def longest_hold(times, gaps, radius_m: float) -> tuple[float, int | None]:
    """(duration, first sample) of the longest run with the ball within ``radius_m`` of the magnet.

    Args:
        times: (T,) sample times (s), equally spaced.
        gaps: (T,) distances of the ball's centre from the magnet's face (m).
        radius_m: the capture radius.

    Returns:
        The run's duration (s; samples times the step) and its first sample,
        or (0, None) if the ball never came that close.
    """
    times = np.asarray(times, float)
    near = np.asarray(gaps, float) <= radius_m
    if not near.any():
        return 0.0, None
    step = float(np.mean(np.diff(times))) if times.size > 1 else 0.0
    edges = np.diff(np.concatenate([[0], near.astype(int), [0]]))
    starts, stops = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    i = int(np.argmax(stops - starts))
    return float((stops[i] - starts[i]) * step), int(starts[i])


def run_catch(trial: CatchTrial, meshcat=None) -> CatchResult:
    """One swing: wait at the neutral pose, estimate the swing from a window in view, go, hold.

    See the module docstring for when the arm estimates, refits and sets off.
    The run stops once the ball has been held for ``hold_s``, or at ``catch_s``.
    With ``meshcat``, the swing is recorded and published there.
    """
    s = trial.settings
    if trial.mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, got {trial.mode!r}")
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
    # estimate_pendulum's fewest samples: its 7-sample local fits and two more.
    window = max(int(round(s.window_s / dt)), 9)
    neutral = np.array([0.0, 0.0, -trial.arm.length])
    surface = HoldSurface(trial.design.bowl, s.hold_offset_m)
    arm = trial.arm
    end = ArmEnd(s.ball.radius, s.ball.capture_radius_cm * 1e-2,
                 arm.contact_diameter_cm * 1e-2 / 2 if arm.self_contact else 0.0,
                 arm.segment_length)
    seen = SwingWindow(window)
    # The magnet's gap, sampled where the supervisor runs; and the plant steps with
    # a ball contact so far, to restart the window after each contact.
    gap_t, gaps = [], []
    contacts = {"steps": 0.0}
    radius = s.ball.capture_radius_cm * 1e-2
    # After the estimate: when the ball first touched the arm, first came within the
    # capture radius, and the prediction's last error while it swung free.
    outcome = {}
    plan = {"target": None, "time": None, "pivot": None, "clear": None,
            "reason": "the ball never stayed in view for the whole window"}

    def estimate(k):
        try:
            est = estimate_pendulum(np.array(seen.times), np.array(seen.positions))
        except ValueError as err:
            # Nothing of an earlier estimate's plan survives a failed refit.
            plan["reason"], plan["target"] = f"no estimate: {err}", neutral
            plan["time"], plan["clear"] = None, None
            for key in ("path", "depart", "ball"):
                plan.pop(key, None)
            return
        plan["pivot"] = est.pivot
        if trial.mode == "static":
            plan["target"] = surface.tip_for(est.pivot - [0.0, 0.0, est.length])
            plan["reason"] = ""
            return
        times, path = predict_pendulum(est.pivot, est.position, est.velocity, 3.0, dt / 4)
        reach = (times, path, surface, surface.ball_radius(s.reach_radius_m),
                 s.reach_tolerance_m, s.lead_s, s.span_s)
        hit = intercept(*reach, end=end, approach_s=s.lead_s)
        plan["clear"] = hit is not None
        if hit is None:
            # No point the ball reaches the magnet at cleanly: meet it anyway, at the point
            # the rule picks without the arm's end in the way.
            hit = intercept(*reach)
        if hit is None:
            plan["reason"] = "the predicted swing never enters the reachable workspace"
            plan["target"], plan["time"], plan["clear"] = neutral, None, None
            plan.pop("path", None)
            plan.pop("depart", None)
            return
        plan["target"] = surface.tip_for(hit[1])
        plan["time"], plan["reason"] = k * dt + hit[0], ""
        plan["ball"], plan["path"] = hit[1], (k * dt, times[1] - times[0], path)
        # Go at once if the ball would not strike the arm waiting there, else one lead time
        # before the intercept: an earlier pass of the swing may come from behind the arm.
        i = int(np.searchsorted(times, hit[0]))
        plan["depart"] = plan["time"] - s.lead_s
        if not plan["clear"] or end.clear(path[:i + 1], hit[1], surface.axis(hit[1])):
            plan["depart"] = k * dt

    def reference(k, loop):
        gap_t.append(loop.context.get_time())
        gaps.append(loop.output("gap")[0])
        steps = loop.output("ball_contact_steps")[0]
        struck = steps > contacts["steps"]
        contacts["steps"] = steps
        now = loop.context.get_time()
        # The arm is committed once it leaves the neutral pose for a plan (the baseline at
        # once); until then it keeps watching, and refits the swing on the grown window
        # each time it holds another window's worth of observations (up to refits times).
        committed = plan["target"] is not None and (trial.mode == "static"
                                                    or now >= plan.get("depart", np.inf))
        if not committed:
            ball = loop.output("ball_state")
            visible = np.hypot(ball[0], ball[1]) <= s.visible_radius_m
            # Noise only for an observation kept (the draws follow the kept ones).
            observed = ball[:3] + (s.ball_noise_mm * 1e-3 * rng.standard_normal(3)
                                   if visible and not struck else 0.0)
            if (seen.observe(now, observed, visible, struck)
                    and estimate_due(len(seen.times), window, s.refits)):
                estimate(k)
        if plan["pivot"] is not None:
            # From the first estimate on, in either mode (so the intercept and the static
            # baseline are counted over the same stretch): the first strike, the first
            # time the ball is within the capture radius.
            if struck and "struck_at" not in outcome:
                outcome["struck_at"] = now
            if gaps[-1] <= radius and "near_at" not in outcome:
                outcome["near_at"] = now
        if committed:
            if "path" in plan and "struck_at" not in outcome and now <= plan["time"]:
                # The prediction against the ball while it still swings free.
                start, step, path = plan["path"]
                i = min(int(round((now - start) / step)), len(path) - 1)
                ball = loop.output("ball_state")[:3]
                outcome["free_error"] = float(np.linalg.norm(ball - path[i]))
        if plan["target"] is None or now < plan.get("depart", 0.0):
            return neutral
        return plan["target"]

    # Run in pieces so that a ball held for hold_s ends the swing early.
    chunk = max(1, int(round(0.25 / dt)))
    total = int(round(s.catch_s / dt))
    records, held = [], (0.0, None)
    offset = 0
    try:
        while offset < total:
            periods = min(chunk, total - offset)
            records.append(loop.run(lambda k, lp, o=offset: reference(o + k, lp),
                                    periods=periods))
            offset += periods
            held = longest_hold(gap_t, gaps, radius)
            if held[0] >= s.hold_s:
                break
    except ArmSimulationError as err:
        return CatchResult(trial.label, False, str(err), mode=trial.mode)
    if meshcat is not None:
        loop.visualizer.StopRecording()
        loop.visualizer.PublishRecording()
    time = np.concatenate([r.time for r in records])
    tip = np.concatenate([r.tip for r in records])
    ball = np.concatenate([r.ball for r in records])[:, :3]
    velocity = np.concatenate([r.tip_velocity for r in records])
    success = held[0] >= s.hold_s
    if success:
        reason = ""
    elif plan["reason"]:
        reason = plan["reason"]
    elif held[1] is None:
        reason = "the tip missed the ball"
    else:
        reason = "the ball got away before it was held for the hold time"
    result = CatchResult(trial.label, success, reason, plan["time"],
                         None if plan["pivot"] is None
                         else 1e3 * float(np.linalg.norm(plan["pivot"] - trial.pivot)),
                         tip, ball, held_s=held[0],
                         contact_steps=int(loop.output("ball_contact_steps")[0]),
                         struck_in_view=seen.struck_in_view, mode=trial.mode,
                         clear_approach=plan["clear"],
                         struck_before_magnet=None if plan["pivot"] is None else
                         "struck_at" in outcome and outcome["struck_at"]
                         < outcome.get("near_at", np.inf),
                         free_prediction_error_mm=1e3 * outcome["free_error"]
                         if "free_error" in outcome else None)
    if plan["time"] is not None:
        k = int(np.searchsorted(time, plan["time"]))
        if k < len(time):
            result.tracking_error_mm = 1e3 * float(np.linalg.norm(tip[k] - plan["target"]))
            result.prediction_error_mm = 1e3 * float(np.linalg.norm(ball[k] - plan["ball"]))
    if success:
        # gap sample i is the state at the end of record i - 1.
        first = max(held[1] - 1, 0)
        result.capture_time = float(gap_t[held[1]])
        result.tip_speed = float(np.linalg.norm(velocity[first]))
    return result


@dc.dataclass
class SwingSpread:
    """How the swings of a batch of catches are randomized (units in the names).

    Attributes:
        annulus: (inner, outer) fractions of the reach radius between which the
            swing's lowest point lies, uniform over the annulus's area.
        lift_m: (low, high) of the lowest point's height above the reachable
            surface at its radius, uniform: the arc then crosses the surface
            (the bowl rises faster than the string's arc), and a ball passing
            below every tip could not be caught at all.
        swing_deg: (low, high) of the uniformly drawn swing amplitude.
    """

    annulus: tuple[float, float] = (0.3, 0.9)
    lift_m: tuple[float, float] = (0.0, 0.04)
    swing_deg: tuple[float, float] = (32.0, 42.0)


def random_swing(rng: np.random.Generator, bowl, string_length_m: float, spread: SwingSpread,
                 direction: int, reach_radius_m: float,
                 visible_radius_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A randomized planar swing, let go from rest out of view.

    The lowest point is uniform over the annulus ``spread.annulus`` of
    ``reach_radius_m`` (its bearing uniform), lifted by a uniform draw of
    ``spread.lift_m`` above ``bowl`` there (the surface the ball is met on,
    a ``HoldSurface``); the amplitude is uniform in
    ``spread.swing_deg``; the ball starts at rest at the turning point on the
    side away from the arm's axis, so it swings in towards the arm.

    Args:
        rng: draws, in order, the radius, the bearing, the lift and the amplitude.
        bowl: where a held ball's centre can be, z(r) (m).
        string_length_m: the string's length (m).
        spread: how the swing is randomized.
        direction: 1 swings along y, 2 along x.
        reach_radius_m: the arm's reach radius (m).
        visible_radius_m: the start must lie beyond this distance from the axis (m).

    Returns:
        (pivot (3,), ball start (3,), ball velocity (3,)), m and m/s.

    Raises:
        ValueError: for a bad direction, or a start inside the visible radius.
    """
    if direction not in (1, 2):
        raise ValueError(f"direction must be 1 (along y) or 2 (along x), got {direction}")
    inner, outer = spread.annulus
    radius = reach_radius_m * np.sqrt(rng.uniform(inner**2, outer**2))
    bearing = rng.uniform(0.0, 2 * np.pi)
    lowest = np.array([radius * np.cos(bearing), radius * np.sin(bearing), 0.0])
    lowest[2] = float(bowl(radius)) + rng.uniform(*spread.lift_m)
    pivot = lowest + [0.0, 0.0, string_length_m]
    amplitude = np.radians(rng.uniform(*spread.swing_deg))
    axis = np.array([0.0, 1.0, 0.0]) if direction == 1 else np.array([1.0, 0.0, 0.0])
    if lowest @ axis < 0:
        axis = -axis
    start = pivot + string_length_m * np.array([0.0, 0.0, -np.cos(amplitude)]) \
        + string_length_m * np.sin(amplitude) * axis
    if np.hypot(start[0], start[1]) <= visible_radius_m:
        raise ValueError(f"a {np.degrees(amplitude):.1f} deg swing on a {string_length_m:g} m "
                         f"string starts {np.hypot(start[0], start[1]):.3f} m from the axis, "
                         f"inside the visible radius {visible_radius_m:g} m: raise swing_deg")
    return pivot, start, np.zeros(3)


def catch_trials(arm, markers, design, settings: CatchSettings, spread: SwingSpread,
                 trials: int, rng: np.random.Generator,
                 modes=MODES) -> list[CatchTrial]:
    """``trials`` random swings along y (labels ``dir1[i]``), then as many along x (``dir2[i]``).

    Each swing draws its geometry (``random_swing``) and then its noise seed
    from ``rng``, and is run once per mode in ``modes`` (the same swing and
    seed, so the baseline meets exactly the swings the intercept does).
    """
    jobs = []
    for direction in (1, 2):
        for i in range(trials):
            pivot, start, velocity = random_swing(rng, HoldSurface(design.bowl,
                                                               settings.hold_offset_m),
                                                  settings.ball.string_length_cm * 1e-2,
                                                  spread, direction, settings.reach_radius_m,
                                                  settings.visible_radius_m)
            seed = int(rng.integers(2**31))
            jobs += [CatchTrial(arm, markers, design, settings, pivot, start, velocity, seed,
                                f"dir{direction}[{i}]", mode) for mode in modes]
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
