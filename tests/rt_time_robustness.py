#!/usr/bin/python3
"""rostest node, in simulated time that it drives itself: absolute per-point times, a box stamped an
hour ahead and jumps back of ROS time (a looped bag, a restarted simulator), for the rospy node, the
nodelet and aabb_publisher (also given a transform from before a jump that arrives after it).
Wall-clock waits only: rospy.sleep raises when time jumps back."""
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from aabb_body_filter.msg import AABB
from filter_test_helpers import (aabb, broadcast_lidar_pose, cloud_message, Diagnostics, FilterUnderTest, make_cloud,
                                 Topic)
from transforms_for_tests import transform_stamped

B1 = ([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0])
B2 = ([2.0, -1.0, -1.0], [4.0, 1.0, 1.0])
POINTS = [[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [10.0, 0.0, 0.0]]  # inside B1, inside B2, outside both
OFFSETS = [0.0, 0.02, 0.04]  # s after the stamp, written as absolute times (Hesai `timestamp`)


class SimClock:
    """Publishes /clock at 100 Hz of wall time, at real speed, from `start` seconds; jump() sets it back."""

    def __init__(self, start):
        self.now = start
        self.lock = threading.Lock()
        self.pub = rospy.Publisher("/clock", Clock, queue_size=10)
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        while not rospy.is_shutdown():
            with self.lock:
                self.now += 0.01
                t = rospy.Time.from_sec(self.now)
            try:
                self.pub.publish(Clock(clock=t))
            except rospy.ROSException:  # closed at shutdown
                return
            time.sleep(0.01)

    def jump_back(self, seconds):
        with self.lock:
            self.now -= seconds


class Robot:
    """Boxes for both filters and joint states for aabb_publisher at 20 Hz, stamped with ROS time."""

    def __init__(self, filters):
        self.box = None
        self.box_pubs = [f.boxes for f in filters]
        self.joints = rospy.Publisher("/publisher/joint_states", JointState, queue_size=10)
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        k = 0
        while not rospy.is_shutdown():
            now, box = rospy.Time.now(), self.box  # box read once: the test sets it meanwhile
            if box is not None and not now.is_zero():
                for pub in self.box_pubs:
                    pub.publish(aabb(*box, now))
            js = JointState(name=["hip"], position=[0.3 * np.sin(0.1 * k)])
            js.header.stamp = now
            self.joints.publish(js)
            k += 1
            time.sleep(0.05)


def leg_transform(stamp):
    return transform_stamped("base_link", "leg", stamp, (0.2, 0.0, 0.0))


class TimeRobustnessTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.clock = SimClock(1000.0)
        time.sleep(0.5)
        cls.tf = broadcast_lidar_pose()
        cls.filters = {"rospy node": FilterUnderTest("/py"), "nodelet": FilterUnderTest("/cpp")}
        cls.robot = Robot(cls.filters.values())
        cls.published_boxes = Topic("/publisher/aabb", AABB)
        cls.publisher_diagnostics = Diagnostics("/publisher/aabb_publisher", "aabb_publisher")
        cls.late_tf = rospy.Publisher("/tf", TFMessage, queue_size=10)

    def filter_all(self, kept, why, frame="lidar_link"):
        """Sends one cloud to each filter, stamped just before now; asserts which points come out. In
        the frame `leg` (swinging 0.3 rad at most) the points fall in the same boxes."""
        for name, f in self.filters.items():
            stamp = rospy.Time.now() - rospy.Duration(0.05)
            cloud = make_cloud("hesai", POINTS)
            cloud.set_field("timestamp", stamp.to_sec() + np.array(OFFSETS))
            f.clouds.publish(cloud_message(cloud, frame, stamp))
            out = f.out.wait_for(stamp, timeout=2.0)
            self.assertIsNotNone(out, "%s: %s: no cloud out" % (name, why))
            self.assertEqual(out.data, cloud.points()[kept].tobytes(), "%s: %s: wrong points kept" % (name, why))

    def test_absolute_times_future_boxes_and_jumps_back(self):
        self.robot.box = B1
        time.sleep(1.0)
        self.filter_all([1, 2], "absolute per-point times")

        for f in self.filters.values():
            f.boxes.publish(aabb(*B1, rospy.Time.now() + rospy.Duration(3600.0)))
        time.sleep(0.5)
        self.filter_all([1, 2], "after a box stamped an hour ahead")
        for name, f in self.filters.items():
            self.assertGreaterEqual(f.diagnostics.wait_until("dropped: future_aabb", lambda v: v >= 1), 1, name)

        boxes_before = len(self.published_boxes.messages)
        self.assertGreater(boxes_before, 10, "aabb_publisher published too few boxes before the jumps")
        seen = {name: f.diagnostics.count for name, f in self.filters.items()}
        seen_publisher = self.publisher_diagnostics.count

        # A long jump (a looped bag) and a short one (a restarted simulator), each with the other box:
        # a box from before a jump must not be used after it.
        for back, box, kept in [(30.0, B2, [0, 2]), (1.0, B1, [1, 2])]:
            self.robot.box = None
            time.sleep(0.2)
            self.clock.jump_back(back)
            jumped_to = rospy.Time.from_sec(self.clock.now)
            self.robot.box = box
            time.sleep(0.2)
            # a leg transform sent before the jump that arrives after it
            self.late_tf.publish(TFMessage([leg_transform(jumped_to + rospy.Duration(back - 0.1))]))
            fresh = rospy.Time.now() + rospy.Duration(0.1)  # robot states after the late transform came
            time.sleep(0.3)
            self.filter_all(kept, "0.5 s after a jump back of %.0f s" % back)
            # the late leg transform is not kept as the leg's newest pose (tf2 would refuse the new ones)
            self.filter_all(kept, "in the leg's frame after a jump back of %.0f s" % back, frame="leg")
            # aabb_publisher goes on, with boxes of the robot states after the jump and the late transform
            def fresh_box():
                return any(fresh <= m.header.stamp < fresh + rospy.Duration(2.0)
                           for m in self.published_boxes.messages[boxes_before:])
            end = time.monotonic() + 2.0
            while time.monotonic() < end and not fresh_box():
                time.sleep(0.05)
            self.assertTrue(fresh_box(), "aabb_publisher stopped after a jump back of %.0f s" % back)
            boxes_before = len(self.published_boxes.messages)

        # Diagnostics go on through the jumps and count them.
        for name, f in self.filters.items():
            self.assertGreater(f.diagnostics.wait_for_more(seen[name] + 2), seen[name] + 2, name + " diagnostics")
            self.assertGreaterEqual(f.diagnostics.wait_until("ROS time jumps back", lambda v: v >= 2), 2, name)
        self.assertGreater(self.publisher_diagnostics.wait_for_more(seen_publisher + 2), seen_publisher + 2)
        self.assertGreaterEqual(
            self.publisher_diagnostics.wait_until("ROS time jumps back", lambda v: v >= 2), 2, "aabb_publisher")
        self.assertGreaterEqual(self.publisher_diagnostics.wait_until(
            "transforms stamped beyond ~max_clock_skew", lambda v: v >= 1), 1, "the late leg transform of 30 s ahead")
        # right after a jump tf is empty and boxes are missing (WARN): it is forgotten after the window
        end = time.monotonic() + 8.0
        while self.publisher_diagnostics.level != 0 and time.monotonic() < end:
            time.sleep(0.2)
        self.assertEqual(self.publisher_diagnostics.level, 0, self.publisher_diagnostics.summary)


if __name__ == "__main__":
    rospy.init_node("time_robustness_test")
    rostest.rosrun("aabb_body_filter", "time_robustness", TimeRobustnessTest)
