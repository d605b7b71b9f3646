"""Rigid transforms of URDF's rpy as 4x4 numpy matrices (ROS-free); quaternions go through the core
(_core.pose_matrices, _core.rotation_quaternions)."""
import numpy as np


def rpy_matrix(roll, pitch, yaw):
    """Rotation of URDF's rpy: fixed axes X (roll), then Y (pitch), then Z (yaw)."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def homogeneous(rotation=None, translation=(0.0, 0.0, 0.0)):
    m = np.eye(4)
    if rotation is not None:
        m[:3, :3] = rotation
    m[:3, 3] = translation
    return m


def pose(roll=0.0, pitch=0.0, yaw=0.0, translation=(0.0, 0.0, 0.0)):
    """4x4 rigid transform of URDF's rpy (radians) and a translation (metres)."""
    return homogeneous(rpy_matrix(roll, pitch, yaw), translation)


def apply(m, points):
    """Points (N, 3) mapped by a 4x4 rigid transform."""
    return np.asarray(points) @ m[:3, :3].T + m[:3, 3]
