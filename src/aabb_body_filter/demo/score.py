"""Scores a body filter's output against the simulator's truth (ROS-free, numpy)."""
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
    latencies: list = field(default_factory=list)  # seconds

    def add(self, raw_xyz, robot_hit, out_xyz):
        """raw_xyz, out_xyz: (H, W, 3) organized clouds; robot_hit: (H, W) bool."""
        if raw_xyz.shape != out_xyz.shape:
            raise ValueError("filtered cloud is not organized like the raw one (keep_organized must be true)")
        raw = np.isfinite(raw_xyz).all(axis=-1)
        out = np.isfinite(out_xyz).all(axis=-1)
        self.clouds += 1
        self.points_in += int(raw.sum())
        self.points_out += int(out.sum())
        self.robot_in += int((robot_hit & raw).sum())
        self.robot_left += int((robot_hit & out).sum())
        self.env_in += int((~robot_hit & raw).sum())
        self.env_removed += int((~robot_hit & raw & ~out).sum())

    def summary(self):
        lat = np.array(self.latencies) * 1e3 if self.latencies else np.array([np.nan])
        return {
            "clouds filtered": self.clouds,
            "points in": self.points_in,
            "points out": self.points_out,
            "robot returns in input": self.robot_in,
            "robot returns left in output": self.robot_left,
            "environment returns": self.env_in,
            "environment returns removed": self.env_removed,
            "environment removed (%)": 100.0 * self.env_removed / self.env_in if self.env_in else 0.0,
            "filter latency median (ms)": float(np.median(lat)),
            "filter latency p95 (ms)": float(np.percentile(lat, 95)),
        }
