"""Rigid transforms as 4x4 numpy matrices (ROS-free)."""
import numpy as np


def quaternion_matrices(q):
    """Rotation matrices (N, 3, 3) of quaternions (N, 4) as x, y, z, w (normalized here, as tf2 does)."""
    q = np.asarray(q, dtype=float).reshape(-1, 4)
    n = np.einsum("ij,ij->i", q, q)
    if not np.all(np.isfinite(n)) or np.any(n < 1e-12):
        raise ValueError("a quaternion has no direction")
    x, y, z, w = (q * np.sqrt(2.0 / n)[:, None]).T
    return np.stack([
        1.0 - y * y - z * z, x * y - z * w, x * z + y * w,
        x * y + z * w, 1.0 - x * x - z * z, y * z - x * w,
        x * z - y * w, y * z + x * w, 1.0 - x * x - y * y,
    ], axis=1).reshape(-1, 3, 3)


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
