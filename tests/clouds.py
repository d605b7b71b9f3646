"""Builders of PointCloud2-layout buffers with the real lidar layouts, and a numpy reference."""
import numpy as np

from aabb_body_filter.lidar_layouts import LAYOUTS, numpy_type


class Cloud:
    """A cloud buffer with its description, in the keyword form `_core.crop` takes."""

    def __init__(self, layout, width, height, rng, xyz=None, row_padding=0, spread=2.0):
        self.fields, self.point_step = LAYOUTS[layout]
        self.width, self.height = width, height
        self.row_step = width * self.point_step + row_padding
        # Random bytes everywhere (padding too) so a test sees any byte that moves.
        self.buffer = rng.integers(0, 256, self.row_step * height, dtype=np.uint8)
        if xyz is None:
            xyz = rng.uniform(-spread, spread, (width * height, 3))
        self.set_xyz(np.asarray(xyz, dtype=np.float64))

    @property
    def xyz_dtype(self):
        return numpy_type(self.fields[0][2])

    def points(self):
        """One row of bytes per point, (N, point_step), row padding left out."""
        rows = self.buffer.reshape(self.height, self.row_step)[:, : self.width * self.point_step]
        return rows.reshape(self.width * self.height, self.point_step)

    def set_xyz(self, xyz):
        for axis, name in enumerate("xyz"):
            self.set_field(name, xyz[:, axis])

    def set_field(self, name, values):
        """Writes one scalar field of every point (row-major); every other byte stays as it is."""
        _, offset, datatype, _ = next(f for f in self.fields if f[0] == name)
        dtype = np.dtype(numpy_type(datatype))
        pts = self.points().copy()
        pts[:, offset:offset + dtype.itemsize] = np.asarray(values).astype(dtype).view(np.uint8).reshape(-1, dtype.itemsize)
        rows = self.buffer.reshape(self.height, self.row_step)
        rows[:, : self.width * self.point_step] = pts.reshape(self.height, -1)

    def xyz(self):
        pts = self.points()
        size = np.dtype(self.xyz_dtype).itemsize
        cols = [np.ascontiguousarray(pts[:, o:o + size]).view(self.xyz_dtype)[:, 0] for _, o, _, _ in self.fields[:3]]
        return np.stack(cols, axis=1)

    def kwargs(self, is_dense=False):
        return dict(data=self.buffer.tobytes(), fields=self.fields, width=self.width, height=self.height,
                    point_step=self.point_step, row_step=self.row_step, is_dense=is_dense)


def with_xyz_nan(cloud, mask):
    """The cloud's bytes with the x, y, z of the masked points set to NaN (what keep_organized gives)."""
    out = Cloud.__new__(Cloud)
    out.__dict__.update(cloud.__dict__)
    out.buffer = cloud.buffer.copy()
    xyz = out.xyz()
    xyz[mask] = np.nan
    out.set_xyz(xyz)
    return out.buffer.tobytes()


def inside_reference(xyz, boxes):
    """Which points are inside any box (and, for a box with parts, inside one of them too), in the
    cloud's own precision and the core's operation order."""
    finite = np.isfinite(xyz).all(axis=1)
    inside = np.zeros(len(xyz), dtype=bool)
    with np.errstate(invalid="ignore", over="ignore"):
        for box in boxes:
            m = np.asarray(box.box_from_cloud)
            hit = _inside_one(xyz, m, box.min, box.max)
            if box.parts:
                hit &= np.any([_inside_one(xyz, np.asarray(p.part_from_box) @ m, p.min, p.max) for p in box.parts],
                              axis=0)
            inside |= hit
    return inside & finite


def _inside_one(xyz, frame_from_cloud, lo, hi):
    dtype = xyz.dtype
    m = np.asarray(frame_from_cloud, dtype=dtype)
    q = np.stack([(m[i, 0] * xyz[:, 0] + m[i, 1] * xyz[:, 1]) + m[i, 2] * xyz[:, 2] + m[i, 3] for i in range(3)], axis=1)
    return ((q >= np.asarray(lo, dtype=dtype)) & (q <= np.asarray(hi, dtype=dtype))).all(axis=1)


def inside_box(points, lo, hi):
    """Which points (N, 3) lie in [lo, hi] on every axis (inclusive, as the core)."""
    return np.all((points >= lo) & (points <= hi), axis=1)
