#!/usr/bin/python3
"""BodyFilterNodelet against a pcl_ros-style CropBox nodelet and the rospy body_filter, in one run:
the 2048x128 Ouster cloud (12.6 MB) at 10 Hz, published by pointer inside one nodelet manager, one
filter at a time, in ROUNDS rounds (the machine's speed swings from one minute to the next: each
filter sees the same swings). Reports each filter's latency (stamp to arrival at a sink nodelet in the same
manager) and CPU share of one core (the manager's CPU over that of a phase with no filter). The two
body filters get the package's default body: the 30 exact shapes of bench_body_filter on body_shapes
at 20 Hz (and the ray test, on by default); the pcl_ros-style one crops their bounding box."""
import re
import statistics
import sys
import threading
import time
from pathlib import Path

import rospy
import tf2_ros

from aabb_body_filter.msg import BodyShapes
from bench_body_filter import body_shapes, load_cloud, static_transform
from ros_processes import Processes, cpu_seconds, node_pid

ROUNDS = 4
SECONDS = 2.5  # per filter and round
PHASES = {"idle": "/bench/in_idle", "nodelet": "/bench/in_nodelet", "pcl_ros-style": "/bench/in_pcl",
          "rospy node": "/bench/in_rospy"}
OUTPUTS = {"nodelet": "/bench/out_nodelet", "pcl_ros-style": "/bench/out_pcl", "rospy node": "/bench/out_rospy"}


def publish_body(box, stop):
    """The default body (exact shapes) at 20 Hz, stamped now, as aabb_publisher would."""
    pub = rospy.Publisher("/body_shapes", BodyShapes, queue_size=1)
    msg = body_shapes(box)
    while not stop.is_set():
        msg.header.stamp = rospy.Time.now()
        pub.publish(msg)
        time.sleep(0.05)


class CpuSampler(threading.Thread):
    def __init__(self, pids):
        super().__init__(daemon=True)
        self.pids, self.samples, self.running = pids, [], True

    def run(self):
        while self.running:
            self.samples.append((time.time(), {k: cpu_seconds(p) for k, p in self.pids.items()}))
            time.sleep(0.25)

    def share(self, name, spans):
        """CPU s per s over the spans [(start, end)], each but its first second."""
        cpu = seconds = 0.0
        for start, end in spans:
            inside = [(t, c[name]) for t, c in self.samples if start + 1.0 <= t <= end]
            cpu, seconds = cpu + inside[-1][1] - inside[0][1], seconds + inside[-1][0] - inside[0][0]
        return cpu / seconds


def main(results, log):
    _, box = load_cloud(Path(results))
    procs = Processes()
    stop = threading.Event()
    try:
        procs.start("roscore", "-p", "11311")
        time.sleep(3.0)
        rospy.init_node("nodelet_bench", disable_signals=True)
        tf = tf2_ros.StaticTransformBroadcaster()
        tf.sendTransform(static_transform(box))
        rospy.set_param("/source/phases", [topic for _ in range(ROUNDS) for topic in PHASES.values()])
        rospy.set_param("/source/seconds", SECONDS)
        rospy.set_param("/sink/topics", list(OUTPUTS.values()))
        procs.start("rosrun", "nodelet", "nodelet", "manager", "__name:=bench_manager", log=log)
        procs.start("rosrun", "aabb_body_filter", "body_filter", "__name:=rospy_filter",
                    "cloud_in:=/bench/in_rospy", "cloud_out:=/bench/out_rospy")
        load = ["rosrun", "nodelet", "nodelet", "load"]
        procs.start(*load, "aabb_body_filter/BodyFilterNodelet", "bench_manager", "__name:=filter",
                    "cloud_in:=/bench/in_nodelet", "cloud_out:=/bench/out_nodelet")
        procs.start(*load, "aabb_body_filter/bench/PclCropBox", "bench_manager", "__name:=pcl_crop",
                    "cloud_in:=/bench/in_pcl", "cloud_out:=/bench/out_pcl")
        procs.start(*load, "aabb_body_filter/bench/LatencySink", "bench_manager", "__name:=sink")
        threading.Thread(target=publish_body, args=(box, stop), daemon=True).start()
        time.sleep(2.0)
        procs.start(*load, "aabb_body_filter/bench/CloudSource", "bench_manager", "__name:=source")
        pids = {"manager": node_pid("bench_manager"), "rospy": node_pid("rospy_filter")}
        sampler = CpuSampler(pids)
        sampler.start()
        time.sleep(3.0 + SECONDS * len(PHASES) * ROUNDS + 4.0)  # the sink reports a phase 2 s after its last cloud
        sampler.running = False
    finally:
        stop.set()
        procs.stop()
    text = Path(log).read_text()  # complete once the manager has exited
    spans = {}  # topic: [(start, end)] of its phases, in order
    for topic, edge, t in re.findall(r"BENCH_PHASE (\S+) (start|end) ([0-9.]+)", text):
        if edge == "start":
            spans.setdefault(topic, []).append((float(t), None))
        else:
            spans[topic][-1] = (spans[topic][-1][0], float(t))
    rounds = {}  # topic: [(clouds, median ms, p95 ms)], one per round (the sink reports each once it goes quiet)
    for topic, n, med, p95 in re.findall(r"BENCH_LATENCY (\S+) count (\d+) median_ms ([0-9.]+) p95_ms ([0-9.]+)", text):
        rounds.setdefault(topic, []).append((int(n), float(med), float(p95)))

    def cpu(name, proc="manager"):
        return sampler.share(proc, spans[PHASES[name]])

    idle = cpu("idle")
    print("cloud 2048x128 Ouster (12.6 MB) at 10 Hz inside one nodelet manager, %d rounds of %.1f s per filter; the "
          "body filters with 30 exact shapes and the ray test, pcl_ros-style with their bounding box" % (ROUNDS, SECONDS))
    medians = {}
    for name, topic in OUTPUTS.items():
        got = rounds.get(topic, [])
        share = cpu(name) - idle + (cpu(name, "rospy") if name == "rospy node" else 0.0)
        medians[name] = [med for _, med, _ in got]
        print("  %-14s: %3d clouds, latency median of the rounds' %6.2f ms (rounds %s), p95 %6.2f ms, CPU %4.1f%% of "
              "one core" % (name, sum(n for n, _, _ in got), statistics.median(medians[name] or [float("nan")]),
                            ", ".join("%.1f" % m for m in medians[name]), max((p for _, _, p in got), default=float("nan")),
                            100 * share))
    ratios = [a / b for a, b in zip(medians["nodelet"], medians["pcl_ros-style"])]
    print("  nodelet latency / pcl_ros-style latency, round by round: %s; median %.2f"
          % (", ".join("%.2f" % r for r in ratios), statistics.median(ratios or [float("nan")])))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
