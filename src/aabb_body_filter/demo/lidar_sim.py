"""A spinning lidar cast against a scene and the robot's own collision shapes (ROS-free, numpy).

It produces Ouster-layout points (48 bytes, organized: one row per beam) and, beside them,
which returns hit the robot, which the environment and which are mixed pixels ("veil") of both:
the truth a demo scores a body filter against. A beam has a footprint and range noise, as a real
lidar's has."""
from dataclasses import dataclass

import numpy as np

from . import raycast
from .. import _core
from ..lidar_layouts import numpy_dtype
from ..transforms import homogeneous, rpy_matrix

OUSTER_DTYPE = numpy_dtype("ouster")


def interpolated_poses(a, b, w):
    """4x4 poses (N, 4, 4) a fraction w of the way from a to b (N, 4, 4): translations linear, rotations
    along the shorter arc (a normalized quaternion blend: the poses are milliseconds apart)."""
    qa, qb = _core.rotation_quaternions(a[:, :3, :3]), _core.rotation_quaternions(b[:, :3, :3])
    qb = np.where((qa * qb).sum(axis=1, keepdims=True) < 0, -qb, qb)
    q = (1 - w) * qa + w * qb
    return _core.pose_matrices((1 - w) * a[:, :3, 3] + w * b[:, :3, 3], q / np.linalg.norm(q, axis=1, keepdims=True))


def beam_directions(width, height, vertical_fov):
    """Unit directions (height, width, 3) in the lidar frame: row 0 the highest beam, column 0 along +x."""
    elevation = np.linspace(vertical_fov / 2, -vertical_fov / 2, height)[:, None]
    azimuth = 2 * np.pi * np.arange(width)[None, :] / width
    return np.stack(np.broadcast_arrays(np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                                        np.sin(elevation) * np.ones_like(azimuth)), axis=-1)


@dataclass
class Solid:
    """One shape to cast against: a _core.PartShape BOX (half), CYLINDER (radius, half_length along z),
    SPHERE, or HULL (planes (M, 4), inside where normal . q <= offset; radius: its reach from the pose)."""
    kind: _core.PartShape
    pose: np.ndarray  # 4x4, base <- shape centre
    half: np.ndarray = None
    radius: float = 0.0
    half_length: float = 0.0
    planes: np.ndarray = None

    def bounding_radius(self):
        if self.kind == _core.PartShape.BOX:
            return float(np.linalg.norm(self.half))
        if self.kind == _core.PartShape.CYLINDER:
            return float(np.hypot(self.radius, self.half_length))
        return self.radius

    def grown(self, delta):
        """The solid grown by delta (m) on every side (a box its Minkowski sum holds), or None when a
        negative delta leaves nothing."""
        if self.kind == _core.PartShape.BOX:
            half = np.asarray(self.half) + delta
            return Solid(_core.PartShape.BOX, self.pose, half=half) if np.all(half > 0) else None
        radius = self.radius + delta
        if self.kind == _core.PartShape.HULL:
            planes = self.planes + np.array([0.0, 0.0, 0.0, delta])
            return Solid(_core.PartShape.HULL, self.pose, radius=self.radius + 2 * max(delta, 0.0), planes=planes) if np.all(planes[:, 3] > 0) else None
        if self.kind == _core.PartShape.CYLINDER:
            half_length = self.half_length + delta
            return Solid(_core.PartShape.CYLINDER, self.pose, radius=radius, half_length=half_length) if min(radius, half_length) > 0 else None
        return Solid(_core.PartShape.SPHERE, self.pose, radius=radius) if radius > 0 else None

    def exact_distance(self, o, d):
        if self.kind == _core.PartShape.BOX:
            return raycast.box(o, d, self.pose, self.half)
        if self.kind == _core.PartShape.CYLINDER:
            return raycast.cylinder(o, d, self.pose, self.radius, self.half_length)
        if self.kind == _core.PartShape.HULL:
            return raycast.polytope(o, d, self.pose, self.planes)
        return raycast.sphere(o, d, self.pose[:3, 3], self.radius)


def near_rays(o, d, solids, margin=0.0):
    """(N, M): which of the rays from o along d (N, 3) pass within each solid's bounding sphere grown
    by margin (m); a ray must to hit the solid. One product for every solid: most rays miss them all."""
    if not solids:
        return np.zeros((len(d), 0), bool)
    oc = np.array([s.pose[:3, 3] for s in solids]) - o
    r = np.array([s.bounding_radius() for s in solids]) + margin
    along = d @ oc.T
    return ((oc * oc).sum(axis=1) - along ** 2 <= r * r) & (along >= -r)


