"""The collision geometry of a URDF as ShapeExtents (ROS-free; xml.etree, no urdf_parser_py)."""
import dataclasses
import xml.etree.ElementTree as ET

import numpy as np

from . import _core
from .aabb_geometry import ShapeExtent
from .mesh_bounds import MeshError, hull_planes, resolve_uri, vertices
from .transforms import homogeneous, rpy_matrix


class UrdfError(Exception):
    pass


def _floats(text, count, what):
    try:
        values = [float(v) for v in (text or "").split()]
    except ValueError:
        raise UrdfError("%s: '%s' is not %d numbers" % (what, text, count)) from None
    if len(values) != count or not np.all(np.isfinite(values)):
        raise UrdfError("%s: '%s' is not %d finite numbers" % (what, text, count))
    return values


def origin_pose(element, what):
    """An element's <origin> as a 4x4 pose (identity without one); UrdfError names `what` when it is bad."""
    origin = element.find("origin")
    if origin is None:
        return np.eye(4)
    xyz = _floats(origin.get("xyz", "0 0 0"), 3, what + " origin xyz")
    rpy = _floats(origin.get("rpy", "0 0 0"), 3, what + " origin rpy")
    return homogeneous(rpy_matrix(*rpy), xyz)


def _positive(element, attribute, what):
    value = _floats(element.get(attribute), 1, "%s %s" % (what, attribute))[0]
    if value < 0:
        raise UrdfError("%s %s is negative (%g)" % (what, attribute, value))
    return value


def _shape(link, origin, geometry, what, package_path, max_hull_planes=None):
    shapes = list(geometry)
    if len(shapes) != 1:
        raise UrdfError("%s: <geometry> must hold exactly one shape" % what)
    shape = shapes[0]
    if shape.tag == "box":
        size = _floats(shape.get("size"), 3, what + " box size")
        return ShapeExtent(link, origin, np.abs(size) / 2.0, kind=_core.PartShape.BOX)
    if shape.tag == "cylinder":
        radius = _positive(shape, "radius", what + " cylinder")
        length = _positive(shape, "length", what + " cylinder")
        return ShapeExtent(link, origin, np.array([0.0, 0.0, length / 2.0]), disc=radius, kind=_core.PartShape.CYLINDER)
    if shape.tag == "sphere":
        return ShapeExtent(link, origin, np.zeros(3), ball=_positive(shape, "radius", what + " sphere"), kind=_core.PartShape.SPHERE)
    if shape.tag == "mesh":
        uri = shape.get("filename")
        if not uri:
            raise UrdfError("%s: mesh without filename" % what)
        scale = _floats(shape.get("scale", "1 1 1"), 3, what + " mesh scale")  # negative: mirrored
        try:
            points = vertices(resolve_uri(uri, package_path), scale)
        except MeshError as exc:
            raise UrdfError("link '%s': mesh %s: %s" % (link, uri, exc)) from None
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre = (lo + hi) / 2.0
        hull = None if max_hull_planes is None else hull_planes(points - centre, max_hull_planes)
        return ShapeExtent(link, origin @ homogeneous(translation=centre), (hi - lo) / 2.0, kind=_core.PartShape.HULL, hull=hull)
    raise UrdfError("%s: unknown shape <%s>" % (what, shape.tag))


def parse_urdf(xml_text):
    try:
        root = ET.fromstring(xml_text)
    except ET.ParseError as exc:
        raise UrdfError("robot_description is not valid XML: %s" % exc) from None
    if root.tag != "robot":
        raise UrdfError("robot_description's root element is <%s>, not <robot>" % root.tag)
    return root


def link_names(root):
    return [link.get("name") for link in root.findall("link")]


def collision_shapes(root, links, package_path, padding=None, max_hull_planes=None):
    """ShapeExtents of every <collision> of the given links. padding: {link: metres} added on every side;
    max_hull_planes: meshes get their convex hulls of at most that many planes (None: none)."""
    padding = padding or {}
    shapes = []
    wanted = set(links)
    for link in root.findall("link"):
        name = link.get("name")
        if name not in wanted:
            continue
        for k, collision in enumerate(link.findall("collision")):
            what = "link '%s' collision %d" % (name, k)
            geometry = collision.find("geometry")
            if geometry is None:
                raise UrdfError("%s has no <geometry>" % what)
            shape = _shape(name, origin_pose(collision, what), geometry, what, package_path, max_hull_planes)
            shapes.append(dataclasses.replace(shape, pad=float(padding.get(name, 0.0))))
    return shapes


def links_with_collision(root):
    return [link.get("name") for link in root.findall("link") if link.find("collision") is not None]
