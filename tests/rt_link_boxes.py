#!/usr/bin/python3
"""rostest node: aabb_publisher's per-link boxes of a tilted arm that moves, and both filters with them:
points inside any link box are removed, points between the links (inside the whole-robot AABB) are
kept, and the nodelet publishes byte for byte what the rospy node does."""
import unittest

import numpy as np
import rospy
import rostest

from aabb_body_filter.msg import AABB, AABBArray
from aabb_body_filter.ros_conversions import transform_matrix
from aabb_body_filter.transforms import apply, homogeneous
from arm_scene import ArmScene
from filter_test_helpers import Topic
from transforms_for_tests import quaternion_matrices

TOLERANCE = 0.05  # aabb_publisher's default, in total per axis
MARGIN = 0.005  # m: test points keep this far from every box face
# Each link's box in its own frame (URDF shapes + tolerance / 2 on every side).
EXPECTED = {
    "base_link": ([-0.15, -0.15, -0.05], [0.15, 0.15, 0.05]),
    "upper_arm": ([-0.04, -0.04, 0.0], [0.04, 0.04, 0.5]),
}


def poses_of(msg):
    names = [b.link for b in msg.boxes]
    mins = np.array([(b.aabb_min.x, b.aabb_min.y, b.aabb_min.z) for b in msg.boxes])
    sizes = np.array([(b.aabb_size.x, b.aabb_size.y, b.aabb_size.z) for b in msg.boxes])
    positions = np.array([(b.pose.position.x, b.pose.position.y, b.pose.position.z) for b in msg.boxes])
    quaternions = np.array([(b.pose.orientation.x, b.pose.orientation.y, b.pose.orientation.z, b.pose.orientation.w)
                            for b in msg.boxes])
    m = np.array([homogeneous(r, t) for r, t in zip(quaternion_matrices(quaternions), positions)])
    return names, mins, mins + sizes, m


def inside_any(points, mins, maxs, poses, grow):
    hit = np.zeros(len(points), bool)
    for lo, hi, m in zip(mins, maxs, poses):
        q = apply(np.linalg.inv(m), points)
        hit |= np.all((q >= lo - grow) & (q <= hi + grow), axis=1)
    return hit


class LinkBoxesTest(unittest.TestCase):
    def setUp(self):
        self.scene = ArmScene()
        self.tf = self.scene.tf
        self.arrays = Topic("/aabb_links", AABBArray)
        self.robot_boxes = Topic("/aabb", AABB)

    def tearDown(self):
        self.scene.stop()

    def test_points_between_links_are_kept_for_a_moving_arm(self):
        rng = np.random.default_rng(7)
        checked = 0
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while checked < 4 and rospy.Time.now() < deadline:
            rospy.sleep(0.7)
            msg = self.arrays.messages[-1]
            stamp = msg.header.stamp
            union = self.robot_boxes.wait_for(stamp, timeout=2.0)
            self.assertIsNotNone(union, "no whole-robot AABB with the per-link boxes' stamp")
            names, mins, maxs, poses = poses_of(msg)
            self.assertEqual(sorted(names), ["base_link", "forearm", "upper_arm"])
            self.assertEqual(msg.header.frame_id, "base_link")
            for name, lo, hi, m in zip(names, mins, maxs, poses):
                # poses are tf's at the stamp; boxes are the link's shapes in its own frame
                t = self.tf.lookup_transform("base_link", name, stamp, rospy.Duration(1.0))
                np.testing.assert_allclose(transform_matrix(t.transform), m, atol=1e-6)
                if name in EXPECTED:
                    np.testing.assert_allclose([lo, hi], np.array(EXPECTED[name]) + [[-TOLERANCE / 2], [TOLERANCE / 2]],
                                               atol=1e-6)

            inside = np.concatenate([apply(m, rng.uniform(lo + MARGIN, hi - MARGIN, (40, 3)))
                                     for lo, hi, m in zip(mins, maxs, poses)])
            u_lo = np.array([union.aabb_min.x, union.aabb_min.y, union.aabb_min.z])
            u_hi = u_lo + [union.aabb_size.x, union.aabb_size.y, union.aabb_size.z]
            candidates = rng.uniform(u_lo + MARGIN, u_hi - MARGIN, (3000, 3))
            between = candidates[~inside_any(candidates, mins, maxs, poses, MARGIN)]
            self.assertGreater(len(between), 500, "the whole-robot box is no looser than the link boxes")
            far = np.array([[3.0, 0.0, 0.0], [0.0, -4.0, 1.0]])
            self.scene.check_filters(self, inside, np.concatenate([between, far]), stamp, seed=checked)
            checked += 1
        self.assertEqual(checked, 4)


if __name__ == "__main__":
    rospy.init_node("link_boxes_test")
    rostest.rosrun("aabb_body_filter", "link_boxes", LinkBoxesTest)
