#!/usr/bin/python3
"""rostest node: LaserScan through the rospy node and the nodelet: an upside-down, offset laser that
turns during the scan (interpolated transforms), beams without a return untouched, bad scans dropped."""
import math
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import LaserScan

from filter_test_helpers import FilterUnderTest, aabb
from transforms_for_tests import transform_stamped

FILTERS = ("/py", "/cpp")
N = 181
OFFSET = np.array([0.1, 0.0, 0.2])
YAW_END = 0.6  # rad the laser turns during the scan
SCAN_TIME = 0.1  # s
BOX = (np.array([0.9, -0.5, 0.1]), np.array([1.3, 0.1, 0.3]))


def base_from_laser(yaw):
    """Offset, turned by yaw about z, mounted upside down (roll pi)."""
    c, s = math.cos(yaw), math.sin(yaw)
    rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    rx = np.diag([1.0, -1.0, -1.0])
    return rz @ rx, OFFSET


def transform(stamp, yaw):
    return transform_stamped("base_link", "laser", stamp, OFFSET, roll=math.pi, yaw=yaw)  # Rz(yaw) * Rx(pi)


def beams_in_box(ranges, angles, yaws):
    inside = np.zeros(N, bool)
    for i in range(N):
        if not (np.isfinite(ranges[i]) and 0.05 <= ranges[i] <= 20.0):
            continue
        r, t = base_from_laser(yaws[i])
        p = r @ (ranges[i] * np.array([math.cos(angles[i]), math.sin(angles[i]), 0.0])) + t
        inside[i] = np.all((p >= BOX[0]) & (p <= BOX[1]))
    return inside


class ScanTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = tf2_ros.TransformBroadcaster()
        nodes = {ns: FilterUnderTest(ns) for ns in FILTERS}
        cls.out = {ns: n.scan_out for ns, n in nodes.items()}
        cls.diagnostics = {ns: n.diagnostics for ns, n in nodes.items()}
        cls.scans = {ns: n.scans for ns, n in nodes.items()}
        cls.boxes = {ns: n.boxes for ns, n in nodes.items()}

    def make_scan(self, stamp):
        scan = LaserScan()
        scan.header.frame_id, scan.header.stamp = "laser", stamp
        scan.angle_min, scan.angle_max = -math.pi / 2, math.pi / 2
        scan.angle_increment = math.pi / (N - 1)
        scan.time_increment = SCAN_TIME / (N - 1)
        scan.scan_time, scan.range_min, scan.range_max = SCAN_TIME, 0.05, 20.0
        ranges = np.full(N, 1.1)
        ranges[[3, 100]], ranges[[4, 101]], ranges[[5, 102]] = np.nan, np.inf, 30.0  # no return / beyond range
        scan.ranges = ranges.tolist()
        scan.intensities = [float(i) for i in range(N)]
        return scan

    def send(self, scan, stamp=None):
        for ns in FILTERS:
            self.scans[ns].publish(scan)
        return {ns: self.out[ns].wait_for(scan.header.stamp, timeout=2.0) for ns in FILTERS}

    def test_turning_upside_down_laser(self):
        t0 = rospy.Time.now()
        for dt, yaw in ((0.0, 0.0), (SCAN_TIME, YAW_END), (2 * SCAN_TIME, 2 * YAW_END)):
            self.tf.sendTransform(transform(t0 + rospy.Duration(dt), yaw))
        for ns in FILTERS:
            self.boxes[ns].publish(aabb(BOX[0], BOX[1], t0))
        rospy.sleep(0.5)
        scan = self.make_scan(t0)
        ranges = np.array(scan.ranges, dtype=np.float32).astype(float)
        angles = scan.angle_min + np.arange(N) * scan.angle_increment
        truth = beams_in_box(ranges, angles, YAW_END * np.arange(N) / (N - 1))
        single = beams_in_box(ranges, angles, np.zeros(N))
        self.assertGreater(truth.sum(), 3)
        self.assertTrue((single != truth).any(), "the scan must tell interpolation from one transform")
        outs = self.send(scan)
        for ns, out in outs.items():
            self.assertIsNotNone(out, "no scan_out from " + ns)
            got = np.array(out.ranges, dtype=float)
            np.testing.assert_array_equal(np.isnan(got), np.isnan(ranges) | truth, ns)
            keep = ~truth
            np.testing.assert_array_equal(got[keep], np.array(scan.ranges, dtype=np.float32)[keep], ns)
            self.assertEqual(list(out.intensities), list(np.array(scan.intensities, np.float32)), ns)
            for field in ("angle_min", "angle_max", "angle_increment", "time_increment", "scan_time",
                          "range_min", "range_max"):
                self.assertAlmostEqual(getattr(out, field), getattr(scan, field), 6)
            self.assertEqual(out.header.frame_id, "laser")

        bad = self.make_scan(t0 + rospy.Duration(0.01))
        bad.intensities = bad.intensities[:-2]
        self.assertEqual(self.send(bad), {ns: None for ns in FILTERS})
        nan_step = self.make_scan(t0 + rospy.Duration(0.02))
        nan_step.angle_increment = float("nan")
        self.assertEqual(self.send(nan_step), {ns: None for ns in FILTERS})
        for ns in FILTERS:
            self.assertGreaterEqual(self.diagnostics[ns].wait_until("dropped: malformed_scan", lambda v: v >= 2), 2, ns)
        again = self.send(self.make_scan(t0))  # same stamp: the same beams again
        for ns, out in again.items():
            self.assertIsNotNone(out, ns)


if __name__ == "__main__":
    rospy.init_node("scan_test")
    rostest.rosrun("aabb_body_filter", "body_filter_scan", ScanTest)
