"""aabb_publisher: the robot's AABB from its URDF and tf2, published at a fixed rate."""
import enum
import sys
import threading
import time

import numpy as np
import rospkg
import rospy
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import Marker

from aabb_body_filter import _core
from aabb_body_filter.cfg import AabbPublisherConfig
from aabb_body_filter.msg import AABB, AABBArray, BodyShapes

from .attached_shapes import AttachError, extra_shapes_of
from .box_pace import BoxPace
from .model_reload import ModelReloader
from .node_support import exit_on_help, load_config, serve_reconfigure, start_diagnostics
from .robot_boxes import BodyModel, BoxMaker
from .ros_conversions import (Serialized, aabb_bytes, attached_of_message, body_shapes_writer, link_boxes_writer,
                               rospy_time)
from .tf_feed import TfFeed
from .unblocked_publisher import unblocked_publisher
from .urdf_model import UrdfError


LATE_WARNING_PERIOD = 10.0  # s of wall time between warnings that a box took longer than 1 / ~rate
DROP_WARNING_PERIOD = 5.0  # s of wall time between warnings that a subscriber misses boxes
STARTUP_WAIT = 5.0  # s of wall time robot_state_publisher may take to come up before a missing link is a WARN
LOOP_WAIT = 1.0  # s of wall time the loop sleeps at most while the boxes follow the tf messages


class Turn(enum.Enum):
    """What a turn did."""
    MADE = "made a box"
    NOTHING_NEW = "no new robot state"
    MISSING = "links without a transform"


