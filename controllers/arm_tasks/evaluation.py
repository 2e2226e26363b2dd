"""Measures of closed-loop arm runs: circle tracking, held targets, impulses, moving targets.

Every measure takes ``LoopRecord``s and their references (m, world frame, at
the controller's rate) and returns plain numbers or small dataclasses. A
diverged run (``record.diverged``) scores NaN, and worst cases over several
runs count it as a failure instead of dropping it (``worst_case``).
``run_circle_grids`` and ``run_pointing_sweep`` also make the runs they
measure (in worker processes, one noise seed per run from the caller's
generator).
"""

import dataclasses as dc

import numpy as np

from controllers.arm_tasks.design import design_arm_controllers
from controllers.arm_tasks.loop import LoopRecord, LoopRun, run_loops
from controllers.arm_tasks.references import circle
from plants.arm.sensors import tip_tangent_angle_deg


def worst_case(values) -> tuple[float | None, int]:
    """(largest value, 0), or (None, how many diverged) when any value is NaN (a diverged run).

    Raises:
        ValueError: if ``values`` is empty.
    """
    values = np.asarray(list(values), dtype=float)
    if values.size == 0:
        raise ValueError("values must hold at least one run, got none")
    diverged = int(np.isnan(values).sum())
    if diverged:
        return None, diverged
    return float(values.max()), 0


def rms_error(record: LoopRecord, reference: np.ndarray, mask: np.ndarray) -> float:
    """RMS 3-D distance (m) of the tip from ``reference`` over the ``mask``ed samples; NaN if
    the run diverged."""
    if record.diverged:
        return float("nan")
    e = np.linalg.norm(record.tip[mask] - reference[mask], axis=1)
    return float(np.sqrt(np.mean(e**2)))


@dc.dataclass
class CircleRun:
    """One circle of a grid: its size, reference, scored samples and record.

    Attributes:
        radius_mm, frequency_hz: the circle.
        reference: (T, 3) tip reference (m); mask: (T,) the circling samples.
        record: the closed-loop run.
    """

    radius_mm: float
    frequency_hz: float
    reference: np.ndarray
    mask: np.ndarray
    record: LoopRecord

    @property
    def rms_m(self) -> float:
        """RMS tip error while circling (m; NaN if diverged)."""
        return rms_error(self.record, self.reference, self.mask)

    @property
    def rms_pct_radius(self) -> float:
        """RMS tip error while circling, % of the radius (NaN if diverged)."""
        return 100 * self.rms_m / (self.radius_mm / 1000)


@dc.dataclass
class TipMotion:
    """Peak tip speed (m/s) and acceleration (m/s^2) of one run while it is scored."""

    peak_speed_mps: float
    peak_accel_mps2: float


@dc.dataclass
class CircleGrid:
    """Circle runs of one controller by (radius (mm), frequency (Hz)), in grid order."""

    runs: dict[tuple[float, float], CircleRun]

    @property
    def radii_mm(self) -> list[float]:
        return list(dict.fromkeys(R for R, _ in self.runs))

    @property
    def frequencies_hz(self) -> list[float]:
        return list(dict.fromkeys(f for _, f in self.runs))

    def pct_radius(self) -> dict[tuple[float, float], float]:
        """RMS error per cell, % of the radius (NaN: diverged)."""
        return {k: run.rms_pct_radius for k, run in self.runs.items()}

    def rms_mm(self) -> dict[str, float]:
        """RMS error per cell (mm, two decimals) keyed ``"<R>mm_<f>Hz"``."""
        return {f"{R:g}mm_{f:g}Hz": round(1000 * run.rms_m, 2)
                for (R, f), run in self.runs.items()}

    def worst_pct_radius(self) -> tuple[float | None, int]:
        """``worst_case`` of the RMS error in % of the radius over the grid."""
        return worst_case(self.pct_radius().values())

    def fastest(self) -> CircleRun:
        """The largest circle at the highest frequency."""
        return self.runs[(max(self.radii_mm), max(self.frequencies_hz))]

    def peak_motion(self, dt: float) -> TipMotion | None:
        """Peak tip speed and acceleration (finite differences over ``dt``, s) on the fastest
        circle while circling; None if it diverged."""
        run = self.fastest()
        if run.record.diverged:
            return None
        velocity = run.record.tip_velocity[run.mask]
        speed = np.linalg.norm(velocity, axis=1)
        accel = np.linalg.norm(np.diff(velocity, axis=0), axis=1) / dt
        return TipMotion(float(speed.max()), float(accel.max()))

    def worst_tip_angle_deg(self) -> tuple[float | None, int]:
        """``worst_case`` of the largest tip angle (deg, from the last two markers) per cell."""
        return worst_case(tip_tangent_angle_deg(run.record.markers[run.mask]).max()
                          if not run.record.diverged else np.nan for run in self.runs.values())

    def lqr_share(self) -> list[float]:
        """Per frequency: the mean over radii of the RMS dynamic (LQR) input while circling.

        Diverged runs are left out; a frequency with none left is NaN.
        """
        shares = []
        for f in self.frequencies_hz:
            dyn = [np.sqrt(np.mean(run.record.u_dynamic[run.mask] ** 2))
                   for R in self.radii_mm if not (run := self.runs[(R, f)]).record.diverged]
            shares.append(float(np.mean(dyn)) if dyn else np.nan)
        return shares


