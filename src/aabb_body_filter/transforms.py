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


def matrix_quaternions(r):
    """Unit quaternions (N, 4) as x, y, z, w of rotation matrices (N, 3, 3), w >= 0; each from the
    largest of w, x, y, z so that none divides by a small number."""
    r = np.asarray(r, dtype=float).reshape(-1, 3, 3)
    trace = np.einsum("nii->n", r)
    diagonal = np.einsum("nii->ni", r)
    candidates = np.stack([1 + trace, 1 + 2 * diagonal[:, 0] - trace, 1 + 2 * diagonal[:, 1] - trace,
                           1 + 2 * diagonal[:, 2] - trace], axis=1)  # 4 w^2, 4 x^2, 4 y^2, 4 z^2
    pick = np.argmax(candidates, axis=1)
    q = np.empty((len(r), 4))  # w, x, y, z
    for k in range(4):
        n = pick == k
        if not n.any():
            continue
        m = r[n]
        s = 2.0 * np.sqrt(candidates[n, k])
        zy, yz, xz, zx, yx, xy = m[:, 2, 1], m[:, 1, 2], m[:, 0, 2], m[:, 2, 0], m[:, 1, 0], m[:, 0, 1]
        cols = {0: (s / 4, (zy - yz) / s, (xz - zx) / s, (yx - xy) / s),
                1: ((zy - yz) / s, s / 4, (xy + yx) / s, (xz + zx) / s),
                2: ((xz - zx) / s, (xy + yx) / s, s / 4, (yz + zy) / s),
                3: ((yx - xy) / s, (xz + zx) / s, (yz + zy) / s, s / 4)}[k]
        q[n] = np.stack(cols, axis=1)
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    return q[:, [1, 2, 3, 0]]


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
