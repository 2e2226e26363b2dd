import numpy as np
import pytest

from controllers.arm_tasks.throw import GRAVITY, flight_time, landing_point, plan_throw
from controllers.koopman import KoopmanModel, Observables


def test_landing_point_matches_the_projectile_formulas():
    p, v = np.array([0.1, -0.2, 0.0]), np.array([1.0, 0.5, 2.0])
    # Rising at 2 m/s from z = 0 to land at z = -0.5: 0 = -0.5 - 2 t + g t^2 / 2.
    t = (2.0 + np.sqrt(4.0 + 2 * GRAVITY * 0.5)) / GRAVITY
    assert flight_time(p, v, -0.5) == pytest.approx(t)
    np.testing.assert_allclose(landing_point(p, v, -0.5), [0.1 + t, -0.2 + 0.5 * t, -0.5])
    # Thrown level from the landing height: back down after 2 v_z / g.
    assert flight_time([0, 0, 0], [1, 0, 3.0], 0.0) == pytest.approx(6.0 / GRAVITY)
    with pytest.raises(ValueError, match="never reaches"):
        flight_time([0, 0, 0], [0, 0, 1.0], 1.0)


def small_model():
    """A tip that integrates its inputs: x+ = x + 0.8 (x - x_prev) + B u, one delay."""
    eye, zero = np.eye(3), np.zeros((3, 3))
    A = np.block([[1.8 * eye, -0.8 * eye], [eye, zero]])
    B = np.vstack([0.002 * np.array([[1.0, -1.0], [0.0, 0.0], [0.5, 0.5]]), np.zeros((3, 2))])
    return KoopmanModel(A, B, Observables(1).output_matrix(3), Observables(1), 1 / 60)


def test_plan_meets_bounds_and_lands_in_the_bin():
    model = small_model()
    plan = plan_throw(model, np.zeros(6), [0.15, 0.0], -0.3, horizon=30,
                      duty_range=[0.3, 0.85], tolerance_m=1e-3)
    assert plan.status == "Solve_Succeeded"
    assert plan.inputs.min() >= 0.3 - 1e-6 and plan.inputs.max() <= 0.85 + 1e-6
    assert plan.inputs.shape == (plan.release_step, 2)
    # Roll the model out on the planned inputs ourselves and fly the ball.
    z = model.simulate(np.zeros(6), plan.inputs)
    velocity = (z[-1, :3] - z[-1, 3:]) * 60
    landing = landing_point(z[-1, :3], velocity, -0.3)
    assert np.linalg.norm(landing[:2] - [0.15, 0.0]) < 1.5e-3
    assert any(plan.candidates.values())


def test_unreachable_bins_and_models_without_delays_are_refused():
    model = small_model()
    with pytest.raises(ValueError, match="out of reach"):
        plan_throw(model, np.zeros(6), [50.0, 0.0], -0.3, horizon=12, duty_range=[0.3, 0.85])
    still = KoopmanModel(np.eye(3), np.zeros((3, 2)), np.eye(3), Observables(0), 1 / 60)
    with pytest.raises(ValueError, match="delay"):
        plan_throw(still, np.zeros(3), [0.1, 0.0], -0.3, horizon=12, duty_range=[0.3, 0.85])


