#!/usr/bin/python3
"""rostest node: the nodelet and the rospy node, with either crop engine, publish byte-for-byte the same
clouds for the same inputs (tilted lidar, organized and not, moving boxes) and drop and count the same
faults."""
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import LaserScan

from aabb_body_filter.transforms import apply
from filter_test_helpers import aabb, broadcast_lidar_pose, cloud_message, FilterUnderTest, make_cloud
from rt_body_filter import BOX, OFFSET, PITCH, base_from_lidar, designed_points

# the rospy node, two nodelets in one manager, the second with ~crop_engine pcl, and the rospy node with it
FILTERS = ("/py", "/cpp", "/cpp2", "/py_pcl")
REASONS = ("no_aabb", "stale_aabb", "invalid_aabb", "tf", "malformed_cloud", "malformed_scan")


class EquivalenceTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = broadcast_lidar_pose(OFFSET, PITCH)
        nodes = {ns: FilterUnderTest(ns) for ns in FILTERS}
        cls.out = {ns: n.out for ns, n in nodes.items()}
        cls.removed = {ns: n.removed for ns, n in nodes.items()}
        cls.diagnostics = {ns: n.diagnostics for ns, n in nodes.items()}
        cls.clouds = {ns: n.clouds for ns, n in nodes.items()}
        cls.boxes = {ns: n.boxes for ns, n in nodes.items()}
        cls.scans = {ns: n.scans for ns, n in nodes.items()}

    def send(self, boxes, msg):
        for ns in FILTERS:
            for box in boxes:
                self.boxes[ns].publish(box)
        rospy.sleep(0.3)
        for ns in FILTERS:
            self.clouds[ns].publish(msg)
        return {ns: self.out[ns].wait_for(msg.header.stamp, timeout=2.0) for ns in FILTERS}

    def assert_same(self, outs, stamp, expect_output=True):
        if not expect_output:
            for ns in FILTERS:
                self.assertIsNone(outs[ns], "%s published a cloud it should drop" % ns)
            return
        py = outs["/py"]
        self.assertIsNotNone(py, "no output from the rospy node")
        removed_py = self.removed["/py"].wait_for(stamp)
        for ns in FILTERS[1:]:
            cpp = outs[ns]
            self.assertIsNotNone(cpp, "no output from the nodelet in " + ns)
            for field in ("width", "height", "row_step", "point_step", "is_dense", "is_bigendian", "fields", "data"):
                self.assertEqual(getattr(py, field), getattr(cpp, field), "%s: %s" % (ns, field))
            self.assertEqual((py.header.frame_id, py.header.stamp), (cpp.header.frame_id, cpp.header.stamp))
            removed = self.removed[ns].wait_for(stamp)
            self.assertEqual((removed_py.data, removed_py.width), (removed.data, removed.width), ns)

    def test_same_clouds_and_same_fault_handling(self):
        now = rospy.Time.now()
        pts = designed_points(np.random.default_rng(3))
        cloud = make_cloud("velodyne", pts)
        organized = make_cloud("ouster", pts, height=4)

        self.assert_same(self.send([], cloud_message(cloud, "lidar_link", now)), now, expect_output=False)

        in_base = apply(base_from_lidar(), pts)
        self.assertGreater(np.all((in_base >= BOX[0]) & (in_base <= BOX[1]), axis=1).sum(), 0, "nothing to remove")
        for i, c in enumerate((cloud, organized)):
            t = now + rospy.Duration(0.5 + i)
            self.assert_same(self.send([aabb(*BOX, t)], cloud_message(c, "lidar_link", t)), t)

        t = now + rospy.Duration(3.0)  # moving boxes across the sweep
        size = np.array([0.2, 0.2, 0.2])
        offsets = [-0.2, -0.05, 0.05, 0.3]
        centres = [np.array([1.0 + i, 0, 0]) for i in range(4)]
        boxes = [aabb(c - size / 2, c + size / 2, t + rospy.Duration(dt)) for c, dt in zip(centres, offsets)]
        moving = make_cloud("velodyne", apply(np.linalg.inv(base_from_lidar()), np.array(centres)))
        self.assert_same(self.send(boxes, cloud_message(moving, "lidar_link", t)), t)

        stale = t + rospy.Duration(5.0)
        self.assert_same(self.send([], cloud_message(cloud, "lidar_link", stale)), stale, expect_output=False)

        t = stale + rospy.Duration(1.0)
        bad = aabb(*BOX, t + rospy.Duration(0.02))
        bad.aabb_size.z = float("nan")
        self.assert_same(self.send([aabb(*BOX, t), bad], cloud_message(cloud, "lidar_link", t)), t)
        self.assert_same(self.send([], cloud_message(cloud, "nowhere", t + rospy.Duration(0.03))), None,
                         expect_output=False)
        broken = cloud_message(cloud, "lidar_link", t + rospy.Duration(0.04))
        broken.fields = [f for f in broken.fields if f.name != "y"]
        self.assert_same(self.send([], broken), None, expect_output=False)
        scan = LaserScan(angle_min=0.0, angle_increment=0.1, range_max=10.0, ranges=[1.0] * 5, intensities=[1.0])
        scan.header.frame_id, scan.header.stamp = "lidar_link", t + rospy.Duration(0.045)
        for ns in FILTERS:
            self.scans[ns].publish(scan)
        good = t + rospy.Duration(0.05)
        self.assert_same(self.send([], cloud_message(organized, "lidar_link", good)), good)

        for reason in REASONS:
            key = "dropped: " + reason
            counts = [self.diagnostics[ns].wait_until(key, lambda v: v >= 1) for ns in FILTERS]
            self.assertEqual(len(set(counts)), 1, "%s: %s" % (key, counts))
            self.assertGreaterEqual(counts[0], 1, key)


if __name__ == "__main__":
    rospy.init_node("nodelet_equivalence_test")
    rostest.rosrun("aabb_body_filter", "nodelet_equivalence", EquivalenceTest)
