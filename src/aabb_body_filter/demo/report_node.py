"""demo_report: scores body_filter on the simulated lidar, then writes a report and a picture.

Pairs each raw cloud (`points`), its truth (`robot_hits`) and its filtered cloud (`points_filtered`)
by stamp; after `~duration` seconds of filtered clouds it prints the report, writes report.txt,
report.json and demo.png into `~output_dir`, and shuts down. For rviz it publishes what the truth
calls veil, in each raw cloud (`~veil`) and left in its filtered cloud (`~veil_left`)."""
import json
import os
import sys
import threading
import time
from collections import OrderedDict

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

from aabb_body_filter import _core
from aabb_body_filter.msg import AABB, AABBArray, BodyShapes

from .lidar_sim import VEIL
from .picture import aabb_points, draw, link_box_points, shape_points
from .score import Score
from ..node_support import CLOUD_BUFF_SIZE, private_params
from ..ros_conversions import transform_matrix

def organized_xyz(cloud):
    """(height, width, 3) of a cloud with FLOAT32 x, y, z at offsets 0, 4, 8 (the simulator's layout)."""
    layout = np.dtype({"names": ["x", "y", "z"], "formats": ["<f4"] * 3, "offsets": [0, 4, 8],
                       "itemsize": cloud.point_step})
    pts = np.frombuffer(cloud.data, dtype=layout)
    xyz = np.stack([pts["x"], pts["y"], pts["z"]], axis=-1).astype(float)
    return xyz.reshape(cloud.height, cloud.width, 3)


