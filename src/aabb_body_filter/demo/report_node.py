"""demo_report: scores body_filter on the simulated lidar, then writes a report and a picture.

Pairs each raw cloud (`points`), its truth (`robot_hits`) and its filtered cloud (`points_filtered`)
by stamp; after `~duration` seconds of filtered clouds it prints the report, writes report.txt,
report.json and demo.png into `~output_dir`, and shuts down."""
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
from sensor_msgs.msg import PointCloud2

from aabb_body_filter import _core
from aabb_body_filter.msg import AABB

from .lidar_sim import ROBOT
from .score import Score
from ..node_support import CLOUD_BUFF_SIZE, private_params
from ..ros_conversions import aabb_min_size, transform_matrix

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
        self.boxes = []
        self.drops = {}
        self.first = None
        self.last = None
        self.done = False
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        tf2_ros.TransformListener(self.buffer)
        rospy.Subscriber("points", PointCloud2, self.on_raw, queue_size=5, buff_size=CLOUD_BUFF_SIZE)
        rospy.Subscriber("robot_hits", PointCloud2, self.on_truth, queue_size=5)
        rospy.Subscriber("points_filtered", PointCloud2, self.on_filtered, queue_size=5, buff_size=CLOUD_BUFF_SIZE)
        rospy.Subscriber("aabb", AABB, self.on_aabb, queue_size=50)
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

    def on_aabb(self, aabb):
        with self.lock:
            self.boxes = (self.boxes + [aabb])[-200:]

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

    def draw(self, path):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Rectangle

        raw, truth, out = self.last
        t = transform_matrix(self.buffer.lookup_transform(self.base, raw.header.frame_id, raw.header.stamp,
                                                          rospy.Duration(1.0)).transform)
        with self.lock:
            boxes = [b for b in self.boxes if b.header.stamp <= raw.header.stamp] or self.boxes[:1]
        lo, size = aabb_min_size(boxes[-1])
        hi = lo + size

        def in_base(cloud):
            xyz = organized_xyz(cloud).reshape(-1, 3)
            return xyz @ t[:3, :3].T + t[:3, 3]

        raw_b, out_b = in_base(raw), in_base(out)
        robot = truth.reshape(-1) == ROBOT
        fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
        views = [((0, 1), "top view (x, y)", (-2.0, 2.0), (-2.0, 2.0)), ((0, 2), "side view (x, z)", (-2.0, 2.0), (-0.3, 1.0))]
        for row, ((i, j), title, xlim, ylim) in enumerate(views):
            for col, (pts, label) in enumerate([(raw_b, "raw cloud"), (out_b, "filtered cloud")]):
                ax = axes[row, col]
                env = ~robot if col == 0 else np.ones(len(pts), bool)
                ax.scatter(pts[env, i], pts[env, j], s=0.3, c="0.45", label="environment")
                if col == 0:
                    ax.scatter(pts[robot, i], pts[robot, j], s=1.0, c="red", label="robot returns (truth)")
                else:
                    left = robot & np.isfinite(pts).all(axis=1)
                    ax.scatter(pts[left, i], pts[left, j], s=4.0, c="red", label="robot returns left: %d" % left.sum())
                ax.add_patch(Rectangle((lo[i], lo[j]), hi[i] - lo[i], hi[j] - lo[j], fill=True, alpha=0.25,
                                       color="orange", label="AABB"))
                ax.set_xlim(*xlim)
                ax.set_ylim(*ylim)
                ax.set_aspect("equal")
                ax.set_title("%s, %s" % (label, title))
                ax.legend(loc="upper right", fontsize=8, markerscale=6)
        fig.suptitle("aabb_body_filter on a walking hexapod: frame %s, base_link" % raw.header.frame_id)
        fig.tight_layout()
        fig.savefig(path, dpi=90)
        plt.close(fig)


def main():
    rospy.init_node("demo_report")
    try:
        DemoReport()
    except ValueError as exc:
        rospy.logfatal("demo_report: %s" % exc)
        sys.exit(1)
    rospy.spin()
