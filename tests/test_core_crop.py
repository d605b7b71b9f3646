"""The C++ core through its bindings: every real layout, organized or not, against a numpy reference."""
import numpy as np
import pytest

from aabb_body_filter import _core
from aabb_body_filter.transforms import pose
from clouds import Cloud, inside_reference, with_xyz_nan

UNORGANIZED = ["velodyne", "livox", "hesai", "ouster", "xyz_float64"]
TRANSFORMS = {
    "identity": np.eye(4),
    "tilted_offset": pose(yaw=0.4, pitch=np.radians(30), roll=-0.2, translation=(0.3, -0.1, 0.5)),
}


def expected_compacted(cloud, remove):
    return cloud.points()[~remove].tobytes()


expected_organized = with_xyz_nan  # input bytes with the removed x, y, z NaN, row padding kept


def box(lo, hi, m=np.eye(4)):
    return _core.Box(min=lo, max=hi, box_from_cloud=m)


@pytest.mark.parametrize("layout", UNORGANIZED)
@pytest.mark.parametrize("transform", TRANSFORMS)
def test_unorganized_cloud_is_compacted_and_bytes_kept(layout, transform):
    rng = np.random.default_rng(1)
    cloud = Cloud(layout, 4000, 1, rng)
    boxes = [box([-0.5, -0.7, -0.4], [0.9, 0.6, 0.8], TRANSFORMS[transform])]
    remove = inside_reference(cloud.xyz(), boxes)
    assert 0 < remove.sum() < len(remove)

    r = _core.crop(**cloud.kwargs(is_dense=True), boxes=boxes)
    assert r["removed_count"] == remove.sum()
    assert (r["width"], r["height"]) == (len(remove) - remove.sum(), 1)
    assert r["row_step"] == r["width"] * cloud.point_step
    assert r["data"] == expected_compacted(cloud, remove)
    assert r["is_dense"] is True


@pytest.mark.parametrize("layout", ["ouster", "velodyne", "xyz_float64"])
@pytest.mark.parametrize("transform", TRANSFORMS)
def test_organized_cloud_stays_organized_with_nan(layout, transform):
    rng = np.random.default_rng(2)
    cloud = Cloud(layout, 256, 16, rng, row_padding=5)
    boxes = [box([-0.5, -0.7, -0.4], [0.9, 0.6, 0.8], TRANSFORMS[transform])]
    remove = inside_reference(cloud.xyz(), boxes)

    r = _core.crop(**cloud.kwargs(is_dense=True), boxes=boxes)
    assert (r["width"], r["height"], r["row_step"]) == (256, 16, cloud.row_step)
    assert r["removed_count"] == remove.sum() > 0
    assert r["data"] == expected_organized(cloud, remove)
    assert r["is_dense"] is False


def test_organized_cloud_compacted_on_request():
    rng = np.random.default_rng(3)
    cloud = Cloud("ouster", 64, 8, rng, row_padding=3)
    boxes = [box([-1, -1, -1], [1, 1, 1])]
    remove = inside_reference(cloud.xyz(), boxes)
    r = _core.crop(**cloud.kwargs(), boxes=boxes, keep_organized=False)
    assert r["height"] == 1 and r["width"] == (~remove).sum()
    assert r["data"] == expected_compacted(cloud, remove)


def test_several_boxes_remove_their_union():
    rng = np.random.default_rng(4)
    cloud = Cloud("velodyne", 5000, 1, rng)
    boxes = [box([-2, -2, -2], [-1, 0, 0]), box([0.5, 0.5, -2], [2, 2, 2], pose(yaw=0.3)),
             box([-0.2, -0.2, -0.2], [0.2, 0.2, 0.2])]
    remove = inside_reference(cloud.xyz(), boxes)
    for single in boxes:
        assert inside_reference(cloud.xyz(), [single]).sum() < remove.sum()
    r = _core.crop(**cloud.kwargs(), boxes=boxes)
    assert r["data"] == expected_compacted(cloud, remove)


