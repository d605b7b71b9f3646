"""The AABB message is generated for Python and survives serialization."""
import io

from aabb_body_filter.msg import AABB


def test_fields_are_the_documented_ones():
    assert AABB.__slots__ == ["header", "aabb_min", "aabb_size"]
    assert AABB._slot_types == ["std_msgs/Header", "geometry_msgs/Point", "geometry_msgs/Vector3"]


def test_serialization_round_trip():
    msg = AABB()
    msg.header.seq = 7
    msg.header.stamp.secs, msg.header.stamp.nsecs = 1700000000, 123456789
    msg.header.frame_id = "base_link"
    msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z = -0.5, -0.25, -0.125
    msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z = 1.0, 0.5, 0.75
    buf = io.BytesIO()
    msg.serialize(buf)

    back = AABB()
    back.deserialize(buf.getvalue())
    assert back.header.frame_id == "base_link"
    assert (back.header.stamp.secs, back.header.stamp.nsecs) == (1700000000, 123456789)
    assert (back.aabb_min.x, back.aabb_min.y, back.aabb_min.z) == (-0.5, -0.25, -0.125)
    assert (back.aabb_size.x, back.aabb_size.y, back.aabb_size.z) == (1.0, 0.5, 0.75)
    # header (4 seq + 8 stamp + 4 len + 9 frame) + 6 float64
    assert len(buf.getvalue()) == 4 + 8 + 4 + len("base_link") + 6 * 8
