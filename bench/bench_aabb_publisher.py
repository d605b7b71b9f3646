#!/usr/bin/python3
"""aabb_publisher's CPU share of one core and CPU time per published AABB, with a real
robot_state_publisher: on the demo hexapod (28 links, 27 collision shapes) at 100 Hz, and on a
robot of 500 moving links at 20 Hz (joint states published here)."""
import sys
import threading
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState

from aabb_body_filter.msg import AABB
from many_links import many_links_urdf
from ros_processes import Processes, cpu_seconds, node_pid

SECONDS = 10.0


DROPPED = "messages dropped for subscribers reading too slowly"


def measure(name, expected_rate):
    """(AABBs received a second, CPU share, CPU s per AABB, the node's own count of boxes dropped for
    a subscriber that fell behind, robot states (/tf messages) a second: a box needs a new one)."""
    count, states, dropped = [0], [0], {}
    sub = rospy.Subscriber("aabb", AABB, lambda _m: count.__setitem__(0, count[0] + 1))
    tf = rospy.Subscriber("/tf", rospy.AnyMsg, lambda _m: states.__setitem__(0, states[0] + 1))
    diagnostics = rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: dropped.update(
        {DROPPED: v.value for s in m.status if s.name.strip("/").startswith(name + ":") for v in s.values
         if v.key == DROPPED}))
    # as a filter listens (the exact shapes are the default body): the publisher serializes and sends them
    shapes = rospy.Subscriber("body_shapes", rospy.AnyMsg, lambda _m: None)
    pid = node_pid(name)
    end = time.monotonic() + 60
    while count[0] < 2 * expected_rate and time.monotonic() < end:
        time.sleep(0.1)
    cpu0, n0, s0, t0 = cpu_seconds(pid), count[0], states[0], time.monotonic()
    time.sleep(SECONDS)
    cpu1, n1, s1, t1 = cpu_seconds(pid), count[0], states[0], time.monotonic()
    tf.unregister()
    time.sleep(1.5)  # the diagnostics of the window's end
    sub.unregister()
    shapes.unregister()
    diagnostics.unregister()
    return ((n1 - n0) / (t1 - t0), (cpu1 - cpu0) / (t1 - t0), (cpu1 - cpu0) / max(n1 - n0, 1), dropped.get(DROPPED, "?"),
            (s1 - s0) / (t1 - t0))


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
        node = Processes()
        node.start("rosrun", "aabb_body_filter", "aabb_publisher", "__name:=aabb_bench", "_rate:=100.0",
                   "_ignore_links:=[lidar_link]", "_publish_marker:=false")
        rate, share, per_box, dropped, states = measure("aabb_bench", 100)
        node.stop()
        print("aabb_publisher, hexapod (27 shapes), 100 Hz: %.1f AABB/s published (robot states on /tf: %.1f/s), "
              "CPU %.1f%% of one core, %.2f ms CPU per AABB; dropped for a slow subscriber: %s"
              % (rate, states, 100 * share, 1e3 * per_box, dropped))
        # the same tf in and the same two topics out, nothing computed: what rospy costs here
        node.start("/usr/bin/python3", "rospy_floor.py", "100", "__name:=rospy_floor")
        floor_rate, floor_share, _, _, _ = measure("rospy_floor", 100)
        node.stop()
        print("  a rospy node taking the same /tf in and publishing two messages at 100 Hz, computing nothing: "
              "%.1f/s, CPU %.1f%% of one core; aabb_publisher / it = %.2fx" % (floor_rate, 100 * floor_share,
                                                                               share / floor_share))
        procs.stop()
        procs = Processes()

        urdf, joints = many_links_urdf()
        rospy.set_param("/robot_description", urdf)
        threading.Thread(target=publish_joint_states, args=(joints, 20.0, stop), daemon=True).start()
        procs.start("rosrun", "robot_state_publisher", "robot_state_publisher", "__name:=rsp500")
        procs.start("rosrun", "aabb_body_filter", "aabb_publisher", "__name:=aabb_bench500", "_rate:=20.0",
                    "_publish_marker:=false")
        rate, share, per_box, dropped, states = measure("aabb_bench500", 20)
        print("aabb_publisher, %d moving links, 20 Hz joint states and boxes: %.1f AABB/s published (robot states "
              "on /tf: %.1f/s), CPU %.1f%% of one core, %.2f ms CPU per AABB; dropped for a slow subscriber: %s"
              % (len(joints) + 1, rate, states, 100 * share, 1e3 * per_box, dropped))
    finally:
        stop.set()
        procs.stop()
        master.stop()


if __name__ == "__main__":
    main()
