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