def rises_with(x, y) -> bool:
    """True if ``y`` ends above where it starts and correlates positively with ``x``."""
    return bool(len(y) > 1 and y[-1] > y[0] and np.corrcoef(x, y)[0, 1] > 0)


def run_circle_grids(arm, markers, designs: dict, bowl, cells, rate_hz: float, hold_s: float,
                     min_s: float, rng: np.random.Generator,
                     desc: str = "circle grid", tip_map=None) -> dict[str, CircleGrid]:
    """Every controller of ``designs`` on every circle of ``cells``, in worker processes.

    Args:
        arm, markers: the plant and its sensor.
        designs: controller name -> KoopmanLqrDesign.
        bowl: the arm's reachable surface z(r), which places the circles.
        cells: (radius (mm), frequency (Hz)) of each circle.
        rate_hz, hold_s, min_s: see ``references.circle``.
        rng: draws each run's noise seed, controller by controller, cell by cell.
        desc: the progress label.
        tip_map: optional tip -> tip-marker map of the references (``ArmLoop``).

    Returns:
        controller name -> its CircleGrid.
    """
    refs = [circle(bowl, R / 1000, f, rate_hz, hold_s, min_s) for R, f in cells]
    jobs = [LoopRun(arm, markers, d, ref, None, int(rng.integers(2**31)), tip_map=tip_map)
            for d in designs.values() for ref, _ in refs]
    records = iter(run_loops(jobs, desc=desc))
    return {name: CircleGrid({(R, f): CircleRun(R, f, ref, mask, next(records))
                              for (R, f), (ref, mask) in zip(cells, refs)})
            for name in designs}


@dc.dataclass
class PointingError:
    """How well a run holds a sequence of static targets.

    Attributes:
        steady_m: mean tip error over each target's last second (m).
        jitter_m: worst RMS distance of the tip from its own mean over a target's
            last second (m).
        held: the jitter stays below the hold threshold at every target.
    """

    steady_m: float
    jitter_m: float
    held: bool


def pointing_error(record: LoopRecord, reference: np.ndarray, last: np.ndarray, targets: int,
                   hold_jitter_m: float) -> PointingError:
    """Steady error and jitter of a ``references.pointing`` run (NaN, NaN, False if diverged).

    Args:
        record: the run; reference: its (T, 3) reference (m).
        last: (T,) mask of each target's last second; targets: how many targets.
        hold_jitter_m: the run holds the arm if every target's jitter is below this (m).
    """
    if record.diverged:
        return PointingError(float("nan"), float("nan"), False)
    tips = record.tip[last].reshape(targets, -1, 3)
    error = np.linalg.norm(tips - reference[last].reshape(tips.shape), axis=2).mean()
    jitter = np.sqrt(((tips - tips.mean(axis=1, keepdims=True)) ** 2).sum(axis=2).mean(
        axis=1)).max()
    return PointingError(float(error), float(jitter), bool(jitter < hold_jitter_m))


