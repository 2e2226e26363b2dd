import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plants.vine.kinematics import (
    JointLimits,
    ObstacleSupport,
    cascade_last_length_limit,
    chain_tip,
    check_lengths,
    constant_curvature_orientations,
    orientation_feasibility,
    orientation_range,
    orientation_ranges,
    prp_tip,
    sample_configurations,
    workspace_grid,
)

SYM = JointLimits.from_degrees(-105, 105)
DEVICE = JointLimits.from_degrees(-105, 120)


def test_prp_hand_poses():
    x, y, phi = prp_tip(1.0, 0.5, np.pi / 2, 3.0)
    assert (x, y, phi) == pytest.approx((1.0, 0.5, np.pi / 2))
    x, y, phi = prp_tip(0.0, 1.5, -np.pi / 2, 3.0)
    assert (x, y, phi) == pytest.approx((0.0, -1.5, -np.pi / 2))
    x, y, phi = prp_tip(1.0, 1.0, np.pi / 4, 3.0, theta1=np.pi / 2, base=(2.0, 0.0))
    assert (x, y, phi) == pytest.approx((2.0 - np.sqrt(0.5), 1.0 + np.sqrt(0.5), 0.75 * np.pi))


def test_n_obstacle_chain_hand_pose():
    x, y, phi = chain_tip([1.0, 1.0, 1.0], [0.0, np.pi / 2, np.pi / 2])
    assert (x, y, phi) == pytest.approx((0.0, 1.0, np.pi))


def test_cascade_limit():
    assert cascade_last_length_limit([0.3, 0.2], 1.0) == pytest.approx(0.25)
    with pytest.raises(ValueError, match="more than total_length"):
        cascade_last_length_limit([0.7, 0.5], 1.0)


@pytest.mark.parametrize(
    "l1, l2, message",
    [
        (0.5, 0.3, r"L2 must be <= \(total_length - L1\) / 2"),
        (1.2, 0.0, "L1 must be <= total_length"),
        (-0.1, 0.1, "L1 must be finite and >= 0"),
        (0.1, -0.1, "L2 must be finite and >= 0"),
    ],
)
def test_length_constraints(l1, l2, message):
    with pytest.raises(ValueError, match=message):
        check_lengths(l1, l2, 1.0)
    with pytest.raises(ValueError):
        prp_tip(l1, l2, 0.3, 1.0)


@pytest.mark.parametrize(
    "lower, upper, message",
    [
        (30.0, 120.0, "joint lower limit"),
        (-105.0, -10.0, "joint upper limit"),
        (-200.0, 105.0, "joint lower limit"),
        (-105.0, 190.0, "joint upper limit"),
        (0.0, 0.0, "inverted"),
    ],
)
def test_bad_joint_limits(lower, upper, message):
    with pytest.raises(ValueError, match=message):
        JointLimits.from_degrees(lower, upper)


def test_bad_obstacle():
    with pytest.raises(ValueError, match="obstacle distance"):
        ObstacleSupport(0.0, 0.0, 0.5)
    with pytest.raises(ValueError, match="inverted"):
        ObstacleSupport(0.3, 0.5, 0.1)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), obstacle=st.booleans(),
       limits=st.sampled_from([SYM, DEVICE]))
def test_sampled_workspace_satisfies_constraints(seed, obstacle, limits):
    rng = np.random.default_rng(seed)
    support = ObstacleSupport(0.3, np.pi / 4, np.pi / 4) if obstacle else None
    sample = sample_configurations(rng, 200, 1.0, limits, support)
    lengths, bends, tip = sample["lengths"], sample["bends"], sample["tip"]
    to_srm = lengths[:, :-1].sum(axis=1)
    assert np.all(lengths >= 0)
    assert np.all(to_srm <= 1.0 + 1e-12)
    assert np.all(lengths[:, -1] <= (1.0 - to_srm) / 2 + 1e-12)
    assert np.all(limits.contains(bends[:, -1]))
    x, y, phi = chain_tip(lengths, bends)
    np.testing.assert_allclose(np.column_stack([x, y, phi]), tip)
    # Every sampled configuration is one that the feasibility test accepts.
    for point, heading in zip(tip[:20, :2], tip[:20, 2]):
        assert orientation_feasibility(point[None], [heading], 1.0, limits, support)[0, 0]


