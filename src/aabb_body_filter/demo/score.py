"""Scores a body filter's output against the simulator's truth (ROS-free, numpy): per return the
simulator's label, 0 environment, 1 robot, 2 a mixed pixel of both ("veil", on neither surface)."""
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Score:
    clouds: int = 0
    points_in: int = 0  # finite returns in the raw clouds
    points_out: int = 0  # finite returns left in the filtered clouds
    robot_in: int = 0  # returns that hit the robot
    robot_left: int = 0  # ... still in the filtered clouds
    env_in: int = 0  # returns from the environment
    env_removed: int = 0  # ... removed by the filter
    veil_in: int = 0  # mixed pixels of the robot and what lies behind it
    veil_left: int = 0  # ... still in the filtered clouds
    latencies: list = field(default_factory=list)  # seconds

    def add(self, raw_xyz, labels, out_xyz):
        """raw_xyz, out_xyz: (H, W, 3) organized clouds; labels: (H, W), 0 environment, 1 robot, 2 veil (a
        bool array: robot or environment)."""
        if raw_xyz.shape != out_xyz.shape:
            raise ValueError("filtered cloud is not organized like the raw one (keep_organized must be true)")
        raw = np.isfinite(raw_xyz).all(axis=-1)
        out = np.isfinite(out_xyz).all(axis=-1)
        labels = np.asarray(labels).astype(np.uint8)
        robot_hit, veil = labels == 1, labels == 2
        self.clouds += 1
        self.points_in += int(raw.sum())
        self.points_out += int(out.sum())
        self.robot_in += int((robot_hit & raw).sum())
        self.robot_left += int((robot_hit & out).sum())
        env = ~robot_hit & ~veil
        self.env_in += int((env & raw).sum())
        self.env_removed += int((env & raw & ~out).sum())
        self.veil_in += int((veil & raw).sum())
        self.veil_left += int((veil & out).sum())

    def summary(self):
        lat = np.array(self.latencies) * 1e3 if self.latencies else np.array([np.nan])
        return {
            "clouds filtered": self.clouds,
            "points or beams in": self.points_in,
            "points or beams out": self.points_out,
            "robot returns in input": self.robot_in,
            "robot returns left in output": self.robot_left,
            "environment returns": self.env_in,
            "environment returns removed": self.env_removed,
            "environment removed (%)": 100.0 * self.env_removed / self.env_in if self.env_in else 0.0,
            "veil returns in input": self.veil_in,
            "veil returns left in output": self.veil_left,
            "veil left (%)": 100.0 * self.veil_left / self.veil_in if self.veil_in else 0.0,
            "filter latency median (ms)": float(np.median(lat)),
            "filter latency p95 (ms)": float(np.percentile(lat, 95)),
        }
