#!/usr/bin/python3
"""rostest node: a recorded bag (tf of a moving leg, a cloud at 10 Hz) played with `rosbag play
--clock --loop` through aabb_publisher and both filters. Every cloud of every loop after its first
second comes out, with the robot removed; ROS time jumps back at each loop."""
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
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import PointCloud2
from tf2_msgs.msg import TFMessage

from filter_test_helpers import cloud_message, make_cloud
from transforms_for_tests import transform_stamped

START, SECONDS, CLOUD_PERIOD = 1000.0, 8.0, 0.1  # longer than ~aabb_history
LOOPS = 3
POINTS = [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [0.1, 0.05, 0.0]]  # in the body, far away, in the body
OUTPUTS = {"rospy node": "/py/points_filtered", "nodelet": "/cpp/points_filtered"}


def transform(parent, child, stamp, xyz=(0, 0, 0), pitch=0.0):
    return transform_stamped(parent, child, stamp, xyz, pitch=pitch)


def write_bag(path, cloud):
    """What a robot records: static tf once, the hip's tf at 50 Hz, the lidar at 10 Hz."""
    with rosbag.Bag(path, "w") as bag:
        t0 = rospy.Time.from_sec(START)
        bag.write("/tf_static", TFMessage([transform("base_link", "head", t0, (0, 0, 0.1)),
                                           transform("leg", "foot", t0, (0, 0, -0.3)),
                                           transform("base_link", "lidar_link", t0)]), t0)
        for k in range(int(SECONDS * 50)):
            t = rospy.Time.from_sec(START + 0.02 * k)
            bag.write("/tf", TFMessage([transform("base_link", "leg", t, (0.2, 0, 0), 0.5 * np.sin(k / 25.0))]), t)
        for k in range(int(SECONDS / CLOUD_PERIOD)):
            t = rospy.Time.from_sec(START + CLOUD_PERIOD * k)
            bag.write("/points", cloud_message(cloud, "lidar_link", t), t)


class BagLoopTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.loop, self.last_clock = 0, None
        self.out = {name: [] for name in OUTPUTS}  # (loop, stamp in s)
        rospy.Subscriber("/clock", Clock, self.on_clock)
        for name, topic in OUTPUTS.items():
            rospy.Subscriber(topic, PointCloud2, self.on_cloud, callback_args=name)

    def on_clock(self, msg):
        with self.lock:
            t = msg.clock.to_sec()
            if self.last_clock is not None and t < self.last_clock - 1.0:
                self.loop += 1
            self.last_clock = t

    def on_cloud(self, msg, name):
        with self.lock:
            loop = self.loop
            # a cloud of a loop's end that comes out just after the next loop began
            if self.last_clock is not None and msg.header.stamp.to_sec() > self.last_clock + 1.0:
                loop -= 1
            self.out[name].append((loop, round(msg.header.stamp.to_sec() - START, 3), msg.data))

    def test_every_cloud_of_every_loop_after_its_first_second(self):
        cloud = make_cloud("velodyne", POINTS)
        path = os.path.join(tempfile.mkdtemp(), "robot.bag")
        write_bag(path, cloud)
        play = subprocess.Popen(["rosbag", "play", "--clock", "--loop", "-q", "-d", "2", path])
        try:
            end = time.monotonic() + 2 + LOOPS * SECONDS + 30
            while self.loop < LOOPS and time.monotonic() < end:
                time.sleep(0.1)
            time.sleep(0.5)
        finally:
            play.terminate()
            play.wait(10)
        self.assertGreaterEqual(self.loop, LOOPS, "the bag did not loop")
        expected = {round(CLOUD_PERIOD * k, 3) for k in range(int(SECONDS / CLOUD_PERIOD)) if CLOUD_PERIOD * k >= 1.0}
        kept = cloud.points()[[1]].tobytes()
        for name, out in self.out.items():
            for loop in range(LOOPS):
                got = {stamp for l, stamp, _ in out if l == loop}
                self.assertEqual(sorted(expected - got), [], "%s, loop %d: clouds missing" % (name, loop))
            self.assertTrue(all(data == kept for _, _, data in out), "%s: a cloud kept a robot point" % name)


if __name__ == "__main__":
    rospy.init_node("bag_loop_test")
    rostest.rosrun("aabb_body_filter", "bag_loop", BagLoopTest)
