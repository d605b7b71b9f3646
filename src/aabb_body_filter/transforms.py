"""Rigid transforms as 4x4 numpy matrices (ROS-free)."""
import numpy as np


def quaternion_matrix(x, y, z, w):
    """Rotation matrix of a unit quaternion (normalized here, as tf2 does)."""
    q = np.array([x, y, z, w], dtype=float)
    n = np.dot(q, q)
    if not np.isfinite(n) or n < 1e-12:
        raise ValueError("quaternion (%g, %g, %g, %g) has no direction" % (x, y, z, w))
    x, y, z, w = q * np.sqrt(2.0 / n)
    return np.array([
        [1.0 - y * y - z * z, x * y - z * w, x * z + y * w],
        [x * y + z * w, 1.0 - x * x - z * z, y * z - x * w],
        [x * z - y * w, y * z + x * w, 1.0 - x * x - y * y],
    ])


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


def invert(m):
    """Inverse of a rigid 4x4 transform."""
    out = np.eye(4)
    out[:3, :3] = m[:3, :3].T
    out[:3, 3] = -m[:3, :3].T @ m[:3, 3]
    return out