class AabbPublisher:
    def __init__(self, config, model, feed):
        self.tuning = _core.PublisherTuning(config)
        self.model = model
        self.feed = feed
        self.counters = _core.PublisherCounters(config.rate)
        self.drop_warned = -DROP_WARNING_PERIOD  # monotonic s of the last warning of a dropped box
        self.late_warned = -LATE_WARNING_PERIOD  # monotonic s of the last warning of a late turn
        self.messages_seen = 0  # the tf messages (TfFeed.messages) that had come when the last turn began
        self.pace = BoxPace(config.rate)
        self.turn_lock = threading.Lock()  # a turn runs on the tf thread or the loop's
        self.wake = threading.Condition()  # the loop's: a state came too soon after a box (pending)
        self.pending = False
        self.boxes_of = None  # the BoxMaker whose box of the robot state went out last (None: none since)
        self.pub = unblocked_publisher("aabb", AABB, self._dropped)
        geometry = model.shapes is not None  # frame origins (~mode points) have only the AABB
        self.links_pub = unblocked_publisher("aabb_links", AABBArray, self._dropped) \
            if geometry and config.boxes == _core.Boxes.LINKS else None
        self.shapes_pub = unblocked_publisher("body_shapes", BodyShapes, self._dropped) \
            if geometry and config.boxes == _core.Boxes.SHAPES else None
        self.shapes_writer = self.links_writer = (None, None)  # (what each was made of, the writer)
        self.seqs = {}  # topic: the last header.seq published
        self.boxes_out, self.waiting_since = False, None  # a box published yet; when the first turn missed links
        self.marker_pub = rospy.Publisher("~marker", Marker, queue_size=1) if config.publish_marker else None
        self.maker = BoxMaker(model)  # swapped whole by use_model and attach: a turn reads it once
        self.base_model, self.attached = model, []  # the URDF's model, and the attached_shapes on it
        self.model_lock = threading.Lock()  # a reload and an attachment may come at once
        feed.on_jump(self.forget)
        feed.on_ahead(self.transforms_ahead)
        feed.on_message(self.on_message)
        rospy.Subscriber("attached_shapes", BodyShapes, self.attach, queue_size=10)

    def use_model(self, model):
        """From the next turn on, boxes of this model (ModelReloader's, on its thread), with what is
        attached to links it still has."""
        with self.model_lock:
            kept = [s for s in self.attached if s.link in model.known_links]
            if len(kept) < len(self.attached):
                rospy.logwarn("aabb_publisher: the new model has no link %s: detached what was attached there"
                              % ", ".join(sorted({s.link for s in self.attached} - model.known_links)))
            self.base_model, self.attached = model, kept
            for line in model.boxed:
                rospy.logwarn("aabb_publisher: %s" % line)
            self._rebuild()

    def attach(self, msg):
        """attached_shapes: the set of shapes attached to links, each posed in its link's frame; it
        replaces the last set (an empty one detaches everything). A set that cannot be used is
        refused whole, with one line why."""
        given = attached_of_message(msg)
        with self.model_lock:
            try:
                extents = self.base_model.attachment(given)
            except AttachError as exc:
                rospy.logwarn(str(exc))
                return
            self.attached = extents
            self._rebuild()
        rospy.loginfo("aabb_publisher: %d attached shape(s)%s" % (
            len(extents), "" if not extents else " on " + ", ".join(sorted({s.link for s in extents}))))

    def _rebuild(self):
        model = self.base_model.with_attached(self.attached)
        for line in model.boxed[len(self.base_model.boxed):]:  # the attached shapes' (the model's were logged)
            rospy.logwarn("aabb_publisher: %s" % line)
        self.model = model
        self.maker = BoxMaker(model)

    def _dropped(self):
        """A box not sent to a subscriber about 10 boxes behind (unblocked_publisher)."""
        self.counters.dropped_for_slow_subscriber()
        # throttled here: a stopped subscriber misses every box, and rospy's throttle looks up its caller each call
        now = time.monotonic()
        if now - self.drop_warned >= DROP_WARNING_PERIOD:
            self.drop_warned = now
            rospy.logwarn("aabb_publisher: a subscriber fell about 10 boxes behind: dropping boxes for it alone "
                          "(a slow link or a stopped node; counted in the diagnostics)")

    def forget(self, _seconds_back):
        self.maker.forget()
        self.boxes_of = None
        self.pace.reset()
        self.counters.time_jumped_back()

    def transforms_ahead(self, count):
        self.counters.transforms_ahead(count)
        rospy.logwarn_throttle(5.0, _core.transforms_ahead_warning("aabb_publisher", count,
                                                                   self.tuning.config.max_clock_skew))

    def turn(self, now_ns):
        """A box when the robot state changed since the last one, at ROS time now_ns: a Turn."""
        seen, self.messages_seen = self.messages_seen, self.feed.messages()
        self.feed.check_clock(now_ns)
        maker = self.maker
        if seen == self.messages_seen and maker is self.boxes_of and not maker.all_static:
            return Turn.NOTHING_NEW  # no tf message since the last box: the robot state is still its
        cpu = time.thread_time()
        config = self.tuning.config  # one configuration for the whole box, whatever dynamic_reconfigure does meanwhile
        boxes, missing = maker.make(config, self.feed.buffer, now_ns)
        if missing:
            self.boxes_of = None
            self.counters.missing(sorted(missing))
            self._tell_missing(config, missing)
            return Turn.MISSING
        if boxes is None:
            return Turn.NOTHING_NEW  # no new robot state since the last box
        frame, stamp_ns = config.base_frame, boxes.stamp_ns
        try:
            # the tighter model first: a filter taking both then never mixes in the looser one
            if self.shapes_pub is not None and self.shapes_pub.get_num_connections() > 0:
                writer = self._shapes_writer(boxes.shapes)
                self._publish(self.shapes_pub, BodyShapes, writer.serialize(
                    frame, stamp_ns, self._seq(self.shapes_pub), boxes.shape_positions, boxes.shape_orientations))
            if self.links_pub is not None and self.links_pub.get_num_connections() > 0:
                writer = self._links_writer(boxes, maker.model.frames)
                self._publish(self.links_pub, AABBArray, writer.serialize(
                    frame, stamp_ns, self._seq(self.links_pub), boxes.link_positions, boxes.link_orientations))
            self._publish(self.pub, AABB, aabb_bytes(frame, stamp_ns, self._seq(self.pub), boxes.aabb_min,
                                                     boxes.aabb_size))
            if self.marker_pub is not None and self.marker_pub.get_num_connections() > 0:
                self.marker_pub.publish(box_marker(frame, rospy_time(stamp_ns), boxes.aabb_min, boxes.aabb_size))
        except rospy.ROSException as exc:
            if not (rospy.is_shutdown() or "closed" in str(exc)):
                raise  # topics close during shutdown; anything else is a real fault
        self.counters.published(time.thread_time() - cpu, (now_ns - stamp_ns) * 1e-9)
        self.boxes_out, self.boxes_of = True, maker
        return Turn.MADE

    def _tell_missing(self, config, missing):
        """Links without a transform: at start-up, robot_state_publisher not up yet, one INFO line and
        a WARN only after STARTUP_WAIT s; once boxes went out, a WARN (every 5 s)."""
        if not self.boxes_out:
            if self.waiting_since is None:
                self.waiting_since = time.monotonic()
                rospy.loginfo("aabb_publisher: waiting for the transforms of %d frame(s) to %s (robot_state_publisher)"
                              % (len(missing), config.base_frame))
            if time.monotonic() - self.waiting_since < STARTUP_WAIT:
                return
        rospy.logwarn_throttle(5.0, "aabb_publisher: no transform %s <- %s yet; not publishing an AABB that "
                               "would leave them out (%s)" % (config.base_frame, ", ".join(sorted(missing)),
                                                              next(iter(missing.values()))))

    def _shapes_writer(self, padded):
        """The BodyShapes writer of a PaddedShapes, made once for each (they change with the padding only)."""
        if self.shapes_writer[0] is not padded:
            self.shapes_writer = (padded, body_shapes_writer(padded))
        return self.shapes_writer[1]

    def _links_writer(self, boxes, frames):
        """The AABBArray writer of the link boxes in their own frames, made once for each set (BoxMaker
        keeps one until the padding or the tolerance changes)."""
        if self.links_writer[0] is not boxes.link_mins:
            self.links_writer = (boxes.link_mins, link_boxes_writer(frames, boxes.link_mins, boxes.link_sizes,
                                                                    boxes.link_paddings))
        return self.links_writer[1]

    def _seq(self, pub):
        """The next header.seq of pub's messages, counted per topic as rospy does."""
        self.seqs[pub.name] = self.seqs.get(pub.name, 0) + 1
        return self.seqs[pub.name]

    @staticmethod
    def _publish(pub, msg_cls, data):
        pub.publish(Serialized(msg_cls, data))

    def on_message(self, now_ns):
        """A tf message came at ROS time now_ns (on its thread): the new robot state's box now when
        ~rate allows one, or from the loop as soon as it does. Made on the thread that took the state
        in, a box costs no wake-up of another thread: most of what a turn costs at 100 Hz."""
        if self.pace.allows(now_ns):
            self._paced_turn()
        else:
            with self.wake:
                self.pending = True
                self.wake.notify()

    def run(self):
        """The loop beside the tf thread's boxes, until shutdown: a state that came too soon after a
        box is boxed when ~rate allows, and until boxes follow the tf messages (none yet, links
        missing, or a body of static frames, which tf says nothing of after /tf_static) a turn comes
        at every period of ROS time (waited in wall time)."""
        rospy.on_shutdown(self._wake_loop)
        last_ns = None  # ROS time of the loop's last turn at the period
        while not rospy.is_shutdown():
            now_ns = rospy.get_rostime().to_nsec()
            if last_ns is not None and now_ns < last_ns:
                last_ns = None  # ROS time jumped back: start afresh
            at_period = self.boxes_of is not self.maker or self.maker.all_static
            with self.wake:  # pending is read and waited on under the lock on_message sets it under
                wait_ns = self._loop_wait_ns(now_ns, last_ns, at_period)
                if wait_ns is None or wait_ns > 0:
                    self.wake.wait(LOOP_WAIT if wait_ns is None else min(wait_ns * 1e-9, LOOP_WAIT))
                    continue
                self.pending = False
            self._paced_turn()
            if at_period:
                last_ns = now_ns

    def _loop_wait_ns(self, now_ns, last_ns, at_period):
        """How long the loop waits for its next turn (ns of ROS time; None: until woken): at once for a
        pending state, a period after its last turn at the period, and never sooner than the pace
        allows (the tf thread's boxes count too)."""
        due = []
        if self.pending:
            due.append(0)
        if at_period:
            due.append(0 if last_ns is None else last_ns + self.pace.period_ns - now_ns)
        if not due:
            return None
        next_ns = self.pace.next_ns()
        return min(due) if next_ns is None else max(min(due), next_ns - now_ns)

    def _wake_loop(self):
        with self.wake:
            self.wake.notify()

    def _paced_turn(self):
        """A turn, counted by the pace when it did the work of one. The time is read under the lock:
        a body of static frames has its boxes stamped in the order they go out."""
        with self.turn_lock:
            now_ns = rospy.get_rostime().to_nsec()
            if self._timed_turn(now_ns) != Turn.NOTHING_NEW:
                self.pace.made(now_ns)

    def _timed_turn(self, now_ns):
        """turn(), counted and warned about when it takes longer than a period; what it did."""
        period = self.pace.period_ns * 1e-9
        started = time.monotonic()
        did = self.turn(now_ns)
        took = time.monotonic() - started
        self.counters.turn(took)
        # throttled here: rospy's throttle finds its caller's frame on every call, a cost each late turn;
        # none at shutdown, which rospy's signal handler runs inside the turn it interrupts
        if took > period and started - self.late_warned >= LATE_WARNING_PERIOD and not rospy.is_shutdown():
            self.late_warned = started
            rospy.logwarn("aabb_publisher: a box took %.1f ms, more than 1 / ~rate = %.1f ms: cannot keep ~rate"
                          % (1e3 * took, 1e3 * period))
        return did