@settings(max_examples=25, deadline=None)
@given(x=st.floats(-0.6, 1.0), y=st.floats(-0.6, 0.9), limits=st.sampled_from([SYM, DEVICE]))
def test_orientation_range_never_exceeds_joint_range(x, y, limits):
    phi = np.deg2rad(np.arange(-180.0, 270.0, 1.0))
    feasible = orientation_feasibility(np.array([[x, y]]), phi, 1.0, limits)
    assert orientation_range(feasible, phi)[0] <= limits.span + np.deg2rad(1.0)
    # An obstacle holding a fixed bend adds at most one more joint range.
    support = ObstacleSupport(0.3, np.pi / 4, np.pi / 4)
    held = orientation_feasibility(np.array([[x, y]]), phi, 1.0, limits, support)
    assert orientation_range(held, phi)[0] <= 2 * limits.span + np.deg2rad(1.0)
    assert np.all(held >= feasible)


def test_shortest_last_link_shrinks_ranges():
    phi = np.deg2rad(np.arange(-180.0, 270.0, 1.0))
    point = np.array([[0.5, 0.02]])
    loose = orientation_range(orientation_feasibility(point, phi, 1.0, SYM), phi)[0]
    tight = orientation_range(orientation_feasibility(point, phi, 1.0, SYM,
                                                      min_last_length=0.0625), phi)[0]
    assert tight < loose


def _brute_force_arc_orientations(point, total, max_bend):
    """Orientations of uniform-curvature arcs whose tips land on ``point``."""
    phi = np.linspace(-max_bend, max_bend, 4001)
    phi = phi[np.abs(phi) > 1e-9][:, None]
    s = np.linspace(0.005, total, 800)[None, :]
    k = phi / s
    gap = np.hypot(np.sin(phi) / k - point[0], (1 - np.cos(phi)) / k - point[1])
    return phi[(gap < 3e-3).any(axis=1), 0]


def test_constant_curvature_has_one_orientation_per_point():
    for point in ([0.5, 0.3], [0.2, -0.4], [-0.1, 0.3]):
        point = np.array(point)
        analytic = constant_curvature_orientations(point[None], 1.0, np.deg2rad(270))[0, 0]
        brute = _brute_force_arc_orientations(point, 1.0, np.deg2rad(270))
        assert brute.size > 0
        # Every arc that reaches the point (within the search's 3 mm) has the analytic
        # orientation; 3 mm at a 0.3 m chord allows about 2 deg of spread, while a second
        # solution would lie tens of degrees away.
        assert np.max(np.abs(brute - analytic)) < np.deg2rad(3.0)


def test_obstacle_gives_constant_curvature_a_second_orientation():
    both = constant_curvature_orientations(np.array([[0.6, 0.2]]), 1.0, np.deg2rad(270), 0.3)
    assert np.isfinite(both).all()
    assert both[0, 0] != pytest.approx(both[0, 1])


def test_workspace_grid_includes_both_ends_x_fastest():
    xs, ys, points = workspace_grid([-0.5, 0.5], [0.0, 0.2], 0.1)
    assert len(xs) == 11 and len(ys) == 3
    assert points.shape == (33, 2)
    np.testing.assert_allclose(points[:2], [[-0.5, 0.0], [-0.4, 0.0]])
    np.testing.assert_allclose(points[-1], [0.5, 0.2])
    with pytest.raises(ValueError, match="step"):
        workspace_grid([0, 1], [0, 1], 0.0)


def test_orientation_ranges_is_feasibility_then_range():
    points = np.array([[0.5, 0.1], [0.2, -0.3], [2.0, 0.0]])
    phi = np.deg2rad(np.arange(-180.0, 270.0, 5.0))
    obstacle = ObstacleSupport(0.3, np.deg2rad(45), np.deg2rad(45))
    ranges = orientation_ranges(points, phi, 1.0, SYM, obstacle, min_last_length=0.0625)
    feasible = orientation_feasibility(points, phi, 1.0, SYM, obstacle, min_last_length=0.0625)
    np.testing.assert_allclose(ranges, orientation_range(feasible, phi))
    assert ranges[0] > 0 and ranges[2] == 0.0
