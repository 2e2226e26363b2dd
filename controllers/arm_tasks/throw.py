"""Throwing with the Koopman model: ballistic landing and a CasADi plan of inputs and release.

A ball released at p with velocity v flies ballistically (no drag) and lands
on the plane z = z_land after the positive root t of

    p_z + v_z t - g t^2 / 2 = z_land.

``plan_throw`` chooses duty cycles u_0 ... u_{N-1} in the valves' range and a
release step k over the lifted model z+ = A z + B u (x = C z), with the tip
velocity estimated from the delay states, v_k = (tip(z_k) - tip(z_k, one
sample back)) / dt, so that the flight from release lands on the bin. For
each candidate release step, CasADi's Opti (IPOPT) minimises the input
changes subject to the dynamics, the bounds and the landing constraint; the
feasible plan of least cost wins.

``execute_throw`` runs a plan open loop on the Drake arm holding the ball,
``track_throw`` runs it instead by tracking the planned tip path with
Koopman-LQR, and ``run_throw`` plans, executes and corrects the aim by the miss
(``next_aim``); a tracked throw can also run its first plan open loop, so the
two executions of the very same plan can be compared.

Before any throw, ``reach_bound`` bounds how far the arm can throw at all: a
ball let go at the arm's peak tip speed, at the best angle, from the highest
tip seen, flies no farther than ``ballistic_reach``; a bin beyond the
farthest tip radius plus that flight cannot be reached.
"""

import dataclasses as dc
import time

import numpy as np
from pydrake.systems.analysis import InitializeParams

from controllers.arm_tasks.loop import ArmLoop
from plants.arm.ball import BallParams
from plants.arm.simulation import ArmSimulation
from plants.arm.station import ArmScenario, MakeArmStation, held_ball_offset, set_ball

GRAVITY = 9.81


def flight_time(position, velocity, z_land: float, gravity: float = GRAVITY) -> float:
    """Time until a ball at ``position`` with ``velocity`` reaches height ``z_land`` falling.

    Raises:
        ValueError: if it never gets there (below the plane and not rising enough).
    """
    pz, vz = float(position[2]), float(velocity[2])
    disc = vz**2 + 2 * gravity * (pz - z_land)
    if disc < 0:
        raise ValueError(f"the ball never reaches z = {z_land:g} m (it peaks below it)")
    t = (vz + np.sqrt(disc)) / gravity
    if t <= 0:
        raise ValueError(f"the ball is already below z = {z_land:g} m and falling")
    return float(t)


def landing_point(position, velocity, z_land: float, gravity: float = GRAVITY) -> np.ndarray:
    """Where the ballistic flight crosses z = z_land on the way down."""
    t = flight_time(position, velocity, z_land, gravity)
    p, v = np.asarray(position, float), np.asarray(velocity, float)
    return p + v * t + np.array([0.0, 0.0, -0.5 * gravity * t**2])


def ballistic_reach(speed_mps: float, height_m: float, gravity: float = GRAVITY) -> float:
    """Longest horizontal flight (m) of a ball launched at ``speed_mps`` from ``height_m``
    above the landing plane, at the best angle: (v / g) sqrt(v^2 + 2 g h).

    Raises:
        ValueError: if the ball cannot reach the plane (v^2 + 2 g h < 0) or the speed is < 0.
    """
    if speed_mps < 0:
        raise ValueError(f"speed_mps must be >= 0 m/s, got {speed_mps}")
    energy = speed_mps**2 + 2 * gravity * height_m
    if energy < 0:
        raise ValueError(f"a ball at {speed_mps:g} m/s from {height_m:g} m below the plane "
                         "never reaches it")
    return float(speed_mps / gravity * np.sqrt(energy))


@dc.dataclass
class ReachBound:
    """How far the arm can throw (m, m/s), from its motion in training.

    Attributes:
        peak_speed_mps: the fastest tip speed in the records.
        top_m: the highest tip height in the records.
        radius_m: the farthest tip from the axis in the records.
        flight_m: ``ballistic_reach`` of the peak speed from the top height.
        bound_m: radius plus flight: no bin farther from the axis is reachable.
    """

    peak_speed_mps: float
    top_m: float
    radius_m: float
    flight_m: float
    bound_m: float


