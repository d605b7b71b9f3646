"""The demo's picture: each body message's parts as the points their outlines are drawn through."""
import numpy as np
from shape_msgs.msg import SolidPrimitive

from aabb_body_filter.demo.lidar_sim import ENVIRONMENT, ROBOT, VEIL
from aabb_body_filter.demo.picture import draw, link_box_points, outline, shape_points
from aabb_body_filter.msg import BodyShape, LinkAABB


def shape(kind, dimensions, x=0.0):
    s = BodyShape()
    s.pose.position.x, s.pose.orientation.w = x, 1.0
    s.primitive.type, s.primitive.dimensions = kind, dimensions
    return s


def test_each_kind_of_shape_spans_its_own_extent_at_its_pose():
    box = shape_points(shape(SolidPrimitive.BOX, [0.2, 0.4, 0.6], x=1.0))
    np.testing.assert_allclose([box.min(axis=0), box.max(axis=0)], [[0.9, -0.2, -0.3], [1.1, 0.2, 0.3]])
    cylinder = shape_points(shape(SolidPrimitive.CYLINDER, [0.5, 0.1]))
    np.testing.assert_allclose([cylinder.min(axis=0), cylinder.max(axis=0)], [[-0.1, -0.1, -0.25], [0.1, 0.1, 0.25]],
                               atol=1e-12)
    cone = shape_points(shape(SolidPrimitive.CONE, [0.5, 0.1]))
    assert np.allclose(cone[cone[:, 2] > 0, :2], 0), "a cone's tip"
    ball = shape_points(shape(SolidPrimitive.SPHERE, [0.3]))
    np.testing.assert_allclose(np.linalg.norm(ball, axis=1), 0.3)


def test_a_link_box_is_its_corners_at_the_link_s_pose():
    b = LinkAABB()
    b.pose.position.y, b.pose.orientation.z, b.pose.orientation.w = 1.0, np.sqrt(0.5), np.sqrt(0.5)  # 90 deg about z
    b.aabb_min.x, b.aabb_size.x, b.aabb_size.y, b.aabb_size.z = 0.0, 2.0, 0.5, 0.1
    corners = link_box_points(b)
    np.testing.assert_allclose([corners.min(axis=0), corners.max(axis=0)], [[-0.5, 1.0, 0.0], [0.0, 3.0, 0.1]],
                               atol=1e-12)


def test_the_outline_is_the_convex_hull_without_the_points_inside():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0.0]])
    assert sorted(map(tuple, outline(square))) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_the_picture_is_written(tmp_path):
    rng = np.random.default_rng(1)
    raw = rng.uniform(-1, 1, (300, 3))
    out = raw.copy()
    truth = np.full(300, ENVIRONMENT, np.uint8)
    truth[:20], truth[20:30] = ROBOT, VEIL
    out[:25] = np.nan
    path = tmp_path / "demo.png"
    draw(str(path), raw, out, truth, [shape_points(shape(SolidPrimitive.BOX, [0.2, 0.2, 0.2]))], "body shapes",
         "lidar_link")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 20000
