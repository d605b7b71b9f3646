#!/usr/bin/python3
"""rostest node: aabb_publisher's exact body (~boxes shapes) of a moving arm with every kind of
collision shape (box, cylinder, mesh, sphere), through both filters: points inside each padded shape
are removed, points inside a shape's box but outside the shape are kept, and the nodelet publishes
byte for byte what the rospy node does. The truth is the URDF's geometry, written here, and tf."""
import unittest

import numpy as np
import rospy
import rostest

from aabb_body_filter.msg import AABB, BodyShapes
from aabb_body_filter.ros_conversions import transform_matrix
from aabb_body_filter.transforms import apply, pose
from arm_scene import ArmScene
from filter_test_helpers import Topic

PAD = 0.02  # the test's ~shape_padding
MARGIN = 0.004  # m: no test point nearer than this to a padded surface
APOTHEM = 0.05 * np.cos(np.pi / 6)  # the hexagonal prism's
# Per link: its shape in the link's frame (tests/urdf/shapes_arm.urdf), as a test of points q (N, 3)
# grown by g, and the box around it.
SHAPES = {
    "base_link": (lambda q, g: np.all(np.abs(q) <= np.array([0.15, 0.15, 0.05]) + g, axis=1),
                  ([-0.15, -0.15, -0.05], [0.15, 0.15, 0.05])),
    "upper_arm": (lambda q, g: (np.hypot(q[:, 0], q[:, 1]) <= 0.04 + g) & (np.abs(q[:, 2] - 0.25) <= 0.25 + g),
                  ([-0.04, -0.04, 0.0], [0.04, 0.04, 0.5])),
    "forearm": (lambda q, g: hexagon(apply(np.linalg.inv(pose(yaw=0.3)), q), g),
                ([-0.05, -0.05, 0.0], [0.05, 0.05, 0.3])),  # the box of the turned prism is a little larger
    "hand": (lambda q, g: np.linalg.norm(q, axis=1) <= 0.06 + g, ([-0.06, -0.06, -0.06], [0.06, 0.06, 0.06])),
}
TYPES = {"base_link": 1, "upper_arm": 3, "forearm": 0, "hand": 2}  # SolidPrimitive's numbers, 0: a hull


def hexagon(q, g):
    """Inside the hexagonal prism (circumradius 0.05 about z, z 0 to 0.3) with its planes moved out by g."""
    inside = (q[:, 2] >= -g) & (q[:, 2] <= 0.3 + g)
    for k in range(6):
        a = np.pi / 6 + k * np.pi / 3
        inside &= q[:, 0] * np.cos(a) + q[:, 1] * np.sin(a) <= APOTHEM + g
    return inside


class BodyShapesTest(unittest.TestCase):
    def setUp(self):
        self.scene = ArmScene()
        self.tf = self.scene.tf
        self.shapes = Topic("/body_shapes", BodyShapes)
        self.robot_boxes = Topic("/aabb", AABB)

    def tearDown(self):
        self.scene.stop()

    def link_poses(self, stamp):
        return {name: transform_matrix(self.tf.lookup_transform("base_link", name, stamp, rospy.Duration(1.0)).transform)
                for name in SHAPES}

    def test_points_in_each_shape_are_removed_and_in_its_box_corners_kept(self):
        rng = np.random.default_rng(11)
        checked = 0
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while checked < 4 and rospy.Time.now() < deadline:
            rospy.sleep(0.7)
            msg = self.shapes.messages[-1]
            stamp = msg.header.stamp
            self.assertIsNotNone(self.robot_boxes.wait_for(stamp, timeout=2.0), "no AABB with the shapes' stamp")
            self.assertEqual(msg.header.frame_id, "base_link")
            self.assertEqual({s.link: s.primitive.type for s in msg.shapes}, TYPES)
            poses = self.link_poses(stamp)

            def robot(points, grow):
                hit = np.zeros(len(points), bool)
                for name, (inside, _) in SHAPES.items():
                    hit |= inside(apply(np.linalg.inv(poses[name]), points), PAD + grow)
                return hit

            removed_points, corner_points = [], []
            for name, (inside, (lo, hi)) in SHAPES.items():
                q = rng.uniform(np.array(lo) - PAD, np.array(hi) + PAD, (4000, 3))
                if name == "forearm":  # the turned prism's box
                    q[:, :2] *= 1.2
                base = apply(poses[name], q)
                sure_in = inside(q, PAD - MARGIN)
                sure_out = ~robot(base, MARGIN)
                removed_points.append(base[sure_in][:40])
                corner_points.append(base[sure_out & np.all((q >= np.array(lo) - PAD) & (q <= np.array(hi) + PAD), axis=1)][:40])
                self.assertGreater(len(removed_points[-1]), 20, name)
                if name != "base_link":  # a box is its own box
                    self.assertGreater(len(corner_points[-1]), 5, "%s: no point in its box but outside it" % name)
            far = np.array([[3.0, 0.0, 0.0], [0.0, -4.0, 1.0]])
            self.scene.check_filters(self, np.concatenate(removed_points), np.concatenate(corner_points + [far]), stamp,
                                     seed=checked)
            checked += 1
        self.assertEqual(checked, 4)


if __name__ == "__main__":
    rospy.init_node("body_shapes_test")
    rostest.rosrun("aabb_body_filter", "body_shapes", BodyShapesTest)