def reach_bound(records, z_land: float) -> ReachBound:
    """The ballistic reach bound of an arm from its training records (``plants.arm.data``).

    Each record's ``tip`` (T, 3) and ``tip_velocity`` (T, 3) are the true tip's,
    so the bound holds for any throw that moves the tip no faster than training did.
    """
    if not records:
        raise ValueError("records must hold at least one training record, got none")
    tips = np.concatenate([r["tip"] for r in records])
    speed = float(np.linalg.norm(np.concatenate([r["tip_velocity"] for r in records]),
                                 axis=1).max())
    top = float(tips[:, 2].max())
    radius = float(np.hypot(tips[:, 0], tips[:, 1]).max())
    flight = ballistic_reach(speed, top - z_land)
    return ReachBound(speed, top, radius, flight, radius + flight)


@dc.dataclass
class ThrowPlan:
    """A planned throw.

    Attributes:
        inputs: (N, p) duty cycles.
        release_step: the input step after which the magnet lets go.
        flight_s: planned flight time.
        tip: (N + 1, 3) planned tip positions (heights on the bowl when planned with one);
            tip_velocity at release.
        cost: the objective; status: IPOPT's return status.
        seconds: wall time of the whole search.
        candidates: release steps tried, and which were feasible.
    """

    inputs: np.ndarray
    release_step: int
    flight_s: float
    tip: np.ndarray
    tip_velocity: np.ndarray
    cost: float
    status: str
    seconds: float
    candidates: dict


def _tip(z, tip: slice, n: int, back: int = 0):
    start = back * n
    return z[start + tip.start:start + tip.stop]


def _on_bowl(position, bowl):
    """``position`` with its height replaced by ``bowl`` at its distance from the axis
    (unchanged without a bowl)."""
    import casadi as ca

    if bowl is None:
        return position
    r2 = position[0]**2 + position[1]**2
    return ca.vertcat(position[0], position[1], -bowl.length + bowl.a * r2 + bowl.b * r2**2)


def _ball(z, tip: slice, n: int, back: int, offset: float, bowl=None):
    """The held ball's centre: ``offset`` (m) beyond the tip marker along the chord from the
    marker before it (the tip's axis, to the chord's angle), ``back`` samples ago; with a
    ``bowl``, the tip marker's height is the bowl's at its (x, y)."""
    import casadi as ca

    position = _on_bowl(_tip(z, tip, n, back), bowl)
    if offset == 0:
        return position
    start = back * n + tip.start
    chord = _tip(z, tip, n, back) - z[start - 3:start]
    return position + offset * chord / ca.norm_2(chord)


