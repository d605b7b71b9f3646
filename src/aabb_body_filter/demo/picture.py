"""The demo's picture: the last cloud before and after filtering, seen from above and from the side, with
the outlines of the body model the filter used and the truth's robot returns and veil."""
import numpy as np
from shape_msgs.msg import SolidPrimitive

from aabb_body_filter import _core

from .lidar_sim import ROBOT, VEIL

CIRCLE = np.linspace(0.0, 2.0 * np.pi, 32, endpoint=False)
UNIT_CUBE = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
VIEWS = [((0, 1), "top view (x, y)", (-2.0, 2.0), (-2.0, 2.0)), ((0, 2), "side view (x, z)", (-2.0, 2.0), (-0.3, 1.0))]


def pose_matrix(pose):
    """4x4 matrix of a geometry_msgs/Pose."""
    p, q = pose.position, pose.orientation
    return _core.pose_matrices(np.array([[p.x, p.y, p.z]]), np.array([[q.x, q.y, q.z, q.w]]))[0]


def shape_points(shape):
    """Points on the surface of one aabb_body_filter/BodyShape (padded, as published), in its frame's frame."""
    d = list(shape.primitive.dimensions)
    kind = shape.primitive.type
    if kind == 0:  # a hull
        local = np.array([[v.x, v.y, v.z] for v in shape.hull.vertices])
    elif kind == SolidPrimitive.BOX:
        local = (UNIT_CUBE - 0.5) * np.array(d)
    elif kind == SolidPrimitive.SPHERE:  # three great circles
        ring = np.c_[np.cos(CIRCLE), np.sin(CIRCLE), np.zeros_like(CIRCLE)]
        local = d[0] * np.vstack([ring, ring[:, [0, 2, 1]], ring[:, [2, 0, 1]]])
    else:  # CYLINDER, CONE: the rims (a cone's tip as a rim of radius 0)
        rim = np.c_[np.cos(CIRCLE), np.sin(CIRCLE)] * d[1]
        top = rim * (0.0 if kind == SolidPrimitive.CONE else 1.0)
        local = np.vstack([np.c_[rim, np.full(len(rim), -d[0] / 2)], np.c_[top, np.full(len(rim), d[0] / 2)]])
    m = pose_matrix(shape.pose)
    return local @ m[:3, :3].T + m[:3, 3]


def aabb_points(box):
    """The 8 corners of a box given as aabb_min and aabb_size (an AABB, a LinkAABB), in its own frame."""
    lo = np.array([box.aabb_min.x, box.aabb_min.y, box.aabb_min.z])
    return lo + UNIT_CUBE * np.array([box.aabb_size.x, box.aabb_size.y, box.aabb_size.z])


def link_box_points(box):
    """The 8 corners of one aabb_body_filter/LinkAABB in its message's frame."""
    m = pose_matrix(box.pose)
    return aabb_points(box) @ m[:3, :3].T + m[:3, 3]


def outline(points):
    """Convex hull (counter-clockwise) of 2D points: the monotone chain."""
    pts = sorted(set(map(tuple, np.round(points, 6))))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and np.cross(np.subtract(chain[-1], chain[-2]), np.subtract(p, chain[-2])) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]
    return np.array(half(pts) + half(pts[::-1]))


def draw(path, raw_base, out_base, truth, parts, model, frame_id):
    """Writes the picture: `raw_base` and `out_base` (N, 3) the raw and filtered clouds in the base frame,
    `truth` (N,) the simulator's labels, `parts` a list of (M, 3) point sets of the body model's parts in
    the base frame (each drawn as its outline), `model` its name for the legend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    robot, veil = truth == ROBOT, truth == VEIL
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    for row, ((i, j), title, xlim, ylim) in enumerate(VIEWS):
        for col, (pts, label) in enumerate([(raw_base, "raw cloud"), (out_base, "filtered cloud")]):
            ax = axes[row, col]
            finite = np.isfinite(pts).all(axis=1)
            env = finite & ~robot & ~veil
            ax.scatter(pts[env, i], pts[env, j], s=0.3, c="0.45", label="environment")
            robot_here, veil_here = robot & finite, veil & finite
            what = "(truth)" if col == 0 else "left: %d"
            ax.scatter(pts[robot_here, i], pts[robot_here, j], s=1.0 if col == 0 else 4.0, c="red",
                       label="robot returns " + (what if col == 0 else what % robot_here.sum()))
            ax.scatter(pts[veil_here, i], pts[veil_here, j], s=1.0 if col == 0 else 4.0, c="tab:blue",
                       label="veil, mixed pixels " + (what if col == 0 else what % veil_here.sum()))
            for k, part in enumerate(parts):
                ax.add_patch(Polygon(outline(part[:, [i, j]]), closed=True, fill=False, lw=0.8, color="darkorange",
                                     label=model if k == 0 else None))
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.set_aspect("equal")
            ax.set_title("%s, %s" % (label, title))
            ax.legend(loc="upper right", fontsize=8, markerscale=6)
    fig.suptitle("aabb_body_filter on a walking hexapod: lidar frame %s, drawn in base_link" % frame_id)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
