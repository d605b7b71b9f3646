"""Meshes (STL binary and ASCII, DAE, OBJ; through assimp) by the bounds of their vertices, URIs,
and URDF errors."""
import struct

import numpy as np
import pytest

from aabb_body_filter import _mesh
from aabb_body_filter.aabb_geometry import ShapeSet
from aabb_body_filter.mesh_bounds import MeshError, resolve_uri, vertex_bounds
from aabb_body_filter.urdf_model import UrdfError, collision_shapes, parse_urdf

TRIANGLES = np.array([[[0, 0, 0], [1, 0, 0], [0, 2, 0]], [[0, 0, 0], [0, 2, 0], [0.5, 0.5, -3]]], dtype=float)


def write_binary_stl(path, triangles):
    with open(path, "wb") as f:
        f.write(b"solid but binary".ljust(80, b" "))  # binary STLs may start with "solid" too
        f.write(struct.pack("<I", len(triangles)))
        for tri in triangles:
            f.write(struct.pack("<3f", 0, 0, 1) + struct.pack("<9f", *tri.reshape(-1)) + b"\0\0")


def write_ascii_stl(path, triangles):
    lines = ["solid t"]
    for tri in triangles:
        lines += ["facet normal 0 0 1", "outer loop"] + ["vertex %g %g %g" % tuple(v) for v in tri]
        lines += ["endloop", "endfacet"]
    path.write_text("\n".join(lines + ["endsolid t"]))


def write_dae(path, vertices, unit=1.0, node_offset=(0, 0, 0)):
    floats = " ".join("%g" % v for v in np.asarray(vertices).reshape(-1))
    path.write_text(f"""<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="{unit}" name="u"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="{len(vertices) * 3}">{floats}</float_array>
      <technique_common><accessor source="#pa" count="{len(vertices)}" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="{len(vertices) // 3}"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>{" ".join(str(i) for i in range(len(vertices)))}</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <translate>{" ".join(str(v) for v in node_offset)}</translate>
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>""")


@pytest.mark.parametrize("writer", [write_binary_stl, write_ascii_stl])
def test_stl_vertex_bounds(tmp_path, writer):
    writer(tmp_path / "m.stl", TRIANGLES)
    lo, hi = vertex_bounds(str(tmp_path / "m.stl"))
    np.testing.assert_allclose(lo, [0, 0, -3])
    np.testing.assert_allclose(hi, [1, 2, 0])


def test_dae_vertex_bounds_apply_unit_and_node_transform(tmp_path):
    write_dae(tmp_path / "m.dae", TRIANGLES.reshape(-1, 3), unit=0.01, node_offset=(10, 0, 0))
    lo, hi = vertex_bounds(str(tmp_path / "m.dae"))
    np.testing.assert_allclose(lo, [0.1, 0, -0.03])
    np.testing.assert_allclose(hi, [0.11, 0.02, 0])


def test_dae_up_axis_is_ignored_as_rviz_does(tmp_path):
    write_dae(tmp_path / "m.dae", TRIANGLES.reshape(-1, 3))
    text = (tmp_path / "m.dae").read_text().replace("Z_UP", "Y_UP")
    (tmp_path / "y.dae").write_text(text)
    lo, hi = vertex_bounds(str(tmp_path / "y.dae"))
    np.testing.assert_allclose([lo, hi], [[0, 0, -3], [1, 2, 0]], atol=1e-6)


def test_obj_vertex_bounds(tmp_path):
    # Franka's and UFactory's descriptions ship OBJ collision meshes
    lines = ["o part"] + ["v %g %g %g" % tuple(v) for v in TRIANGLES.reshape(-1, 3)] + ["f 1 2 3", "f 4 5 6"]
    (tmp_path / "m.obj").write_text("\n".join(lines) + "\n")
    lo, hi = vertex_bounds(str(tmp_path / "m.obj"))
    np.testing.assert_allclose([lo, hi], [[0, 0, -3], [1, 2, 0]], atol=1e-6)