def test_throw_summary_and_the_bins_rim():
    from controllers.arm_tasks.throw import (
        ThrowAttempt,
        ThrowResult,
        bin_rim,
        summarize_throws,
    )

    results = [
        ThrowResult("bin1[0]", True, "", [ThrowAttempt(0.5, "Solve_Succeeded", 0.08),
                                          ThrowAttempt(0.7, "Solve_Succeeded", 0.02)], 1),
        ThrowResult("bin1[1]", False, "the ball never came down to the bin's rim",
                    [ThrowAttempt(0.4, "Infeasible_Problem_Detected", np.inf)], 0),
        ThrowResult("bin2[0]", False, "no plan", [], 0),
    ]
    s = summarize_throws(results)
    assert (s.trials, s.success_rate) == (3, pytest.approx(1 / 3))
    assert s.landing_errors_m == [0.02, np.inf, np.inf] and s.plan_s == [0.5, 0.7, 0.4]
    # Two of three never landed: the median counts them as the worst misses.
    assert s.never_landed == 2 and s.median_landing_error_m == np.inf
    assert summarize_throws(results[:1] * 3 + results[1:]).median_landing_error_m == 0.02
    assert s.iterations == [1]
    assert s.statuses == ["Infeasible_Problem_Detected", "Solve_Succeeded"]
    assert s.failures == ["no plan", "the ball never came down to the bin's rim"]
    rim = bin_rim([0.35, 0.0], 0.05, -1.0)
    assert rim.shape == (49, 3)
    np.testing.assert_allclose(np.hypot(rim[:, 0] - 0.35, rim[:, 1]), 0.05)
    np.testing.assert_allclose(rim[0], rim[-1], atol=1e-12)
    assert np.all(rim[:, 2] == -1.0)
    with pytest.raises(ValueError, match="radius_m"):
        bin_rim([0, 0], 0.0, -1.0)


def test_throw_trials_keep_the_bins_fixed():
    from controllers.arm_tasks.throw import ThrowSettings, throw_trials

    bins = [[0.30, 0.0], [0.0, -0.45]]
    jobs = throw_trials(None, None, None, ThrowSettings(), bins, 3, np.random.default_rng(1),
                        numbers=[2, 4])
    assert [j.label for j in jobs] == [f"bin{b}[{i}]" for b in (2, 4) for i in range(3)]
    for job in jobs:
        np.testing.assert_array_equal(job.bin_xy, bins[0] if job.label.startswith("bin2")
                                      else bins[1])
        assert job.tracking is None
    assert len({j.seed for j in jobs}) == 6
    tracked = throw_trials(None, None, None, ThrowSettings(), bins, 1, np.random.default_rng(1),
                           tracking="design", prefix="klqr")
    assert [j.label for j in tracked] == ["klqr1[0]", "klqr2[0]"]
    assert all(j.tracking == "design" for j in tracked)
    with pytest.raises(ValueError, match="numbers"):
        throw_trials(None, None, None, ThrowSettings(), bins, 1, np.random.default_rng(0),
                     numbers=[1])
    baseline = throw_trials(None, None, None, ThrowSettings(), bins, 1,
                            np.random.default_rng(1), tracking="design",
                            open_loop_baseline=True)
    assert all(j.open_loop_baseline for j in baseline)
    with pytest.raises(ValueError, match="open_loop_baseline needs tracking"):
        throw_trials(None, None, None, ThrowSettings(), bins, 1, np.random.default_rng(0),
                     open_loop_baseline=True)


