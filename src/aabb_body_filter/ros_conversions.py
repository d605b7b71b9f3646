"""The one place where ROS messages meet the core's types: transforms, AABB messages, clouds."""
import math

import numpy as np

from .transforms import quaternion_matrices


def transform_matrices(transforms):
    """(N, 4, 4) matrices of geometry_msgs/Transforms (target <- source, as tf2 gives them), in one pass."""
    q = [(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w) for t in transforms]
    m = np.zeros((len(q), 4, 4))
    m[:, :3, :3] = quaternion_matrices(q)
    m[:, :3, 3] = [(t.translation.x, t.translation.y, t.translation.z) for t in transforms]
    m[:, 3, 3] = 1.0
    return m


def transform_matrix(transform):
    """4x4 matrix of one geometry_msgs/Transform."""
    return transform_matrices([transform])[0]


def make_aabb(aabb_cls, frame_id, stamp, aabb_min, aabb_size):
    msg = aabb_cls()
    msg.header.frame_id = frame_id
    msg.header.stamp = stamp
    msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z = (float(v) for v in aabb_min)
    msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z = (float(v) for v in aabb_size)
    return msg


def aabb_problem(msg):
    """Why an AABB message cannot be used, or None when it can."""
    if not msg.header.frame_id:
        return "empty header.frame_id"
    corner = (msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z)
    size = (msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z)
    if not all(math.isfinite(v) for v in corner + size):
        return "non-finite aabb_min or aabb_size"
    if any(v < 0 for v in size):
        return "negative aabb_size (%g, %g, %g)" % size
    return None


def aabb_corners(msg):
    """(min, max) of an AABB message as numpy vectors."""
    lo = np.array([msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z])
    return lo, lo + np.array([msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z])


def cloud_layout(cloud):
    """The keyword arguments of _core.crop describing a sensor_msgs/PointCloud2."""
    return dict(fields=[(f.name, f.offset, f.datatype, f.count) for f in cloud.fields], width=cloud.width,
                height=cloud.height, point_step=cloud.point_step, row_step=cloud.row_step,
                is_bigendian=bool(cloud.is_bigendian), is_dense=bool(cloud.is_dense))


def cloud_like(template, cloud_cls, data, width, height, row_step, is_dense):
    """A PointCloud2 with the template's header and fields and the given data and shape."""
    out = cloud_cls()
    out.header = template.header
    out.fields = template.fields
    out.is_bigendian = template.is_bigendian
    out.point_step = template.point_step
    out.width, out.height, out.row_step, out.is_dense = width, height, row_step, is_dense
    out.data = data
    return out


def scan_problem(scan):
    """Why a sensor_msgs/LaserScan cannot be filtered, or None when it can."""
    if scan.intensities and len(scan.intensities) != len(scan.ranges):
        return "ranges and intensities have different lengths (%d, %d)" % (len(scan.ranges), len(scan.intensities))
    for name in ("angle_min", "angle_increment", "time_increment"):
        if not math.isfinite(getattr(scan, name)):
            return "non-finite %s" % name
    return None


def scan_like(template, scan_cls, ranges):
    """A LaserScan equal to the template but for its ranges."""
    out = scan_cls()
    for slot in template.__slots__:
        setattr(out, slot, getattr(template, slot))
    out.ranges = ranges
    return out
