"""Distances along rays to planes, oriented boxes, cylinders and spheres (ROS-free, numpy).

Every function takes one ray origin `o` (3,) and unit directions `d` (N, 3) in the same frame,
and returns the distance to the first hit in front of the origin for each ray, or inf.
A shape that contains the origin is not hit (the sensor sits outside every shape it sees).
"""
import numpy as np

EPS = 1e-9


def _nearest(*candidates):
    """Per ray, the smallest candidate distance in front of the origin; NaN counts as no hit."""
    best = np.full(candidates[0].shape, np.inf)
    for t in candidates:
        best = np.where((t > EPS) & (t < best), t, best)  # NaN compares false: skipped
    return best


def to_local(pose, o, d):
    """Origin and directions in the frame of a 4x4 pose (world <- local)."""
    r, c = pose[:3, :3], pose[:3, 3]
    return r.T @ (o - c), d @ r


def plane(o, d, point, normal):
    normal = np.asarray(normal, dtype=float)
    denom = d @ normal
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (np.asarray(point) - o) @ normal / denom
    return _nearest(np.where(np.abs(denom) > EPS, t, np.inf))


def box(o, d, pose, half):
    lo, ld = to_local(pose, o, d)
    half = np.asarray(half, dtype=float)
    if np.all(np.abs(lo) <= half):
        return np.full(len(d), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - lo) / ld
        t2 = (half - lo) / ld
    # fmin/fmax skip the NaN of a ray parallel to a slab and on its face (0 / 0); column by
    # column, as a reduction over axis 1 of length 3 is slow in numpy
    lo_t, hi_t = np.fmin(t1, t2), np.fmax(t1, t2)
    near = np.fmax(np.fmax(lo_t[:, 0], lo_t[:, 1]), lo_t[:, 2])
    far = np.fmin(np.fmin(hi_t[:, 0], hi_t[:, 1]), hi_t[:, 2])
    return _nearest(np.where(far >= np.maximum(near, 0.0), near, np.inf))


def cylinder(o, d, pose, radius, half_length):
    """A cylinder along the local z axis, centred at the pose's origin."""
    lo, ld = to_local(pose, o, d)
    if lo[0] ** 2 + lo[1] ** 2 <= radius ** 2 and abs(lo[2]) <= half_length:
        return np.full(len(d), np.inf)
    a = ld[:, 0] ** 2 + ld[:, 1] ** 2
    b = 2 * (lo[0] * ld[:, 0] + lo[1] * ld[:, 1])
    c = lo[0] ** 2 + lo[1] ** 2 - radius ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(b * b - 4 * a * c)  # NaN where the ray misses the infinite cylinder
        hits = []
        for t in ((-b - root) / (2 * a), (-b + root) / (2 * a)):
            hits.append(np.where(np.abs(lo[2] + t * ld[:, 2]) <= half_length, t, np.inf))
        for z in (-half_length, half_length):
            t = (z - lo[2]) / ld[:, 2]
            x, y = lo[0] + t * ld[:, 0], lo[1] + t * ld[:, 1]
            hits.append(np.where(x * x + y * y <= radius ** 2, t, np.inf))
    return _nearest(*hits)


def sphere(o, d, centre, radius):
    oc = o - np.asarray(centre, dtype=float)
    c = oc @ oc - radius ** 2
    if c <= 0:
        return np.full(len(d), np.inf)
    b = d @ oc
    disc = b * b - c
    with np.errstate(invalid="ignore"):
        t = -b - np.sqrt(disc)  # NaN where the ray misses
    return _nearest(t)


def polytope(o, d, pose, planes):
    """A convex polytope: planes (M, 4) of (normal, offset) in the pose's frame, inside where
    normal . q <= offset (a box or a polygonal prism: the rendered robot's cylinders)."""
    lo, ld = to_local(pose, o, d)
    normals, offsets = planes[:, :3], planes[:, 3]
    gap = offsets - normals @ lo  # > 0: the origin is on the inner side of that plane
    if np.all(gap >= 0):
        return np.full(len(d), np.inf)
    rate = ld @ normals.T  # (N, M): how fast each ray approaches each plane
    with np.errstate(divide="ignore", invalid="ignore"):
        t = gap[None, :] / rate
    entering, leaving = rate < 0, rate > 0
    near = np.max(np.where(entering, t, -np.inf), axis=1)
    far = np.min(np.where(leaving, t, np.inf), axis=1)
    parallel_outside = np.any((rate == 0) & (gap[None, :] < 0), axis=1)
    return _nearest(np.where((far >= np.maximum(near, 0.0)) & ~parallel_outside, near, np.inf))