class DemoReport:
    def __init__(self):
        p = private_params()
        self.duration = p.number("duration", 20.0, 1.0, 86400.0, "s")
        self.output_dir = os.path.abspath(p.text("output_dir", "demo_output", allow_empty=False))
        self.base = p.text("base_frame", "base_link", allow_empty=False)
        self.boxes_mode = p.choice("boxes", "shapes", [name.lower() for name in _core.Boxes.__members__])
        self.score = Score()
        self.lock = threading.Lock()
        self.pending = OrderedDict()  # stamp -> [raw, truth, receive time]
        self.bodies = {AABB: [], AABBArray: [], BodyShapes: []}  # the last 200 messages of each body model
        self.drops = {}
        self.first = None
        self.last = None
        self.done = False
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        tf2_ros.TransformListener(self.buffer)
        rospy.Subscriber("points", PointCloud2, self.on_raw, queue_size=5, buff_size=CLOUD_BUFF_SIZE)
        rospy.Subscriber("robot_hits", PointCloud2, self.on_truth, queue_size=5)
        rospy.Subscriber("points_filtered", PointCloud2, self.on_filtered, queue_size=5, buff_size=CLOUD_BUFF_SIZE)
        for topic, kind in (("aabb", AABB), ("aabb_links", AABBArray), ("body_shapes", BodyShapes)):
            rospy.Subscriber(topic, kind, self.on_body, callback_args=kind, queue_size=50)
        self.veil_pub = rospy.Publisher("~veil", PointCloud2, queue_size=2)
        self.veil_left_pub = rospy.Publisher("~veil_left", PointCloud2, queue_size=2)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=10)

    def entry(self, stamp):
        with self.lock:
            item = self.pending.setdefault(stamp, [None, None, None])
            while len(self.pending) > 20:
                self.pending.popitem(last=False)
            return item

    def on_raw(self, cloud):
        item = self.entry(cloud.header.stamp)
        item[0], item[2] = cloud, time.monotonic()

    def on_truth(self, truth):
        self.entry(truth.header.stamp)[1] = np.frombuffer(truth.data, dtype=np.uint8).reshape(
            truth.height, truth.width)  # 0 environment, 1 robot, 2 veil

    def on_body(self, msg, kind):
        with self.lock:
            self.bodies[kind] = (self.bodies[kind] + [msg])[-200:]

    def on_diagnostics(self, msg):
        for status in msg.status:
            if "body_filter" in status.name:
                self.drops = {kv.key[len("dropped: "):]: int(kv.value) for kv in status.values
                              if kv.key.startswith("dropped: ")}

    def on_filtered(self, cloud):
        received = time.monotonic()
        with self.lock:
            raw, truth, raw_received = self.pending.get(cloud.header.stamp, [None] * 3)
        if self.done or raw is None or truth is None:
            return
        self.score.add(organized_xyz(raw), truth, organized_xyz(cloud))
        self.score.latencies.append(received - raw_received)
        self.publish_veil(raw, truth, cloud)
        self.last = (raw, truth, cloud)
        self.first = self.first or received
        if received - self.first >= self.duration:
            self.done = True
            self.finish()

    def finish(self):
        summary = self.score.summary()
        summary.update({"dropped: %s" % k: v for k, v in sorted(self.drops.items())})
        os.makedirs(self.output_dir, exist_ok=True)
        lines = ["aabb_body_filter demo: %.0f s of simulated lidar on the walking hexapod, boxes: %s"
                 % (self.duration, self.boxes_mode)]
        lines += ["  %-34s %s" % (k, ("%.3g" % v) if isinstance(v, float) else v) for k, v in summary.items()]
        picture = os.path.join(self.output_dir, "demo.png")
        try:
            self.draw(picture)
            lines.append("  picture: %s" % picture)
        except Exception as exc:  # a picture must not cost the report
            rospy.logerr("demo_report: could not draw %s: %s" % (picture, exc))
        text = "\n".join(lines)
        with open(os.path.join(self.output_dir, "report.txt"), "w") as f:
            f.write(text + "\n")
        # report.json last: its presence says the run is complete
        with open(os.path.join(self.output_dir, "report.json"), "w") as f:
            json.dump(summary, f, indent=2)
        print(text, flush=True)
        rospy.signal_shutdown("demo finished")

    def publish_veil(self, raw, truth, out):
        veil = truth.reshape(-1) == VEIL
        for pub, cloud in ((self.veil_pub, raw), (self.veil_left_pub, out)):
            if pub.get_num_connections():
                xyz = organized_xyz(cloud).reshape(-1, 3)
                kept = veil & np.isfinite(xyz).all(axis=1)
                pub.publish(point_cloud2.create_cloud_xyz32(cloud.header, xyz[kept]))

    def body_parts(self, stamp):
        """The body model in use at `stamp` (the last message of ~boxes' kind before it), as point sets in
        the base frame, and its name."""
        kind, parts_of, name = {"shapes": (BodyShapes, lambda m: [shape_points(s) for s in m.shapes], "body shapes"),
                                "links": (AABBArray, lambda m: [link_box_points(b) for b in m.boxes], "link boxes"),
                                "robot": (AABB, lambda m: [aabb_points(m)], "AABB")}[self.boxes_mode]
        with self.lock:
            msgs = [m for m in self.bodies[kind] if m.header.stamp <= stamp] or self.bodies[kind][:1]
        return (parts_of(msgs[-1]) if msgs else []), name

    def draw(self, path):
        raw, truth, out = self.last
        t = transform_matrix(self.buffer.lookup_transform(self.base, raw.header.frame_id, raw.header.stamp,
                                                          rospy.Duration(1.0)).transform)

        def in_base(cloud):
            return organized_xyz(cloud).reshape(-1, 3) @ t[:3, :3].T + t[:3, 3]
        parts, model = self.body_parts(raw.header.stamp)
        draw(path, in_base(raw), in_base(out), truth.reshape(-1), parts, model, raw.header.frame_id)


def main():
    rospy.init_node("demo_report")
    try:
        DemoReport()
    except ValueError as exc:
        rospy.logfatal("demo_report: %s" % exc)
        sys.exit(1)
    rospy.spin()
