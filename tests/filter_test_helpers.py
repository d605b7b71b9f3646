"""Shared by the body_filter rostest nodes: clouds as messages, AABBs, waiting for output."""
import threading

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import LaserScan, PointCloud2, PointField

from aabb_body_filter.msg import AABB
from clouds import Cloud
from transforms_for_tests import transform_stamped


def cloud_message(cloud, frame, stamp, is_dense=True):
    msg = PointCloud2()
    msg.header.frame_id, msg.header.stamp = frame, stamp
    msg.fields = [PointField(name=n, offset=o, datatype=d, count=c) for n, o, d, c in cloud.fields]
    msg.width, msg.height, msg.point_step, msg.row_step = cloud.width, cloud.height, cloud.point_step, cloud.row_step
    msg.is_dense, msg.is_bigendian = is_dense, False
    msg.data = cloud.buffer.tobytes()
    return msg


def make_cloud(layout, xyz, height=1, seed=0):
    xyz = np.asarray(xyz, dtype=float)
    return Cloud(layout, len(xyz) // height, height, np.random.default_rng(seed), xyz=xyz)


def aabb(lo, hi, stamp, frame="base_link"):
    msg = AABB()
    msg.header.frame_id, msg.header.stamp = frame, stamp
    msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z = lo
    msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z = np.subtract(hi, lo)
    return msg


class Topic:
    """Collects messages of one topic; wait_for returns the first one matching a stamp."""

    def __init__(self, name, cls):
        self.messages = []
        self.cond = threading.Condition()
        rospy.Subscriber(name, cls, self._on)

    def _on(self, msg):
        with self.cond:
            self.messages.append(msg)
            self.cond.notify_all()

    def wait_for(self, stamp, timeout=5.0):
        def match():
            return next((m for m in self.messages if m.header.stamp == stamp), None)
        with self.cond:
            self.cond.wait_for(lambda: match() is not None, timeout)
            return match()


class Diagnostics:
    """The latest of one node's diagnostic status ("<node>: <task>"): values, level, summary, and
    how many arrived."""

    def __init__(self, node, task="body_filter"):
        self.name = node.strip("/") + ": " + task
        self.values, self.level, self.summary, self.count = {}, None, "", 0
        self.cond = threading.Condition()
        rospy.Subscriber("/diagnostics", DiagnosticArray, self._on)

    def _on(self, msg):
        for status in msg.status:
            if status.name.strip("/") == self.name:
                with self.cond:
                    self.values = {kv.key: kv.value for kv in status.values}
                    self.level, self.summary = status.level, status.message
                    self.count += 1
                    self.cond.notify_all()

    def wait_for_more(self, than, timeout=5.0):
        """The number of statuses so far, once more than `than` arrived (or the timeout passed)."""
        with self.cond:
            self.cond.wait_for(lambda: self.count > than, timeout)
            return self.count

    def wait_until(self, key, predicate, timeout=5.0):
        with self.cond:
            self.cond.wait_for(lambda: key in self.values and predicate(float(self.values[key])), timeout)
            return float(self.values.get(key, "nan"))


def wait_for_subscribers(pub, timeout=10.0):
    end = rospy.Time.now() + rospy.Duration(timeout)
    while pub.get_num_connections() == 0 and rospy.Time.now() < end:
        rospy.sleep(0.05)


def broadcast_lidar_pose(offset=(0.0, 0.0, 0.0), pitch=0.0, also=()):
    """Publishes base_link -> lidar_link and the TransformStamped `also` (static, in one latched
    message); keep the returned broadcaster alive."""
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform([transform_stamped("base_link", "lidar_link", xyz=offset, pitch=pitch)] + list(also))
    return broadcaster


class FilterUnderTest:
    """The topics of one body_filter (rospy node or nodelet) in a namespace, connected."""

    def __init__(self, ns=""):
        prefix = ns.rstrip("/") + "/" if ns else ""
        self.out = Topic(prefix + "cloud_out", PointCloud2)
        self.removed = Topic(prefix + "cloud_removed", PointCloud2)
        self.scan_out = Topic(prefix + "scan_out", LaserScan)
        self.diagnostics = Diagnostics((ns.strip("/") + "/" if ns else "") + "body_filter")
        self.clouds = rospy.Publisher(prefix + "cloud_in", PointCloud2, queue_size=10)
        self.scans = rospy.Publisher(prefix + "scan_in", LaserScan, queue_size=10)
        self.boxes = rospy.Publisher(prefix + "aabb", AABB, queue_size=10)
        for pub in (self.clouds, self.scans, self.boxes):
            wait_for_subscribers(pub)
