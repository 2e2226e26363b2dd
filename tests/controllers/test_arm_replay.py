"""The replays draw their paths beside the arm; the runs themselves are stand-ins here."""

import numpy as np
import pytest
from pydrake.geometry import Meshcat

import controllers.arm_tasks.replay as replay
from controllers.arm_tasks import CatchResult, CatchSettings, CatchTrial, LoopRecord
from controllers.arm_tasks.throw import ThrowExecution, ThrowSettings
from plants.arm.params import load_arm


@pytest.fixture
def meshcat():
    return Meshcat()


@pytest.fixture(scope="module")
def arm():
    return load_arm("robot1")


class _Visualizer:
    def __init__(self):
        self.calls = []

    def StartRecording(self):
        self.calls.append("start")

    def StopRecording(self):
        self.calls.append("stop")

    def PublishRecording(self):
        self.calls.append("publish")


class _Loop:
    def __init__(self, arm, markers, design, seed, meshcat=None):
        self.visualizer = _Visualizer()
        self.diagram = "diagram"

    def run(self, reference):
        self.visualizer.calls.append(len(reference))
        return LoopRecord(tip=np.asarray(reference) + [0.0, 0.0, 0.01])


def test_replay_tracking_draws_the_whole_reference_and_runs_the_first_periods(
        monkeypatch, meshcat, arm):
    monkeypatch.setattr(replay, "ArmLoop", _Loop)
    reference = np.column_stack([np.linspace(0, 0.1, 50), np.zeros(50), np.full(50, -0.4)])
    record, loop = replay.replay_tracking(meshcat, arm, None, None, reference, periods=20)
    assert loop.visualizer.calls == ["start", 20, "stop", "publish"]
    assert len(record.tip) == 20
    assert meshcat.HasPath("/paths/reference") and meshcat.HasPath("/paths/tip")


def test_replay_catch_draws_pivot_ball_and_tip(monkeypatch, meshcat, arm):
    path = np.column_stack([np.linspace(0, 0.1, 10), np.zeros(10), np.full(10, -0.4)])
    seen = []

    def run_catch(trial, mc):
        seen.append(mc)
        return CatchResult(trial.label, True, "", tip=path, ball=path + 0.01)

    monkeypatch.setattr(replay, "run_catch", run_catch)
    trial = CatchTrial(arm, None, None, CatchSettings(), np.array([0.12, 0.0, 0.2]),
                       np.zeros(3), np.zeros(3), label="one")
    result = replay.replay_catch(meshcat, trial)
    assert result.success and seen == [meshcat]
    for name in ("/targets/pivot", "/paths/ball", "/paths/tip"):
        assert meshcat.HasPath(name), name
    # A swing whose loop diverged has no paths to draw.
    monkeypatch.setattr(replay, "run_catch", lambda trial, mc: CatchResult("x", False, "boom"))
    fresh = Meshcat()
    assert not replay.replay_catch(fresh, trial).success
    assert fresh.HasPath("/targets/pivot") and not fresh.HasPath("/paths/ball")


def test_replay_throw_draws_the_rim_and_the_flight(monkeypatch, meshcat, arm):
    flight = np.column_stack([np.linspace(0, 0.3, 10), np.zeros(10), np.linspace(-0.4, -1.1, 10),
                              np.zeros((10, 3))])

    def execute_throw(arm, markers, settings, plan, seed, rate, mc):
        assert rate == 60.0 and mc is meshcat
        return ThrowExecution(np.array([0.3, 0.0]), np.zeros((5, 3)), flight, np.zeros(3))

    monkeypatch.setattr(replay, "execute_throw", execute_throw)
    execution = replay.replay_throw(meshcat, arm, None, ThrowSettings(), None, [0.35, 0.0])
    np.testing.assert_allclose(execution.landing, [0.3, 0.0])
    assert meshcat.HasPath("/paths/bin") and meshcat.HasPath("/paths/ball")


def test_replay_throw_tracks_the_plan_when_given_a_design(monkeypatch, meshcat, arm):
    flight = np.column_stack([np.linspace(0, 0.3, 10), np.zeros(10), np.linspace(-0.4, -1.1, 10),
                              np.zeros((10, 3))])
    design = object()
    calls = []

    def track_throw(arm, markers, d, settings, plan, seed, mc):
        calls.append((d, mc))
        return ThrowExecution(np.array([0.2, 0.1]), np.zeros((5, 3)), flight, np.zeros(3))

    def execute_throw(*args):
        raise AssertionError("a design was given, so the plan must be tracked, not run open loop")

    monkeypatch.setattr(replay, "track_throw", track_throw)
    monkeypatch.setattr(replay, "execute_throw", execute_throw)
    execution = replay.replay_throw(meshcat, arm, None, ThrowSettings(), None, [0.35, 0.0],
                                    design=design)
    np.testing.assert_allclose(execution.landing, [0.2, 0.1])
    assert calls == [(design, meshcat)]
    assert meshcat.HasPath("/paths/bin") and meshcat.HasPath("/paths/ball")
