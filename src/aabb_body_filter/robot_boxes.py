"""What aabb_publisher computes for one robot state, ROS-free so that the node and the offline bag
tool make the same boxes: the AABB of the counted links (or frames) and, with ~boxes links, one box
per link in its own frame with the link's pose, or with ~boxes shapes every collision shape padded
and posed."""
import copy
from dataclasses import dataclass

import numpy as np

from aabb_body_filter import _core

from .aabb_geometry import ShapeSet, apply_tolerance, origins_poser, tolerance_margin
from .attached_shapes import AttachError, attached_extents
from .body_shapes import PaddedShapes, boxed_shapes
from .urdf_model import UrdfError, collision_shapes, link_names, links_with_collision, parse_urdf


class BodyModel:
    """What the box encloses: collision shapes of links (geometry) or frame origins (points)."""

    def __init__(self, config, urdf_xml, package_path, extra_shapes=()):
        """extra_shapes: ~extra_shapes' Attached shapes, fixed parts the URDF lacks (geometry mode)."""
        root = parse_urdf(urdf_xml)
        self.known_links = set(link_names(root))
        self.attached = []  # ShapeExtents on top of the URDF's (with_attached)
        if config.mode == _core.Source.POINTS:
            self.shapes, self.boxed = None, []
            self.frames = list(config.frames)
            self.poser = origins_poser(len(self.frames))
            return
        known = self.known_links
        unknown = [l for l in list(config.links) + list(config.ignore_links) + list(config.padding) if l not in known]
        if unknown:
            raise UrdfError("~links/~ignore_links/~padding name links not in the URDF: %s" % ", ".join(unknown))
        links = config.links or links_with_collision(root)
        links = [l for l in links if l not in set(config.ignore_links)]
        self.hull_planes = config.max_hull_planes if config.boxes == _core.Boxes.SHAPES else None
        self.urdf_shapes = collision_shapes(root, links, package_path, config.padding, self.hull_planes)
        try:
            self.urdf_shapes += attached_extents(extra_shapes, known, self.hull_planes, label="~extra_shapes item")
        except AttachError as exc:
            raise UrdfError(str(exc)) from None
        if len(self.urdf_shapes) == 0:
            raise UrdfError("no collision geometry in the links counted: %s" % (", ".join(links) or "none"))
        self._use_shapes(self.urdf_shapes)

    def _use_shapes(self, shapes):
        self.shapes = ShapeSet(shapes)
        self.frames = self.shapes.links
        self.poser = self.shapes.poser  # poses self.frames, in their order
        self.boxed = boxed_shapes(self.shapes) if self.hull_planes is not None else []  # lines for the log

    def attachment(self, given):
        """The ShapeExtents of attached_shapes' Attached shapes on this model; AttachError with the
        line to log (aabb_publisher's and filter_bag's alike) when the set is refused."""
        if self.shapes is None:
            raise AttachError("aabb_publisher: ~mode points has no shapes; attached_shapes ignored")
        try:
            return attached_extents(given, self.known_links, self.hull_planes)
        except AttachError as exc:
            raise AttachError("aabb_publisher: attached_shapes refused, what was attached stays: %s" % exc) from None

    def with_attached(self, extents):
        """This model with `extents` (attached_shapes' ShapeExtents) instead of any attached before:
        a new model, this one unchanged (a BoxMaker may be using it)."""
        model = copy.copy(self)
        model.attached = list(extents)
        if self.shapes is not None:
            model._use_shapes(self.urdf_shapes + model.attached)
        return model


@dataclass
class RobotBoxes:
    stamp_ns: int
    aabb_min: np.ndarray
    aabb_size: np.ndarray
    # With ~boxes links, per link of model.frames (else None): its box in its own frame, (links, 3)
    # each, its pose in the base frame, positions (links, 3) and quaternions x y z w (links, 4), and
    # the margin it holds beyond the link's shapes (links,).
    link_mins: np.ndarray = None
    link_sizes: np.ndarray = None
    link_paddings: np.ndarray = None
    link_positions: np.ndarray = None
    link_orientations: np.ndarray = None
    # With ~boxes shapes (else None): the padded shapes (PaddedShapes) and each one's pose in the base
    # frame, positions (shapes, 3) and quaternions x y z w (shapes, 4).
    shapes: PaddedShapes = None
    shape_positions: np.ndarray = None
    shape_orientations: np.ndarray = None


