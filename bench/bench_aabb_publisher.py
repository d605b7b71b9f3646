#!/usr/bin/python3
"""aabb_publisher at 100 Hz on the demo hexapod (28 links, 27 collision shapes): its CPU share of
one core and the CPU time per published AABB, with robot_state_publisher fed at 100 Hz."""
import sys
import time

import rospy

from aabb_body_filter.msg import AABB
from ros_processes import Processes, cpu_seconds, node_pid

SECONDS = 10.0


def main():
    procs = Processes()
    try:
        procs.start("roscore", "-p", "11311")
        time.sleep(3.0)
        rospy.set_param("/robot_description", open(sys.argv[1]).read())
        procs.start("rosrun", "aabb_body_filter", "hexapod_gait", "__name:=gait", "_rate:=100.0")
        procs.start("rosrun", "robot_state_publisher", "robot_state_publisher", "__name:=rsp", "_publish_frequency:=100.0")
        procs.start("rosrun", "aabb_body_filter", "aabb_publisher", "__name:=aabb_bench", "_rate:=100.0",
                    "_ignore_links:=[lidar_link]", "_publish_marker:=false")
        rospy.init_node("aabb_publisher_bench", disable_signals=True)
        count = [0]
        rospy.Subscriber("aabb", AABB, lambda _m: count.__setitem__(0, count[0] + 1))
        pid = node_pid("aabb_bench")
        while count[0] < 50:
            time.sleep(0.1)
        cpu0, n0, t0 = cpu_seconds(pid), count[0], time.monotonic()
        time.sleep(SECONDS)
        cpu1, n1, t1 = cpu_seconds(pid), count[0], time.monotonic()
        share = (cpu1 - cpu0) / (t1 - t0)
        per_box = (cpu1 - cpu0) / max(n1 - n0, 1)
        print("aabb_publisher, hexapod (27 shapes), 100 Hz: %.1f AABB/s published, CPU %.1f%% of one core, "
              "%.2f ms CPU per AABB" % ((n1 - n0) / (t1 - t0), 100 * share, 1e3 * per_box))
    finally:
        procs.stop()


if __name__ == "__main__":
    main()
