"""Design 2's tools in Drake: the hand's drive, and what the tissue does to them."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.framework import DiagramBuilder

from airway.anatomy import Anatomy
from airway.attempt import Provider, condition, prepare_attempt, run_attempt, seat_design2_tools
from airway.device import load_devices, make_device
from airway.geometry import airway_geometry
from airway.plant import AddAirway, AddDesign2Tools, ExitPath, HandDrive
from airway.tissue import Specimen, Tissue
from plants.common.units import CM

STEADY = Provider(depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0, aim_sd_deg=0.0)


def cadaver(tongue_stiffness=120.0, tongue_preload=0.8, modulus_mpa=1.0,
            vallecula_cm=1.0) -> Specimen:
    tissue = Tissue(friction=0.12, lumen_open_fraction=0.1,
                    tongue_stiffness_n_per_m=tongue_stiffness, tongue_preload_n=tongue_preload,
                    epiglottis_modulus_mpa=modulus_mpa, epiglottis_rest_deg=60.0,
                    larynx_stiffness_n_per_m=800.0, arytenoid_stiffness_n_per_m=300.0,
                    cord_gap_cm=0.8, cord_stiffness_n_per_m=200.0, esophagus_open_cm=0.3,
                    neck_mobility=0.3)
    return Specimen(name="probe", kind="cadaver", specimen_type="full_body",
                    anatomy=Anatomy(vallecula_depth_cm=vallecula_cm), tissue=tissue)


@pytest.fixture(scope="module")
def device():
    return make_device("design2", None, load_devices())


def _drive(limit, snap):
    """A HandDrive on a finalized plant with the tools, and its context."""
    spec = cadaver()
    g = airway_geometry(spec.anatomy, spec.tissue)
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=2e-3), builder)
    tools = AddDesign2Tools(plant, g, spec.tissue, 0.4 * CM, 0.3, 1.0 * CM, 9.0 * CM, 1000.0)
    AddAirway(plant, g, spec.anatomy, spec.tissue, fold_lever=1.0 * CM)
    plant.Finalize()
    drive = HandDrive(plant, tools, limit=limit, speed=0.03, aim=np.deg2rad(15.0), snap=snap,
                      track_b=[0.009, 0.024], track_rise=[0.018, 0.030])
    return plant, tools, drive, drive.CreateDefaultContext()


def test_the_hand_never_pushes_past_its_force_limit_nor_pulls():
    plant, tools, drive, context = _drive(limit=12.0, snap=6.0)
    nq, nv = plant.num_positions(), plant.num_velocities()
    force_port, track_port = drive.get_output_port(0), drive.get_output_port(1)
    for phase, cap, joint in ((0, 12.0, tools.introducer), (1, 6.0, tools.slide)):
        for lag_m, speed in ((0.0, 0.0), (0.5, -1.0), (-0.5, 1.0), (0.01, 0.0)):
            x = np.zeros(nq + nv)
            drive.get_input_port().FixValue(context, x)
            context.SetTime(0.0)
            drive.start(context, phase)
            # 10 s on, the hand is far ahead of (or behind) a tool lagging by lag_m.
            context.SetTime(10.0)
            x[joint.position_start()] = 0.3 - lag_m
            x[nq + joint.velocity_start()] = speed
            drive.get_input_port().FixValue(context, x)
            force = force_port.Eval(context)
            push = np.hypot(force[tools.slide.velocity_start()],
                            force[tools.lateral.velocity_start()]) + abs(
                force[tools.introducer.velocity_start()])
            assert 0.0 <= drive.push(context) <= cap + 1e-12
            assert push == pytest.approx(drive.push(context))
            if lag_m > 0.1:
                assert drive.push(context) == pytest.approx(cap)  # far behind: at the limit
            if lag_m < -0.1:
                assert drive.push(context) == 0.0  # ahead of the hand: it does not pull
    # The track: 0.9 cm from the wall above its rise, 2.4 cm below it.
    x = np.zeros(nq + nv)
    drive.get_input_port().FixValue(context, x)
    assert track_port.Eval(context)[0] == pytest.approx(0.009)
    x[tools.slide.position_start()] = 0.05
    drive.get_input_port().FixValue(context, x)
    assert track_port.Eval(context)[0] == pytest.approx(0.024)
    with pytest.raises(ValueError, match="limit"):
        _drive(limit=0.0, snap=6.0)


def test_a_flap_too_stiff_to_lift_stays_down_in_the_simulated_state(device):
    soft = run_attempt(cadaver(modulus_mpa=1.0), device, STEADY, condition("clean"), 0)
    stiff = run_attempt(cadaver(modulus_mpa=5000.0), device, STEADY, condition("clean"), 0)
    # Same push, same fold contact: the soft flap turns up, the stiff one does not.
    assert soft.design2_lift_deg > 30.0 and abs(stiff.design2_lift_deg) < 2.0
    # Whether the sheath then gets past the unlifted flap is the growth's to say:
    # the sheath stage ran in both (no clearance rule decided it).
    assert stiff.growth_time_s > 0 and soft.growth_time_s > 0
    # The closed-form estimate sits beside the Drake reading, not in its place.
    assert np.isfinite(stiff.design2_lift_estimate_deg)


def _resisted(easy, hard) -> bool:
    """The harder tongue made the tools push harder (5 %) or lift the flap less (5 %)."""
    return (hard.design2_tool_force_n > 1.05 * easy.design2_tool_force_n
            or hard.design2_lift_deg < 0.95 * easy.design2_lift_deg)


def test_tongue_stiffness_changes_what_the_tools_meet(device):
    # In the default 1 cm pocket the assembly still reaches the fold and lifts the flap
    # upright, pushing harder on the stiffer tongue; in a shallow pocket the stiffer
    # tongue holds it back from the fold (less lift).
    for pocket_cm in (1.0, 0.5):
        soft = run_attempt(cadaver(tongue_stiffness=60.0, vallecula_cm=pocket_cm), device,
                           STEADY, condition("clean"), 0)
        stiff = run_attempt(cadaver(tongue_stiffness=240.0, vallecula_cm=pocket_cm), device,
                            STEADY, condition("clean"), 0)
        assert _resisted(soft, stiff), (pocket_cm, soft, stiff)
    assert stiff.design2_lift_deg < 0.95 * soft.design2_lift_deg


def test_tongue_preload_changes_what_the_tools_meet(device):
    # BMI and tongue volume act on the tongue's preload (airway.tissue.sample_cadaver).
    for pocket_cm in (1.0, 0.3):
        light = run_attempt(cadaver(tongue_preload=0.4, vallecula_cm=pocket_cm), device, STEADY,
                            condition("clean"), 0)
        heavy = run_attempt(cadaver(tongue_preload=2.4, vallecula_cm=pocket_cm), device, STEADY,
                            condition("clean"), 0)
        assert _resisted(light, heavy), (pocket_cm, light, heavy)
    assert heavy.design2_lift_deg < 0.95 * light.design2_lift_deg


def test_the_seat_is_read_off_the_introducer(device):
    d2 = dc.replace(device.devices.design2, introducer_seat_cm=0.6)
    shallow = dc.replace(device, devices=dc.replace(device.devices, design2=d2))
    deep = run_attempt(cadaver(), device, STEADY, condition("clean"), 0)
    high = run_attempt(cadaver(), shallow, STEADY, condition("clean"), 0)
    assert high.design2_seat_depth_cm < deep.design2_seat_depth_cm - 0.3
    assert deep.design2_seat_depth_cm == pytest.approx(deep.design2_seat_estimate_cm, abs=0.05)


def test_the_exit_path_parks_then_moves_at_its_speed_and_rests_at_its_end():
    path = ExitPath(park=(-0.04, 0.03), speed=0.05)
    context = path.CreateDefaultContext()
    out = path.get_output_port()
    np.testing.assert_allclose(out.Eval(context), [-0.04, 0.03, 0.0, 0.0])
    context.SetTime(1.0)
    path.start(context, [[0.01, 0.005], [0.05, 0.005], [0.05, 0.015]])
    context.SetTime(1.4)  # 2 cm along the first leg, moving down the wall
    np.testing.assert_allclose(out.Eval(context), [0.03, 0.005, 0.05, 0.0], atol=1e-12)
    context.SetTime(1.9)  # 4.5 cm: 0.5 cm up the second leg, toward the tongue base
    np.testing.assert_allclose(out.Eval(context), [0.05, 0.01, 0.0, 0.05], atol=1e-12)
    context.SetTime(9.0)
    position, velocity, done = path.target(context)
    assert done and np.allclose(position, [0.05, 0.015]) and not velocity.any()
    with pytest.raises(ValueError, match="3 \\(a, b\\) pairs"):
        path.start(context, [[0.0, 0.0]])


def test_the_snap_carries_the_exit_past_a_lifted_flap_and_stops_on_an_unlifted_one(device):
    def seat(modulus_mpa):
        spec = cadaver(modulus_mpa=modulus_mpa)
        placement, tissue, g = prepare_attempt(spec, STEADY, condition("clean"), 0)
        return seat_design2_tools(g, spec, tissue, device, STEADY, placement), g

    lifted, g = seat(1.0)
    assert lifted.reached and lifted.exit_reached
    assert lifted.exit_ab[0] > g.a_hinge  # below the hinge, under the flap
    stiff, g = seat(5000.0)
    # The flap stays near its 60 deg rest, its tip on the wall: the exit stops above it.
    assert stiff.reached and not stiff.exit_reached
    assert stiff.exit_ab[0] < g.a_hinge
    assert abs(np.rad2deg(stiff.exit_tilt) - 60.0) < 5.0