def plan_throw(model, z0, bin_xy, z_land: float, horizon: int, duty_range,
               release_steps=None, tip: slice | None = None, smooth: float = 1.0,
               tolerance_m: float = 1e-3, ball_offset_m: float = 0.0, bowl=None,
               at_rest: bool = False) -> ThrowPlan:
    """Inputs and release step that land the ball on ``bin_xy`` (see the module docstring).

    Args:
        model: a KoopmanModel with at least one delay (for the velocity).
        z0: the lifted state at the start.
        bin_xy: the bin's centre (x, y), m.
        z_land: the height of the bin's rim, m.
        horizon: N input steps.
        duty_range: [low, high].
        release_steps: candidate release steps (default: every 3rd from N/3 to N).
        tip: the state coordinates of the tip marker (default: the last three).
        smooth: weight of the input-change penalty against the input deviation.
        tolerance_m: the landing constraint is met within this.
        ball_offset_m: the held ball's centre lies this far beyond the tip marker,
            along the chord from the marker before it (the magnet holds the ball
            on the tip's face); its flight starts there, with that point's
            velocity (which the tip's turning adds to).
        bowl: the tip's reachable surface z(r) (``controllers.koopman_lqr.Bowl``);
            given, the tip's height (and so its rise rate) is the bowl's at the
            model's (x, y). A model linear in its inputs moves the height in
            proportion to the bending, so it has the tip sink on one side of
            the axis, where the arm's tip rises bending either way; the release
            height and vertical velocity set the flight time. None keeps the
            model's height.
        at_rest: ``z0`` is the arm settled at mid-range inputs. The plan then
            rolls the model out about that rest, z+ = z0 + A (z - z0) + B (u - mid):
            a settled arm stays put, so whatever the fitted model would drift
            from it at mid-range inputs is an error of the model's fixed point
            and is left out of the plan.

    Raises:
        ValueError: if no candidate gives a feasible plan (the bin is out of reach),
            or ``ball_offset_m`` is set with no marker before the tip's.
    """
    import casadi as ca

    if model.observables.delays < 1:
        raise ValueError("the throw needs a model with at least one delay (the tip velocity)")
    if horizon < 2:
        raise ValueError(f"horizon must be >= 2 steps, got {horizon}")
    n, p = model.state_dim, model.input_dim
    tip = tip if tip is not None else slice(n - 3, n)
    if ball_offset_m < 0 or (ball_offset_m > 0 and tip.start < 3):
        raise ValueError(f"ball_offset_m must be >= 0 m and needs a marker before the tip's, "
                         f"got {ball_offset_m} with the tip at coordinates {tip}")
    low, high = duty_range
    mid = 0.5 * (low + high)
    dt = model.dt
    if release_steps is None:
        release_steps = range(max(2, horizon // 3), horizon + 1, 3)
    A, B = model.A, model.B
    z0 = np.asarray(z0, float)
    # The constant that makes (z0, mid) a fixed point of the roll-out.
    drift = z0 - A @ z0 - B @ np.full(p, mid) if at_rest else np.zeros_like(z0)
    start = time.perf_counter()
    best, tried = None, {}
    for k in release_steps:
        opti = ca.Opti()
        U = opti.variable(k, p)
        T = opti.variable()
        z = ca.DM(z0)
        cost = 0
        previous = ca.DM(np.full(p, mid)).T
        for i in range(k):
            u = U[i, :]
            z = ca.mtimes(ca.DM(A), z) + ca.mtimes(ca.DM(B), u.T) + ca.DM(drift)
            cost += smooth * ca.sumsqr(u - previous) + 1e-3 * ca.sumsqr(u - mid)
            previous = u
        position = _ball(z, tip, n, 0, ball_offset_m, bowl)
        velocity = (position - _ball(z, tip, n, 1, ball_offset_m, bowl)) / dt
        landing = position + velocity * T
        landing[2] = landing[2] - 0.5 * GRAVITY * T**2
        opti.minimize(cost)
        opti.subject_to(opti.bounded(low, ca.vec(U), high))
        opti.subject_to(opti.bounded(0.02, T, 3.0))
        opti.subject_to(landing[2] == z_land)
        opti.subject_to(ca.sumsqr(landing[:2] - ca.DM(np.asarray(bin_xy, float))) <=
                        tolerance_m**2)
        opti.set_initial(U, mid)
        opti.set_initial(T, 0.3)
        opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "max_iter": 300,
                                                      "sb": "yes"})
        try:
            sol = opti.solve()
            status = sol.stats()["return_status"]
        except RuntimeError:
            tried[int(k)] = False
            continue
        tried[int(k)] = True
        value = float(sol.value(cost))
        if best is None or value < best[0]:
            inputs = np.atleast_2d(sol.value(U)).reshape(k, p)
            best = (value, k, inputs, float(sol.value(T)), status)
    if best is None:
        raise ValueError(f"no feasible throw to bin {tuple(bin_xy)} within {horizon} steps "
                         f"(release steps tried: {sorted(tried)}): out of reach")
    value, k, inputs, flight, status = best
    z = [z0]
    for u in inputs:
        z.append(A @ z[-1] + B @ u + drift)
    z = np.array(z)
    tips = z[:, tip]
    before = z[-1][n + tip.start:n + tip.stop]
    if bowl is not None:
        tips[:, 2] = bowl(np.hypot(tips[:, 0], tips[:, 1]))
        before = np.append(before[:2], bowl(np.hypot(*before[:2])))
    velocity = (tips[-1] - before) / dt
    return ThrowPlan(inputs, int(k), flight, tips, velocity, value, status,
                     time.perf_counter() - start, tried)


