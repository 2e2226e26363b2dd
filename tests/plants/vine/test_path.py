import dataclasses as dc

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plants.common.units import CM, KPA
from plants.vine.body import EvertingBody
from plants.vine.buckling import critical_pressure, theta_min
from plants.vine.path import (
    PathSection,
    PathSpec,
    VineProperties,
    axial_contacts,
    body_curvature,
    centerline,
    compile_path,
    concentric_wrap_path,
    evaluation_positions,
    required_pressure,
    tail_wrap_angle,
)

Y, C, MU = 3000.0, 0.08, 0.25
R = 0.012
AREA = np.pi * R**2


BODY_KEYS = {"diameter_cm", "yield_pressure_kpa", "hold_tension_n", "capstan_mu"}


def vine(**kw):
    body = EvertingBody(diameter_cm=2 * R / CM, yield_pressure_kpa=Y / KPA, hold_tension_n=C,
                        capstan_mu=MU)
    body = dc.replace(body, **{k: v for k, v in kw.items() if k in BODY_KEYS})
    kw = {k: v for k, v in kw.items() if k not in BODY_KEYS}
    values = dict(body=body, wall_mu=0.3,
                  axial_stiffness=2.5e4, shear_stiffness=5e2, material_length=10.0)
    values.update(kw)
    return VineProperties(**values)


def two_bends():
    return compile_path(PathSpec(sections=[
        PathSection(length_cm=10, turn_deg=90),
        PathSection(length_cm=10, turn_deg=-45),
        PathSection(length_cm=10),
    ]))


def test_compile_positions():
    g = two_bends()
    assert g.length == pytest.approx(0.30)
    np.testing.assert_allclose(g.bend_start, [0.10, 0.20])
    np.testing.assert_allclose(g.bend_angle, [np.pi / 2, np.pi / 4])
    assert g.contact_position.size == 0


def test_straight_path_is_yield_plus_hold_tension():
    g = compile_path(PathSpec(sections=[PathSection(length_cm=50)]))
    p = required_pressure([0.0, 0.25, 0.5], g, vine())
    np.testing.assert_allclose(p, Y + C / AREA)


def test_compound_capstan_over_bends_passed():
    g = two_bends()
    p = required_pressure([0.05, 0.15, 0.25], g, vine())
    expected = Y + C * np.exp(MU * np.array([0.0, np.pi / 2, 3 * np.pi / 4])) / AREA
    np.testing.assert_allclose(p, expected)


def test_printed_per_bend_sum():
    g = two_bends()
    p = required_pressure([0.25], g, vine(capstan_model="per_bend"))
    expected = Y + C * (np.exp(MU * np.pi / 2) + np.exp(MU * np.pi / 4)) / AREA
    assert p[0] == pytest.approx(expected)


def test_loose_tail_leaves_bends_behind():
    # 0.3 m of material: at s = 0.25 the tail occupies [0.2, 0.25], past both bends
    # except the one at 0.2.
    g = two_bends()
    short = vine(material_length=0.3)
    assert tail_wrap_angle([0.25], g, short)[0] == pytest.approx(np.pi / 4)
    assert tail_wrap_angle([0.15], g, short)[0] == pytest.approx(np.pi / 2)
    assert body_curvature([0.25], g)[0] == pytest.approx(3 * np.pi / 4)


def test_rolled_tail_only_feels_recent_curvature():
    g = two_bends()
    rolled = vine(tail="tip_store", tip_tail_length=0.08, tip_store_extra_pressure=500.0)
    p = required_pressure([0.15, 0.25, 0.29], g, rolled)
    expected = Y + 500.0 + C * np.exp(MU * np.array([np.pi / 2, np.pi / 4, 0.0])) / AREA
    np.testing.assert_allclose(p, expected)


def test_distributed_turn_accumulates_along_its_arc():
    g = compile_path(PathSpec(sections=[
        PathSection(length_cm=10, turn_deg=90, turn_radius_cm=20),
        PathSection(length_cm=10),
    ]))
    arc = 0.2 * np.pi / 2
    assert g.length == pytest.approx(0.2 + arc)
    assert body_curvature([0.1 + arc / 2], g)[0] == pytest.approx(np.pi / 4)
    assert body_curvature([0.1 + arc], g)[0] == pytest.approx(np.pi / 2)


def test_head_on_wall_adds_critical_pressure_at_the_site_only():
    g = compile_path(PathSpec(sections=[
        PathSection(length_cm=30, contact_angle_deg=0.0, turn_deg=90),
        PathSection(length_cm=20),
    ]))
    v = vine()
    assert axial_contacts(g, v).tolist() == [True]
    p = required_pressure([0.2999, 0.30, 0.31], g, v)
    pcr = critical_pressure(R, 0.30, 2.5e4, 5e2)
    assert p[1] - p[0] == pytest.approx(pcr)
    assert p[2] < p[1] - 0.9 * pcr


