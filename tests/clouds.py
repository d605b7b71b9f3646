"""Builders of PointCloud2-layout buffers with the real lidar layouts, and a numpy reference."""
import numpy as np

F32, F64, U8, U16, U32 = 7, 8, 2, 4, 6
_NUMPY = {2: "u1", 4: "<u2", 6: "<u4", 7: "<f4", 8: "<f8"}

# (fields as (name, offset, datatype, count), point_step), from the drivers' own definitions.
LAYOUTS = {
    "ouster": ([("x", 0, F32, 1), ("y", 4, F32, 1), ("z", 8, F32, 1), ("intensity", 16, F32, 1),
                ("t", 20, U32, 1), ("reflectivity", 24, U16, 1), ("ring", 26, U16, 1),
                ("ambient", 28, U16, 1), ("range", 32, U32, 1)], 48),
    "velodyne": ([("x", 0, F32, 1), ("y", 4, F32, 1), ("z", 8, F32, 1), ("intensity", 12, F32, 1),
                  ("ring", 16, U16, 1), ("time", 18, F32, 1)], 22),
    "livox": ([("x", 0, F32, 1), ("y", 4, F32, 1), ("z", 8, F32, 1), ("intensity", 12, F32, 1),
               ("tag", 16, U8, 1), ("line", 17, U8, 1), ("timestamp", 18, F64, 1)], 26),
    "hesai": ([("x", 0, F32, 1), ("y", 4, F32, 1), ("z", 8, F32, 1), ("intensity", 12, F32, 1),
               ("ring", 16, U16, 1), ("timestamp", 18, F64, 1)], 26),
    "xyz_float64": ([("x", 0, F64, 1), ("y", 8, F64, 1), ("z", 16, F64, 1), ("intensity", 24, F32, 1)], 32),
}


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
        return _NUMPY[self.fields[0][2]]

    def points(self):
        """One row of bytes per point, (N, point_step), row padding left out."""
        rows = self.buffer.reshape(self.height, self.row_step)[:, : self.width * self.point_step]
        return rows.reshape(self.width * self.height, self.point_step)

    def set_xyz(self, xyz):
        pts = self.points().copy()
        for axis, (_, offset, _, _) in enumerate(self.fields[:3]):
            size = np.dtype(self.xyz_dtype).itemsize
            pts[:, offset:offset + size] = xyz[:, axis].astype(self.xyz_dtype).view(np.uint8).reshape(-1, size)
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
    """Which points are inside any box, in the cloud's own precision and the core's operation order."""
    dtype = xyz.dtype
    finite = np.isfinite(xyz).all(axis=1)
    inside = np.zeros(len(xyz), dtype=bool)
    with np.errstate(invalid="ignore", over="ignore"):
        for box in boxes:
            m = np.asarray(box.box_from_cloud, dtype=dtype)
            q = np.stack([(m[i, 0] * xyz[:, 0] + m[i, 1] * xyz[:, 1]) + m[i, 2] * xyz[:, 2] + m[i, 3]
                          for i in range(3)], axis=1)
            lo, hi = np.asarray(box.min, dtype=dtype), np.asarray(box.max, dtype=dtype)
            inside |= ((q >= lo) & (q <= hi)).all(axis=1)
    return inside & finite


def rigid(yaw=0.0, pitch=0.0, roll=0.0, t=(0.0, 0.0, 0.0)):
    """4x4 rigid transform from Z-Y-X Euler angles (radians) and a translation (metres)."""
    cy, sy, cp, sp, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ rx
    m[:3, 3] = t
    return m