@dc.dataclass
class ThrowSettings:
    """The bin and the planner (units in the names).

    Attributes:
        ball: the ball and the tip magnet (the string is not used).
        bin_height_m: the rim's height (the mount is at z = 0).
        bin_radius_m: a landing this close to the bin's centre is in.
        horizon_steps: input steps of a plan.
        max_corrections: re-plans after a miss.
        settle_s: time at mid-range inputs before the throw.
        hold_s: how long the last input is held after the release.
    """

    ball: BallParams = dc.field(default_factory=BallParams)
    bin_height_m: float = -1.0
    bin_radius_m: float = 0.05
    horizon_steps: int = 36
    max_corrections: int = 6
    settle_s: float = 1.5
    hold_s: float = 2.0


@dc.dataclass
class ThrowTrial:
    """One throw: the arm, the Koopman model it plans on, the bin's centre (x, y), m.

    Attributes:
        tracking: a KoopmanLqrDesign to track each planned tip path with
            (``track_throw``); None runs the planned inputs open loop.
        bowl: the tip's reachable surface the plans take the tip's height from
            (``plan_throw``); None takes it from the model.
        open_loop_baseline: with ``tracking``, the first plan is also run open
            loop (``execute_throw``, same seed) into ``ThrowResult.open_loop``;
            that run does not steer the corrections.
    """

    arm: object
    markers: object
    model: object
    settings: ThrowSettings
    bin_xy: np.ndarray
    seed: int = 0
    label: str = ""
    tracking: object = None
    bowl: object = None
    open_loop_baseline: bool = False


@dc.dataclass
class ThrowExecution:
    """A plan run on the Drake arm.

    Attributes:
        landing: where the ball crossed the rim's height (x, y), m; None if it never did.
        tip: (N, 3) the tip during the plan.
        ball: (K, 6) the ball's state from the release on.
        release_velocity: the tip's velocity at the release (m/s).
    """

    landing: np.ndarray | None
    tip: np.ndarray
    ball: np.ndarray
    release_velocity: np.ndarray


@dc.dataclass
class ThrowAttempt:
    """One plan and its execution: planning time (s), IPOPT status, miss (m), paths, how far
    the tip's velocity at the release was from the plan's (m/s) and where the ball crossed
    the rim's height (x, y), m."""

    plan_s: float
    status: str
    error: float
    planned_tip: np.ndarray | None = None
    tip: np.ndarray | None = None
    ball: np.ndarray | None = None
    velocity_error_mps: float | None = None
    landing: np.ndarray | None = None


@dc.dataclass
class ThrowResult:
    """The outcome of a throw with its corrections.

    Attributes:
        success: the last landing lies within the bin's radius.
        reason: why not (empty on success).
        attempts: every plan executed, in order.
        iterations: corrections made.
        plan: the last plan (None if none was feasible).
        open_loop: the first plan run open loop instead (``ThrowTrial.open_loop_baseline``;
            else None).
    """

    label: str
    success: bool
    reason: str
    attempts: list[ThrowAttempt]
    iterations: int
    plan: ThrowPlan | None = None
    open_loop: ThrowAttempt | None = None

    def first_success(self, radius_m: float) -> bool:
        """The first attempt, before any correction, landed within ``radius_m``."""
        return bool(self.attempts) and self.attempts[0].error <= radius_m


def _settle(sim: ArmSimulation, arm, rate: float, settle_s: float) -> dict:
    mid = np.full(len(arm.muscles), np.mean(arm.duty_range))
    return sim.run(np.tile(mid, (int(settle_s * rate), 1)), rate)