def test_a_tracked_throw_runs_its_first_plan_open_loop_beside_and_corrects_on_the_tracking(
        monkeypatch):
    """The corrections follow the tracked landings only; the open-loop run of the first plan
    is kept apart (stand-ins for the arm, the plan and the two executions)."""
    from types import SimpleNamespace

    from controllers.arm_tasks import throw
    from controllers.arm_tasks.throw import (
        ThrowExecution,
        ThrowPlan,
        ThrowSettings,
        ThrowTrial,
        run_throw,
    )

    aims = []

    def plan(model, z0, aim, *args, **kwargs):
        aims.append(np.array(aim, float))
        return ThrowPlan(np.zeros((3, 2)), 3, 0.3, np.zeros((4, 3)), np.zeros(3), 0.0,
                         "Solve_Succeeded", 0.1, {3: True})

    def landed(xy, velocity=(0.0, 0.0, 0.0)):
        return ThrowExecution(np.array(xy, float), np.zeros((3, 3)), np.zeros((2, 6)),
                              np.array(velocity, float))

    # Tracked: 0.2 m short of the aim along x (the aim then moves by the miss); open loop:
    # 0.5 m past it, 1 m/s too fast at the release.
    tracked = lambda arm, markers, design, s, p, seed: landed(aims[-1] - [0.2, 0.0])  # noqa: E731
    opened = lambda arm, markers, s, p, seed, rate: landed(aims[-1] + [0.5, 0.0],  # noqa: E731
                                                          (1.0, 0.0, 0.0))
    monkeypatch.setattr(throw, "plan_throw", plan)
    monkeypatch.setattr(throw, "track_throw", tracked)
    monkeypatch.setattr(throw, "execute_throw", opened)
    monkeypatch.setattr(throw, "ArmSimulation", lambda *args: None)
    monkeypatch.setattr(throw, "_settle", lambda *args: {"markers": np.zeros((3, 3))})
    monkeypatch.setattr(throw, "held_ball_offset", lambda arm, ball: 0.0)
    model = SimpleNamespace(dt=1 / 60, observables=SimpleNamespace(
        delays=1, lift_history=lambda rows: np.zeros(6)))
    arm = SimpleNamespace(duty_range=[0.0, 1.0])
    result = run_throw(ThrowTrial(arm, None, model, ThrowSettings(max_corrections=3),
                                  np.array([0.3, 0.0]), tracking="design",
                                  open_loop_baseline=True))
    # First tracked throw 0.2 m short; the aim moves out by 0.2 m and the second lands.
    assert result.success and result.iterations == 1
    np.testing.assert_allclose(aims, [[0.3, 0.0], [0.5, 0.0]])
    assert result.attempts[0].error == pytest.approx(0.2)
    assert result.attempts[1].error == pytest.approx(0.0)
    # The open-loop run of the first plan only, 0.5 m past and 1 m/s off.
    assert result.open_loop.error == pytest.approx(0.5)
    assert result.open_loop.velocity_error_mps == pytest.approx(1.0)
    np.testing.assert_allclose(result.open_loop.landing, [0.8, 0.0])
    # Without the baseline, no open-loop run.
    aims.clear()
    alone = run_throw(ThrowTrial(arm, None, model, ThrowSettings(), np.array([0.3, 0.0]),
                                 tracking="design"))
    assert alone.open_loop is None and alone.success


def test_ballistic_reach_against_hand_values():
    from controllers.arm_tasks.throw import ballistic_reach

    # From the landing plane the best angle is 45 deg: v^2 / g.
    assert ballistic_reach(3.0, 0.0) == pytest.approx(9.0 / GRAVITY)
    # 2 m/s from 0.5 m up: (2 / 9.81) sqrt(4 + 9.81) = 0.7577 m (worked by hand).
    assert ballistic_reach(2.0, 0.5) == pytest.approx(0.7577, abs=1e-4)
    # No flight beats it: sweep the launch angle and fly each by the projectile formulas.
    angles = np.radians(np.linspace(-89, 89, 3561))
    flights = [np.hypot(*landing_point([0, 0, 0.5], [2 * np.cos(a), 0, 2 * np.sin(a)], 0.0)[:2])
               for a in angles]
    assert max(flights) == pytest.approx(0.7577, abs=1e-4)
    assert max(flights) <= ballistic_reach(2.0, 0.5) + 1e-12
    with pytest.raises(ValueError, match="never reaches"):
        ballistic_reach(1.0, -1.0)
    with pytest.raises(ValueError, match="speed_mps"):
        ballistic_reach(-1.0, 0.5)


def test_reach_bound_adds_the_flight_to_the_farthest_tip():
    from controllers.arm_tasks.throw import ballistic_reach, reach_bound

    records = [{"tip": np.array([[0.1, 0.0, -0.4], [0.0, -0.2, -0.3]]),
                "tip_velocity": np.array([[0.5, 0.0, 0.0], [0.0, 1.5, 2.0]])},
               {"tip": np.array([[0.0, 0.05, -0.45]]), "tip_velocity": np.zeros((1, 3))}]
    r = reach_bound(records, -1.0)
    assert (r.peak_speed_mps, r.top_m, r.radius_m) == (pytest.approx(2.5), -0.3, 0.2)
    assert r.flight_m == pytest.approx(ballistic_reach(2.5, 0.7))
    assert r.bound_m == pytest.approx(0.2 + r.flight_m)
    with pytest.raises(ValueError, match="records"):
        reach_bound([], -1.0)


