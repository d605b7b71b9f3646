#!/usr/bin/python3
"""LaserScan through body_filter (rospy) and the nodelet: a 1081-beam scan at 40 Hz (Hokuyo
UST-20LX-like) and a 2880-beam scan at 20 Hz, with a box removing some beams. Reports each
filter's own time per scan (its diagnostics) and the core's time on the same scan."""
import math
import statistics
import time

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import LaserScan

from aabb_body_filter import _core
from aabb_body_filter.msg import AABB
from ros_processes import Processes

CASES = ((1081, 40.0), (2880, 20.0))
SECONDS = 6.0


def make_scan(n, rate):
    scan = LaserScan()
    scan.header.frame_id = "laser"
    scan.angle_min, scan.angle_max = -math.radians(135), math.radians(135)
    scan.angle_increment = (scan.angle_max - scan.angle_min) / (n - 1)
    scan.scan_time = 1.0 / rate
    scan.time_increment = scan.scan_time / n
    scan.range_min, scan.range_max = 0.02, 20.0
    scan.ranges = (2.0 + np.sin(np.arange(n) / 20.0)).tolist()
    scan.intensities = [100.0] * n
    return scan


def core_seconds(scan):
    box = _core.Box(min=[-0.5, -0.4, -0.1], max=[1.5, 0.4, 0.1])
    ranges = np.asarray(scan.ranges, np.float32)
    times = []
    for _ in range(200):
        start = time.perf_counter()
        _core.filter_scan(ranges=ranges, angle_min=scan.angle_min, angle_increment=scan.angle_increment,
                          range_min=scan.range_min, range_max=scan.range_max, boxes=[box])
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    procs = Processes()
    try:
        procs.start("roscore", "-p", "11311")
        time.sleep(3.0)
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=body_filter", "__ns:=py")
        procs.start("rosrun", "nodelet", "nodelet", "standalone", "aabb_body_filter/BodyFilterNodelet",
                    "__name:=body_filter", "__ns:=cpp")
        rospy.init_node("scan_bench", disable_signals=True)
        tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "base_link", "laser"
        t.transform.translation.z = 0.3
        t.transform.rotation.w = 1.0
        tf.sendTransform(t)
        diagnostics = {}
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: diagnostics.update(
            {st.name.strip("/").split("/")[0]: {kv.key: kv.value for kv in st.values} for st in m.status}))
        pubs = {ns: rospy.Publisher("/%s/scan_in" % ns, LaserScan, queue_size=1) for ns in ("py", "cpp")}
        boxes = {ns: rospy.Publisher("/%s/aabb" % ns, AABB, queue_size=10) for ns in ("py", "cpp")}
        while any(p.get_num_connections() < 1 for p in list(pubs.values()) + list(boxes.values())):
            time.sleep(0.1)
        aabb = AABB()
        aabb.header.frame_id = "base_link"
        aabb.aabb_min.x, aabb.aabb_min.y, aabb.aabb_min.z = -0.5, -0.4, 0.2
        aabb.aabb_size.x, aabb.aabb_size.y, aabb.aabb_size.z = 2.0, 0.8, 0.2
        for n, rate in CASES:
            scan = make_scan(n, rate)
            print("%d beams at %.0f Hz: core %.3f ms per scan" % (n, rate, core_seconds(scan) * 1e3))
            for ns, pub in pubs.items():
                time.sleep(1.5)  # a diagnostics report between cases
                before = dict(diagnostics.get(ns, {}))
                sent, end = 0, time.monotonic() + SECONDS
                while time.monotonic() < end:
                    stamp = rospy.Time.now()
                    aabb.header.stamp = stamp
                    boxes[ns].publish(aabb)
                    scan.header.stamp = stamp
                    pub.publish(scan)
                    sent += 1
                    time.sleep(1.0 / rate)
                time.sleep(1.5)
                after = diagnostics.get(ns, {})
                n0, n1 = int(before.get("messages out", 0)), int(after.get("messages out", 0))
                m0, m1 = (float(d.get("mean processing time (ms)", 0.0)) for d in (before, after))
                mean = (m1 * n1 - m0 * n0) / max(n1 - n0, 1)  # the diagnostics' mean is over the whole run
                print("  %-7s: %d of %d scans filtered, mean %.3f ms per scan in the filter"
                      % ("rospy" if ns == "py" else "nodelet", n1 - n0, sent, mean))
    finally:
        procs.stop()


if __name__ == "__main__":
    main()