@pytest.mark.parametrize("height", [1, 10])
def test_invert_keeps_only_inside(height):
    rng = np.random.default_rng(5)
    cloud = Cloud("hesai", 300, height, rng)
    boxes = [box([-1, -1, -1], [1, 0.5, 1], pose(roll=0.5, translation=(0.1, 0, 0)))]
    inside = inside_reference(cloud.xyz(), boxes)
    r = _core.crop(**cloud.kwargs(), boxes=boxes, invert=True)
    assert r["removed_count"] == (~inside).sum()
    if height == 1:
        assert r["data"] == expected_compacted(cloud, ~inside)
    else:
        assert r["data"] == expected_organized(cloud, ~inside)


def test_non_finite_points_pass_through():
    rng = np.random.default_rng(6)
    xyz = rng.uniform(-0.5, 0.5, (6, 3))
    xyz[1, 0] = np.nan
    xyz[2, 1] = np.inf
    xyz[3, 2] = -np.inf
    xyz[4] = np.nan
    cloud = Cloud("ouster", 6, 1, rng, xyz=xyz)
    for m in TRANSFORMS.values():
        r = _core.crop(**cloud.kwargs(), boxes=[box([-10] * 3, [10] * 3, m)])
        assert r["removed_count"] == 2  # points 0 and 5
        assert r["data"] == cloud.points()[1:5].tobytes()


def test_bounds_are_inclusive():
    rng = np.random.default_rng(7)
    xyz = np.array([[1.0, 0.5, 0.0], [1.0000001, 0.5, 0.0], [-1.0, -0.5, -0.25], [0.0, 0.0, 0.25]])
    cloud = Cloud("xyz_float64", 4, 1, rng, xyz=xyz)
    r = _core.crop(**cloud.kwargs(), boxes=[box([-1, -0.5, -0.25], [1, 0.5, 0.25])])
    assert r["removed_count"] == 3
    assert r["data"] == cloud.points()[[1]].tobytes()


def test_transform_moves_points_not_box():
    """box_from_cloud maps cloud points into the box frame, as pcl::CropBox::setTransform."""
    rng = np.random.default_rng(8)
    # The box frame sits at x = +5 in the cloud frame: box_from_cloud translates by -5.
    m = pose(translation=(-5, 0, 0))
    cloud = Cloud("velodyne", 2, 1, rng, xyz=[[5.0, 0, 0], [-5.0, 0, 0]])
    r = _core.crop(**cloud.kwargs(), boxes=[box([-1] * 3, [1] * 3, m)])
    assert r["data"] == cloud.points()[[1]].tobytes()


def test_empty_cloud_and_no_boxes():
    rng = np.random.default_rng(9)
    empty = Cloud("ouster", 0, 1, rng)
    r = _core.crop(**empty.kwargs(), boxes=[box([-1] * 3, [1] * 3)])
    assert (r["data"], r["width"], r["removed_count"]) == (b"", 0, 0)
    cloud = Cloud("ouster", 50, 1, rng)
    assert _core.crop(**cloud.kwargs(), boxes=[])["data"] == cloud.buffer.tobytes()
    assert _core.crop(**cloud.kwargs(), boxes=[], invert=True)["width"] == 0


def test_box_with_nothing_or_everything():
    rng = np.random.default_rng(10)
    cloud = Cloud("livox", 400, 1, rng)
    nothing = _core.crop(**cloud.kwargs(), boxes=[box([10] * 3, [11] * 3)])
    assert nothing["removed_count"] == 0 and nothing["data"] == cloud.buffer.tobytes()
    everything = _core.crop(**cloud.kwargs(), boxes=[box([-10] * 3, [10] * 3)])
    assert everything["removed_count"] == 400 and everything["data"] == b"" and everything["width"] == 0