def test_steep_wall_buckles_sideways_for_free():
    g = compile_path(PathSpec(sections=[
        PathSection(length_cm=30, contact_angle_deg=60.0, turn_deg=30),
        PathSection(length_cm=20),
    ]))
    assert np.rad2deg(theta_min(R, 0.3, 0.3)) < 60.0
    assert axial_contacts(g, vine()).tolist() == [False]
    assert required_pressure([0.30], g, vine())[0] == pytest.approx(Y + C / AREA)


def test_free_length_is_distance_from_previous_turn():
    g = compile_path(PathSpec(sections=[
        PathSection(length_cm=10, turn_deg=20),
        PathSection(length_cm=15),
        PathSection(length_cm=25, contact_angle_deg=0.0),
    ]))
    assert g.contact_free_length[0] == pytest.approx(0.40)


def test_centerline_of_a_right_angle():
    g = compile_path(PathSpec(sections=[PathSection(length_cm=10, turn_deg=90),
                                        PathSection(length_cm=10)]))
    end = centerline(g, step=0.001)[-1]
    np.testing.assert_allclose(end, [0.10, 0.10], atol=2e-3)


def test_concentric_wrap_gains_two_pi_per_revolution():
    g = compile_path(concentric_wrap_path(10.0, 3.0, 8))
    turn = 2 * np.pi * 0.10
    assert body_curvature([turn, 2 * turn], g) == pytest.approx([2 * np.pi, 4 * np.pi], rel=1e-6)


def test_evaluation_positions_hold_every_contact():
    g = compile_path(PathSpec(sections=[
        PathSection(length_cm=12.345, contact_angle_deg=0.0, turn_deg=90),
        PathSection(length_cm=10)]))
    s = evaluation_positions(g, 0.05)
    assert np.any(np.isclose(s, 0.12345))
    assert s[0] == 0.0 and s[-1] == pytest.approx(g.length)


@pytest.mark.parametrize(
    "section, field",
    [
        (PathSection(length_cm=0.0), "length_cm"),
        (PathSection(length_cm=10, contact_angle_deg=90.0), "contact_angle_deg"),
        (PathSection(length_cm=10, contact_angle_deg=-5.0), "contact_angle_deg"),
        (PathSection(length_cm=10, turn_deg=float("nan")), "turn_deg"),
        (PathSection(length_cm=10, turn_radius_cm=-1.0), "turn_radius_cm"),
    ],
)
def test_bad_sections_name_section_and_field(section, field):
    with pytest.raises(ValueError, match=rf"section 0 {field}"):
        compile_path(PathSpec(name="p", sections=[section]))


def test_empty_path():
    with pytest.raises(ValueError, match="no sections"):
        compile_path(PathSpec(name="p"))


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(diameter_cm=0.0), "body.diameter_cm"),
        (dict(capstan_mu=2.5), "body.capstan_mu"),
        (dict(wall_mu=-0.1), "wall_mu"),
        (dict(tail="folded"), "tail"),
        (dict(capstan_model="sum"), "capstan_model"),
        (dict(material_length=np.nan), "material_length"),
    ],
)
def test_bad_vine_properties(kw, name):
    with pytest.raises(ValueError, match=name):
        vine(**kw)


def test_base_reel_tail_spans_the_whole_body():
    g = two_bends()
    # Even with little material left, a base reel pulls the tail over every bend.
    base = vine(tail="base_reel", material_length=0.3)
    assert tail_wrap_angle([0.25], g, base)[0] == pytest.approx(3 * np.pi / 4)


def test_positions_outside_path():
    with pytest.raises(ValueError, match="positions must lie"):
        required_pressure([0.5], two_bends(), vine())


sections = st.lists(
    st.builds(
        PathSection,
        length_cm=st.floats(1.0, 50.0),
        turn_deg=st.floats(-180.0, 180.0),
        turn_radius_cm=st.sampled_from([0.0, 5.0]),
        contact_angle_deg=st.one_of(st.none(), st.floats(0.0, 89.0)),
    ),
    min_size=1,
    max_size=8,
)


@settings(max_examples=50, deadline=None)
@given(sections=sections, material=st.floats(0.2, 5.0),
       tail=st.sampled_from(["loose", "base_reel", "tip_store"]))
def test_path_invariants(sections, material, tail):
    g = compile_path(PathSpec(sections=sections))
    v = vine(material_length=material, tail=tail)
    s = evaluation_positions(g, 0.02)
    p = required_pressure(s, g, v)
    assert np.all(np.isfinite(p))
    assert np.all(p >= Y + C / AREA - 1e-9)
    # The tail never wraps more than the body it lies in.
    assert np.all(tail_wrap_angle(s, g, v) <= body_curvature(s, g) + 1e-9)
    assert np.all(np.diff(body_curvature(s, g)) >= -1e-12)


def test_lower_yield_lowers_every_pressure():
    g = two_bends()
    s = evaluation_positions(g, 0.01)
    low = required_pressure(s, g, vine(yield_pressure_kpa=2.0))
    np.testing.assert_allclose(required_pressure(s, g, vine()) - low, 1000.0)
