import numpy as np
import pytest

from controllers.arm_tasks.catch import intercept
from controllers.arm_tasks.pendulum_fit import predict_pendulum


def test_pendulum_prediction_keeps_the_string_and_its_period():
    length, angle = 0.6, np.radians(12)
    start = length * np.array([np.sin(angle), 0.0, -np.cos(angle)])
    times, path = predict_pendulum([0, 0, 0], start, [0, 0, 0], 3.0, 1 / 240)
    np.testing.assert_allclose(np.linalg.norm(path, axis=1), length, atol=1e-12)
    crossings = times[1:][np.diff(np.sign(path[:, 0])) != 0]
    # Small-amplitude period with its first finite-amplitude correction.
    expected = 2 * np.pi * np.sqrt(length / 9.81) * (1 + angle**2 / 16)
    assert 2 * np.mean(np.diff(crossings)) == pytest.approx(expected, rel=2e-3)
    with pytest.raises(ValueError, match="pivot"):
        predict_pendulum([0, 0, 0], [0, 0, 0], [0, 0, 0], 1.0, 0.01)


def test_intercept_is_the_first_reachable_point_after_the_lead():
    times = np.array([0.0, 0.1, 0.2, 0.3, 0.4])
    flat = lambda r: np.full_like(r, -0.4)  # noqa: E731
    path = np.array([[0.1, 0, -0.4], [0.1, 0, -0.4], [0.5, 0, -0.4], [0.1, 0, -0.3],
                     [0.15, 0, -0.405]])
    # Too early, too far out, too high, then reachable.
    t, point = intercept(times, path, flat, 0.2, 0.01, earliest=0.15)
    assert t == 0.4 and np.allclose(point, [0.15, 0, -0.405])
    assert intercept(times, path, flat, 0.05, 0.01, earliest=0.0) is None


def test_intercept_weighs_the_span_for_the_point_nearest_the_axis():
    times = np.arange(5) * 0.1
    flat = lambda r: np.full_like(r, -0.4)  # noqa: E731
    path = np.array([[0.3, 0, -0.4], [0.18, 0, -0.4], [0.12, 0, -0.4], [0.08, 0, -0.4],
                     [0.02, 0, -0.4]])
    # The first reachable point (0.18 m out) without a span, ...
    assert intercept(times, path, flat, 0.2, 0.01, earliest=0.0)[0] == pytest.approx(0.1)
    # ... the nearest the axis within 0.2 s of it with one (not the later, nearer one).
    t, point = intercept(times, path, flat, 0.2, 0.01, earliest=0.0, span=0.2)
    assert t == pytest.approx(0.3) and np.allclose(point, [0.08, 0, -0.4])


def test_random_swings_start_out_of_view_over_the_annulus():
    from controllers.arm_tasks.catch import SwingSpread, random_swing

    flat = lambda r: np.full_like(np.asarray(r, float), -0.4)  # noqa: E731
    spread = SwingSpread(annulus=(0.3, 0.9), lift_m=(0.0, 0.04), swing_deg=(32.0, 42.0))
    rng = np.random.default_rng(3)
    radii = []
    for direction, axis in ((1, 1), (2, 0)):
        for _ in range(200):
            pivot, start, velocity = random_swing(rng, flat, 0.6, spread, direction, 0.2, 0.3)
            lowest = pivot - [0, 0, 0.6]
            radius = np.hypot(*lowest[:2])
            radii.append(radius)
            assert 0.06 <= radius <= 0.18
            assert 0.0 <= lowest[2] + 0.4 <= 0.04
            assert np.linalg.norm(start - pivot) == pytest.approx(0.6)
            assert np.all(velocity == 0)
            # Let go out of view, on the far side, swinging in along its axis only.
            assert np.hypot(start[0], start[1]) > 0.3
            assert (start - lowest)[axis] * lowest[axis] >= 0
            assert start[1 - axis] == pytest.approx(lowest[1 - axis])
            angle = np.degrees(np.arccos((pivot[2] - start[2]) / 0.6))
            assert 32.0 <= angle <= 42.0
    # Uniform over the annulus's area: half the draws lie within the radius splitting it.
    middle = 0.2 * np.sqrt((0.3**2 + 0.9**2) / 2)
    assert np.mean(np.array(radii) < middle) == pytest.approx(0.5, abs=0.06)
    with pytest.raises(ValueError, match="direction"):
        random_swing(rng, flat, 0.6, spread, 3, 0.2, 0.3)
    with pytest.raises(ValueError, match="visible radius"):
        random_swing(rng, flat, 0.6, spread, 1, 0.2, 0.5)


def test_a_hold_is_the_longest_run_within_the_radius():
    from controllers.arm_tasks.catch import longest_hold

    t = np.arange(10) * 0.1
    gaps = np.zeros(10)
    gaps[[0, 3, 9]] = 0.1               # away at 0, 0.3 and 0.9 s
    duration, first = longest_hold(t, gaps, 0.03)
    assert duration == pytest.approx(0.5) and first == 4
    assert longest_hold(t, gaps + 1.0, 0.03) == (0.0, None)


