"""Self-contact: non-adjacent segments of the arm do not pass through each other."""

import dataclasses as dc

import numpy as np
import pytest

from plants.arm.params import load_arm
from plants.arm.plant import arm_contact_properties, segment_centres, self_overlap
from plants.arm.sensors import MarkerParams
from plants.arm.simulation import ArmSimulation


def _folded_overlap_mm(self_contact: bool) -> float:
    # Four times the fitted muscle force and two muscles on: the body curls
    # past 360 deg, so the tip comes round onto the body.
    arm = dc.replace(load_arm("robot2"), muscle_force_factor=1.5, self_contact=self_contact)
    sim = ArmSimulation(arm, MarkerParams(count=arm.segment_count, noise_mm=0.0))
    duty = np.full(len(arm.muscles), arm.duty_range[0])
    duty[:2] = arm.duty_range[1]
    worst = 0.0
    for _ in range(6):
        sim.run(np.tile(duty, (20, 1)), 60.0)
        centres = segment_centres(arm, sim.plant, sim.plant_context, sim.station.arm.segments)
        worst = max(worst, self_overlap(arm, centres))
    return 1e3 * worst


def test_self_contact_stops_a_fold_that_would_pass_through():
    assert _folded_overlap_mm(True) <= 1.0
    assert _folded_overlap_mm(False) > 10.0


def test_self_overlap_hand_values():
    arm = dc.replace(load_arm("robot2"), contact_diameter_cm=4.0)
    # Four centres on a line 5 cm apart except the last, 1 cm from the second:
    # the non-adjacent pairs (0, 2), (0, 3), (1, 3) overlap at most 4 - 1 = 3 cm.
    centres = np.array([[0, 0, 0], [0.05, 0, 0], [0.10, 0, 0], [0.06, 0, 0]])
    assert self_overlap(arm, centres) == pytest.approx(0.03)
    # Adjacent spheres (1 cm apart here) do not count.
    assert self_overlap(arm, centres[:2] * [0.2, 1, 1]) == 0.0
    assert self_overlap(arm, np.arange(12)[:, None] * [0.05, 0, 0]) == 0.0


def test_contact_properties_carry_the_arms_material():
    arm = load_arm("robot1")
    properties = arm_contact_properties(arm)
    assert properties.GetProperty("material", "point_contact_stiffness") == (
        arm.contact_stiffness_n_per_m)
    assert properties.GetProperty("material", "hunt_crossley_dissipation") == (
        arm.contact_dissipation_s_per_m)
