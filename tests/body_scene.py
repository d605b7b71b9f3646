"""A robot standing still in a scene, seen by the simulated lidar and filtered by FilterSession with the
boxes aabb_publisher would make, ROS-free: the robot the lidar sees is not its URDF (sim_robot's
model error), and the truth is what the simulator hit. For the pytest cases of each body model."""
import os

import numpy as np

from aabb_body_filter import _core
from aabb_body_filter.demo.lidar_sim import ENVIRONMENT, ROBOT, VEIL, Beam, beam_directions, cast_beams, scene_from_config
from aabb_body_filter.demo.sim_robot import REAL_ROBOT, JointChain, rendered_shapes, solids_of_rendered
from aabb_body_filter.robot_boxes import BodyModel, BoxMaker, add_robot_boxes
from aabb_body_filter.transforms import homogeneous, rpy_matrix
from aabb_body_filter.urdf_model import collision_shapes, links_with_collision, parse_urdf

S = 1_000_000_000
HERE = os.path.dirname(os.path.abspath(__file__))
SIM_BEAM = Beam(divergence=0.0031, noise=0.01)  # an Ouster OS1's: 0.18 degrees at half maximum, 1 cm of noise


class Poses:
    """base <- frame of a robot standing still, as aabb_publisher's tf buffer gives them."""

    def __init__(self, poses, stamp_ns):
        self.poses, self.stamp_ns = poses, stamp_ns

    def posed_body(self, base, frames, poser, padding_scale, tolerance):
        return poser.pose_body(np.array([self.poses[f] for f in frames]), padding_scale, tolerance), self.stamp_ns, {}


class ScoredScene:
    """A cast scene's truth (labels: lidar_sim ENVIRONMENT, ROBOT, VEIL) and returns (xyz, NaN: none),
    (height, width) each, scored against what a filter removed."""

    def score(self, removed):
        """{robot left, veil left (%), environment removed (%), robot, veil, environment}: the counts."""
        hit = np.isfinite(self.xyz[..., 0])
        robot, veil, env = (self.labels == ROBOT) & hit, (self.labels == VEIL) & hit, (self.labels == ENVIRONMENT) & hit
        return {"robot": int(robot.sum()), "robot left": int((robot & ~removed).sum()),
                "veil": int(veil.sum()), "veil left (%)": 100.0 * (veil & ~removed).sum() / max(veil.sum(), 1),
                "environment": int(env.sum()), "environment removed (%)": 100.0 * (env & removed).sum() / max(env.sum(), 1)}