def test_removed_points_returned_compacted():
    rng = np.random.default_rng(11)
    cloud = Cloud("ouster", 128, 4, rng)
    boxes = [box([-1, -1, -1], [1, 1, 1], TRANSFORMS["tilted_offset"])]
    remove = inside_reference(cloud.xyz(), boxes)
    r = _core.crop(**cloud.kwargs(), boxes=boxes, return_removed=True)
    assert r["removed_data"] == cloud.points()[remove].tobytes()
    assert _core.crop(**cloud.kwargs(), boxes=boxes)["removed_data"] is None


def test_accepts_any_buffer_without_changing_it():
    rng = np.random.default_rng(12)
    cloud = Cloud("velodyne", 1000, 1, rng)
    kw = cloud.kwargs()
    raw = kw.pop("data")
    boxes = [box([-1] * 3, [1] * 3)]
    want = _core.crop(data=raw, **kw, boxes=boxes)["data"]
    array = np.frombuffer(raw, dtype=np.uint8).copy()
    for data in (bytearray(raw), memoryview(raw), array):
        assert _core.crop(data=data, **kw, boxes=boxes)["data"] == want
    assert array.tobytes() == raw
    with pytest.raises(ValueError, match="contiguous"):
        _core.crop(data=array[::2], **dict(kw, width=500, row_step=500 * 22), boxes=boxes)


@pytest.mark.parametrize("layout", ["ouster", "velodyne", "livox", "hesai"])
@pytest.mark.parametrize("height", [1, 3])
def test_the_pcl_engine_matches_the_native_pass_and_the_reference(layout, height):
    """~crop_engine pcl: pcl::CropBox finds what lies in the bounds, the exact shapes and the ray test
    run on it: the same bytes as the native pass, for every real lidar layout, organized or not."""
    rng = np.random.default_rng(13)
    cloud = Cloud(layout, 3000, height, rng)
    b = box([-0.8, -1.1, -0.5], [0.7, 0.9, 1.2], TRANSFORMS["tilted_offset"])
    ball = _core.BoxPart(min=[-0.6] * 3, max=[0.6] * 3, shape=_core.PartShape.SPHERE, radius=0.6)
    shapes = _core.Box(min=[-0.6] * 3, max=[0.6] * 3, box_from_cloud=TRANSFORMS["tilted_offset"], parts=[ball])
    kw = cloud.kwargs()
    for boxes, ray in (([b], {}), ([shapes], dict(ray_origin=[0.0, 0.0, 0.0], range_tolerance=0.1, max_shadow=2.0))):
        native = _core.crop(**kw, boxes=boxes, return_removed=True, **ray)
        pcl = _core.crop(**kw, boxes=boxes, return_removed=True, engine=_core.CropEngine.PCL, **ray)
        assert native["removed_count"] > 20 * height
        assert (pcl["data"], pcl["removed_data"], pcl["width"], pcl["height"]) == (
            native["data"], native["removed_data"], native["width"], native["height"])
    inside = np.flatnonzero(inside_reference(cloud.xyz(), [b]))
    r = _core.crop(**kw, boxes=[b], return_removed=True, engine=_core.CropEngine.PCL)
    assert r["removed_data"] == cloud.points()[inside].tobytes()


def test_the_pcl_engine_leaves_to_the_native_pass_what_cropbox_cannot_read():
    rng = np.random.default_rng(14)
    cloud = Cloud("ouster", 500, 2, rng)
    b = box([-0.8, -1.1, -0.5], [0.7, 0.9, 1.2])
    kw = cloud.kwargs()
    padded = dict(kw, row_step=kw["row_step"] + 8,
                  data=b"".join(row.tobytes() + bytes(8) for row in np.frombuffer(kw["data"], np.uint8).reshape(2, -1)))
    assert _core.crop(**padded, boxes=[b], engine=_core.CropEngine.PCL) == _core.crop(**padded, boxes=[b])
    assert "FLOAT32" in _core.pcl_engine_limits()
