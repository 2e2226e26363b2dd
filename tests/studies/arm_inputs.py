"""Inputs shared by the arm studies' tests: a small third arm and a bad-input runner."""

from studies.cli import main
from tests.arm_files import small_arm

# The third arm of the arm studies' tests, in its own arms file.
THIRD_ARM = small_arm("robot3")


def bad_input(study, tmp_path, capsys, params_text, arms_text=None):
    if arms_text is not None:
        (tmp_path / "arms.yaml").write_text(arms_text)
    params = tmp_path / "p.yaml"
    params.write_text(params_text.format(arms=tmp_path / "arms.yaml"))
    out = tmp_path / "o"
    code = main(["run", study, "--quick", "--out", str(out), "--params", str(params)])
    err = capsys.readouterr().err.strip()
    assert not out.exists()
    return code, err
