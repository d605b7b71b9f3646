#!/usr/bin/python3
"""rostest node: a parameter of the wrong type or out of range stops the rospy body_filter and
aabb_publisher with one line naming it, and leaves the nodelet unloaded with the same line while
its manager and the other nodelets in it go on; a mistyped name is warned of, with the name meant, by each."""
import re
import subprocess
import tempfile
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import PointCloud2

from aabb_body_filter.msg import AABB
from filter_test_helpers import aabb, broadcast_lidar_pose, cloud_message, make_cloud, Topic, wait_for_subscribers

FILTER_CASES = [
    ("invert", "false", "~invert: got 'false' (a string); expected true or false (a bool)"),
    ("queue_size", 2.7, "~queue_size: got 2.7 (a double); expected an integer in [1, 100]"),
    ("scan_duration", -1.0, "~scan_duration: got -1.0 (a double); expected a number in [0.0, 60.0] s"),
    ("tf_timeout", 1e10, "~tf_timeout: got 10000000000.0 (a double); expected a number in [0.0, 10.0] s"),
    ("sweep_stamp", "middle", "~sweep_stamp: got 'middle' (a string); expected one of 'start', 'end'"),
    ("max_aabb_age", [1.0], "~max_aabb_age: got [1.0] (a list); expected a number in [0.0, 3600.0] s"),
]
PUBLISHER_CASES = [
    ("tolerance", 0.05, "~tolerance: got 0.05 (a double); expected a list of 3 numbers in [0.0, 10.0] m"),
    ("publish_marker", "false", "~publish_marker: got 'false' (a string); expected true or false (a bool)"),
    ("base_frame", 123, "~base_frame: got 123 (an integer); expected a non-empty string"),
    ("padding", {"no_such_link": 0.1}, "~links/~ignore_links/~padding name links not in the URDF: no_such_link"),
]
FATAL = re.compile(r"\[FATAL\] \[[0-9.]+\]: (.*?)(\x1b\[0m)?$")


def fatal_lines(text):
    return [m.group(1) for m in map(FATAL.search, text.splitlines()) if m]


def run(args, timeout=30):
    """Exit code and output of a command that is expected to stop by itself."""
    done = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout, text=True)
    return done.returncode, done.stdout


class BadParameterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = broadcast_lidar_pose()
        cls.manager_log = tempfile.NamedTemporaryFile("w+", suffix=".log")
        cls.manager = subprocess.Popen(["rosrun", "nodelet", "nodelet", "manager", "__name:=manager"],
                                       stdout=cls.manager_log, stderr=subprocess.STDOUT)

    @classmethod
    def tearDownClass(cls):
        cls.manager.terminate()
        cls.manager.wait(10)

    def set_params(self, node, name, value):
        if rospy.has_param(node):
            rospy.delete_param(node)
        rospy.set_param("%s/%s" % (node, name), value)

    def test_filters_stop_with_the_same_line(self):
        for i, (name, value, line) in enumerate(FILTER_CASES):
            self.set_params("/py_%d" % i, name, value)
            code, out = run(["rosrun", "aabb_body_filter", "body_filter", "__name:=py_%d" % i])
            self.assertNotEqual(code, 0, "rospy body_filter ran with %s=%r" % (name, value))
            self.assertEqual(fatal_lines(out), ["body_filter: " + line], out)

            self.set_params("/cpp_%d" % i, name, value)
            code, out = run(["rosrun", "nodelet", "nodelet", "load", "aabb_body_filter/BodyFilterNodelet",
                             "/manager", "__name:=cpp_%d" % i])
            self.assertNotEqual(code, 0, "the nodelet loaded with %s=%r" % (name, value))
            self.manager_log.seek(0)
            self.assertIn("body_filter: " + line, fatal_lines(self.manager_log.read()))
            self.assertIsNone(self.manager.poll(), "the nodelet manager died")
        self.assert_manager_still_filters()

    def test_a_mistyped_name_is_warned_of_with_the_name_meant(self):
        line = "body_filter: unknown parameters, ignored: ~max_aabb_ag (did you mean ~max_aabb_age?), ~zzz"
        for adapter in ("py", "cpp"):
            node = "/%s_typo" % adapter
            self.set_params(node, "max_aabb_ag", 2.0)
            rospy.set_param(node + "/zzz", 1)
            args = ["rosrun", "aabb_body_filter", "body_filter"] if adapter == "py" else \
                ["rosrun", "nodelet", "nodelet", "load", "aabb_body_filter/BodyFilterNodelet", "/manager"]
            log = tempfile.NamedTemporaryFile("w+", suffix=".log")
            proc = subprocess.Popen(args + ["__name:=%s_typo" % adapter], stdout=log, stderr=subprocess.STDOUT)
            try:
                deadline = rospy.Time.now() + rospy.Duration(20.0)
                while rospy.Time.now() < deadline and not self.logged(log if adapter == "py" else self.manager_log, line):
                    rospy.sleep(0.2)
                self.assertTrue(self.logged(log if adapter == "py" else self.manager_log, line), adapter)
                self.assertIsNone(proc.poll(), "%s stopped for an unknown name" % adapter)
                if adapter == "py":
                    # up to its last step (dynamic_reconfigure) before it is stopped: rospy, stopped inside a
                    # call to the master, calls the master again from its signal handler and never ends
                    rospy.wait_for_service(node + "/set_parameters", timeout=20.0)
            finally:
                proc.terminate()
                proc.wait(10)

    def test_aabb_publisher_warns_of_a_mistyped_name_and_goes_on(self):
        rospy.set_param("/robot_description", "<robot name='r'><link name='base_link'><collision><geometry>"
                                              "<box size='1 1 1'/></geometry></collision></link></robot>")
        rospy.set_param("/pub_typo/rat", 50.0)
        line = "aabb_publisher: unknown parameters, ignored: ~rat (did you mean ~rate?)"
        log = tempfile.NamedTemporaryFile("w+", suffix=".log")
        proc = subprocess.Popen(["rosrun", "aabb_body_filter", "aabb_publisher", "__name:=pub_typo"],
                                stdout=log, stderr=subprocess.STDOUT)
        try:
            deadline = rospy.Time.now() + rospy.Duration(20.0)
            while rospy.Time.now() < deadline and not self.logged(log, line):
                rospy.sleep(0.2)
            self.assertTrue(self.logged(log, line))
            rospy.wait_for_service("/pub_typo/reload_model", timeout=20.0)  # started: see the filters' case
            self.assertIsNone(proc.poll(), "aabb_publisher stopped for an unknown name")
        finally:
            proc.terminate()
            proc.wait(10)

    @staticmethod
    def logged(log, line):
        log.seek(0)
        return line in log.read()

    def assert_filters(self, prefix, why, clouds=1):
        """A box, then a cloud with a point inside it and one outside: only the outside one comes out,
        for each of `clouds` clouds."""
        out = Topic(prefix + "/cloud_out", PointCloud2)
        cloud_pub = rospy.Publisher(prefix + "/cloud_in", PointCloud2, queue_size=2)
        boxes = rospy.Publisher(prefix + "/aabb", AABB, queue_size=2)
        wait_for_subscribers(cloud_pub)
        wait_for_subscribers(boxes)
        for _ in range(clouds):
            now = rospy.Time.now()
            boxes.publish(aabb([-1, -1, -1], [1, 1, 1], now))
            rospy.sleep(0.3)
            points = np.array([[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]])
            cloud_pub.publish(cloud_message(make_cloud("velodyne", points), "lidar_link", now))
            got = out.wait_for(now)
            self.assertIsNotNone(got, why)
            self.assertEqual(got.width, 1)

    def assert_manager_still_filters(self):
        """A good nodelet loads into the same manager and filters."""
        loader = subprocess.Popen(["rosrun", "nodelet", "nodelet", "load", "aabb_body_filter/BodyFilterNodelet",
                                   "/manager", "__name:=good"])
        try:
            self.assert_filters("", "the manager no longer filters after the failed loads")
        finally:
            loader.terminate()
            loader.wait(10)

    def test_the_extremes_validation_accepts_work(self):
        extremes = {"scan_duration": 60.0, "tf_timeout": 10.0, "motion_tolerance": 0.5, "max_aabb_age": 3600.0, "aabb_history": 3600.0,
                    "max_clock_skew": 3600.0, "queue_size": 100}
        for adapter in ("py", "cpp"):
            node = "/%s_extremes" % adapter
            for name, value in extremes.items():
                rospy.set_param("%s/%s" % (node, name), value)
            remaps = ["cloud_in:=%s/cloud_in" % node, "cloud_out:=%s/cloud_out" % node, "aabb:=%s/aabb" % node]
            args = ["rosrun", "aabb_body_filter", "body_filter"] if adapter == "py" else \
                ["rosrun", "nodelet", "nodelet", "load", "aabb_body_filter/BodyFilterNodelet", "/manager"]
            proc = subprocess.Popen(args + ["__name:=%s_extremes" % adapter] + remaps)
            try:
                self.assert_filters(node, "%s: no cloud out with %s" % (adapter, extremes), clouds=3)
                self.assertIsNone(proc.poll(), "%s stopped" % adapter)
            finally:
                proc.terminate()
                proc.wait(10)
        self.assertIsNone(self.manager.poll(), "the nodelet manager died")

    def test_aabb_publisher_stops_with_one_line(self):
        rospy.set_param("/robot_description", "<robot name='r'><link name='base_link'/></robot>")
        for i, (name, value, line) in enumerate(PUBLISHER_CASES):
            self.set_params("/pub_%d" % i, name, value)
            code, out = run(["rosrun", "aabb_body_filter", "aabb_publisher", "__name:=pub_%d" % i])
            self.assertNotEqual(code, 0, "aabb_publisher ran with %s=%r" % (name, value))
            self.assertEqual(fatal_lines(out), ["aabb_publisher: " + line], out)


if __name__ == "__main__":
    rospy.init_node("bad_parameters_test")
    rostest.rosrun("aabb_body_filter", "bad_parameters", BadParameterTest)
