"""hexapod_gait: the demo hexapod's joint states (tripod gait, head pan and tilt) on joint_states."""
import sys

import rospy
from sensor_msgs.msg import JointState

from ..node_support import private_params
from .gait import joint_positions


def main():
    rospy.init_node("hexapod_gait")
    params = private_params()
    try:
        rate_hz = params.number("rate", 50.0, 0.1, 1000.0, "Hz")
        period = params.number("period", 1.2, 0.1, 60.0, "s")
    except ValueError as exc:
        rospy.logfatal("hexapod_gait: %s" % exc)
        sys.exit(1)
    pub = rospy.Publisher("joint_states", JointState, queue_size=10)
    rospy.loginfo("hexapod_gait: %.1f Hz, gait period %.2f s" % (rate_hz, period))
    start = rospy.Time.now()
    rate = rospy.Rate(rate_hz)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        angles = joint_positions((now - start).to_sec(), period=period)
        msg = JointState(name=list(angles), position=list(angles.values()))
        msg.header.stamp = now
        pub.publish(msg)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break

