"""A spinning lidar cast against a scene and the robot's own collision shapes (ROS-free, numpy).

It produces Ouster-layout points (48 bytes, organized: one row per beam) and, beside them,
which returns hit the robot, which the environment and which are mixed pixels ("veil") of both:
the truth a demo scores a body filter against. A beam has a footprint and range noise, as a real
lidar's has."""
from dataclasses import dataclass

import numpy as np

from . import raycast
from ..lidar_layouts import numpy_dtype
from ..transforms import homogeneous, rpy_matrix

OUSTER_DTYPE = numpy_dtype("ouster")


def beam_directions(width, height, vertical_fov):
    """Unit directions (height, width, 3) in the lidar frame: row 0 the highest beam, column 0 along +x."""
    elevation = np.linspace(vertical_fov / 2, -vertical_fov / 2, height)[:, None]
    azimuth = 2 * np.pi * np.arange(width)[None, :] / width
    return np.stack(np.broadcast_arrays(np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                                        np.sin(elevation) * np.ones_like(azimuth)), axis=-1)


@dataclass
class Solid:
    """One shape to cast against: kind 'box' (half), 'cylinder' (radius, half_length along z), 'sphere'."""
    kind: str
    pose: np.ndarray  # 4x4, base <- shape centre
    half: np.ndarray = None
    radius: float = 0.0
    half_length: float = 0.0

    def bounding_radius(self):
        if self.kind == "box":
            return float(np.linalg.norm(self.half))
        if self.kind == "cylinder":
            return float(np.hypot(self.radius, self.half_length))
        return self.radius

    def distance(self, o, d):
        """Distances along d from o; rays that miss the bounding sphere are not cast (most of them)."""
        oc = self.pose[:3, 3] - o
        along = d @ oc
        r = self.bounding_radius()
        near = np.nonzero((oc @ oc - along ** 2 <= r * r) & (along >= -r))[0]
        out = np.full(len(d), np.inf)
        if len(near):
            out[near] = self.exact_distance(o, d[near])
        return out

    def exact_distance(self, o, d):
        if self.kind == "box":
            return raycast.box(o, d, self.pose, self.half)
        if self.kind == "cylinder":
            return raycast.cylinder(o, d, self.pose, self.radius, self.half_length)
        return raycast.sphere(o, d, self.pose[:3, 3], self.radius)


def solids_of_shapes(shapes, base_from_links):
    """Solids of ShapeExtents (box, cylinder, sphere; meshes as their bounding box) posed in base."""
    out = []
    for shape in shapes:
        pose = base_from_links[shape.link] @ shape.link_from_shape
        if shape.disc > 0:
            out.append(Solid("cylinder", pose, radius=shape.disc, half_length=shape.half[2]))
        elif shape.ball > 0 and not np.any(shape.half):
            out.append(Solid("sphere", pose, radius=shape.ball))
        else:
            out.append(Solid("box", pose, half=np.asarray(shape.half)))
    return out


def scene_from_config(items):
    """The static scene: planes {point, normal} and boxes {centre, size, yaw}."""
    planes, solids = [], []
    for item in items:
        if item["type"] == "plane":
            planes.append((np.asarray(item["point"], float), np.asarray(item["normal"], float)))
        elif item["type"] == "box":
            pose = homogeneous(rpy_matrix(0, 0, float(item.get("yaw", 0.0))), item["centre"])
            solids.append(Solid("box", pose, half=np.asarray(item["size"], float) / 2))
        else:
            raise ValueError("unknown scene item type '%s'" % item["type"])
    return planes, solids


ENVIRONMENT, ROBOT, VEIL = 0, 1, 2  # the truth's labels


def surfaces(origin, directions, robot, scene):
    """Distances (N,) along directions (N, 3) from origin, all in base, to the environment and to the robot."""
    planes, scene_solids = scene
    env = np.full(len(directions), np.inf)
    for point, normal in planes:
        env = np.minimum(env, raycast.plane(origin, directions, point, normal))
    for solid in scene_solids:
        env = np.minimum(env, solid.distance(origin, directions))
    body = np.full(len(directions), np.inf)
    for solid in robot:
        body = np.minimum(body, solid.distance(origin, directions))
    return env, body


def cast(origin, directions, robot, scene, max_range):
    """Distances (N,) along directions (N, 3) from origin, all in base, and which rays hit the robot."""
    env, body = surfaces(origin, directions, robot, scene)
    distance = np.minimum(env, body)
    distance[distance > max_range] = np.inf
    return distance, np.isfinite(distance) & (body <= env)


