"""Inputs shared by the arm studies' tests: a small third arm and a bad-input runner."""

from studies.cli import main

# A small third arm (four segments, one antagonistic pair) in its own arms file.
THIRD_ARM = """\
robot3:
  name: robot3
  length_cm: 30.0
  segment_count: 4
  body_diameter_cm: 3.0
  body_mass_g: 30.0
  muscles:
    - {angle_deg: 0.0, diameter_cm: 1.5}
    - {angle_deg: 180.0, diameter_cm: 1.5}
  antagonist_pairs: [[0, 1]]
  muscle_force_factor: 0.3
"""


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
