"""The sweep engine on Dask (loopback): invariance, resume after SIGKILL, retries."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from airway.sweep import load_results, load_sweep, parse_sweep, run_sweep

TINY = dict(name="tiny", fidelity="fast", attempts_per_cell=30, batch_size=10, seed=3,
            base={"design": "design2"},
            factors={"provider": ["expert", "novice"], "condition": ["clean", "soiled"]})


def comparable(frame):
    return frame.drop(columns=["wall_s"]).reset_index(drop=True)


def test_bad_sweeps_fail_before_any_work(tmp_path):
    with pytest.raises(ValueError, match="unknown factor 'colour'"):
        parse_sweep(TINY | {"factors": {"colour": ["red"]}})
    with pytest.raises(ValueError, match="no levels"):
        parse_sweep(TINY | {"factors": {"provider": []}})
    with pytest.raises(ValueError, match="attempts_per_cell"):
        parse_sweep(TINY | {"attempts_per_cell": 0})
    with pytest.raises(ValueError, match="pump_limit_kpa"):
        parse_sweep(TINY | {"factors": {"pump_limit_kpa": [50.0]}})
    with pytest.raises(ValueError, match="subgroup"):
        parse_sweep(TINY | {"factors": {"male": [True, False]}})
    with pytest.raises(ValueError, match="no such file"):
        load_sweep(tmp_path / "missing.yaml")


def test_a_folder_of_another_sweep_is_refused(tmp_path):
    run_sweep(parse_sweep(TINY | {"attempts_per_cell": 5}), tmp_path, workers=1,
              progress=False)
    with pytest.raises(ValueError, match="different sweep definition"):
        run_sweep(parse_sweep(TINY | {"attempts_per_cell": 6}), tmp_path, workers=1)


def test_one_and_two_workers_give_the_same_table(tmp_path):
    sweep = parse_sweep(TINY)
    one = run_sweep(sweep, tmp_path / "one", workers=1, progress=False)
    two = run_sweep(sweep, tmp_path / "two", workers=2, progress=False)
    assert len(one) == 120 and one["id"].is_unique
    assert comparable(one).equals(comparable(two))
    assert 0.3 < one["success"].mean() <= 1.0


def test_a_killed_sweep_resumes_to_the_uninterrupted_table(tmp_path):
    spec = TINY | {"attempts_per_cell": 400, "batch_size": 20}
    path = tmp_path / "sweep.yaml"
    path.write_text(yaml.safe_dump(spec))
    killed = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "airway.sweep", str(path), "--out",
                             str(killed), "--workers", "1"], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and len(list((killed / "shards").glob("part-*"))) < 3 \
            if (killed / "shards").exists() else time.time() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = load_results(killed)
    assert 0 < len(partial) < 1600, "the kill must land part way"
    sweep = load_sweep(path)
    resumed = run_sweep(sweep, killed, workers=1, progress=False)
    whole = run_sweep(sweep, tmp_path / "whole", workers=1, progress=False)
    assert len(resumed) == 1600 and resumed["id"].is_unique
    assert comparable(resumed).equals(comparable(whole))


def test_a_worker_that_dies_mid_batch_is_retried(tmp_path):
    marker = tmp_path / "crashed"
    sweep = parse_sweep(TINY | {"debug_crash_once": str(marker)})
    table = run_sweep(sweep, tmp_path / "out", workers=2, progress=False)
    assert Path(marker).exists()
    assert len(table) == 120 and table["id"].is_unique
    clean = run_sweep(parse_sweep(TINY), tmp_path / "clean", workers=1, progress=False)
    assert comparable(table).equals(comparable(clean))