def execute_throw(arm, markers, settings: ThrowSettings, plan: ThrowPlan, seed: int,
                  rate: float = 60.0, meshcat=None) -> ThrowExecution:
    """Runs ``plan`` open loop on the Drake arm holding the ball; returns where it came down."""
    # The string is 10 m long from the mount: slack, so only the magnet holds the ball.
    ball = dc.replace(settings.ball, string_length_cm=1000.0)
    station = MakeArmStation(ArmScenario(arm=arm.name, markers=markers, seed=seed, ball=ball,
                                         pivot_m=[0.0, 0.0, 0.0]), meshcat, arm=arm)
    sim = ArmSimulation(arm, markers, seed, station=station)
    release = sim.diagram.GetInputPort("release")
    release.FixValue(sim.context, [0.0])
    _settle(sim, arm, rate, settings.settle_s)
    set_ball(station, sim.context, sim.output("tip_state")[:3])
    # The settled arm and its sensor carry on: only the ball is new.
    sim.simulator.Initialize(InitializeParams(suppress_initialization_events=True))
    if meshcat is not None:
        station.visualizer.StartRecording()
    record = sim.run(plan.inputs, rate)
    release.FixValue(sim.context, [1.0])
    hold = np.tile(plan.inputs[-1], (int(settings.hold_s * rate), 1))
    path = [sim.output("ball_state")]
    for row in hold:
        sim.run(row[None], rate)
        path.append(sim.output("ball_state"))
        if path[-1][2] < settings.bin_height_m:
            break
    if meshcat is not None:
        station.visualizer.StopRecording()
        station.visualizer.PublishRecording()
    return ThrowExecution(_landing(np.array(path), settings.bin_height_m), record["tip"],
                          np.array(path), record["tip_velocity"][-1])


def _landing(path: np.ndarray, height: float) -> np.ndarray | None:
    """Where the ball's sampled path first crossed ``height`` going down, (x, y); else None."""
    below = np.nonzero(path[:, 2] < height)[0]
    if not below.size or below[0] == 0:
        return None
    a, b = path[below[0] - 1], path[below[0]]
    w = (a[2] - height) / (a[2] - b[2])
    return (a + w * (b - a))[:2]


def track_throw(arm, markers, design, settings: ThrowSettings, plan: ThrowPlan,
                seed: int, meshcat=None) -> ThrowExecution:
    """Runs ``plan`` by tracking its planned tip path with Koopman-LQR (``design``).

    The arm settles on the plan's first tip point under the controller, the
    ball is put in the magnet, each planned tip point is the reference for
    one period, the magnet lets go after the release step and the last point
    is held until the ball comes down to the rim (or ``hold_s`` passes).
    With ``meshcat``, the throw (from the ball's placing on) is recorded there.
    """
    # A 10 m string from the mount stays slack: only the magnet holds the ball.
    ball = dc.replace(settings.ball, string_length_cm=1000.0)
    loop = ArmLoop(arm, markers, design, seed, meshcat, ball=ball, pivot=[0.0, 0.0, 0.0])
    rate = 1.0 / design.model.dt
    settle = np.tile(plan.tip[0], (int(settings.settle_s * rate), 1))
    # Far to the side while the arm settles, the ball falls clear of the tip's magnet.
    loop.set_ball([5.0, 0.0, 0.0])
    loop.run(settle)
    loop.set_ball(loop.output("tip_state")[:3])
    if meshcat is not None:
        loop.visualizer.StartRecording()
    record = loop.run(plan.tip[1:])
    hold = np.tile(plan.tip[-1], (int(settings.hold_s * rate), 1))
    path = [loop.output("ball_state")]
    for row in hold:
        loop.run(row[None], release=[1.0])
        path.append(loop.output("ball_state"))
        if path[-1][2] < settings.bin_height_m:
            break
    if meshcat is not None:
        loop.visualizer.StopRecording()
        loop.visualizer.PublishRecording()
    path = np.array(path)
    return ThrowExecution(_landing(path, settings.bin_height_m), record.tip, path,
                          record.tip_velocity[-1])


