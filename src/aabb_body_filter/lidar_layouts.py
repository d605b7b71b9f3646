"""The point layouts of real lidar drivers (sensor_msgs/PointField terms), for the simulator, the
tests and the benchmarks alike."""
import numpy as np

INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 = range(1, 9)
_NUMPY = {INT8: "i1", UINT8: "u1", INT16: "<i2", UINT16: "<u2", INT32: "<i4", UINT32: "<u4", FLOAT32: "<f4",
          FLOAT64: "<f8"}

# name: ([(field, offset, datatype, count)], point_step), from the drivers' own definitions.
LAYOUTS = {
    "ouster": ([("x", 0, FLOAT32, 1), ("y", 4, FLOAT32, 1), ("z", 8, FLOAT32, 1), ("intensity", 16, FLOAT32, 1),
                ("t", 20, UINT32, 1), ("reflectivity", 24, UINT16, 1), ("ring", 26, UINT16, 1),
                ("ambient", 28, UINT16, 1), ("range", 32, UINT32, 1)], 48),
    "velodyne": ([("x", 0, FLOAT32, 1), ("y", 4, FLOAT32, 1), ("z", 8, FLOAT32, 1), ("intensity", 12, FLOAT32, 1),
                  ("ring", 16, UINT16, 1), ("time", 18, FLOAT32, 1)], 22),
    "livox": ([("x", 0, FLOAT32, 1), ("y", 4, FLOAT32, 1), ("z", 8, FLOAT32, 1), ("intensity", 12, FLOAT32, 1),
               ("tag", 16, UINT8, 1), ("line", 17, UINT8, 1), ("timestamp", 18, FLOAT64, 1)], 26),
    "hesai": ([("x", 0, FLOAT32, 1), ("y", 4, FLOAT32, 1), ("z", 8, FLOAT32, 1), ("intensity", 12, FLOAT32, 1),
               ("ring", 16, UINT16, 1), ("timestamp", 18, FLOAT64, 1)], 26),
    "xyz_float64": ([("x", 0, FLOAT64, 1), ("y", 8, FLOAT64, 1), ("z", 16, FLOAT64, 1),
                     ("intensity", 24, FLOAT32, 1)], 32),
}


def numpy_type(datatype):
    """The little-endian numpy type string of a PointField datatype."""
    return _NUMPY[datatype]


def numpy_dtype(name):
    """A structured numpy dtype with the layout's fields at their offsets and its point_step."""
    fields, point_step = LAYOUTS[name]
    return np.dtype({"names": [f[0] for f in fields], "formats": [numpy_type(f[2]) for f in fields],
                     "offsets": [f[1] for f in fields], "itemsize": point_step})
