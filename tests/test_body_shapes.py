"""The exact body model: convex hulls of meshes (qhull, capped, padded), the publisher's padded shapes,
and the core's containment of each kind at its boundary, against the geometry written here."""
import numpy as np
import pytest

from aabb_body_filter import _core, _core_testing, _mesh
from aabb_body_filter.aabb_geometry import ShapeExtent, ShapeSet
from aabb_body_filter.body_shapes import PaddedShapes, boxed_shapes
from aabb_body_filter.transforms import apply, pose
from aabb_body_filter.urdf_model import collision_shapes, parse_urdf
from clouds import Cloud
from test_urdf_meshes import write_binary_stl

CUBE = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * [0.1, 0.2, 0.3]


def contains(planes, points, eps=1e-9):
    return np.all(points @ planes[:, :3].T <= planes[:, 3] + eps, axis=1)


def test_the_hull_of_a_box_and_its_inner_points_is_its_six_faces():
    rng = np.random.default_rng(2)
    points = np.concatenate([CUBE, rng.uniform(-0.09, 0.09, (200, 3)) * [1, 2, 3]])
    planes = _mesh.hull_planes(points, 64)
    assert len(planes) == 6
    np.testing.assert_allclose(np.linalg.norm(planes[:, :3], axis=1), 1.0)
    offsets = sorted(np.round(planes[:, 3], 9))
    assert offsets == [0.1, 0.1, 0.2, 0.2, 0.3, 0.3]
    assert contains(planes, points).all()


def test_padding_moves_every_plane_out_and_the_polytope_holds_its_vertices():
    planes = _mesh.hull_planes(CUBE, 64)
    vertices, triangles = _mesh.polytope(planes, 0.05)
    np.testing.assert_allclose(np.sort(np.unique(np.round(np.abs(vertices), 9), axis=0), axis=0)[0], [0.15, 0.25, 0.35])
    assert len(vertices) == 8 and len(triangles) == 12
    for t in triangles:  # outward: every vertex on the inner side of every triangle
        a, b, c = vertices[t]
        n = np.cross(b - a, c - a)
        assert np.all((vertices - a) @ n <= 1e-12)


def test_the_hull_is_capped_and_still_holds_every_point():
    rng = np.random.default_rng(4)
    sphere = rng.normal(size=(3000, 3))
    sphere /= np.linalg.norm(sphere, axis=1)[:, None]
    full = _mesh.hull_planes(sphere, 100000)
    capped = _mesh.hull_planes(sphere, 32)
    assert len(full) > 1000 and 4 <= len(capped) <= 32
    assert contains(capped, sphere).all()
    # conservative, but not loose: the capped hull stays within a few cm of the unit sphere
    assert np.all(capped[:, 3] < 1.5)


def test_a_flat_mesh_has_no_hull_and_is_published_as_its_box(tmp_path):
    with pytest.raises(ValueError, match="span no volume"):
        _mesh.hull_planes(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0.5, 0.5, 0]], float), 64)
    with pytest.raises(ValueError, match="4 that are not in one plane"):
        _mesh.hull_planes(CUBE[:3], 64)
    flat = np.array([[[0, 0, 0], [0.2, 0, 0], [0, 0.1, 0]], [[0.2, 0, 0], [0.2, 0.1, 0], [0, 0.1, 0]]], float)
    write_binary_stl(tmp_path / "plate.stl", flat)
    urdf = parse_urdf('<robot name="r"><link name="plate"><collision><geometry><mesh filename="%s"/></geometry>'
                      '</collision></link><link name="rod"><collision><geometry><cylinder radius="0" length="0.2"/>'
                      '</geometry></collision></link></robot>' % (tmp_path / "plate.stl"))
    shapes = ShapeSet(collision_shapes(urdf, ["plate", "rod"], None, {}, 64))
    assert [s.hull for s in shapes.shapes] == [None, None]
    assert boxed_shapes(shapes) == [
        "link 'plate': its mesh's vertices span no volume (fewer than 4 not in one plane); using its box",
        "link 'rod': a cylinder of radius 0; using its box"]
    padded = PaddedShapes(shapes, 1.0, 0.01)
    assert padded.kinds == [_core.PartShape.BOX, _core.PartShape.BOX]
    np.testing.assert_allclose(padded.dimensions, [[0.22, 0.12, 0.02], [0.02, 0.02, 0.22]])