def next_aim(bin_xy, aim, landing, previous=None) -> np.ndarray:
    """The aim of the next throw after one aimed at ``aim`` landed at ``landing`` (x, y), m.

    The aim moves by the miss over the landing gain, how far the landing moved
    per metre the aim moved between the last two throws (a secant; 1 for the
    first correction). ``previous`` is (aim, landing) of the throw before.
    """
    aim, landing = np.asarray(aim, float), np.asarray(landing, float)
    gain = 1.0
    if previous is not None:
        shifted = np.linalg.norm(aim - previous[0])
        if shifted > 0:
            # A model that underrates the arm's speed gives a gain above 1, and capping
            # it at 1 would overshoot every correction by the excess; the bounds only keep
            # one noisy secant from flinging the aim (low) or freezing it (high).
            gain = float(np.clip(np.linalg.norm(landing - previous[1]) / shifted, 0.2, 5.0))
    return aim + (np.asarray(bin_xy, float) - landing) / gain


def _attempt(plan: ThrowPlan, result: ThrowExecution, bin_xy) -> ThrowAttempt:
    """The attempt record of ``plan`` run as ``result``, against the bin at ``bin_xy``."""
    if result.landing is None:
        return ThrowAttempt(plan.seconds, plan.status, np.inf, plan.tip, result.tip,
                            result.ball)
    return ThrowAttempt(plan.seconds, plan.status,
                        float(np.linalg.norm(np.asarray(bin_xy) - result.landing)), plan.tip,
                        result.tip, result.ball,
                        float(np.linalg.norm(result.release_velocity - plan.tip_velocity)),
                        result.landing)


def run_throw(trial: ThrowTrial) -> ThrowResult:
    """Plan on the Koopman model, run on the Drake arm, correct the aim by the miss."""
    s = trial.settings
    rate = 1.0 / trial.model.dt
    rest = _settle(ArmSimulation(trial.arm, trial.markers, trial.seed), trial.arm, rate,
                   s.settle_s)["markers"]
    d = trial.model.observables.delays
    z0 = trial.model.observables.lift_history(rest[-(d + 1):])
    aim = np.asarray(trial.bin_xy, float).copy()
    attempts = []
    previous, open_loop = None, None
    for iteration in range(s.max_corrections + 1):
        try:
            plan = plan_throw(trial.model, z0, aim, s.bin_height_m, s.horizon_steps,
                              trial.arm.duty_range,
                              ball_offset_m=held_ball_offset(trial.arm, s.ball),
                              bowl=trial.bowl, at_rest=True)
        except ValueError as err:
            return ThrowResult(trial.label, False, str(err), attempts, iteration,
                               open_loop=open_loop)
        if trial.tracking is None:
            result = execute_throw(trial.arm, trial.markers, s, plan, trial.seed, rate)
        else:
            result = track_throw(trial.arm, trial.markers, trial.tracking, s, plan, trial.seed)
            if iteration == 0 and trial.open_loop_baseline:
                open_loop = _attempt(plan, execute_throw(trial.arm, trial.markers, s, plan,
                                                         trial.seed, rate), trial.bin_xy)
        attempts.append(_attempt(plan, result, trial.bin_xy))
        if result.landing is None:
            return ThrowResult(trial.label, False, "the ball never came down to the bin's rim",
                               attempts, iteration, open_loop=open_loop)
        if attempts[-1].error <= s.bin_radius_m:
            return ThrowResult(trial.label, True, "", attempts, iteration, plan, open_loop)
        aim, previous = (next_aim(trial.bin_xy, aim, result.landing, previous),
                         (aim, result.landing))
    return ThrowResult(trial.label, False, f"still {1000 * attempts[-1].error:.0f} mm off "
                       f"after {s.max_corrections} corrections", attempts, s.max_corrections,
                       plan, open_loop)


