"""Malformed clouds and boxes raise a ValueError that names the problem; nothing is read out of bounds."""
import numpy as np
import pytest

from aabb_body_filter import _core
from clouds import LAYOUTS, Cloud
from aabb_body_filter.transforms import pose

BOX = _core.Box(min=[-1, -1, -1], max=[1, 1, 1])


def velodyne(**changes):
    cloud = Cloud("velodyne", 10, 1, np.random.default_rng(0))
    kw = cloud.kwargs()
    kw.update(changes)
    return kw


def without(name):
    return [f for f in LAYOUTS["velodyne"][0] if f[0] != name]


def retyped(name, datatype):
    return [(n, o, datatype if n == name else d, c) for n, o, d, c in LAYOUTS["velodyne"][0]]


@pytest.mark.parametrize("changes, message", [
    (dict(fields=without("x")), "no 'x' field"),
    (dict(fields=without("z")), "no 'z' field"),
    (dict(fields=retyped("y", 6)), "field 'y' has datatype 6"),
    (dict(fields=retyped("time", 8)), "field 'time' .* does not fit in point_step 22"),
    (dict(fields=[("x", 0, 8, 1), ("y", 8, 7, 1), ("z", 12, 7, 1)]), "share one datatype"),
    (dict(fields=[("x", 0, 7, 3), ("y", 4, 7, 1), ("z", 8, 7, 1)]), "count 3"),
    (dict(fields=LAYOUTS["velodyne"][0] + [("weird", 0, 9, 1)]), "unknown datatype 9"),
    (dict(is_bigendian=True), "big-endian"),
    (dict(fields=LAYOUTS["velodyne"][0] + [("y", 0, 7, 1)]), "field 'y' appears twice"),
    (dict(data=b"\0" * 219), "data length 219 != row_step \\* height"),
    (dict(row_step=230), "data length 220 != row_step \\* height"),
    (dict(point_step=20), "does not fit in point_step 20"),
    (dict(row_step=200, data=b"\0" * 200), "row_step 200 < width \\* point_step"),
    (dict(height=2), "data length 220 != row_step \\* height"),
])
def test_malformed_cloud(changes, message):
    with pytest.raises(ValueError, match=message):
        _core.crop(**velodyne(**changes), boxes=[BOX])


def test_huge_dimensions_do_not_overflow_into_a_read():
    with pytest.raises(ValueError, match="data length"):
        _core.crop(**velodyne(width=2**27, height=2**31, row_step=2**27 * 22), boxes=[BOX])


@pytest.mark.parametrize("lo, hi, m, message", [
    ([np.nan, 0, 0], [1, 1, 1], np.eye(4), "must be finite"),
    ([0, 0, 0], [1, np.inf, 1], np.eye(4), "must be finite"),
    ([0, 2, 0], [1, 1, 1], np.eye(4), "exceeds max"),
    ([0, 0, 0], [1, 1, 1], np.diag([2.0, 1, 1, 1]), "not rigid"),
    ([0, 0, 0], [1, 1, 1], np.diag([-1.0, 1, 1, 1]), "determinant"),
    ([0, 0, 0], [1, 1, 1], np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0.5, 1.0]]), "last row"),
    ([0, 0, 0], [1, 1, 1], np.full((4, 4), np.nan), "non-finite"),
])
def test_invalid_box(lo, hi, m, message):
    with pytest.raises(ValueError, match=message):
        _core.Box(min=lo, max=hi, box_from_cloud=m)


def test_rotation_with_float32_rounding_is_accepted():
    m = pose(yaw=0.7, pitch=0.2, translation=(1, 2, 3)).astype(np.float32).astype(np.float64)
    assert _core.Box(min=[0, 0, 0], max=[1, 1, 1], box_from_cloud=m).box_from_cloud[0, 3] == 1.0


def test_degenerate_box_is_allowed():
    cloud = Cloud("velodyne", 2, 1, np.random.default_rng(1), xyz=[[0, 0, 0], [0, 0, 1e-3]])
    r = _core.crop(**cloud.kwargs(), boxes=[_core.Box(min=[0, 0, 0], max=[0, 0, 0])])
    assert r["removed_count"] == 1
