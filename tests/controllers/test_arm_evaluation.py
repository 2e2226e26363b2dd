import numpy as np
import pytest

from controllers.arm_tasks import (
    CircleGrid,
    CircleRun,
    LoopRecord,
    PointingError,
    circle,
    contact_fraction,
    fewest_within,
    impulse_recovery,
    impulse_train,
    path_speed,
    pointing,
    pointing_error,
    rises_with,
    rms_error,
    worst_case,
)
from controllers.linearized_lqr import hold_targets

RATE = 60.0


def flat(r):
    return np.full_like(np.asarray(r, dtype=float), -0.4)


def record(tip, *, u_dynamic=None, u_static=None, markers=None, tip_velocity=None):
    T = len(tip)
    return LoopRecord(tip=np.asarray(tip, float), markers=markers, tip_velocity=tip_velocity,
                      u_dynamic=np.zeros((T, 2)) if u_dynamic is None else u_dynamic,
                      u_static=np.zeros((T, 2)) if u_static is None else u_static)


def test_worst_case_counts_diverged_runs_instead_of_dropping_them():
    assert worst_case([1.0, 3.0, 2.0]) == (3.0, 0)
    assert worst_case([1.0, np.nan, 5.0, np.nan]) == (None, 2)
    with pytest.raises(ValueError, match="at least one run"):
        worst_case([])


def test_rms_error_over_the_mask_and_nan_when_diverged():
    ref = np.zeros((4, 3))
    tip = np.array([[9.0, 0, 0], [3.0, 0, 0], [0, 4.0, 0], [9.0, 0, 0]])
    mask = np.array([False, True, True, False])
    assert rms_error(record(tip), ref, mask) == pytest.approx(np.sqrt(12.5))
    assert np.isnan(rms_error(LoopRecord(error="diverged"), ref, mask))


def circle_run(R, f, offset_m, dynamic, diverged=False):
    ref, mask = circle(flat, R / 1000, f, RATE, hold_s=0.5, min_s=1.0)
    if diverged:
        return CircleRun(R, f, ref, mask, LoopRecord(error="diverged"))
    T = len(ref)
    # A bend of 30 deg between the last two markers.
    markers = np.tile([0, 0, 0, np.sin(np.pi / 6), 0, -np.cos(np.pi / 6)], (T, 1))
    velocity = np.zeros((T, 3))
    velocity[:, 0] = np.arange(T) * 0.01
    return CircleRun(R, f, ref, mask, record(ref + [offset_m, 0, 0], markers=markers,
                                             tip_velocity=velocity,
                                             u_dynamic=np.full((T, 2), dynamic)))


def test_circle_grid_measures():
    grid = CircleGrid({(100, 0.5): circle_run(100, 0.5, 0.002, 0.01),
                       (100, 1.0): circle_run(100, 1.0, 0.005, 0.03),
                       (200, 0.5): circle_run(200, 0.5, 0.004, 0.02),
                       (200, 1.0): circle_run(200, 1.0, 0.010, 0.05)})
    assert grid.radii_mm == [100, 200] and grid.frequencies_hz == [0.5, 1.0]
    pct = grid.pct_radius()
    assert pct[(100, 0.5)] == pytest.approx(2.0) and pct[(200, 1.0)] == pytest.approx(5.0)
    assert grid.rms_mm() == {"100mm_0.5Hz": 2.0, "100mm_1Hz": 5.0, "200mm_0.5Hz": 4.0,
                             "200mm_1Hz": 10.0}
    assert grid.worst_pct_radius() == (pytest.approx(5.0), 0)
    assert grid.fastest() is grid.runs[(200, 1.0)]
    motion = grid.peak_motion(1 / RATE)
    T = len(grid.fastest().reference)
    assert motion.peak_speed_mps == pytest.approx(0.01 * (T - 1))
    assert motion.peak_accel_mps2 == pytest.approx(0.01 * RATE)
    assert grid.worst_tip_angle_deg() == (pytest.approx(30.0), 0)
    assert grid.lqr_share() == [pytest.approx(0.015), pytest.approx(0.04)]