class Scene(ScoredScene):
    """The robot of `urdf` at joint positions {name: rad}, its lidar in `lidar_frame`, in `scene` items
    (lidar_sim.scene_from_config), with `error` (sim_robot.ModelError, latency aside: it stands still).
    `pitch` (rad) tilts the sensor's frame, "sensor", about the lidar's y axis (a scan plane looking down)."""

    def __init__(self, urdf, lidar_frame, positions, scene, error=REAL_ROBOT, seed=1, width=1024, height=64,
                 vertical_fov=45.0, beam=SIM_BEAM, pitch=0.0):
        self.urdf = urdf
        self.lidar_frame = lidar_frame
        rng = np.random.default_rng(seed)
        root = parse_urdf(urdf)
        links = [l for l in links_with_collision(root) if l != lidar_frame]
        chain = JointChain(root, error.joint_offset, rng)
        self.measured = chain.forward(positions, links + [lidar_frame])
        true = chain.true_poses(self.measured, "base_link")
        robot = solids_of_rendered(rendered_shapes(collision_shapes(root, links, None), error, rng), true)
        tilt = homogeneous(rpy_matrix(0.0, pitch, 0.0))
        self.measured["sensor"] = self.measured[lidar_frame] @ tilt
        lidar = true[lidar_frame] @ tilt
        directions = beam_directions(width, height, np.radians(vertical_fov))
        d, self.labels = cast_beams(lidar[:3, 3], directions.reshape(-1, 3) @ lidar[:3, :3].T, robot,
                                    scene_from_config(scene), 50.0, beam, rng)
        self.labels = self.labels.reshape(height, width)
        hit = np.isfinite(d.reshape(height, width))[..., None]
        xyz = directions * np.where(hit, d.reshape(height, width)[..., None], 0.0)
        self.xyz = np.where(hit, xyz, np.nan).astype(np.float32)  # the sensor's frame; no return: NaN

    def session(self, publisher=None, **filter_params):
        """A FilterSession (the filter's parameters, its defaults otherwise) holding the boxes
        aabb_publisher makes with `publisher` parameters (its defaults otherwise, the lidar's link
        ignored)."""
        params = dict(ignore_links=[self.lidar_frame])
        params.update(publisher or {})
        config = _core.PublisherConfig.from_params(params)
        maker = BoxMaker(BodyModel(config, self.urdf, None))
        boxes, missing = maker.make(config, Poses(self.measured, S), S)
        assert not missing
        session = _core.FilterSession(_core.FilterConfig.from_params(filter_params))
        arrival = _core.Arrival(now_ns=S, publisher="/aabb_publisher", seq=1)
        for outcome in add_robot_boxes(session, boxes, config.base_frame, maker.model.frames, arrival):
            assert outcome.verdict != _core.Verdict.DROP, outcome.warning
        return session

    def removed_beams(self, publisher=None, **filter_params):
        """As removed, for the scene's one row as a LaserScan (beam 0 along x, counter-clockwise)."""
        session = self.session(publisher, **filter_params)
        ranges = np.linalg.norm(self.xyz[0], axis=1).astype(np.float32)  # NaN: no return
        w = len(ranges)
        info = _core.ScanInfo(stamp_ns=S, frame_id="sensor", ranges=w, intensities=0, angle_min=0.0,
                              angle_increment=2 * np.pi / w, time_increment=0.0, range_min=0.01, range_max=50.0)
        plan = session.plan_scan(info)
        assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
        found = [self._transform(q.target_frame, q.source_frame) for q in plan.queries]
        outcome, out, _ = session.filter_scan(plan, found, info, ranges)
        assert outcome.verdict == _core.Verdict.OK, outcome.warning
        return (np.isnan(out) & np.isfinite(ranges))[None, :]

    def planned_cloud(self, session, layout=None, data=None):
        """The scene's cloud planned by the session: (plan, the transforms it asks for, layout, data),
        what session.filter_cloud takes. By default its x, y, z alone; or the same points as another
        layout's bytes."""
        if layout is None:
            h, w = self.labels.shape
            layout = _core.CloudLayout(fields=[("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], width=w, height=h,
                                       point_step=12, row_step=12 * w)
            data = self.xyz.tobytes()
        plan = session.plan_cloud(S, "sensor", layout, data)
        assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
        return plan, [self._transform(q.target_frame, q.source_frame) for q in plan.queries], layout, data

    def removed(self, publisher=None, **filter_params):
        """Which returns FilterSession removes, (height, width), with the boxes of session()."""
        h, w = self.labels.shape
        session = self.session(publisher, **filter_params)
        outcome, r = session.filter_cloud(*self.planned_cloud(session))
        assert outcome.verdict == _core.Verdict.OK, outcome.warning
        return np.isnan(np.frombuffer(r["data"], np.float32).reshape(h, w, 3)[..., 0])

    def _transform(self, target, source):
        """target <- source as measured (the URDF at the joint states): (x, y, z, qx, qy, qz, qw)."""
        m = np.linalg.inv(self.measured[target]) @ self.measured[source]
        return tuple(m[:3, 3]) + tuple(_core.rotation_quaternions(m[None, :3, :3])[0])


def package_text(path):
    """A file of the package (a path from its root) as text."""
    with open(os.path.join(os.path.dirname(HERE), path)) as f:
        return f.read()
