"""Shapes attached to the robot at runtime (aabb_publisher's attached_shapes: a held box, a new tool's
part), as the ShapeExtents the URDF's shapes are (ROS-free). Each is given in the frame of the link it
is attached to, with shape_msgs/SolidPrimitive's type numbers and dimensions (box x y z, cylinder
height radius, sphere radius) or, type 0, a mesh's vertices, whose convex hull it is; its padding
counts as its link's ~padding."""
from dataclasses import dataclass

import numpy as np

from . import _core
from .aabb_geometry import ShapeExtent
from .mesh_bounds import hull_planes
from .transforms import homogeneous, rpy_matrix

BOX, SPHERE, CYLINDER = 1, 2, 3  # shape_msgs/SolidPrimitive
DIMENSIONS = {BOX: 3, SPHERE: 1, CYLINDER: 2}
TYPE_NAMES = {"box": BOX, "sphere": SPHERE, "cylinder": CYLINDER}
EXTRA_EXPECTED = ("a list of shapes, each {link: name, type: box, sphere or cylinder, dimensions: [numbers] "
                  "(box x y z, sphere radius, cylinder height radius, m), xyz: [3 numbers] and rpy: [3 numbers] "
                  "(its pose in the link's frame, m and rad, default 0), padding: m (default 0)}")


class AttachError(ValueError):
    pass


@dataclass
class Attached:
    link: str
    type: int
    dimensions: list
    position: tuple  # x y z in the link's frame
    orientation: tuple  # quaternion x y z w
    vertices: np.ndarray = None  # (K, 3), type 0 only
    padding: float = 0.0


def attached_extents(shapes, known_links, max_hull_planes=None, label="attached shape"):
    """ShapeExtents of Attached shapes; AttachError naming the first that cannot be used (a link not
    in the model, a type or dimensions it does not take): then none of them is."""
    extents = []
    for k, s in enumerate(shapes):
        what = "%s %d (link '%s')" % (label, k, s.link)
        if s.link not in known_links:
            raise AttachError("%s: no link '%s' in the robot model" % (what, s.link))
        position, orientation = np.asarray(s.position, dtype=float), np.asarray(s.orientation, dtype=float)
        if not (np.all(np.isfinite(position)) and np.all(np.isfinite(orientation))):
            raise AttachError("%s: its pose is not finite" % what)
        if abs(np.linalg.norm(orientation) - 1.0) > 1e-3:
            raise AttachError("%s: its orientation (%s) is not a unit quaternion (x y z w; no turn is 0 0 0 1)"
                              % (what, " ".join("%g" % v for v in orientation)))
        pose = _core.pose_matrices(position.reshape(1, 3), orientation.reshape(1, 4))[0]
        if not (np.isfinite(s.padding) and s.padding >= 0):
            raise AttachError("%s: padding %r is not a finite number >= 0" % (what, s.padding))
        extents.append(_extent(s, pose, what, max_hull_planes))
    return extents


def _extent(s, pose, what, max_hull_planes):
    if s.type == 0:
        points = np.asarray(s.vertices if s.vertices is not None else [], dtype=float).reshape(-1, 3)
        if len(points) == 0 or not np.all(np.isfinite(points)):
            raise AttachError("%s: a hull (type 0) needs finite vertices" % what)
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre = (lo + hi) / 2.0
        hull = None if max_hull_planes is None else hull_planes(points - centre, max_hull_planes)
        return ShapeExtent(s.link, pose @ homogeneous(translation=centre), (hi - lo) / 2.0, pad=float(s.padding),
                           kind=_core.PartShape.HULL, hull=hull)
    if s.type not in DIMENSIONS:
        raise AttachError("%s: type %d is not a box (1), sphere (2), cylinder (3) or hull (0)" % (what, s.type))
    dims = np.asarray(s.dimensions, dtype=float)
    if len(dims) != DIMENSIONS[s.type] or not np.all(np.isfinite(dims)) or np.any(dims < 0):
        raise AttachError("%s: dimensions %s are not %d finite numbers >= 0" % (what, list(s.dimensions),
                                                                                  DIMENSIONS[s.type]))
    if s.type == BOX:
        return ShapeExtent(s.link, pose, dims / 2.0, pad=float(s.padding), kind=_core.PartShape.BOX)
    if s.type == SPHERE:
        return ShapeExtent(s.link, pose, np.zeros(3), ball=dims[0], pad=float(s.padding), kind=_core.PartShape.SPHERE)
    return ShapeExtent(s.link, pose, np.array([0.0, 0.0, dims[0] / 2.0]), disc=dims[1], pad=float(s.padding),
                       kind=_core.PartShape.CYLINDER)


def extra_shapes_of(value):
    """~extra_shapes (a parameter: fixed parts the URDF lacks) as Attached shapes; AttachError with
    the one line that stops the node when it is not a list of shapes."""
    def refuse(why):
        return AttachError("~extra_shapes: got %r (%s); expected %s" % (value, why, EXTRA_EXPECTED))

    if not isinstance(value, list):
        raise refuse("a %s" % type(value).__name__)
    shapes = []
    for k, item in enumerate(value):
        if not isinstance(item, dict) or not set(item) <= {"link", "type", "dimensions", "xyz", "rpy", "padding"}:
            raise refuse("item %d is not such a shape" % k)
        try:
            link, kind = item["link"], TYPE_NAMES[item["type"]]
            dims = [_number(v) for v in item["dimensions"]]
            xyz, rpy = ([_number(v) for v in item.get(key, [0.0, 0.0, 0.0])] for key in ("xyz", "rpy"))
            padding = _number(item.get("padding", 0.0))
        except (KeyError, TypeError, ValueError):
            raise refuse("item %d is not such a shape" % k) from None
        if not isinstance(link, str) or len(xyz) != 3 or len(rpy) != 3:
            raise refuse("item %d is not such a shape" % k)
        quaternion = _core.rotation_quaternions(np.array([rpy_matrix(*rpy)]))[0]
        shapes.append(Attached(link, kind, dims, tuple(xyz), tuple(quaternion), padding=padding))
    return shapes


def _number(v):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise TypeError(v)
    return float(v)