def nearest_distances(o, d, solids, near):
    """Per ray, the distance to the nearest of the solids (inf: none), each cast for its `near` rays only."""
    out = np.full(len(d), np.inf)
    for j in np.nonzero(near.any(axis=0))[0]:
        idx = np.nonzero(near[:, j])[0]
        out[idx] = np.minimum(out[idx], solids[j].exact_distance(o, d[idx]))
    return out


def scene_from_config(items):
    """The static scene: planes {point, normal} and boxes {centre, size, yaw}."""
    planes, solids = [], []
    for item in items:
        if item["type"] == "plane":
            planes.append((np.asarray(item["point"], float), np.asarray(item["normal"], float)))
        elif item["type"] == "box":
            pose = homogeneous(rpy_matrix(0, 0, float(item.get("yaw", 0.0))), item["centre"])
            solids.append(Solid(_core.PartShape.BOX, pose, half=np.asarray(item["size"], float) / 2))
        else:
            raise ValueError("unknown scene item type '%s'" % item["type"])
    return planes, solids


ENVIRONMENT, ROBOT, VEIL = 0, 1, 2  # the truth's labels


def surfaces(origin, directions, robot, scene, near=None):
    """Distances (N,) along directions (N, 3) from origin, all in base, to the environment and to the robot
    (near: the rays near each robot shape, as near_rays gives them, when known)."""
    planes, scene_solids = scene
    env = nearest_distances(origin, directions, scene_solids, near_rays(origin, directions, scene_solids))
    for point, normal in planes:
        env = np.minimum(env, raycast.plane(origin, directions, point, normal))
    near = near_rays(origin, directions, robot) if near is None else near
    return env, nearest_distances(origin, directions, robot, near)


def cast(origin, directions, robot, scene, max_range):
    """Distances (N,) along directions (N, 3) from origin, all in base, and which rays hit the robot."""
    env, body = surfaces(origin, directions, robot, scene)
    distance = np.minimum(env, body)
    distance[distance > max_range] = np.inf
    return distance, np.isfinite(distance) & (body <= env)


# A Gaussian beam's footprint sampled in rings (radii in sigmas, rays each), each ring standing for
# the annulus between the radii around it: out to 3.2 sigma, 1.6 times the 1/e^2 radius, where
# 0.6% of the energy is left.
_RING_EDGES = np.array([0.0, 0.35, 1.0, 1.6, 2.3, 3.2])  # sigmas
_RING_RAYS = (1, 6, 8, 10, 12)


@dataclass
class Beam:
    """A real lidar's beam: a round Gaussian footprint of full width at half maximum `divergence` (rad)
    whose tails reach past it, and range noise (m, 1 sigma, along the beam). Where the footprint
    straddles two surfaces, the return is their energy-weighted mean range (full-waveform averaging):
    a mixed pixel when it lies more than `mixed_gap` from both."""
    divergence: float = 0.0
    noise: float = 0.0
    mixed_gap: float = 0.05  # m

    @property
    def sigma(self):
        """The footprint's angular 1 sigma (rad)."""
        return self.divergence / (2 * np.sqrt(2 * np.log(2)))

    def reach(self, distance):
        """How far from the centre ray the sampled footprint reaches at a distance (m)."""
        return distance * np.tan(_RING_EDGES[-1] * self.sigma)

    def samples(self):
        """The footprint's rays: (radius (rad), angle (rad), weight) each, weights summing to 1."""
        energy = -np.diff(np.exp(-_RING_EDGES ** 2 / 2))
        energy /= energy.sum()
        out = []
        for k, rays in enumerate(_RING_RAYS):
            radius = 0.0 if k == 0 else (_RING_EDGES[k] + _RING_EDGES[k + 1]) / 2 * self.sigma
            turn = 0.5 * (k % 2)  # alternate rings half a step apart
            out += [(radius, 2 * np.pi * (j + turn) / rays, energy[k] / rays) for j in range(rays)]
        return np.array(out)