def test_vertex_bounds_under_a_transform_and_scale(tmp_path):
    write_binary_stl(tmp_path / "m.stl", TRIANGLES)
    m = np.eye(4)
    m[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # 90 degrees about z
    m[:3, 3] = [0, 0, 1]
    lo, hi = _mesh.vertex_bounds(str(tmp_path / "m.stl"), frame_from_mesh=m, scale=[2, 1, 1])
    vertices = TRIANGLES.reshape(-1, 3) * [2, 1, 1] @ m[:3, :3].T + m[:3, 3]
    np.testing.assert_allclose([lo, hi], [vertices.min(axis=0), vertices.max(axis=0)], atol=1e-6)


def test_mesh_errors(tmp_path):
    with pytest.raises(MeshError, match="does not exist"):
        vertex_bounds(str(tmp_path / "missing.stl"))
    (tmp_path / "bad.stl").write_bytes(b"\x00\x01garbage")
    with pytest.raises(MeshError, match="cannot read mesh .*bad.stl"):
        vertex_bounds(str(tmp_path / "bad.stl"))
    (tmp_path / "m.xyz123").write_text("v 0 0 0")
    with pytest.raises(MeshError, match="cannot read mesh"):
        vertex_bounds(str(tmp_path / "m.xyz123"))


def test_uris():
    assert resolve_uri("package://pkg/meshes/a.stl", {"pkg": "/opt/pkg"}.__getitem__) == "/opt/pkg/meshes/a.stl"
    assert resolve_uri("file:///tmp/a.stl", None) == "/tmp/a.stl"
    with pytest.raises(MeshError, match="package 'nope'"):
        resolve_uri("package://nope/a.stl", {}.__getitem__)


def mesh_urdf(uri, scale="1 1 1", extra=""):
    return f"""<robot name="r"><link name="base_link"><collision><origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="{uri}" scale="{scale}"/></geometry></collision></link>{extra}</robot>"""


def test_mesh_in_urdf_is_scaled_and_posed(tmp_path):
    write_binary_stl(tmp_path / "m.stl", TRIANGLES)
    root = parse_urdf(mesh_urdf("package://robot/m.stl", scale="2 1 1"))
    shapes = ShapeSet(collision_shapes(root, ["base_link"], {"robot": str(tmp_path)}.__getitem__))
    lo, hi = shapes.bounds([np.eye(4)])
    # mesh box x [0, 2], y [0, 2], z [-3, 0]; yaw 90 deg maps x -> y, y -> -x; then z + 1
    np.testing.assert_allclose(lo, [-2, 0, -2], atol=1e-12)
    np.testing.assert_allclose(hi, [0, 2, 1], atol=1e-12)


def test_a_mirrored_mesh_is_bounded_where_it_is(tmp_path):
    write_binary_stl(tmp_path / "m.stl", TRIANGLES)  # x [0, 1], y [0, 2], z [-3, 0]
    root = parse_urdf(mesh_urdf("package://robot/m.stl", scale="-1 1 1").replace('rpy="0 0 1.5707963267948966"', ""))
    shapes = ShapeSet(collision_shapes(root, ["base_link"], {"robot": str(tmp_path)}.__getitem__))
    lo, hi = shapes.bounds([np.eye(4)])
    np.testing.assert_allclose([lo, hi], [[-1, 0, -2], [0, 2, 1]], atol=1e-12)


def test_missing_mesh_names_link_and_file(tmp_path):
    root = parse_urdf(mesh_urdf("file://%s/gone.stl" % tmp_path))
    with pytest.raises(UrdfError, match=r"link 'base_link': mesh file://.*gone.stl: .*does not exist"):
        collision_shapes(root, ["base_link"], None)
    assert collision_shapes(root, [], None) == []  # an ignored link is not read


@pytest.mark.parametrize("xml, message", [
    ("<robot><link", "not valid XML"),
    ("<model/>", "not <robot>"),
    ('<robot><link name="a"><collision><geometry><box size="1 1"/></geometry></collision></link></robot>',
     "box size: '1 1' is not 3"),
    ('<robot><link name="a"><collision><geometry><cylinder radius="-1" length="1"/></geometry></collision></link></robot>',
     "negative"),
    ('<robot><link name="a"><collision><geometry><cone/></geometry></collision></link></robot>', "unknown shape"),
    ('<robot><link name="a"><collision/></link></robot>', "no <geometry>"),
    ('<robot><link name="a"><collision><origin xyz="0 nan 0"/><geometry><sphere radius="1"/></geometry></collision></link></robot>',
     "origin xyz"),
])
def test_broken_urdf(xml, message):
    with pytest.raises(UrdfError, match=message):
        collision_shapes(parse_urdf(xml), ["a"], None)
