"""simulated_lidar: a head-mounted spinning lidar in the demo scene, posed by real tf2.

Each sweep is cast in `~substeps` slices of columns, each with the robot and the lidar posed at
that slice's time (between `~lookups` tf lookups a sweep), so the cloud carries the motion of the
sweep as a real one does. The cloud is
stamped at the start of the sweep (as ouster-ros does; per-point `t` in ns after the stamp). Beams
have range noise (`~range_noise`, m, 1 sigma) and a footprint (`~beam_divergence`, rad) that makes
mixed pixels where it straddles the robot's edge and what lies behind. The robot it casts against
is not its URDF, as a real one is not (sim_robot.ModelError): its surfaces a few millimetres off,
cylinders as prisms, joints a few tenths of a degree off and the joint states late. What each return
is, from the simulator, is published apart on `~robot_hits` (one UINT8 per point: 0 environment,
1 robot, 2 a mixed pixel of both, "veil")."""
import sys

import numpy as np
import rospkg
import rospy
import tf2_ros
from sensor_msgs.msg import PointCloud2, PointField

from aabb_body_filter import _core

from .lidar_sim import Beam, beam_directions, cast_beams, interpolated_poses, ouster_points, scene_from_config
from .sim_robot import REAL_ROBOT, JointChain, ModelError, rendered_shapes, solids_of_rendered
from ..lidar_layouts import LAYOUTS
from ..node_support import private_params
from ..ros_conversions import transform_matrix
from ..urdf_model import UrdfError, collision_shapes, links_with_collision, parse_urdf


