#!/usr/bin/python3
"""rostest node: what dynamic_reconfigure changes in both filters and in aabb_publisher takes effect
from the next message on, and a value the core rejects changes nothing."""
import unittest

import dynamic_reconfigure.client
import numpy as np
import rospy
import rostest
from sensor_msgs.msg import JointState

from aabb_body_filter.msg import AABB
from filter_test_helpers import FilterUnderTest, Topic, aabb, broadcast_lidar_pose, cloud_message, make_cloud

POINTS = [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]]
INSIDE, OUTSIDE = 0, 1  # the points of the cloud, in the box and far from it
FILTERS = {"nodelet": "/nodelet/body_filter", "rospy node": "/py/body_filter"}


def reconfigure(node, **values):
    return dynamic_reconfigure.client.Client(node, timeout=10.0).update_configuration(values)


class ReconfigureTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = broadcast_lidar_pose()
        cls.filters = {name: FilterUnderTest(node.rsplit("/", 1)[0]) for name, node in FILTERS.items()}
        cls.cloud = make_cloud("velodyne", POINTS)

    def filtered(self, name, box_stamp, cloud_stamp):
        """The indices of the points `name` publishes for a cloud at cloud_stamp with a box at box_stamp
        (byte for byte); None: it published nothing."""
        f = self.filters[name]
        if box_stamp is not None:
            f.boxes.publish(aabb((-1, -1, -1), (1, 1, 1), box_stamp))
            rospy.sleep(0.2)
        f.clouds.publish(cloud_message(self.cloud, "lidar_link", cloud_stamp))
        got = f.out.wait_for(cloud_stamp, timeout=2.0)
        if got is None:
            return None
        rows = self.cloud.points()
        out = np.frombuffer(got.data, np.uint8).reshape(-1, rows.shape[1])
        self.assertEqual(len(out), len({r.tobytes() for r in out}))
        return [i for i, row in enumerate(rows) if (out == row).all(axis=1).any()]

    def test_filters(self):
        for name, node in FILTERS.items():
            with self.subTest(filter=name):
                now = rospy.Time.now()
                self.assertEqual(self.filtered(name, now, now), [OUTSIDE])

                self.assertTrue(reconfigure(node, invert=True)["invert"])
                now = rospy.Time.now()
                self.assertEqual(self.filtered(name, now, now), [INSIDE], "invert did not take effect")

                answer = reconfigure(node, on_missing_aabb="sometimes")
                self.assertEqual(answer["on_missing_aabb"], "drop", "a value the core rejects was taken")
                self.assertTrue(answer["invert"])

                box = rospy.Time.now() - rospy.Duration(3.0)  # far from the boxes above
                self.assertEqual(self.filtered(name, box, box + rospy.Duration(0.5)), [INSIDE])
                self.assertAlmostEqual(reconfigure(node, max_aabb_age=0.2)["max_aabb_age"], 0.2)
                self.assertIsNone(self.filtered(name, None, box + rospy.Duration(0.6)),
                                  "a box 0.6 s from the sweep was used with max_aabb_age 0.2")
                self.assertEqual(reconfigure(node, on_missing_aabb="pass")["on_missing_aabb"], "pass")
                self.assertEqual(self.filtered(name, None, box + rospy.Duration(0.7)), [INSIDE, OUTSIDE],
                                 "on_missing_aabb pass did not pass the cloud")

    def test_aabb_publisher(self):
        boxes = Topic("/robot_aabb", AABB)
        joints = rospy.Publisher("/joint_states", JointState, queue_size=10)

        def box_after_change():
            """(min, max) of a box computed after now."""
            start = rospy.Time.now()
            end = start + rospy.Duration(10.0)
            while rospy.Time.now() < end:
                joints.publish(JointState(header=rospy.Header(stamp=rospy.Time.now()), name=["hip"], position=[0.0]))
                rospy.sleep(0.05)
                later = [m for m in boxes.messages if m.header.stamp > start + rospy.Duration(0.2)]
                if later:
                    m = later[-1]
                    lo = np.array([m.aabb_min.x, m.aabb_min.y, m.aabb_min.z])
                    return lo, lo + [m.aabb_size.x, m.aabb_size.y, m.aabb_size.z]
            self.fail("aabb_publisher published no box")

        lo, hi = box_after_change()
        # head ball (r 0.05 at z 0.1) and its padding 0.1; the body 0.4 x 0.2; tolerance / 2 = 0.025
        np.testing.assert_allclose([lo[1], hi[1], hi[2]], [-0.175, 0.175, 0.275], atol=1e-6)
        answer = reconfigure("/aabb_publisher", tolerance_x=0.5, padding_scale=0.0)
        self.assertEqual((answer["tolerance_x"], answer["padding_scale"]), (0.5, 0.0))
        lo2, hi2 = box_after_change()
        np.testing.assert_allclose([lo2[1], hi2[1], hi2[2]], [-0.125, 0.125, 0.175], atol=1e-6)
        np.testing.assert_allclose([lo2[0], hi2[0]], [lo[0] - 0.225, hi[0] + 0.225], atol=1e-6)


if __name__ == "__main__":
    rospy.init_node("reconfigure_test")
    rostest.rosrun("aabb_body_filter", "reconfigure", ReconfigureTest)
