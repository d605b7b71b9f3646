"""What the arm rostests (per-link boxes, exact shapes) share: a tilted arm swinging its shoulder and
elbow, the lidar looking at it, tf, and both filters (nodelet and rospy node) fed one cloud and
compared with the points that must be kept."""
import threading

import numpy as np
import rospy
import tf2_ros
from sensor_msgs.msg import JointState, PointCloud2

from aabb_body_filter.ros_conversions import transform_matrix
from aabb_body_filter.transforms import apply
from filter_test_helpers import Topic, broadcast_lidar_pose, cloud_message, make_cloud, wait_for_subscribers


class ArmScene:
    def __init__(self, static_frames=()):
        self.lidar_tf = broadcast_lidar_pose(offset=(0.3, -0.2, 0.6), pitch=0.5, also=static_frames)
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        self.outputs = {"nodelet": Topic("/nodelet/cloud_out", PointCloud2), "rospy node": Topic("/py/cloud_out", PointCloud2)}
        self.clouds = rospy.Publisher("/cloud_in", PointCloud2, queue_size=10)
        wait_for_subscribers(self.clouds)
        self.moving = True
        threading.Thread(target=self._swing, daemon=True).start()

    def stop(self):
        self.moving = False

    def _swing(self):
        joints = rospy.Publisher("/joint_states", JointState, queue_size=10)
        start = rospy.get_time()
        while self.moving and not rospy.is_shutdown():
            t = rospy.get_time() - start
            joints.publish(JointState(header=rospy.Header(stamp=rospy.Time.now()), name=["shoulder", "elbow"],
                                      position=[0.8 * np.sin(1.3 * t), 1.2 * np.sin(0.9 * t)]))
            rospy.sleep(0.02)

    def check_filters(self, test, removed, kept, stamp, seed):
        """Sends removed + kept points (base_link, shuffled) as one cloud at stamp; both filters must
        publish exactly the kept ones, byte for byte."""
        rng = np.random.default_rng(seed)
        points = np.concatenate([removed, kept])
        order = rng.permutation(len(points))
        keep = np.zeros(len(points), bool)
        keep[np.argsort(order)[len(removed):]] = True
        lidar_from_base = np.linalg.inv(transform_matrix(
            self.tf.lookup_transform("base_link", "lidar_link", rospy.Time(0)).transform))
        cloud = make_cloud("ouster", apply(lidar_from_base, points[order]), seed=seed)
        self.clouds.publish(cloud_message(cloud, "lidar_link", stamp))
        expected = cloud.points()[keep].tobytes()
        for name, out in self.outputs.items():
            got = out.wait_for(stamp, timeout=5.0)
            test.assertIsNotNone(got, "%s published nothing" % name)
            test.assertEqual(got.width, keep.sum(), name)
            test.assertEqual(got.data, expected, "%s: not exactly the points that must be kept" % name)
