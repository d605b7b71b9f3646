"""Matrices as the adapters hand transforms to FilterSession: (tx, ty, tz, qx, qy, qz, qw)."""
import numpy as np


def as_found(m):
    """(tx, ty, tz, qx, qy, qz, qw) of a 4x4 rigid matrix."""
    r = np.asarray(m)[:3, :3]
    w = np.sqrt(max(0.0, 1.0 + np.trace(r))) / 2
    if w > 1e-6:
        q = [(r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w]
    else:  # a half turn: the axis from the largest diagonal entry
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(max(0.0, 1.0 + r[i, i] - r[j, j] - r[k, k])) * 2
        q = [0.0, 0.0, 0.0, (r[k, j] - r[j, k]) / s]
        q[i], q[j], q[k] = s / 4, (r[j, i] + r[i, j]) / s, (r[k, i] + r[i, k]) / s
    return (*np.asarray(m)[:3, 3], *q)


def quaternion(roll=0.0, pitch=0.0, yaw=0.0):
    """(x, y, z, w) of URDF's rpy: fixed axes X, then Y, then Z (q = q_yaw * q_pitch * q_roll)."""
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def quaternion_matrices(q):
    """Rotation matrices (N, 3, 3) of quaternions (N, 4) as x, y, z, w: the tests' own reference."""
    q = np.asarray(q, dtype=float).reshape(-1, 4)
    x, y, z, w = (q * np.sqrt(2.0 / np.einsum("ij,ij->i", q, q))[:, None]).T
    return np.stack([
        1.0 - y * y - z * z, x * y - z * w, x * z + y * w,
        x * y + z * w, 1.0 - x * x - z * z, y * z - x * w,
        x * z - y * w, y * z + x * w, 1.0 - x * x - y * y,
    ], axis=1).reshape(-1, 3, 3)


def transform_stamped(parent, child, stamp=None, xyz=(0.0, 0.0, 0.0), roll=0.0, pitch=0.0, yaw=0.0):
    """A geometry_msgs/TransformStamped parent <- child of a translation and URDF's rpy."""
    from geometry_msgs.msg import TransformStamped  # here: the pure tests run without ROS too

    t = TransformStamped()
    t.header.frame_id, t.child_frame_id = parent, child
    if stamp is not None:
        t.header.stamp = stamp
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = quaternion(roll, pitch, yaw)
    return t
