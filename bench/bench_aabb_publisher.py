#!/usr/bin/python3
"""aabb_publisher's CPU share of one core and CPU time per published AABB, with a real
robot_state_publisher: on the demo hexapod (28 links, 27 collision shapes) at 100 Hz, and on a
robot of 500 moving links at 20 Hz (joint states published here)."""
import sys
import threading
import time

import rospy
from sensor_msgs.msg import JointState

from aabb_body_filter.msg import AABB
from many_links import many_links_urdf
from ros_processes import Processes, cpu_seconds, node_pid

SECONDS = 10.0


def measure(name, expected_rate):
    count = [0]
    sub = rospy.Subscriber("aabb", AABB, lambda _m: count.__setitem__(0, count[0] + 1))
    # as a filter listens (the exact shapes are the default body): the publisher serializes and sends them
    shapes = rospy.Subscriber("body_shapes", rospy.AnyMsg, lambda _m: None)
    pid = node_pid(name)
    end = time.monotonic() + 60
    while count[0] < 2 * expected_rate and time.monotonic() < end:
        time.sleep(0.1)
    cpu0, n0, t0 = cpu_seconds(pid), count[0], time.monotonic()
    time.sleep(SECONDS)
    cpu1, n1, t1 = cpu_seconds(pid), count[0], time.monotonic()
    sub.unregister()
    shapes.unregister()
    return (n1 - n0) / (t1 - t0), (cpu1 - cpu0) / (t1 - t0), (cpu1 - cpu0) / max(n1 - n0, 1)


def publish_joint_states(joints, rate, stop):
    pub = rospy.Publisher("joint_states", JointState, queue_size=1)
    msg = JointState(name=joints, position=[0.0] * len(joints))
    k = 0
    while not stop.is_set():
        k += 1
        msg.header.stamp = rospy.Time.now()
        msg.position = [0.5 * ((k + i) % 20) / 20.0 for i in range(len(joints))]
        pub.publish(msg)
        time.sleep(1.0 / rate)


def main():
    master, procs = Processes(), Processes()
    stop = threading.Event()
    try:
        master.start("roscore", "-p", "11311")
        time.sleep(3.0)
        rospy.init_node("aabb_publisher_bench", disable_signals=True)

        rospy.set_param("/robot_description", open(sys.argv[1]).read())
        procs.start("rosrun", "aabb_body_filter", "hexapod_gait", "__name:=gait", "_rate:=100.0")
        # robot_state_publisher drops a joint state that comes sooner than 1 / publish_frequency after
        # the last it published: at 100 Hz, with jitter, a third of them
        procs.start("rosrun", "robot_state_publisher", "robot_state_publisher", "__name:=rsp", "_publish_frequency:=200.0")
        procs.start("rosrun", "aabb_body_filter", "aabb_publisher", "__name:=aabb_bench", "_rate:=100.0",
                    "_ignore_links:=[lidar_link]", "_publish_marker:=false")
        rate, share, per_box = measure("aabb_bench", 100)
        print("aabb_publisher, hexapod (27 shapes), 100 Hz: %.1f AABB/s published, CPU %.1f%% of one core, "
              "%.2f ms CPU per AABB" % (rate, 100 * share, 1e3 * per_box))
        procs.stop()
        procs = Processes()

        urdf, joints = many_links_urdf()
        rospy.set_param("/robot_description", urdf)
        threading.Thread(target=publish_joint_states, args=(joints, 20.0, stop), daemon=True).start()
        procs.start("rosrun", "robot_state_publisher", "robot_state_publisher", "__name:=rsp500")
        procs.start("rosrun", "aabb_body_filter", "aabb_publisher", "__name:=aabb_bench500", "_rate:=20.0",
                    "_publish_marker:=false")
        rate, share, per_box = measure("aabb_bench500", 20)
        print("aabb_publisher, %d moving links, 20 Hz joint states and boxes: %.1f AABB/s published, CPU %.1f%% of "
              "one core, %.2f ms CPU per AABB" % (len(joints) + 1, rate, 100 * share, 1e3 * per_box))
    finally:
        stop.set()
        procs.stop()
        master.stop()


if __name__ == "__main__":
    main()
