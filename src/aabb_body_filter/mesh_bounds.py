"""Vertices, bounds and convex hulls of meshes in every format rviz reads (STL, DAE, OBJ, PLY, ...), through assimp
(aabb_body_filter._mesh) as rviz reads them: the scene's node transforms and a COLLADA <unit> applied,
its up_axis ignored. ROS-free: package:// URIs are resolved by a function the caller passes."""
import os

import numpy as np

from aabb_body_filter import _mesh


class MeshError(Exception):
    pass


def resolve_uri(uri, package_path):
    """File path of package://pkg/rel, file:///abs or a plain path. package_path(pkg) -> folder."""
    if uri.startswith("package://"):
        package, _, rel = uri[len("package://"):].partition("/")
        try:
            root = package_path(package)
        except Exception as exc:  # rospkg raises its own types
            raise MeshError("package '%s' of mesh %s not found: %s" % (package, uri, exc)) from None
        return os.path.join(root, rel)
    if uri.startswith("file://"):
        return uri[len("file://"):]
    return uri


def vertices(path, scale=(1.0, 1.0, 1.0)):
    """A mesh file's vertices (N, 3) in its own frame, metres, scaled by the URDF's scale."""
    try:
        return _mesh.vertices(path, scale=scale)
    except ValueError as exc:
        raise MeshError(str(exc)) from None


def hull_planes(points, max_planes):
    """The planes (M, 4) of the convex hull of points (N, 3), at most max_planes, or None when the points
    span no volume (a flat mesh)."""
    try:
        return _mesh.hull_planes(points, max_planes)
    except ValueError:
        return None


def vertex_bounds(path, scale=(1.0, 1.0, 1.0)):
    """(min, max) of a mesh file's vertices in its own frame, metres, scaled by the URDF's scale."""
    try:
        lo, hi = _mesh.vertex_bounds(path, scale=scale)
    except ValueError as exc:
        raise MeshError(str(exc)) from None
    return np.asarray(lo), np.asarray(hi)
