#!/usr/bin/python3
"""Soak: the 2048x128 Ouster cloud at 10 Hz with the package's default body, moving, at 20 Hz (30 exact
shapes on body_shapes as aabb_publisher publishes them, its AABB after; the ray test on) through the
rospy node and the nodelet for SOAK_SECONDS (default 1800). Reports, per filter, clouds sent, in, out and dropped by
reason (in must equal out + drops), clouds received downstream, and resident memory at 1 min, every
5 min after and at the end (a leak rises along the run; a process's working set stops rising)."""
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import PointCloud2

from aabb_body_filter.msg import AABB, BodyShapes
from bench_body_filter import body_shapes, load_cloud, static_transform
from ros_processes import Processes, node_pid, resident_mb

SECONDS = float(os.environ.get("SOAK_SECONDS", "1800"))
FILTERS = {"rospy node": "py", "nodelet": "cpp"}


class Counts:
    def __init__(self, ns):
        self.received, self.diagnostics = 0, {}
        rospy.Subscriber("/%s/cloud_out" % ns, rospy.AnyMsg, self._on_cloud)  # counted, not deserialized
        self.name = "%s/body_filter: body_filter" % ns
        rospy.Subscriber("/diagnostics", DiagnosticArray, self._on_diagnostics)

    def _on_cloud(self, _msg):
        self.received += 1

    def _on_diagnostics(self, msg):
        for status in msg.status:
            if status.name.strip("/") == self.name:
                self.diagnostics = {kv.key: kv.value for kv in status.values}


def main():
    cloud, box = load_cloud(Path(sys.argv[1]))
    procs = Processes()
    try:
        procs.start("roscore", "-p", "11311")
        time.sleep(3.0)
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=body_filter", "__ns:=py",
                    "cloud_in:=/cloud_in", "aabb:=/aabb", "body_shapes:=/body_shapes")
        procs.start("rosrun", "nodelet", "nodelet", "manager", "__name:=manager", "__ns:=cpp")
        procs.start("rosrun", "nodelet", "nodelet", "load", "aabb_body_filter/BodyFilterNodelet", "/cpp/manager",
                    "__name:=body_filter", "__ns:=cpp", "cloud_in:=/cloud_in", "aabb:=/aabb",
                    "body_shapes:=/body_shapes")
        rospy.init_node("soak", disable_signals=True)
        tf = tf2_ros.StaticTransformBroadcaster()
        tf.sendTransform(static_transform(box))
        counts = {name: Counts(ns) for name, ns in FILTERS.items()}
        clouds = rospy.Publisher("/cloud_in", PointCloud2, queue_size=2)
        boxes = rospy.Publisher("/aabb", AABB, queue_size=10)
        shapes_pub = rospy.Publisher("/body_shapes", BodyShapes, queue_size=10)
        body = body_shapes(box)
        still = [(s.pose.position.x, s.pose.position.y) for s in body.shapes]
        pids = {"rospy node": node_pid("body_filter"), "nodelet": node_pid("manager")}
        time.sleep(3.0)

        stop = threading.Event()

        def publish_boxes():
            k = 0
            while not stop.is_set():
                msg = AABB()
                msg.header.frame_id, msg.header.stamp = "base_link", rospy.Time.now()
                shift = 0.2 * np.sin(k / 40.0)  # the body breathes: the robot moves
                body.header.stamp = msg.header.stamp
                for shape, (x, y) in zip(body.shapes, still):
                    shape.pose.position.x, shape.pose.position.y = x * (1 + shift), y * (1 + shift)
                shapes_pub.publish(body)
                msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z = (np.array(box["min"]) - shift).tolist()
                msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z = (np.subtract(box["max"], box["min"]) + 2 * shift).tolist()
                boxes.publish(msg)
                k += 1
                time.sleep(0.05)

        threading.Thread(target=publish_boxes, daemon=True).start()
        start, sent, memory = time.monotonic(), 0, {}  # {minute: {filter: MB}}
        marks = [1] + list(range(5, int(SECONDS // 60) + 1, 5))
        while time.monotonic() - start < SECONDS:
            cloud.header.stamp = rospy.Time.now() - rospy.Duration(0.02)
            clouds.publish(cloud)
            sent += 1
            if marks and time.monotonic() - start >= 60.0 * marks[0]:
                memory[marks.pop(0)] = {name: resident_mb(pid) for name, pid in pids.items()}
            time.sleep(max(0.0, start + sent / 10.0 - time.monotonic()))
        end = {name: resident_mb(pid) for name, pid in pids.items()}
        stop.set()
        time.sleep(3.0)  # the last clouds and two diagnostics periods
        print("soak: %.0f s, %d clouds sent at 10 Hz (2048x128 Ouster, 12.6 MB each)" % (SECONDS, sent))
        for name, c in counts.items():
            d = c.diagnostics
            drops = {k[len("dropped: "):]: int(v) for k, v in d.items() if k.startswith("dropped: ") and int(v)}
            cloud_drops = sum(v for k, v in drops.items() if k not in ("invalid_aabb", "future_aabb"))
            print("  %s: in %s, out %s, dropped %d %s -> in %s out + drops; received downstream %d; "
                  "resident memory %.1f MB at 1 min, %.1f MB at the end"
                  % (name, d.get("messages in"), d.get("messages out"), cloud_drops, drops,
                     "==" if int(d.get("messages in", -1)) == int(d.get("messages out", -2)) + cloud_drops else "!=",
                     c.received, memory.get(1, {}).get(name, float("nan")), end[name]))
            print("    resident memory (MB) by minute: " +
                  ", ".join("%d: %.1f" % (minute, sample[name]) for minute, sample in sorted(memory.items())))
    finally:
        procs.stop()


if __name__ == "__main__":
    main()
