#!/usr/bin/python3
"""body_filter against a plain rospy relay, in the same run on one roscore: the 2048x128 Ouster
cloud (12.6 MB) at 10 Hz through each. Reports the latency each adds per cloud, what body_filter
adds over the relay as a ratio of the core's own time on that cloud, and the CPU share of each; and
body_filter with the same body as 30 per-link boxes (AABBArray) and as 30 exact shapes (BodyShapes)
against it with one box; and the 30 exact shapes with the ray test (~shadow_test, on by default)
against them without it."""
import json
import statistics
import sys
import threading
import time
import types
from pathlib import Path

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import PointCloud2, PointField

from aabb_body_filter import _core, _mesh
from aabb_body_filter.msg import AABB, AABBArray, BodyShapes
from aabb_body_filter.node_support import CLOUD_BUFF_SIZE
from aabb_body_filter.ros_conversions import body_shapes_writer, link_boxes_writer
from ros_processes import Processes, cpu_seconds, node_pid, resident_mb

CLOUDS = 100
RATE = 10.0


def load_cloud(folder):
    figures = json.loads((folder / "core.json").read_text())
    name = "ouster_os1_128_2048x128_organized"
    layout, box = figures[name]["layout"], figures["box"]
    msg = PointCloud2()
    msg.header.frame_id = "lidar_link"
    msg.fields = [PointField(name=n, offset=o, datatype=d, count=c) for n, o, d, c in layout["fields"]]
    msg.width, msg.height = layout["width"], layout["height"]
    msg.point_step, msg.row_step = layout["point_step"], layout["row_step"]
    msg.is_dense = True
    msg.data = (folder / (name + ".bin")).read_bytes()
    return msg, box


def static_transform(box):
    """lidar_link in base_link such that the benchmark box (given box <- lidar) sits in base_link."""
    m = np.array(box["box_from_cloud"]).reshape(4, 4)
    t = TransformStamped()
    t.header.frame_id, t.child_frame_id = "base_link", "lidar_link"
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = m[:3, 3]
    r = m[:3, :3]
    w = np.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    t.transform.rotation.x = (r[2, 1] - r[1, 2]) / (4 * w)
    t.transform.rotation.y = (r[0, 2] - r[2, 0]) / (4 * w)
    t.transform.rotation.z = (r[1, 0] - r[0, 1]) / (4 * w)
    t.transform.rotation.w = w
    q = t.transform.rotation
    n = np.sqrt(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2)  # the matrix was rounded when written
    q.x, q.y, q.z, q.w = q.x / n, q.y / n, q.z / n, q.w / n
    return t


def body_link_boxes(box):
    """The benchmark box as 30 link boxes (as bench/lidar_clouds.hpp's bodyLinkBoxes): a 5 x 3 x 2
    grid of boxes, each turned a little about its centre. (mins, sizes, positions, quaternions x y z w,
    paddings: none)."""
    lo, hi = np.array(box["min"]), np.array(box["max"])
    cell = (hi - lo) / [5, 3, 2]
    axis = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    cells = np.array(list(np.ndindex(5, 3, 2)), float)
    angles = 0.1 * cells.sum(axis=1)
    quaternions = np.column_stack([np.outer(np.sin(angles / 2), axis), np.cos(angles / 2)])
    half = 0.45 * cell
    return np.tile(-half, (30, 1)), np.tile(2 * half, (30, 1)), lo + cell * (cells + 0.5), quaternions, np.zeros(30)


def body_shapes(box):
    """The benchmark box as 30 exact shapes in the same grid (as lidar_clouds.hpp's bodyShapes): cylinders,
    spheres, 30-sided prisms (hulls) and boxes in turn, as BodyShapes wants them."""
    _, sizes, positions, quaternions, _ = body_link_boxes(box)
    half = sizes[0] / 2
    r = min(half[0], half[1])
    angles = 2 * np.pi * np.arange(30) / 30
    prism = np.vstack([np.column_stack([np.cos(angles), np.sin(angles), np.zeros(30), np.full(30, r)]),
                       [[0, 0, 1, half[2]], [0, 0, -1, half[2]]]])
    vertices, triangles = _mesh.polytope(prism, 0.0)
    none, no_triangles = np.zeros((0, 3)), np.zeros((0, 3), np.uint32)
    kinds = [(_core.PartShape.CYLINDER, [2 * half[2], r], none, no_triangles),
             (_core.PartShape.SPHERE, [float(half.min())], none, no_triangles),
             (_core.PartShape.HULL, [], vertices, triangles),
             (_core.PartShape.BOX, list(2 * half), none, no_triangles)]
    shapes = types.SimpleNamespace(links=["link%d" % i for i in range(30)], kinds=[], dimensions=[], vertices=[],
                                   triangles=[], paddings=[0.0] * 30)
    for i in range(30):
        kind, dimensions, v, t = kinds[i % 4]
        shapes.kinds.append(kind)
        shapes.dimensions.append(dimensions)
        shapes.vertices.append(v)
        shapes.triangles.append(t)
    return BodyShapes().deserialize(body_shapes_writer(shapes).serialize("base_link", 0, 0, positions, quaternions))