def fewest_within(errors: dict, margin: float = 0.1):
    """The first key (in order) whose held steady error is within ``margin`` of the best.

    Args:
        errors: setting (e.g. delays, training minutes) -> PointingError, smallest first.
        margin: allowed excess over the best held error, as a fraction.

    Returns:
        That key, or None if no setting held the arm.
    """
    values = np.array([e.steady_m if e.held else np.inf for e in errors.values()])
    if not np.isfinite(values).any():
        return None
    best = (1.0 + margin) * values.min()
    return next(k for k, v in zip(errors, values) if np.isfinite(v) and v <= best)


@dc.dataclass
class PointingSweep:
    """Closed-loop pointing against the design's delays and training minutes (Fig. 4.13B).

    Attributes:
        delays: delays -> PointingError, at the base design's training minutes.
        minutes: training minutes -> PointingError (ascending), at the base delays.
    A setting whose design the data cannot give scores (NaN, NaN, not held).
    """

    delays: dict[int, PointingError]
    minutes: dict[float, PointingError]


def run_pointing_sweep(arm, markers, records, base, delays, minutes, reference: np.ndarray,
                       last: np.ndarray, targets: int, hold_jitter_m: float, rate_hz: float,
                       rng: np.random.Generator, desc: str = "delays x minutes") -> PointingSweep:
    """Designs with each of ``delays`` and of ``minutes``, each run on a pointing reference.

    Args:
        arm, markers, records: the plant, its sensor and its training records.
        base: the KoopmanLqrParams varied one field at a time.
        delays: delay counts to try; minutes: training minutes to try (the base's own
            minutes are always among them).
        reference, last, targets: a ``references.pointing`` reference, its scored mask
            and its target count.
        hold_jitter_m: see ``pointing_error``.
        rng: draws each run's noise seed, in the order delays, then minutes.
    """
    combos = [(d, base.training_minutes) for d in delays]
    combos += [(base.delays, m) for m in minutes if m != base.training_minutes]
    designs = design_arm_controllers(arm, records, [dc.replace(base, delays=d,
                                                               training_minutes=m)
                                                    for d, m in combos], rate_hz)
    runs = iter(run_loops([LoopRun(arm, markers, d, reference, None, int(rng.integers(2**31)))
                           for d in designs if d is not None], desc=desc))
    failed = PointingError(float("nan"), float("nan"), False)
    result = {combo: pointing_error(next(runs), reference, last, targets, hold_jitter_m)
              if d is not None else failed for combo, d in zip(combos, designs)}
    return PointingSweep(
        {d: result[(d, base.training_minutes)] for d in delays},
        {m: result[(base.delays, m)] for m in sorted(set(minutes) | {base.training_minutes})
         if (base.delays, m) in result})


@dc.dataclass
class ImpulseTrain:
    """Tip impulses under a static reference.

    Attributes:
        force: (T, 3) external tip force (N) at the controller's rate.
        starts: the sample at which each impulse starts.
        span: samples each impulse lasts; gap: samples between impulse starts.
    """

    force: np.ndarray
    starts: list[int]
    span: int
    gap: int


def impulse_train(rate_hz: float, gap_s: float, width_s: float, force_n: float,
                  directions=((1.0, 0, 0), (0, 1.0, 0), (-1.0, 0, 0))) -> ImpulseTrain:
    """One impulse of ``force_n`` (N) for ``width_s`` along each direction, ``gap_s`` apart.

    The first starts after one gap, and one gap follows the last.
    """
    if width_s >= gap_s:
        raise ValueError(f"width_s must be shorter than gap_s ({gap_s:g} s), got {width_s:g}")
    directions = np.asarray(directions, dtype=float)
    T = int(round(((len(directions) + 1) * gap_s) * rate_hz))
    force = np.zeros((T, 3))
    starts = [int(round(k * gap_s * rate_hz)) for k in range(1, len(directions) + 1)]
    span = max(1, int(round(width_s * rate_hz)))
    for s, direction in zip(starts, directions):
        force[s:s + span] = force_n * direction
    return ImpulseTrain(force, starts, span, int(round(gap_s * rate_hz)))


@dc.dataclass
class ImpulseRecovery:
    """The loop's answer to an ImpulseTrain.

    Attributes:
        error: (T,) tip distance from the reference (m).
        recovery_s: per impulse, time after its end until the tip stays within tolerance.
        dynamic_rms: per impulse, RMS of the dynamic (LQR) input while recovering (duty).
        static_rms_change: per impulse, RMS change of the static input from its start (duty).
    """

    error: np.ndarray
    recovery_s: list[float]
    dynamic_rms: list[float]
    static_rms_change: list[float]


