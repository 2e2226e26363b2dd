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
