#!/usr/bin/python3
"""rostest node: a box attached to the swinging arm's hand (attached_shapes) is removed by both
filters wherever the hand takes it; detached, the same space is kept; a shape on a link the model
lacks is refused and changes nothing; ~extra_shapes' part is there from the start. The truth is the box written here and tf's hand pose."""
import unittest

import numpy as np
import rospy
import rostest
from rosgraph_msgs.msg import Log

from aabb_body_filter.msg import BodyShape, BodyShapes
from aabb_body_filter.ros_conversions import transform_matrix
from aabb_body_filter.transforms import apply
from arm_scene import ArmScene
from filter_test_helpers import Topic, wait_for_subscribers

HALF = np.array([0.1, 0.05, 0.05])  # the held box's half size
CENTRE = np.array([0.0, 0.0, 0.2])  # in the hand's frame: beyond the hand's sphere (0.06, padded 0.08)
PAD = 0.02  # the launch file's ~shape_padding
MARGIN = 0.005


def held_box(link="hand"):
    s = BodyShape(link=link)
    s.pose.position.x, s.pose.position.y, s.pose.position.z = CENTRE
    s.pose.orientation.w = 1.0
    s.primitive.type, s.primitive.dimensions = 1, list(2 * HALF)
    return BodyShapes(shapes=[s])


class AttachedShapesTest(unittest.TestCase):
    def setUp(self):
        self.scene = ArmScene()
        self.shapes = Topic("/body_shapes", BodyShapes)
        self.warnings = []
        rospy.Subscriber("/rosout", Log, lambda m: self.warnings.append(m.msg) if m.level >= Log.WARN else None)
        self.attach = rospy.Publisher("/attached_shapes", BodyShapes, queue_size=1, latch=True)
        wait_for_subscribers(self.attach)

    def tearDown(self):
        self.scene.stop()

    def wait_for_shapes(self, count, timeout=10.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline:
            if self.shapes.messages and len(self.shapes.messages[-1].shapes) == count:
                return self.shapes.messages[-1]
            rospy.sleep(0.05)
        self.fail("body_shapes never had %d shapes" % count)

    def box_points(self, stamp, rng):
        """Points surely in the held box, in base_link at stamp, and far ones."""
        hand = transform_matrix(self.scene.tf.lookup_transform("base_link", "hand", stamp, rospy.Duration(1.0)).transform)
        q = rng.uniform(CENTRE - HALF - PAD + MARGIN, CENTRE + HALF + PAD - MARGIN, (60, 3))
        return apply(hand, q), np.array([[3.0, 0.0, 0.0], [0.0, -4.0, 1.0]])

    def test_a_held_box_goes_with_the_hand_until_detached(self):
        rng = np.random.default_rng(5)
        base = self.wait_for_shapes(5)  # the URDF's 4 and ~extra_shapes' sphere under the base
        self.assertEqual(sorted((s.link, s.primitive.type) for s in base.shapes if s.pose.position.z < -0.4),
                         [("base_link", 2)])
        urdf_shapes = len(base.shapes)
        self.attach.publish(held_box())
        msg = self.wait_for_shapes(urdf_shapes + 1)
        self.assertIn("hand", [s.link for s in msg.shapes])
        for k in range(3):  # the arm swings between checks
            rospy.sleep(0.6)
            stamp = self.shapes.messages[-1].header.stamp
            inside, far = self.box_points(stamp, rng)
            self.scene.check_filters(self, inside, far, stamp, seed=k)

        self.attach.publish(BodyShapes())
        self.wait_for_shapes(urdf_shapes)
        rospy.sleep(0.3)
        stamp = self.shapes.messages[-1].header.stamp
        inside, far = self.box_points(stamp, rng)
        self.scene.check_filters(self, np.zeros((0, 3)), np.concatenate([inside, far]), stamp, seed=7)

        self.attach.publish(held_box(link="no_such_link"))
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < deadline and not any("no_such_link" in w for w in self.warnings):
            rospy.sleep(0.05)
        self.assertTrue(any("attached_shapes refused" in w and "no_such_link" in w for w in self.warnings),
                        "no warning naming the unknown link: %s" % self.warnings)
        rospy.sleep(0.5)
        self.assertEqual(len(self.shapes.messages[-1].shapes), urdf_shapes, "a refused set changed the body")


if __name__ == "__main__":
    rospy.init_node("attached_shapes_test")
    rostest.rosrun("aabb_body_filter", "attached_shapes", AttachedShapesTest)