def impulse_recovery(record: LoopRecord, reference: np.ndarray, train: ImpulseTrain,
                     tolerance_m: float, dt: float) -> ImpulseRecovery:
    """Recovery times and the effort split after each impulse of ``train`` (dt: period, s).

    Raises:
        ValueError: if the run diverged.
    """
    if record.diverged:
        raise ValueError(f"the run diverged: {record.error}")
    error = np.linalg.norm(record.tip - reference, axis=1)
    T = len(error)
    recovery, dyn, stat = [], [], []
    for s in train.starts:
        end = s + train.span
        window = slice(end, min(T, end + train.gap - train.span))
        outside = np.nonzero(error[window] > tolerance_m)[0]
        recovery.append((outside[-1] + 1 if outside.size else 0) * dt)
        dyn.append(np.sqrt(np.mean(record.u_dynamic[window] ** 2)))
        stat.append(np.sqrt(np.mean((record.u_static[window] - record.u_static[0]) ** 2)))
    return ImpulseRecovery(error, recovery, dyn, stat)


def contact_fraction(record: LoopRecord, reference: np.ndarray, radius_m: float,
                     skip: int = 0) -> float:
    """Share of samples after the first ``skip`` with the tip within ``radius_m`` (m) of the
    reference (NaN if the run diverged)."""
    if record.diverged:
        return float("nan")
    error = np.linalg.norm(record.tip[skip:] - reference[skip:], axis=1)
    return float(np.mean(error < radius_m))


def path_speed(reference: np.ndarray, dt: float) -> np.ndarray:
    """(T - 1,) speed (m/s) of a sampled path, by differences over ``dt`` (s)."""
    return np.linalg.norm(np.diff(reference, axis=0), axis=1) / dt


@dc.dataclass
class WorkspaceHolds:
    """The closed loop at held targets across the workspace (``references.workspace_tour``).

    Attributes:
        target_angle_deg: (K,) each target's tip angle in training (deg).
        angle_deg: (K,) the closed loop's mean tip angle (last two markers) over
            each hold's last second (deg).
        error_m: (K,) the mean tip distance from the target over that second (m).
    """

    target_angle_deg: np.ndarray
    angle_deg: np.ndarray
    error_m: np.ndarray

    def max_deflection_deg(self, tolerance_m: float) -> float:
        """The largest held tip angle at a target reached within ``tolerance_m`` (0 if none)."""
        reached = self.error_m <= tolerance_m
        return float(self.angle_deg[reached].max()) if reached.any() else 0.0


def workspace_holds(record: LoopRecord, reference: np.ndarray, last: np.ndarray,
                    target_angle_deg) -> WorkspaceHolds:
    """Per target of a workspace tour: the held tip angle and error (NaN if the run diverged).

    Args:
        record: the closed-loop run; reference, last: the tour's reference and
            mask (``workspace_tour``); target_angle_deg: its target angles.
    """
    target_angle_deg = np.asarray(target_angle_deg, dtype=float)
    k = len(target_angle_deg)
    if record.diverged:
        nan = np.full(k, np.nan)
        return WorkspaceHolds(target_angle_deg, nan, nan.copy())
    index = np.nonzero(last)[0].reshape(k, -1)
    angle = tip_tangent_angle_deg(record.markers)
    error = np.linalg.norm(record.tip - reference, axis=1)
    return WorkspaceHolds(target_angle_deg, angle[index].mean(axis=1),
                          error[index].mean(axis=1))


def yz_rms_mm(run: CircleRun) -> tuple[float, float]:
    """RMS error (mm) of the tip's y and of its z while circling (Fig. A.3); NaN if diverged."""
    if run.record.diverged:
        return float("nan"), float("nan")
    e = run.record.tip[run.mask] - run.reference[run.mask]
    return (float(1000 * np.sqrt(np.mean(e[:, 1] ** 2))),
            float(1000 * np.sqrt(np.mean(e[:, 2] ** 2))))


