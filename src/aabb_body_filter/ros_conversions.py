"""The one place where rospy messages meet the core's types: transforms, AABBs, clouds, scans."""
import io

import numpy as np
import roslib.message
import rospy
from sensor_msgs.msg import LaserScan, PointCloud2

from aabb_body_filter import _body_messages, _core

from .attached_shapes import Attached


def transform_matrices(transforms):
    """(N, 4, 4) matrices of geometry_msgs/Transforms (target <- source, as tf2 gives them), in one pass."""
    q = [(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w) for t in transforms]
    p = [(t.translation.x, t.translation.y, t.translation.z) for t in transforms]
    return _core.pose_matrices(np.reshape(p, (-1, 3)), np.reshape(q, (-1, 4)))


def transform_matrix(transform):
    """4x4 matrix of one geometry_msgs/Transform."""
    return transform_matrices([transform])[0]


def rospy_time(ns):
    return rospy.Time(*divmod(ns, 10 ** 9))


def arrival(msg):
    """ROS time now and the publisher's caller id and header.seq, for the core's clock and loss checks."""
    header = getattr(msg, "_connection_header", None) or {}
    return _core.Arrival(now_ns=rospy.get_rostime().to_nsec(), publisher=header.get("callerid", ""),
                         seq=msg.header.seq)


class Serialized:
    """A message already serialized (_body_messages' writers), for a rospy.Publisher of its type: rospy
    writes the bytes as they are, header.seq included (the caller counts its own)."""
    __slots__ = ("_type", "_md5sum", "data")
    _has_header = False  # or rospy would set header.seq on this object, which has none

    def __init__(self, msg_cls, data):
        self._type, self._md5sum, self.data = msg_cls._type, msg_cls._md5sum, data

    def serialize(self, buff):
        buff.write(self.data)


def aabb_bytes(frame_id, stamp_ns, seq, aabb_min, aabb_size):
    """A serialized AABB."""
    return _body_messages.aabb_bytes(frame_id, stamp_ns, seq, aabb_min, aabb_size)


def aabb_min_size(msg):
    """(aabb_min, aabb_size) of an AABB message as numpy vectors."""
    return (np.array([msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z]),
            np.array([msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z]))


def link_boxes_writer(links, mins, sizes, paddings):
    """A _body_messages.LinkBoxesWriter: AABBArrays of these boxes (per link its box in its own frame,
    corner and size (L, 3), and padding), each serialized with the links posed."""
    return _body_messages.link_boxes_writer(list(links), mins, sizes, [float(p) for p in paddings])


def body_shapes_writer(padded):
    """A _body_messages.BodyShapesWriter: BodyShapes of a PaddedShapes, each serialized with the shapes posed."""
    return _body_messages.body_shapes_writer(padded.links, [kind.primitive for kind in padded.kinds],
                                             [[float(d) for d in dims] for dims in padded.dimensions],
                                             padded.vertices, padded.triangles, [float(p) for p in padded.paddings])


def attached_of_message(msg):
    """The Attached shapes of an attached_shapes message (BodyShapes, each shape posed in its link's frame)."""
    return [Attached(s.link, s.primitive.type, list(s.primitive.dimensions),
                     (s.pose.position.x, s.pose.position.y, s.pose.position.z),
                     (s.pose.orientation.x, s.pose.orientation.y, s.pose.orientation.z, s.pose.orientation.w),
                     [(v.x, v.y, v.z) for v in s.hull.vertices], s.padding) for s in msg.shapes]


AABB_TYPE, LINKS_TYPE, SHAPES_TYPE = "aabb_body_filter/AABB", "aabb_body_filter/AABBArray", "aabb_body_filter/BodyShapes"


def add_body_message(session, datatype, raw, now_ns, publisher):
    """Hands a serialized body message (AABB, AABBArray or BodyShapes of this package's definitions) to
    a FilterSession through the C++ conversions the nodelet uses: the one path of body_filter and
    filter_bag. Returns its Outcome."""
    return _body_messages.add(session, datatype, raw, now_ns=now_ns, publisher=publisher)


def current_definition(datatype, data, md5sum, pytype):
    """The bytes of a recorded body message in this package's definition of its type: as they are, or
    for a bag recorded with an older one (before LinkAABB.padding, say) its fields copied into the
    current message, those it lacks at their defaults."""
    if md5sum == _body_messages.MD5SUMS[datatype]:
        return data
    old = pytype()
    old.deserialize(data)
    out = io.BytesIO()
    _migrated(old, roslib.message.get_message_class(datatype)).serialize(out)
    return out.getvalue()


def _migrated(old, cls):
    new = cls()
    for slot, slot_type in zip(cls.__slots__, cls._slot_types):
        if not hasattr(old, slot):
            continue
        value, base = getattr(old, slot), slot_type.split("[")[0]
        element = roslib.message.get_message_class(base) if "/" in base else None
        if element is None:
            setattr(new, slot, value)
        elif slot_type.endswith("]"):
            setattr(new, slot, [_migrated(v, element) for v in value])
        else:
            setattr(new, slot, _migrated(value, element))
    return new


def cloud_layout(cloud):
    """The _core.CloudLayout of a sensor_msgs/PointCloud2."""
    return _core.CloudLayout(fields=[(f.name, f.offset, f.datatype, f.count) for f in cloud.fields],
                             width=cloud.width, height=cloud.height, point_step=cloud.point_step,
                             row_step=cloud.row_step, is_bigendian=bool(cloud.is_bigendian),
                             is_dense=bool(cloud.is_dense))


def cloud_like(template, data, width, height, row_step, is_dense):
    """A PointCloud2 with the template's header and fields and the given data and shape."""
    out = PointCloud2()
    out.header = template.header
    out.fields = template.fields
    out.is_bigendian = template.is_bigendian
    out.point_step = template.point_step
    out.width, out.height, out.row_step, out.is_dense = width, height, row_step, is_dense
    out.data = data
    return out


def scan_info(scan):
    """The _core.ScanInfo of a sensor_msgs/LaserScan."""
    return _core.ScanInfo(stamp_ns=scan.header.stamp.to_nsec(), frame_id=scan.header.frame_id,
                          ranges=len(scan.ranges), intensities=len(scan.intensities), angle_min=scan.angle_min,
                          angle_increment=scan.angle_increment, time_increment=scan.time_increment,
                          range_min=scan.range_min, range_max=scan.range_max)


def scan_like(template, ranges):
    """A LaserScan equal to the template but for its ranges."""
    out = LaserScan()
    for slot in template.__slots__:
        setattr(out, slot, getattr(template, slot))
    out.ranges = ranges
    return out
