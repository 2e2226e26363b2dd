import json

import pytest

from studies import STUDIES
from studies.cli import main


def run(argv, capsys):
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_list(capsys):
    code, out, _ = run(["list"], capsys)
    assert code == 0
    assert [line.split("\t")[0] for line in out.splitlines()] == list(STUDIES)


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
    for name in STUDIES:
        summary = json.loads((tmp_path / name / "summary.json").read_text())
        assert summary["study"] == name
        assert f"(`{name}`)" in index
    assert "](vine-environment/wrap_test.png)" in index
