#!/usr/bin/python3
"""The ray test on the demo's hexapod (ROS-free, FilterSession as the nodes run it): an Ouster-sized
2048x128 cloud cast by the simulator around the robot off its model, filtered with the exact body and
the package's defaults, with the ray test and with the containment alone. Its parts beside the
sensor (the head 2.5 cm under it, the trunk) make it costlier than bench_core's body sector. Each
cloud twice: x, y, z alone (12 bytes a point) and in an Ouster OS1's layout (48 bytes a point, its
other fields filled), whose copy and containment cost four times as much and whose ray test the same."""
import os
import sys
import time

import numpy as np
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests"))
from body_scene import Scene, package_text  # noqa: E402

from aabb_body_filter import _core  # noqa: E402

from aabb_body_filter.demo.gait import joint_positions  # noqa: E402

RUNS = 15
OUSTER = np.dtype({"names": ["x", "y", "z", "intensity", "t", "reflectivity", "ring", "ambient", "range"],
                   "formats": ["<f4", "<f4", "<f4", "<f4", "<u4", "<u2", "<u2", "<u2", "<u4"],
                   "offsets": [0, 4, 8, 16, 20, 24, 26, 28, 32], "itemsize": 48})
OUSTER_FIELDS = [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1), ("intensity", 16, 7, 1), ("t", 20, 6, 1),
                 ("reflectivity", 24, 4, 1), ("ring", 26, 4, 1), ("ambient", 28, 4, 1), ("range", 32, 6, 1)]


def ouster_planned(scene, session):
    """The scene's cloud in an Ouster OS1's point layout, planned by the session (as planned_cloud)."""
    h, w = scene.labels.shape
    points = np.zeros((h, w), OUSTER)
    for k, axis in enumerate("xyz"):
        points[axis] = scene.xyz[..., k]
    rng = np.random.default_rng(1)
    points["intensity"] = rng.uniform(0, 1000, (h, w))
    points["ring"] = np.arange(h)[:, None]
    points["range"] = (np.nan_to_num(np.linalg.norm(scene.xyz, axis=-1)) * 1000).astype(np.uint32)
    layout = _core.CloudLayout(fields=OUSTER_FIELDS, width=w, height=h, point_step=48, row_step=48 * w)
    return scene.planned_cloud(session, layout, points.tobytes())


def filter_time(scene, publisher, layout, **params):
    """The fastest of RUNS filter_cloud calls (s) of the scene's cloud, in `layout` ("xyz" or "ouster")."""
    session = scene.session(publisher, **params)
    planned = scene.planned_cloud(session) if layout == "xyz" else ouster_planned(scene, session)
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
    for layout, what in (("xyz", "x, y, z (12 bytes)"), ("ouster", "Ouster OS1 points (48 bytes)")):
        on = sum(filter_time(s, publisher, layout) for s in scenes) / len(scenes)
        off = sum(filter_time(s, publisher, layout, shadow_test=False) for s in scenes) / len(scenes)
        print("hexapod, 2048x128 %s, exact body: %.2f ms with the ray test, %.2f ms containment alone: %.2fx"
              % (what, 1e3 * on, 1e3 * off, on / off))


if __name__ == "__main__":
    main()