def test_a_diverged_circle_empties_the_worst_cases():
    grid = CircleGrid({(100, 0.5): circle_run(100, 0.5, 0.002, 0.01),
                       (100, 1.0): circle_run(100, 1.0, 0.0, 0.0, diverged=True)})
    assert grid.worst_pct_radius() == (None, 1)
    assert grid.worst_tip_angle_deg() == (None, 1)
    assert grid.peak_motion(1 / RATE) is None
    share = grid.lqr_share()
    assert share[0] == pytest.approx(0.01) and np.isnan(share[1])


def test_rises_with():
    assert rises_with([0.5, 1.0, 1.5], [0.1, 0.2, 0.3])
    assert not rises_with([0.5, 1.0, 1.5], [0.3, 0.2, 0.1])
    assert not rises_with([0.5], [0.1])


def test_pointing_error_steady_error_jitter_and_hold():
    ref, last = pointing(flat, 0, 2, 2.0, RATE)
    tip = ref + [0.003, 0, 0]
    held = pointing_error(record(tip), ref, last, 2, 0.002)
    assert held.steady_m == pytest.approx(0.003) and held.jitter_m == pytest.approx(0.0)
    assert held.held
    shaky = tip.copy()
    shaky[last] += np.array([[0, 0.004, 0], [0, -0.004, 0]] * (last.sum() // 2))
    result = pointing_error(record(shaky), ref, last, 2, 0.002)
    assert result.jitter_m == pytest.approx(0.004) and not result.held
    diverged = pointing_error(LoopRecord(error="x"), ref, last, 2, 0.002)
    assert np.isnan(diverged.steady_m) and not diverged.held


def test_fewest_within_takes_the_first_held_setting_near_the_best():
    errors = {0: PointingError(0.05, 0.01, False), 2: PointingError(0.0105, 0.001, True),
              4: PointingError(0.0095, 0.001, True), 8: PointingError(0.009, 0.001, True)}
    assert fewest_within(errors) == 4
    assert fewest_within(errors, margin=0.2) == 2
    assert fewest_within({0: PointingError(np.nan, np.nan, False)}) is None


def test_impulse_train_and_recovery():
    train = impulse_train(RATE, gap_s=1.0, width_s=0.1, force_n=3.0)
    assert len(train.force) == 240 and train.starts == [60, 120, 180]
    assert (train.span, train.gap) == (6, 60)
    np.testing.assert_allclose(train.force[60:66], [[3.0, 0, 0]] * 6)
    np.testing.assert_allclose(train.force[120:126, 1], 3.0)
    assert np.count_nonzero(train.force.any(axis=1)) == 18
    with pytest.raises(ValueError, match="width_s"):
        impulse_train(RATE, gap_s=0.1, width_s=0.2, force_n=1.0)
    ref = np.zeros((240, 3))
    tip = np.zeros((240, 3))
    # Out of tolerance for 12 samples after the first impulse, none after the others.
    tip[66:78, 0] = 0.02
    u_dynamic = np.zeros((240, 2))
    u_dynamic[66:120] = 0.1
    result = impulse_recovery(record(tip, u_dynamic=u_dynamic), ref, train, 0.01, 1 / RATE)
    assert result.recovery_s == [pytest.approx(0.2), 0.0, 0.0]
    assert result.dynamic_rms[0] == pytest.approx(0.1) and result.dynamic_rms[1] == 0.0
    assert result.static_rms_change == [0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match="diverged"):
        impulse_recovery(LoopRecord(error="x"), ref, train, 0.01, 1 / RATE)


def test_contact_fraction_and_path_speed():
    ref = np.zeros((10, 3))
    tip = np.zeros((10, 3))
    tip[:4, 0] = 0.1
    tip[8:, 0] = 0.05
    assert contact_fraction(record(tip), ref, 0.03) == pytest.approx(0.4)
    assert contact_fraction(record(tip), ref, 0.03, skip=4) == pytest.approx(4 / 6)
    assert np.isnan(contact_fraction(LoopRecord(error="x"), ref, 0.03))
    line = np.column_stack([np.arange(5) * 0.01, np.zeros(5), np.zeros(5)])
    np.testing.assert_allclose(path_speed(line, 0.01), 1.0)


class _FakeLqr:
    """A regulator whose runs end where the test says (no simulation)."""

    class lin:
        dt = 1 / RATE

    def __init__(self, tips):
        self.tips = iter(tips)

    def hold(self, arm, target, seconds):
        tip = next(self.tips)
        return LoopRecord(error="diverged") if tip is None else LoopRecord(tip=tip)


def test_hold_targets_judges_the_last_second():
    still = np.tile([0.1, 0, -0.4], (120, 1))
    drifting = still + np.linspace(0, 0.5, 120)[:, None] * [1, 0, 0]
    holds = hold_targets(_FakeLqr([still, drifting, None]), None,
                         [[0.1, 0, -0.4], [0.1, 0, -0.4], [0.2, 0, -0.4]], 2.0)
    assert [h.held for h in holds] == [True, False, False]
    assert holds[0].error_m == pytest.approx(0.0) and holds[1].error_m == pytest.approx(0.5)
    assert np.isnan(holds[2].error_m)
    with pytest.raises(ValueError, match="seconds"):
        hold_targets(_FakeLqr([]), None, [], 0.5)


def test_settled_reach_is_the_farthest_settled_tip():
    from controllers.arm_tasks import settled_reach

    records = [{"tip": np.array([[0.3, 0.4, -0.4], [0.1, 0.0, -0.5]]),
                "settled": np.array([False, True])},
               {"tip": np.array([[0.0, 0.2, -0.45]]), "settled": np.array([True])}]
    # The 0.5 m tip was moving, so it does not count.
    assert settled_reach(records) == pytest.approx(0.2)
    with pytest.raises(ValueError, match="records"):
        settled_reach([])


def test_pointing_sweep_varies_one_field_at_a_time(monkeypatch):
    import dataclasses as dc

    import controllers.arm_tasks.evaluation as evaluation
    from controllers.koopman_lqr import KoopmanLqrParams

    ref, last = pointing(flat, 0, 2, 2.0, RATE)
    asked = []

    def designs(arm, records, params_list, rate_hz):
        asked.extend((p.delays, p.training_minutes) for p in params_list)
        # The data cannot give zero delays.
        return [None if p.delays == 0 else p for p in params_list]

    def runs(jobs, desc):
        # Each design's tip misses by its delays (mm), held still.
        return [record(ref + [d.design.delays * 1e-3, 0, 0]) for d in jobs]

    monkeypatch.setattr(evaluation, "design_arm_controllers", designs)
    monkeypatch.setattr(evaluation, "run_loops", runs)
    base = dc.replace(KoopmanLqrParams(), delays=4, training_minutes=2.0)
    sweep = evaluation.run_pointing_sweep(None, None, None, base, [0, 2, 4], [1.0, 2.0, 3.0],
                                          ref, last, 2, 0.002, RATE, np.random.default_rng(0))
    assert asked == [(0, 2.0), (2, 2.0), (4, 2.0), (4, 1.0), (4, 3.0)]
    assert list(sweep.delays) == [0, 2, 4] and list(sweep.minutes) == [1.0, 2.0, 3.0]
    assert not sweep.delays[0].held and np.isnan(sweep.delays[0].steady_m)
    assert sweep.delays[2].steady_m == pytest.approx(0.002)
    assert sweep.minutes[3.0].steady_m == pytest.approx(0.004)
    assert fewest_within(sweep.delays) == 2
