#!/usr/bin/python3
"""rostest node: the demo runs end to end and its report says the robot is gone from the clouds."""
import json
import os
import time
import unittest

import rospy
import rostest

# The only environment inside the hexapod's box (0.8 x 0.8 x 0.35 m with tolerance) is the ground
# right under it: every crate and wall is outside. The lidar sits about 0.3 m above that ground and
# its lowest beam points at most 40 degrees down (22.5 of field of view plus 17 of head tilt), so
# ground inside the footprint is seen only by the lowest few beams over part of the sweep, and the
# body hides most of it: far below 2% of all environment returns. With one box per link (the test's
# ~env_removed_bound_percent) only the ground right at the feet is left inside a box.
ENV_REMOVED_BOUND_PERCENT = 2.0


class DemoTest(unittest.TestCase):
    def test_report(self):
        folder = rospy.get_param("~output_dir")
        path = os.path.join(folder, "report.json")
        started = time.time()

        def written():  # by this run, not an earlier one
            return os.path.exists(path) and os.path.getmtime(path) >= started
        deadline = time.monotonic() + float(rospy.get_param("~timeout", 120))
        while not written() and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.5)
        self.assertTrue(written(), "the demo wrote no report")
        with open(path) as f:
            report = json.load(f)
        self.assertGreaterEqual(report["clouds filtered"], 5)
        self.assertGreater(report["robot returns in input"], 1000, "the lidar should see the robot")
        # the simulated robot stands off its URDF as a real one does: a few in a million may stay
        self.assertLessEqual(report["robot returns left in output"],
                             1e-6 * rospy.get_param("~robot_left_bound_ppm", 0) * report["robot returns in input"])
        self.assertLessEqual(report["environment removed (%)"],
                             rospy.get_param("~env_removed_bound_percent", ENV_REMOVED_BOUND_PERCENT))
        if rospy.has_param("~veil_left_bound_percent"):
            self.assertGreater(report["veil returns in input"], 100, "the noisy lidar should make a veil")
            self.assertLessEqual(report["veil left (%)"], rospy.get_param("~veil_left_bound_percent"))
        self.assertGreater(report["points or beams out"], 0.8 * report["points or beams in"])
        for reason in ("no_aabb", "stale_aabb", "tf", "malformed_cloud", "invalid_aabb"):
            self.assertIn("dropped: " + reason, report)
        with open(os.path.join(folder, "demo.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(os.path.join(folder, "demo.png")), 20000)


if __name__ == "__main__":
    rospy.init_node("demo_test")
    rostest.rosrun("aabb_body_filter", "demo", DemoTest)