def cast_beams(origin, directions, robot, scene, max_range, beam, rng):
    """As cast, as a real lidar sees it: (distances (N,), labels (N,) ENVIRONMENT, ROBOT or VEIL, a mixed
    pixel of the robot and what lies behind it, on neither surface). Footprints are cast only where they
    can touch a robot shape's edge; elsewhere the centre ray is the return."""
    reach = [beam.reach(np.linalg.norm(s.pose[:3, 3] - origin) + s.bounding_radius()) for s in robot]
    near = near_rays(origin, directions, robot, max(reach, default=0.0))  # also every grown shape's
    env, body = surfaces(origin, directions, robot, scene, near)
    distance = np.minimum(env, body)
    label = np.where(body <= env, ROBOT, ENVIRONMENT)
    if beam.divergence > 0 and len(directions):
        idx = np.nonzero(_near_an_edge(origin, directions, robot, env, near, reach))[0]
        if len(idx):
            distance[idx], label[idx] = footprint_returns(*footprints(origin, directions[idx], robot, scene, beam), beam)
    distance = np.where(np.isfinite(distance), distance + rng.normal(0.0, beam.noise, len(distance)) if beam.noise
                        else distance, np.inf)
    distance[(distance > max_range) | (distance <= 0)] = np.inf
    label[~np.isfinite(distance)] = ENVIRONMENT
    return distance, label


def footprint_returns(sub_d, sub_robot, weights, beam):
    """Each footprint's return (N,) and label (N,) from its rays' distances (N, k), robot hits (N, k)
    and energies (k,): the mean range of what the rays hit, weighted by their energy; labelled by
    the surface it lies on (the robot's or the environment's mean range within mixed_gap, the
    nearer when both), veil when on neither."""
    hits = np.isfinite(sub_d)
    w = np.where(hits, weights[None, :], 0.0)
    d = np.where(hits, sub_d, 0.0)
    robot_w, env_w = np.where(sub_robot, w, 0.0), np.where(sub_robot, 0.0, w)
    total = w.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(total > 0, (w * d).sum(axis=1) / total, np.inf)
        robot_range = (robot_w * d).sum(axis=1) / robot_w.sum(axis=1)  # NaN: no ray on the robot
        env_range = (env_w * d).sum(axis=1) / env_w.sum(axis=1)
    off_robot = np.where(np.isnan(robot_range), np.inf, np.abs(mean - robot_range))
    off_env = np.where(np.isnan(env_range), np.inf, np.abs(mean - env_range))
    label = np.where(np.isfinite(off_robot) & (off_robot <= off_env), ROBOT, ENVIRONMENT)
    on_neither = np.isfinite(off_robot) & np.isfinite(off_env) & (np.minimum(off_robot, off_env) > beam.mixed_gap)
    label = np.where(on_neither, VEIL, label)
    return mean, label


def _near_an_edge(origin, directions, robot, env, near, reach):
    """The beams whose footprint may touch a robot shape's edge: their centre ray meets a shape grown by
    the footprint's reach (m, per shape), but not only the shape shrunk by it (a footprint wholly on one
    shape, with no other shape and nothing nearer beside it, returns its centre ray's range)."""
    grown_hits = np.zeros(len(directions), int)
    inside_one = np.zeros(len(directions), bool)
    for j in np.nonzero(near.any(axis=0))[0]:
        idx = np.nonzero(near[:, j])[0]
        grown_hits[idx] += np.isfinite(robot[j].grown(reach[j]).exact_distance(origin, directions[idx]))
        shrunk = robot[j].grown(-reach[j])
        if shrunk is not None:
            inner = shrunk.exact_distance(origin, directions[idx])
            inside_one[idx] |= np.isfinite(inner) & (inner < env[idx])
    return (grown_hits > 1) | ((grown_hits == 1) & ~inside_one)


def footprints(origin, directions, robot, scene, beam):
    """Per beam, the distances (N, k) of its footprint's rays (beam.samples()), which hit the robot,
    and the rays' energies (k,)."""
    helper = np.where(np.abs(directions[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    a = np.cross(directions, helper)
    a /= np.linalg.norm(a, axis=1)[:, None]
    b = np.cross(directions, a)
    samples = beam.samples()
    subs = np.concatenate([directions + np.tan(r) * (np.cos(q) * a + np.sin(q) * b) for r, q, _ in samples])
    subs /= np.linalg.norm(subs, axis=1)[:, None]
    env, body = surfaces(origin, subs, robot, scene)
    k = len(samples)
    d = np.minimum(env, body).reshape(k, -1).T
    return d, (body <= env).reshape(k, -1).T & np.isfinite(d), samples[:, 2]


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
