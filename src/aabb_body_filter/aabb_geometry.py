"""Axis-aligned bounds of posed collision shapes and the tolerance rule (ROS-free, numpy).

Every URDF shape reduces to a `ShapeExtent`: a centre frame in its link, half-extents of a box
in that frame, a disc radius in its x-y plane (a cylinder's round part), a ball radius (a
sphere) and the link's padding; _core.ShapePoser poses and bounds them (exact for a box, a
cylinder and a sphere: include/aabb_body_filter/shape_poser.hpp).
"""
from dataclasses import dataclass
from typing import NamedTuple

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


class PosedShapes(NamedTuple):
    """ShapeSet.posed: per shape its pose in the base frame, positions (N, 3) and quaternions x y z w
    (N, 4), and its bounds there, lo and hi (N, 3); min and max (3,) of them all."""
    positions: np.ndarray
    orientations: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    min: np.ndarray
    max: np.ndarray


class ShapeSet:
    """Shapes stacked into arrays, posed and bounded all at once by _core.ShapePoser."""

    def __init__(self, shapes):
        self.shapes = list(shapes)
        self.links = sorted({s.link for s in shapes})
        index = {name: i for i, name in enumerate(self.links)}
        self.link_index = np.array([index[s.link] for s in shapes], dtype=int)
        self.pad = np.array([s.pad for s in shapes], dtype=float)
        self.poser = _core.ShapePoser(
            self.link_index, np.array([s.link_from_shape for s in shapes]).reshape(-1, 4, 4),
            np.array([s.half for s in shapes], dtype=float).reshape(-1, 3), [s.disc for s in shapes],
            [s.ball for s in shapes], self.pad) if self.shapes else None

    def __len__(self):
        return len(self.link_index)

    def posed(self, base_from_links, padding_scale=1.0):
        """PosedShapes of the shapes, base_from_links (len(self.links), 4, 4) in self.links order."""
        if self.poser is None:
            raise ValueError("no collision shapes to bound")
        return PosedShapes(*self.poser.pose(np.asarray(base_from_links, dtype=float), padding_scale))

    def bounds(self, base_from_links, padding_scale=1.0):
        """(min, max) corners in the base frame; base_from_links: (len(self.links), 4, 4) in self.links order."""
        posed = self.posed(base_from_links, padding_scale)
        return posed.min, posed.max

    def link_bounds(self, padding_scale=1.0):
        """(min, max), each (len(self.links), 3): every link's shapes bounded in the link's own frame."""
        posed = self.posed(np.broadcast_to(np.eye(4), (len(self.links), 4, 4)), padding_scale)
        link_lo = np.full((len(self.links), 3), np.inf)
        link_hi = np.full((len(self.links), 3), -np.inf)
        np.minimum.at(link_lo, self.link_index, posed.lo)
        np.maximum.at(link_hi, self.link_index, posed.hi)
        return link_lo, link_hi

    def link_paddings(self, padding_scale=1.0):
        """Per link (len(self.links),): the padding its bounds hold on every side beyond its shapes."""
        pads = np.full(len(self.links), np.inf)
        np.minimum.at(pads, self.link_index, padding_scale * self.pad)
        return pads


def origins_poser(count):
    """A _core.ShapePoser whose shapes are the origins of `count` frames (~mode points): their bounds
    are those of the points."""
    if count == 0:
        raise ValueError("no points to bound")
    zeros = np.zeros(count)
    return _core.ShapePoser(np.arange(count), np.tile(np.eye(4), (count, 1, 1)), np.zeros((count, 3)), zeros, zeros,
                            zeros)


def apply_tolerance(lo, hi, tolerance):
    """The AABB's padding rule: aabb_min = min - TOLERANCE / 2, aabb_size = (max - min) + TOLERANCE
    (_core.apply_tolerance, as every box aabb_publisher makes)."""
    return _core.apply_tolerance(lo, hi, tolerance)


def tolerance_margin(tolerance):
    """What apply_tolerance adds on every side at least (m): the smallest half tolerance."""
    return float(np.min(tolerance)) / 2.0