def test_a_plan_for_a_ball_on_the_tips_face_lands_that_ball():
    """Two markers: a fixed one and a tip that integrates its inputs; the ball sits 2 cm past
    the tip along the chord between them, so the tip's turning adds to its velocity."""
    eye, zero = np.eye(3), np.zeros((3, 3))
    # x = [marker before the tip (fixed), tip]; one delay.
    step = np.block([[eye, zero], [zero, 1.8 * eye]])
    back = np.block([[zero, zero], [zero, -0.8 * eye]])
    A = np.block([[step, back], [np.eye(6), np.zeros((6, 6))]])
    B = np.zeros((12, 2))
    B[3:6] = 0.002 * np.array([[1.0, -1.0], [0.0, 0.0], [0.5, 0.5]])
    model = KoopmanModel(A, B, Observables(1).output_matrix(6), Observables(1), 1 / 60)
    z0 = np.tile([0.0, 0.0, -0.3, 0.0, 0.0, -0.4], 2)
    plan = plan_throw(model, z0, [0.15, 0.0], -0.8, horizon=30, duty_range=[0.3, 0.85],
                      ball_offset_m=0.02)

    def ball(x):
        chord = x[3:6] - x[:3]
        return x[3:6] + 0.02 * chord / np.linalg.norm(chord)

    z = model.simulate(z0, plan.inputs)
    position, previous = ball(z[-1, :6]), ball(z[-1, 6:])
    landing = landing_point(position, (position - previous) * 60, -0.8)
    assert np.linalg.norm(landing[:2] - [0.15, 0.0]) < 1.5e-3
    # Flown from the tip marker instead, the same throw lands elsewhere.
    tip = landing_point(z[-1, 3:6], (z[-1, 3:6] - z[-1, 9:12]) * 60, -0.8)
    assert np.linalg.norm(tip[:2] - landing[:2]) > 5e-3
    with pytest.raises(ValueError, match="ball_offset_m"):
        plan_throw(small_model(), np.zeros(6), [0.15, 0.0], -0.3, horizon=12,
                   duty_range=[0.3, 0.85], ball_offset_m=0.02)


def test_with_a_bowl_throws_either_way_along_an_axis_leave_alike():
    """A model whose tip sinks as it moves toward +x and rises toward -x (linear in the
    inputs, as a Koopman model fitted off the axis is) plans mirrored throws to mirrored
    bins only when the height comes from the bowl, which rises both ways."""
    from controllers.koopman_lqr import Bowl

    eye, zero = np.eye(3), np.zeros((3, 3))
    A = np.block([[1.8 * eye, -0.8 * eye], [eye, zero]])
    B = np.zeros((6, 2))
    # Input 0 pushes the tip to +x and down, input 1 to -x and up: z is odd in the bending.
    B[:3] = 0.008 * np.array([[1.0, -1.0], [0.0, 0.0], [-0.3, 0.3]])
    model = KoopmanModel(A, B, Observables(1).output_matrix(3), Observables(1), 1 / 60)
    bowl = Bowl(0.45, 1.2, 14.0)
    z0 = np.tile([0.0, 0.0, -0.45], 2)
    # Mirrored inputs about mid-range hold the tip still: only the difference bends it.
    low, high = 0.3, 0.85
    releases = {}
    for use_bowl in (False, True):
        for sign in (1, -1):
            plan = plan_throw(model, z0, [sign * 0.3, 0.0], -1.0, horizon=24,
                              duty_range=[low, high], bowl=bowl if use_bowl else None)
            releases[use_bowl, sign] = plan
    for sign in (1, -1):
        plan = releases[True, sign]
        # The planned heights are the bowl's, and the planned flight lands in the bin.
        np.testing.assert_allclose(plan.tip[:, 2], bowl(np.hypot(plan.tip[:, 0], plan.tip[:, 1])))
        landing = landing_point(plan.tip[-1], plan.tip_velocity, -1.0)
        assert np.linalg.norm(landing[:2] - [sign * 0.3, 0.0]) < 1.5e-3
    # On the bowl both throws leave rising alike; on the model's height the +x throw
    # leaves sinking and the -x throw rising.
    up, down = releases[True, 1].tip_velocity[2], releases[True, -1].tip_velocity[2]
    assert up > 0 and down > 0 and abs(up - down) < 0.02
    assert releases[False, 1].tip_velocity[2] < 0 < releases[False, -1].tip_velocity[2]


