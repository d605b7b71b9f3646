"""tf2 from /tf and /tf_static for the rospy nodes: the raw TFMessages go straight into a C++
tf2::BufferCore (aabb_body_filter._tf), taken in as every adapter does (src/ros_glue/tf_intake.h:
cleared on a jump back of ROS time, transforms stamped beyond max_clock_skew left out)."""
import threading

import rospy

from aabb_body_filter import _core, _tf

WAIT_SLICE = 0.01  # s of wall time between looks at the clock while waiting for a transform


class TfFeed:
    def __init__(self, node, max_clock_skew_ns):
        self.node = node
        self.buffer = _tf.TransformBuffer(_core.TF_CACHE_SECONDS, max_clock_skew_ns)
        self._added = threading.Condition()  # notified at every message, for the waiting lookups
        self._messages = 0  # taken in so far, /tf and /tf_static
        self._on_jump = []
        self._on_ahead = []
        self._on_message = []
        # queue_size None: no transform is dropped, as with tf2_ros.TransformListener
        self._subs = [rospy.Subscriber("/tf", rospy.AnyMsg, self._on_tf, callback_args=False),
                      rospy.Subscriber("/tf_static", rospy.AnyMsg, self._on_tf, callback_args=True)]

    def on_jump(self, hook):
        """hook(seconds back) runs once per jump back of ROS time, after the buffer was cleared."""
        self._on_jump.append(hook)

    def on_ahead(self, hook):
        """hook(count) runs for the transforms of a message left out for being stamped too far ahead."""
        self._on_ahead.append(hook)

    def on_message(self, hook):
        """hook(now_ns) runs after each message was taken in at ROS time now_ns, on the thread that
        received it."""
        self._on_message.append(hook)

    def check_clock(self, now_ns):
        """Clears the buffer and tells the hooks when ROS time (now_ns) jumped back since the last check."""
        self._tell_jump(self.buffer.check_clock(now_ns))

    def messages(self):
        """How many tf messages came so far."""
        return self._messages

    def lookup(self, target, source, stamp_ns, timeout_ns):
        """target <- source at stamp_ns as FilterSession takes it, (tx, ty, tz, qx, qy, qz, qw), waiting
        up to timeout_ns of ROS time for tf to have it (as tf2_ros's lookup_transform); or why not (a str)."""
        start = rospy.get_rostime().to_nsec()
        with self._added:
            while True:
                found = self.buffer.lookup(target, source, stamp_ns)
                now = rospy.get_rostime().to_nsec()
                if not isinstance(found, str) or now - start >= timeout_ns or rospy.is_shutdown():
                    return found
                if now < start:
                    return "ROS time jumped back while waiting for %s <- %s: %s" % (target, source, found)
                self._added.wait(WAIT_SLICE)  # woken by every tf message

    def _tell_jump(self, back):
        if not back:
            return
        rospy.logwarn("%s: ROS time jumped back %.3f s; cleared the tf buffer and starting afresh"
                      % (self.node, back * 1e-9))
        for hook in self._on_jump:
            hook(back * 1e-9)

    def _on_tf(self, msg, is_static):
        back = ahead = 0
        now_ns = rospy.get_rostime().to_nsec()
        try:
            back, _, ahead = self.buffer.add_message(msg._buff, msg._connection_header.get("callerid", ""), is_static,
                                                     now_ns=now_ns)
        except ValueError as exc:
            rospy.logerr_throttle(5.0, "%s: ignoring a tf message: %s" % (self.node, exc))
        with self._added:
            self._messages += 1
            self._added.notify_all()
        self._tell_jump(back)
        if ahead:
            for hook in self._on_ahead:
                hook(ahead)
        for hook in self._on_message:
            hook(now_ns)
