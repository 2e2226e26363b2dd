"""Bad arm input exits 2 with one line naming the field, in every arm study."""

import pytest

from tests.studies.arm_inputs import THIRD_ARM, bad_input

ARM_STUDIES = ["arm-plant", "arm-koopman", "arm-control"]


@pytest.mark.parametrize("study", ARM_STUDIES)
def test_unknown_key_in_arms_file(study, tmp_path, capsys):
    code, err = bad_input(study, tmp_path, capsys, "arms_file: {arms}\narms: [robot3]\n",
                          THIRD_ARM.replace("  segment_count: 4\n",
                                            "  segment_count: 4\n  stiffness: 3\n"))
    assert code == 2 and len(err.splitlines()) == 1
    assert "robot3.stiffness is not a parameter of ArmParams" in err


@pytest.mark.parametrize("study", ARM_STUDIES)
def test_missing_arms_file(study, tmp_path, capsys):
    code, err = bad_input(study, tmp_path, capsys, "arms_file: {arms}\n")
    assert code == 2 and len(err.splitlines()) == 1
    assert "arms_file" in err and "no such file" in err


@pytest.mark.parametrize("study", ARM_STUDIES)
def test_arms_file_without_a_needed_arm(study, tmp_path, capsys):
    code, err = bad_input(study, tmp_path, capsys, "arms_file: {arms}\n", THIRD_ARM)
    assert code == 2 and len(err.splitlines()) == 1
    assert "has no arm 'robot1'; it has: robot3" in err


def test_arm_control_takes_a_third_arm_by_name(tmp_path):
    from studies.cli import load_params
    from studies.framework import study_class

    (tmp_path / "arms.yaml").write_text(THIRD_ARM)
    study = study_class("arm-control")
    params_file = tmp_path / "p.yaml"
    params_file.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n"
                           "training_episodes: {robot3: 2}\n")
    params = load_params(study, params_file)
    study.validate(params)  # robot1's default episode count does not get in the way
    params_file.write_text(f"arms_file: {tmp_path / 'arms.yaml'}\narms: [robot3]\n")
    with pytest.raises(ValueError, match="sweep_minutes"):
        study.validate(load_params(study, params_file))
