"""The converter between ROS messages and the core's types: transforms, AABBs, clouds, scans."""
import io
import math
import os

import genpy
import numpy as np
import pytest
import rosbag
from geometry_msgs.msg import Transform
from sensor_msgs.msg import LaserScan, PointCloud2, PointField

from geometry_msgs.msg import Point
from shape_msgs.msg import MeshTriangle, SolidPrimitive

from aabb_body_filter.msg import AABB, AABBArray, BodyShape, BodyShapes
from aabb_body_filter import _core
from aabb_body_filter.body_shapes import PaddedShapes
from aabb_body_filter.robot_boxes import BodyModel
from aabb_body_filter.ros_conversions import (LINKS_TYPE, SHAPES_TYPE, Serialized, aabb_bytes, aabb_min_size,
                                              add_body_message, body_shapes_writer, cloud_layout, cloud_like,
                                              current_definition, link_boxes_writer, scan_info, scan_like,
                                              transform_matrices, transform_matrix)
from aabb_body_filter.transforms import rpy_matrix


def transform(q, t):
    msg = Transform()
    msg.rotation.x, msg.rotation.y, msg.rotation.z, msg.rotation.w = q
    msg.translation.x, msg.translation.y, msg.translation.z = t
    return msg


def test_quaternions_become_the_same_rotations_as_rpy():
    yaw, pitch = 0.7, -0.3
    # q = Rz(yaw) * Ry(pitch)
    cz, sz, cy, sy = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    q = (-sz * sy, cz * sy, sz * cy, cz * cy)
    m = transform_matrix(transform(q, (1, 2, 3)))
    np.testing.assert_allclose(m[:3, :3], rpy_matrix(0, pitch, yaw), atol=1e-12)
    np.testing.assert_array_equal(m[:3, 3], [1, 2, 3])
    np.testing.assert_array_equal(m[3], [0, 0, 0, 1])


def test_quaternions_are_normalized_and_batched():
    ms = transform_matrices([transform((0, 0, 0, 2.0), (0, 0, 0)), transform((0, 0, 3.0, 3.0), (1, 0, 0))])
    np.testing.assert_allclose(ms[0], np.eye(4), atol=1e-12)
    np.testing.assert_allclose(ms[1][:3, :3], rpy_matrix(0, 0, math.pi / 2), atol=1e-12)
    with pytest.raises(ValueError, match="no direction"):
        transform_matrix(transform((0, 0, 0, 0), (0, 0, 0)))


def test_aabb_messages():
    msg = AABB().deserialize(aabb_bytes("base_link", 1_500_000_000, 7, (-1, -2, -3), (2, 4, 6)))
    lo, size = aabb_min_size(msg)
    np.testing.assert_array_equal(lo, [-1, -2, -3])
    np.testing.assert_array_equal(size, [2, 4, 6])
    assert (msg.header.frame_id, msg.header.stamp, msg.header.seq) == ("base_link", genpy.Time(1, 500_000_000), 7)


def test_serialized_bytes_are_published_as_they_are_with_the_type_s_identity():
    buff = io.BytesIO()
    msg = Serialized(AABB, b"abc")
    msg.serialize(buff)
    assert (buff.getvalue(), msg._type, msg._md5sum, Serialized._has_header) == (b"abc", AABB._type, AABB._md5sum, False)


def test_body_shapes_writer_serializes_what_genpy_does_with_each_shape_posed():
    urdf = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "urdf", "shapes_arm.urdf")).read()
    config = _core.PublisherConfig.from_params({})
    model = BodyModel(config, urdf, lambda _pkg: os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    padded = PaddedShapes(model.shapes, 1.0, 0.02)
    n = len(padded.links)
    assert any(len(v) for v in padded.vertices), "a hull among them"
    rng = np.random.default_rng(3)
    positions = rng.normal(size=(n, 3))
    orientations = rng.normal(size=(n, 4))
    orientations /= np.linalg.norm(orientations, axis=1, keepdims=True)
    expected = BodyShapes()
    expected.header.frame_id, expected.header.stamp, expected.header.seq = "base_link", genpy.Time(3, 4), 9
    for i in range(n):
        s = BodyShape(link=padded.links[i], padding=padded.paddings[i])
        s.pose.position.x, s.pose.position.y, s.pose.position.z = positions[i]
        s.pose.orientation.x, s.pose.orientation.y, s.pose.orientation.z, s.pose.orientation.w = orientations[i]
        s.primitive = SolidPrimitive(type=padded.kinds[i].primitive, dimensions=list(padded.dimensions[i]))
        s.hull.vertices = [Point(*v) for v in padded.vertices[i]]
        s.hull.triangles = [MeshTriangle(vertex_indices=[int(k) for k in t]) for t in padded.triangles[i]]
        expected.shapes.append(s)
    data = io.BytesIO()
    expected.serialize(data)
    writer = body_shapes_writer(padded)
    assert writer.serialize("base_link", 3_000_000_004, 9, positions, orientations) == data.getvalue()
    session = _core.FilterSession(_core.FilterConfig.from_params({}))
    assert add_body_message(session, SHAPES_TYPE, data.getvalue(), 0, "").verdict == _core.Verdict.OK
    with pytest.raises(ValueError, match="positions must have the shape"):
        writer.serialize("base_link", 0, 0, positions[:-1], orientations)


def test_cloud_layout_and_copy_keep_everything_but_the_data():
    cloud = PointCloud2(width=2, height=1, point_step=12, row_step=24, is_dense=True, is_bigendian=False,
                        fields=[PointField(name=n, offset=o, datatype=7, count=1) for n, o in (("x", 0), ("y", 4), ("z", 8))])
    cloud.header.frame_id = "lidar"
    layout = cloud_layout(cloud)
    assert layout.fields == [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)]
    assert (layout.width, layout.row_step, layout.is_dense) == (2, 24, True)
    out = cloud_like(cloud, b"\0" * 12, 1, 1, 12, False)
    assert (out.header.frame_id, out.fields, out.point_step, out.width, out.is_dense) == \
        ("lidar", cloud.fields, 12, 1, False)


