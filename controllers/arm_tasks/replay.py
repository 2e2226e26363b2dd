"""Meshcat replays of the arm's tasks, framed on the arm with their paths drawn beside it.

Each function records one run into a given Meshcat (the caller saves it,
e.g. with ``meshcat.StaticHtml()``) and returns the run's result. Colours:
reference in blue, tip in red (tracking) or blue (catching), ball in orange,
the bin's rim in green.
"""

import numpy as np

from controllers.arm_tasks.catch import CatchResult, CatchTrial, run_catch
from controllers.arm_tasks.loop import ArmLoop, LoopRecord
from controllers.arm_tasks.throw import (
    ThrowExecution,
    ThrowPlan,
    ThrowSettings,
    bin_rim,
    execute_throw,
    track_throw,
)
from plants.arm.station import DrawPath, DrawPoint, SetArmCamera

BALL_RGBA = (1.0, 0.55, 0.0, 1.0)


def replay_tracking(meshcat, arm, markers, design, reference: np.ndarray, seed: int = 0,
                    periods: int | None = None) -> tuple[LoopRecord, ArmLoop]:
    """Runs the closed loop under ``reference`` ((T, 3), m) recorded into ``meshcat``.

    The whole reference is drawn; with ``periods``, only its first ``periods``
    rows are run.

    Returns:
        (the run's record, the loop, whose ``diagram`` can be drawn).
    """
    loop = ArmLoop(arm, markers, design, seed, meshcat=meshcat)
    SetArmCamera(meshcat, arm)
    DrawPath(meshcat, "reference", reference)
    loop.visualizer.StartRecording()
    record = loop.run(reference if periods is None else reference[:periods])
    loop.visualizer.StopRecording()
    loop.visualizer.PublishRecording()
    DrawPath(meshcat, "tip", record.tip, rgba=(0.9, 0.2, 0.1, 1.0), line_width=2.0)
    return record, loop


def replay_catch(meshcat, trial: CatchTrial) -> CatchResult:
    """One swing (``run_catch``) recorded into ``meshcat``, with its pivot, ball and tip paths."""
    SetArmCamera(meshcat, trial.arm)
    DrawPoint(meshcat, "pivot", trial.pivot, 0.01, (0.2, 0.2, 0.2, 1.0))
    result = run_catch(trial, meshcat)
    if result.ball is not None:
        DrawPath(meshcat, "ball", result.ball, rgba=BALL_RGBA)
        DrawPath(meshcat, "tip", result.tip, rgba=(0.1, 0.3, 0.9, 1.0), line_width=2.0)
    return result


def replay_throw(meshcat, arm, markers, settings: ThrowSettings, plan: ThrowPlan, bin_xy,
                 seed: int = 0, rate: float = 60.0, design=None) -> ThrowExecution:
    """``plan`` recorded into ``meshcat``, with the rim of the bin at ``bin_xy`` (m) and the
    ball's flight: tracked by the Koopman-LQR ``design`` (``track_throw``, the study's
    execution) when one is given, else run open loop at ``rate`` (``execute_throw``)."""
    SetArmCamera(meshcat, arm)
    DrawPath(meshcat, "bin", bin_rim(bin_xy, settings.bin_radius_m, settings.bin_height_m),
             rgba=(0.1, 0.6, 0.2, 1.0), line_width=4.0)
    if design is None:
        execution = execute_throw(arm, markers, settings, plan, seed, rate, meshcat)
    else:
        execution = track_throw(arm, markers, design, settings, plan, seed, meshcat)
    DrawPath(meshcat, "ball", execution.ball[:, :3], rgba=BALL_RGBA)
    return execution
