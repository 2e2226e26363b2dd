"""Meshcat framing of a vine scene: the camera on the robot, the laid path beside it."""

import numpy as np
from pydrake.geometry import Rgba

from plants.common.units import CM
from plants.vine.path import centerline, compile_path
from plants.vine.plant_params import Scenario

PATH_COLOR = Rgba(0.15, 0.35, 0.85, 1.0)


def _laid_path(scenario: Scenario) -> np.ndarray:
    """The initial path's centreline in the world (m), as rows (x, y)."""
    if scenario.initial_path is None:
        return np.zeros((0, 2))
    local = centerline(compile_path(scenario.initial_path))
    heading = np.deg2rad(scenario.base_heading_deg)
    R_WB = np.array([[np.cos(heading), -np.sin(heading)], [np.sin(heading), np.cos(heading)]])
    return local @ R_WB.T + np.array([scenario.base_x_cm, scenario.base_y_cm]) * CM


def _extent_points(scenario: Scenario, reach: float) -> np.ndarray:
    """Points (m) the view must hold: base, laid path, obstacles and the reach ahead."""
    heading = np.deg2rad(scenario.base_heading_deg)
    base = np.array([scenario.base_x_cm, scenario.base_y_cm]) * CM
    points = [base[None, :], (base + reach * np.array([np.cos(heading), np.sin(heading)]))[None],
              _laid_path(scenario)]
    for obstacle in scenario.obstacles:
        centre = np.array([obstacle.x_cm, obstacle.y_cm]) * CM
        size = (obstacle.radius_cm if obstacle.kind == "peg" else max(obstacle.size_cm) / 2) * CM
        points.append(centre + size * np.array([[1, 1], [-1, -1]]))
    return np.vstack(points)


def frame_scene(meshcat, scenario: Scenario, reach: float = 0.0) -> None:
    """Points the camera at the robot and its obstacles and draws the laid path.

    Call before publishing or recording, so a saved replay opens on the scene.

    Args:
        meshcat: the Meshcat the simulation draws into.
        scenario: the scene (base pose, laid path, obstacles).
        reach: how far (m) ahead of the base along its heading the view
            must reach besides the laid path and obstacles (room to grow).
    """
    path = _laid_path(scenario)
    if len(path) > 1:
        meshcat.SetLine("/scene/laid_path", np.vstack([path.T, np.zeros(len(path))]), 3.0,
                        PATH_COLOR)
    points = _extent_points(scenario, reach)
    low, high = points.min(axis=0), points.max(axis=0)
    centre = (low + high) / 2
    span = max(float(np.max(high - low)), 0.2)
    # From above and a little in front (-y), so the planar body reads as a plan
    # view that still shows the pegs' height.
    meshcat.SetCameraPose(camera_in_world=np.array([centre[0], centre[1] - 0.5 * span, 1.2 * span]),
                          target_in_world=np.array([centre[0], centre[1], 0.0]))
