import json
import time

from studies import bench
from studies.cli import main
from studies.timing import best_time


def test_registry_has_the_composite_entry():
    assert {"composite_path", "orientation_heatmap", "vine_plant", "arm_plant",
            "koopman_fit", "koopman_lqr", "throw_plan", "airway_attempts"} <= set(
        bench.entries())


def test_quick_bench(tmp_path):
    out = tmp_path / "bench"
    assert main(["run", "bench", "--quick", "--out", str(out)]) == 0
    metrics = json.loads((out / "summary.json").read_text())["metrics"]
    assert metrics["composite_evals_per_s"]["value"] > 0
    assert metrics["composite_evals_per_s"]["unit"] == "1/s"
    # A batch must beat one call per position: the model is vectorized.
    assert metrics["composite_vectorized_over_loop"]["value"] > 1
    assert metrics["composite_peak_memory_mb"]["value"] > 0
    assert metrics["vine_rtf_30_segments"]["value"] > metrics["vine_rtf_100_segments"]["value"]
    assert metrics["arm_5min_training_s_robot1"]["value"] > 0
    assert metrics["koopman_fit_s"]["value"] > 0 and metrics["koopman_pipeline_s"]["value"] > 0
    assert metrics["koopman_fit_peak_memory_mb"]["value"] > 0
    assert metrics["koopman_fit_over_pydmd"]["value"] > 0
    assert metrics["koopman_lqr_update_us"]["value"] > 0
    assert metrics["koopman_lqr_closed_loop_rtf"]["value"] > 0
    assert 0 < metrics["throw_plan_s_18_steps"]["value"]
    # the surrogate exists to be much cheaper than the Drake attempt
    assert metrics["airway_fast_over_drake"]["value"] > 10
    assert metrics["airway_sweep_speedup_2_workers"]["value"] > 0


def test_best_time_is_the_shortest_of_its_calls():
    calls = []

    def work():
        calls.append(None)
        time.sleep(0.02 if len(calls) == 1 else 0.001)

    seconds = best_time(work, 3)
    assert len(calls) == 3
    assert 0.001 <= seconds < 0.02
    assert best_time(lambda: None, 0) >= 0 and bench.best_time is best_time


def test_peak_memory():
    assert bench.peak_memory(lambda: bytearray(10**6)) >= 10**6
