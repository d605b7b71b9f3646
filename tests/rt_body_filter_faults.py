#!/usr/bin/python3
"""rostest node: each fault makes body_filter (the rospy node and the nodelet) drop the cloud, log and
count it, and go on filtering; every cloud in is accounted for."""
import unittest

import numpy as np
import rospy
import rostest

from filter_test_helpers import (
    aabb, broadcast_lidar_pose, cloud_message, FilterUnderTest, make_cloud)

BOX = ([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0])
POINTS = [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [0.5, 0.5, 0.5]]  # the second one is outside
DROPPING = {"rospy node": "/dropping", "nodelet": "/nodelet_dropping"}
BOX_REASONS = ("dropped: invalid_aabb", "dropped: future_aabb")


def random_cloud(rng, stamp):
    """A PointCloud2 as a broken driver or a bit flip might send it: any fields, sizes and bytes."""
    msg = cloud_message(make_cloud("velodyne", POINTS), "lidar_link", stamp)
    names = ["x", "y", "z", "intensity", "time", "ring"]
    msg.fields = msg.fields[:3] + [msg.fields[k] for k in rng.permutation(len(msg.fields))[:rng.integers(0, 4)]]
    for f in msg.fields:
        if rng.random() < 0.2:
            f.name, f.offset = names[rng.integers(len(names))], int(rng.integers(0, 30))
            f.datatype, f.count = int(rng.integers(0, 10)), int(rng.integers(0, 3))
    msg.width, msg.height = int(rng.integers(0, 20)), int(rng.choice([0, 1, 2, 3, 10 ** 6, 4_000_000_000]))
    msg.point_step = int(rng.integers(0, 40))
    msg.row_step = int(max(0, msg.width * msg.point_step + rng.integers(-2, 4)))
    size = msg.row_step * min(msg.height, 3) + int(rng.choice([0, 0, -1, 5]))
    msg.data = rng.integers(0, 256, max(size, 0), dtype=np.uint8).tobytes()
    msg.is_bigendian = bool(rng.random() < 0.1)
    return msg


class FaultTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = broadcast_lidar_pose()
        cls.cloud = make_cloud("velodyne", POINTS)

    def connect(self, ns):
        """Talk to the body_filter in namespace ns."""
        self.ns = ns
        node = FilterUnderTest(ns)
        self.out, self.clouds, self.boxes, self.diagnostics = node.out, node.clouds, node.boxes, node.diagnostics

    def send(self, stamp, frame="lidar_link", cloud=None, mangle=None):
        msg = cloud_message(cloud or self.cloud, frame, stamp)
        if mangle:
            mangle(msg)
        self.clouds.publish(msg)
        return self.out.wait_for(stamp, timeout=1.5)

    def assert_counted(self, key, at_least=1):
        self.assertGreaterEqual(self.diagnostics.wait_until(key, lambda v: v >= at_least), at_least,
                                "%s: %s" % (self.ns, key))

    def assert_filters_good_cloud(self, stamp):
        out = self.send(stamp)
        self.assertIsNotNone(out, "%s: a good cloud after a fault was not filtered" % self.ns)
        self.assertEqual(out.data, self.cloud.points()[[1]].tobytes())

    def test_every_fault_drops_counts_and_recovers(self):
        for ns in DROPPING.values():
            self.connect(ns)
            self.check_every_fault()

    def check_every_fault(self):
        now = rospy.Time.now() - rospy.Duration(10.0)  # every box in the past: none beyond ~max_clock_skew
        self.assertIsNone(self.send(now), "cloud published before any AABB")
        self.assert_counted("dropped: no_aabb")
        end = rospy.Time.now() + rospy.Duration(3.0)
        while self.diagnostics.level != 2 and rospy.Time.now() < end:
            rospy.sleep(0.1)
        self.assertEqual(self.diagnostics.level, 2, "%s: every cloud dropped, yet: %s" % (self.ns, self.diagnostics.summary))

        self.boxes.publish(aabb(*BOX, now))
        rospy.sleep(0.3)
        self.assert_filters_good_cloud(now + rospy.Duration(0.01))

        stale = now + rospy.Duration(3.0)  # the newest box is 3 s older than this sweep
        self.assertIsNone(self.send(stale), "cloud filtered with a stale AABB")
        self.assert_counted("dropped: stale_aabb")

        t = now + rospy.Duration(4.0)
        self.boxes.publish(aabb(*BOX, t))
        bad = aabb(*BOX, t + rospy.Duration(0.02))
        bad.aabb_size.x = float("nan")
        self.boxes.publish(bad)
        negative = aabb(*BOX, t + rospy.Duration(0.03))
        negative.aabb_size.y = -1.0
        self.boxes.publish(negative)
        empty_frame = aabb(*BOX, t + rospy.Duration(0.04), frame="")
        self.boxes.publish(empty_frame)
        overflowing = aabb(*BOX, t + rospy.Duration(0.045))  # its max corner is not a number
        overflowing.aabb_min.x, overflowing.aabb_size.x = 1e308, 1.7e308
        self.boxes.publish(overflowing)
        self.assert_counted("dropped: invalid_aabb", 4)
        self.assert_filters_good_cloud(t + rospy.Duration(0.05))

        self.assertIsNone(self.send(t + rospy.Duration(0.06), frame="nowhere"), "cloud without transform published")
        self.assert_counted("dropped: tf")
        self.assert_filters_good_cloud(t + rospy.Duration(0.07))

        def truncate(msg):
            msg.data = msg.data[:-1]
        self.assertIsNone(self.send(t + rospy.Duration(0.08), mangle=truncate), "malformed cloud published")
        self.assert_counted("dropped: malformed_cloud")

        def no_z(msg):
            msg.fields = [f for f in msg.fields if f.name != "z"]
        self.assertIsNone(self.send(t + rospy.Duration(0.09), mangle=no_z), "cloud without z published")
        self.assert_counted("dropped: malformed_cloud", 2)
        self.assert_filters_good_cloud(t + rospy.Duration(0.10))

        def rows_of_nothing(msg):  # claims 4e9 rows of 0 bytes: rejected at once, not looped over
            msg.width, msg.height, msg.row_step, msg.data = 0, 4_000_000_000, 0, b""
        self.assertIsNone(self.send(t + rospy.Duration(0.11), mangle=rows_of_nothing), "empty rows published")
        self.assert_counted("dropped: malformed_cloud", 3)
        self.assert_filters_good_cloud(t + rospy.Duration(0.12))
        self.assertEqual(self.diagnostics.wait_until("messages passed unfiltered", lambda v: True), 0)

    def test_queue_drops_old_clouds_in_a_burst_and_counts_them(self):
        for ns in DROPPING.values():
            self.connect(ns)
            self.check_burst()

    def check_burst(self):
        rospy.sleep(1.5)  # a diagnostics period: the counts before the burst
        in_before = int(self.diagnostics.values["messages in"])
        big = make_cloud("ouster", np.random.default_rng(0).uniform(-5, 5, (2048 * 64, 3)), height=64)
        start = rospy.Time.now() - rospy.Duration(3.0)  # away from the other test's boxes
        self.boxes.publish(aabb(*BOX, start))
        rospy.sleep(0.3)
        stamps = [start + rospy.Duration(0.001 * i) for i in range(40)]
        for stamp in stamps:  # as fast as rospy can serialize 6 MB clouds
            self.clouds.publish(cloud_message(big, "lidar_link", stamp))
        sent_all = rospy.Time.now()
        last = self.out.wait_for(stamps[-1], timeout=5.0)
        self.assertIsNotNone(last, "the newest cloud of the burst was not filtered")
        got = [m for m in self.out.messages if m.header.stamp in set(stamps)]
        self.assertLess(len(got), len(stamps), "every cloud of the burst was queued and filtered")
        lag = (rospy.Time.now() - sent_all).to_sec()
        self.assertLess(lag, 3.0, "the filter worked through a backlog for %.1f s" % lag)
        # Every cloud in is out or counted: the ones the subscriber queue dropped as `queue`.
        rospy.sleep(2.5)  # two diagnostics periods
        d = self.diagnostics.values
        drops = sum(int(v) for k, v in d.items() if k.startswith("dropped: ") and k not in BOX_REASONS)
        self.assertEqual(int(d["messages in"]) - in_before, len(stamps), "%s: %s" % (self.ns, d))
        self.assertEqual(int(d["messages in"]), int(d["messages out"]) + drops, "%s: %s" % (self.ns, d))

    def test_random_messages_never_stop_a_filter(self):
        rng = np.random.default_rng(7)
        for ns in DROPPING.values():
            self.connect(ns)
            start = rospy.Time.now() - rospy.Duration(2.0)
            self.boxes.publish(aabb(*BOX, start))
            rospy.sleep(0.3)
            for k in range(150):
                self.clouds.publish(random_cloud(rng, start + rospy.Duration(0.001 * k)))
                rospy.sleep(0.005)
            self.assert_filters_good_cloud(start + rospy.Duration(0.5))
            rospy.sleep(2.5)
            d = self.diagnostics.values
            drops = sum(int(v) for k, v in d.items() if k.startswith("dropped: ") and k not in BOX_REASONS)
            self.assertEqual(int(d["messages in"]), int(d["messages out"]) + drops, "%s: %s" % (self.ns, d))

    def test_missing_aabb_passes_the_cloud_when_asked_and_says_so(self):
        self.connect("/passing")
        now = rospy.Time.now()
        out = self.send(now)
        self.assertIsNotNone(out, "on_missing_aabb: pass did not pass the cloud")
        self.assertEqual(out.data, self.cloud.buffer.tobytes())
        self.assert_counted("messages passed unfiltered")
        self.boxes.publish(aabb(*BOX, now))
        rospy.sleep(0.3)
        self.assert_filters_good_cloud(now + rospy.Duration(0.01))


if __name__ == "__main__":
    rospy.init_node("body_filter_fault_test")
    rostest.rosrun("aabb_body_filter", "body_filter_faults", FaultTest)
