import json

import pytest

from studies.cli import main
from studies.framework import study_class, study_names


def run(argv, capsys):
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_list(capsys):
    code, out, _ = run(["list"], capsys)
    assert code == 0
    rows = [line.split("\t") for line in out.splitlines()]
    assert [name for name, _ in rows] == study_names()
    assert all(title == study_class(name).TITLE for name, title in rows)


def test_unknown_study(tmp_path, capsys):
    code, _, err = run(["run", "nope", "--out", str(tmp_path / "x")], capsys)
    assert code == 2
    assert err.strip().count("\n") == 0 and "unknown study 'nope'" in err
    assert not (tmp_path / "x").exists()


def test_unknown_command(capsys):
    code, _, err = run(["fly"], capsys)
    assert code == 2 and "unknown command 'fly'" in err


@pytest.mark.parametrize(
    "text, message",
    [
        ("no_such_key: 1\n", "no_such_key"),
        ("transverse:\n  wall_mu: abc\n", "abc"),
        ("scale:\n  diameters_cm: 3\n", "--params"),
    ],
)
def test_bad_params_file_writes_nothing(tmp_path, capsys, text, message):
    params = tmp_path / "bad.yaml"
    params.write_text(text)
    out = tmp_path / "out"
    code, _, err = run(["run", "vine-environment", "--quick", "--out", str(out),
                        "--params", str(params)], capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and message in err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [params]


def test_missing_params_file(tmp_path, capsys):
    code, _, err = run(["run", "vine-environment", "--params", str(tmp_path / "none.yaml"),
                        "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and "no such file" in err
    assert not (tmp_path / "out").exists()


def test_physically_bad_value_writes_nothing(tmp_path, capsys):
    params = tmp_path / "bad.yaml"
    params.write_text("transverse:\n  wall_mu: 2.5\n")
    out = tmp_path / "out"
    code, _, err = run(["run", "vine-environment", "--quick", "--out", str(out),
                        "--params", str(params)], capsys)
    assert code == 2
    assert "transverse.wall_mu" in err and "2.5" in err and len(err.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == [params]


def test_bad_seed(tmp_path, capsys):
    code, _, err = run(["run", "vine-environment", "--seed", "-1", "--out", str(tmp_path / "o")],
                       capsys)
    assert code == 2 and "--seed" in err
    assert not (tmp_path / "o").exists()


def test_all_writes_index(tmp_path, capsys):
    code, out, _ = run(["all", "--quick", "--out", str(tmp_path)], capsys)
    assert code == 0
    index = (tmp_path / "index.md").read_text()
    for name in study_names():
        summary = json.loads((tmp_path / name / "summary.json").read_text())
        assert summary["study"] == name
        assert f"(`{name}`)" in index
    assert "](vine-environment/wrap_test.png)" in index


def test_quick_summary_records_the_shrunk_params(tmp_path):
    out = tmp_path / "srm"
    assert main(["run", "srm", "--quick", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    used = summary["params"]
    defaults = study_class("srm").default_params()
    assert summary["quick"] is True
    assert used["srm_contact"]["monte_carlo_samples"] == (
        defaults.srm_contact.monte_carlo_samples // 10)
    assert used["workspace"]["samples"] == defaults.workspace.samples // 4
    assert used["workspace"]["grid_step"] == defaults.workspace.grid_step * 2.5
    assert used["design"]["packing_fraction"] == defaults.design.packing_fraction


def test_full_run_records_the_params_as_given(tmp_path):
    params = tmp_path / "p.yaml"
    params.write_text("srm_contact:\n  monte_carlo_samples: 500\n"
                      "workspace:\n  grid_step: 0.1\n  phi_step_deg: 5.0\n  samples: 100\n")
    out = tmp_path / "srm"
    assert main(["run", "srm", "--out", str(out), "--params", str(params)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["quick"] is False
    assert summary["params"]["srm_contact"]["monte_carlo_samples"] == 500
    assert summary["params"]["workspace"]["samples"] == 100
    assert summary["params"]["workspace"]["grid_step"] == 0.1


def test_run_without_a_name(capsys):
    code, _, err = run(["run", "--quick"], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "needs a study name" in err
