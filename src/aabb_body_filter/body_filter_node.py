"""body_filter: removes the robot's own points from clouds and scans. The policy is the core's
FilterSession; this rospy adapter reads parameters, looks up transforms, converts and publishes."""
import rospy
from sensor_msgs.msg import LaserScan, PointCloud2

from aabb_body_filter import _core
from aabb_body_filter.cfg import BodyFilterConfig

from .malloc_tuning import keep_freed_memory
from .node_support import CLOUD_BUFF_SIZE, exit_on_help, load_config, serve_reconfigure, start_diagnostics
from .ros_conversions import add_body_message, arrival, cloud_layout, cloud_like, scan_info, scan_like
from .tf_feed import TfFeed


class BodyFilter:
    def __init__(self, session, feed):
        self.session = session
        self.feed = feed
        feed.on_ahead(lambda count: log(session.transforms_ahead(count)))
        config = session.config
        self.timeout_ns = config.tf_timeout_ns
        self.pub = rospy.Publisher("cloud_out", PointCloud2, queue_size=2)
        self.scan_pub = rospy.Publisher("scan_out", LaserScan, queue_size=2)
        self.removed_pub = rospy.Publisher("cloud_removed", PointCloud2, queue_size=2) \
            if config.publish_removed else None
        self.scan_removed_pub = rospy.Publisher("scan_removed", LaserScan, queue_size=2) \
            if config.publish_removed else None
        # raw bytes, converted in C++ as the nodelet does (whichever body message a topic carries)
        for topic in ("aabb", "aabb_links", "body_shapes"):
            rospy.Subscriber(topic, rospy.AnyMsg, self.on_body, queue_size=_core.AABB_QUEUE)
        rospy.Subscriber("cloud_in", PointCloud2, self.on_cloud, queue_size=config.queue_size,
                         buff_size=CLOUD_BUFF_SIZE)
        rospy.Subscriber("scan_in", LaserScan, self.on_scan, queue_size=config.queue_size)

    def on_body(self, msg):
        header = msg._connection_header
        try:
            outcome = add_body_message(self.session, header["type"], msg._buff, rospy.get_rostime().to_nsec(),
                                       header.get("callerid", ""))
        except ValueError as error:  # a topic remapped onto another type, or bytes that are no message
            rospy.logwarn_throttle(5.0, "body_filter: ignoring a message on %s: %s" % (header.get("topic", "?"), error))
            return
        proceed(outcome)

    def on_cloud(self, cloud):
        layout = cloud_layout(cloud)
        plan = self.session.plan_cloud(cloud.header.stamp.to_nsec(), cloud.header.frame_id, layout, cloud.data,
                                       arrival=arrival(cloud))
        if not proceed(plan.outcome, lambda: self.pub.publish(cloud)):
            return
        outcome, r = self.session.filter_cloud(plan, self.look_up(plan), layout, cloud.data,
                                               return_removed=self.removed_pub is not None)
        if not proceed(outcome):
            return
        self.pub.publish(cloud_like(cloud, r["data"], r["width"], r["height"], r["row_step"], r["is_dense"]))
        if self.removed_pub is not None:
            n = r["removed_count"]
            self.removed_pub.publish(cloud_like(cloud, r["removed_data"], n, 1, n * cloud.point_step, False))

    def on_scan(self, scan):
        info = scan_info(scan)
        plan = self.session.plan_scan(info, arrival=arrival(scan))
        if not proceed(plan.outcome, lambda: self.scan_pub.publish(scan)):
            return
        outcome, ranges, removed = self.session.filter_scan(plan, self.look_up(plan), info, scan.ranges,
                                                            return_removed=self.scan_removed_pub is not None)
        if not proceed(outcome):
            return
        self.scan_pub.publish(scan_like(scan, ranges.tolist()))
        if self.scan_removed_pub is not None:
            self.scan_removed_pub.publish(scan_like(scan, removed.tolist()))

    def look_up(self, plan):
        return _core.look_up_in_order(plan.queries, lambda q: self.feed.lookup(
            q.target_frame, q.source_frame, q.stamp_ns, q.timeout_ns(self.timeout_ns)))


def log(warning):
    if warning:
        rospy.logwarn(warning)


def proceed(outcome, pass_through=None):
    """Logs the outcome's note and warning, publishes the input unfiltered when it says 'pass'; True to go on."""
    if outcome.note:
        rospy.loginfo(outcome.note)
    log(outcome.warning)
    if outcome.verdict == _core.Verdict.PASS and pass_through is not None:
        pass_through()
    return outcome.verdict == _core.Verdict.OK


HELP_TOPICS = [
    "in:  cloud_in (sensor_msgs/PointCloud2), scan_in (sensor_msgs/LaserScan)",
    "in:  body_shapes (aabb_body_filter/BodyShapes), aabb_links (AABBArray), aabb (AABB): the tightest received wins",
    "in:  /tf, /tf_static",
    "out: cloud_out, scan_out; with ~publish_removed, cloud_removed and scan_removed",
]


def main():
    exit_on_help("body_filter", "Removes the robot's body from cloud_in (and scan_in) into cloud_out (and scan_out): "
                 "the points inside the\nbody aabb_publisher publishes, and with the ray test those whose ray meets it.",
                 HELP_TOPICS, _core.FilterConfig.table())
    rospy.init_node("body_filter")
    config = load_config(_core.FilterConfig, "body_filter")
    rospy.loginfo("body_filter: %s" % config.describe())
    if config.startup_note():
        rospy.loginfo("body_filter: %s" % config.startup_note())
    keep_freed_memory()
    node = BodyFilter(_core.FilterSession(config), TfFeed("body_filter", config.max_clock_skew_ns))
    start_diagnostics("body_filter", node.session.report)
    node.reconfigure = serve_reconfigure(BodyFilterConfig, "body_filter", node.session.reconfigure)
    rospy.spin()
