"""Airway layout, the Drake proxy and sizing."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from airway.anatomy import (
    TONGUE_DENSITY_KG_PER_M3,
    TONGUE_REF_VOLUME_CM3,
    Anatomy,
    sample_itg,
    tongue_mass,
    tongue_scale,
)
from airway.geometry import airway_geometry, epiglottis_hinge_stiffness, pharyngeal_turn
from airway.plant import AddAirway, airway_adder
from airway.sizing import (
    coverage,
    largest_covered_sd,
    nearest_size,
    spread_coverage,
    tile_centers,
)
from airway.tissue import load_cadaver_set, load_mannequins, sample_cadaver
from plants.common.units import CM
from plants.vine.path import PathSection, PathSpec
from plants.vine.plant import AddVineRobot, preformed_bends
from plants.vine.plant_params import Scenario, VinePlantParams, validate_scenario


def test_glottis_sits_where_the_itg_puts_it():
    man = load_mannequins()["trucorp_normal"]
    g = airway_geometry(man.anatomy, man.tissue)
    # path along the ETT reference (1 cm off the PPW): oral leg + drop to the glottis
    assert (g.oral_depth - 0.01) + g.a_glottis == pytest.approx(man.anatomy.itg_cm * 0.01)
    assert g.a_arytenoid - g.a_hinge == pytest.approx(man.anatomy.inlet_length_cm * 0.01)
    a, b = g.local(g.point(0.03, 0.01))
    assert (a, b) == pytest.approx((0.03, 0.01))


def test_locked_neck_sharpens_the_turn_and_stiff_flaps_are_stiffer():
    assert pharyngeal_turn(0.0) > pharyngeal_turn(1.0)
    man = load_mannequins()["trucorp_normal"]
    soft = dc.replace(man.tissue, epiglottis_modulus_mpa=1.0)
    assert epiglottis_hinge_stiffness(man.anatomy, man.tissue) == pytest.approx(
        6.0 * epiglottis_hinge_stiffness(man.anatomy, soft))


def test_sampled_cadavers_always_lay_out():
    rng = np.random.default_rng(3)
    cadavers = load_cadaver_set()
    for kind in ("full_body", "bust", "head"):
        for _ in range(30):
            s = sample_cadaver(rng, kind, cadavers)
            g = airway_geometry(s.anatomy, s.tissue, neck_mobility=0.0)
            assert g.a_hinge > g.oral_half_height
    head = sample_cadaver(np.random.default_rng(0), "head", cadavers)
    full = sample_cadaver(np.random.default_rng(0), "full_body", cadavers)
    assert head.tissue.larynx_stiffness_n_per_m < full.tissue.larynx_stiffness_n_per_m


def test_airway_builds_into_the_vine_plant_with_free_tissue_joints():
    man = load_mannequins()["trucorp_normal"]
    g = airway_geometry(man.anatomy, man.tissue)
    builder = DiagramBuilder()
    robot = AddVineRobot(builder, VinePlantParams(segment_count=5), Scenario(),
                         add_bodies=airway_adder(g, man.anatomy, man.tissue))
    airway = robot.extras
    assert set(airway.joints) == {"tongue", "epiglottis", "larynx", "arytenoid", "cords"}
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = robot.plant.GetMyContextFromRoot(context)
    assert airway.epiglottis_tilt(robot.plant, plant_context) == pytest.approx(g.epiglottis_rest)
    assert airway.positions(robot.plant, plant_context)["tongue"] == pytest.approx(g.tongue_rest)


def test_preformed_shape_and_clamp_are_checked():
    p = VinePlantParams(segment_count=10, segment_length_cm=1.0)
    path = PathSpec(sections=[PathSection(length_cm=3.0, turn_deg=-90.0, turn_radius_cm=2.0),
                              PathSection(length_cm=5.0)])
    rest = preformed_bends(Scenario(preformed_path=path), p)
    assert rest[:2] == pytest.approx([0.0, 0.0])
    assert np.rad2deg(rest.sum()) == pytest.approx(-90.0, abs=1.0)
    with pytest.raises(ValueError, match="clamped_bends"):
        validate_scenario(Scenario(clamped_bends=-1), p)


def test_three_sizes_tile_the_prior():
    itg = sample_itg(np.random.default_rng(0), 50000)
    centers = tile_centers(itg, 1.5)
    assert np.diff(centers) == pytest.approx([3.0, 3.0])
    assert coverage(itg, centers, 1.5) > 0.995
    assert coverage(itg, centers, 0.5) < 0.8
    u = np.linspace(0.0, 10.0, 10001)
    assert coverage(u, [1.0], 1.0) == pytest.approx(0.2, abs=1e-3)
    assert nearest_size({"a": 10.0, "b": 12.0}, 11.2) == "b"


def test_wider_spreads_lose_coverage():
    itg = sample_itg(np.random.default_rng(0), 20000)
    curve = spread_coverage(itg, [0.5, 1.0, 2.0], 1.5)
    assert curve[:, 0] == pytest.approx(itg.std() * np.array([0.5, 1.0, 2.0]))
    assert curve[0, 1] == 1.0 and curve[2, 1] < curve[1, 1] < 1.0
    assert largest_covered_sd(curve, 0.995) == pytest.approx(curve[1, 0])
    assert np.isnan(largest_covered_sd(curve, 1.1))


def test_anatomy_defaults_lay_out():
    g = airway_geometry(Anatomy(), load_cadaver_set().base)
    assert g.a_cords > g.a_arytenoid > g.a_glottis > g.a_hinge


def _airway_plant(anatomy, tissue):
    """The airway alone in a finalized plant: (plant, scene graph inspector, Airway)."""
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=2e-3), builder)
    g = airway_geometry(anatomy, tissue)
    airway = AddAirway(plant, g, anatomy, tissue)
    plant.Finalize()
    return plant, scene_graph.model_inspector(), airway, g


def _shape(plant, inspector, body, name):
    for gid in plant.GetCollisionGeometriesForBody(plant.GetBodyByName(body)):
        if inspector.GetName(gid).endswith(name):
            return inspector.GetShape(gid), inspector.GetPoseInFrame(gid)
    raise KeyError(name)


def test_tongue_volume_sets_the_tongue_bodys_mass_and_size():
    tissue = load_cadaver_set().base
    small = dc.replace(Anatomy(), tongue_volume_cm3=50.0)
    big = dc.replace(Anatomy(), tongue_volume_cm3=100.0)
    assert tongue_mass(big) == pytest.approx(TONGUE_DENSITY_KG_PER_M3 * 100e-6)
    assert tongue_scale(dc.replace(Anatomy(), tongue_volume_cm3=TONGUE_REF_VOLUME_CM3)) == 1.0
    built = {}
    for name, anatomy in (("small", small), ("big", big)):
        plant, inspector, _, _ = _airway_plant(anatomy, tissue)
        base, _ = _shape(plant, inspector, "tongue", "tongue_base")
        ramp, _ = _shape(plant, inspector, "tongue", "tongue_ramp")
        built[name] = (plant.GetBodyByName("tongue").default_mass(), base.depth(), ramp.width())
    assert built["big"][0] == pytest.approx(2.0 * built["small"][0])
    # The base's thickness (anterior of its face) scales with the tongue's size.
    assert built["big"][1] / built["small"][1] == pytest.approx(2.0 ** (1 / 3))
    assert built["big"][2] > built["small"][2]  # the ramp reaches further forward


def test_the_vallecula_sets_where_the_tongue_base_ends():
    tissue = load_cadaver_set().base
    for depth in (0.6, 1.3):
        anatomy = dc.replace(Anatomy(), vallecula_depth_cm=depth)
        plant, inspector, _, g = _airway_plant(anatomy, tissue)
        assert g.a_hinge - g.a_vallecula == pytest.approx(depth * CM)
        box, X = _shape(plant, inspector, "tongue", "tongue_base")
        # The box's lower end (pharynx frame x = a) is the vallecula's rim.
        assert X.translation()[0] + box.width() / 2 == pytest.approx(g.a_vallecula)
    # In a short pharynx a deep vallecula is capped: half the span stays tongue face.
    short = dc.replace(Anatomy(), itg_cm=10.5, oral_depth_cm=7.9, vallecula_depth_cm=2.0)
    g = airway_geometry(short, tissue)
    assert g.a_hinge - g.a_vallecula == pytest.approx(0.5 * (g.a_hinge - g.oral_half_height))
    assert g.a_vallecula > g.oral_half_height


def test_taller_arytenoids_put_the_cords_deeper():
    tissue = load_cadaver_set().base
    low, high = (airway_geometry(dc.replace(Anatomy(), arytenoid_height_cm=h), tissue)
                 for h in (0.5, 1.1))
    assert high.a_arytenoid == pytest.approx(low.a_arytenoid)
    assert high.a_cords - low.a_cords == pytest.approx(0.75 * 0.6 * CM)