def model_plant_tips(design, reference: np.ndarray, x0: np.ndarray, tip_map=None) -> np.ndarray:
    """The controller's law of eq. 4.31 run on its own Koopman model as the plant.

    What the controller believes it achieves: the lifted state starts as
    ``x0`` held forever and moves by z+ = A z + B u under the clipped input
    the controller computes from it (no noise), with the reference lifted as
    in ``KoopmanLqrController``.

    Args:
        design: the KoopmanLqrDesign.
        reference: (T, 3) tip reference (m).
        x0: (n,) the marker state at the start.
        tip_map: optional tip -> tip-marker map of the reference (``ArmLoop``).

    Returns:
        (T, 3) the model's tip marker after each period.
    """
    if design.params.integral_weight > 0:
        raise ValueError(f"model_plant_tips runs the law without integral action; the design "
                         f"has integral_weight = {design.params.integral_weight}")
    model = design.model
    n, m, d = model.state_dim, model.lifted_dim, model.observables.delays
    tip = design.reference_map.tip
    low, high = design.params.duty_range
    targets = np.asarray(reference, float) if tip_map is None else tip_map(reference)
    z = np.tile(np.asarray(x0, float), d + 1)
    z_ref = np.tile(design.reference_map(targets[0]), d + 1)
    tips = np.empty((len(targets), 3))
    for k, target in enumerate(targets):
        x_ref = design.reference_map(target)
        settled = np.tile(x_ref, d + 1)
        z_ref = (np.concatenate([x_ref, z_ref[:m - n]])
                 if design.params.reference == "history" else settled)
        u = np.clip(design.G @ settled - design.K @ (z - z_ref), low, high)
        z = model.A @ z + model.B @ u
        tips[k] = z[:n][tip]
    return tips


def prediction_error_mm(model, record: LoopRecord, horizon: int, stride: int = 3) -> float:
    """RMS tip-marker error (mm) of the model's ``horizon``-step predictions along a run.

    From every ``stride``-th sample's measured lift the model runs ``horizon``
    periods under the run's own commands; NaN if the run diverged.
    """
    if record.diverged:
        return float("nan")
    if horizon < 1:
        raise ValueError(f"horizon must be >= 1, got {horizon}")
    n, d = model.state_dim, model.observables.delays
    lifted = model.lift(record.markers)
    starts = np.arange(0, len(lifted) - horizon, stride)
    if starts.size == 0:
        raise ValueError(f"a run of {len(record.markers)} samples is too short for "
                         f"{horizon}-step predictions with {d} delays")
    z = lifted[starts]
    for j in range(horizon):
        # The command computed at sample s + d acts over the period after it.
        z = model.step(z, record.duty[starts + d + j])
    truth = record.markers[starts + d + horizon][:, n - 3:n]
    error = np.linalg.norm(z[:, n - 3:n] - truth, axis=1)
    return float(1000 * np.sqrt(np.mean(error**2)))


def steady_move_angle_deg(model, tip: slice, duty_a, duty_b, marker_a, marker_b) -> float:
    """Angle (deg) between the model's and the plant's steady move of the tip marker.

    The plant's move is measured: its tip marker at rest under ``duty_b``
    minus at rest under ``duty_a``. The model's is its steady gain
    C (I - A)^-1 B applied to the same change of command. The controller's
    feedback corrects a tip error along the model's direction, so where the
    angle exceeds 90 deg it moves the tip away from a target it means to
    approach.

    Args:
        model: a KoopmanModel (z+ = A z + B u, the markers first in z).
        tip: the tip marker's coordinates in the marker state.
        duty_a, duty_b: the two held commands (p,).
        marker_a, marker_b: the plant's tip marker at rest under each (3,) (m).

    Raises:
        ValueError: if the model has no steady state (I - A singular) or
            either move is zero.
    """
    n = model.state_dim
    change = np.asarray(duty_b, float) - np.asarray(duty_a, float)
    try:
        gain = np.linalg.solve(np.eye(model.lifted_dim) - model.A, model.B)
    except np.linalg.LinAlgError as err:
        raise ValueError(f"the model has no steady state (I - A is singular): {err}") from err
    predicted = gain[:n][tip] @ change
    measured = np.asarray(marker_b, float) - np.asarray(marker_a, float)
    norms = np.linalg.norm(predicted) * np.linalg.norm(measured)
    if not norms > 0:
        raise ValueError(f"both moves must be nonzero, got the model's {predicted} and the "
                         f"plant's {measured} for the command change {change}")
    return float(np.degrees(np.arccos(np.clip(predicted @ measured / norms, -1.0, 1.0))))
