"""Axis-aligned bounds of posed collision shapes and the tolerance rule (ROS-free, numpy).

Every URDF shape reduces to a `ShapeExtent`: a centre frame in its link, half-extents of a box
in that frame, a disc radius in its x-y plane (a cylinder's round part), a ball radius (a
sphere) and the link's padding. Posed by R, t in the base frame, its exact AABB half-size on base
axis i is

    sum_j |R_ij| * half_j  +  disc * sqrt(1 - R_i2^2)  +  ball  +  padding * padding_scale

which is exact for a box (its corners), a cylinder (two discs and a segment) and a sphere.
"""
from dataclasses import dataclass

import numpy as np

from aabb_body_filter import _core


@dataclass(frozen=True)
class ShapeExtent:
    link: str
    link_from_shape: np.ndarray  # 4x4, the shape's centre and axes in its link frame
    half: np.ndarray  # box half-extents along the shape axes, metres
    disc: float = 0.0  # radius of a disc in the shape's x-y plane, metres
    ball: float = 0.0  # radius of a ball, metres
    pad: float = 0.0  # the link's padding on every side, metres (scaled by ~padding_scale)
    kind: _core.PartShape = _core.PartShape.BOX  # the URDF shape (a mesh: HULL)
    hull: np.ndarray = None  # a mesh's convex hull in the shape's frame, planes (M, 4); None: not made or flat


class ShapeSet:
    """Shapes stacked into arrays so the bounds of all of them take a few numpy calls."""

    def __init__(self, shapes):
        self.shapes = list(shapes)
        self.links = sorted({s.link for s in shapes})
        index = {name: i for i, name in enumerate(self.links)}
        self.link_index = np.array([index[s.link] for s in shapes], dtype=int)
        self.link_from_shape = np.array([s.link_from_shape for s in shapes]).reshape(-1, 4, 4)
        self.half = np.array([s.half for s in shapes], dtype=float).reshape(-1, 3)
        self.disc = np.array([s.disc for s in shapes], dtype=float)
        self.ball = np.array([s.ball for s in shapes], dtype=float)
        self.pad = np.array([s.pad for s in shapes], dtype=float)

    def __len__(self):
        return len(self.link_index)

    def bounds(self, base_from_links, padding_scale=1.0):
        """(min, max) corners in the base frame; base_from_links: (len(self.links), 4, 4) in self.links order."""
        return self.bounds_of_poses(self.shape_poses(base_from_links), padding_scale)

    def bounds_of_poses(self, poses, padding_scale=1.0):
        """bounds() of the shapes posed as shape_poses() gives them."""
        lo, hi = self._posed_bounds(poses, padding_scale)
        return lo.min(axis=0), hi.max(axis=0)

    def link_bounds(self, padding_scale=1.0):
        """(min, max), each (len(self.links), 3): every link's shapes bounded in the link's own frame."""
        own_frames = np.broadcast_to(np.eye(4), (len(self.links), 4, 4))
        lo, hi = self._posed_bounds(self.shape_poses(own_frames), padding_scale)
        link_lo = np.full((len(self.links), 3), np.inf)
        link_hi = np.full((len(self.links), 3), -np.inf)
        np.minimum.at(link_lo, self.link_index, lo)
        np.maximum.at(link_hi, self.link_index, hi)
        return link_lo, link_hi

    def link_paddings(self, padding_scale=1.0):
        """Per link (len(self.links),): the padding its bounds hold on every side beyond its shapes."""
        pads = np.full(len(self.links), np.inf)
        np.minimum.at(pads, self.link_index, padding_scale * self.pad)
        return pads

    def shape_poses(self, base_from_links):
        """Every shape's frame in the base frame (len(self), 4, 4); base_from_links in self.links order."""
        return np.asarray(base_from_links)[self.link_index] @ self.link_from_shape

    def _posed_bounds(self, poses, padding_scale):
        """Per shape (min, max) in the base frame, each (len(self), 3); poses as shape_poses() gives them."""
        if len(self) == 0:
            raise ValueError("no collision shapes to bound")
        rot = poses[:, :3, :3]
        centre = poses[:, :3, 3]
        half = np.einsum("nij,nj->ni", np.abs(rot), self.half)
        half += self.disc[:, None] * np.sqrt(np.maximum(1.0 - rot[:, :, 2] ** 2, 0.0))  # never above 1
        half += (self.ball + padding_scale * self.pad)[:, None]
        return centre - half, centre + half


def points_bounds(points):
    """(min, max) over a set of points, shape (N, 3)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(points) == 0:
        raise ValueError("no points to bound")
    return points.min(axis=0), points.max(axis=0)


def apply_tolerance(lo, hi, tolerance):
    """The seed's rule: aabb_min = min - TOLERANCE / 2, aabb_size = (max - min) + TOLERANCE."""
    lo, hi, tol = (np.asarray(v, dtype=float) for v in (lo, hi, tolerance))
    return lo - tol / 2.0, (hi - lo) + tol


def tolerance_margin(tolerance):
    """What apply_tolerance adds on every side at least (m): the smallest half tolerance."""
    return float(np.min(tolerance)) / 2.0
