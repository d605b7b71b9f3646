#!/usr/bin/python3
"""filter_bag against a plain copy of the same bag with the same rosbag API (raw read, raw write), in
the same run: 100 Ouster 2048x128 clouds at 10 Hz (the cloud bench_core wrote, 12.6 MB each) with tf
and joint states at 100 Hz. Each runs as a process of its own, as a user runs them (interpreter and
imports included), in turn for ROUNDS rounds. Reports each one's best and median time, the ratio of
the best, and how much faster than real time filter_bag is."""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import rosbag
import rospy
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

from bench_body_filter import load_cloud, static_transform

CLOUDS, CLOUD_RATE, TF_RATE = 100, 10.0, 100.0
# the disk's write-back makes one run of either take up to twice its best here
ROUNDS = 3
HERE = Path(__file__).resolve().parent
FILTER_BAG = HERE.parent / "scripts" / "filter_bag"


def robot_urdf(box):
    """A body whose box is the benchmark's (tolerance 0 in the run) and a small flag that moves inside it."""
    lo, hi = np.array(box["min"]), np.array(box["max"])
    centre, size = (lo + hi) / 2, hi - lo
    return f"""<robot name="bench"><link name="base_link"><collision><origin xyz="{' '.join(map(str, centre))}"/>
      <geometry><box size="{' '.join(map(str, size))}"/></geometry></collision></link>
      <link name="flag"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
      <joint name="flag_joint" type="floating"><parent link="base_link"/><child link="flag"/></joint></robot>"""


def write_bag(path, cloud, box):
    start = 1000.0
    lidar = static_transform(box)
    centre = (np.array(box["min"]) + np.array(box["max"])) / 2
    with rosbag.Bag(path, "w") as bag:
        t0 = rospy.Time.from_sec(start)
        lidar.header.stamp = t0
        bag.write("/tf_static", TFMessage([lidar]), t0)
        for k in range(int(CLOUDS / CLOUD_RATE * TF_RATE)):
            t = rospy.Time.from_sec(start + k / TF_RATE)
            flag = static_transform(box)
            flag.header.frame_id, flag.child_frame_id, flag.header.stamp = "base_link", "flag", t
            flag.transform.translation.x, flag.transform.translation.y, flag.transform.translation.z = centre
            flag.transform.rotation.x = flag.transform.rotation.y = flag.transform.rotation.z = 0.0
            flag.transform.rotation.w = 1.0
            flag.transform.translation.z += 0.05 * np.sin(k / 10.0)
            bag.write("/tf", TFMessage([flag]), t)
            bag.write("/joint_states", JointState(header=rospy.Header(stamp=t), name=["flag_joint"],
                                                  position=[float(k)]), t)
        for k in range(CLOUDS):
            t = rospy.Time.from_sec(start + k / CLOUD_RATE + 0.005)
            cloud.header.stamp = t
            bag.write("/ouster/points", cloud, t)


def main(folder):
    cloud, box = load_cloud(Path(folder))
    work = tempfile.mkdtemp(dir=folder)
    paths = {name: os.path.join(work, name) for name in ("in.bag", "copy.bag", "filtered.bag", "robot.urdf",
                                                         "params.yaml", "report.json")}
    write_bag(paths["in.bag"], cloud, box)
    Path(paths["robot.urdf"]).write_text(robot_urdf(box))
    Path(paths["params.yaml"]).write_text("tolerance: [0.0, 0.0, 0.0]\n")
    runs = {"copy": [sys.executable, str(HERE / "copy_bag.py"), paths["in.bag"], paths["copy.bag"]],
            "filter_bag": [sys.executable, str(FILTER_BAG), paths["in.bag"], paths["filtered.bag"], "--urdf",
                           paths["robot.urdf"], "--params", paths["params.yaml"], "--report", paths["report.json"],
                           "--quiet"]}
    times = {name: [] for name in runs}
    for _ in range(ROUNDS):  # in turn, so that neither has the page cache to itself
        for name, command in runs.items():
            for out in ("copy.bag", "filtered.bag"):  # each writes a new file, as a user's run does
                if os.path.exists(paths[out]):
                    os.unlink(paths[out])
            # each starts with no dirty pages: else the one that runs second pays for the first's write-back
            os.sync()
            started = time.perf_counter()
            subprocess.run(command, check=True)
            times[name].append(time.perf_counter() - started)
    copy_s, filter_s = min(times["copy"]), min(times["filter_bag"])
    report = json.loads(Path(paths["report.json"]).read_text())["topics"]["/ouster/points"]
    size_mb = os.path.getsize(paths["in.bag"]) / 1e6
    recording = CLOUDS / CLOUD_RATE
    print("bag: %d Ouster 2048x128 clouds at %.0f Hz + tf and joint states at %.0f Hz, %.0f MB, %.0f s of recording"
          % (CLOUDS, CLOUD_RATE, TF_RATE, size_mb, recording))
    print("  plain copy (rosbag raw read + raw write): best %.2f s, median %.2f s of %d"
          % (copy_s, statistics.median(times["copy"]), ROUNDS))
    print("  filter_bag                              : best %.2f s, median %.2f s = %.2fx the copy (best over best),"
          " %.1fx faster than real time" % (filter_s, statistics.median(times["filter_bag"]), filter_s / copy_s,
                                            recording / filter_s))
    dropped = ", ".join("%s %s" % (k[len("dropped: "):], v) for k, v in report.items()
                        if k.startswith("dropped: ") and v != "0")
    print("  clouds in %s, out %s (dropped: %s); points in %s, out %s"
          % (report["messages in"], report["messages out"], dropped or "none", report["points or beams in"],
             report["points or beams out"]))
    if dropped == "no_aabb 1":
        print("  (the first cloud, 5 ms into the bag, comes before aabb_publisher's first box, as it would live)")
    shutil.rmtree(work)


if __name__ == "__main__":
    main(sys.argv[1])