@dataclass
class Beam:
    """A real lidar's beam: its footprint (divergence, rad: a grid of sub-rays across it) and range noise
    (m, 1 sigma, along the beam). Where the footprint straddles two surfaces more than `mixed_gap` apart,
    the return is their mean (full-waveform averaging): a mixed pixel."""
    divergence: float = 0.0
    noise: float = 0.0
    mixed_gap: float = 0.05  # m
    subrays: int = 3  # per side of the footprint's grid


def cast_beams(origin, directions, robot, scene, max_range, beam, rng):
    """As cast, as a real lidar sees it: (distances (N,), labels (N,) ENVIRONMENT, ROBOT or VEIL, a mixed
    pixel of the robot and what lies behind it, on neither surface). Footprints are cast only for the
    beams that pass near a robot shape; elsewhere the centre ray is the return."""
    env, body = surfaces(origin, directions, robot, scene)
    distance = np.minimum(env, body)
    label = np.where(body <= env, ROBOT, ENVIRONMENT)
    if beam.divergence > 0 and len(directions):
        near = np.zeros(len(directions), bool)
        for solid in robot:
            v = solid.pose[:3, 3] - origin
            dist = np.linalg.norm(v)
            half_angle = np.arcsin(min(1.0, solid.bounding_radius() / max(dist, 1e-9))) + beam.divergence
            near |= directions @ v >= dist * np.cos(min(half_angle, np.pi))
        idx = np.nonzero(near)[0]
        if len(idx):
            sub_d, sub_robot = _footprints(origin, directions[idx], robot, scene, beam)
            hits = np.isfinite(sub_d)
            any_hit = hits.any(axis=1)
            with np.errstate(invalid="ignore"):
                mean = np.where(any_hit, np.nansum(np.where(hits, sub_d, np.nan), axis=1) / np.maximum(hits.sum(1), 1),
                                np.inf)
            spread = np.where(any_hit, np.nanmax(np.where(hits, sub_d, -np.inf), axis=1) -
                              np.nanmin(np.where(hits, sub_d, np.inf), axis=1), 0.0)
            robot_share = (sub_robot & hits).sum(axis=1) / np.maximum(hits.sum(axis=1), 1)
            mixed = (robot_share > 0) & (robot_share < 1) & (spread > beam.mixed_gap)
            distance[idx] = mean
            label[idx] = np.where(mixed, VEIL, np.where(robot_share >= 0.5, ROBOT, ENVIRONMENT))
    distance = np.where(np.isfinite(distance), distance + rng.normal(0.0, beam.noise, len(distance)) if beam.noise
                        else distance, np.inf)
    distance[(distance > max_range) | (distance <= 0)] = np.inf
    label[~np.isfinite(distance)] = ENVIRONMENT
    return distance, label


def _footprints(origin, directions, robot, scene, beam):
    """Per beam, the distances (N, k) of its footprint's sub-rays and which of them hit the robot."""
    n = beam.subrays
    offsets = (np.arange(n) - (n - 1) / 2) * (beam.divergence / max(n - 1, 1))
    helper = np.where(np.abs(directions[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    a = np.cross(directions, helper)
    a /= np.linalg.norm(a, axis=1)[:, None]
    b = np.cross(directions, a)
    subs = np.concatenate([directions + da * a + db * b for da in offsets for db in offsets])
    subs /= np.linalg.norm(subs, axis=1)[:, None]
    env, body = surfaces(origin, subs, robot, scene)
    k = n * n
    d = np.minimum(env, body).reshape(k, -1).T
    return d, (body <= env).reshape(k, -1).T & np.isfinite(d)


def ouster_points(directions_lidar, distance, column_time_ns):
    """Structured Ouster points (height, width) from lidar-frame directions and distances; misses are NaN."""
    height, width = distance.shape
    pts = np.zeros((height, width), dtype=OUSTER_DTYPE)
    hit = np.isfinite(distance)
    xyz = np.where(hit[..., None], directions_lidar * np.where(hit, distance, 0.0)[..., None], np.nan)
    pts["x"], pts["y"], pts["z"] = xyz[..., 0], xyz[..., 1], xyz[..., 2]
    pts["range"] = np.where(hit, distance * 1000.0, 0).astype(np.uint32)
    pts["intensity"] = np.where(hit, 100.0 / np.maximum(distance, 0.1), 0.0)
    pts["reflectivity"] = np.where(hit, 50, 0)
    pts["ring"] = np.arange(height)[:, None]
    pts["ambient"] = 10
    pts["t"] = np.broadcast_to(column_time_ns[None, :], (height, width))
    return pts