class Probe:
    """Publishes the cloud and records when each stamp comes back on each output topic."""

    def __init__(self, outputs):
        self.sent, self.got = {}, {name: {} for name in outputs}
        self.lock = threading.Lock()
        for name in outputs:
            rospy.Subscriber(name, PointCloud2, self.on_out, callback_args=name, queue_size=5, buff_size=CLOUD_BUFF_SIZE)

    def on_out(self, msg, name):
        now = time.monotonic()
        with self.lock:
            self.got[name][msg.header.stamp] = now

    def latencies(self, name):
        with self.lock:
            return [self.got[name][s] - t for s, t in self.sent.items() if s in self.got[name]]


def main():
    cloud, box = load_cloud(Path(sys.argv[1]))
    core_s = statistics.median(timeit_core(cloud, box) for _ in range(20))
    procs = Processes()
    try:
        procs.start("roscore", "-p", "11311")
        time.sleep(3.0)
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=filter_bench",
                    "cloud_in:=/bench/to_filter", "cloud_out:=/bench/filtered")
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=links_bench",
                    "cloud_in:=/bench/to_links", "cloud_out:=/bench/links_filtered")
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=shapes_bench",
                    "cloud_in:=/bench/to_shapes", "cloud_out:=/bench/shapes_filtered", "body_shapes:=/bench/body_shapes")
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=no_ray_bench", "_shadow_test:=false",
                    "cloud_in:=/bench/to_no_ray", "cloud_out:=/bench/no_ray_filtered", "body_shapes:=/bench/body_shapes")
        procs.start("/usr/bin/python3", str(Path(__file__).parent / "relay.py"), "__name:=relay_bench",
                    "cloud_in:=/bench/to_relay", "cloud_out:=/bench/relayed")
        rospy.init_node("body_filter_bench", disable_signals=True)
        tf = tf2_ros.StaticTransformBroadcaster()
        tf.sendTransform(static_transform(box))
        probe = Probe(["/bench/filtered", "/bench/relayed", "/bench/links_filtered", "/bench/shapes_filtered",
                       "/bench/no_ray_filtered"])
        diagnostics = {}
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: diagnostics.update(
            {kv.key: kv.value for st in m.status if "filter_bench" in st.name for kv in st.values}))
        inputs = {"relay": rospy.Publisher("/bench/to_relay", PointCloud2, queue_size=1),
                  "body_filter": rospy.Publisher("/bench/to_filter", PointCloud2, queue_size=1),
                  "link boxes": rospy.Publisher("/bench/to_links", PointCloud2, queue_size=1),
                  "exact shapes": rospy.Publisher("/bench/to_shapes", PointCloud2, queue_size=1),
                  "no ray test": rospy.Publisher("/bench/to_no_ray", PointCloud2, queue_size=1)}
        boxes = rospy.Publisher("/aabb", AABB, queue_size=10)
        link_boxes = rospy.Publisher("/aabb_links", AABBArray, queue_size=10)
        shape_boxes = rospy.Publisher("/bench/body_shapes", BodyShapes, queue_size=10)
        pids = {"body_filter": node_pid("filter_bench"), "relay": node_pid("relay_bench"),
                "link boxes": node_pid("links_bench"), "exact shapes": node_pid("shapes_bench"),
                "no ray test": node_pid("no_ray_bench")}
        while any(p.get_num_connections() < 1 for p in list(inputs.values()) + [boxes, link_boxes, shape_boxes]):
            time.sleep(0.1)
        time.sleep(1.0)
        aabb = AABB()
        aabb.header.frame_id = "base_link"
        aabb.aabb_min.x, aabb.aabb_min.y, aabb.aabb_min.z = box["min"]
        aabb.aabb_size.x, aabb.aabb_size.y, aabb.aabb_size.z = np.subtract(box["max"], box["min"])
        mins, sizes, positions, quaternions, paddings = body_link_boxes(box)
        links = AABBArray().deserialize(link_boxes_writer(["link%d" % i for i in range(30)], mins, sizes, paddings)
                                        .serialize("base_link", 0, 0, positions, quaternions))
        # One node at a time, so that none takes another's core.
        results = {name: run_phase(topic, pids[name], probe, inputs[name], *box_input)
                   for name, topic, box_input in (("relay", "/bench/relayed", (boxes, aabb, cloud)),
                                                  ("body_filter", "/bench/filtered", (boxes, aabb, cloud)),
                                                  ("link boxes", "/bench/links_filtered", (link_boxes, links, cloud)),
                                                  ("exact shapes", "/bench/shapes_filtered",
                                                   (shape_boxes, body_shapes(box), cloud)),
                                                  ("no ray test", "/bench/no_ray_filtered",
                                                   (shape_boxes, body_shapes(box), cloud)))}
        print("cloud 2048x128 Ouster (12.6 MB) at %.0f Hz, %d per node: core alone %.2f ms"
              % (RATE, CLOUDS, core_s * 1e3))
        for name, (received, median, cpu, rss) in results.items():
            print("  %-12s: %d received, median latency %.1f ms, CPU %.0f%% of one core, resident memory "
                  "%.0f MB after 10 clouds, %.0f MB after %d" % (name, received, median * 1e3, 100 * cpu, rss[0],
                                                                rss[1], CLOUDS))
        print("  body_filter's own callback (diagnostics): mean %s ms, max %s ms"
              % (diagnostics.get("mean processing time (ms)"), diagnostics.get("max processing time (ms)")))
        extra = results["body_filter"][1] - results["relay"][1]
        print("  body_filter adds %.1f ms over the relay = %.2fx the core's own time" % (extra * 1e3, extra / core_s))
        print("  with 30 per-link boxes instead of one box: median latency %.1f ms vs %.1f ms = %.2fx"
              % (results["link boxes"][1] * 1e3, results["body_filter"][1] * 1e3,
                 results["link boxes"][1] / results["body_filter"][1]))
        print("  with 30 exact shapes instead of one box: median latency %.1f ms vs %.1f ms = %.2fx"
              % (results["exact shapes"][1] * 1e3, results["body_filter"][1] * 1e3,
                 results["exact shapes"][1] / results["body_filter"][1]))
        print("  30 exact shapes, the ray test on vs off: median latency %.1f ms vs %.1f ms = %.2fx"
              % (results["exact shapes"][1] * 1e3, results["no ray test"][1] * 1e3,
                 results["exact shapes"][1] / results["no ray test"][1]))
    finally:
        procs.stop()


