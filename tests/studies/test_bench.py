import json
import sys
import time

import pytest

from studies import bench
from studies.cli import main
from studies.report import Metric
from studies.timing import best_time


def test_registry_has_the_composite_entry():
    assert {"composite_path", "orientation_heatmap", "vine_plant", "arm_plant",
            "koopman_fit", "koopman_lqr", "throw_plan", "airway_attempts", "arm_schedules"} <= set(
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
    assert metrics["training_data_seconds_5min_robot1"]["value"] > 0
    for name in ("robot1", "robot2", "plant_only_robot1", "mujoco_same_size"):
        assert metrics[f"arm_rtf_{name}"]["value"] > 0
    # The plant alone runs without the Python muscles: it must beat the full arm.
    assert metrics["arm_rtf_plant_only_robot1"]["value"] > metrics["arm_rtf_robot1"]["value"]
    assert metrics["arm_rtf_ratio_vs_mujoco"]["value"] == pytest.approx(
        metrics["arm_rtf_robot1"]["value"] / metrics["arm_rtf_mujoco_same_size"]["value"])
    assert "same size, not the same physics" in metrics["arm_rtf_mujoco_same_size"]["note"]
    assert metrics["fit_seconds_bench_size"]["value"] > 0
    assert metrics["koopman_pipeline_s"]["value"] > 0
    assert metrics["fit_path"]["value"] in ("normal", "svd")
    assert metrics["koopman_fit_peak_memory_mb"]["value"] > 0
    assert metrics["fit_ratio_vs_pydmd"]["value"] > 0
    assert metrics["fit_ratio_vs_pykoop"]["value"] > 0
    assert metrics["surrogate_attempts_per_s"]["value"] > 0
    assert metrics["koopman_lqr_update_us"]["value"] > 0
    assert metrics["koopman_lqr_closed_loop_rtf"]["value"] > 0
    assert 0 < metrics["throw_plan_s_18_steps"]["value"]
    # the surrogate exists to be much cheaper than the Drake attempt
    assert metrics["airway_fast_over_drake"]["value"] > 10
    assert metrics["airway_sweep_speedup_2_workers"]["value"] > 0
    assert metrics["airway_drake_design2_attempts_per_s"]["value"] > 0
    assert metrics["airway_sweep_drake_attempts_per_s"]["value"] > 0
    report = (out / "report.md").read_text()
    assert "## Ours against the peers" in report and "MuJoCo arm, same size" in report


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


def test_peer_table_marks_a_missing_peer():
    table = bench.peer_table({
        "arm_rtf_robot1": Metric(2.0), "arm_rtf_plant_only_robot1": Metric(8.0),
        "arm_rtf_mujoco_same_size": Metric(None), "fit_seconds_bench_size": Metric(0.4),
        "fit_ratio_vs_pydmd": Metric(0.25), "fit_ratio_vs_pykoop": Metric(None)})
    rows = {line.split(" | ")[2]: line for line in table.splitlines() if line.startswith("| ")}
    assert "| 0.25 |" in rows["PyDMD DMDc"] and "| 1.6 |" in rows["PyDMD DMDc"]
    assert rows["pykoop DMDc"].count("—") == 2
    assert rows["MuJoCo arm, same size"].count("—") == 2
    assert "same size, not the same physics" in table


def test_cpu_time_is_the_process_time_of_the_fastest_call():
    cpu, wall = bench.best_cpu_time(lambda: time.sleep(0.02), 2)
    # sleeping costs wall time, not CPU time
    assert wall >= 0.02 and cpu < wall


def test_arm_entry_without_mujoco_reports_no_peer(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now fails
    params = bench.Params(repeats=1, arm_training_s=2.0)
    metrics = bench.entries()["arm_plant"](params, True)
    assert metrics["arm_rtf_mujoco_same_size"].value is None
    assert metrics["arm_rtf_ratio_vs_mujoco"].value is None
    assert "pip install" in metrics["arm_rtf_ratio_vs_mujoco"].note
    assert metrics["arm_rtf_plant_only_robot1"].value > 0
    assert metrics["training_data_seconds_5min_robot2"].value > 0


def test_validate_names_the_peer_moment_fraction():
    with pytest.raises(ValueError, match="arm_peer_moment_fraction"):
        bench.validate(bench.Params(arm_peer_moment_fraction=1.5))
