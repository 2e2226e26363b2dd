import dataclasses as dc

import numpy as np
import pytest

from plants.common.units import CM
from plants.vine.experiments import onset_pressure
from plants.vine.path import compile_path
from plants.vine.plant_params import VinePlantParams, obstacle_distance
from plants.vine.scenes import (
    PegCourse,
    TransverseTest,
    anchored_scenario,
    peg_scenario,
    three_peg_scenario,
    validate_peg_course,
    validate_transverse_test,
    wall_scenario,
    wrap_scenario,
)
from plants.vine.visualization import frame_scene


def test_peg_course_lays_the_body_against_every_peg():
    course = PegCourse()
    scenario = peg_scenario(2.4, 3, course, srm_gap_cm=20.0)
    assert len(scenario.obstacles) == 3
    length = compile_path(scenario.initial_path).length / CM
    assert scenario.srm_position_cm == pytest.approx(length - 20.0)
    wrap = course.peg_diameter_cm / 2 + 1.2
    assert course.path(3, 2.4).sections[0].turn_radius_cm == pytest.approx(wrap)


def test_wall_sits_just_past_the_tip():
    radius_cm = 1.2
    scenario = wall_scenario(20.0, 30.0, radius_cm, gap_cm=0.05)
    (wall,) = scenario.obstacles
    gap = obstacle_distance(wall, np.array([20.0, 0.0]) * CM)
    assert gap == pytest.approx((radius_cm + 0.05) * CM)
    assert not scenario.hold_initial_shape


def test_wrap_scenario_has_a_cylinder_only_when_wrapped():
    assert wrap_scenario(0.0, 9.25, 2.4).obstacles == []
    (peg,) = wrap_scenario(np.pi, 9.25, 2.4).obstacles
    assert peg.radius_cm == pytest.approx(9.25 / 2)


def test_three_pegs_alternate_sides_and_anchor_peg_touches_the_body():
    pegs = three_peg_scenario(2.4, PegCourse()).obstacles
    assert [np.sign(p.y_cm) for p in pegs] == [1, -1, 1]
    scenario, centre = anchored_scenario(40.0, 45.0, 20.0, 2.5, 2.4, 2.0)
    assert scenario.hold_initial_shape and len(scenario.obstacles) == 1
    assert np.hypot(*(centre - np.array([40.0, 0.0]))) > 2.5


@pytest.mark.parametrize("field, value", [("row_gap_cm", 0.0), ("max_pegs", 0),
                                          ("srm_tip_gap_cm", -1.0)])
def test_bad_peg_course_names_the_field(field, value):
    with pytest.raises(ValueError, match=f"peg_course.{field}"):
        validate_peg_course(dc.replace(PegCourse(), **{field: value}))


def test_bad_transverse_grid_names_the_field():
    with pytest.raises(ValueError, match="transverse.incidence_deg"):
        validate_transverse_test(TransverseTest(free_length_cm=[10.0], incidence_deg=[95.0]))


def test_onset_bisection_finds_eq_2_2_on_a_straight_body():
    robot = VinePlantParams(segment_count=6, time_step_ms=2.0)
    scenario = wrap_scenario(0.0, 9.25, robot.diameter_cm, lead_cm=4.0, tail_cm=2.0)
    onset = onset_pressure(robot, scenario, robot.yield_pressure_kpa,
                           2 * robot.threshold_pressure() / 1e3, 6, 0.1)
    assert onset == pytest.approx(robot.threshold_pressure() / 1e3, rel=0.05)
    with pytest.raises(ValueError, match="does not grow at the upper bound"):
        onset_pressure(robot, scenario, robot.yield_pressure_kpa, robot.yield_pressure_kpa + 1e-3,
                       2, 0.1)


class _Recorder:
    def __init__(self):
        self.lines, self.camera = {}, None

    def SetLine(self, path, points, width, rgba):
        self.lines[path] = points

    def SetCameraPose(self, camera_in_world, target_in_world):
        self.camera = (camera_in_world, target_in_world)


def test_camera_looks_at_the_pegs_and_the_laid_path_is_drawn():
    scenario = peg_scenario(2.4, 2, PegCourse())
    meshcat = _Recorder()
    frame_scene(meshcat, scenario)
    points = meshcat.lines["/scene/laid_path"]
    assert points.shape[0] == 3 and points.shape[1] > 10
    camera, target = meshcat.camera
    pegs = np.array([[o.x_cm, o.y_cm] for o in scenario.obstacles]) * CM
    low, high = np.minimum(pegs.min(axis=0), 0.0), pegs.max(axis=0)
    assert np.all(target[:2] >= low) and np.all(target[:2] <= high) and target[2] == 0.0
    assert camera[2] > np.max(high - low)
