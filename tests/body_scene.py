"""A robot standing still in a scene, seen by the simulated lidar and filtered by FilterSession with the
boxes aabb_publisher would make, ROS-free: the robot the lidar sees is not its URDF (sim_robot's
model error), and the truth is what the simulator hit. For the pytest cases of each body model."""
import os

import numpy as np

from aabb_body_filter import _core
from aabb_body_filter.demo.lidar_sim import ENVIRONMENT, ROBOT, VEIL, Beam, beam_directions, cast_beams, scene_from_config
from aabb_body_filter.demo.sim_robot import REAL_ROBOT, JointChain, rendered_shapes, solids_of_rendered
from aabb_body_filter.robot_boxes import BodyModel, BoxMaker, add_robot_boxes
from aabb_body_filter.urdf_model import collision_shapes, links_with_collision, parse_urdf

S = 1_000_000_000
HERE = os.path.dirname(os.path.abspath(__file__))
SIM_BEAM = Beam(divergence=0.0035, noise=0.01)  # simulated_lidar's: a 0.2 degree footprint, 1 cm of noise


class Poses:
    """base <- frame of a robot standing still, as aabb_publisher's tf buffer gives them."""

    def __init__(self, poses, stamp_ns):
        self.poses, self.stamp_ns = poses, stamp_ns

    def common_poses(self, base, frames):
        return np.array([self.poses[f] for f in frames]), self.stamp_ns, {}


class Scene:
    """The robot of `urdf` at joint positions {name: rad}, its lidar in `lidar_frame`, in `scene` items
    (lidar_sim.scene_from_config), with `error` (sim_robot.ModelError, latency aside: it stands still)."""

    def __init__(self, urdf, lidar_frame, positions, scene, error=REAL_ROBOT, seed=1, width=1024, height=64,
                 vertical_fov=45.0, beam=SIM_BEAM):
        self.urdf = urdf
        self.lidar_frame = lidar_frame
        rng = np.random.default_rng(seed)
        root = parse_urdf(urdf)
        links = [l for l in links_with_collision(root) if l != lidar_frame]
        chain = JointChain(root, error.joint_offset, rng)
        self.measured = chain.forward(positions, links + [lidar_frame])
        true = chain.true_poses(self.measured, "base_link")
        robot = solids_of_rendered(rendered_shapes(collision_shapes(root, links, None), error, rng), true)
        lidar = true[lidar_frame]
        directions = beam_directions(width, height, np.radians(vertical_fov))
        d, self.labels = cast_beams(lidar[:3, 3], directions.reshape(-1, 3) @ lidar[:3, :3].T, robot,
                                    scene_from_config(scene), 50.0, beam, rng)
        self.labels = self.labels.reshape(height, width)
        xyz = directions * d.reshape(height, width)[..., None]  # lidar frame: misses are inf
        self.xyz = np.where(np.isfinite(xyz), xyz, np.nan).astype(np.float32)

    def removed(self, publisher=None, **filter_params):
        """Which returns FilterSession removes, (height, width), with the boxes aabb_publisher makes
        with `publisher` parameters (its defaults otherwise, the lidar's link ignored) and the
        filter's parameters (its defaults otherwise)."""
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
        h, w = self.labels.shape
        layout = _core.CloudLayout(fields=[("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], width=w, height=h,
                                   point_step=12, row_step=12 * w)
        data = self.xyz.tobytes()
        plan = session.plan_cloud(S, self.lidar_frame, layout, data)
        assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
        found = [self._transform(q.target_frame, q.source_frame) for q in plan.queries]
        outcome, r = session.filter_cloud(plan, found, layout, data)
        assert outcome.verdict == _core.Verdict.OK, outcome.warning
        return np.isnan(np.frombuffer(r["data"], np.float32).reshape(h, w, 3)[..., 0])

    def _transform(self, target, source):
        """target <- source as measured (the URDF at the joint states): (x, y, z, qx, qy, qz, qw)."""
        m = np.linalg.inv(self.measured[target]) @ self.measured[source]
        return tuple(m[:3, 3]) + tuple(_core.rotation_quaternions(m[None, :3, :3])[0])

    def score(self, removed):
        """{robot left, veil left (%), environment removed (%), robot, veil, environment}: the counts."""
        hit = np.isfinite(self.xyz[..., 0])
        robot, veil, env = (self.labels == ROBOT) & hit, (self.labels == VEIL) & hit, (self.labels == ENVIRONMENT) & hit
        return {"robot": int(robot.sum()), "robot left": int((robot & ~removed).sum()),
                "veil": int(veil.sum()), "veil left (%)": 100.0 * (veil & ~removed).sum() / max(veil.sum(), 1),
                "environment": int(env.sum()), "environment removed (%)": 100.0 * (env & removed).sum() / max(env.sum(), 1)}


def urdf_text(name):
    with open(os.path.join(HERE, "urdf", name)) as f:
        return f.read()
