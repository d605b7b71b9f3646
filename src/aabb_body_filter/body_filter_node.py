"""body_filter: removes the points inside the robot's AABB(s) from each cloud."""
import sys
import threading
import time

import diagnostic_msgs.msg
import diagnostic_updater
import numpy as np
import rospy
import tf2_ros
from sensor_msgs.msg import LaserScan, PointCloud2, PointField

from aabb_body_filter import _core
from aabb_body_filter.msg import AABB

from .filter_config import Config
from .filter_stats import FilterStats
from .malloc_tuning import keep_freed_memory
from .ros_conversions import (aabb_corners, aabb_problem, cloud_layout, cloud_like, scan_like, scan_problem,
                              transform_matrix)


LOG_PERIOD = 5.0  # seconds between two warnings of the same kind


class BodyFilter:
    def __init__(self, config, tf_buffer):
        self.config = config
        self.buffer = tf_buffer
        self.stats = FilterStats()
        self.last_warning = {}
        self.history = _core.BoxHistory(keep_ns=int(config.aabb_history * 1e9))
        self.history_lock = threading.Lock()
        self.pub = rospy.Publisher("cloud_out", PointCloud2, queue_size=2)
        self.removed_pub = rospy.Publisher("cloud_removed", PointCloud2, queue_size=2) \
            if config.publish_removed else None
        rospy.Subscriber("aabb", AABB, self.on_aabb, queue_size=100)
        # buff_size above the largest cloud, or rospy cannot drop old clouds (queue_size) in time.
        rospy.Subscriber("cloud_in", PointCloud2, self.on_cloud, queue_size=config.queue_size, buff_size=2 ** 26)
        self.scan_pub = rospy.Publisher("scan_out", LaserScan, queue_size=2)
        self.scan_removed_pub = rospy.Publisher("scan_removed", LaserScan, queue_size=2) \
            if config.publish_removed else None
        rospy.Subscriber("scan_in", LaserScan, self.on_scan, queue_size=config.queue_size)

    def on_aabb(self, msg):
        problem = aabb_problem(msg)
        if problem:
            self.stats.dropped("invalid_aabb")
            self.warn("invalid_aabb", "body_filter: ignoring invalid AABB: %s" % problem)
            return
        lo, hi = aabb_corners(msg)
        with self.history_lock:
            self.history.add(_core.StampedBox(stamp_ns=msg.header.stamp.to_nsec(), frame_id=msg.header.frame_id,
                                              min=lo, max=hi))

    def sweep_span_ns(self, cloud, layout):
        """The sweep's [start, end] in ns: from ~time_field when the cloud has it, else ~scan_duration."""
        t = cloud.header.stamp.to_nsec()
        field = self.config.time_field
        datatype = next((f.datatype for f in cloud.fields if f.name == field), None) if field else None
        if datatype is not None:
            span = _core.field_range(data=cloud.data, **layout, name=field)
            if span is not None:
                scale = 1.0 if datatype <= PointField.UINT32 else 1e9  # integer offsets are ns, floating ones s
                return t + int(round(span[0] * scale)), t + int(round(span[1] * scale))
        elif field:
            self.warn("time_field", "body_filter: the cloud has no '%s' field; using ~scan_duration" % field)
        duration = int(self.config.scan_duration * 1e9)
        return (t, t + duration) if self.config.sweep_stamp == "start" else (t - duration, t)

    def boxes_for(self, cloud, layout):
        """Core boxes (box <- cloud) for the cloud's sweep, or (None, drop reason, message)."""
        try:
            start, end = self.sweep_span_ns(cloud, layout)
        except ValueError as exc:
            return None, "malformed_cloud", "malformed cloud: %s" % exc
        selected, reason, why = self.select(start, end)
        if selected is None:
            return None, reason, why
        boxes, transforms = [], {}
        for aabb in selected:
            # The lidar may move during the sweep too: pose each box at its own time within the
            # sweep (the last box before the sweep at its start).
            when = min(max(aabb.stamp_ns, start), end)
            key = (aabb.frame_id, when)
            try:
                if key not in transforms:
                    transforms[key] = self.lookup(aabb.frame_id, cloud.header.frame_id, when)
                boxes.append(_core.Box(min=aabb.min, max=aabb.max, box_from_cloud=transforms[key]))
            except (tf2_ros.TransformException, ValueError) as exc:  # ValueError: not a rigid motion
                return None, "tf", "no usable transform %s <- %s at %.3f: %s" % (
                    aabb.frame_id, cloud.header.frame_id, when * 1e-9, exc)
        return boxes, None, None

    def on_cloud(self, cloud):
        self.stats.cloud_in()
        started = time.perf_counter()
        layout = cloud_layout(cloud)
        boxes, reason, why = self.boxes_for(cloud, layout)
        if boxes is None:
            self.no_boxes(reason, why, "cloud", lambda: self.pub.publish(cloud))
            return
        try:
            result = _core.crop(data=cloud.data, **layout, boxes=boxes, invert=self.config.invert,
                                keep_organized=self.config.keep_organized,
                                return_removed=self.removed_pub is not None)
        except ValueError as exc:
            self.drop("malformed_cloud", "malformed cloud: %s" % exc)
            return
        out = cloud_like(cloud, PointCloud2, result["data"], result["width"], result["height"], result["row_step"],
                         result["is_dense"])
        points_in = cloud.width * cloud.height
        points_out = points_in - result["removed_count"] if result["height"] > 1 else result["width"]
        self.stats.filtered(points_in, points_out, time.perf_counter() - started)
        self.pub.publish(out)
        if self.removed_pub is not None:
            removed = result["removed_count"]
            self.removed_pub.publish(cloud_like(cloud, PointCloud2, result["removed_data"], removed, 1,
                                                removed * cloud.point_step, False))

    def select(self, start, end):
        """The stored boxes for [start, end] ns, or (None, reason, why)."""
        with self.history_lock:
            selected, problem = self.history.select(start, end, int(self.config.max_aabb_age * 1e9))
        if problem:
            what = "no AABB received yet" if problem == "no_aabb" else \
                "no AABB within %.3f s of the sweep" % self.config.max_aabb_age
            return None, problem, what
        return selected, None, None

    def lookup(self, box_frame, sensor_frame, ns):
        """box <- sensor at a time in ns as a 4x4 matrix; raises tf2_ros.TransformException."""
        when = rospy.Time(*divmod(ns, 10 ** 9))
        t = self.buffer.lookup_transform(box_frame, sensor_frame, when, rospy.Duration(self.config.tf_timeout))
        return transform_matrix(t.transform)

    def on_scan(self, scan):
        self.stats.cloud_in()
        started = time.perf_counter()
        problem = scan_problem(scan)
        if problem:
            self.drop("malformed_scan", "malformed scan: %s" % problem, "scan")
            return
        n = len(scan.ranges)
        first = scan.header.stamp.to_nsec()
        last = first + int(round(max(n - 1, 0) * scan.time_increment * 1e9))
        selected, reason, why = self.select(min(first, last), max(first, last))
        if selected is None:
            self.no_boxes(reason, why, "scan", lambda: self.scan_pub.publish(scan))
            return
        boxes, transforms = [], {}
        try:
            for aabb in selected:
                if aabb.frame_id not in transforms:
                    at_first = self.lookup(aabb.frame_id, scan.header.frame_id, first)
                    at_last = at_first if last == first else self.lookup(aabb.frame_id, scan.header.frame_id, last)
                    transforms[aabb.frame_id] = at_first, at_last
                at_first, at_last = transforms[aabb.frame_id]
                boxes.append(_core.ScanBox(min=aabb.min, max=aabb.max, box_from_scan_first=at_first,
                                           box_from_scan_last=at_last))
        except (tf2_ros.TransformException, ValueError) as exc:
            self.drop("tf", "no usable transform for the scan in %s: %s" % (scan.header.frame_id, exc), "scan")
            return
        removed_value = float(self.config.scan_removed_value)
        try:
            ranges, removed, count = _core.filter_scan(
                ranges=scan.ranges, angle_min=scan.angle_min, angle_increment=scan.angle_increment,
                range_min=scan.range_min, range_max=scan.range_max, boxes=boxes, removed_value=removed_value)
        except ValueError as exc:
            self.drop("malformed_scan", "malformed scan: %s" % exc, "scan")
            return
        self.stats.filtered(n, n - count, time.perf_counter() - started)
        self.scan_pub.publish(scan_like(scan, LaserScan, ranges.tolist()))
        if self.scan_removed_pub is not None:
            only_removed = np.where(removed, np.asarray(scan.ranges, np.float32), np.float32("nan"))
            self.scan_removed_pub.publish(scan_like(scan, LaserScan, only_removed.tolist()))

    def no_boxes(self, reason, why, kind, pass_through):
        """No usable box: pass the message on unfiltered if the user chose so (and say it), else drop it."""
        if reason in ("no_aabb", "stale_aabb") and self.config.on_missing_aabb == "pass":
            self.warn("passed", "body_filter: %s; passing the %s through UNFILTERED (~on_missing_aabb: pass)"
                      % (why, kind))
            self.stats.passed()
            pass_through()
        else:
            self.drop(reason, why, kind)

    def drop(self, reason, why, kind="cloud"):
        self.stats.dropped(reason)
        self.warn(reason, "body_filter: dropping %s (%s): %s" % (kind, reason, why))

    def warn(self, reason, text):
        """At most one warning per reason every LOG_PERIOD seconds, so no fault hides another."""
        now = time.monotonic()
        if now - self.last_warning.get(reason, -LOG_PERIOD) >= LOG_PERIOD:
            self.last_warning[reason] = now
            rospy.logwarn(text)

    def diagnose(self, status):
        values = self.stats.report()
        drops = sum(v for k, v in values.items() if k.startswith("dropped"))
        if values["clouds passed unfiltered"]:
            status.summary(diagnostic_msgs.msg.DiagnosticStatus.WARN, "clouds passed through unfiltered")
        elif drops:
            status.summary(diagnostic_msgs.msg.DiagnosticStatus.WARN, "%d clouds dropped" % drops)
        else:
            status.summary(diagnostic_msgs.msg.DiagnosticStatus.OK, "filtering")
        for key, value in values.items():
            status.add(key, "%.3f" % value if isinstance(value, float) else str(value))
        return status


def main():
    rospy.init_node("body_filter")
    try:
        config = Config.from_params()
    except (ValueError, TypeError) as exc:
        rospy.logfatal("body_filter: %s" % exc)
        sys.exit(1)
    rospy.loginfo("body_filter: %s" % config.describe())
    keep_freed_memory()
    tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(10.0))
    tf2_ros.TransformListener(tf_buffer)
    node = BodyFilter(config, tf_buffer)
    updater = diagnostic_updater.Updater()
    updater.setHardwareID("aabb_body_filter")
    updater.add("body_filter", node.diagnose)
    rospy.Timer(rospy.Duration(1.0), lambda _event: updater.update())
    rospy.spin()
