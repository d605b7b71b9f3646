#!/usr/bin/python3
"""The ray test on the demo's hexapod (ROS-free, FilterSession as the nodes run it): an Ouster-sized
2048x128 cloud cast by the simulator around the robot off its model, filtered with the exact body and
the package's defaults, with the ray test and with the containment alone. Its parts beside the
sensor (the head 2.5 cm under it, the trunk) make it costlier than bench_core's body sector."""
import os
import sys
import time

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
from body_scene import Scene, package_text  # noqa: E402

from aabb_body_filter.demo.gait import joint_positions  # noqa: E402

RUNS = 15


def filter_time(scene, publisher, **params):
    """The fastest of RUNS filter_cloud calls (s) of the scene's cloud."""
    session = scene.session(publisher, **params)
    planned = scene.planned_cloud(session)
    times = []
    for _ in range(RUNS):
        started = time.perf_counter()
        session.filter_cloud(*planned)
        times.append(time.perf_counter() - started)
    return min(times)


def main():
    urdf = package_text("urdf/hexapod.urdf")
    room = yaml.safe_load(package_text("config/demo_scene.yaml"))["scene"]
    publisher = dict(yaml.safe_load(package_text("config/hexapod.yaml")), boxes="shapes")
    scenes = [Scene(urdf, "lidar_link", joint_positions(t), room, seed=seed, width=2048, height=128)
              for t, seed in ((0.3, 3), (0.9, 9), (2.1, 7))]
    on = sum(filter_time(s, publisher) for s in scenes) / len(scenes)
    off = sum(filter_time(s, publisher, shadow_test=False) for s in scenes) / len(scenes)
    print("hexapod, 2048x128, exact body: %.2f ms with the ray test, %.2f ms containment alone: %.2fx"
          % (1e3 * on, 1e3 * off, on / off))


if __name__ == "__main__":
    main()
