"""Arms files: loading, the errors for bad ones, defaults, and the force-factor fit command."""

import pytest

from plants.arm import calibration
from plants.arm.params import (
    arm_names,
    default_markers,
    display_name,
    load_arm,
    load_arms,
    short_name,
)
from tests.arm_files import small_arm

SMALL_ARM = small_arm("small")


@pytest.fixture
def arms_file(tmp_path):
    path = tmp_path / "arms.yaml"
    path.write_text(SMALL_ARM)
    return path


def test_default_file_lists_both_robots_and_the_sec42_arm():
    # helical_sec42: Robot 2's body on the Clippard flow valves of Sec. 4.2.
    assert set(arm_names()) == {"robot1", "robot2", "helical_sec42"}
    arms = load_arms(["robot2", "robot1"])
    assert list(arms) == ["robot2", "robot1"]
    assert len(arms["robot1"].muscles) == 4 and len(arms["robot2"].muscles) == 3


def test_own_file(arms_file):
    arm = load_arm("small", arms_file)
    assert arm.segment_count == 4 and arm.antagonist_pairs == [[0, 1]]
    assert arm.muscles[1].angle_deg == 180.0


def test_unknown_key_names_the_field(tmp_path):
    path = tmp_path / "arms.yaml"
    path.write_text(SMALL_ARM.replace("  segment_count: 4\n",
                                      "  segment_count: 4\n  colour: red\n"))
    with pytest.raises(ValueError, match=r"small\.colour is not a parameter of ArmParams"):
        load_arm("small", path)


def test_unknown_muscle_key_names_the_muscle(tmp_path):
    path = tmp_path / "arms.yaml"
    path.write_text(SMALL_ARM.replace("{angle_deg: 180.0,", "{angle: 180.0,"))
    with pytest.raises(ValueError, match=r"small\.muscles\[1\]\.angle is not a parameter"):
        load_arm("small", path)


def test_missing_file(tmp_path):
    with pytest.raises(ValueError, match=r"arms_file .*nowhere\.yaml: no such file"):
        load_arm("robot1", tmp_path / "nowhere.yaml")


def test_missing_arm_lists_the_arms(arms_file):
    with pytest.raises(ValueError, match=r"has no arm 'robot1'; it has: small"):
        load_arm("robot1", arms_file)


def test_bad_value_names_arm_and_field(tmp_path):
    path = tmp_path / "arms.yaml"
    path.write_text(SMALL_ARM.replace("segment_count: 4", "segment_count: 1"))
    with pytest.raises(ValueError, match=r"arm 'small': segment_count must be an integer >= 2"):
        load_arm("small", path)
    path.write_text(SMALL_ARM.replace("segment_count: 4", "segment_count: four"))
    with pytest.raises(ValueError, match=r"small\.segment_count = 'four'"):
        load_arm("small", path)


def test_arm_lists():
    with pytest.raises(ValueError, match="at least one arm"):
        load_arms([])
    with pytest.raises(ValueError, match="must not repeat"):
        load_arms(["robot1", "robot1"])


def test_default_markers_follow_segment_count(arms_file):
    assert default_markers(load_arm("robot1")).count == 4  # Robot 1's own four on 12 segments
    small = default_markers(load_arm("small", arms_file), rate_hz=30.0)
    assert small.layout == "backbone" and small.count == 2 and small.rate_hz == 30.0


def test_names():
    assert short_name("robot1") == "r1" and short_name("robot2") == "r2"
    assert short_name("robot3") == "robot3"
    assert display_name("robot2") == "Robot 2" and display_name("small") == "small"


def test_fit_command(arms_file, capsys):
    code = calibration.main([str(arms_file), "small", "--curvature-deg", "90",
                             "--iterations", "2", "--settle-s", "1.0"])
    out = capsys.readouterr().out
    assert code == 0, out
    factor = float(out.split()[1])
    assert 0.05 < factor < 2.0 and "small" in out


@pytest.mark.parametrize("argv, words", [
    (["{file}", "robot1", "--curvature-deg", "90"], "has no arm 'robot1'"),
    (["{dir}/none.yaml", "small", "--curvature-deg", "90"], "no such file"),
    (["{file}", "small"], "--curvature-deg"),
    (["{file}", "small", "--curvature-deg", "-5"], "--curvature-deg must be"),
    (["{file}", "small", "--curvature-deg", "90", "--low", "1", "--high", "0.5"], "0 < low < high"),
])
def test_fit_command_bad_input(arms_file, capsys, argv, words):
    argv = [a.format(file=arms_file, dir=arms_file.parent) for a in argv]
    assert calibration.main(argv) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1


def test_fit_command_unreachable_curvature(arms_file, capsys):
    assert calibration.main([str(arms_file), "small", "--curvature-deg", "1000",
                             "--settle-s", "1.0"]) == 2
    assert "is not bracketed" in capsys.readouterr().err