def test_a_plan_at_rest_leaves_out_the_models_drift_from_the_rest():
    """A model whose rest is not its fixed point at mid-range inputs (both inputs push the
    tip along +y): planned at rest, only the inputs' deviations from mid-range move it."""
    eye, zero = np.eye(3), np.zeros((3, 3))
    A = np.block([[1.8 * eye, -0.8 * eye], [eye, zero]])
    B = np.zeros((6, 2))
    B[:3] = 0.008 * np.array([[1.0, -1.0], [0.5, 0.5], [0.0, 0.0]])
    model = KoopmanModel(A, B, Observables(1).output_matrix(3), Observables(1), 1 / 60)
    z0 = np.tile([0.0, 0.0, -0.45], 2)
    low, high = 0.3, 0.85
    mid = 0.5 * (low + high)
    # Left alone at mid-range inputs the model runs off along +y.
    assert model.simulate(z0, np.full((24, 2), mid))[-1, 1] > 0.1
    plan = plan_throw(model, z0, [0.3, 0.0], -1.0, horizon=24, duty_range=[low, high],
                      at_rest=True)
    # The plan's path is the roll-out of the deviations from mid-range about the rest ...
    z = model.simulate(np.zeros(6), plan.inputs - mid) + z0
    np.testing.assert_allclose(plan.tip, z[:, :3], atol=1e-12)
    np.testing.assert_allclose(plan.tip_velocity, (z[-1, :3] - z[-1, 3:]) * 60, atol=1e-9)
    # ... and its ball lands in the bin.
    landing = landing_point(plan.tip[-1], plan.tip_velocity, -1.0)
    assert np.linalg.norm(landing[:2] - [0.3, 0.0]) < 1.5e-3
    # Planned on the drifting model, the drift carries the ball off past any inputs' reach.
    with pytest.raises(ValueError, match="out of reach"):
        plan_throw(model, z0, [0.3, 0.0], -1.0, horizon=24, duty_range=[low, high])


def test_the_aim_converges_on_an_arm_that_throws_farther_than_planned():
    """Landings 1.5 times as far as the aim plus a lateral offset (a model that underrates
    the arm's speed): the secant measures the gain of 1.5 and the third throw lands."""
    from controllers.arm_tasks.throw import next_aim

    bin_xy = np.array([0.3, 0.0])

    def landing(aim):
        return 1.5 * aim + np.array([0.0, 0.02])

    aim, previous, misses = bin_xy.copy(), None, []
    for _ in range(3):
        down = landing(aim)
        misses.append(np.linalg.norm(down - bin_xy))
        aim, previous = next_aim(bin_xy, aim, down, previous), (aim, down)
    # The first correction knows no gain and overshoots by half; the second lands.
    assert misses[1] == pytest.approx(0.5 * misses[0])
    assert misses[2] < 1e-12
    # Without a previous throw the aim moves by the whole miss.
    np.testing.assert_allclose(next_aim(bin_xy, bin_xy, [0.4, 0.0]), [0.2, 0.0])