def serve_model_reload(node, text, build):
    """~reload_model (std_srvs/Trigger) and a watch of robot_description, about once a second: the
    node's model read again when either asks. Returns the service."""
    reloader = ModelReloader(text, build, node.use_model)

    def log(result):
        if result is not None:
            (rospy.loginfo if result[0] else rospy.logwarn)("aabb_publisher: %s" % result[1])
        return result

    def watch():
        while not rospy.is_shutdown():
            time.sleep(1.0)  # wall time: the parameter server does not follow ROS time
            try:
                # cached: the master tells of a change (subscribeParam); a URDF of 500 links, fetched
                # every second, would cost more than the boxes
                log(reloader.changed(rospy.get_param_cached("robot_description", None)))
            except (ConnectionError, OSError) as exc:  # the master gone: shutting down
                if not rospy.is_shutdown():
                    rospy.logwarn_throttle(10.0, "aabb_publisher: cannot read robot_description: %s" % exc)

    threading.Thread(target=watch, name="robot_description watch", daemon=True).start()
    return rospy.Service("~reload_model", Trigger,
                         lambda _req: TriggerResponse(*log(reloader.reload(rospy.get_param("robot_description", None)))))


def box_marker(frame_id, stamp, aabb_min, aabb_size):
    m = Marker()
    m.header.frame_id, m.header.stamp = frame_id, stamp
    m.ns, m.id, m.type, m.action = "aabb", 0, Marker.CUBE, Marker.ADD
    centre = np.asarray(aabb_min, dtype=float) + np.asarray(aabb_size, dtype=float) / 2
    m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in centre)
    m.pose.orientation.w = 1.0
    m.scale.x, m.scale.y, m.scale.z = (float(v) for v in aabb_size)
    m.color.r, m.color.g, m.color.b, m.color.a = _core.AABB_COLOR
    return m


