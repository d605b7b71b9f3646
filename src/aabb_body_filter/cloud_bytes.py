"""A serialized sensor_msgs/PointCloud2 read without copying its data through genpy: the offline
tool filters gigabytes of clouds, and genpy's (de)serialization copies each one twice (the
binding's filter_serialized_cloud writes the filtered one). ROS-free: the ROS 1 wire format
(little-endian, uint32 lengths before strings and arrays)."""
import struct
from dataclasses import dataclass

from aabb_body_filter import _core

_U32 = struct.Struct("<I")
_FIELD = struct.Struct("<IBI")  # offset, datatype, count


@dataclass
class CloudBytes:
    raw: bytes
    seq: int
    stamp_ns: int
    frame_id: str
    layout: object  # _core.CloudLayout
    shape_at: int  # where height, width start
    steps_at: int  # where is_bigendian, point_step, row_step start
    data_at: int  # where the data's bytes start (after their length)
    data_size: int

    @property
    def data(self):
        return memoryview(self.raw)[self.data_at:self.data_at + self.data_size]


def parse_cloud(raw):
    """CloudBytes of a serialized PointCloud2; ValueError when the bytes are not one."""
    try:
        seq, secs, nsecs = struct.unpack_from("<III", raw, 0)
        at = 12
        frame_id, at = _string(raw, at)
        shape_at = at
        height, width = struct.unpack_from("<II", raw, at)
        at += 8
        (count,), at = _U32.unpack_from(raw, at), at + 4
        fields = []
        for _ in range(count):
            name, at = _string(raw, at)
            offset, datatype, n = _FIELD.unpack_from(raw, at)
            at += _FIELD.size
            fields.append((name, offset, datatype, n))
        steps_at = at
        is_bigendian, point_step, row_step, data_size = struct.unpack_from("<BIII", raw, at)
        data_at = at + 13
        if data_at + data_size + 1 != len(raw):
            raise ValueError("sizes do not add up")
        is_dense = raw[data_at + data_size]
    except (struct.error, UnicodeDecodeError, IndexError) as exc:
        raise ValueError("not a serialized PointCloud2: %s" % exc) from None
    layout = _core.CloudLayout(fields=fields, width=width, height=height, point_step=point_step, row_step=row_step,
                               is_bigendian=bool(is_bigendian), is_dense=bool(is_dense))
    return CloudBytes(raw, seq, secs * 10 ** 9 + nsecs, frame_id, layout, shape_at, steps_at, data_at, data_size)


def _string(raw, at):
    (n,) = _U32.unpack_from(raw, at)
    end = at + 4 + n
    if end > len(raw):
        raise IndexError("string past the end")
    return bytes(raw[at + 4:end]).decode("utf-8"), end