def test_scan_info_and_copy():
    scan = LaserScan(angle_min=-1.0, angle_increment=0.1, time_increment=0.001, ranges=[1.0] * 3,
                     intensities=[5.0] * 2, range_max=10.0)
    scan.header.frame_id = "laser"
    info = scan_info(scan)
    assert (info.frame_id, info.ranges, info.intensities) == ("laser", 3, 2)
    copy = scan_like(scan, [2.0, 2.0, 2.0])
    assert (copy.ranges, copy.intensities, copy.range_max) == ([2.0] * 3, [5.0] * 2, 10.0)


def test_link_boxes_keep_their_paddings_and_bags_from_before_the_field_read_as_none(tmp_path):
    arrays = (["arm", "hand"], np.array([[-0.1, -0.1, -0.1], [0, 0, 0]]), np.array([[0.2, 0.2, 0.2], [0.1, 0.1, 0.1]]),
              np.array([[1, 2, 3], [4, 5, 6]], float), np.array([[0, 0, 0, 1], [0, 0, 1, 0]], float),
              np.array([0.02, 0.035]))
    names, mins, sizes, positions, orientations, paddings = arrays
    raw = link_boxes_writer(names, mins, sizes, paddings).serialize("base_link", 10 ** 9, 1, positions, orientations)
    msg = AABBArray().deserialize(raw)
    assert [b.padding for b in msg.boxes] == [0.02, 0.035]
    assert [b.pose.orientation.z for b in msg.boxes] == [0.0, 1.0]
    assert (msg.boxes[1].aabb_size.x, msg.boxes[0].pose.position.z) == (0.1, 3.0)
    # the bytes as a bag or an AnyMsg subscriber gives them, through the C++ conversion
    data = io.BytesIO()
    msg.serialize(data)
    assert data.getvalue() == raw
    session = _core.FilterSession(_core.FilterConfig.from_params({}))
    assert add_body_message(session, LINKS_TYPE, data.getvalue(), 0, "").verdict == _core.Verdict.OK
    with pytest.raises(ValueError, match="no body message"):
        add_body_message(session, "sensor_msgs/PointCloud2", data.getvalue(), 0, "")
    with pytest.raises(ValueError, match="not a serialized aabb_body_filter/AABBArray"):
        add_body_message(session, LINKS_TYPE, data.getvalue()[:-5], 0, "")
    # a bag recorded before LinkAABB had its padding: rosbag reads it with the definition it holds
    old_text = AABBArray._full_text.replace("float64 padding\n", "")
    old = genpy.dynamic.generate_dynamic("aabb_body_filter/AABBArray", old_text)
    old_msg = old["aabb_body_filter/AABBArray"](boxes=[old["aabb_body_filter/LinkAABB"](link=n) for n in arrays[0]])
    path = str(tmp_path / "old.bag")
    with rosbag.Bag(path, "w") as bag:
        bag.write("/aabb_links", old_msg, genpy.Time(1))
    with rosbag.Bag(path) as bag:
        (_, raw, _), = bag.read_messages(raw=True)
    datatype, data, md5sum, _, pytype = raw
    assert md5sum != AABBArray._md5sum
    current = AABBArray()
    current.deserialize(current_definition(datatype, data, md5sum, pytype))
    assert [b.link for b in current.boxes] == ["arm", "hand"]
    assert [b.padding for b in current.boxes] == [0.0, 0.0]
    fresh = io.BytesIO()
    current.serialize(fresh)
    assert current_definition(LINKS_TYPE, fresh.getvalue(), AABBArray._md5sum, AABBArray) == fresh.getvalue()