def test_a_ball_dropped_at_half_a_second_is_not_a_catch():
    """The magnet holds a ball at the arm's tip; let go at 0.5 s it is not held for 1 s."""
    from pydrake.systems.analysis import Simulator

    from controllers.arm_tasks.catch import longest_hold
    from plants.arm.ball import BallParams
    from plants.arm.params import load_arm
    from plants.arm.sensors import MarkerParams
    from plants.arm.station import ArmScenario, MakeArmStation, held_ball_offset, set_ball

    arm = load_arm("robot1")

    def held(release_s):
        parts = MakeArmStation(ArmScenario(markers=MarkerParams(count=4, noise_mm=0.0),
                                           ball=BallParams(string_length_cm=1000.0),
                                           pivot_m=[0.0, 0.0, 0.0]), arm=arm)
        sim = Simulator(parts.diagram)
        context = sim.get_mutable_context()
        parts.diagram.GetInputPort("duty").FixValue(context, np.full(4, 0.575))
        parts.diagram.GetInputPort("tip_force").FixValue(context, np.zeros(3))
        release = parts.diagram.GetInputPort("release")
        release.FixValue(context, [0.0])
        tip = parts.diagram.GetOutputPort("tip_state").Eval(context)[:3]
        # Where the magnet holds it, below the hanging tip.
        set_ball(parts, context, tip - [0.0, 0.0, held_ball_offset(arm, BallParams())])
        sim.Initialize()
        times, gaps, contacts = [], [], []
        for k in range(1, 73):                      # 1.2 s at 60 Hz
            if k / 60 > release_s:
                release.FixValue(context, [1.0])
            sim.AdvanceTo(k / 60)
            times.append(k / 60)
            gaps.append(parts.diagram.GetOutputPort("gap").Eval(context)[0])
            contacts.append(parts.diagram.GetOutputPort("ball_contact_steps").Eval(context)[0])
        return longest_hold(times, gaps, 0.03)[0], contacts[-1]

    hold, contacts = held(release_s=10.0)
    assert hold >= 1.0
    # Held on the last contact sphere's surface, the ball does not touch the arm otherwise.
    assert contacts == 0
    dropped, _ = held(release_s=0.5)
    assert 0.4 <= dropped < 1.0


def test_catch_summary_counts_successes_and_reasons():
    from controllers.arm_tasks.catch import CatchResult, summarize_catches

    results = [CatchResult("a", True, "", capture_time=1.0, tip_speed=0.2),
               CatchResult("b", True, "", capture_time=2.0, tip_speed=0.4),
               CatchResult("c", False, "the tip missed the ball"),
               CatchResult("d", False, "the tip missed the ball")]
    s = summarize_catches(results)
    assert (s.trials, s.success_rate) == (4, 0.5)
    assert (s.capture_time_median_s, s.tip_speed_median_mps) == (1.5, pytest.approx(0.3))
    assert s.failures == ["the tip missed the ball"]
    none = summarize_catches(results[2:])
    assert none.success_rate == 0.0 and none.capture_time_median_s is None


def test_hold_surface_pushes_the_bowl_out_along_its_normal():
    from controllers.arm_tasks.catch import HoldSurface

    flat = HoldSurface(lambda r: np.full_like(np.asarray(r, float), -0.4), 0.03)
    # A flat bowl: the held ball hangs straight below the tip.
    assert flat(0.1) == pytest.approx(-0.43)
    np.testing.assert_allclose(flat.tip_for([0.1, 0.0, -0.43]), [0.1, 0.0, -0.4])
    assert flat.ball_radius(0.2) == pytest.approx(0.2)
    # A 45-degree cone z = -0.4 + r: the axis tilts out by 45 degrees.
    cone = HoldSurface(lambda r: -0.4 + np.asarray(r, float), 0.03)
    step = 0.03 / np.sqrt(2)
    tip = np.array([0.0, 0.1, -0.3])
    ball = tip + [0.0, step, -step]
    assert cone.ball_radius(0.1) == pytest.approx(0.1 + step)
    assert cone(0.1 + step) == pytest.approx(ball[2])
    np.testing.assert_allclose(cone.tip_for(ball), tip, atol=1e-9)
    with pytest.raises(ValueError, match="offset_m"):
        HoldSurface(cone.bowl, -0.01)


def test_a_contact_or_leaving_view_restarts_the_swing_window():
    from controllers.arm_tasks.catch import SwingWindow

    seen = SwingWindow(3)
    point = np.zeros(3)
    assert not seen.observe(0.0, point, visible=True, struck=False)
    assert not seen.observe(0.1, point, visible=False, struck=False)   # out of view: restart
    assert not seen.struck_in_view
    assert not seen.observe(0.2, point, visible=True, struck=False)
    assert not seen.observe(0.3, point, visible=True, struck=False)
    # A strike drops the observations before it, and is remembered.
    assert not seen.observe(0.4, point, visible=True, struck=True)
    assert seen.times == [] and seen.struck_in_view
    assert not seen.observe(0.5, point, visible=True, struck=False)
    assert not seen.observe(0.6, point, visible=True, struck=False)
    assert seen.observe(0.7, point + 1.0, visible=True, struck=False)
    assert seen.times == [0.5, 0.6, 0.7]
    np.testing.assert_allclose(seen.positions[-1], [1.0, 1.0, 1.0])
    # A strike with nothing observed yet is no strike in view.
    fresh = SwingWindow(3)
    fresh.observe(0.0, point, visible=False, struck=True)
    assert not fresh.struck_in_view
    with pytest.raises(ValueError, match="size"):
        SwingWindow(0)