def run_phase(topic, pid, probe, clouds, boxes, aabb, cloud):
    """Publishes CLOUDS clouds at RATE, each with the box message `aabb` (AABB or AABBArray) at its
    stamp; returns (received, median latency s, CPU share, [RSS MB after 10 clouds, after all]) for one node."""
    probe.sent.clear()
    cpu0, t0 = cpu_seconds(pid), time.monotonic()
    rss = []
    for i in range(CLOUDS):
        if i == 10:
            rss.append(resident_mb(pid))
        stamp = rospy.Time.now()
        aabb.header.stamp = stamp
        boxes.publish(aabb)
        cloud.header.stamp = stamp
        probe.sent[stamp] = time.monotonic()
        clouds.publish(cloud)
        time.sleep(max(0.0, t0 + (i + 1) / RATE - time.monotonic()))
    time.sleep(1.0)
    cpu = (cpu_seconds(pid) - cpu0) / (time.monotonic() - t0)
    rss.append(resident_mb(pid))
    latencies = probe.latencies(topic)
    return len(latencies), statistics.median(latencies), cpu, rss


def timeit_core(cloud, box):
    b = _core.Box(min=box["min"], max=box["max"], box_from_cloud=np.array(box["box_from_cloud"]).reshape(4, 4))
    fields = [(f.name, f.offset, f.datatype, f.count) for f in cloud.fields]
    start = time.perf_counter()
    _core.crop(data=cloud.data, fields=fields, width=cloud.width, height=cloud.height, point_step=cloud.point_step,
               row_step=cloud.row_step, boxes=[b])
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