def test_primitives_grow_by_the_link_padding_scaled_and_the_shape_padding():
    shapes = ShapeSet([ShapeExtent("a", np.eye(4), np.array([0.1, 0.2, 0.3]), pad=0.01, kind=_core.PartShape.BOX),
                       ShapeExtent("b", np.eye(4), np.array([0, 0, 0.25]), disc=0.04, kind=_core.PartShape.CYLINDER),
                       ShapeExtent("c", np.eye(4), np.zeros(3), ball=0.06, pad=0.02, kind=_core.PartShape.SPHERE),
                       ShapeExtent("d", np.eye(4), np.array([0.1, 0.2, 0.3]), kind=_core.PartShape.HULL,
                                   hull=_mesh.hull_planes(CUBE, 64))])
    p = PaddedShapes(shapes, 2.0, 0.005)
    assert p.kinds == [_core.PartShape.BOX, _core.PartShape.CYLINDER, _core.PartShape.SPHERE, _core.PartShape.HULL]
    np.testing.assert_allclose(p.dimensions[0], [0.25, 0.45, 0.65])  # 2 * (half + 2 * 0.01 + 0.005)
    np.testing.assert_allclose(p.dimensions[1], [0.51, 0.045])  # height, radius
    np.testing.assert_allclose(p.dimensions[2], [0.105])
    np.testing.assert_allclose(np.abs(p.vertices[3]).max(axis=0), [0.105, 0.205, 0.305])


def part(kind, radius=0.0, planes=(), lo=(-1, -1, -1), hi=(1, 1, 1), at=np.eye(4)):
    return _core.BoxPart(min=lo, max=hi, part_from_box=np.linalg.inv(at), shape=kind, radius=radius,
                         planes=[np.asarray(p, float) for p in planes])


@pytest.mark.parametrize("layout", ["ouster", "velodyne"])
def test_the_crop_removes_what_lies_in_each_shape(layout):
    rng = np.random.default_rng(9)
    cyl_at, ball_at, hull_at = pose(roll=0.4, translation=(0.5, 0, 0)), pose(translation=(0, 0.6, 0)), pose(yaw=0.7)
    hull = _mesh.hull_planes(CUBE, 64)
    parts = [part(_core.PartShape.CYLINDER, 0.1, lo=(-0.1, -0.1, -0.2), hi=(0.1, 0.1, 0.2), at=cyl_at),
             part(_core.PartShape.SPHERE, 0.15, lo=(-0.15,) * 3, hi=(0.15,) * 3, at=ball_at),
             part(_core.PartShape.HULL, planes=hull, lo=-CUBE.max(axis=0), hi=CUBE.max(axis=0), at=hull_at)]
    lo, hi = _core_testing.bounds_of_parts(parts)
    box = _core.Box(min=lo, max=hi, parts=parts)
    cloud = Cloud(layout, 6000, 1, rng, spread=1.0)
    xyz = rng.uniform(-0.4, 0.8, (6000, 3))
    cloud.set_xyz(xyz)
    xyz = cloud.xyz().astype(float)  # as the cloud holds them (float32)
    q = apply(np.linalg.inv(cyl_at), xyz)
    in_cyl = (np.hypot(q[:, 0], q[:, 1]) <= 0.1) & (np.abs(q[:, 2]) <= 0.2)
    in_ball = np.linalg.norm(apply(np.linalg.inv(ball_at), xyz), axis=1) <= 0.15
    in_hull = contains(hull, apply(np.linalg.inv(hull_at), xyz), 0.0)
    truth = in_cyl | in_ball | in_hull
    assert in_cyl.sum() > 20 and in_ball.sum() > 20 and in_hull.sum() > 20
    r = _core.crop(cloud.buffer.tobytes(), cloud.fields, cloud.width, cloud.height, cloud.point_step, cloud.row_step,
                   boxes=[box], return_removed=True)
    assert r["removed_count"] == truth.sum()
    assert r["data"] == cloud.points()[~truth].tobytes()


def test_bad_shapes_name_their_link_and_change_nothing():
    s = _core.FilterSession(_core.FilterConfig.from_params({}))
    empty = np.zeros((0, 3))
    outcome = s.add_body_shapes(1000, "base_link", ["leg"], [_core.PartShape.CYLINDER.primitive], [[0.3, 0.0]], [[0, 0, 0]],
                                [[0, 0, 0, 1]], [empty], [empty.astype(np.uint32)])
    assert (outcome.verdict, outcome.reason) == (_core.Verdict.DROP, _core.Reason.INVALID_AABB)
    assert "link 'leg': dimension 1 is 0" in outcome.warning
    few = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    outcome = s.add_body_shapes(1000, "base_link", ["hand"], [_core.PartShape.HULL.primitive], [[]], [[0, 0, 0]], [[0, 0, 0, 1]],
                                [few], [np.array([[0, 1, 2]], np.uint32)])
    assert outcome.reason == _core.Reason.INVALID_AABB
    assert dict(s.report()[2])["dropped: invalid_aabb"] == "2"
    with pytest.raises(ValueError, match="one item per link"):
        s.add_body_shapes(1000, "base_link", ["a", "b"], [_core.PartShape.BOX.primitive], [[1, 1, 1]], [[0, 0, 0]], [[0, 0, 0, 1]],
                          [empty], [empty.astype(np.uint32)])


