"""The simulated robot as a real one differs from its URDF (ROS-free, numpy): its surfaces a few
millimetres off the collision shapes (cylinders rendered as polygonal prisms), its joints a few
tenths of a degree off what the joint states say, and those joint states late. The filter reads the
URDF and the joint states; the simulator casts against this robot, so the truth is what it hit."""
import dataclasses
from dataclasses import dataclass

import numpy as np

from .. import _core
from ..transforms import homogeneous
from ..urdf_model import origin_pose
from .lidar_sim import Solid


@dataclass
class ModelError:
    surface: float = 0.0         # m: each shape's surfaces move out or in by up to this (uniform, per shape)
    cylinder_sides: int = 0      # cylinders are rendered as prisms of this many sides (0: round)
    joint_offset: float = 0.0    # rad: each moving joint is off by 0.75-1.25x this, either way
    joint_latency: float = 0.0   # s: the joint states tell where the robot was this long ago


# A real robot's error from its URDF: surfaces 3 mm off, cylinders of 10 sides, joints 0.4 degrees
# off, joint states 5 ms late.
REAL_ROBOT = ModelError(surface=0.003, cylinder_sides=10, joint_offset=0.007, joint_latency=0.005)


def _rotation(axis, angle):
    """4x4 rotation by angle (rad) about a unit axis (Rodrigues)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return homogeneous(np.eye(3) + np.sin(angle) * skew + (1 - np.cos(angle)) * skew @ skew)


class JointChain:
    """Each link's parent and the joint that moves it (its origin, axis, name and offset), from a
    parsed URDF."""

    MOVING = ("revolute", "continuous")

    def __init__(self, root, joint_offset, rng):
        self.parent, self.offset, self.joint = {}, {}, {}
        for joint in root.findall("joint"):
            child, parent = joint.find("child").get("link"), joint.find("parent").get("link")
            self.parent[child] = parent
            axis_el = joint.find("axis")
            axis = [float(v) for v in (axis_el.get("xyz") if axis_el is not None else "1 0 0").split()]
            moving = joint.get("type") in self.MOVING
            self.joint[child] = (joint.get("name"), origin_pose(joint, "joint '%s'" % joint.get("name")), axis if moving else None)
            if moving and joint_offset > 0:
                angle = joint_offset * rng.uniform(0.75, 1.25) * rng.choice([-1.0, 1.0])
                self.offset[child] = _rotation(axis, angle)

    def forward(self, positions, links):
        """base <- link of the given links and their ancestors at joint positions {name: rad} (missing: 0),
        as robot_state_publisher gives them."""
        poses = {}

        def pose(link):
            if link not in poses:
                if link not in self.parent:
                    poses[link] = np.eye(4)
                else:
                    name, origin, axis = self.joint[link]
                    turn = _rotation(axis, positions.get(name, 0.0)) if axis is not None else np.eye(4)
                    poses[link] = pose(self.parent[link]) @ origin @ turn
            return poses[link]

        return {link: pose(link) for link in self.ancestors(links)}

    def ancestors(self, links):
        """The links and every link above them, roots last."""
        out, todo = [], list(links)
        while todo:
            link = todo.pop()
            if link not in out:
                out.append(link)
                if link in self.parent:
                    todo.append(self.parent[link])
        return out

    def true_poses(self, measured, root_frame):
        """base <- link of the real robot from the poses tf gives (base <- link, every link of
        ancestors()): each moving joint turned by its offset, which carries down its chain."""
        true = {}

        def pose(link):
            if link not in true:
                parent = self.parent.get(link)
                if parent is None or link == root_frame:
                    true[link] = measured[link]
                else:
                    joint = np.linalg.inv(measured[parent]) @ measured[link]
                    true[link] = pose(parent) @ joint @ self.offset.get(link, np.eye(4))
            return true[link]

        return {link: pose(link) for link in measured}


def _prism_planes(radius, half_length, sides):
    """The planes of a prism along z whose corners lie `radius` from its axis, as a mesh exporter
    makes a cylinder (its flats lie inside the circle)."""
    angles = 2 * np.pi * (np.arange(sides) + 0.5) / sides
    flat = radius * np.cos(np.pi / sides)
    sides_planes = np.stack([np.cos(angles), np.sin(angles), np.zeros(sides), np.full(sides, flat)], axis=1)
    caps = np.array([[0, 0, 1, half_length], [0, 0, -1, half_length]], float)
    return np.concatenate([sides_planes, caps])


def rendered_shapes(shapes, error, rng):
    """(link, Solid posed in the link's frame) of ShapeExtents (box, cylinder, sphere; meshes as their
    bounding box) as the real robot has them: each grown or shrunk by its own uniform draw within
    error.surface, cylinders as prisms of error.cylinder_sides sides with their corners on the grown
    radius."""
    out = []
    for shape in shapes:
        delta = rng.uniform(-error.surface, error.surface) if error.surface > 0 else 0.0
        pose = shape.link_from_shape
        if shape.disc > 0:
            radius, half_length = shape.disc + delta, shape.half[2] + delta
            if error.cylinder_sides >= 3:
                solid = Solid(_core.PartShape.HULL, pose, radius=float(np.hypot(radius, half_length)),
                              planes=_prism_planes(radius, half_length, error.cylinder_sides))
            else:
                solid = Solid(_core.PartShape.CYLINDER, pose, radius=radius, half_length=half_length)
        elif shape.ball > 0 and not np.any(shape.half):
            solid = Solid(_core.PartShape.SPHERE, pose, radius=shape.ball + delta)
        else:
            solid = Solid(_core.PartShape.BOX, pose, half=np.maximum(np.asarray(shape.half, float) + delta, 1e-4))
        out.append((shape.link, solid))
    return out


def solids_of_rendered(rendered, base_from_links):
    """The rendered shapes' Solids posed in base."""
    return [dataclasses.replace(solid, pose=base_from_links[link] @ solid.pose) for link, solid in rendered]
