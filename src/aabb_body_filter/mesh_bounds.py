"""Bounds of a mesh's vertices, for STL (binary and ASCII, read here with numpy) and COLLADA
(DAE, through pycollada, Debian's python3-collada). Like rviz and geometric_shapes, a DAE's
up_axis is ignored and its <unit> scale applied. ROS-free: package:// URIs are resolved by a
function the caller passes."""
import os
import re

import numpy as np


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


def _stl_vertices(data):
    if len(data) >= 84:
        count = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
        if len(data) == 84 + 50 * count:
            facets = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                   count=count, offset=84)
            return facets["v"].reshape(-1, 3).astype(float)
    text = data.decode("ascii", errors="replace")
    if not text.lstrip().startswith("solid"):
        raise MeshError("not a binary STL (size does not match its facet count) nor an ASCII STL")
    numbers = re.findall(r"vertex\s+(\S+)\s+(\S+)\s+(\S+)", text)
    try:
        return np.array(numbers, dtype=float).reshape(-1, 3)
    except ValueError as exc:
        raise MeshError("bad vertex in ASCII STL: %s" % exc) from None


def _dae_vertices(path):
    try:
        import collada
        from collada.common import DaeBrokenRefError, DaeUnsupportedError
    except ImportError:
        raise MeshError("reading DAE meshes needs pycollada (Debian package python3-collada)") from None
    try:
        doc = collada.Collada(path, ignore=[DaeUnsupportedError, DaeBrokenRefError])
    except Exception as exc:
        raise MeshError("cannot parse COLLADA file: %s" % exc) from None
    unit = float(getattr(doc.assetInfo, "unitmeter", None) or 1.0)
    chunks = []
    if doc.scene is not None:
        for geometry in doc.scene.objects("geometry"):  # vertices posed by the scene's node transforms
            for primitive in geometry.primitives():
                if primitive.vertex is not None and len(primitive.vertex):
                    chunks.append(np.asarray(primitive.vertex, dtype=float).reshape(-1, 3))
    else:
        for geometry in doc.geometries:
            for primitive in geometry.primitives:
                if primitive.vertex is not None:
                    chunks.append(np.asarray(primitive.vertex, dtype=float).reshape(-1, 3))
    return np.concatenate(chunks) * unit if chunks else np.empty((0, 3))


def vertex_bounds(path):
    """(min, max) of a mesh file's vertices in its own frame, metres before URDF scale."""
    if not os.path.isfile(path):
        raise MeshError("mesh file %s does not exist" % path)
    ext = os.path.splitext(path)[1].lower()
    if ext == ".stl":
        with open(path, "rb") as f:
            vertices = _stl_vertices(f.read())
    elif ext == ".dae":
        vertices = _dae_vertices(path)
    else:
        raise MeshError("mesh format '%s' of %s is not supported (STL and DAE are)" % (ext, path))
    vertices = vertices[np.isfinite(vertices).all(axis=1)]
    if len(vertices) == 0:
        raise MeshError("mesh %s has no vertices" % path)
    return vertices.min(axis=0), vertices.max(axis=0)
