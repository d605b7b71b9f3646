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
from ..node_support import declared, exit_on_help, read_declared
from ..ros_conversions import transform_matrix
from ..urdf_model import UrdfError, collision_shapes, links_with_collision, parse_urdf


D, I, S, L = _core.ParamKind.DOUBLE, _core.ParamKind.INT, _core.ParamKind.STRING, _core.ParamKind.STRINGS
PARAMETERS = [
    declared("frame", S, "lidar_link", "the lidar's frame: the cloud's frame_id and where its beams start"),
    declared("base_frame", S, "base_link", "the frame the robot is posed in"),
    declared("width", I, 1024, "columns of the cloud", 1, 16384),
    declared("height", I, 64, "rows (beams) of the cloud", 1, 1024),
    declared("rate", D, 10.0, "sweeps per second", 0.1, 100.0, "Hz"),
    declared("vertical_fov", D, 45.0, "vertical field of view, centred on the horizon", 0.0, 180.0, "deg"),
    declared("max_range", D, 50.0, "no return beyond it", 0.1, 1000.0, "m"),
    declared("substeps", I, 8, "slices of columns per sweep, each cast with the robot posed at its time", 1, 1024),
    declared("lookups", I, 8, "tf lookups per sweep the slices are interpolated between", 1, 1024),
    declared("latency", D, 0.05, "how long after a sweep ends its cloud goes out", 0.0, 10.0, "s"),
    declared("warmup", D, 1.0, "robot tf needed before the first sweep", 0.0, 60.0, "s"),
    # an Ouster OS1's beam: 1 cm of range noise, 0.18 degrees (0.0031 rad) at half maximum
    declared("range_noise", D, 0.01, "range noise, 1 sigma (0: none)", 0.0, 1.0, "m"),
    declared("beam_divergence", D, 0.0031, "the beam's Gaussian footprint, full width at half maximum (0: a ray)",
             0.0, 0.1, "rad"),
    declared("surface_error", D, REAL_ROBOT.surface, "each robot shape grown or shrunk by up to this", 0.0, 0.05, "m"),
    declared("cylinder_sides", I, REAL_ROBOT.cylinder_sides, "cylinders cast as prisms of this many sides (0: round)",
             0, 256),
    declared("joint_offset", D, REAL_ROBOT.joint_offset, "each moving joint 0.75-1.25 times this off, either way",
             0.0, 0.1, "rad"),
    declared("joint_latency", D, REAL_ROBOT.joint_latency, "the robot is where its joint states say it is this much "
             "later", 0.0, 1.0, "s"),
    declared("ignore_links", L, [], "links not cast, beside ~frame (the lidar's own housing, never seen)"),
    declared("seed", I, 1, "of the noise, the model error and the scene's randomness", 0, 2 ** 31 - 1),
]
EXTRA_HELP = ["~scene (list, required): the room, planes {type: plane, point, normal} and boxes {type: box, centre, size, "
              "yaw}, as config/demo_scene.yaml has it"]
HELP_TOPICS = ["in:  /tf, /tf_static; robot_description (param): the robot it casts against",
               "out: points (sensor_msgs/PointCloud2, Ouster layout, per-point t);",
               "     ~robot_hits (sensor_msgs/PointCloud2, one UINT8 per point: 0 environment, 1 robot, 2 veil)"]


class SimulatedLidar:
    def __init__(self):
        p = read_declared("simulated_lidar", PARAMETERS, extra=["scene"])
        self.frame, self.base = p["frame"], p["base_frame"]
        self.width, self.height, self.rate = p["width"], p["height"], p["rate"]
        self.substeps, self.lookups = p["substeps"], p["lookups"]
        self.latency, self.warmup, self.max_range = p["latency"], p["warmup"], p["max_range"]
        self.robot_up_since = None  # ROS time of the first sweep the robot's tf allowed
        fov = np.radians(p["vertical_fov"])
        self.beam = Beam(divergence=p["beam_divergence"], noise=p["range_noise"])
        error = ModelError(surface=p["surface_error"], cylinder_sides=p["cylinder_sides"],
                           joint_offset=p["joint_offset"], joint_latency=p["joint_latency"])
        self.joint_latency = error.joint_latency
        self.rng = np.random.default_rng(p["seed"])
        root = parse_urdf(rospy.get_param("robot_description"))
        ignore = set(p["ignore_links"]) | {self.frame}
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
    exit_on_help("simulated_lidar", "The demo's lidar: casts an Ouster-layout lidar on the robot's tf against the room and "
                 "a robot that stands\noff its URDF as a real one does, with range noise and mixed pixels; "
                 "publishes the truth beside it.", HELP_TOPICS, PARAMETERS, EXTRA_HELP)
    rospy.init_node("simulated_lidar")
    try:
        lidar = SimulatedLidar()
    except (UrdfError, KeyError, ValueError) as exc:
        rospy.logfatal("simulated_lidar: %s" % exc)
        sys.exit(1)
    rospy.Timer(rospy.Duration(1.0 / lidar.rate), lidar.on_timer)
    rospy.spin()
