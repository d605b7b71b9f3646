"""One sweep of the simulated lidar over a robot that moves during it, filtered by FilterSession with the
bodies aabb_publisher would have published by the time the cloud arrives, ROS-free. The lidar casts
each of `substeps` slices of columns with the robot where it truly is at the slice's time (sim_robot's
model error too), so the truth is what it hit; the bodies come from joint states `joint_latency` s late
(each tells where the robot was that long before its stamp), and the driver stamps the cloud
`stamp_delay` s after the sweep's true start. For the late-data tests (~motion_tolerance, ~stamp_offset)."""
import numpy as np

from aabb_body_filter import _core
from aabb_body_filter.demo.lidar_sim import beam_directions, cast_beams, ouster_points, scene_from_config
from aabb_body_filter.demo.sim_robot import REAL_ROBOT, JointChain, rendered_shapes, solids_of_rendered
from aabb_body_filter.lidar_layouts import LAYOUTS
from aabb_body_filter.robot_boxes import BodyModel, BoxMaker, add_robot_boxes
from aabb_body_filter.urdf_model import collision_shapes, links_with_collision, parse_urdf
from body_scene import SIM_BEAM, Poses, S, ScoredScene


class SweptScene(ScoredScene):
    def __init__(self, urdf, lidar_frame, positions_at, room, start_s=10.0, joint_latency=0.0, stamp_delay=0.0,
                 period=0.1, substeps=32, width=1024, height=64, vertical_fov=45.0, body_rate=100.0, arrival=0.005,
                 error=REAL_ROBOT, beam=SIM_BEAM, seed=1):
        """positions_at(t): {joint: rad} of the real robot at t (s); the sweep runs from start_s for
        `period`; bodies every 1 / body_rate s until `arrival` s after the sweep's end."""
        self.urdf, self.lidar_frame, self.positions_at = urdf, lidar_frame, positions_at
        self.joint_latency, self.body_rate = joint_latency, body_rate
        self.start, self.end = start_s, start_s + period
        self.arrival = self.end + arrival
        self.stamp_ns = int(round((start_s + stamp_delay) * S))
        rng = np.random.default_rng(seed)
        root = parse_urdf(urdf)
        self.links = [l for l in links_with_collision(root) if l != lidar_frame]
        self.chain = JointChain(root, error.joint_offset, rng)
        rendered = rendered_shapes(collision_shapes(root, self.links, None), error, rng)
        directions = beam_directions(width, height, np.radians(vertical_fov))
        distance = np.empty((height, width))
        self.labels = np.empty((height, width), np.uint8)
        column_ns = np.empty(width, np.uint32)
        for k, columns in enumerate(np.array_split(np.arange(width), substeps)):
            t = start_s + (k + 0.5) * period / substeps
            # the t field counts from the sweep's first column, which the driver stamped stamp_delay late
            column_ns[columns] = int(round((t - start_s) * S))
            true = self.chain.true_poses(self.chain.forward(positions_at(t), self.links + [lidar_frame]), "base_link")
            lidar = true[lidar_frame]
            d, label = cast_beams(lidar[:3, 3], directions[:, columns].reshape(-1, 3) @ lidar[:3, :3].T,
                                  solids_of_rendered(rendered, true), scene_from_config(room), 50.0, beam, rng)
            distance[:, columns] = d.reshape(height, -1)
            self.labels[:, columns] = label.reshape(height, -1)
        self.points = ouster_points(directions, distance, column_ns)
        self.xyz = np.stack([self.points[c] for c in "xyz"], axis=-1)

    def measured(self, stamp_s):
        """base <- frame as tf has it at stamp_s: the joint states of that stamp, joint_latency late."""
        return self.chain.forward(self.positions_at(stamp_s - self.joint_latency), self.links + [self.lidar_frame])

    def removed(self, publisher=None, **filter_params):
        """Which returns FilterSession removes, (height, width), with the bodies made from tf every
        1 / body_rate s over the second before the cloud arrives."""
        params = dict(ignore_links=[self.lidar_frame], boxes="shapes", rate=self.body_rate)
        params.update(publisher or {})
        config = _core.PublisherConfig.from_params(params)
        maker = BoxMaker(BodyModel(config, self.urdf, None))
        session = _core.FilterSession(_core.FilterConfig.from_params(dict({"time_field": "t"}, **filter_params)))
        for stamp_s in np.arange(self.arrival - 1.0, self.arrival, 1.0 / self.body_rate):
            stamp_ns = int(round(stamp_s * S))
            boxes, missing = maker.make(config, Poses(self.measured(stamp_s), stamp_ns), stamp_ns)
            assert not missing
            for outcome in add_robot_boxes(session, boxes, config.base_frame, maker.model.frames, None):
                assert outcome.verdict != _core.Verdict.DROP, outcome.warning
        fields, step = LAYOUTS["ouster"]
        h, w = self.labels.shape
        layout = _core.CloudLayout(fields=fields, width=w, height=h, point_step=step, row_step=step * w)
        data = self.points.tobytes()
        plan = session.plan_cloud(self.stamp_ns, self.lidar_frame, layout, data)
        assert plan.outcome.verdict == _core.Verdict.OK, plan.outcome.warning
        found = [self._transform(q) for q in plan.queries]
        outcome, r = session.filter_cloud(plan, found, layout, data)
        assert outcome.verdict == _core.Verdict.OK, outcome.warning
        out = np.frombuffer(r["data"], self.points.dtype).reshape(h, w)
        return np.isnan(out["x"])

    def _transform(self, query):
        """target <- source as tf has it at the query's stamp: (x, y, z, qx, qy, qz, qw)."""
        poses = self.measured(query.stamp_ns / S)
        m = np.linalg.inv(poses[query.target_frame]) @ poses[query.source_frame]
        return tuple(m[:3, 3]) + tuple(_core.rotation_quaternions(m[None, :3, :3])[0])
