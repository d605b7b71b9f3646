"""aabb_publisher: the robot's AABB from its URDF and tf2, published at a fixed rate."""
import sys

import rospkg
import rospy
import tf2_ros
from visualization_msgs.msg import Marker

from aabb_body_filter import _core
from aabb_body_filter.msg import AABB

from .aabb_geometry import ShapeSet, apply_tolerance, points_bounds
from .node_support import load_config, tf_listener
from .ros_conversions import make_aabb, transform_matrices
from .urdf_model import UrdfError, collision_shapes, link_names, links_with_collision, parse_urdf


class BodyModel:
    """What the box encloses: collision shapes of links (geometry) or frame origins (points)."""

    def __init__(self, config, urdf_xml, package_path):
        root = parse_urdf(urdf_xml)
        if config.mode == "points":
            self.shapes = None
            self.frames = list(config.frames)
            return
        known = set(link_names(root))
        unknown = [l for l in list(config.links) + list(config.ignore_links) + list(config.padding) if l not in known]
        if unknown:
            raise UrdfError("~links/~ignore_links/~padding name links not in the URDF: %s" % ", ".join(unknown))
        links = config.links or links_with_collision(root)
        links = [l for l in links if l not in set(config.ignore_links)]
        self.shapes = ShapeSet(collision_shapes(root, links, package_path, config.padding))
        if len(self.shapes) == 0:
            raise UrdfError("no collision geometry in the links counted: %s" % (", ".join(links) or "none"))
        self.frames = self.shapes.links

    def bounds(self, base_from_frames):
        if self.shapes is None:
            return points_bounds(base_from_frames[:, :3, 3])
        return self.shapes.bounds(base_from_frames)


class AabbPublisher:
    def __init__(self, config, model, tf_buffer):
        self.config = config
        self.model = model
        self.buffer = tf_buffer
        self.pub = rospy.Publisher("aabb", AABB, queue_size=10)
        self.marker_pub = rospy.Publisher("~marker", Marker, queue_size=1) if config.publish_marker else None
        self.last_stamp = None
        self.probe = None  # a frame that moves: its newest transform tells whether the robot moved

    def lookup_all(self):
        """base <- frame (N, 4, 4) for every frame at one common time, and that time; None if some are missing."""
        base = self.config.base_frame
        found, missing = [], []
        for frame in self.model.frames:
            try:
                found.append(self.buffer.lookup_transform(base, frame, rospy.Time(0)))
            except tf2_ros.TransformException:
                missing.append(frame)
        if missing:
            rospy.logwarn_throttle(5.0, "aabb_publisher: no transform %s <- %s yet; not publishing an AABB "
                                   "that would leave them out" % (base, ", ".join(missing)))
            return None
        moving = [t.header.stamp for t in found if not t.header.stamp.is_zero()]
        if not moving:  # every frame static: the box holds now
            return transform_matrices([t.transform for t in found]), rospy.Time.now()
        stamp = min(moving)
        self.probe = next(f for f, t in zip(self.model.frames, found) if t.header.stamp == stamp)
        for i, t in enumerate(found):  # frames updated later than the others: back to the common time
            if not t.header.stamp.is_zero() and t.header.stamp != stamp:
                try:
                    found[i] = self.buffer.lookup_transform(base, self.model.frames[i], stamp)
                except tf2_ros.TransformException as exc:
                    rospy.logwarn_throttle(5.0, "aabb_publisher: %s <- %s at %.3f: %s"
                                           % (base, self.model.frames[i], stamp.to_sec(), exc))
                    return None
        return transform_matrices([t.transform for t in found]), stamp

    def has_new_state(self):
        """False when the newest transform of a moving frame is the one the last box used."""
        if self.last_stamp is None or self.probe is None:
            return True
        try:
            return self.buffer.get_latest_common_time(self.config.base_frame, self.probe) != self.last_stamp
        except tf2_ros.TransformException:
            return True

    def compute(self):
        looked_up = self.lookup_all()
        if looked_up is None:
            return None
        matrices, stamp = looked_up
        lo, hi = self.model.bounds(matrices)
        aabb_min, aabb_size = apply_tolerance(lo, hi, self.config.tolerance)
        return make_aabb(AABB, self.config.base_frame, stamp, aabb_min, aabb_size)

    def on_timer(self, _event):
        if not self.has_new_state():
            return
        msg = self.compute()
        if msg is None or msg.header.stamp == self.last_stamp:
            return  # no new robot state since the last box
        self.last_stamp = msg.header.stamp
        try:
            self.pub.publish(msg)
            if self.marker_pub is not None and self.marker_pub.get_num_connections() > 0:
                self.marker_pub.publish(box_marker(msg))
        except rospy.ROSException as exc:
            if not (rospy.is_shutdown() or "closed" in str(exc)):
                raise  # topics close during shutdown; anything else is a real fault


def box_marker(aabb):
    m = Marker()
    m.header = aabb.header
    m.ns, m.id, m.type, m.action = "aabb", 0, Marker.CUBE, Marker.ADD
    m.pose.position.x = aabb.aabb_min.x + aabb.aabb_size.x / 2
    m.pose.position.y = aabb.aabb_min.y + aabb.aabb_size.y / 2
    m.pose.position.z = aabb.aabb_min.z + aabb.aabb_size.z / 2
    m.pose.orientation.w = 1.0
    m.scale = aabb.aabb_size
    m.color.r, m.color.g, m.color.b, m.color.a = _core.AABB_COLOR
    return m


def main():
    rospy.init_node("aabb_publisher")
    config = load_config(_core.PublisherConfig, "aabb_publisher")
    try:
        if not rospy.has_param("robot_description"):
            raise UrdfError("no robot_description parameter (the robot's URDF) is set")
        model = BodyModel(config, rospy.get_param("robot_description"), rospkg.RosPack().get_path)
    except UrdfError as exc:
        rospy.logfatal("aabb_publisher: %s" % exc)
        sys.exit(1)
    rospy.loginfo("aabb_publisher: %s, %d frames%s" % (config.describe(), len(model.frames),
                  "" if model.shapes is None else ", %d collision shapes" % len(model.shapes)))
    node = AabbPublisher(config, model, tf_listener())
    rospy.Timer(rospy.Duration(1.0 / config.rate), node.on_timer)
    rospy.spin()
