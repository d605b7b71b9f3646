"""Per-link boxes: a box made of parts in the core, the session's AABBArray input, the links' own
bounds in aabb_publisher's geometry, quaternions of the link poses."""
import numpy as np
import pytest

from aabb_body_filter import _core, _core_testing
from aabb_body_filter.aabb_geometry import ShapeExtent, ShapeSet
from aabb_body_filter.transforms import apply, pose
from clouds import Cloud, inside_reference, with_xyz_nan
from transforms_for_tests import as_found, quaternion_matrices

LAYOUTS = ["velodyne", "ouster", "xyz_float64"]


def random_links(rng, n):
    """n link boxes posed in the base frame: (mins, sizes, base <- link matrices)."""
    mins = rng.uniform(-0.3, -0.05, (n, 3))
    sizes = rng.uniform(0.1, 0.6, (n, 3))
    poses = np.array([pose(*rng.uniform(-np.pi, np.pi, 3), translation=rng.uniform(-1, 1, 3)) for _ in range(n)])
    return mins, sizes, poses


def parts_of(mins, sizes, poses):
    return [_core.BoxPart(min=lo, max=lo + size, part_from_box=np.linalg.inv(m)) for lo, size, m in zip(mins, sizes, poses)]


def test_bounds_of_parts_hold_every_corner_and_touch_each_face():
    rng = np.random.default_rng(3)
    mins, sizes, poses = random_links(rng, 7)
    lo, hi = _core_testing.bounds_of_parts(parts_of(mins, sizes, poses))
    corners = np.concatenate([apply(m, [lo_ + size * [i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
                              for lo_, size, m in zip(mins, sizes, poses)])
    np.testing.assert_allclose(corners.min(axis=0), lo, atol=1e-12)
    np.testing.assert_allclose(corners.max(axis=0), hi, atol=1e-12)
    with pytest.raises(ValueError):
        _core_testing.bounds_of_parts([])


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("height", [1, 16])
@pytest.mark.parametrize("invert", [False, True])
def test_a_box_of_parts_removes_what_lies_in_a_part(layout, height, invert):
    rng = np.random.default_rng(5)
    mins, sizes, poses = random_links(rng, 30)
    parts = parts_of(mins, sizes, poses)
    cloud_from_base = pose(yaw=0.3, pitch=0.2, translation=(0.5, 0.0, -0.2))
    base_from_cloud = np.linalg.inv(cloud_from_base)
    lo, hi = _core_testing.bounds_of_parts(parts)
    box = _core.Box(min=lo, max=hi, box_from_cloud=base_from_cloud, parts=parts)
    cloud = Cloud(layout, 4096 // height, height, rng, spread=1.5)
    cloud.set_xyz(apply(cloud_from_base, rng.uniform(-1.5, 1.5, (4096, 3))))
    truth = inside_reference(cloud.xyz(), [box])
    in_bound = inside_reference(cloud.xyz(), [_core.Box(min=lo, max=hi, box_from_cloud=base_from_cloud)])
    assert 50 < truth.sum() < in_bound.sum() - 50  # points inside the bound but between the parts exist
    r = _core.crop(cloud.buffer.tobytes(), cloud.fields, cloud.width, cloud.height, cloud.point_step, cloud.row_step,
                   boxes=[box], invert=invert)
    removed = truth ^ invert
    assert r["removed_count"] == removed.sum()
    if height > 1:
        assert r["data"] == with_xyz_nan(cloud, removed)
    else:
        assert r["data"] == cloud.points()[~removed].tobytes()


def session_with_links(mins, sizes, poses, frame="base_link", names=None):
    s = _core.FilterSession(_core.FilterConfig.from_params({}))
    names = names or ["link%d" % i for i in range(len(mins))]
    q = _core.rotation_quaternions(poses[:, :3, :3])
    return s, s.add_link_boxes(1000, frame, names, mins, sizes, poses[:, :3, 3], q)


def filter_points(session, xyz, cloud_from_base=np.eye(4)):
    layout = _core.CloudLayout([("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], len(xyz), 1, 12, 12 * len(xyz))
    data = np.asarray(xyz, np.float32).tobytes()
    plan = session.plan_cloud(1000, "lidar", layout, data)
    assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
    assert [(q.target_frame, q.source_frame) for q in plan.queries] == [("base_link", "lidar")]  # one lookup
    outcome, r = session.filter_cloud(plan, [as_found(np.linalg.inv(cloud_from_base))], layout, data)
    return np.frombuffer(r["data"], np.float32).reshape(-1, 3)


def test_session_removes_points_in_any_link_box_and_keeps_those_between():
    # two links, 1 m apart along x, each turned 45 degrees about z
    mins = np.array([[-0.1, -0.1, -0.1]] * 2)
    sizes = np.array([[0.2, 0.2, 0.2]] * 2)
    poses = np.array([pose(yaw=np.pi / 4, translation=(x, 0, 0)) for x in (0.0, 1.0)])
    session, outcome = session_with_links(mins, sizes, poses)
    assert outcome.verdict == _core.Verdict.OK
    cloud_from_base = pose(roll=0.5, translation=(0.2, 0.3, 0.1))
    base_points = np.array([[0, 0, 0], [1, 0, 0], [0.5, 0, 0], [0.13, 0, 0], [0.0, 0.0, 0.05]])
    kept = filter_points(session, apply(cloud_from_base, base_points), cloud_from_base)
    # the corner of a turned link reaches x = 0.141; between the links and beside the corner: kept
    np.testing.assert_allclose(apply(np.linalg.inv(cloud_from_base), kept), base_points[[2]], atol=1e-5)


def test_link_boxes_win_over_whole_robot_boxes():
    mins, sizes = np.array([[-0.1, -0.1, -0.1]]), np.array([[0.2, 0.2, 0.2]])
    session, first = session_with_links(mins, sizes, np.array([np.eye(4)]))
    assert "per-link" in first.note and not first.warning
    outcome = session.add_aabb(1000, "base_link", [-5, -5, -5], [10, 10, 10])
    assert (outcome.verdict, outcome.reason) == (_core.Verdict.IGNORE, _core.Reason.SUPERSEDED)
    assert filter_points(session, [[0, 0, 0], [1, 0, 0]]).tolist() == [[1, 0, 0]]


@pytest.mark.parametrize("change, problem", [
    (lambda m, s, p, q: (m, -s, p, q), "link 'link0': negative aabb_size"),
    (lambda m, s, p, q: (m, s, p, 2 * q), "link 'link0': a non-finite position or a quaternion of norm 2"),
    (lambda m, s, p, q: (m, s, p * np.nan, q), "link 'link0': a non-finite position"),
    (lambda m, s, p, q: (m[:0], s[:0], p[:0], q[:0]), "no link boxes"),
])
def test_bad_link_boxes_are_dropped_naming_the_link(change, problem):
    s = _core.FilterSession(_core.FilterConfig.from_params({}))
    m, size, p, q = change(np.zeros((1, 3)), np.ones((1, 3)), np.zeros((1, 3)), np.array([[0, 0, 0, 1.0]]))
    outcome = s.add_link_boxes(1000, "base_link", ["link0"][:len(m)], m, size, p, q)
    assert (outcome.verdict, outcome.reason) == (_core.Verdict.DROP, _core.Reason.INVALID_AABB)
    assert problem in outcome.warning
    with pytest.raises(ValueError):
        s.add_link_boxes(1000, "base_link", ["a", "b"], m, size, p, q)  # rows do not match the links


def test_scan_beams_in_a_part_are_removed_and_between_parts_kept():
    parts = [_core.BoxPart(min=[-0.1, -0.1, -0.1], max=[0.1, 0.1, 0.1], part_from_box=np.linalg.inv(pose(translation=(x, 0, 0))))
             for x in (1.0, 3.0)]
    lo, hi = _core_testing.bounds_of_parts(parts)
    box = _core.Box(min=lo, max=hi, parts=parts)
    ranges = np.array([1.0, 2.0, 3.0, 4.0], np.float32)  # all along x: angle 0
    out, removed, count = _core.filter_scan(ranges=ranges, angle_min=0.0, angle_increment=0.0, range_min=0.1,
                                            range_max=10.0, boxes=[box])
    assert removed.tolist() == [True, False, True, False] and count == 2


def test_link_bounds_are_each_links_shapes_in_its_own_frame():
    shapes = ShapeSet([
        ShapeExtent("arm", pose(yaw=np.pi / 2, translation=(0.5, 0, 0)), np.array([0.2, 0.05, 0.05])),
        ShapeExtent("arm", np.eye(4), np.zeros(3), ball=0.1, pad=0.02),
        ShapeExtent("hand", pose(translation=(0, 0, 0.1)), np.zeros(3), disc=0.03, pad=0.01),
    ])
    lo, hi = shapes.link_bounds(padding_scale=2.0)
    assert shapes.links == ["arm", "hand"]
    np.testing.assert_allclose(lo, [[-0.14, -0.2, -0.14], [-0.05, -0.05, 0.08]])
    np.testing.assert_allclose(hi, [[0.55, 0.2, 0.14], [0.05, 0.05, 0.12]])
    # the margin every side of a link's box holds beyond all its shapes: the least of their paddings
    np.testing.assert_allclose(shapes.link_paddings(padding_scale=2.0), [0.0, 0.02])


def test_rotation_quaternions_give_back_the_rotations():
    rng = np.random.default_rng(0)
    q = rng.normal(size=(500, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    turns = [pose(roll=np.pi), pose(pitch=np.pi), pose(yaw=np.pi), np.eye(4)]
    m = np.concatenate([quaternion_matrices(q), np.array(turns)[:, :3, :3]])
    back = _core.rotation_quaternions(m)
    np.testing.assert_allclose(quaternion_matrices(back), m, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(back, axis=1), 1.0)
    assert (back[:, 3] >= 0).all()