def test_the_arms_end_lets_a_ball_in_from_the_front_only():
    from controllers.arm_tasks.catch import ArmEnd

    # A 3 cm sphere with the face at its bottom (z = 0), the tip's axis straight down; a
    # 2 cm ball held at z = -0.02.
    end = ArmEnd(ball_radius_m=0.02, capture_radius_m=0.03, sphere_radius_m=0.03,
                 spacing_m=0.04)
    held, down = np.array([0.0, 0.0, -0.02]), np.array([0.0, 0.0, -1.0])
    # Paths held + s u, s from -0.2 to 0 m: the ball moving along u ends at the hold point.
    s = np.linspace(-0.2, 0.0, 201)[:, None]
    # Rising straight into the face: clear.
    assert end.clear(held + s * [0.0, 0.0, 1.0], held, down)
    # Coming down through the arm: not.
    assert not end.clear(held + s * [0.0, 0.0, -1.0], held, down)
    # Across the face at the held height: captured as it grazes the sphere, so clear...
    assert end.clear(held + s * [1.0, 0.0, 0.0], held, down)
    # ... but 1.5 cm higher the ball meets the sphere's side 3.4 cm from the face, outside
    # the capture radius (sqrt(5^2 - 3.5^2) = 3.6 cm out, 0.5 cm below the face).
    assert not end.clear(held + [0.0, 0.0, 0.015] + s * [1.0, 0.0, 0.0], held, down)
    # The same sphere with the axis tilted 60 deg out along +x: a level ball moving out
    # (along the lean) comes from behind the face and strikes the sphere, one moving in
    # meets the face.
    tilted = np.array([np.sin(np.radians(60)), 0.0, -np.cos(np.radians(60))])
    held = 0.02 * tilted
    assert not end.clear(held + s * [1.0, 0.0, 0.0], held, tilted)
    assert end.clear(held + s * [-1.0, 0.0, 0.0], held, tilted)
    # An arm without collision geometry only needs the ball within the capture radius.
    bare = ArmEnd(0.02, 0.03)
    assert bare.clear(held + s * [1.0, 0.0, 0.0], held, tilted)
    assert not bare.clear(held + [0.0, 0.05, 0.0] + s * [1.0, 0.0, 0.0], held, tilted)


def test_hold_surface_axis_is_the_bowls_downward_normal():
    from controllers.arm_tasks.catch import HoldSurface

    cone = HoldSurface(lambda r: -0.4 + np.asarray(r, float), 0.03)
    np.testing.assert_allclose(cone.axis([0.0, 0.2, -0.3]), [0.0, 1, -1] / np.sqrt(2),
                               atol=1e-9)
    flat = HoldSurface(lambda r: np.full_like(np.asarray(r, float), -0.4), 0.03)
    np.testing.assert_allclose(flat.axis([0.1, 0.0, -0.43]), [0.0, 0.0, -1.0])


def test_intercept_skips_a_pass_that_would_strike_the_arm_from_behind():
    from controllers.arm_tasks.catch import ArmEnd, HoldSurface

    # A cone bowl (the tip's axis tilts 45 deg out): a level ball goes out along +x over
    # 0.5 s and comes back. Going out it comes from behind the face; coming back it meets
    # the face, but an arm there 0.3 s ahead is struck from behind by the ball's way out (or
    # comes down onto the ball) until the way out has passed the point 0.3 s earlier.
    surface = HoldSurface(lambda r: -0.4 + np.asarray(r, float), 0.02)
    times = np.arange(0, 1.0, 0.01)
    x = np.where(times < 0.5, 0.2 * times, 0.2 * (1.0 - times))
    path = np.column_stack([x, np.zeros_like(x), np.full_like(x, surface(0.05))])
    end = ArmEnd(0.02, 0.03, 0.03, 0.04)
    first = intercept(times, path, surface, 0.1, 0.05, earliest=0.0)
    assert first[0] < 0.5
    clear = intercept(times, path, surface, 0.1, 0.05, earliest=0.0, end=end, approach_s=0.3)
    assert 0.65 < clear[0] <= 0.7


def test_the_swing_is_refit_on_each_further_window_up_to_refits_times():
    from controllers.arm_tasks.catch import estimate_due

    due = [n for n in range(1, 60) if estimate_due(n, window=9, refits=2)]
    # The first estimate once the window is full, then two refits on the grown window.
    assert due == [9, 18, 27]
    assert [n for n in range(1, 60) if estimate_due(n, 9, 0)] == [9]
    assert not estimate_due(0, 9, 2)
    with pytest.raises(ValueError, match="window"):
        estimate_due(9, 0, 2)
    with pytest.raises(ValueError, match="refits"):
        estimate_due(9, 9, -1)