def test_the_tightest_model_wins_and_says_so_once():
    s = _core.FilterSession(_core.FilterConfig.from_params({}))
    empty = np.zeros((0, 3))
    assert s.add_aabb(1000, "base_link", [-1, -1, -1], [2, 2, 2]).reason == _core.Reason.NONE
    shapes = dict(links=["ball"], types=[_core.PartShape.SPHERE.primitive], dimensions=[[0.1]], positions=[[0, 0, 0]],
                  orientations=[[0, 0, 0, 1]], vertices=[empty], triangles=[empty.astype(np.uint32)])
    first = s.add_body_shapes(2000, "base_link", **shapes)
    assert first.verdict == _core.Verdict.OK and "body shapes arrive (1 shapes)" in first.note and not first.warning
    assert s.add_body_shapes(3000, "base_link", **shapes).warning == ""
    later = s.add_link_boxes(3000, "base_link", ["ball"], [[-1, -1, -1]], [[2, 2, 2]], [[0, 0, 0]], [[0, 0, 0, 1]])
    assert (later.verdict, later.reason) == (_core.Verdict.IGNORE, _core.Reason.SUPERSEDED)
    assert s.add_aabb(3000, "base_link", [-1, -1, -1], [2, 2, 2]).reason == _core.Reason.SUPERSEDED


def test_scan_beams_in_a_round_part_are_removed_and_in_its_box_corner_kept():
    cylinder = part(_core.PartShape.CYLINDER, 0.5, lo=(-0.5, -0.5, -0.1), hi=(0.5, 0.5, 0.1), at=pose(translation=(2, 0, 0)))
    lo, hi = _core_testing.bounds_of_parts([cylinder])
    box = _core.Box(min=lo, max=hi, parts=[cylinder])
    # returns at (1.6, 0) and (2.3, 0.3): in the cylinder; (1.55, 0.45): in its box, 0.64 m from its axis
    points = np.array([[1.6, 0.0], [2.3, 0.3], [1.55, 0.45]])
    for (x, y), inside in zip(points, [True, True, False]):
        _, removed, _ = _core.filter_scan(ranges=np.array([np.hypot(x, y)], np.float32), angle_min=float(np.arctan2(y, x)),
                                          angle_increment=0.0, range_min=0.1, range_max=10.0, boxes=[box])
        assert removed.tolist() == [inside], (x, y)


@pytest.mark.parametrize("layout", ["ouster", "velodyne"])
def test_the_ray_test_removes_what_the_body_hides_and_keeps_the_rest(layout):
    """Through the binding: a ball of 0.3 m at (2, 0, 0), the sensor at the origin; returns straight behind
    it within the shadow distance, in front of it within the tolerance, or closer than min_range go; the
    rest stays. The truth: the ray's distance to the centre, worked out here."""
    rng = np.random.default_rng(3)
    ball = part(_core.PartShape.SPHERE, 0.3, lo=(-0.3,) * 3, hi=(0.3,) * 3, at=pose(translation=(2, 0, 0)))
    lo, hi = _core_testing.bounds_of_parts([ball])
    box = _core.Box(min=lo, max=hi, parts=[ball])
    # half of them anywhere, half along rays near the ball's
    toward = np.column_stack([np.ones(4000), rng.uniform(-0.2, 0.2, (4000, 2))])
    toward *= (rng.uniform(0.2, 5.0, 4000) / np.linalg.norm(toward, axis=1))[:, None]
    xyz = np.concatenate([rng.uniform([-1, -3, -3], [6, 3, 3], (4000, 3)), toward])
    cloud = Cloud(layout, 8000, 1, rng)
    cloud.set_xyz(xyz)
    xyz = cloud.xyz().astype(float)
    rng_ = np.linalg.norm(xyz, axis=1)
    u = xyz / rng_[:, None]
    along = u @ [2.0, 0, 0]
    miss = np.linalg.norm(np.array([2.0, 0, 0]) - along[:, None] * u, axis=1)
    radius = 0.3 + 1e-6  # no padding, no divergence: kRaySlack
    entry = along - np.sqrt(np.maximum(radius ** 2 - miss ** 2, 0))
    hit = (miss <= radius) & (along > 0)
    inside = np.linalg.norm(xyz - [2, 0, 0], axis=1) <= 0.3
    truth = inside | (rng_ < 0.5) | (hit & (entry <= rng_ + 0.05) & (rng_ - entry <= 1.5))
    margin = (np.abs(miss - radius) < 1e-3) | (np.abs(entry - rng_ - 0.05) < 1e-3) | (np.abs(rng_ - entry - 1.5) < 1e-3)
    r = _core.crop(cloud.buffer.tobytes(), cloud.fields, cloud.width, cloud.height, cloud.point_step, cloud.row_step,
                   boxes=[box], return_removed=True, ray_origin=[0, 0, 0], range_tolerance=0.05, max_shadow=1.5,
                   min_range=0.5)
    removed = np.frombuffer(r["removed_data"], np.uint8).reshape(-1, cloud.point_step)
    got = np.zeros(len(xyz), bool)
    points = cloud.points()
    index = {p.tobytes(): k for k, p in enumerate(points)}
    for p in removed:
        got[index[p.tobytes()]] = True
    assert truth.sum() > 200 and (hit & ~inside).sum() > 100
    np.testing.assert_array_equal(got[~margin], truth[~margin])