class SimulatedLidar:
    def __init__(self):
        p = private_params()
        self.frame = p.text("frame", "lidar_link", allow_empty=False)
        self.base = p.text("base_frame", "base_link", allow_empty=False)
        self.width = p.integer("width", 1024, 1, 16384)
        self.height = p.integer("height", 64, 1, 1024)
        self.rate = p.number("rate", 10.0, 0.1, 100.0, "Hz")
        self.substeps = p.integer("substeps", 8, 1, 1024)
        self.lookups = p.integer("lookups", 8, 1, 1024)
        self.latency = p.number("latency", 0.05, 0.0, 10.0, "s")
        self.warmup = p.number("warmup", 1.0, 0.0, 60.0, "s")
        self.robot_up_since = None  # ROS time of the first sweep the robot's tf allowed
        self.max_range = p.number("max_range", 50.0, 0.1, 1000.0, "m")
        fov = np.radians(p.number("vertical_fov", 45.0, 0.0, 180.0, "deg"))
        # an Ouster OS1's beam: 1 cm of range noise, 0.18 degrees (0.0031 rad) at half maximum
        self.beam = Beam(divergence=p.number("beam_divergence", 0.0031, 0.0, 0.1, "rad"),
                         noise=p.number("range_noise", 0.01, 0.0, 1.0, "m"))
        error = ModelError(surface=p.number("surface_error", REAL_ROBOT.surface, 0.0, 0.05, "m"),
                           cylinder_sides=p.integer("cylinder_sides", REAL_ROBOT.cylinder_sides, 0, 256),
                           joint_offset=p.number("joint_offset", REAL_ROBOT.joint_offset, 0.0, 0.1, "rad"),
                           joint_latency=p.number("joint_latency", REAL_ROBOT.joint_latency, 0.0, 1.0, "s"))
        self.joint_latency = error.joint_latency
        self.rng = np.random.default_rng(p.integer("seed", 1, 0, 2 ** 31 - 1))
        root = parse_urdf(rospy.get_param("robot_description"))
        ignore = set(p.texts("ignore_links", [self.frame]))
        links = [l for l in links_with_collision(root) if l not in ignore]
        shapes = collision_shapes(root, links, rospkg.RosPack().get_path)
        self.rendered = rendered_shapes(shapes, error, self.rng)
        self.chain = JointChain(root, error.joint_offset, self.rng)
        self.links = sorted({s.link for s in shapes})
        # every link the lidar's and the shapes' poses hang from, the lidar first
        self.frames = [self.frame] + [l for l in self.chain.ancestors(self.links + [self.frame]) if l != self.frame]
        self.scene = scene_from_config(rospy.get_param("~scene"))
        self.directions = beam_directions(self.width, self.height, fov)
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(_core.TF_CACHE_SECONDS))
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.pub = rospy.Publisher("points", PointCloud2, queue_size=2)
        self.truth_pub = rospy.Publisher("~robot_hits", PointCloud2, queue_size=2)
        rospy.loginfo("simulated_lidar: %dx%d at %.1f Hz in %s, %d robot shapes, %d substeps, range noise %.3f m, "
                      "beam divergence %.4f rad at half maximum; the robot off its URDF by up to %.1f mm, cylinders of %d sides, "
                      "joints off by %.2f deg, joint states %.1f ms late"
                      % (self.width, self.height, self.rate, self.frame, len(shapes), self.substeps, self.beam.noise,
                         self.beam.divergence, error.surface * 1e3, error.cylinder_sides,
                         np.degrees(error.joint_offset), error.joint_latency * 1e3))

    def lookup(self, frame, stamp):
        return transform_matrix(self.buffer.lookup_transform(self.base, frame, stamp,
                                                             rospy.Duration(0.1)).transform)

    def sweep(self, start):
        """Distances (height, width), labels (lidar_sim.ENVIRONMENT, ROBOT, VEIL) and column times (ns after start).
        The lidar and the links are looked up `~lookups` + 1 times a sweep; each of its `~substeps` slices is
        cast with them posed at the slice's time, in between, and its columns carry that time: the truth
        is exact for the times the cloud states. The robot is where its joint states say it is
        `~joint_latency` later, with each joint's offset."""
        period = 1.0 / self.rate
        distance = np.empty((self.height, self.width))
        labels = np.empty((self.height, self.width), dtype=np.uint8)
        column_ns = np.empty(self.width, dtype=np.uint32)
        late = rospy.Duration(self.joint_latency)
        looked_up = []
        for k in range(self.lookups + 1):
            at = start + rospy.Duration(k * period / self.lookups) + late
            true = self.chain.true_poses({f: self.lookup(f, at) for f in self.frames}, self.base)
            looked_up.append([true[f] for f in [self.frame] + self.links])
        looked_up = np.array(looked_up)
        for k, columns in enumerate(np.array_split(np.arange(self.width), self.substeps)):
            column_ns[columns] = int((k + 0.5) * period * 1e9 / self.substeps)
            at = (k + 0.5) / self.substeps * self.lookups  # in lookups
            i = min(int(at), self.lookups - 1)
            poses = interpolated_poses(looked_up[i], looked_up[i + 1], at - i)
            lidar = poses[0]
            robot = solids_of_rendered(self.rendered, dict(zip(self.links, poses[1:])))
            dirs = self.directions[:, columns].reshape(-1, 3) @ lidar[:3, :3].T
            d, label = cast_beams(lidar[:3, 3], dirs, robot, self.scene, self.max_range, self.beam, self.rng)
            distance[:, columns] = d.reshape(self.height, -1)
            labels[:, columns] = label.reshape(self.height, -1)
        return distance, labels, column_ns

    def on_timer(self, _event):
        start = rospy.Time.now() - rospy.Duration(1.0 / self.rate + self.latency)
        try:
            distance, labels, column_ns = self.sweep(start)
        except tf2_ros.TransformException as exc:
            rospy.logwarn_throttle(5.0, "simulated_lidar: robot pose not available yet: %s" % exc)
            return
        # Sweeps start once the robot has been up ~warmup: the demo measures filtering, not which
        # node of a launch came up first (a sweep older than every AABB is filtered with the first
        # one after it, where a moving leg may no longer be).
        self.robot_up_since = self.robot_up_since or start
        if (start - self.robot_up_since).to_sec() < self.warmup:
            return
        pts = ouster_points(self.directions, distance, column_ns)
        self.pub.publish(self.message(start, pts.tobytes(), *LAYOUTS["ouster"], False))
        self.truth_pub.publish(self.message(start, labels.tobytes(), [("robot", 0, 2, 1)], 1, True))

    def message(self, stamp, data, fields, point_step, is_dense):
        msg = PointCloud2()
        msg.header.stamp, msg.header.frame_id = stamp, self.frame
        msg.fields = [PointField(name=n, offset=o, datatype=d, count=c) for n, o, d, c in fields]
        msg.width, msg.height, msg.point_step = self.width, self.height, point_step
        msg.row_step = self.width * point_step
        msg.is_dense, msg.is_bigendian, msg.data = is_dense, False, data
        return msg


def main():
    rospy.init_node("simulated_lidar")
    try:
        lidar = SimulatedLidar()
    except (UrdfError, KeyError, ValueError) as exc:
        rospy.logfatal("simulated_lidar: %s" % exc)
        sys.exit(1)
    rospy.Timer(rospy.Duration(1.0 / lidar.rate), lidar.on_timer)
    rospy.spin()