HELP_TOPICS = [
    "in:  /tf, /tf_static; attached_shapes (aabb_body_filter/BodyShapes: what the robot holds); robot_description (param)",
    "out: body_shapes (~boxes shapes), aabb_links (~boxes links), aabb (always); ~marker (~publish_marker)",
    "service: ~reload_model (std_srvs/Trigger)",
]


def main():
    exit_on_help("aabb_publisher", "Publishes the robot's body from its URDF and tf2 at ~rate: its AABB, and its links' "
                 "boxes or every\ncollision shape as itself.", HELP_TOPICS, _core.PublisherConfig.table(),
                 ["~extra_shapes (list, []): fixed parts the URDF lacks: [{link, type: box|sphere|cylinder, "
                  "dimensions, xyz, rpy, padding}]"])
    rospy.init_node("aabb_publisher")
    config = load_config(_core.PublisherConfig, "aabb_publisher", extra=["extra_shapes"])
    package_path = rospkg.RosPack().get_path
    try:
        extra_shapes = extra_shapes_of(rospy.get_param("~extra_shapes", []))
    except AttachError as exc:
        rospy.logfatal("aabb_publisher: %s" % exc)
        sys.exit(1)

    def build(text):
        return BodyModel(config, text, package_path, extra_shapes)

    try:
        if not rospy.has_param("robot_description"):
            raise UrdfError("no robot_description parameter (the robot's URDF) is set")
        text = rospy.get_param("robot_description")
        model = build(text)
    except UrdfError as exc:
        rospy.logfatal("aabb_publisher: %s" % exc)
        sys.exit(1)
    rospy.loginfo("aabb_publisher: %s, %d frames%s" % (config.describe(), len(model.frames),
                  "" if model.shapes is None else ", %d collision shapes" % len(model.shapes)))
    if model.shapes is None and config.boxes != _core.Boxes.ROBOT:
        rospy.loginfo("aabb_publisher: ~mode points: frame origins have no shapes; publishing the AABB only")
    for line in model.boxed:
        rospy.logwarn("aabb_publisher: %s" % line)
    node = AabbPublisher(config, model, TfFeed("aabb_publisher", config.max_clock_skew_ns))
    start_diagnostics("aabb_publisher", node.counters.report)
    node.reconfigure = serve_reconfigure(AabbPublisherConfig, "aabb_publisher", node.tuning.reconfigure)
    node.reload_service = serve_model_reload(node, text, build)
    node.run()