def throw_trials(arm, markers, model, settings: ThrowSettings, bins, trials: int,
                 rng: np.random.Generator, tracking=None, prefix: str = "bin",
                 numbers=None, bowl=None, open_loop_baseline: bool = False
                 ) -> list[ThrowTrial]:
    """``trials`` throws into each fixed bin (labels ``bin1[i]``, ``bin2[i]``, ...).

    The bins do not move between trials; each trial draws its noise seed from
    ``rng``. With ``tracking`` (a KoopmanLqrDesign) the plans are tracked
    in closed loop, and with ``open_loop_baseline`` too each first plan is
    also run open loop (``ThrowTrial``); ``prefix`` starts the labels and
    ``numbers`` numbers the bins in them (default 1, 2, ...); ``bowl`` is the
    tip's reachable surface the plans take the tip's height from (``plan_throw``).
    """
    if open_loop_baseline and tracking is None:
        raise ValueError("open_loop_baseline needs tracking: an open-loop throw is its own "
                         "baseline")
    numbers = list(range(1, len(bins) + 1)) if numbers is None else list(numbers)
    if len(numbers) != len(bins):
        raise ValueError(f"numbers must number each of the {len(bins)} bins, got {numbers}")
    jobs = []
    for b, centre in zip(numbers, bins):
        for i in range(trials):
            jobs.append(ThrowTrial(arm, markers, model, settings, np.asarray(centre, float),
                                   int(rng.integers(2**31)), f"{prefix}{b}[{i}]", tracking,
                                   bowl, open_loop_baseline))
    return jobs


@dc.dataclass
class ThrowSummary:
    """The success measures of a batch of throws.

    Attributes:
        trials: throws in the batch.
        success_rate: share landed in the bin (NaN for an empty batch).
        failures: the distinct reasons of the misses, sorted.
        landing_errors_m: each throw's last miss (m), one per throw; inf for a throw
            that never came down to the rim or made no plan, so a median over
            them counts those as the worst misses rather than dropping them.
        plan_s: wall time of every plan made (s).
        iterations: corrections of each successful throw.
        statuses: IPOPT's return statuses over all plans, sorted.
    """

    trials: int
    success_rate: float
    failures: list[str]
    landing_errors_m: list[float]
    plan_s: list[float]
    iterations: list[int]
    statuses: list[str]

    @property
    def never_landed(self) -> int:
        """Throws whose ball never came down to the rim (or that made no plan)."""
        return int(np.count_nonzero(~np.isfinite(self.landing_errors_m)))

    @property
    def median_landing_error_m(self) -> float:
        """Median miss over all throws (m): inf when more than half never landed,
        NaN for an empty batch."""
        return float(np.median(self.landing_errors_m)) if self.landing_errors_m else np.nan


def summarize_throws(results: list[ThrowResult]) -> ThrowSummary:
    """Success rate, misses, planning times and corrections of ``results``."""
    errors, plan_s, statuses = [], [], set()
    for r in results:
        errors.append(r.attempts[-1].error if r.attempts else np.inf)
        plan_s += [a.plan_s for a in r.attempts]
        statuses |= {a.status for a in r.attempts}
    return ThrowSummary(len(results), float(np.mean([r.success for r in results])),
                        sorted({r.reason for r in results if not r.success}),
                        [float(e) if np.isfinite(e) else np.inf for e in errors], plan_s,
                        [r.iterations for r in results if r.success], sorted(statuses))


def bin_rim(centre_xy, radius_m: float, height_m: float, points: int = 49) -> np.ndarray:
    """(points, 3) closed circle of the bin's rim about ``centre_xy`` at ``height_m`` (m)."""
    if radius_m <= 0:
        raise ValueError(f"radius_m must be > 0 m, got {radius_m}")
    angle = np.linspace(0, 2 * np.pi, points)
    return np.column_stack([centre_xy[0] + radius_m * np.cos(angle),
                            centre_xy[1] + radius_m * np.sin(angle),
                            np.full_like(angle, height_m)])
