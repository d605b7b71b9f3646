#!/usr/bin/python3
"""rostest node: an AABB published on a real roscore arrives unchanged."""
import threading
import unittest

import rospy
import rostest

from aabb_body_filter.msg import AABB


class AabbTopicTest(unittest.TestCase):
    def test_aabb_crosses_the_master(self):
        got = []
        ready = threading.Event()

        def on_aabb(msg):
            got.append(msg)
            ready.set()

        rospy.Subscriber("aabb", AABB, on_aabb)
        pub = rospy.Publisher("aabb", AABB, queue_size=1, latch=True)
        msg = AABB()
        msg.header.frame_id = "base_link"
        msg.header.stamp = rospy.Time(12, 34)
        msg.aabb_min.x, msg.aabb_size.z = -0.3, 0.9
        pub.publish(msg)
        self.assertTrue(ready.wait(10.0), "no AABB received through the master")
        self.assertEqual(got[0].header.frame_id, "base_link")
        self.assertEqual(got[0].header.stamp, rospy.Time(12, 34))
        self.assertEqual((got[0].aabb_min.x, got[0].aabb_size.z), (-0.3, 0.9))


if __name__ == "__main__":
    rospy.init_node("aabb_topic_test")
    rostest.rosrun("aabb_body_filter", "aabb_topic", AabbTopicTest)
