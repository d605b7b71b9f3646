#!/usr/bin/python3
"""The floor under aabb_publisher's CPU: a rospy node that takes /tf in and publishes a fixed AABB
and BodyShapes at `rate` Hz (argv[1]) as aabb_publisher writes them, and computes nothing."""
import sys

import rospy

from aabb_body_filter.msg import AABB, BodyShapes
from aabb_body_filter.unblocked_publisher import unblocked_publisher


def main():
    rospy.init_node("rospy_floor")
    rospy.Subscriber("/tf", rospy.AnyMsg, lambda _m: None)
    boxes = unblocked_publisher("aabb", AABB, lambda: None)
    shapes = unblocked_publisher("body_shapes", BodyShapes, lambda: None)
    box, body = AABB(), BodyShapes()
    box.header.frame_id = body.header.frame_id = "base_link"
    rate = rospy.Rate(float(sys.argv[1]))
    while not rospy.is_shutdown():
        box.header.stamp = body.header.stamp = rospy.Time.now()
        boxes.publish(box)
        shapes.publish(body)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            return


if __name__ == "__main__":
    main()
