#!/usr/bin/python3
"""rostest node: body_filter with a tilted, offset lidar (real tf2): exact output, and moving boxes."""
import itertools
import unittest

import numpy as np
import rospy
import rostest

from aabb_body_filter.transforms import apply, pose
from clouds import inside_box, with_xyz_nan
from filter_test_helpers import (
    aabb, broadcast_lidar_pose, cloud_message, FilterUnderTest, make_cloud)

PITCH = np.radians(30.0)
OFFSET = np.array([0.2, 0.1, 0.5])
BOX = (np.array([-0.3, -0.2, -0.1]), np.array([0.3, 0.2, 0.4]))


def base_from_lidar():
    return pose(pitch=PITCH, translation=OFFSET)



def designed_points(rng):
    """Points in the lidar frame: inside the box, just outside its faces and corners, and far away."""
    lo, hi = BOX
    centre, half = (lo + hi) / 2, (hi - lo) / 2
    inner = rng.uniform(lo + 0.01, hi - 0.01, (40, 3))
    directions = rng.normal(size=(60, 3))
    directions /= np.abs(directions).max(axis=1, keepdims=True)  # on the unit cube's surface
    near_out = centre + directions * (half + 0.03)  # 3 cm beyond a face, many near corners
    far = rng.uniform(-3, 3, (40, 3))
    base_pts = np.concatenate([inner, near_out, far])
    return apply(np.linalg.inv(base_from_lidar()), base_pts)


class BodyFilterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = broadcast_lidar_pose(OFFSET, PITCH)
        cls.node = FilterUnderTest()

    def filter(self, cloud, stamp, boxes):
        for box in boxes:
            self.node.boxes.publish(box)
        rospy.sleep(0.3)
        self.node.clouds.publish(cloud_message(cloud, "lidar_link", stamp))
        out = self.node.out.wait_for(stamp)
        self.assertIsNotNone(out, "no filtered cloud")
        return out

    def check_tilted(self, layout, height, stamp):
        pts = designed_points(np.random.default_rng(height))
        cloud = make_cloud(layout, pts, height=height)
        truth = inside_box(apply(base_from_lidar(), pts), *BOX)
        # The cloud must tell the right test from the two classic wrong ones.
        wrong_direction = inside_box(apply(np.linalg.inv(base_from_lidar()), pts), *BOX)
        corners = np.array(list(itertools.product(*zip(*BOX))))
        lidar_corners = apply(np.linalg.inv(base_from_lidar()), corners)
        reboxed = inside_box(pts, lidar_corners.min(axis=0), lidar_corners.max(axis=0))
        self.assertTrue((wrong_direction != truth).any() and (reboxed != truth).any())
        self.assertTrue(truth.sum() >= 40)

        out = self.filter(cloud, stamp, [aabb(*BOX, stamp)])
        self.assertEqual(out.header.frame_id, "lidar_link")
        self.assertEqual([f.name for f in out.fields], [f[0] for f in cloud.fields])
        if height > 1:
            self.assertEqual((out.width, out.height, out.row_step), (cloud.width, height, cloud.row_step))
            self.assertEqual(out.data, with_xyz_nan(cloud, truth))
            self.assertFalse(out.is_dense)
        else:
            self.assertEqual((out.width, out.height), ((~truth).sum(), 1))
            self.assertEqual(out.data, cloud.points()[~truth].tobytes())
        removed = self.node.removed.wait_for(stamp)
        self.assertEqual(removed.data, cloud.points()[truth].tobytes())

    def test_tilted_lidar_unorganized(self):
        self.check_tilted("velodyne", 1, rospy.Time.now())

    def test_tilted_lidar_organized_stays_organized(self):
        self.check_tilted("ouster", 4, rospy.Time.now())

    def test_moving_box_uses_last_before_and_those_in_the_sweep(self):
        t = rospy.Time.now()
        size = np.array([0.2, 0.2, 0.2])
        centres = {"older": -0.2, "before": -0.05, "during": 0.05, "after": 0.3}  # seconds from the stamp
        positions = {name: np.array([1.0 + i, 0.0, 0.0]) for i, name in enumerate(centres)}
        boxes = [aabb(positions[n] - size / 2, positions[n] + size / 2, t + rospy.Duration(dt))
                 for n, dt in centres.items()]
        base_pts = np.array([positions[n] for n in centres])
        cloud = make_cloud("velodyne", apply(np.linalg.inv(base_from_lidar()), base_pts))
        out = self.filter(cloud, t, boxes)
        self.assertEqual(out.width, 2)
        self.assertEqual(out.data, cloud.points()[[0, 3]].tobytes(), "expected only 'older' and 'after' kept")

    def test_sweep_span_from_per_point_time(self):
        """With ~time_field: t the span is the points' own times (here 0 to 300 ms), not scan_duration;
        the rospy node (/timed) and the nodelet (/timed_cpp) alike."""
        for ns in ("/timed", "/timed_cpp"):
            self.check_per_point_time(ns)

    def check_per_point_time(self, ns):
        node = FilterUnderTest(ns)
        t = rospy.Time.now()
        size = np.array([0.2, 0.2, 0.2])
        early, late = np.array([1.0, 0.0, 0.0]), np.array([2.0, 0.0, 0.0])
        for centre, dt in ((early, -0.05), (late, 0.25)):  # 0.25 s: beyond a 0.1 s sweep, within the points' times
            node.boxes.publish(aabb(centre - size / 2, centre + size / 2, t + rospy.Duration(dt)))
        base_pts = np.array([early, late, [3.0, 0.0, 0.0], [4.0, 0.0, 0.0]])
        cloud = make_cloud("ouster", apply(np.linalg.inv(base_from_lidar()), base_pts), height=2)
        offsets_ns = np.array([0, 100, 200, 300], dtype="<u4") * 1_000_000
        cloud.set_field("t", offsets_ns)
        rospy.sleep(0.3)
        node.clouds.publish(cloud_message(cloud, "lidar_link", t))
        out = node.out.wait_for(t)
        self.assertIsNotNone(out, "no filtered cloud from %s with ~time_field" % ns)
        self.assertEqual(out.data, with_xyz_nan(cloud, np.array([True, True, False, False])))


if __name__ == "__main__":
    rospy.init_node("body_filter_test")
    rostest.rosrun("aabb_body_filter", "body_filter_geometry", BodyFilterTest)
