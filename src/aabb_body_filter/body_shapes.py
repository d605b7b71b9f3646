"""The exact body model (aabb_publisher ~boxes shapes, ROS-free): every counted collision shape as
itself, padded on every side by its link's ~padding x ~padding_scale plus ~shape_padding. Boxes,
cylinders and spheres stay those primitives (dimensions as shape_msgs/SolidPrimitive's); a mesh is
its convex hull with the planes moved out by the padding. A shape with no volume (a flat mesh, a
cylinder or sphere of radius 0) is published as its box."""
import numpy as np

from aabb_body_filter import _core, _mesh

NO_VERTICES = np.zeros((0, 3))
NO_TRIANGLES = np.zeros((0, 3), dtype=np.uint32)


class PaddedShapes:
    """The shapes of a ShapeSet padded once: per shape its kind (_core.PartShape), dimensions (as
    shape_msgs/SolidPrimitive's), and a hull's vertices and triangles (empty for primitives), in the shape's
    own frame, and what each was padded by (m)."""

    def __init__(self, shape_set, padding_scale, shape_padding):
        self.links = [s.link for s in shape_set.shapes]
        self.kinds, self.dimensions, self.vertices, self.triangles, self.paddings = [], [], [], [], []
        for shape in shape_set.shapes:
            pad = shape.pad * padding_scale + shape_padding
            self.paddings.append(pad)
            kind, dimensions, vertices, triangles = padded(shape, pad)
            self.kinds.append(kind)
            self.dimensions.append(dimensions)
            self.vertices.append(vertices)
            self.triangles.append(triangles)


def padded(shape, pad):
    """(kind, dimensions, hull vertices, hull triangles) of one ShapeExtent grown by pad (m)."""
    if shape.kind == _core.PartShape.CYLINDER and shape.disc > 0:
        return _core.PartShape.CYLINDER, [2 * (shape.half[2] + pad), shape.disc + pad], NO_VERTICES, NO_TRIANGLES
    if shape.kind == _core.PartShape.SPHERE and shape.ball > 0:
        return _core.PartShape.SPHERE, [shape.ball + pad], NO_VERTICES, NO_TRIANGLES
    if shape.kind == _core.PartShape.HULL and shape.hull is not None:
        vertices, triangles = _mesh.polytope(shape.hull, pad)
        return _core.PartShape.HULL, [], vertices, triangles
    return _core.PartShape.BOX, [float(v) for v in 2 * (box_half(shape) + pad)], NO_VERTICES, NO_TRIANGLES


def box_half(shape):
    """Half-extents of the box around a shape in its own frame."""
    return np.asarray(shape.half) + shape.disc * np.array([1.0, 1.0, 0.0]) + shape.ball


def boxed_shapes(shape_set):
    """Why shapes of the set are published as their boxes, one line each (the start-up log)."""
    lines = []
    for s in shape_set.shapes:
        if s.kind == _core.PartShape.HULL and s.hull is None:
            lines.append("link '%s': its mesh's vertices span no volume (fewer than 4 not in one plane); "
                         "using its box" % s.link)
        elif (s.kind == _core.PartShape.CYLINDER and s.disc <= 0) or (s.kind == _core.PartShape.SPHERE and s.ball <= 0):
            lines.append("link '%s': a %s of radius 0; using its box" % (s.link, s.kind.name.lower()))
    return lines
