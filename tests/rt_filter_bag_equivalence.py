#!/usr/bin/python3
"""rostest node: a robot's bag (moving leg, lidar turning on a mast, clouds and scans) played with
`rosbag play --clock` slowly through aabb_publisher and body_filter, against filter_bag's output for
the same bag: the same messages, byte for byte (ranges for scans)."""
import os
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np
import rosbag
import rospy
import rostest
from sensor_msgs.msg import LaserScan, PointCloud2

from robot_bags import START, write_robot_bag

SECONDS = 4.0
RATE = 0.2  # playback speed: the live nodes never fall behind
SETTLED = START + 0.5  # the live nodes' first box may come later than the offline one: compare after it


class FilterBagEquivalenceTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.live = {"/points": {}, "/scan": {}}
        rospy.Subscriber("/live/points", PointCloud2, self.on_msg, callback_args="/points")
        rospy.Subscriber("/live/scan", LaserScan, self.on_msg, callback_args="/scan")

    def on_msg(self, msg, topic):
        with self.lock:
            self.live[topic][msg.header.stamp.to_nsec()] = msg

    def test_live_and_offline_agree(self):
        folder = tempfile.mkdtemp()
        bag, out = os.path.join(folder, "robot.bag"), os.path.join(folder, "filtered.bag")
        write_robot_bag(bag, seconds=SECONDS)
        # /clock every ms of bag time: no turn of aabb_publisher waits for a coarse clock
        subprocess.run(["rosbag", "play", "--clock", "--hz", "1000", "-r", str(RATE), "-q", "-d", "2", bag],
                       check=True, timeout=2 + SECONDS / RATE + 60)
        time.sleep(1.0)
        # no --urdf: the robot_description of the running master, as the live nodes read it
        subprocess.run(["rosrun", "aabb_body_filter", "filter_bag", bag, out, "--params", rospy.get_param("~params"),
                        "--quiet"], check=True, timeout=120)
        offline = {"/points": {}, "/scan": {}}
        with rosbag.Bag(out) as b:
            for topic, msg, _ in b.read_messages(topics=list(offline)):
                offline[topic][msg.header.stamp.to_nsec()] = msg
        for topic in offline:
            with self.lock:
                live = {t: m for t, m in self.live[topic].items() if t >= SETTLED * 1e9}
            off = {t: m for t, m in offline[topic].items() if t >= SETTLED * 1e9}
            self.assertGreater(len(off), 0.9 * (SECONDS - 0.5) * 10, "%s: filter_bag dropped messages" % topic)
            self.assertEqual(sorted(live), sorted(off), "%s: not the same messages out" % topic)
            changed = 0
            for t in off:
                if topic == "/points":
                    self.assertEqual(live[t].data, off[t].data, "%s at %d: other points kept" % (topic, t))
                    self.assertEqual((live[t].width, live[t].height), (off[t].width, off[t].height))
                    changed += live[t].width < 21
                else:
                    np.testing.assert_array_equal(np.array(live[t].ranges), np.array(off[t].ranges),
                                                  "%s at %d: other beams removed" % (topic, t))
                    changed += np.isnan(off[t].ranges).any()
            self.assertGreater(changed, 0, "%s: nothing was ever removed, the comparison proves nothing" % topic)


if __name__ == "__main__":
    rospy.init_node("filter_bag_equivalence_test")
    rostest.rosrun("aabb_body_filter", "filter_bag_equivalence", FilterBagEquivalenceTest)
