"""The Drake intubation attempt, the surrogate, and their inputs."""

import dataclasses as dc

import numpy as np
import pytest

from airway.anatomy import Anatomy
from airway.attempt import OUTCOMES, Provider, condition, provider, run_attempt
from airway.device import Device, check_reach, load_devices, make_device, validate_devices
from airway.fast import fast_attempt, load_fast_params
from airway.tissue import Specimen, Tissue, mannequin, sample_cadaver, tissue_at_attempt

STEADY = Provider(depth_sd_cm=0.0, angle_sd_deg=0.0, seat_sd_cm=0.0)
FAST = load_fast_params()


def surrogate(specimen, device, who, where, seed):
    """``fast_attempt`` with the default constants, called like ``run_attempt``."""
    return fast_attempt(specimen, device, who, where, seed, FAST)


@pytest.fixture(scope="module")
def devices():
    return load_devices()


def sized(devices, itg_cm):
    """A design-1 device whose one size is centred on ``itg_cm``."""
    d1 = dc.replace(devices.design1, sizes={"probe": float(itg_cm)})
    return Device("design1", "probe", dc.replace(devices, design1=d1))


def test_unknown_names_and_bad_devices_raise_naming_the_field(devices):
    with pytest.raises(ValueError, match="mannequin must be one of"):
        mannequin("ambu_normal")
    with pytest.raises(ValueError, match="size must be one of"):
        make_device("design1", "huge", devices)
    with pytest.raises(ValueError, match="design must be one of"):
        make_device("design3", None, devices)
    with pytest.raises(ValueError, match="pump.limit_kpa"):
        validate_devices(dc.replace(devices, pump=dc.replace(devices.pump, limit_kpa=50.0)))
    with pytest.raises(ValueError, match="yield_pressure_kpa"):
        sheath = dc.replace(devices.design2.sheath, yield_pressure_kpa=40.0)
        validate_devices(dc.replace(devices, design2=dc.replace(devices.design2, sheath=sheath)))
    with pytest.raises(ValueError, match="provider must be one of"):
        provider("surgeon")
    with pytest.raises(ValueError, match="specimen_type"):
        sample_cadaver(np.random.default_rng(0), "torso")


def test_a_size_far_off_the_itg_is_attempted_and_a_branch_past_the_body_is_refused(devices):
    spec = mannequin("trucorp_normal")
    far = sized(devices, spec.anatomy.itg_cm + 5.0)
    check_reach(far, spec.anatomy.itg_cm)  # 5 cm off: placed, the mechanics decides
    drake = run_attempt(spec, far, STEADY, condition("clean"), 0)
    fast = surrogate(spec, far, STEADY, condition("clean"), 0)
    assert drake.failure_mode in OUTCOMES and fast.failure_mode in OUTCOMES
    # The branch beyond the primary body's material (20 cm + the 1.5 cm exit) is no device.
    past = sized(devices, 25.0)
    with pytest.raises(ValueError, match="beyond the primary body's reach"):
        check_reach(past, spec.anatomy.itg_cm)
    with pytest.raises(ValueError, match="beyond the primary body's reach"):
        run_attempt(spec, past, STEADY, condition("clean"), 0)
    with pytest.raises(ValueError, match="beyond the primary body's reach"):
        surrogate(spec, past, STEADY, condition("clean"), 0)


def test_lubricant_wears_off_and_is_renewed():
    spec = mannequin("trucorp_normal")
    f = [tissue_at_attempt(dc.replace(spec, attempt=k)).friction for k in range(7)]
    assert f[0] < f[1] < f[4] and f[5] == pytest.approx(f[0]) and f[6] == pytest.approx(f[1])
    cad = sample_cadaver(np.random.default_rng(1), "full_body")
    k0 = tissue_at_attempt(cad).tongue_stiffness_n_per_m
    k3 = tissue_at_attempt(dc.replace(cad, attempt=3)).tongue_stiffness_n_per_m
    assert k3 == pytest.approx(k0 * (1 - cad.tissue.drain_per_attempt) ** 3)


def test_mannequin_intubates_below_the_pump_limit_and_same_seed_same_outcome(devices):
    spec = mannequin("trucorp_normal")
    device = sized(devices, spec.anatomy.itg_cm)
    a = run_attempt(spec, device, provider("expert"), condition("clean"), 7)
    b = run_attempt(spec, device, provider("expert"), condition("clean"), 7)
    assert a.success, a
    assert a.peak_pressure_kpa < devices.pump.limit_kpa - 1.0
    assert dc.replace(a, wall_s=0.0) == dc.replace(b, wall_s=0.0)
    assert surrogate(spec, device, provider("expert"), condition("clean"), 7).success


