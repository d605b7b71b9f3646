#!/usr/bin/python3
"""A plain rospy relay of PointCloud2 (cloud_in -> cloud_out): the baseline body_filter is measured against."""
import rospy
from sensor_msgs.msg import PointCloud2

if __name__ == "__main__":
    rospy.init_node("relay")
    pub = rospy.Publisher("cloud_out", PointCloud2, queue_size=2)
    rospy.Subscriber("cloud_in", PointCloud2, pub.publish, queue_size=1, buff_size=2 ** 26)
    rospy.spin()
