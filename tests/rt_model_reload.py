#!/usr/bin/python3
"""rostest node: aabb_publisher's model read again at runtime. A point in tool A's cube and one in
tool B's (tests/urdf/tool_a.urdf, tool_b.urdf) go through both filters: after ~reload_model with B's
URDF, B's point is removed within 1 s and A's kept again; a broken URDF is refused (success false)
and B stays; A's URDF set as the parameter alone comes back by the watch. The truth is the URDFs'
cubes, written here."""
import sys
import threading
import unittest

import rospy
import rostest
import sensor_msgs.point_cloud2 as pc2
from sensor_msgs.msg import PointCloud2
from std_srvs.srv import Trigger
from std_msgs.msg import Header

POINTS = {"a": (0.5, 0.0, 0.0), "b": (0.0, 0.5, 0.0), "far": (3.0, 3.0, 0.5)}  # a, b: the tools' centres
OUTPUTS = ("py/cloud_out", "nodelet/cloud_out")


class Outputs:
    """Which of POINTS each filter's output held, per cloud stamp."""

    def __init__(self):
        self.kept = {topic: {} for topic in OUTPUTS}
        self.cond = threading.Condition()
        for topic in OUTPUTS:
            rospy.Subscriber(topic, PointCloud2, self._on, topic)

    def _on(self, msg, topic):
        xyz = [tuple(round(v, 3) for v in p) for p in pc2.read_points(msg, ("x", "y", "z"), skip_nans=True)]
        names = {name for name, p in POINTS.items() if p in xyz}
        with self.cond:
            self.kept[topic][msg.header.stamp.to_sec()] = names
            self.cond.notify_all()

    def wait_for(self, names, after, timeout):
        """The first stamp after `after` from which every filter's outputs kept exactly `names`, or None."""
        def settled():
            stamps = []
            for kept in self.kept.values():
                later = sorted(t for t in kept if t > after)
                wrong = [t for t in later if kept[t] != names]
                good = [t for t in later if not wrong or t > wrong[-1]]
                if not good:
                    return None
                stamps.append(good[0])
            return max(stamps)
        with self.cond:
            self.cond.wait_for(lambda: settled() is not None, timeout)
            return settled()

    def since(self, after):
        with self.cond:
            return {topic: {t: names for t, names in kept.items() if t > after} for topic, kept in self.kept.items()}


class ModelReloadTest(unittest.TestCase):
    def setUp(self):
        self.tool_a, self.tool_b = (open(path).read() for path in sys.argv[1:3])
        self.outputs = Outputs()
        self.pub = rospy.Publisher("cloud", PointCloud2, queue_size=10)
        self.running = True
        threading.Thread(target=self._publish, daemon=True).start()
        rospy.wait_for_service("aabb_publisher/reload_model", 30.0)
        self.reload = rospy.ServiceProxy("aabb_publisher/reload_model", Trigger)

    def tearDown(self):
        self.running = False

    def _publish(self):
        rate = rospy.Rate(20)
        while self.running and not rospy.is_shutdown():
            header = Header(frame_id="base_link", stamp=rospy.Time.now())
            self.pub.publish(pc2.create_cloud_xyz32(header, list(POINTS.values())))
            rate.sleep()

    def test_a_tool_change_without_a_restart(self):
        start = rospy.Time.now().to_sec()
        self.assertIsNotNone(self.outputs.wait_for({"b", "far"}, start, 30.0), "tool A's point is not removed")

        rospy.set_param("robot_description", self.tool_b)
        called = rospy.Time.now().to_sec()
        answer = self.reload()
        self.assertTrue(answer.success, answer.message)
        settled = self.outputs.wait_for({"a", "far"}, called, 5.0)
        self.assertIsNotNone(settled, "tool B's point is not removed, or A's not kept, after ~reload_model")
        self.assertLess(settled - called, 1.0, "the new tool took %.2f s" % (settled - called))

        rospy.set_param("robot_description", "<robot name='broken'><link name='base_link'>")
        refused_at = rospy.Time.now().to_sec()
        answer = self.reload()
        self.assertFalse(answer.success, "a broken URDF was taken")
        self.assertIn("robot_description", answer.message)
        rospy.sleep(1.5)  # the watch sees the broken text too: it must refuse it as well
        for topic, kept in self.outputs.since(refused_at).items():
            self.assertTrue(kept, "%s published nothing after the refused URDF" % topic)
            self.assertTrue(all(names == {"a", "far"} for names in kept.values()),
                            "%s changed its body for a refused URDF: %s" % (topic, kept))

        rospy.set_param("robot_description", self.tool_a)  # no call: the watch reads it within about 1 s
        changed = rospy.Time.now().to_sec()
        self.assertIsNotNone(self.outputs.wait_for({"b", "far"}, changed, 5.0),
                             "the watch did not reload the changed robot_description")


if __name__ == "__main__":
    rospy.init_node("model_reload_test")
    rostest.rosrun("aabb_body_filter", "model_reload", ModelReloadTest, sys.argv)