class BoxMaker:
    """Boxes from a tf buffer (aabb_body_filter._tf.TransformBuffer), once per new robot state."""

    def __init__(self, model):
        self.model = model
        self.last_stamp_ns = None
        self.all_static = False  # every frame's transform static at the last make: its box holds now, each turn
        self._link_boxes = (None, None)  # ((padding_scale, tolerance), (mins, sizes, paddings)): they change only with those
        self._padded = (None, None)  # ((padding_scale, shape_padding), PaddedShapes)

    def forget(self):
        self.last_stamp_ns = None

    def make(self, config, buffer, now_ns):
        """(RobotBoxes or None when the robot state is the one of the last boxes, {} ) or (None,
        {frame: why} for the frames without a transform)."""
        posed, stamp_ns, missing = buffer.posed_body(config.base_frame, self.model.frames, self.model.poser,
                                                     config.padding_scale, config.tolerance)
        if missing:
            return None, missing
        self.all_static = stamp_ns == 0
        stamp_ns = now_ns if self.all_static else stamp_ns  # every frame static: the box holds now
        if stamp_ns == self.last_stamp_ns:
            return None, {}
        self.last_stamp_ns = stamp_ns
        boxes = RobotBoxes(stamp_ns, posed.aabb_min, posed.aabb_size)
        if self.model.shapes is None:
            return boxes, {}
        if config.boxes == _core.Boxes.LINKS:
            boxes.link_mins, boxes.link_sizes, boxes.link_paddings = self._link_boxes_in_own_frames(config)
            boxes.link_positions, boxes.link_orientations = posed.link_positions, posed.link_orientations
        elif config.boxes == _core.Boxes.SHAPES:
            boxes.shapes = self._padded_shapes(config)
            boxes.shape_positions, boxes.shape_orientations = posed.shape_positions, posed.shape_orientations
        return boxes, {}

    def _padded_shapes(self, config):
        key = (config.padding_scale, config.shape_padding)
        if self._padded[0] != key:
            self._padded = (key, PaddedShapes(self.model.shapes, *key))
        return self._padded[1]

    def _link_boxes_in_own_frames(self, config):
        key = (config.padding_scale, tuple(config.tolerance))
        if self._link_boxes[0] != key:
            lo, hi = self.model.shapes.link_bounds(config.padding_scale)
            paddings = self.model.shapes.link_paddings(config.padding_scale) + tolerance_margin(config.tolerance)
            self._link_boxes = (key, (*apply_tolerance(lo, hi, config.tolerance), paddings))
        return self._link_boxes[1]


def add_robot_boxes(session, boxes, base_frame, frames, arrival):
    """Hands RobotBoxes to a FilterSession as aabb_publisher's messages: the tightest model first, as
    the node publishes them. The outcomes, one per message."""
    outcomes = []
    if boxes.shapes is not None:
        shapes = boxes.shapes
        outcomes.append(session.add_body_shapes(boxes.stamp_ns, base_frame, shapes.links,
                                                [kind.primitive for kind in shapes.kinds], shapes.dimensions,
                                                boxes.shape_positions, boxes.shape_orientations, shapes.vertices,
                                                shapes.triangles, shapes.paddings, arrival=arrival))
    if boxes.link_mins is not None:
        outcomes.append(session.add_link_boxes(boxes.stamp_ns, base_frame, frames, boxes.link_mins, boxes.link_sizes,
                                               boxes.link_positions, boxes.link_orientations, boxes.link_paddings,
                                               arrival=arrival))
    outcomes.append(session.add_aabb(boxes.stamp_ns, base_frame, boxes.aabb_min, boxes.aabb_size, arrival=arrival))
    return outcomes
