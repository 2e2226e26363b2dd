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


def test_throw_trials_jitter_each_bin_within_its_bound():
    from controllers.arm_tasks.throw import ThrowSettings, throw_trials

    jobs = throw_trials(None, None, None, ThrowSettings(), [[0.35, 0.0], [0.0, -0.5]], 3,
                        0.03, np.random.default_rng(1))
    assert [j.label for j in jobs] == [f"bin{b}[{i}]" for b in (1, 2) for i in range(3)]
    for job in jobs:
        centre = [0.35, 0.0] if job.label.startswith("bin1") else [0.0, -0.5]
        assert np.all(np.abs(job.bin_xy - centre) <= 0.03)
    assert len({j.seed for j in jobs}) == 6
    with pytest.raises(ValueError, match="jitter_m"):
        throw_trials(None, None, None, ThrowSettings(), [[0, 0]], 1, -0.1,
                     np.random.default_rng(0))
