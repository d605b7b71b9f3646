#!/usr/bin/python3
"""A plain rospy relay of PointCloud2 (cloud_in -> cloud_out): the baseline body_filter is measured
against, with the same malloc settings as body_filter so that only the filtering differs."""
import rospy
from sensor_msgs.msg import PointCloud2

from aabb_body_filter.malloc_tuning import keep_freed_memory
from aabb_body_filter.node_support import CLOUD_BUFF_SIZE

if __name__ == "__main__":
    rospy.init_node("relay")
    keep_freed_memory()
    pub = rospy.Publisher("cloud_out", PointCloud2, queue_size=2)
    rospy.Subscriber("cloud_in", PointCloud2, pub.publish, queue_size=1, buff_size=CLOUD_BUFF_SIZE)
    rospy.spin()
