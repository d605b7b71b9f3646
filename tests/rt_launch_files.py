#!/usr/bin/python3
"""rostest node: the shipped launch files start aabb_publisher (with the URDF under another parameter
name) and both filters, with the topics and driver preset given as args."""
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState, PointCloud2

from aabb_body_filter.msg import AABB
from filter_test_helpers import broadcast_lidar_pose, cloud_message, make_cloud, Topic, wait_for_subscribers

POINTS = [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]]  # in the robot's body, far away


class LaunchFilesTest(unittest.TestCase):
    def test_aabb_publisher_and_both_filters_run_as_launched(self):
        tf = broadcast_lidar_pose()
        boxes = Topic("/robot_aabb", AABB)
        outputs = {"nodelet": Topic("/nodelet/points_filtered", PointCloud2),
                   "rospy node": Topic("/py/points_filtered", PointCloud2)}
        joints = rospy.Publisher("/joint_states", JointState, queue_size=10)
        clouds = rospy.Publisher("/points", PointCloud2, queue_size=10)
        wait_for_subscribers(clouds)
        end = rospy.Time.now() + rospy.Duration(20.0)
        while len(boxes.messages) < 10 and rospy.Time.now() < end:
            joints.publish(JointState(header=rospy.Header(stamp=rospy.Time.now()), name=["hip"], position=[0.0]))
            rospy.sleep(0.05)
        self.assertGreaterEqual(len(boxes.messages), 10, "aabb_publisher from the launch file published no AABB")
        self.assertEqual(boxes.messages[-1].header.frame_id, "base_link")
        rospy.sleep(0.5)
        cloud = make_cloud("velodyne", POINTS)
        cloud.set_field("time", [-0.05, 0.0])  # velodyne: times up to the stamp at the sweep's end
        stamp = boxes.messages[-1].header.stamp
        clouds.publish(cloud_message(cloud, "lidar_link", stamp))
        for name, out in outputs.items():
            got = out.wait_for(stamp, timeout=5.0)
            self.assertIsNotNone(got, "%s from its launch file filtered nothing" % name)
            self.assertEqual(got.data, cloud.points()[[1]].tobytes(), name)
        del tf


if __name__ == "__main__":
    rospy.init_node("launch_files_test")
    rostest.rosrun("aabb_body_filter", "launch_files", LaunchFilesTest)