def test_free_growth_runs_at_the_closed_form_pressure(devices):
    """A straight, open airway: the sheath grows at Y + C / A + v / phi with v = Q / A."""
    from airway.attempt import _CHUNK, _pump_stage
    from airway.device import vine_params
    from plants.vine.plant_params import Scenario
    from plants.vine.simulation import VineSimulation

    body = dc.replace(devices.design2.sheath, turn_deg=0.0, capstan_mu=0.0)
    params = vine_params(body, devices, 0.2)
    sim = VineSimulation(params, Scenario(), chunk_s=_CHUNK)
    stage = _pump_stage(sim, body.length_cm * 1e-2, params.area, devices.pump)
    speed = devices.pump.flow_cm3_per_s * 1e-6 / params.area
    closed = params.yield_pressure + params.hold_tension_n / params.area + speed / (
        params.extensibility)
    assert stage.full
    # The plateau sits above the closed form by the chain's hand-over loss: each
    # full segment idles a step or two before the next one moves (about 20 % of
    # the speed at 1 cm segments), so the pump holds a little more pressure.
    log = sim.log.arrays()
    plateau = np.median(log["pressure"][len(log["pressure"]) // 2:])
    assert closed < plateau < 1.25 * closed
    assert stage.peak_pressure >= plateau
    assert body.length_cm * 1e-2 / speed < stage.time_s < 1.6 * body.length_cm * 1e-2 / speed


def test_a_branch_outside_its_window_misses(devices):
    spec = mannequin("trucorp_normal")
    for offset in (-3.0, 2.5):
        device = sized(devices, spec.anatomy.itg_cm + offset)
        drake = run_attempt(spec, device, STEADY, condition("clean"), 0)
        fast = surrogate(spec, device, STEADY, condition("clean"), 0)
        assert not drake.success and not fast.success, (offset, drake, fast)


def stiff_flap_cadaver(modulus_mpa: float) -> Specimen:
    tissue = Tissue(friction=0.12, lumen_open_fraction=0.1, tongue_stiffness_n_per_m=120.0,
                    tongue_preload_n=0.8, epiglottis_modulus_mpa=modulus_mpa,
                    epiglottis_rest_deg=60.0, larynx_stiffness_n_per_m=800.0,
                    arytenoid_stiffness_n_per_m=300.0, cord_gap_cm=0.8,
                    cord_stiffness_n_per_m=200.0, esophagus_open_cm=0.3, neck_mobility=0.3)
    return Specimen(name="flap", kind="cadaver", specimen_type="full_body", anatomy=Anatomy(),
                    tissue=tissue)


def test_an_epiglottis_stiffer_than_the_device_can_lift_blocks_the_sheath(devices):
    device = make_device("design2", None, devices)
    stiff = stiff_flap_cadaver(5000.0)
    soft = stiff_flap_cadaver(1.0)
    # Drake: the unlifted flap leans on the wall; the snap's exit stops on it, and the
    # sheath, grown from there, stalls against it at the pump's limit.
    blocked = run_attempt(stiff, device, STEADY, condition("clean"), 0)
    assert blocked.failure_mode == "stuck_pressure_limit"
    assert blocked.epiglottis_tilt_deg > 50.0  # still over the inlet
    assert run_attempt(soft, device, STEADY, condition("clean"), 0).success
    # The surrogate's closed form calls an unlifted flap folded.
    assert surrogate(stiff, device, STEADY, condition("clean"), 0).failure_mode == \
        "epiglottis_folded"
    assert surrogate(soft, device, STEADY, condition("clean"), 0).failure_mode != \
        "epiglottis_folded"


def test_design2_short_of_the_vallecula_is_wrong_depth_in_both(devices):
    # Drake: the assembly's slide stops 1 cm past the introducer, far above the fold.
    d2 = dc.replace(devices.design2, throw_cm=[0.5, 1.0])
    device = Device("design2", "one_size", dc.replace(devices, design2=d2))
    spec = stiff_flap_cadaver(1.0)
    assert run_attempt(spec, device, STEADY, condition("clean"), 0).failure_mode == "wrong_depth"
    assert surrogate(spec, device, STEADY, condition("clean"), 0).failure_mode == "wrong_depth"


def test_soiled_airway_raises_friction_and_locks_the_neck():
    clean, soiled = condition("clean"), condition("soiled")
    assert soiled.friction_factor > clean.friction_factor
    assert soiled.neck_mobility_factor < clean.neck_mobility_factor


def test_replays_open_with_the_camera_on_the_airway():
    from airway.attempt import aim_camera, prepare_attempt

    class Camera:
        def SetCameraPose(self, camera_in_world, target_in_world):
            self.camera, self.target = np.asarray(camera_in_world), np.asarray(target_in_world)

    spec = mannequin("trucorp_normal")
    g = prepare_attempt(spec, STEADY, condition("clean"), 0)[2]
    camera = Camera()
    aim_camera(camera, g)
    glottis = g.point(g.a_glottis, 0.0)
    # between the incisors (the origin) and below the glottis, in the sagittal plane
    assert 0.0 < camera.target[0] < glottis[0] + 0.02 and camera.target[1] < 0.0
    assert camera.target[2] == 0.0
    view = camera.camera - camera.target
    assert view[2] > 0.2 and abs(view[0]) < 1e-12 and -0.1 < view[1] < 0.0
