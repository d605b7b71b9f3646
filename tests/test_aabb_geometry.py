"""Exact AABBs of posed shapes, the tolerance rule, and a URDF with known geometry."""
from pathlib import Path

import numpy as np
import pytest

from aabb_body_filter.aabb_geometry import ShapeExtent, ShapeSet, apply_tolerance, origins_poser
from aabb_body_filter.transforms import pose
from aabb_body_filter.urdf_model import collision_shapes, links_with_collision, parse_urdf

URDF = (Path(__file__).parent / "urdf" / "one_leg.urdf").read_text()


def sampled_bounds(points):
    return points.min(axis=0), points.max(axis=0)


def test_tolerance_rule_is_symmetric():
    lo, size = apply_tolerance([-1, -2, 0], [1, 2, 0.5], [0.1, 0.2, 0.4])
    np.testing.assert_allclose(lo, [-1.05, -2.1, -0.2])
    np.testing.assert_allclose(size, [2.1, 4.2, 0.9])
    np.testing.assert_allclose(lo + size, [1.05, 2.1, 0.7])  # max + TOLERANCE / 2


def test_box_rotated_about_z_is_bounded_by_its_corners():
    shapes = ShapeSet([ShapeExtent("a", np.eye(4), np.array([0.2, 0.1, 0.05]))])
    lo, hi = shapes.bounds([pose(yaw=np.pi / 4, translation=(1, 0, 0))])
    c = np.cos(np.pi / 4)
    np.testing.assert_allclose(hi, [1 + 0.3 * c, 0.3 * c, 0.05])
    np.testing.assert_allclose(lo, [1 - 0.3 * c, -0.3 * c, -0.05])


def test_cylinder_bounds_are_exact_under_any_rotation():
    rng = np.random.default_rng(0)
    r, h = 0.05, 0.2
    shapes = ShapeSet([ShapeExtent("a", pose(translation=(0.1, 0, 0)), np.array([0, 0, h]), disc=r)])
    angle = np.linspace(0, 2 * np.pi, 20001)
    rim = np.stack([r * np.cos(angle), r * np.sin(angle), np.zeros_like(angle)], axis=1)
    surface = np.concatenate([rim + [0, 0, h], rim - [0, 0, h]])
    for _ in range(20):
        m = pose(*rng.uniform(-np.pi, np.pi, 3), translation=rng.uniform(-1, 1, 3))
        lo, hi = shapes.bounds([m])
        pts = (m @ pose(translation=(0.1, 0, 0)) @ np.c_[surface, np.ones(len(surface))].T).T[:, :3]
        slo, shi = sampled_bounds(pts)
        assert np.all(lo <= slo + 1e-12) and np.all(hi >= shi - 1e-12)
        np.testing.assert_allclose(lo, slo, atol=1e-6)
        np.testing.assert_allclose(hi, shi, atol=1e-6)


def test_sphere_ignores_rotation():
    shapes = ShapeSet([ShapeExtent("a", pose(translation=(0, 0, 1)), np.zeros(3), ball=0.3)])
    lo, hi = shapes.bounds([pose(1.0, 0.5, 2.0, translation=(0, 0, 0))])
    centre = pose(1.0, 0.5, 2.0)[:3, :3] @ [0, 0, 1]
    np.testing.assert_allclose(lo, centre - 0.3)
    np.testing.assert_allclose(hi, centre + 0.3)


def test_frame_origins_are_bounded_as_points_whatever_the_frames_rotation():
    frames = [pose(yaw=0.3, translation=(0, 1, 2)), pose(1.0, 0.5, 2.0, translation=(-1, 3, 0.5))]
    body = origins_poser(2).pose_body(np.array(frames), 1.0, [0.0, 0.0, 0.0])
    np.testing.assert_allclose(body.aabb_min, [-1, 1, 0.5])
    np.testing.assert_allclose(body.aabb_size, [1, 2, 1.5])
    with pytest.raises(ValueError):
        origins_poser(0)


def test_tolerance_applies_row_by_row_and_refuses_mismatched_rows():
    lo, size = apply_tolerance([[0, 0, 0], [1, 1, 1]], [[1, 1, 1], [3, 3, 3]], [0.2, 0.2, 0.2])
    np.testing.assert_allclose(lo, [[-0.1] * 3, [0.9] * 3])
    np.testing.assert_allclose(size, [[1.2] * 3, [2.2] * 3])
    with pytest.raises(ValueError):
        apply_tolerance([[0, 0, 0]], [[1, 1, 1], [2, 2, 2]], [0, 0, 0])


def one_leg(hip_angle):
    """base <- link for base_link, head, leg of one_leg.urdf (sorted names), by hand."""
    return {"base_link": np.eye(4), "head": pose(translation=(0, 0, 0.1)), "leg": pose(pitch=hip_angle, translation=(0.2, 0, 0))}


def one_leg_bounds(hip_angle, padding=None):
    root = parse_urdf(URDF)
    shapes = ShapeSet(collision_shapes(root, links_with_collision(root), lambda p: "", padding))
    assert shapes.links == ["base_link", "head", "leg"]
    frames = one_leg(hip_angle)
    return shapes.bounds([frames[name] for name in shapes.links])


def test_urdf_leg_hanging_down():
    lo, hi = one_leg_bounds(0.0)
    np.testing.assert_allclose(lo, [-0.2, -0.1, -0.3])
    np.testing.assert_allclose(hi, [0.22, 0.1, 0.15])  # leg radius beyond the body; head ball on top


def test_urdf_leg_stretched_out_moves_max_x_by_its_length():
    lo, hi = one_leg_bounds(-np.pi / 2)  # the leg points along +x
    np.testing.assert_allclose(hi, [0.2 + 0.3, 0.1, 0.15])
    np.testing.assert_allclose(lo, [-0.2, -0.1, -0.05])


def test_urdf_padding_grows_one_link():
    lo, hi = one_leg_bounds(0.0, padding={"leg": 0.01})
    np.testing.assert_allclose(lo, [-0.2, -0.1, -0.31])
    np.testing.assert_allclose(hi, [0.23, 0.1, 0.15])
