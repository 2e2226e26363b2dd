"""The arm's tasks (Ch. 4, Sec. 4.3): closed loop, references, catching and throwing.

- ``design_arm_controller``: Koopman-LQR (with its tip bowl) from training records;
  ``design_arm_controllers`` for a sweep of parameter sets;
- ``ArmLoop``, ``LoopRecord``, ``LoopRun``, ``run_loop``, ``run_loops``: the
  station in closed loop, one run or many in worker processes;
- ``circle``, ``pointing``, ``moving_path``: tip references on the bowl;
  ``settled_reach``: how far from its axis the arm reached in training;
  ``workspace_tour``: held targets from the least to the most bent settled
  training pose;
- measures of runs (``evaluation``): ``run_circle_grids`` -> ``CircleGrid``
  of ``CircleRun``s (RMS per circle, worst cases, peak tip motion
  ``TipMotion``, tip angle, LQR share),
  ``pointing_error`` -> ``PointingError`` and ``fewest_within`` (steady
  error and jitter at held targets), ``run_pointing_sweep`` ->
  ``PointingSweep`` (against delays and training minutes), ``impulse_train`` ->
  ``ImpulseTrain`` and ``impulse_recovery`` -> ``ImpulseRecovery``
  (disturbance recovery), ``contact_fraction`` and
  ``path_speed`` (moving targets), ``workspace_holds`` -> ``WorkspaceHolds``
  (held tip angle and error across the workspace), ``yz_rms_mm`` (Fig. A.3),
  ``rms_error``, ``worst_case`` (diverged
  runs count) and ``rises_with``;
- catching: ``estimate_pendulum`` (``PendulumEstimate``: the pivot, string
  length and ball state from noisy ball positions), ``predict_pendulum``,
  ``intercept`` and the supervisor ``run_catch`` (``CatchSettings``,
  ``CatchTrial`` -> ``CatchResult``, intercept or static-hold baseline, a
  catch judged by ``longest_hold``); batches of random swings
  (``SwingSpread``, ``random_swing``, ``catch_trials``) and their measures
  (``summarize_catches`` -> ``CatchSummary``);
- throwing: ``flight_time``, ``landing_point``, the reach bound
  (``ballistic_reach``, ``reach_bound`` -> ``ReachBound``), the CasADi planner
  ``plan_throw``, ``execute_throw`` (open loop), ``track_throw`` (Koopman-LQR),
  ``next_aim`` (the correction) and ``run_throw`` (``ThrowSettings``,
  ``ThrowTrial`` -> ``ThrowResult``); batches (``throw_trials``), their
  measures (``summarize_throws`` -> ``ThrowSummary``) and the bin's rim
  (``bin_rim``);
- Meshcat replays framed on the arm with their paths drawn: ``replay_tracking``,
  ``replay_catch``, ``replay_throw``.
"""

from controllers.arm_tasks.catch import (
    CatchResult,
    CatchSettings,
    CatchSummary,
    CatchTrial,
    SwingSpread,
    catch_trials,
    intercept,
    longest_hold,
    random_swing,
    run_catch,
    summarize_catches,
)
from controllers.arm_tasks.design import design_arm_controller, design_arm_controllers
from controllers.arm_tasks.evaluation import (
    CircleGrid,
    CircleRun,
    ImpulseRecovery,
    ImpulseTrain,
    PointingError,
    PointingSweep,
    TipMotion,
    WorkspaceHolds,
    contact_fraction,
    fewest_within,
    impulse_recovery,
    impulse_train,
    path_speed,
    pointing_error,
    rises_with,
    rms_error,
    run_circle_grids,
    run_pointing_sweep,
    workspace_holds,
    worst_case,
    yz_rms_mm,
)
from controllers.arm_tasks.loop import ArmLoop, LoopRecord, LoopRun, run_loop, run_loops
from controllers.arm_tasks.pendulum_fit import (
    PendulumEstimate,
    estimate_pendulum,
    predict_pendulum,
)
from controllers.arm_tasks.references import (
    circle,
    moving_path,
    pointing,
    settled_reach,
    workspace_tour,
)
from controllers.arm_tasks.replay import replay_catch, replay_throw, replay_tracking
from controllers.arm_tasks.throw import (
    ReachBound,
    ThrowAttempt,
    ThrowExecution,
    ThrowPlan,
    ThrowResult,
    ThrowSettings,
    ThrowSummary,
    ThrowTrial,
    ballistic_reach,
    bin_rim,
    execute_throw,
    flight_time,
    landing_point,
    next_aim,
    plan_throw,
    reach_bound,
    run_throw,
    summarize_throws,
    throw_trials,
    track_throw,
)

__all__ = [
    "design_arm_controller", "design_arm_controllers",
    "CircleGrid", "CircleRun", "ImpulseRecovery", "ImpulseTrain", "PointingError",
    "PointingSweep", "TipMotion", "contact_fraction", "fewest_within", "impulse_recovery",
    "impulse_train", "path_speed", "pointing_error", "rises_with", "rms_error",
    "run_circle_grids", "run_pointing_sweep", "worst_case", "WorkspaceHolds",
    "workspace_holds", "yz_rms_mm",
    "ArmLoop", "LoopRecord", "LoopRun", "run_loop", "run_loops",
    "circle", "moving_path", "pointing", "settled_reach", "workspace_tour",
    "CatchResult", "CatchSettings", "CatchSummary", "CatchTrial", "SwingSpread", "catch_trials",
    "intercept", "longest_hold", "predict_pendulum", "random_swing", "run_catch",
    "summarize_catches",
    "PendulumEstimate", "estimate_pendulum",
    "ReachBound", "ThrowAttempt", "ThrowExecution", "ThrowPlan", "ThrowResult", "ThrowSettings",
    "ThrowSummary", "ThrowTrial", "ballistic_reach", "bin_rim", "execute_throw", "flight_time",
    "landing_point", "next_aim", "plan_throw", "reach_bound", "run_throw", "summarize_throws",
    "throw_trials", "track_throw",
    "replay_catch", "replay_throw", "replay_tracking",
]
